/**
 * @file Integrator.cpp
 * @brief Time integration: velocity Verlet for translation and rotation (paper eqs. 2-3) with
 *        gravity, the caller's external force/torque and an implicit drag beta (u - v).
 *
 * One sub-step of dt:
 *   1. half kick  v += phi (F/m + b (u - v)),  w += dt/2 T/I     (b = beta/m)
 *   2. drift      x += dt v; forces reset to m g + F_ext, T_ext
 *   3. neighbour list rebuilt if some particle moved more than skin/2 since the last build
 *   4. contact forces (pairs, walls) at the new positions with the half-step velocities
 *   5. half kick as in 1.
 * The drag is integrated exactly over each half step for a constant other force F:
 *   v(h) = v_inf + (v - v_inf) exp(-b h),  v_inf = u + F/beta,  i.e.  phi = (1 - exp(-b h))/b,
 * so a particle with only drag relaxes to u by the analytical exponential law and the update is
 * unconditionally stable (L-stable) for any beta dt / m; beta = 0 gives phi = h, plain Verlet.
 * Inside one advance() the closing half kick (5) of a sub-step and the opening one (1) of the
 * next use the same forces: they are done as one kick of dt (phi over dt; the exact composition
 * of the two), one pass over the particles instead of two. The velocities are synchronised at
 * the end of every advance(), where the caller reads them.
 */
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "SystemImpl.hpp"

namespace dem {

double SystemImpl::maxDisplacement2() const {
  double d = 0;
  const int n = int(size());
#pragma omp parallel for schedule(static) num_threads(nThreads) reduction(max : d)
  // (a non-finite displacement counts as infinite: the max keeps it)
  for (int i = 0; i < n; ++i) {
    const double e = (x[i] - xRef[i]).squaredNorm();
    d = std::max(d, std::isnan(e) ? std::numeric_limits<double>::infinity() : e);
  }
  return d;
}

void SystemImpl::prepareDrag() {
  const int n = int(size());
  const double h = 0.5 * settings.timeStep;
  hasDrag = false;
  for (int i = 0; i < n; ++i)
    if (beta[i] != 0.0) {
      if (!(beta[i] > 0) || !std::isfinite(beta[i]))
        throw Error("drag coefficient of particle id " + std::to_string(id[i]) +
                    " must be finite and >= 0");
      hasDrag = true;
    }
  hasExternalForce = false;
  hasExternalTorque = false;
  for (int i = 0; i < n && !hasExternalForce; ++i) hasExternalForce = fExt[i] != Vec3::Zero();
  for (int i = 0; i < n && !hasExternalTorque; ++i) hasExternalTorque = tExt[i] != Vec3::Zero();
  dragPhi.assign(n, h);
  dragPhiFull.assign(n, 2 * h);
  if (!hasDrag) return;
  for (int i = 0; i < n; ++i)
    if (beta[i] > 0) {
      const double b = beta[i] * invM[i];
      dragPhi[i] = -std::expm1(-b * h) / b;
      dragPhiFull[i] = -std::expm1(-b * 2 * h) / b;
    }
}

void SystemImpl::resetForces() {
  const int n = int(size());
  const Vec3 g = settings.gravity;
#pragma omp parallel for schedule(static) num_threads(nThreads)
  for (int i = 0; i < n; ++i) {
    f[i] = m[i] * g + fExt[i];
    t[i] = tExt[i];
    contactCount[i] = 0;
  }
}

namespace {
using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point& t0) {
  const Clock::time_point t1 = Clock::now();
  const double s = std::chrono::duration<double>(t1 - t0).count();
  t0 = t1;
  return s;
}
}  // namespace

using Kick = SystemImpl::Kick;

template <bool kDrag, bool kExtForce, bool kExtTorque>
static void kickT(SystemImpl& s, int i0, int i1, Kick kind, double& dispIn2) {
  const double dt = s.settings.timeStep;
  const double h = kind == Kick::Fused ? dt : 0.5 * dt;  // length of this kick
  const bool drift = kind != Kick::Closing;
  const double* phiOf = kind == Kick::Fused ? s.dragPhiFull.data() : s.dragPhi.data();
  const Vec3 g = s.settings.gravity;
  for (int i = i0; i < i1; ++i) {
    const Vec3 a = s.f[i] * s.invM[i];
    if (kDrag) {
      const double b = s.beta[i] * s.invM[i];
      const Vec3 v0 = s.v[i];
      s.v[i] += phiOf[i] * (a + b * (s.uFluid[i] - s.v[i]));
      // drag impulse = momentum change minus the impulse of every other force
      s.dragForce[i] += s.m[i] * (s.v[i] - v0) - h * s.f[i];
    } else {
      s.v[i] += h * a;
    }
    s.w[i] += (h * s.invI[i]) * s.t[i];
    if (drift) {
      s.x[i] += dt * s.v[i];
      // only the inner list's displacement is checked per particle and step; the Verlet list's
      // follows from it (stepOnce)
      dispIn2 = std::max(dispIn2, (s.x[i] - s.xInner[i]).squaredNorm());
      if (kExtForce)
        s.f[i] = s.m[i] * g + s.fExt[i];
      else
        s.f[i] = s.m[i] * g;
      if (kExtTorque)
        s.t[i] = s.tExt[i];
      else
        s.t[i].setZero();
      s.contactCount[i] = 0;
    }
  }
}

void SystemImpl::kickRange(int range, Kick k, double& dispIn2) {
  const int i0 = rowBegin[range], i1 = rowBegin[range + 1];
  const int variant = (hasDrag ? 4 : 0) + (hasExternalForce ? 2 : 0) + (hasExternalTorque ? 1 : 0);
  switch (variant) {
    case 0: kickT<false, false, false>(*this, i0, i1, k, dispIn2); break;
    case 1: kickT<false, false, true>(*this, i0, i1, k, dispIn2); break;
    case 2: kickT<false, true, false>(*this, i0, i1, k, dispIn2); break;
    case 3: kickT<false, true, true>(*this, i0, i1, k, dispIn2); break;
    case 4: kickT<true, false, false>(*this, i0, i1, k, dispIn2); break;
    case 5: kickT<true, false, true>(*this, i0, i1, k, dispIn2); break;
    case 6: kickT<true, true, false>(*this, i0, i1, k, dispIn2); break;
    default: kickT<true, true, true>(*this, i0, i1, k, dispIn2); break;
  }
}

void SystemImpl::stepOnce(bool firstOfAdvance, bool lastOfAdvance) {
  const double dt = settings.timeStep;
  if (haloState && !decomp)
    throw Error("this system was read from a decomposed run's restart: call setDecomposition "
                "before stepping");
  // decomposed: a build is collective (migration, ghosts), so one rank's need is every rank's
  if (anyRank(!listValid)) rebuildNeighbours();
  if (!innerValid) rebuildInner();
  if (!forcesValid) {
    // set-up force evaluation: the histories are not advanced (as LIGGGHTS' setup)
    resetForces();
    forces(0.0, false);
    forcesValid = true;
  }
  Clock::time_point t0 = Clock::now();
  double dispIn2 = 0;
  const int nr = int(rowBegin.size()) - 1;
#pragma omp parallel for schedule(static, 1) num_threads(nThreads) reduction(max : dispIn2)
  for (int rg = 0; rg < nr; ++rg)
    kickRange(rg, firstOfAdvance ? Kick::Opening : Kick::Fused, dispIn2);
  timings.integrate += since(t0);
  // the ghosts' new positions and velocities from their owners; their displacement counts for
  // this rank's lists like its own particles'
  if (decomp) {
    dispIn2 = std::max(dispIn2, refreshGhosts());
    since(t0);
  }
  // Verlet list: |x - xRef| <= |xInner - xRef| + |x - xInner| (innerRefDisp is the exact max of
  // the first term, from the last inner build); only when this bound reaches skin/2 is the
  // exact displacement computed, so the list is rebuilt exactly when some particle has moved
  // more than skin/2, as if it were checked every step
  // A step moves no particle past skin/2 unnoticed, so one found more than a diameter beyond
  // that has passed through its neighbours in one step: the integration blew up, and it is
  // said so here, before the grid bins it (a non-finite bound takes this branch too)
  bool rebuild = false;
  if (!(innerRefDisp + std::sqrt(dispIn2) < 0.5 * skin * (1 - 1e-9))) {
    const double d2 = maxDisplacement2();
    rebuild = d2 > 0.25 * skin * skin;
    if (!(d2 <= runawayReach * runawayReach)) checkRunaway(runawayReach);
  }
  if (anyRank(rebuild)) rebuildNeighbours();
  if (!innerValid || dispIn2 > 0.25 * innerSkin * innerSkin) rebuildInner();
  timings.neighbour += since(t0);
  // contact forces, and the closing half kick at the end of the advance (otherwise it is fused
  // with the opening kick of the next sub-step)
  const double inForces = forces(dt, lastOfAdvance);
  timings.integrate += since(t0) - inForces;
  ++stats.steps;
  stats.time += dt;
}

void SystemImpl::advance(double dtOuter) {
  const double dt = settings.timeStep;
  if (!(dtOuter >= 0)) throw Error("advance: dtOuter must be >= 0, got " + std::to_string(dtOuter));
  const double ratio = dtOuter / dt;
  const long long nSteps = std::llround(ratio);
  if (std::fabs(double(nSteps) * dt - dtOuter) > 1e-9 * std::max(dtOuter, dt))
    throw Error("advance: dtOuter = " + std::to_string(dtOuter) +
                " s is not an integer multiple of the DEM time step " + std::to_string(dt) + " s");
  {  // each particle's slot now: previousSlots() maps the slots after the advance back to it
    const std::int64_t me = decomp ? std::int64_t(decomp->rank()) << 32 : 0;
    origin.resize(size());
    for (std::size_t i = 0; i < size(); ++i) origin[i] = me | std::int64_t(i);
    originValid = true;
  }
  if (nSteps == 0) return;
  if (!setUpChecked) checkSetUp();
  prepareDrag();
  if (hasDrag) std::fill(dragForce.begin(), dragForce.end(), Vec3::Zero());
  for (long long k = 0; k < nSteps; ++k) stepOnce(k == 0, k == nSteps - 1);
  // decomposed: the caller reads each particle where it is now, so one that has crossed into
  // a neighbour's sub-domain since the last build migrates now (the forces of the last
  // sub-step, and the drag impulse of this advance, go with it)
  if (decomp) {
    bool out = false;
    for (std::size_t i = 0; i < nOwned && !out; ++i) out = !decomp->owns(x[i]);
    if (anyRank(out)) rebuildNeighbours();
  }
  checkFinite("in this advance");
  if (hasDrag) {
    const double inv = 1.0 / (double(nSteps) * dt);
    for (auto& d : dragForce) d *= inv;
  } else {
    std::fill(dragForce.begin(), dragForce.end(), Vec3::Zero());
  }
}

}  // namespace dem

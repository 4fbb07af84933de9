/**
 * @file ContactForce.cpp
 * @brief Particle-particle contact force: Hertz-Mindlin with tangential history, Coulomb limit
 *        and constant-torque rolling friction (paper sec. 2.1, eqs. 4-7, Table 1).
 *
 * For a pair (i, j), n = (x_j - x_i)/|x_j - x_i|, overlap dn = R_i + R_j - |x_j - x_i|:
 *   v_ij  = v_i - v_j + (R_i w_i + R_j w_j) x n           relative velocity at the contact
 *   vn    = v_ij . n,   v_t = v_ij - vn n
 *   F_n,i = -(k_n dn + gamma_n vn) n                          (eq. 4, normal part)
 *   dt_t  = projected onto the tangent plane, then += v_t dt  (stored per pair)
 *   F_t,i = -k_t dt_t - gamma_t v_t, limited to mu_s |F_n|    (eq. 4, 5; when limited, dt_t is
 *           reset to -(F_t + gamma_t v_t)/k_t so the spring stays on the Coulomb cone)
 *   M_t,i = R_i n x F_t,i,  M_t,j = R_j n x F_t,i             (eq. 6)
 *   M_r,i = -mu_r k_n dn R* w_r/|w_r| = -M_r,j                (eq. 7)
 * k_n, k_t, gamma_n, gamma_t from Table 1 (see makePairConstants in System.cpp).
 *
 * Eq. (7) as printed uses |f_ct|; LIGGGHTS' rolling_friction cdt and Lethe use the normal
 * force, and so do we: the elastic normal force k_n dn (as cdt), and w_r = w_i - w_j projected
 * onto the tangent plane (rolling, not twisting, is resisted; cdt's default).
 *
 * Threads: thread t owns the rows [rowBegin[t], rowBegin[t+1]) (particles sorted along the
 * cells, so a contiguous slab of space). A pair whose partner j is in the same range is
 * accumulated directly; otherwise its reaction is deferred and applied after the loop in thread
 * order. The sum order is therefore fixed for a given thread count: results are deterministic.
 */
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "SystemImpl.hpp"

namespace dem {

namespace {

template <bool kSingleMaterial, bool kRolling>
void pairKernel(SystemImpl& s, double dt) {
  const double* X = s.x[0].data();
  const double* V = s.v[0].data();
  const double* W = s.w[0].data();
  double* F = s.f[0].data();
  double* T = s.t[0].data();
  double* H = s.nbrHist.empty() ? nullptr : s.nbrHist[0].data();
  const double* R = s.r.data();
  const double* M = s.m.data();
  const int* mat = s.mat.data();
  int* cc = s.contactCount.data();
  const int* start = s.nbrStart.data();
  const int* J = s.nbrJ.data();
  const std::size_t nm = s.materials.size();
  const PairConstants pc0 = s.pairTable[0];
  const PairConstants* table = s.pairTable.data();
  std::size_t contacts = 0;
  double maxOv = 0;

#pragma omp parallel num_threads(s.nThreads) reduction(+ : contacts) reduction(max : maxOv)
  {
    const int tid = omp_get_thread_num();
    const int b0 = s.rowBegin[tid], b1 = s.rowBegin[tid + 1];
    std::vector<Deferred>& def = s.deferred[tid];
    def.clear();
    for (int i = b0; i < b1; ++i) {
      const double xi0 = X[3 * i], xi1 = X[3 * i + 1], xi2 = X[3 * i + 2];
      const double vi0 = V[3 * i], vi1 = V[3 * i + 1], vi2 = V[3 * i + 2];
      const double wi0 = W[3 * i], wi1 = W[3 * i + 1], wi2 = W[3 * i + 2];
      const double ri = R[i], mi = M[i];
      double fi0 = 0, fi1 = 0, fi2 = 0, ti0 = 0, ti1 = 0, ti2 = 0;
      int ci = 0;
      for (int k = start[i]; k < start[i + 1]; ++k) {
        const int j = J[k];
        double* h = H + 3 * k;
        const double d0 = X[3 * j] - xi0, d1 = X[3 * j + 1] - xi1, d2 = X[3 * j + 2] - xi2;
        const double dist2 = d0 * d0 + d1 * d1 + d2 * d2;
        const double rj = R[j];
        const double rs = ri + rj;
        if (dist2 >= rs * rs || dist2 <= 0.0) {
          if (h[0] != 0.0 || h[1] != 0.0 || h[2] != 0.0) h[0] = h[1] = h[2] = 0.0;
          continue;
        }
        const PairConstants& pc = kSingleMaterial ? pc0 : table[mat[i] * nm + mat[j]];
        const double dist = std::sqrt(dist2);
        const double invDist = 1.0 / dist;
        const double n0 = d0 * invDist, n1 = d1 * invDist, n2 = d2 * invDist;
        const double dn = rs - dist;
        const double mj = M[j];
        const double rStar = ri * rj / rs;
        const double mStar = mi * mj / (mi + mj);
        // relative velocity of i with respect to j at the contact point
        const double a0 = ri * wi0 + rj * W[3 * j];
        const double a1 = ri * wi1 + rj * W[3 * j + 1];
        const double a2 = ri * wi2 + rj * W[3 * j + 2];
        const double u0 = vi0 - V[3 * j] + (a1 * n2 - a2 * n1);
        const double u1 = vi1 - V[3 * j + 1] + (a2 * n0 - a0 * n2);
        const double u2 = vi2 - V[3 * j + 2] + (a0 * n1 - a1 * n0);
        const double vn = u0 * n0 + u1 * n1 + u2 * n2;
        const double vt0 = u0 - vn * n0, vt1 = u1 - vn * n1, vt2 = u2 - vn * n2;
        // Table 1 stiffness and damping
        const double sq = std::sqrt(rStar * dn);
        const double q = std::sqrt(mStar * sq);
        const double kn = pc.knFactor * sq, kt = pc.ktFactor * sq;
        const double gn = pc.gnFactor * q, gt = pc.gtFactor * q;
        const double fnMag = kn * dn + gn * vn;  // > 0: repulsive
        // tangential overlap: project onto the current tangent plane, then integrate
        const double hn = h[0] * n0 + h[1] * n1 + h[2] * n2;
        double h0 = h[0] - hn * n0 + vt0 * dt;
        double h1 = h[1] - hn * n1 + vt1 * dt;
        double h2 = h[2] - hn * n2 + vt2 * dt;
        double ft0 = -kt * h0 - gt * vt0, ft1 = -kt * h1 - gt * vt1, ft2 = -kt * h2 - gt * vt2;
        const double ft2sum = ft0 * ft0 + ft1 * ft1 + ft2 * ft2;
        const double lim = pc.muS * std::fabs(fnMag);
        if (ft2sum > lim * lim) {  // Coulomb limit, eq. (5)
          const double sc = lim / std::sqrt(ft2sum);
          ft0 *= sc;
          ft1 *= sc;
          ft2 *= sc;
          const double ik = 1.0 / kt;
          h0 = -(ft0 + gt * vt0) * ik;
          h1 = -(ft1 + gt * vt1) * ik;
          h2 = -(ft2 + gt * vt2) * ik;
        }
        h[0] = h0;
        h[1] = h1;
        h[2] = h2;
        const double F0 = -fnMag * n0 + ft0, F1 = -fnMag * n1 + ft1, F2 = -fnMag * n2 + ft2;
        // n x F_t (eq. 6)
        const double c0 = n1 * ft2 - n2 * ft1, c1 = n2 * ft0 - n0 * ft2, c2 = n0 * ft1 - n1 * ft0;
        double mr0 = 0, mr1 = 0, mr2 = 0;
        if (kRolling) {  // eq. (7), constant torque
          double wr0 = wi0 - W[3 * j], wr1 = wi1 - W[3 * j + 1], wr2 = wi2 - W[3 * j + 2];
          const double wn = wr0 * n0 + wr1 * n1 + wr2 * n2;
          wr0 -= wn * n0;
          wr1 -= wn * n1;
          wr2 -= wn * n2;
          const double wm2 = wr0 * wr0 + wr1 * wr1 + wr2 * wr2;
          if (wm2 > 0.0) {
            const double sc = -pc.muR * kn * dn * rStar / std::sqrt(wm2);
            mr0 = sc * wr0;
            mr1 = sc * wr1;
            mr2 = sc * wr2;
          }
        }
        fi0 += F0;
        fi1 += F1;
        fi2 += F2;
        ti0 += ri * c0 + mr0;
        ti1 += ri * c1 + mr1;
        ti2 += ri * c2 + mr2;
        ++ci;
        const double tj0 = rj * c0 - mr0, tj1 = rj * c1 - mr1, tj2 = rj * c2 - mr2;
        if (j < b1) {
          F[3 * j] -= F0;
          F[3 * j + 1] -= F1;
          F[3 * j + 2] -= F2;
          T[3 * j] += tj0;
          T[3 * j + 1] += tj1;
          T[3 * j + 2] += tj2;
          ++cc[j];
        } else {
          def.push_back(Deferred{j, {-F0, -F1, -F2}, {tj0, tj1, tj2}});
        }
        ++contacts;
        maxOv = std::max(maxOv, dn / rs);
      }
      F[3 * i] += fi0;
      F[3 * i + 1] += fi1;
      F[3 * i + 2] += fi2;
      T[3 * i] += ti0;
      T[3 * i + 1] += ti1;
      T[3 * i + 2] += ti2;
      cc[i] += ci;
    }
  }
  // reactions on particles of later ranges, in thread order (deterministic)
  for (int tid = 0; tid < s.nThreads; ++tid)
    for (const Deferred& d : s.deferred[tid]) {
      F[3 * d.j] += d.f[0];
      F[3 * d.j + 1] += d.f[1];
      F[3 * d.j + 2] += d.f[2];
      T[3 * d.j] += d.t[0];
      T[3 * d.j + 1] += d.t[1];
      T[3 * d.j + 2] += d.t[2];
      ++cc[d.j];
    }
  s.stats.contacts = contacts;
  s.stats.maxOverlapRatio = std::max(s.stats.maxOverlapRatio, maxOv);
}

}  // namespace

void SystemImpl::pairForces(double dt) {
  if (size() < 2 || nbrJ.empty()) {
    stats.contacts = 0;
    return;
  }
  const bool single = materials.size() == 1;
  const bool rolling = settings.rollingModel == "constantTorque";
  // the law is chosen here once per step; the loops themselves have no run-time switch per pair
  if (single && rolling)
    pairKernel<true, true>(*this, dt);
  else if (single)
    pairKernel<true, false>(*this, dt);
  else if (rolling)
    pairKernel<false, true>(*this, dt);
  else
    pairKernel<false, false>(*this, dt);
}

double SystemImpl::pairElasticEnergy() const {
  // E = integral of k_n dn d(dn) = 8/15 Y* sqrt(R*) dn^(5/2) per contact
  double e = 0;
  const int n = int(size());
  for (int i = 0; i < n && !nbrStart.empty(); ++i)
    for (int k = nbrStart[i]; k < nbrStart[i + 1]; ++k) {
      const int j = nbrJ[k];
      const double dn = r[i] + r[j] - (x[j] - x[i]).norm();
      if (dn <= 0) continue;
      const double rStar = r[i] * r[j] / (r[i] + r[j]);
      e += 8.0 / 15.0 * pair(mat[i], mat[j]).yStar * std::sqrt(rStar) * std::pow(dn, 2.5);
    }
  return e;
}

}  // namespace dem

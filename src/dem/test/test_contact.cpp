/**
 * @file test_contact.cpp
 * @brief Contact law against known answers: normal impact (restitution, Hertz duration),
 *        oblique impact (sliding and sticking regimes), rolling-friction stopping distance,
 *        momentum conservation, and the implicit drag update.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "TestUtil.hpp"
#include "dem/System.hpp"

using namespace demtest;
using dem::Vec3;

namespace {

struct ImpactResult {
  double restitution;
  double duration;
};

/// Two alumina spheres (or a sphere and a plane) approach at relative normal speed v; `change`,
/// if given, acts on the set-up (the system, the material's index) before the first step.
ImpactResult normalImpact(double e, bool wall, double v, double dt,
                          const std::function<void(dem::System&, int)>& change = nullptr) {
  dem::Settings st;
  st.timeStep = dt;
  st.gravity = Vec3::Zero();
  st.threads = 1;
  dem::System s(st);
  const int m = s.addMaterial(alumina(e, 0.1, 0.0));
  const double r = 0.5 * 3.09e-3;
  if (wall) {
    s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), m, 0.0, "floor");
    s.addParticle(Vec3(0, 0, r + 0.2 * r), Vec3(0, 0, -v), r, m);
  } else {
    s.addParticle(Vec3(0, 0, 0), Vec3(0, 0, 0.5 * v), r, m);
    s.addParticle(Vec3(0, 0, 2.4 * r), Vec3(0, 0, -0.5 * v), r, m);
  }
  if (change) change(s, m);
  auto relV = [&]() {
    return wall ? -s.velocities()[0][2] : s.velocities()[0][2] - s.velocities()[1][2];
  };
  auto gap = [&]() {
    return wall ? s.positions()[0][2] - r
                : std::fabs(s.positions()[1][2] - s.positions()[0][2]) - 2 * r;
  };
  // The contact starts and ends between steps: interpolate the gap linearly for its times.
  double tStart = -1, tEnd = -1, prevGap = gap(), t = 0;
  for (int k = 0; k < 10000000; ++k) {
    s.step();
    t += dt;
    const double g = gap();
    if (tStart < 0 && g < 0) tStart = t - dt * g / (g - prevGap);
    if (tStart >= 0 && g >= 0) {
      tEnd = t - dt * g / (g - prevGap);
      break;
    }
    prevGap = g;
  }
  EXPECT_GT(tEnd, 0) << "the contact never ended";
  return {-relV() / v, tEnd - tStart};
}

}  // namespace

class NormalImpact : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(NormalImpact, RestitutionAndHertzDuration) {
  const double e = std::get<0>(GetParam());
  const bool wall = std::get<1>(GetParam());
  const double r = 0.5 * 3.09e-3, v = 0.5;
  const double m = sphereMass(r, 3586.0);
  const double mStar = wall ? m : 0.5 * m, rStar = wall ? r : 0.5 * r;
  const double tc = hertzContactTime(mStar, rStar, yStar(1e7, 0.3), v);
  const ImpactResult res = normalImpact(e, wall, v, tc / 2000);
  const double expectT = tc * dampedDurationRatio(e);
  RecordProperty("restitution", std::to_string(res.restitution));
  RecordProperty("durationError", std::to_string(res.duration / expectT - 1));
  std::printf(
      "e = %.2f %s: measured e = %.6f (error %.3e), contact %.6e s, Hertz %.6e s "
      "(elastic %.6e s), error %.3e\n",
      e, wall ? "particle-wall" : "particle-particle", res.restitution, res.restitution / e - 1,
      res.duration, expectT, tc, res.duration / expectT - 1);
  EXPECT_NEAR(res.restitution / e, 1.0, 0.01);
  EXPECT_NEAR(res.duration / expectT, 1.0, 0.02);
  if (e >= 0.9) EXPECT_NEAR(res.duration / tc, 1.0, 0.02);  // the elastic Hertz value itself
}

INSTANTIATE_TEST_SUITE_P(Cases, NormalImpact,
                         ::testing::Combine(::testing::Values(0.9, 0.5, 1.0),
                                            ::testing::Values(false, true)));

// A material changed in a set-up that exists (a bed read from a restart): the impact follows
// the new Young's modulus and restitution, against Hertz's duration for the new Y (4x stiffer:
// 4^(-2/5) = 0.574 of the old duration) and the new e.
TEST(MaterialChange, ImpactFollowsTheNewElasticityAndRestitution) {
  const double r = 0.5 * 3.09e-3, v = 0.5;
  const double m = sphereMass(r, 3586.0);
  for (const bool wall : {false, true}) {
    const double mStar = wall ? m : 0.5 * m, rStar = wall ? r : 0.5 * r;
    const double tcOld = hertzContactTime(mStar, rStar, yStar(1e7, 0.3), v);
    const double tcNew = hertzContactTime(mStar, rStar, yStar(4e7, 0.3), v);
    EXPECT_NEAR(tcNew / tcOld, std::pow(4.0, -0.4), 1e-12);
    // the wall's material is the particles' here: the change reaches particle-wall pairs too
    const ImpactResult res = normalImpact(0.9, wall, v, tcNew / 2000, [](dem::System& s, int k) {
      dem::Material mt = s.material(k);
      mt.youngsModulus = 4e7;
      mt.restitution = 0.5;
      s.setMaterialProperties(k, mt);
    });
    const double expectT = tcNew * dampedDurationRatio(0.5);
    std::printf("Y 1e7 -> 4e7, e 0.9 -> 0.5 %s: e = %.6f, contact %.6e s, Hertz %.6e s\n",
                wall ? "particle-wall" : "particle-particle", res.restitution, res.duration,
                expectT);
    EXPECT_NEAR(res.restitution / 0.5, 1.0, 0.01);
    EXPECT_NEAR(res.duration / expectT, 1.0, 0.02);
  }
}

TEST(NormalImpact, SpeedIndependentRestitution) {
  // Table 1 damping (gamma ~ dn^(1/4)) gives the same e at any impact speed.
  const double r = 0.5 * 3.09e-3, m = sphereMass(r, 3586.0);
  for (double v : {0.05, 2.0}) {
    const double tc = hertzContactTime(m, r, yStar(1e7, 0.3), v);
    const ImpactResult res = normalImpact(0.5, true, v, tc / 2000);
    EXPECT_NEAR(res.restitution, 0.5, 0.005) << "v = " << v;
  }
}

namespace {
struct Oblique {
  double vt, w, vn;  // rebound tangential velocity, angular velocity (y), normal velocity
};
Oblique obliqueImpact(double vn, double vt, double e, double muS, double dt) {
  dem::Settings st;
  st.timeStep = dt;
  st.gravity = Vec3::Zero();
  st.threads = 1;
  dem::System s(st);
  const int m = s.addMaterial(alumina(e, muS, 0.0));
  const double r = 0.5 * 3.09e-3;
  s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), m, 0.0, "floor");
  s.addParticle(Vec3(0, 0, r + 1e-6), Vec3(vt, 0, -vn), r, m);
  bool touched = false;
  for (int k = 0; k < 10000000; ++k) {
    s.step();
    const double g = s.positions()[0][2] - r;
    if (g < 0) touched = true;
    if (touched && g > 0) break;
  }
  return {s.velocities()[0][0], s.angularVelocities()[0][1], s.velocities()[0][2]};
}
}  // namespace

TEST(ObliqueImpact, SlidingRegimeMatchesCoulombImpulse) {
  // Gross sliding throughout: tangential impulse = mu (1 + e) m vn, so
  //   vt' = vt - mu (1 + e) vn,   w' = (5/2) mu (1 + e) vn / R   (solid sphere, I = 2/5 m R^2).
  const double r = 0.5 * 3.09e-3, m = sphereMass(r, 3586.0);
  const double vn = 0.5, vt = 2.5, e = 0.9, mu = 0.3;
  const double tc = hertzContactTime(m, r, yStar(1e7, 0.3), vn);
  const Oblique o = obliqueImpact(vn, vt, e, mu, tc / 2000);
  const double vtExp = vt - mu * (1 + e) * vn;
  const double wExp = 2.5 * mu * (1 + e) * vn / r;
  std::printf("sliding: vt' = %.6f (analytical %.6f), w' = %.4f (analytical %.4f), vn' = %.6f\n",
              o.vt, vtExp, o.w, wExp, o.vn);
  EXPECT_NEAR(o.vt / vtExp, 1.0, 0.01);
  EXPECT_NEAR(o.w / wExp, 1.0, 0.01);
  EXPECT_NEAR(o.vn / (e * vn), 1.0, 0.01);
}

namespace {
/// Independent reference for the sticking regime: RK4 of the same sphere-wall Hertz-Mindlin
/// law with no Coulomb limit (mu -> infinity): unknowns dn, its rate, the tangential
/// displacement s of the contact point, the centre velocity u and the spin w.
Oblique stickingReference(double vn0, double vt0, double r, double m, double Y, double nu) {
  const double ys = 1.0 / ((1 - nu * nu) / Y + (1 - nu * nu) / Y);
  const double gs = 1.0 / (2 * (2 - nu) * (1 + nu) / Y + 2 * (2 - nu) * (1 + nu) / Y);
  const double I = 0.4 * m * r * r;
  // state: dn, vn (approach speed), s, u, w ; e = 1 so no damping
  auto rhs = [&](const double* y, double* d) {
    const double dn = std::max(y[0], 0.0);
    const double sq = std::sqrt(r * dn);
    const double fn = 4.0 / 3.0 * ys * sq * dn;
    const double ft = -8.0 * gs * sq * y[2];  // on the sphere along x
    d[0] = y[1];
    d[1] = -fn / m;
    d[2] = y[3] - r * y[4];  // slip velocity of the contact point
    d[3] = ft / m;
    d[4] = -r * ft / I;  // torque about y from the force at the bottom
  };
  double y[5] = {0, vn0, 0, vt0, 0};
  const double tc =
      2.94327 * std::pow(15.0 * m / (16.0 * ys * std::sqrt(r)), 0.4) * std::pow(vn0, -0.2);
  const double h = tc / 200000;
  for (int k = 0; k < 10000000; ++k) {
    double k1[5], k2[5], k3[5], k4[5], z[5];
    rhs(y, k1);
    for (int q = 0; q < 5; ++q) z[q] = y[q] + 0.5 * h * k1[q];
    rhs(z, k2);
    for (int q = 0; q < 5; ++q) z[q] = y[q] + 0.5 * h * k2[q];
    rhs(z, k3);
    for (int q = 0; q < 5; ++q) z[q] = y[q] + h * k3[q];
    rhs(z, k4);
    for (int q = 0; q < 5; ++q) y[q] += h / 6 * (k1[q] + 2 * k2[q] + 2 * k3[q] + k4[q]);
    if (y[0] < 0 && k > 10) break;
  }
  return {y[3], y[4], -y[1]};
}
}  // namespace

TEST(ObliqueImpact, StickingRegime) {
  // Small incidence, mu large: the contact sticks (no gross slip) and the rebound is set by the
  // tangential compliance (Maw, Barber & Fawcett 1976). For the paper's total-form Mindlin
  // spring (f_t = -k_t(dn) delta_t, eq. 4) there is no closed form: the reference is an
  // independent RK4 integration of the same sphere-wall equations (stickingReference). The
  // angular momentum about the contact point is conserved exactly. e = 1: no damping.
  const double r = 0.5 * 3.09e-3, m = sphereMass(r, 3586.0);
  const double vn = 0.5;
  for (double vt : {0.05, 0.25}) {
    const double tc = hertzContactTime(m, r, yStar(1e7, 0.3), vn);
    const Oblique o = obliqueImpact(vn, vt, 1.0, 1e3, tc / 4000);
    const Oblique ref = stickingReference(vn, vt, r, m, 1e7, 0.3);
    const double I = 0.4 * m * r * r;
    const double L0 = m * r * vt, L1 = I * o.w + m * r * o.vt;
    // contact-point tangential velocity, rebound / incident (Maw's psi2 / psi1)
    const double psi = (o.vt - r * o.w) / vt, psiRef = (ref.vt - r * ref.w) / vt;
    std::printf(
        "sticking vt/vn = %.2f: vt' = %.6f (reference %.6f), w' = %.4f (reference "
        "%.4f), contact-point ratio %.5f (reference %.5f), L1/L0 = %.6f\n",
        vt / vn, o.vt, ref.vt, o.w, ref.w, psi, psiRef, L1 / L0);
    EXPECT_NEAR(L1 / L0, 1.0, 0.005);
    EXPECT_NEAR(o.vt / ref.vt, 1.0, 0.005);
    EXPECT_NEAR(psi, psiRef, 0.01);
    EXPECT_NEAR(r * o.w, r * ref.w, 0.005 * vt);
    // not the sliding answer: the contact point's tangential velocity changed by far less
    EXPECT_GT(psi, 0.5);
  }
}

TEST(RollingFriction, StoppingDistanceConstantTorque) {
  // A sphere rolling without slip on a plane, constant resisting torque mu_r F_n R (eq. 7 with
  // the normal force, R* = R for a wall): a = -5/7 mu_r g, stop after s = 7 v0^2 / (10 mu_r g).
  const double r = 0.5 * 3.09e-3, g = 9.81, v0 = 0.1, muR = 0.3;
  dem::Settings st;
  st.timeStep = 1e-5;
  st.threads = 1;
  st.gravity = Vec3(0, 0, -g);
  dem::System s(st);
  const int pm = s.addMaterial(alumina(0.9, 0.5, muR));
  const int wm = s.addMaterial(dem::Material{"floor", 0.0, 1e7, 0.3, 0.9, 0.5, muR});
  s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), wm, 0.0, "floor");
  const double m = sphereMass(r, 3586.0);
  const double ys = 1.0 / (2 * (1 - 0.09) / 1e7);
  const double dn = std::pow(m * g / (4.0 / 3.0 * ys * std::sqrt(r)), 2.0 / 3.0);
  s.addParticle(Vec3(0, 0, r - dn), Vec3::Zero(), r, pm);
  s.advance(0.05);  // come to rest on the floor first
  s.mutableVelocities()[0] = Vec3(v0, 0, 0);
  s.mutableAngularVelocities()[0] = Vec3(0, v0 / r, 0);
  const double x0 = s.positions()[0][0];
  double xStop = -1;
  for (int k = 0; k < 1000000; ++k) {
    s.step();
    if (s.velocities()[0][0] <= 0) {
      xStop = s.positions()[0][0] - x0;
      break;
    }
  }
  const double expect = 7 * v0 * v0 / (10 * muR * g);
  std::printf("rolling: stop after %.6f m, constant-torque model %.6f m, error %.3e\n", xStop,
              expect, xStop / expect - 1);
  EXPECT_NEAR(xStop / expect, 1.0, 0.02);
}

TEST(MomentumConservation, PairContactsToRoundOff) {
  dem::Settings st;
  st.timeStep = 1e-5;
  st.gravity = Vec3::Zero();
  st.threads = envThreads(2);
  dem::System s(st);
  const int m = s.addMaterial(alumina(0.7, 0.3, 0.2));
  const double r = 0.5 * 3.09e-3;
  // a tight cluster of 27 spheres with random velocities and spins: many frictional contacts
  unsigned seed = 1;
  auto rnd = [&]() {
    seed = seed * 1103515245u + 12345u;
    return double((seed >> 8) & 0xffff) / 65535.0 - 0.5;
  };
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c)
        s.addParticle(Vec3(a, b, c) * 2.02 * r + Vec3(rnd(), rnd(), rnd()) * 0.02 * r,
                      Vec3(rnd(), rnd(), rnd()) * 0.4, r, m);
  for (auto& w : s.mutableAngularVelocities()) w = Vec3(rnd(), rnd(), rnd()) * 200.0;
  auto momentum = [&]() {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) p += s.masses()[i] * s.velocities()[i];
    return p;
  };
  const Vec3 p0 = momentum();
  double scale = 0;
  for (std::size_t i = 0; i < s.size(); ++i) scale += s.masses()[i] * s.velocities()[i].norm();
  std::size_t maxContacts = 0;
  for (int k = 0; k < 2000; ++k) {
    s.step();
    maxContacts = std::max(maxContacts, s.stats().contacts);
  }
  const double err = (momentum() - p0).norm() / scale;
  std::printf("momentum: relative change %.3e after 2000 steps, up to %zu contacts\n", err,
              maxContacts);
  EXPECT_GT(maxContacts, 10u);
  EXPECT_LT(err, 1e-13);
}

TEST(ImplicitDrag, RelaxesToFluidVelocityExponentially) {
  // Only drag: m dv/dt = beta (u - v)  =>  v(t) = u + (v0 - u) exp(-beta t / m).
  for (double ratio : {0.01, 1.0, 1000.0}) {  // beta dt / m
    dem::Settings st;
    st.timeStep = 1e-5;
    st.gravity = Vec3::Zero();
    st.threads = 1;
    dem::System s(st);
    const int mt = s.addMaterial(alumina());
    const double r = 1e-3;
    s.addParticle(Vec3::Zero(), Vec3(1, 0, 0), r, mt);
    const double m = s.masses()[0];
    const double beta = ratio * m / st.timeStep;
    const Vec3 u(0.2, -0.1, 0.3);
    s.dragCoefficients()[0] = beta;
    s.fluidVelocities()[0] = u;
    const Vec3 v0(1, 0, 0);
    double maxErr = 0;
    for (int n = 1; n <= 50; ++n) {
      s.advance(1e-5);
      const double tt = n * 1e-5;
      const Vec3 exact = u + (v0 - u) * std::exp(-beta * tt / m);
      maxErr = std::max(maxErr, (s.velocities()[0] - exact).norm());
      ASSERT_TRUE(s.velocities()[0].allFinite());
    }
    // the mean drag force over the last advance equals m dv / dt
    std::printf("drag beta dt/m = %g: max |v - exact| = %.3e m/s\n", ratio, maxErr);
    EXPECT_LT(maxErr, 1e-12);
  }
}

TEST(ImplicitDrag, MeanDragForceBalancesMomentum) {
  dem::Settings st;
  st.timeStep = 1e-5;
  st.threads = 1;
  dem::System s(st);
  const int mt = s.addMaterial(alumina());
  s.addParticle(Vec3::Zero(), Vec3::Zero(), 1e-3, mt);
  const double m = s.masses()[0];
  s.dragCoefficients()[0] = 50 * m / st.timeStep;
  s.fluidVelocities()[0] = Vec3(0, 0, 0.1);
  const Vec3 v0 = s.velocities()[0];
  s.advance(1e-3);
  const Vec3 dp = m * (s.velocities()[0] - v0);
  const Vec3 impulse = (s.dragForces()[0] + m * st.gravity) * 1e-3;
  EXPECT_LT((dp - impulse).norm(), 1e-15 + 1e-12 * dp.norm());
}

// The peak overlap of an elastic head-on impact against Hertz theory: the kinetic energy of
// the relative motion, m* v^2 / 2, is stored at the deepest point as the elastic energy of
// F = 4/3 Y* sqrt(R*) delta^(3/2), i.e. 8/15 Y* sqrt(R*) delta^(5/2), so
// delta_max = (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5) (Johnson, Contact Mechanics, sec. 11.1).
// After the particles separate the last step's overlap is gone; the peak keeps it until reset.
TEST(PeakOverlap, ElasticImpactMatchesHertz) {
  const double r = 0.5 * 3.09e-3, v = 0.5;
  const double m = sphereMass(r, 3586.0), mStar = 0.5 * m, rStar = 0.5 * r;
  const double yS = yStar(1e7, 0.3);
  const double tc = hertzContactTime(mStar, rStar, yS, v);
  dem::Settings st;
  st.timeStep = tc / 2000;
  st.gravity = Vec3::Zero();
  st.threads = 1;
  dem::System s(st);
  const int mat = s.addMaterial(alumina(1.0, 0.1, 0.0));
  s.addParticle(Vec3(0, 0, 0), Vec3(0, 0, 0.5 * v), r, mat);
  s.addParticle(Vec3(0, 0, 2.4 * r), Vec3(0, 0, -0.5 * v), r, mat);
  EXPECT_EQ(s.peakOverlapRatio(true), 0.0);
  // until well after the contact (it starts after 0.4 r / v and lasts tc)
  const int steps = int((0.4 * r / v + 2 * tc) / st.timeStep);
  for (int k = 0; k < steps; ++k) s.step();
  const double deltaMax = std::pow(15 * mStar * v * v / (16 * yS * std::sqrt(rStar)), 0.4);
  const double peak = s.peakOverlapRatio(false);
  std::printf("peak overlap / d: %.6e, Hertz %.6e (error %.2e); last step %.3e\n", peak,
              deltaMax / (2 * r), peak / (deltaMax / (2 * r)) - 1, s.stats().maxOverlapRatio);
  EXPECT_NEAR(peak / (deltaMax / (2 * r)), 1.0, 1e-3);
  EXPECT_LE(s.stats().maxOverlapRatio, 0.0);  // separated: the last step has no overlap
  EXPECT_EQ(s.peakOverlapRatio(true), peak);  // reading without reset kept it
  EXPECT_EQ(s.peakOverlapRatio(false), 0.0);  // the reset cleared it
}

/// The contact loop's two paths (ContactForce.cpp: pack the candidates that may touch, or run
/// the law on every candidate) are one law: from the same state (a restart) of a dense
/// frictional gas with rolling friction (~1 contact per particle, sticking and sliding) and of
/// the same spheres settled into a packed layer, the forces agree to 1e-12 of the largest after
/// one step, and the states after 2,000 steps (0.02 s) to round-off amplified by the contacts.
TEST(ContactLoop, PackedAndUnpackedPathsGiveTheSameForces) {
  dem::Settings st;
  st.timeStep = 1e-5;
  st.gravity = Vec3(0, 0, -9.81);
  st.threads = envThreads(1);
  dem::System s(st);
  const int m = s.addMaterial(alumina(0.9, 0.3, 0.2));
  const double L = 0.03, r = 0.5 * 3.09e-3;
  const Vec3 n[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int a = 0; a < 3; ++a) {
    s.addPlaneWall(Vec3::Zero(), n[a], m, 0, "lo" + std::to_string(a));
    s.addPlaneWall(L * n[a], -n[a], m, 0, "hi" + std::to_string(a));
  }
  // 400 spheres on a jittered lattice (spacing 1.03 d), random velocities up to 0.3 m/s
  std::uint64_t q = 7;
  auto uni = [&]() {
    q = q * 6364136223846793005ull + 1442695040888963407ull;
    return double(q >> 11) / 9007199254740992.0 - 0.5;
  };
  const double a0 = 1.03 * 2 * r;
  for (int k = 0; k < 400; ++k) {
    const Vec3 c(a0 * (0.6 + k % 9), a0 * (0.6 + (k / 9) % 9), a0 * (0.6 + k / 81));
    s.addParticle(c + 0.02 * r * Vec3(uni(), uni(), uni()), 0.6 * Vec3(uni(), uni(), uni()), r,
                  m);
  }
  s.advance(5e-3);  // a gas of collisions
  const std::string gas = ::testing::TempDir() + "contactLoop_gas.restart";
  s.writeRestart(gas);
  s.advance(0.2);  // fallen and settled: a packed layer
  const std::string bed = ::testing::TempDir() + "contactLoop_bed.restart";
  s.writeRestart(bed);
  for (const std::string& file : {gas, bed}) {
    dem::System packed = dem::System::readRestart(file),
                unpacked = dem::System::readRestart(file);
    packed.setContactPacking("always");
    unpacked.setContactPacking("never");
    packed.advance(1e-5);
    unpacked.advance(1e-5);
    ASSERT_EQ(packed.stats().contacts, unpacked.stats().contacts) << file;
    EXPECT_GT(packed.stats().contacts, file == bed ? 600u : 50u) << file;
    double fMax = 0, dF = 0;
    for (std::size_t i = 0; i < packed.size(); ++i) {
      fMax = std::max(fMax, packed.forces()[i].norm());
      dF = std::max(dF, (packed.forces()[i] - unpacked.forces()[i]).norm());
    }
    std::printf("%s: %zu contacts, largest force %.3e N, largest difference %.3e N\n",
                file == bed ? "settled" : "gas", packed.stats().contacts, fMax, dF);
    EXPECT_LE(dF, 1e-12 * fMax) << file;
    packed.advance(2000 * 1e-5);
    unpacked.advance(2000 * 1e-5);
    double dx = 0;
    for (std::size_t i = 0; i < packed.size(); ++i)
      dx = std::max(dx, (packed.positions()[i] - unpacked.positions()[i]).norm());
    std::printf("  largest position difference after 2,000 more steps %.3e m\n", dx);
    // a packed layer near rest amplifies round-off through its sticking/sliding thresholds
    // (1.4e-7 m here); a lost history or contact would move spheres by ~F t^2 / m ~ 1e-4 m
    EXPECT_LT(dx, file == bed ? 1e-6 : 1e-9) << file;
  }
}

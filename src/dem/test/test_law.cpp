/**
 * @file test_law.cpp
 * @brief The contact law is written once (law::hertzMindlin, ContactLaw.hpp, the walls use it):
 *        the vectorised block kernel of the particle pairs must give the same force, torques
 *        and tangential history contact by contact, on both of its paths (one radius and
 *        material; per-pair constants), with and without rolling friction, sticking and
 *        sliding, touching and not.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ContactLaw.hpp"

using dem::Vec3;

namespace {

struct Contacts {
  int n = 0;
  std::vector<double> x, v, w, h, constants, ri, rj, mStar;
  std::vector<int> ci, cj;
};

/// n random contacts between particles 2c and 2c + 1: overlaps up to 2 % of R_i + R_j (one in
/// eight apart); every other contact fast (relative speeds up to 1 m/s, spins up to 300 rad/s,
/// stored tangential overlaps up to 20 um: mostly sliding), the others 100 times slower (mostly
/// sticking); alumina-like constants (Table 1 factors
/// of Y = 10 MPa, nu = 0.3, e ~ 0.9, mu_s 0.1, mu_r 0.2) varied per contact unless uniform.
Contacts makeContacts(int n, bool uniform, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  Contacts c;
  c.n = n;
  const double rho = 3586;
  for (int k = 0; k < n; ++k) {
    const double ri = uniform ? 1.545e-3 : 1e-3 * (1 + P(rng));
    const double rj = uniform ? 1.545e-3 : 1e-3 * (1 + P(rng));
    Vec3 nrm(U(rng), U(rng), U(rng));
    nrm.normalize();
    const bool apart = (k % 8) == 7;
    const double dist = (ri + rj) * (apart ? 1.0 + 0.1 * P(rng) : 1.0 - 0.02 * P(rng));
    const Vec3 xi(0.1 * U(rng), 0.1 * U(rng), 0.5 + 0.1 * U(rng));
    const Vec3 xj = xi + dist * nrm;
    for (const Vec3* p : {&xi, &xj})
      for (int a = 0; a < 3; ++a) c.x.push_back((*p)[a]);
    // every other contact slow (mostly sticking), the others fast (mostly sliding)
    const double s = (k % 2) ? 1.0 : 0.01;
    for (int q = 0; q < 2; ++q)
      for (int a = 0; a < 3; ++a) {
        c.v.push_back(0.5 * s * U(rng));
        c.w.push_back(150.0 * s * U(rng));
      }
    for (int a = 0; a < 3; ++a) c.h.push_back(2e-5 * s * U(rng) * P(rng));
    const double f = uniform ? 1.0 : 0.7 + 0.6 * P(rng);
    const double consts[6] = {7.33e6 * f, 9.05e6 * f, 2.1e2 * f, 3.6e2 * f, 0.1 * f, 0.2 * f};
    c.constants.insert(c.constants.end(), consts, consts + 6);
    c.ri.push_back(ri);
    c.rj.push_back(rj);
    const double mi = rho * 4.0 / 3.0 * M_PI * ri * ri * ri, mj = rho * 4.0 / 3.0 * M_PI * rj * rj * rj;
    c.mStar.push_back(mi * mj / (mi + mj));
    c.ci.push_back(2 * k);
    c.cj.push_back(2 * k + 1);
  }
  return c;
}

Vec3 at(const std::vector<double>& a, int i) { return Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); }

void compare(bool uniform, bool rolling) {
  const int n = 300;  // several blocks of 64 and a partial one
  const double dt = 1e-5;
  const Contacts c = makeContacts(n, uniform, uniform ? 11 : 12);
  std::vector<double> f(3 * n), ti(3 * n), tj(3 * n), hn(3 * n), touch(n);
  dem::evaluateContactBlock(n, dt, c.x.data(), c.v.data(), c.w.data(), c.ci.data(), c.cj.data(),
                            c.h.data(), c.constants.data(), c.ri.data(), c.rj.data(),
                            c.mStar.data(), uniform, rolling, f.data(), ti.data(), tj.data(),
                            hn.data(), touch.data());
  int touching = 0, sliding = 0;
  for (int k = 0; k < n; ++k) {
    const int i = c.ci[k], j = c.cj[k];
    const Vec3 d = at(c.x, j) - at(c.x, i);
    const double dist = d.norm();
    const double ri = c.ri[k], rj = c.rj[k];
    const double dn = ri + rj - dist;
    if (!(dn > 0)) {
      EXPECT_EQ(touch[k], 0.0) << "contact " << k;
      EXPECT_EQ(at(f, k).norm() + at(ti, k).norm() + at(tj, k).norm() + at(hn, k).norm(), 0.0)
          << "a contact that does not touch must give exact zeros (contact " << k << ")";
      continue;
    }
    ++touching;
    EXPECT_EQ(touch[k], 1.0) << "contact " << k;
    const Vec3 nrm = d / dist;
    const Vec3 u = at(c.v, i) - at(c.v, j) + (ri * at(c.w, i) + rj * at(c.w, j)).cross(nrm);
    const double* k6 = &c.constants[6 * k];
    const dem::law::ContactResult r = dem::law::hertzMindlin(
        k6[0], k6[1], k6[2], k6[3], k6[4], k6[5], ri * rj / (ri + rj), c.mStar[k], ri, rj, dn,
        nrm, u, at(c.w, i) - at(c.w, j), at(c.h, k), dt, rolling);
    sliding += r.sliding;
    const double fs = r.force.norm(), ts = r.torqueI.norm() + r.torqueJ.norm(),
                 hs = r.history.norm();
    EXPECT_LE((at(f, k) - r.force).norm(), 1e-12 * fs) << "force, contact " << k;
    EXPECT_LE((at(ti, k) - r.torqueI).norm(), 1e-12 * ts) << "torque on i, contact " << k;
    EXPECT_LE((at(tj, k) - r.torqueJ).norm(), 1e-12 * ts) << "torque on j, contact " << k;
    EXPECT_LE((at(hn, k) - r.history).norm(), 1e-12 * hs) << "history, contact " << k;
  }
  // both regimes of the Coulomb limit and both outcomes of the touch test were exercised
  EXPECT_GT(touching, n / 2);
  EXPECT_LT(touching, n);
  EXPECT_GT(sliding, 20);
  EXPECT_LT(sliding, touching - 20);
}

}  // namespace

TEST(ContactLaw, BlockKernelEqualsScalarLawPerPair) { compare(false, true); }
TEST(ContactLaw, BlockKernelEqualsScalarLawPerPairNoRolling) { compare(false, false); }
TEST(ContactLaw, BlockKernelEqualsScalarLawUniform) { compare(true, true); }
TEST(ContactLaw, BlockKernelEqualsScalarLawUniformNoRolling) { compare(true, false); }

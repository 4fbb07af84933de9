/**
 * @file test_energy.cpp
 * @brief Energy conservation of a dense, elastic (e = 1), frictionless granular gas in a closed
 *        box: kinetic + Hertz elastic energy drifts less than 0.1% over 1e5 steps.
 */
#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.hpp"
#include "dem/Insertion.hpp"

using namespace demtest;
using dem::Vec3;

TEST(EnergyConservation, DenseElasticFrictionlessGas) {
  dem::Settings st;
  st.timeStep = 1e-5;  // ~0.06 t_R of the paper's alumina, as in the paper
  st.gravity = Vec3::Zero();
  st.threads = envThreads(1);
  st.rollingModel = "none";
  dem::System s(st);
  const int m = s.addMaterial(dem::Material{"elastic", 3586.0, 1e7, 0.3, 1.0, 0.0, 0.0});
  const double L = 0.03, r = 0.5 * 3.09e-3;
  s.addPlaneWall(Vec3(0, 0, 0), Vec3::UnitX(), m, 0, "x0");
  s.addPlaneWall(Vec3(L, 0, 0), -Vec3::UnitX(), m, 0, "x1");
  s.addPlaneWall(Vec3(0, 0, 0), Vec3::UnitY(), m, 0, "y0");
  s.addPlaneWall(Vec3(0, L, 0), -Vec3::UnitY(), m, 0, "y1");
  s.addPlaneWall(Vec3(0, 0, 0), Vec3::UnitZ(), m, 0, "z0");
  s.addPlaneWall(Vec3(0, 0, L), -Vec3::UnitZ(), m, 0, "z1");
  dem::BoxRegion box{Vec3::Zero(), Vec3::Constant(L)};
  // 400 spheres in 27 cm3: solid fraction 0.23, a dense gas with ~1 contact/particle at a time
  dem::insertParticles(s, box, 400, r, m, 42);
  std::uint64_t q = 99;
  for (auto& v : s.mutableVelocities()) {
    for (int d = 0; d < 3; ++d) {
      q = q * 6364136223846793005ull + 1442695040888963407ull;
      v[d] = (double(q >> 11) / 9007199254740992.0 - 0.5) * 1.0;
    }
  }
  auto energy = [&]() { return s.kineticEnergy() + s.elasticEnergy(); };
  s.advance(1e-5);
  const double e0 = energy();
  double maxDrift = 0;
  std::size_t contacts = 0;
  for (int k = 0; k < 100; ++k) {
    s.advance(1000 * 1e-5);
    contacts += s.stats().contacts + s.stats().wallContacts;
    maxDrift = std::max(maxDrift, std::fabs(energy() / e0 - 1));
  }
  std::printf(
      "energy: max |E/E0 - 1| = %.3e over 1e5 steps (%zu particles, %.2f contacts/p "
      "sampled, %llu rebuilds)\n",
      maxDrift, s.size(), double(contacts) / 100 / s.size(),
      (unsigned long long)s.stats().neighbourRebuilds);
  EXPECT_GT(contacts, 100u);
  EXPECT_LT(maxDrift, 1e-3);
}

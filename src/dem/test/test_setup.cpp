/**
 * @file test_setup.cpp
 * @brief Several materials and polydisperse radii (Table 1 mixing rules), bounded planes,
 *        settling, and the demPackBed tool end to end.
 */
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "TestUtil.hpp"
#include "dem/Insertion.hpp"
#include "dem/PackBed.hpp"

#ifndef DEM_PACKBED_EXE
#define DEM_PACKBED_EXE "demPackBed"
#endif

using namespace demtest;
using dem::Vec3;

TEST(Mixing, TwoMaterialsTwoSizesHertzImpact) {
  // glass-like sphere (r 2 mm) on a soft sphere (r 1 mm): Y*, R*, m* from the Table 1 rules
  dem::Settings st;
  st.gravity = Vec3::Zero();
  st.threads = 1;
  const dem::Material A{"hard", 2500, 5e7, 0.25, 0.8, 0.1, 0.0};
  const dem::Material B{"soft", 1000, 1e7, 0.45, 0.6, 0.1, 0.0};
  const double ra = 2e-3, rb = 1e-3, v = 0.4;
  const double ma = sphereMass(ra, 2500), mb = sphereMass(rb, 1000);
  const double mStar = ma * mb / (ma + mb), rStar = ra * rb / (ra + rb);
  const double ys = 1.0 / ((1 - 0.25 * 0.25) / 5e7 + (1 - 0.45 * 0.45) / 1e7);
  const double tc =
      2.94327 * std::pow(15 * mStar / (16 * ys * std::sqrt(rStar)), 0.4) * std::pow(v, -0.2);
  for (int override = 0; override < 2; ++override) {
    st.timeStep = tc / 2000;
    dem::System s(st);
    const int a = s.addMaterial(A), b = s.addMaterial(B);
    if (override) s.setPairProperties(a, b, 1.0, 0.0, 0.0);
    s.addParticle(Vec3(0, 0, 0), Vec3(0, 0, v), ra, a);
    s.addParticle(Vec3(0, 0, ra + rb + 1e-6), Vec3::Zero(), rb, b);
    bool touched = false;
    double t0 = -1, t1 = -1, t = 0;
    for (int k = 0; k < 100000; ++k) {
      s.step();
      t += st.timeStep;
      const double gap = s.positions()[1][2] - s.positions()[0][2] - ra - rb;
      if (gap < 0 && !touched) {
        touched = true;
        t0 = t;
      }
      if (touched && gap > 0) {
        t1 = t;
        break;
      }
    }
    const double e = (s.velocities()[1][2] - s.velocities()[0][2]) / v;
    const double eExpect = override ? 1.0 : 0.6;  // the lower of the two unless overridden
    const double tExpect = tc * dampedDurationRatio(override ? 1.0 : 0.5) * (override ? 1.0 : 1.0);
    std::printf("mixed pair: e = %.5f (expected %.2f), contact %.4e s (elastic Hertz %.4e s)\n", e,
                eExpect, t1 - t0, tc);
    EXPECT_NEAR(e, eExpect, 0.01 * eExpect);
    if (override) EXPECT_NEAR((t1 - t0) / tExpect, 1.0, 0.01);
    // momentum of the pair is conserved
    EXPECT_NEAR(ma * s.velocities()[0][2] + mb * s.velocities()[1][2], ma * v, 1e-12 * ma * v);
  }
}

TEST(Mixing, PolydisperseTwoMaterialBedSettles) {
  dem::Settings st;
  st.timeStep = 1e-5;
  st.threads = envThreads(1);
  dem::System s(st);
  const int a = s.addMaterial(alumina());
  const int b = s.addMaterial(dem::Material{"alginate", 1029, 1e7, 0.3, 0.9, 0.1, 0.2});
  s.addCylinderWall(0, 0, 0.015, 0, 0.2, a);
  s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), a);
  dem::CylinderRegion reg{0, 0, 0.015, 0, 0.08};
  dem::insertParticles(s, reg, 300, 1.545e-3, a, 1);
  dem::insertParticles(s, reg, 300, 1.0e-3, b, 2);
  dem::SettleOptions o;
  o.maxTime = 3.0;
  o.dampingTime = 0.02;
  const double t = dem::settle(s, o);
  std::printf("polydisperse bed: settled in %.3f s, KE %.3e J, %zu contacts\n", t,
              s.kineticEnergy(), s.stats().contacts);
  EXPECT_LT(t, 3.0) << "did not come to rest";
  EXPECT_GT(s.stats().contacts, s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_LT(std::hypot(s.positions()[i][0], s.positions()[i][1]), 0.015);
    ASSERT_GT(s.positions()[i][2], 0.0);
  }
  // the drag arrays used for the damping are restored
  for (double beta : s.dragCoefficients()) ASSERT_EQ(beta, 0.0);
}

TEST(Walls, BoundedPlaneOnlyInsideItsExtent) {
  dem::Settings st;
  st.threads = 1;
  dem::System s(st);
  const int m = s.addMaterial(alumina());
  s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), m, 0.01, "shelf");  // a 2 cm wide shelf
  s.addParticle(Vec3(0, 0, 0.005), Vec3::Zero(), 1e-3, m);        // above the shelf
  s.addParticle(Vec3(0.05, 0, 0.005), Vec3::Zero(), 1e-3, m);     // beside it
  s.advance(0.2);
  EXPECT_GT(s.positions()[0][2], 0.0) << "the particle on the shelf fell through";
  EXPECT_LT(s.positions()[1][2], -0.1) << "the particle beside the shelf was held";
}

TEST(PackTool, WritesARestartThatLoads) {
  const std::string dir = ::testing::TempDir();
  const std::string in = dir + "tiny.pack", out = dir + "tiny.restart", vtp = dir + "tiny.vtp";
  std::ofstream(in) << "# tiny bed above a floating wall at z = 0.1\n"
                       "cylinderDiameter 0.02\ncylinderHeight 0.3\nfloorZ 0.1\n"
                       "particleDiameter 0.00309\ndensity 3586\ncount 150\n"
                       "wallRestitution 0.2\nwallRollingFriction 0.3\n"
                       "timeStep 2.5e-5\nrunTimeStep 1e-5\nfallTime 0.15\nsettleTime 0.1\n"
                       "relaxTime 0.01\nthreads 1\nseed 3\noutput "
                    << out << "\nvtp " << vtp << "\n";
  const std::string cmd = std::string(DEM_PACKBED_EXE) + " " + in + " > " + dir + "tiny.log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  dem::System s = dem::System::readRestart(out);
  EXPECT_EQ(s.size(), 150u);
  EXPECT_EQ(s.wallCount(), 3);
  EXPECT_DOUBLE_EQ(s.timeStep(), 1e-5);
  EXPECT_EQ(s.materialIndex("wall"), 1);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_GT(s.positions()[i][2], 0.1);
    EXPECT_LT(s.positions()[i][2], 0.13);
  }
  EXPECT_TRUE(std::ifstream(vtp).good());
  // the loaded bed is at rest and stays so
  s.advance(0.01);
  EXPECT_LT(s.kineticEnergy() / s.size(), 1e-8);
  // a missing required key is named
  std::ofstream(in) << "particleDiameter 0.003\ndensity 1000\noutput x\n";
  const int rc =
      std::system((std::string(DEM_PACKBED_EXE) + " " + in + " 2> " + dir + "tiny.err").c_str());
  EXPECT_NE(rc, 0);
  std::ifstream err(dir + "tiny.err");
  std::string msg((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(msg.find("count"), std::string::npos) << msg;
}

TEST(Memory, HeldBytesCountsTheParticleArraysAndTheNeighbourList) {
  // a cubic lattice of touching spheres: the held bytes are at least the per-particle arrays
  // (18 Vec3/double/int64 arrays: >= 8 bytes each per particle) and grow by at least the
  // neighbour list's entries (an int and a Vec3 history each) once it is built
  dem::Settings st;
  st.gravity = Vec3::Zero();
  st.threads = 1;
  st.timeStep = 1e-6;
  dem::System s(st);
  const int mat = s.addMaterial(dem::Material{"glass", 2500, 1e7, 0.3, 0.5, 0.3, 0.0});
  const double r = 1e-3;
  const int n = 12;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        s.addParticle(Vec3(2 * r * i, 2 * r * j, 2 * r * k), Vec3::Zero(), r, mat);
  const std::size_t N = s.size(), before = s.heldBytes();
  EXPECT_GE(before, N * 18 * 8);
  s.step();
  const std::size_t after = s.heldBytes();
  // each particle has at least 3 lattice neighbours with j > i away from the faces
  const std::size_t pairs = 3 * (n - 1) * n * n;
  EXPECT_GE(after, before + pairs * (sizeof(int) + sizeof(Vec3)));
  std::printf("held bytes: %zu with %zu particles, %zu after the first list build\n", before, N,
              after);
  // steady: more steps with the same contacts reserve nothing more
  for (int k = 0; k < 20; ++k) s.step();
  EXPECT_EQ(s.heldBytes(), after);
}

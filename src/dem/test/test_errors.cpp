/**
 * @file test_errors.cpp
 * @brief Bad input stops with an Error whose message names the problem; STL walls work.
 */
#include <gtest/gtest.h>

#include <fstream>

#include "TestUtil.hpp"
#include "dem/Insertion.hpp"
#include "dem/PackBed.hpp"

using namespace demtest;
using dem::Vec3;

namespace {
dem::Settings quiet() {
  dem::Settings s;
  s.threads = 1;
  return s;
}
}  // namespace

TEST(Errors, NegativeRadius) {
  dem::System s(quiet());
  const int m = s.addMaterial(alumina());
  expectError([&] { s.addParticle(Vec3::Zero(), Vec3::Zero(), -1e-3, m); }, {"radius", "> 0"});
  expectError(
      [&] {
        dem::insertParticles(s, dem::BoxRegion{Vec3::Zero(), Vec3::Ones()}, 3, -1e-3, m, 1);
      },
      {"radius"});
}

TEST(Errors, InsertionCannotFit) {
  dem::System s(quiet());
  const int m = s.addMaterial(alumina());
  // 1000 spheres of d = 3.09 mm cannot fit in a 1 cm cube
  expectError(
      [&] {
        dem::insertParticles(s, dem::BoxRegion{Vec3::Zero(), Vec3::Constant(0.01)}, 1000, 1.545e-3,
                             m, 1);
      },
      {"n = 1000", "capacity"});
  // the capacity bound is sharp enough: near it random insertion really fails
  expectError(
      [&] {
        dem::insertParticles(s, dem::CylinderRegion{0, 0, 0.01, 0, 0.02}, 150, 1.545e-3, m, 1);
      },
      {"n = 150", "only", "capacity"});
  EXPECT_EQ(s.size(), 0u) << "a failed insertion must not leave particles behind";
}

TEST(Errors, UnknownMaterial) {
  dem::System s(quiet());
  s.addMaterial(alumina());
  expectError([&] { s.materialIndex("glass"); }, {"unknown material 'glass'", "alumina"});
  expectError([&] { s.addParticle(Vec3::Zero(), Vec3::Zero(), 1e-3, 3); }, {"unknown material"});
  expectError([&] { s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), 7); }, {"unknown material"});
}

TEST(Errors, UnknownSettingsChoices) {
  for (const char* field : {"contactModel", "rollingModel", "contactPacking"}) {
    dem::Settings st = quiet();
    if (std::string(field) == "contactModel") st.contactModel = "linear";
    if (std::string(field) == "rollingModel") st.rollingModel = "linear";
    if (std::string(field) == "contactPacking") st.contactPacking = "linear";
    expectError([&] { dem::System s(st); }, {field, "'linear'", "unknown"});
  }
}

TEST(Errors, TimeStepTooLarge) {
  dem::Settings st = quiet();
  st.timeStep = 1e-4;  // t_R of alumina d = 3.09 mm is 1.6e-4 s; safe fraction 0.35
  dem::System s(st);
  const int m = s.addMaterial(alumina());
  s.addParticle(Vec3::Zero(), Vec3::Zero(), 0.5 * 3.09e-3, m);
  const double tr = s.rayleighTime();
  EXPECT_NEAR(tr, 1.601e-4, 0.002e-4);  // reference/lsfb_reference.py
  expectError([&] { s.advance(1e-3); }, {"too large", "Rayleigh time", "largest safe dt"});
  expectError([&] { s.setTimeStep(1e-4); }, {"too large", "Rayleigh"});
  s.setTimeStep(1e-5);
  EXPECT_NO_THROW(s.advance(1e-4));
  expectError([&] { s.advance(1.5e-5); }, {"integer multiple"});
}

TEST(Errors, RayleighFractionLiftsTheGuard) {
  // a time-step scan goes past the guard on purpose: setRayleighFraction lifts it, and a
  // fraction below the current dt's is refused and leaves the guard as it was
  dem::System s(quiet());
  const int m = s.addMaterial(alumina());
  s.addParticle(Vec3::Zero(), Vec3::Zero(), 0.5 * 3.09e-3, m);
  expectError([&] { s.setTimeStep(2e-4); }, {"too large"});
  s.setRayleighFraction(10);
  EXPECT_NO_THROW(s.setTimeStep(2e-4));  // 1.25 t_R
  EXPECT_NO_THROW(s.advance(2e-3));
  expectError([&] { s.setRayleighFraction(0.35); }, {"too large", "Rayleigh"});
  EXPECT_DOUBLE_EQ(s.settings().rayleighFraction, 10);
  expectError([&] { s.setRayleighFraction(0); }, {"rayleighFraction must be > 0"});
  s.setTimeStep(1e-5);
  s.setRayleighFraction(0.35);
  EXPECT_DOUBLE_EQ(s.maxSafeTimeStep(), 0.35 * s.rayleighTime());
}

TEST(Errors, BlowUpIsAnErrorNotACrash) {
  // 27 particles overlapping by 20 % of d, integrated at 20 t_R (the guard lifted): the
  // contacts throw them apart by far more than a diameter in one step.  The DEM stops with an
  // error naming a particle, dt/t_R and the overlap, not a floating-point trap in the binning.
  dem::System s(quiet());
  const int m = s.addMaterial(alumina());
  const double d = 3.09e-3;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) s.addParticle(0.8 * d * Vec3(i, j, k), Vec3::Zero(), 0.5 * d, m);
  s.setRayleighFraction(100);
  s.setTimeStep(20 * s.rayleighTime());
  expectError([&] { s.advance(100 * s.settings().timeStep); },
              {"the DEM blew up", "particle id", "of the Rayleigh time", "overlap", "smaller time step"});
}

TEST(Errors, ParticleOutsideWalls) {
  dem::System s(quiet());
  const int m = s.addMaterial(alumina());
  s.addCylinderWall(0, 0, 0.05, 0, 1.1, m, "column");
  s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), m, 0, "floor");
  s.addParticle(Vec3(0, 0, 0.01), Vec3::Zero(), 1e-3, m);
  EXPECT_NO_THROW(s.checkSetUp());
  s.addParticle(Vec3(0.2, 0, 0.01), Vec3::Zero(), 1e-3, m);
  expectError([&] { s.advance(1e-5); }, {"outside", "column", "id 1"});
  dem::System t(quiet());
  const int mt = t.addMaterial(alumina());
  t.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), mt, 0, "floor");
  t.addParticle(Vec3(0, 0, -0.01), Vec3::Zero(), 1e-3, mt);
  expectError([&] { t.checkSetUp(); }, {"outside", "floor"});
}

TEST(Errors, BadMaterialAndPackInput) {
  dem::System s(quiet());
  expectError([&] { s.addMaterial(dem::Material{"x", 1000, -1, 0.3, 0.9, 0.1, 0.1}); }, {"Young"});
  expectError(
      [&] {
        s.addMaterial(dem::Material{"x", 1000, 1e7, 0.3, 1.5, 0.1, 0.1});
      },
      {"restitution"});
  const std::string p = ::testing::TempDir() + "bad.pack";
  std::ofstream(p) << "particleDiameter 0.003\ndensity 1000\ncount 10\nouput x\n";
  expectError([&] { dem::readPackSpec(p); },
              {"unknown key 'ouput'", ":4:", "did you mean 'output'"});
  std::ofstream(p) << "particleDiameter 0.003\ndensity 1000\ncount 10\ndensity 2000\noutput x\n";
  expectError([&] { dem::readPackSpec(p); }, {"'density' is given twice", "line 2", ":4:"});
}

TEST(Errors, MaterialChangeRefusesWhatItCannotChange) {
  dem::System s(quiet());
  const int m = s.addMaterial(alumina());
  s.addParticle(Vec3::Zero(), Vec3::Zero(), 0.5 * 3.09e-3, m);
  dem::Material mt = s.material(m);
  mt.density = 1000;
  expectError([&] { s.setMaterialProperties(m, mt); }, {"alumina", "density cannot change", "3586"});
  mt = s.material(m);
  mt.name = "glass";
  expectError([&] { s.setMaterialProperties(m, mt); }, {"'alumina'", "not 'glass'"});
  mt = s.material(m);
  mt.youngsModulus = 0;
  expectError([&] { s.setMaterialProperties(m, mt); }, {"alumina", "Young"});
  expectError([&] { s.setMaterialProperties(4, s.material(m)); }, {"unknown material index 4"});
  EXPECT_EQ(s.material(m).youngsModulus, 1e7);  // a refused change changes nothing
  // a softer particle has a longer Rayleigh time, t_R ~ Y^(-1/2)
  const double tr = s.rayleighTime();
  mt = s.material(m);
  mt.youngsModulus = 2.5e6;
  s.setMaterialProperties(m, mt);
  EXPECT_NEAR(s.rayleighTime() / tr, 2.0, 1e-12);
}

TEST(StlWall, BouncesLikeAPlane) {
  // the same impact on an STL floor (two triangles) and on a plane wall
  const std::string path = ::testing::TempDir() + "floor.stl";
  {
    std::ofstream o(path);
    o << "solid floor\n";
    auto tri = [&](Vec3 a, Vec3 b, Vec3 c) {
      o << " facet normal 0 0 1\n  outer loop\n";
      for (auto& v : {a, b, c}) o << "   vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
      o << "  endloop\n endfacet\n";
    };
    tri(Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0));
    tri(Vec3(-1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0));
    o << "endsolid floor\n";
  }
  Vec3 vEnd[2];
  for (int k = 0; k < 2; ++k) {
    dem::Settings st = quiet();
    dem::System s(st);
    const int m = s.addMaterial(alumina(0.5, 0.3, 0.1));
    if (k == 0)
      s.addStlWall(path, m, "stlFloor");
    else
      s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), m, 0, "floor");
    s.addParticle(Vec3(0.001, 0.002, 0.002), Vec3(0.3, 0.1, -0.5), 1.5e-3, m);
    s.advance(0.01);
    vEnd[k] = s.velocities()[0];
  }
  EXPECT_GT(vEnd[0][2], 0.0);
  EXPECT_LT((vEnd[0] - vEnd[1]).norm(), 1e-9)
      << vEnd[0].transpose() << " vs " << vEnd[1].transpose();
  dem::System s(quiet());
  const int m = s.addMaterial(alumina());
  expectError([&] { s.addStlWall("/nonexistent.stl", m); }, {"cannot open", "nonexistent"});
}

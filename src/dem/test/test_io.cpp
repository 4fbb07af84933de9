/**
 * @file test_io.cpp
 * @brief Exact restart, deterministic threads, VTK .vtp read back by python3-vtk9, .pvd series.
 */
#include <fenv.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "TestUtil.hpp"
#include "dem/Insertion.hpp"

using namespace demtest;
using dem::Vec3;

namespace {

dem::System smallBed(int threads, int n = 600) {
  dem::Settings st;
  st.timeStep = 1e-5;
  st.threads = threads;
  st.reorderEvery = 3;  // exercise the re-ordering in the restart as well
  dem::System s(st);
  const int pm = s.addMaterial(alumina());
  const int wm = s.addMaterial(dem::Material{"wall", 0.0, 1e7, 0.3, 0.2, 0.1, 0.3});
  s.setPairProperties(pm, wm, 0.2, 0.1, 0.3);
  const double R = 0.012;
  s.addCylinderWall(0, 0, R, 0, 0.2, wm);
  s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), wm, 0, "floor");
  dem::insertParticles(s, dem::CylinderRegion{0, 0, R, 0, 0.1}, n, 0.5 * 3.09e-3, pm, 5,
                       Vec3(0, 0, -0.3));
  // some external forcing and drag, as the coupling layer will set them
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.externalForces()[i] = Vec3(0, 0, 0.2 * s.masses()[i] * 9.81);
    s.dragCoefficients()[i] = s.masses()[i] / 0.5;  // tau = 0.5 s
    s.fluidVelocities()[i] = Vec3(0, 0, 0.01);
  }
  return s;
}

bool identical(const dem::System& a, const dem::System& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.ids()[i] != b.ids()[i] || a.positions()[i] != b.positions()[i] ||
        a.velocities()[i] != b.velocities()[i] ||
        a.angularVelocities()[i] != b.angularVelocities()[i])
      return false;
  return true;
}

}  // namespace

TEST(Restart, BitIdenticalContinuation) {
  const int N = 3000;
  // the continuous run makes the same advance() calls as the restarted one (inside an advance
  // the closing half kick of a sub-step is fused with the opening one of the next, so how the
  // steps are grouped into advance() calls changes the round-off)
  dem::System a = smallBed(envThreads(2));
  a.advance(N * 1e-5);
  a.advance(N * 1e-5);
  dem::System b = smallBed(envThreads(2));
  b.advance(N * 1e-5);
  const std::string path = ::testing::TempDir() + "dem_restart_test.bin";
  b.writeRestart(path);
  dem::System c = dem::System::readRestart(path);
  c.advance(N * 1e-5);
  EXPECT_GT(a.stats().contacts, 100u);
  EXPECT_GT(a.stats().neighbourRebuilds, 5u);
  EXPECT_EQ(a.stats().steps, c.stats().steps);
  EXPECT_TRUE(identical(a, c)) << "restarted run differs from the continuous one";
  std::remove(path.c_str());
}

TEST(Restart, KeepsAChangedMaterial) {
  dem::System b = smallBed(envThreads(1));
  dem::Material mt = b.material(0);
  mt.youngsModulus = 5e6;
  mt.slidingFriction = 0.3;
  b.setMaterialProperties(0, mt);
  const std::string path = ::testing::TempDir() + "dem_restart_material.bin";
  b.writeRestart(path);
  dem::System c = dem::System::readRestart(path);
  EXPECT_EQ(c.material(0).youngsModulus, 5e6);
  EXPECT_EQ(c.material(0).slidingFriction, 0.3);
  b.advance(500 * 1e-5);
  c.advance(500 * 1e-5);
  EXPECT_TRUE(identical(b, c)) << "the restart of a changed material runs differently";
  std::remove(path.c_str());
}

TEST(FloatingPoint, NoExceptionsUnderTraps) {
  // OpenFOAM traps division by zero, invalid operations and overflow (FOAM_SIGFPE). The vector
  // contact law computes every lane, touching or not: none may raise an exception. The traps are
  // enabled before the System (and its OpenMP threads) exist, as in lsfbDemFoam; a trap kills
  // the test with SIGFPE.
  feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
  for (int threads : {1, 2}) {
    dem::System a = smallBed(threads, 800);
    a.advance(0.03);  // falling, impacts, a settling bed: candidates that touch and that do not
    EXPECT_GT(a.stats().contacts, 100u);
    // and two sizes (the per-pair path of the law)
    dem::Settings st;
    st.threads = threads;
    dem::System b(st);
    const int pm = b.addMaterial(alumina());
    b.addCylinderWall(0, 0, 0.012, 0, 0.2, pm);
    b.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), pm, 0, "floor");
    dem::insertParticles(b, dem::CylinderRegion{0, 0, 0.012, 0, 0.06}, 300, 0.5 * 3.09e-3, pm,
                         7, Vec3(0, 0, -0.3));
    dem::insertParticles(b, dem::CylinderRegion{0, 0, 0.012, 0.06, 0.1}, 300, 0.5 * 2.0e-3, pm,
                         8, Vec3(0, 0, -0.3));
    b.advance(0.08);
    EXPECT_GT(b.stats().contacts, 100u);
  }
  fedisableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
}

TEST(Threads, DeterministicForAThreadCount) {
  dem::System a = smallBed(2), b = smallBed(2);
  a.advance(0.02);
  b.advance(0.02);
  EXPECT_TRUE(identical(a, b));
  // and 1 vs 2 threads agree to round-off
  dem::System c = smallBed(1);
  c.advance(0.02);
  double maxd = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    // re-ordering is the same for every thread count: slots match
    ASSERT_EQ(a.ids()[i], c.ids()[i]);
    maxd = std::max(maxd, (a.positions()[i] - c.positions()[i]).norm());
  }
  EXPECT_LT(maxd, 1e-6);
}

TEST(Vtk, VtpReadBackByPythonVtk) {
  dem::System s = smallBed(1, 200);
  s.advance(0.005);
  const std::string dir = ::testing::TempDir();
  const std::string vtp = dir + "dem_test_0.vtp";
  s.writeVtp(vtp);
  dem::PvdSeries pvd(dir + "dem_test.pvd");
  pvd.add(0.005, "dem_test_0.vtp");
  pvd.add(0.010, "dem_test_1.vtp");
  // expected values for a few particles
  const std::string py = dir + "dem_test_read.py";
  {
    std::ofstream o(py);
    o << "import sys, vtk\n"
         "r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()\n"
         "p = r.GetOutput(); pd = p.GetPointData()\n"
         "assert p.GetNumberOfPoints() == int(sys.argv[2]), p.GetNumberOfPoints()\n"
         "assert p.GetNumberOfVerts() == int(sys.argv[2])\n"
         "for name, nc in [('id',1),('diameter',1),('velocity',3),('angularVelocity',3),"
         "('force',3),('contactCount',1)]:\n"
         "    a = pd.GetArray(name); assert a is not None, name\n"
         "    assert a.GetNumberOfComponents() == nc, name\n"
         "    assert a.GetNumberOfTuples() == p.GetNumberOfPoints(), name\n"
         "i = int(sys.argv[3])\n"
         "print(pd.GetArray('id').GetValue(i), pd.GetArray('diameter').GetValue(i),"
         " pd.GetArray('contactCount').GetValue(i), *pd.GetArray('velocity').GetTuple3(i),"
         " *p.GetPoint(i))\n"
         "s = vtk.vtkXMLCollectionReader if hasattr(vtk, 'vtkXMLCollectionReader') else None\n"
         "import xml.etree.ElementTree as ET\n"
         "t = ET.parse(sys.argv[4]).getroot()\n"
         "assert [d.get('file') for d in t.iter('DataSet')] == "
         "['dem_test_0.vtp','dem_test_1.vtp']\n";
  }
  const int i = 17;
  const std::string out = dir + "dem_test_read.out";
  const std::string cmd = "/usr/bin/python3 " + py + " " + vtp + " " + std::to_string(s.size()) +
                          " " + std::to_string(i) + " " + dir + "dem_test.pvd > " + out + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream txt;
  txt << in.rdbuf();
  ASSERT_EQ(rc, 0) << "python3-vtk9 could not read the .vtp:\n" << txt.str();
  long long idv;
  double dia, vx, vy, vz, x, y, z;
  int cc;
  std::istringstream is(txt.str());
  is >> idv >> dia >> cc >> vx >> vy >> vz >> x >> y >> z;
  ASSERT_TRUE(bool(is)) << txt.str();
  EXPECT_EQ(idv, s.ids()[i]);
  EXPECT_NEAR(dia, 2 * s.radii()[i], 1e-12);
  EXPECT_EQ(cc, s.contactCounts()[i]);
  EXPECT_NEAR(vx, s.velocities()[i][0], 1e-8 * (1 + std::fabs(vx)));
  EXPECT_NEAR(vz, s.velocities()[i][2], 1e-8 * (1 + std::fabs(vz)));
  EXPECT_NEAR(z, s.positions()[i][2], 1e-11);
}

// The caller keeps per-slot data (the coupling: each particle's cell) across the re-orderings
// inside an advance() through previousSlots(): slot i now held slot prev[i] before it.
TEST(Reorder, PreviousSlotsMapsTheSlotsBackAcrossAnAdvance) {
  dem::System s = smallBed(1);
  EXPECT_TRUE(s.previousSlots().empty());
  int reordered = 0;
  for (int k = 0; k < 5; ++k) {
    const std::vector<std::int64_t> before(s.ids().begin(), s.ids().begin() + s.size());
    s.advance(200 * 1e-5);  // reorderEvery 3 rebuilds: several re-orderings per call
    const std::vector<int> prev = s.previousSlots();
    ASSERT_EQ(prev.size(), s.size());
    bool moved = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_GE(prev[i], 0);
      ASSERT_LT(std::size_t(prev[i]), before.size());
      EXPECT_EQ(s.ids()[i], before[prev[i]]) << "slot " << i;
      moved = moved || prev[i] != int(i);
    }
    reordered += moved;
  }
  EXPECT_GT(reordered, 0) << "no re-ordering happened: the test proves nothing";
}

// The coupling's one call sets exactly what the four per-particle arrays set.
TEST(Coupling, SetCouplingForceEqualsTheArrays) {
  dem::System a = smallBed(1, 300), b = smallBed(1, 300);
  for (std::size_t i = 0; i < b.size(); ++i) {
    dem::System::CouplingForce c;
    c.force = a.externalForces()[i];
    c.torque = Vec3(1e-9, 0, 0);
    c.beta = a.dragCoefficients()[i];
    c.fluidVelocity = a.fluidVelocities()[i];
    a.externalTorques()[i] = c.torque;
    b.setCouplingForce(i, c);
  }
  a.advance(100 * 1e-5);
  b.advance(100 * 1e-5);
  EXPECT_TRUE(identical(a, b));
}

/**
 * @file test_bed.cpp
 * @brief The packed alumina bed under gravity (reduced CI size: the paper's particles, Table 4
 *        properties, a narrower cylinder) and the comparison of the same bed with LIGGGHTS 3.8.0.
 *        The full 72,400-particle beds run in src/dem/bench.
 */
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "TestUtil.hpp"
#include "dem/PackBed.hpp"

using namespace demtest;
using dem::Vec3;

namespace {

/// The paper's alumina (d 3.09 mm, rho 3586, Y 10 MPa, nu 0.3, e 0.9, mu_s 0.1, mu_r 0.2, walls
/// the same as LIGGGHTS' bench inputs) in a cylinder of diameter D, packed the way in.settle does.
dem::PackSpec reducedAlumina(std::size_t n, double D = 0.04) {
  dem::PackSpec s;
  s.cylinderDiameter = D;
  s.cylinderHeight = 0.3;
  s.particleDiameter = 3.09e-3;
  s.density = 3586;
  s.count = n;
  s.timeStep = 2.5e-5;
  s.runTimeStep = 1e-5;
  s.fallTime = 0.4;
  s.settleTime = 0.1;
  s.dampingTime = 0.02;
  s.relaxTime = 0.04;
  s.threads = envThreads(1);  // long runs: one thread (robust on a busy 2-core CI machine)
  s.seed = 2024;
  s.output = "unused";
  return s;
}

}  // namespace

TEST(PackedBed, AluminaUnderGravity1e5Steps) {
  // 2000 particles in D = 5 cm: a bed 2.7 cm (9 diameters) deep. The largest overlap of a bed at
  // rest is set by its depth (the weight above, Hertz: overlap ~ load^(2/3)) and Y: with the
  // paper's Y = 10 MPa a 4 cm deep bed of these particles sits at 0.9-1.07% d and the paper's
  // 23 cm bed at 2.8% d (demBench prints it), so the 1% criterion holds for beds up to ~4 cm.
  const dem::PackSpec spec = reducedAlumina(2000, 0.05);
  dem::System s = dem::packBed(spec);
  const double R = 0.5 * spec.cylinderDiameter, d = spec.particleDiameter;
  double maxOv = 0;
  std::size_t outside = 0;
  for (int k = 0; k < 20; ++k) {  // 20 x 5000 steps of dt = 1e-5 s
    s.advance(5000 * 1e-5);
    const dem::BedMeasures b = dem::measureBed(s, 0, 0, R, 0, spec.cylinderHeight);
    maxOv = std::max(maxOv, b.maxOverlapRatio);
    outside = std::max(outside, b.outside);
  }
  const dem::BedMeasures b = dem::measureBed(s, 0, 0, R, 0, spec.cylinderHeight);
  std::printf(
      "packed bed (%zu p, D = %.0f mm, 1e5 steps): height %.5f m, solid fraction %.4f "
      "(core %.4f), contacts/p %.3f, max overlap/d %.5f, outside %zu, KE %.3e J\n",
      s.size(), spec.cylinderDiameter * 1e3, b.height, b.solidFraction, b.coreSolidFraction,
      b.contactsPerParticle, maxOv, outside, s.kineticEnergy());
  EXPECT_EQ(s.stats().steps > 100000u, true);
  EXPECT_EQ(outside, 0u);
  EXPECT_LT(maxOv, 0.01) << "max overlap above 1% of d";
  // and not implausibly small either: Hertz under 9 layers of alumina gives a mean floor overlap
  // of ~0.25% d; force chains carry several times the mean load
  EXPECT_GT(maxOv, 0.003) << "max overlap far below Hertz for this load: wrong stiffness?";
  EXPECT_GE(b.solidFraction, 0.55);
  EXPECT_LE(b.solidFraction, 0.64);
  EXPECT_GT(b.contactsPerParticle, 4.0);
  // the walls carry the bed's weight (a balance of the bed at rest): the loads of the floor and
  // the cylinder, averaged over 5000 more steps, sum to M g; the floor carries most of it, the
  // cylinder the wall friction of the Janssen effect
  double M = 0;
  for (std::size_t i = 0; i < s.size(); ++i) M += s.masses()[i];
  s.wallLoads(true);
  s.advance(5000 * 1e-5);
  double sumZ = 0;
  for (const auto& l : s.wallLoads(false)) {
    std::printf("  wall '%s': load (%.4g, %.4g, %.4g) N over %llu force evaluations\n",
                l.name.c_str(), l.force[0], l.force[1], l.force[2],
                static_cast<unsigned long long>(l.samples));
    sumZ += l.force[2];
    EXPECT_GE(l.samples, 5000u);
  }
  const double W = M * -s.settings().gravity[2];
  std::printf("  sum of the walls' vertical loads %.6g N, weight M g %.6g N\n", -sumZ, W);
  EXPECT_NEAR(-sumZ / W, 1.0, 1e-3);
  (void)d;
}

TEST(PackedBed, AgreesWithLiggghts) {
  if (std::system("command -v liggghts > /dev/null 2>&1") != 0)
    FAIL() << "liggghts is not installed (Debian package 'liggghts', listed in etc/bootstrap): "
              "this comparison cannot run";
  const dem::PackSpec spec = reducedAlumina(2500);
  dem::System s = dem::insertBed(spec);
  const std::string dir = ::testing::TempDir() + "dem_liggghts/";
  std::system(("mkdir -p " + dir).c_str());
  // identical initial state for LIGGGHTS: the inserted particles as a data file
  {
    std::ofstream o(dir + "data.bed");
    o.precision(17);
    o << "libdem inserted bed\n\n"
      << s.size() << " atoms\n1 atom types\n\n"
      << "-0.021 0.021 xlo xhi\n-0.021 0.021 ylo yhi\n-0.001 0.301 zlo zhi\n\nAtoms\n\n";
    for (std::size_t i = 0; i < s.size(); ++i)
      o << i + 1 << " 1 " << 2 * s.radii()[i] << " " << spec.density << " " << s.positions()[i][0]
        << " " << s.positions()[i][1] << " " << s.positions()[i][2] << "\n";
  }
  const double m = sphereMass(0.5 * spec.particleDiameter, spec.density);
  {
    std::ofstream o(dir + "in.compare");
    o << "# generated by test_bed.cpp: the settle sequence of the LIGGGHTS comparison (src/dem/bench/liggghts)\n"
         "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
         "communicate single vel yes\nunits si\nread_data data.bed\n"
         "neighbor "
      << 0.3 * spec.particleDiameter
      << " bin\n"
         "neigh_modify every 1 delay 0 check yes\n"
         "fix m1 all property/global youngsModulus peratomtype 1.0e7\n"
         "fix m2 all property/global poissonsRatio peratomtype 0.3\n"
         "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9\n"
         "fix m4 all property/global coefficientFriction peratomtypepair 1 0.1\n"
         "fix m5 all property/global coefficientRollingFriction peratomtypepair 1 0.2\n"
         "pair_style gran model hertz tangential history rolling_friction cdt\npair_coeff * *\n"
         "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n"
         "fix wcyl all wall/gran model hertz tangential history rolling_friction cdt primitive "
         "type 1 zcylinder 0.02 0.0 0.0\n"
         "fix wbot all wall/gran model hertz tangential history rolling_friction cdt primitive "
         "type 1 zplane 0.0\n"
         "fix wtop all wall/gran model hertz tangential history rolling_friction cdt primitive "
         "type 1 zplane 0.3\n"
         "fix integr all nve/sphere\n"
         "velocity all set 0.0 0.0 "
      << spec.insertVelocity
      << "\n"
         "compute cn all contact/atom\ncompute cnave all reduce ave c_cn\n"
         "compute zave all reduce ave z\n"
         "thermo_style custom step atoms ke c_cnave c_zave\nthermo 4000\n"
         "thermo_modify lost error norm no\n"
         "timestep 2.5e-5\nrun 16000\n"
         "fix visc all viscous "
      << m / spec.dampingTime
      << "\nrun 4000\nunfix visc\n"
         "timestep 1.0e-5\nrun 4000\n";
  }
  const std::string log = dir + "log.compare";
  const std::string cmd =
      "cd " + dir + " && liggghts -in in.compare -log " + log + " > screen.compare 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "liggghts failed; see " << dir << "screen.compare";
  std::ifstream in(log);
  std::stringstream txt;
  txt << in.rdbuf();
  // last thermo line: step atoms ke cnave zave
  std::regex row(R"(^\s*(\d+)\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$)");
  double lCn = -1, lZ = -1;
  long lAtoms = -1;
  std::string line;
  std::istringstream ls(txt.str());
  while (std::getline(ls, line)) {
    std::smatch mm;
    if (std::regex_match(line, mm, row)) {
      lAtoms = std::stol(mm[2]);
      lCn = std::stod(mm[4]);
      lZ = std::stod(mm[5]);
    }
  }
  ASSERT_GT(lCn, 0) << "no thermo output in " << log;
  ASSERT_EQ(lAtoms, long(s.size())) << "LIGGGHTS lost particles";
  const std::regex loop(R"(Loop time of ([0-9.eE+-]+))");
  double lTime = 0;
  const std::string all = txt.str();
  for (std::sregex_iterator it(all.begin(), all.end(), loop), end; it != end; ++it)
    lTime += std::stod((*it)[1]);

  dem::settleBed(s, spec);
  const dem::BedMeasures b = dem::measureBed(s, 0, 0, 0.02, 0, spec.cylinderHeight);
  const double lHeight = 2 * lZ;
  std::printf(
      "bed vs LIGGGHTS (%zu p): height %.5f vs %.5f m (%.2f%%), contacts/p %.3f vs "
      "%.3f (%.2f%%); LIGGGHTS loop time %.1f s\n",
      s.size(), b.height, lHeight, 100 * (b.height / lHeight - 1), b.contactsPerParticle, lCn,
      100 * (b.contactsPerParticle / lCn - 1), lTime);
  EXPECT_NEAR(b.height / lHeight, 1.0, 0.02);
  EXPECT_NEAR(b.contactsPerParticle / lCn, 1.0, 0.05);
}

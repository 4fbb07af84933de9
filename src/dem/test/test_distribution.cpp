/**
 * @file test_distribution.cpp
 * @brief Particle size distributions against their definitions: the truncated normal's mean
 *        and variance (Johnson, Kotz & Balakrishnan, Continuous Univariate Distributions 1,
 *        ch. 13.10.1), the log-normal's moments E[d^k] = exp(k mu + k^2 sigma^2 / 2), the
 *        discrete fractions, the total mass of a bed drawn by mass; insertion of unequal
 *        spheres without overlap; demPackBed's input for a polydisperse bed.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>

#include "TestUtil.hpp"
#include "dem/Distribution.hpp"
#include "dem/Insertion.hpp"
#include "dem/PackBed.hpp"

using namespace demtest;
using dem::DiameterDistribution;
using Shape = dem::DiameterDistribution::Shape;

namespace {

struct Moments {
  double mean = 0, sd = 0;
};
Moments moments(const std::vector<double>& d) {
  Moments m;
  for (double x : d) m.mean += x;
  m.mean /= double(d.size());
  for (double x : d) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(m.sd / double(d.size() - 1));
  return m;
}

}  // namespace

TEST(Distribution, TruncatedNormalHasTheTruncatedMoments) {
  // alumina of Table 2 (3.09 +- 0.16 mm), truncated at +-2 sigma: symmetric, so the mean stays;
  // the variance is sigma^2 (1 - 2 a phi(a) / (2 Phi(a) - 1)) with a = 2
  DiameterDistribution g;
  g.shape = Shape::normal;
  g.mean = 3.09e-3;
  g.stdDev = 0.16e-3;
  g.min = g.mean - 2 * g.stdDev;
  g.max = g.mean + 2 * g.stdDev;
  const std::size_t n = 200000;
  const std::vector<double> d = dem::drawDiameters(g, n, 7);
  ASSERT_EQ(d.size(), n);
  const double a = 2, phi = std::exp(-0.5 * a * a) / std::sqrt(2 * kPi);
  const double sdTrunc = g.stdDev * std::sqrt(1 - 2 * a * phi / std::erf(a / std::sqrt(2.0)));
  const Moments m = moments(d);
  EXPECT_NEAR(m.mean, g.mean, 4 * sdTrunc / std::sqrt(double(n)));
  EXPECT_NEAR(m.sd / sdTrunc, 1.0, 0.01);
  EXPECT_GE(*std::min_element(d.begin(), d.end()), g.min);
  EXPECT_LE(*std::max_element(d.begin(), d.end()), g.max);
  // the same seed, the same diameters
  EXPECT_EQ(dem::drawDiameters(g, 1000, 7), std::vector<double>(d.begin(), d.begin() + 1000));
  EXPECT_NE(dem::drawDiameters(g, 1000, 8), std::vector<double>(d.begin(), d.begin() + 1000));
}

TEST(Distribution, LogNormalHasTheGivenMeanAndSpreadAndVolume) {
  DiameterDistribution g;
  g.shape = Shape::logNormal;
  g.mean = 2.66e-3;  // alginate of Table 2, a wide spread to make the skew visible
  g.stdDev = 0.8e-3;
  g.min = 1e-6;  // effectively untruncated
  g.max = 1.0;
  const std::size_t n = 200000;
  const std::vector<double> d = dem::drawDiameters(g, n, 3);
  const Moments m = moments(d);
  EXPECT_NEAR(m.mean, g.mean, 4 * g.stdDev / std::sqrt(double(n)));
  EXPECT_NEAR(m.sd / g.stdDev, 1.0, 0.02);
  // E[d^3] = exp(3 mu + 9 sigma^2 / 2) from the moment generating function of ln d
  const double s2 = std::log(1 + std::pow(g.stdDev / g.mean, 2)), mu = std::log(g.mean) - s2 / 2;
  const double v3 = kPi / 6 * std::exp(3 * mu + 4.5 * s2);
  DiameterDistribution c = g;
  c.check();
  EXPECT_NEAR(c.meanVolume() / v3, 1.0, 1e-3);
  // the skew: the median exp(mu) lies below the mean
  std::vector<double> s = d;
  std::nth_element(s.begin(), s.begin() + n / 2, s.end());
  EXPECT_NEAR(s[n / 2] / std::exp(mu), 1.0, 0.01);
  EXPECT_LT(s[n / 2], g.mean);
}

TEST(Distribution, DiscreteFractionsAndBidisperseVolume) {
  DiameterDistribution g;
  g.shape = Shape::discrete;
  g.values = {2.5e-3, 3.5e-3};
  g.fractions = {1, 3};  // normalised: 0.25, 0.75
  const std::size_t n = 100000;
  const std::vector<double> d = dem::drawDiameters(g, n, 11);
  const double small = double(std::count(d.begin(), d.end(), 2.5e-3)) / double(n);
  EXPECT_EQ(std::count(d.begin(), d.end(), 2.5e-3) + std::count(d.begin(), d.end(), 3.5e-3),
            std::ptrdiff_t(n));
  EXPECT_NEAR(small, 0.25, 4 * std::sqrt(0.25 * 0.75 / double(n)));
  g.check();
  EXPECT_NEAR(g.meanVolume(), kPi / 6 * (0.25 * std::pow(2.5e-3, 3) + 0.75 * std::pow(3.5e-3, 3)),
              1e-18);
  EXPECT_DOUBLE_EQ(g.largest(), 3.5e-3);
}

TEST(Distribution, DrawnByMassMatchesTheMassAndTheNumberDraws) {
  DiameterDistribution g;
  g.shape = Shape::normal;
  g.mean = 3.09e-3;
  g.stdDev = 0.16e-3;
  const double rho = 3586, target = 0.5;  // kg: a ~9,000-particle bed
  const std::vector<double> d = dem::drawDiametersForMass(g, target, rho, 5);
  double M = 0;
  for (double x : d) M += rho * kPi / 6 * x * x * x;
  DiameterDistribution c = g;
  c.check();  // default truncation: mean -+ 3 sd
  EXPECT_DOUBLE_EQ(c.min, g.mean - 3 * g.stdDev);
  EXPECT_DOUBLE_EQ(c.max, g.mean + 3 * g.stdDev);
  EXPECT_LE(std::abs(M - target), 0.5 * rho * kPi / 6 * std::pow(c.max, 3));
  // the same stream as drawn by number
  EXPECT_EQ(dem::drawDiameters(g, d.size(), 5), d);
  // the count is the mass over the mean particle mass (to a few standard errors)
  const double nExpected = target / (rho * c.meanVolume());
  EXPECT_NEAR(double(d.size()), nExpected, 4 * std::sqrt(nExpected) * 0.16);
}

TEST(Distribution, BadParametersAreNamed) {
  DiameterDistribution g;
  g.shape = Shape::normal;
  g.mean = 3e-3;
  expectError([&] { dem::drawDiameters(g, 10, 1); }, {"standardDeviation", "> 0", "constant"});
  g.stdDev = 1e-4;
  g.min = 3.5e-3;
  g.max = 3.2e-3;
  expectError([&] { dem::drawDiameters(g, 10, 1); }, {"max", "must exceed", "min"});
  g.min = 3.1e-3;
  g.max = 3.5e-3;
  expectError([&] { dem::drawDiameters(g, 10, 1); }, {"mean", "must lie in"});
  DiameterDistribution q;
  q.shape = Shape::discrete;
  q.values = {1e-3, 2e-3};
  q.fractions = {1};
  expectError([&] { dem::drawDiameters(q, 10, 1); }, {"fractions", "one number fraction"});
  expectError([&] { dem::diameterShape("gaussian"); }, {"gaussian", "normal logNormal"});
}

TEST(Insertion, UnequalSpheresDoNotOverlap) {
  dem::Settings st;
  st.threads = 1;
  dem::System s(st);
  const int m = s.addMaterial(alumina());
  DiameterDistribution g;
  g.shape = Shape::discrete;
  g.values = {2e-3, 4e-3};
  g.fractions = {0.5, 0.5};
  const std::vector<double> d = dem::drawDiameters(g, 600, 2);
  std::vector<double> r(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) r[i] = 0.5 * d[i];
  const dem::CylinderRegion reg{0, 0, 0.02, 0, 0.08};
  dem::insertParticles(s, reg, r, m, 9);
  ASSERT_EQ(s.size(), r.size());
  const auto& X = s.positions();
  const auto& R = s.radii();
  std::vector<double> placed(R.begin(), R.end()), asked(r);
  std::sort(placed.begin(), placed.end());
  std::sort(asked.begin(), asked.end());
  EXPECT_EQ(placed, asked);
  for (std::size_t i = 0; i < X.size(); ++i) {
    EXPECT_LE(std::hypot(X[i][0], X[i][1]) + R[i], reg.radius * (1 + 1e-12));
    EXPECT_GE(X[i][2] - R[i], reg.zMin - 1e-12);
    EXPECT_LE(X[i][2] + R[i], reg.zMax + 1e-12);
    for (std::size_t j = 0; j < i; ++j)
      ASSERT_GE((X[i] - X[j]).norm(), R[i] + R[j]) << "particles " << i << " and " << j;
  }
}

TEST(PackInput, PolydisperseBedByMass) {
  const std::string p = ::testing::TempDir() + "poly.pack";
  std::ofstream(p) << "cylinderDiameter 0.03\ncylinderHeight 0.3\nparticleDiameter 0.00309\n"
                      "diameterDistribution normal\ndiameterStandardDeviation 0.00016\n"
                      "density 3586\nmass 0.05\noutput x\nseed 4\n";
  const dem::PackSpec spec = dem::readPackSpec(p);
  EXPECT_EQ(spec.diameters.shape, Shape::normal);
  const dem::System s = dem::insertBed(spec);
  double M = 0;
  for (std::size_t i = 0; i < s.size(); ++i) M += s.masses()[i];
  EXPECT_LE(std::abs(M - 0.05), 0.5 * sphereMass(0.5 * spec.diameters.max, 3586));
  const auto [lo, hi] = std::minmax_element(s.radii().begin(), s.radii().end());
  EXPECT_LT(*lo, 0.5 * (3.09e-3 - 0.16e-3));  // a spread, inside the truncation
  EXPECT_GT(*hi, 0.5 * (3.09e-3 + 0.16e-3));
  EXPECT_GE(*lo, 0.5 * spec.diameters.min);
  EXPECT_LE(*hi, 0.5 * spec.diameters.max);

  // each shape takes its own entries
  std::ofstream(p) << "particleDiameter 0.003\ndiameterValues 0.002 0.004\ndensity 1000\n"
                      "count 10\noutput x\n";
  expectError([&] { dem::readPackSpec(p); },
              {"'diameterValues' is not an entry of diameterDistribution constant"});
  std::ofstream(p) << "diameterDistribution discrete\ndiameterValues 0.002 0.004\n"
                      "diameterFractions 1 1\ndensity 1000\ncount 10\nmass 1\noutput x\n";
  expectError([&] { dem::readPackSpec(p); }, {"either count", "mass", "not both"});
  std::ofstream(p) << "diameterDistribution normal\nparticleDiameter 0.003\n"
                      "density 1000\ncount 10\noutput x\n";
  expectError([&] { dem::readPackSpec(p); }, {"diameterStandardDeviation", "> 0"});
  std::ofstream(p) << "diameterDistribution discrete\ndiameterValues 0.002 x\n"
                      "density 1000\ncount 10\noutput x\n";
  expectError([&] { dem::readPackSpec(p); }, {"bad value for 'diameterValues'"});
}

// An expanded start: a packed bed stretched along the axis to a mean solid fraction. Checked
// against what such a bed must be: the same particles (radii, x, y), at rest, the asked solid
// fraction from the floor to the top (the particles' volume over the cylinder's), none below
// the floor, and no two particles closer than in the packed bed (no contact is made).
TEST(PackInput, ExpandedBedStretchesThePackedOne) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "dense.pack") << "cylinderDiameter 0.03\ncylinderHeight 0.3\nfloorZ 0.01\n"
                                       "particleDiameter 0.00309\ndensity 3586\ncount 300\n"
                                       "timeStep 2e-5\nfallTime 0.15\nsettleTime 0.05\n"
                                       "relaxTime 0.01\nthreads 1\noutput "
                                    << dir << "dense.restart\n";
  const dem::PackSpec dense = dem::readPackSpec(dir + "dense.pack");
  const dem::System packed = dem::packBed(dense);
  packed.writeRestart(dense.output);
  std::ofstream(dir + "loose.pack") << "cylinderDiameter 0.03\ncylinderHeight 0.3\nfloorZ 0.01\n"
                                       "particleDiameter 0.00309\ndensity 3586\ncount 300\n"
                                       "threads 1\noutput x\nexpandFrom "
                                    << dense.output << "\nexpandSolidFraction 0.3\n";
  const dem::PackSpec spec = dem::readPackSpec(dir + "loose.pack");
  const dem::System s = dem::packBed(spec);  // packBed hands an expandFrom spec to expandBed
  ASSERT_EQ(s.size(), packed.size());
  const double R = 0.015, z0 = 0.01, pi = 3.14159265358979323846;
  double volume = 0, top = 0, lowest = 1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.radii()[i], packed.radii()[i]);
    EXPECT_EQ(s.positions()[i][0], packed.positions()[i][0]);
    EXPECT_EQ(s.positions()[i][1], packed.positions()[i][1]);
    EXPECT_EQ(s.velocities()[i].norm(), 0.0);
    volume += 4.0 / 3.0 * pi * std::pow(s.radii()[i], 3);
    top = std::max(top, s.positions()[i][2] + s.radii()[i]);
    lowest = std::min(lowest, s.positions()[i][2] - s.radii()[i]);
  }
  EXPECT_NEAR(volume / (pi * R * R * (top - z0)), 0.3, 1e-9);
  EXPECT_GE(lowest, z0 - 1e-12);
  double shrink = 0;  // the largest decrease of a pair distance
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      shrink = std::max(shrink, (packed.positions()[i] - packed.positions()[j]).norm() -
                                    (s.positions()[i] - s.positions()[j]).norm());
  EXPECT_LE(shrink, 1e-15);
  // a bed asked to be denser than the packed one, or taller than the column, is an error
  std::ofstream(dir + "bad.pack") << "cylinderDiameter 0.03\ncylinderHeight 0.3\nfloorZ 0.01\n"
                                     "particleDiameter 0.00309\ndensity 3586\ncount 300\n"
                                     "output x\nexpandFrom "
                                  << dense.output << "\nexpandSolidFraction 0.9\n";
  expectError([&] { dem::packBed(dem::readPackSpec(dir + "bad.pack")); }, {"not denser than that"});
  std::ofstream(dir + "bad.pack") << "cylinderDiameter 0.03\ncylinderHeight 0.05\nfloorZ 0.01\n"
                                     "particleDiameter 0.00309\ndensity 3586\ncount 300\n"
                                     "output x\nexpandFrom "
                                  << dense.output << "\nexpandSolidFraction 0.05\n";
  expectError([&] { dem::packBed(dem::readPackSpec(dir + "bad.pack")); }, {"above cylinderHeight"});
  std::ofstream(dir + "bad.pack") << "particleDiameter 0.003\ndensity 1000\ncount 10\noutput x\n"
                                     "expandSolidFraction 0.3\n";
  expectError([&] { dem::readPackSpec(dir + "bad.pack"); }, {"expandFrom and expandSolidFraction"});
}

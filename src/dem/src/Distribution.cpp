/**
 * @file Distribution.cpp
 * @brief Particle size distributions (Distribution.hpp): checking, drawing by number or by
 *        total mass, and the mean particle volume.
 */
#include "dem/Distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "dem/Rng.hpp"
#include "dem/System.hpp"

namespace dem {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string str(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

/// log-normal parameters (mu, sigma) of ln d for a d of this mean and standard deviation
void logNormalParameters(double mean, double sd, double& mu, double& sigma) {
  const double s2 = std::log1p((sd / mean) * (sd / mean));
  sigma = std::sqrt(s2);
  mu = std::log(mean) - 0.5 * s2;
}

/// the (untruncated) probability density of d
double density(const DiameterDistribution& g, double d) {
  if (g.shape == DiameterDistribution::Shape::normal) {
    const double x = (d - g.mean) / g.stdDev;
    return std::exp(-0.5 * x * x);
  }
  double mu, sigma;
  logNormalParameters(g.mean, g.stdDev, mu, sigma);
  const double x = (std::log(d) - mu) / sigma;
  return std::exp(-0.5 * x * x) / d;
}

double draw(const DiameterDistribution& g, Rng& rng) {
  using Shape = DiameterDistribution::Shape;
  switch (g.shape) {
    case Shape::constant:
      return g.mean;
    case Shape::discrete: {
      const double u = rng.uniform();
      double c = 0;
      for (std::size_t k = 0; k + 1 < g.values.size(); ++k) {
        c += g.fractions[k];
        if (u < c) return g.values[k];
      }
      return g.values.back();
    }
    case Shape::normal:
    case Shape::logNormal: {
      double mu = g.mean, sigma = g.stdDev;
      if (g.shape == Shape::logNormal) logNormalParameters(g.mean, g.stdDev, mu, sigma);
      // rejection outside [min, max]; check() ensures the interval holds a fair share of
      // the probability, so this ends quickly
      for (;;) {
        const double z = mu + sigma * rng.normal();
        const double d = g.shape == Shape::normal ? z : std::exp(z);
        if (d >= g.min && d <= g.max) return d;
      }
    }
  }
  return g.mean;
}

}  // namespace

DiameterDistribution::Shape diameterShape(const std::string& name) {
  using Shape = DiameterDistribution::Shape;
  if (name == "constant") return Shape::constant;
  if (name == "normal") return Shape::normal;
  if (name == "logNormal") return Shape::logNormal;
  if (name == "discrete") return Shape::discrete;
  throw Error("unknown diameter distribution '" + name +
              "'; valid: constant normal logNormal discrete");
}

void DiameterDistribution::check(const DiameterEntryNames& n) {
  if (shape == Shape::discrete) {
    if (values.empty()) throw Error(n.values + " must list at least one diameter");
    if (fractions.size() != values.size())
      throw Error(n.fractions + " must have one number fraction per diameter in " + n.values +
                  " (" + std::to_string(values.size()) + "), got " +
                  std::to_string(fractions.size()));
    double sum = 0;
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!(values[k] > 0))
        throw Error(n.values + ": every diameter must be > 0, got " + str(values[k]) + " m");
      if (!(fractions[k] >= 0))
        throw Error(n.fractions + ": every fraction must be >= 0, got " + str(fractions[k]));
      sum += fractions[k];
    }
    if (!(sum > 0)) throw Error(n.fractions + " must not all be 0");
    for (double& f : fractions) f /= sum;
    return;
  }
  if (!(mean > 0)) throw Error(n.mean + " must be > 0, got " + str(mean) + " m");
  if (shape == Shape::constant) return;
  if (!(stdDev > 0))
    throw Error(n.stdDev + " must be > 0 for a " +
                std::string(shape == Shape::normal ? "normal" : "logNormal") +
                " distribution, got " + str(stdDev) + " m (a single size: 'constant')");
  if (min == 0 && max == 0) {
    min = std::max(mean - 3 * stdDev, 0.05 * mean);
    max = mean + 3 * stdDev;
  }
  if (!(min > 0)) throw Error(n.min + " must be > 0, got " + str(min) + " m");
  if (!(max > min))
    throw Error(n.max + " (" + str(max) + " m) must exceed " + n.min + " (" + str(min) + " m)");
  if (!(mean >= min && mean <= max))
    throw Error(n.mean + " (" + str(mean) + " m) must lie in [" + n.min + ", " + n.max +
                "] = [" + str(min) + ", " + str(max) + "] m");
  // the interval must hold a fair share of the distribution (rejection sampling)
  const double lo = shape == Shape::normal ? (min - mean) / stdDev : 0;
  const double hi = shape == Shape::normal ? (max - mean) / stdDev : 0;
  if (shape == Shape::normal && 0.5 * (std::erf(hi / std::sqrt(2.0)) - std::erf(lo / std::sqrt(2.0))) < 0.1)
    throw Error("[" + n.min + ", " + n.max + "] holds less than 10 % of the normal distribution");
}

double DiameterDistribution::largest() const {
  if (shape == Shape::constant) return mean;
  if (shape == Shape::discrete) return *std::max_element(values.begin(), values.end());
  return max;
}

double DiameterDistribution::meanVolume() const {
  auto v = [](double d) { return kPi / 6 * d * d * d; };
  if (shape == Shape::constant) return v(mean);
  if (shape == Shape::discrete) {
    double s = 0;
    for (std::size_t k = 0; k < values.size(); ++k) s += fractions[k] * v(values[k]);
    return s;
  }
  // Simpson's rule on [min, max], clipped to 8 standard deviations of d (normal) or ln d
  double lo = mean - 8 * stdDev, hi = mean + 8 * stdDev;
  if (shape == Shape::logNormal) {
    double mu, sigma;
    logNormalParameters(mean, stdDev, mu, sigma);
    lo = std::exp(mu - 8 * sigma);
    hi = std::exp(mu + 8 * sigma);
  }
  lo = std::max(lo, min);
  hi = std::min(hi, max);
  const int m = 4000;
  const double h = (hi - lo) / m;
  double num = 0, den = 0;
  for (int k = 0; k <= m; ++k) {
    const double d = lo + k * h;
    const double w = (k == 0 || k == m) ? 1 : (k % 2 ? 4 : 2);
    const double f = density(*this, d);
    num += w * f * v(d);
    den += w * f;
  }
  return num / den;
}

std::string DiameterDistribution::describe() const {
  std::ostringstream o;
  switch (shape) {
    case Shape::constant:
      o << "constant, " << mean << " m";
      break;
    case Shape::discrete:
      o << "discrete:";
      for (std::size_t k = 0; k < values.size(); ++k)
        o << (k ? "," : "") << " " << values[k] << " m (" << fractions[k] << ")";
      break;
    default:
      o << (shape == Shape::normal ? "normal" : "logNormal") << ", mean " << mean
        << " m, standard deviation " << stdDev << " m, in [" << min << ", " << max << "] m";
  }
  return o.str();
}

std::vector<double> drawDiameters(DiameterDistribution dist, std::size_t n, std::uint64_t seed) {
  dist.check();
  Rng rng{seed * 0x9E3779B97F4A7C15ull + 0x5DEECE66Dull};
  std::vector<double> d(n);
  for (double& x : d) x = draw(dist, rng);
  return d;
}

std::vector<double> drawDiametersForMass(DiameterDistribution dist, double totalMass, double rho,
                                         std::uint64_t seed) {
  dist.check();
  if (!(totalMass > 0)) throw Error("mass must be > 0, got " + str(totalMass) + " kg");
  if (!(rho > 0)) throw Error("density must be > 0, got " + str(rho) + " kg/m3");
  Rng rng{seed * 0x9E3779B97F4A7C15ull + 0x5DEECE66Dull};
  std::vector<double> d;
  double m = 0;
  for (;;) {
    const double x = draw(dist, rng);
    const double mx = rho * kPi / 6 * x * x * x;
    if (m + mx >= totalMass) {
      if (m + mx - totalMass < totalMass - m || d.empty()) d.push_back(x);
      return d;
    }
    d.push_back(x);
    m += mx;
  }
}

}  // namespace dem

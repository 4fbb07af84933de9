/**
 * @file Insertion.cpp
 * @brief Insertion of non-overlapping particles into a region (random sequential addition on a
 *        hash grid, deterministic for a seed) and settling into a packed bed at rest.
 */
#include "dem/Insertion.hpp"

#include "dem/Rng.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

namespace dem {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Random sequential addition of equal spheres jams at a solid fraction of about 0.38.
constexpr double kRsaJamming = 0.38;

struct Sampler {
  virtual ~Sampler() = default;
  virtual Vec3 sample(Rng& g) const = 0;
  virtual double volume() const = 0;  ///< volume available to centres
  virtual std::string describe() const = 0;
  Vec3 lo, hi;  ///< bounding box of the centres
};

struct CylSampler : Sampler {
  CylinderRegion c;
  double rr;  ///< radius available to centres
  double z0, z1;
  CylSampler(const CylinderRegion& reg, double r) : c(reg) {
    rr = reg.radius - r;
    z0 = reg.zMin + r;
    z1 = reg.zMax - r;
    lo = Vec3(c.cx - rr, c.cy - rr, z0);
    hi = Vec3(c.cx + rr, c.cy + rr, z1);
  }
  Vec3 sample(Rng& g) const override {
    for (;;) {
      const double a = 2 * g.uniform() - 1, b = 2 * g.uniform() - 1;
      const double z = z0 + (z1 - z0) * g.uniform();
      if (a * a + b * b <= 1) return Vec3(c.cx + rr * a, c.cy + rr * b, z);
    }
  }
  double volume() const override { return kPi * c.radius * c.radius * (c.zMax - c.zMin); }
  std::string describe() const override {
    std::ostringstream o;
    o << "cylinder (centre " << c.cx << ", " << c.cy << ", radius " << c.radius << ", z " << c.zMin
      << " .. " << c.zMax << ")";
    return o.str();
  }
};

struct BoxSampler : Sampler {
  BoxRegion b;
  BoxSampler(const BoxRegion& reg, double r) : b(reg) {
    lo = reg.min + Vec3::Constant(r);
    hi = reg.max - Vec3::Constant(r);
  }
  Vec3 sample(Rng& g) const override {
    return Vec3(lo[0] + (hi[0] - lo[0]) * g.uniform(), lo[1] + (hi[1] - lo[1]) * g.uniform(),
                lo[2] + (hi[2] - lo[2]) * g.uniform());
  }
  double volume() const override { return (b.max - b.min).prod(); }
  std::string describe() const override {
    std::ostringstream o;
    o << "box (" << b.min[0] << ", " << b.min[1] << ", " << b.min[2] << ") .. (" << b.max[0] << ", "
      << b.max[1] << ", " << b.max[2] << ")";
    return o.str();
  }
};

std::size_t insertImpl(System& sys, const Sampler& reg, const std::vector<double>& radii,
                       int material, std::uint64_t seed, const Vec3& velocity) {
  const std::size_t n = radii.size();
  double rNew = 0, vNew = 0, rMin = radii.empty() ? 0 : radii[0];
  for (double r : radii) {
    if (!(r > 0)) {
      std::ostringstream o;
      o << "insertParticles: particle radius must be > 0, got " << r;
      throw Error(o.str());
    }
    rNew = std::max(rNew, r);
    rMin = std::min(rMin, r);
    vNew += 4.0 / 3.0 * kPi * r * r * r;
  }
  if (material < 0 || material >= sys.materialCount())
    throw Error("insertParticles: unknown material index " + std::to_string(material) + " (" +
                std::to_string(sys.materialCount()) + " materials defined)");
  const double vp = n ? vNew / double(n) : 0;
  const std::size_t capacity = vp > 0 ? std::size_t(kRsaJamming * reg.volume() / vp) : 0;
  auto fail = [&](std::size_t done) {
    std::ostringstream o;
    o << "insertParticles: cannot fit n = " << n << " particles of radius ";
    if (rMin == rNew)
      o << rNew;
    else
      o << rMin << " .. " << rNew;
    o << " m into the " << reg.describe() << ": ";
    if (done < n && done > 0) o << "only " << done << " fitted without overlap; ";
    o << "the region's capacity for random insertion is about " << capacity
      << " particles (solid fraction " << kRsaJamming << ")";
    throw Error(o.str());
  };
  if (n == 0) return 0;
  if ((reg.hi.array() < reg.lo.array()).any() || n > capacity) fail(0);
  const double radius = rNew;  // the sampler keeps every centre this far inside the region

  // hash grid over the region (existing particles included)
  const auto& X = sys.positions();
  const auto& R = sys.radii();
  double rmax = radius;
  for (double r : R) rmax = std::max(rmax, r);
  double cs = 2 * rmax;
  const Vec3 glo = reg.lo - Vec3::Constant(2 * rmax);
  const Vec3 ghi = reg.hi + Vec3::Constant(2 * rmax);
  int nc[3];
  for (;;) {
    for (int d = 0; d < 3; ++d) nc[d] = std::max(1, int(std::ceil((ghi[d] - glo[d]) / cs)));
    if (double(nc[0]) * nc[1] * nc[2] <= 4.0 * double(n + X.size()) + 4096) break;
    cs *= 1.26;
  }
  std::vector<std::vector<int>> cells(std::size_t(nc[0]) * nc[1] * nc[2]);
  std::vector<Vec3> px;
  std::vector<double> pr;
  auto cellOf = [&](const Vec3& p, int* c) {
    for (int d = 0; d < 3; ++d)
      c[d] = std::min(std::max(int(std::floor((p[d] - glo[d]) / cs)), 0), nc[d] - 1);
  };
  auto add = [&](const Vec3& p, double r) {
    int c[3];
    cellOf(p, c);
    cells[(std::size_t(c[2]) * nc[1] + c[1]) * nc[0] + c[0]].push_back(int(px.size()));
    px.push_back(p);
    pr.push_back(r);
  };
  for (std::size_t i = 0; i < X.size(); ++i)
    if ((X[i].array() >= glo.array()).all() && (X[i].array() <= ghi.array()).all()) add(X[i], R[i]);
  const int reach = int(std::ceil((radius + rmax) / cs));
  auto free = [&](const Vec3& p, double rk) {
    int c[3];
    cellOf(p, c);
    for (int z = std::max(c[2] - reach, 0); z <= std::min(c[2] + reach, nc[2] - 1); ++z)
      for (int y = std::max(c[1] - reach, 0); y <= std::min(c[1] + reach, nc[1] - 1); ++y)
        for (int x = std::max(c[0] - reach, 0); x <= std::min(c[0] + reach, nc[0] - 1); ++x)
          for (int q : cells[(std::size_t(z) * nc[1] + y) * nc[0] + x]) {
            const double s = pr[q] + rk;
            if ((px[q] - p).squaredNorm() < s * s) return false;
          }
    return true;
  };
  Rng g{seed * 0x2545F4914F6CDD1Dull + 0x1234567ull};
  const int maxTries = 10000;
  std::vector<Vec3> placed;
  placed.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    bool ok = false;
    for (int tr = 0; tr < maxTries && !ok; ++tr) {
      const Vec3 p = reg.sample(g);
      if (free(p, radii[k])) {
        add(p, radii[k]);
        placed.push_back(p);
        ok = true;
      }
    }
    if (!ok) fail(k);
  }
  for (std::size_t k = 0; k < n; ++k) sys.addParticle(placed[k], velocity, radii[k], material);
  return n;
}

}  // namespace

std::size_t insertParticles(System& system, const CylinderRegion& region,
                            const std::vector<double>& radii, int material, std::uint64_t seed,
                            const Vec3& velocity) {
  const double rMax = radii.empty() ? 0 : *std::max_element(radii.begin(), radii.end());
  return insertImpl(system, CylSampler(region, rMax), radii, material, seed, velocity);
}

std::size_t insertParticles(System& system, const BoxRegion& region,
                            const std::vector<double>& radii, int material, std::uint64_t seed,
                            const Vec3& velocity) {
  const double rMax = radii.empty() ? 0 : *std::max_element(radii.begin(), radii.end());
  return insertImpl(system, BoxSampler(region, rMax), radii, material, seed, velocity);
}

std::size_t insertParticles(System& system, const CylinderRegion& region, std::size_t n,
                            double radius, int material, std::uint64_t seed, const Vec3& velocity) {
  return insertParticles(system, region, std::vector<double>(n, radius), material, seed, velocity);
}

std::size_t insertParticles(System& system, const BoxRegion& region, std::size_t n, double radius,
                            int material, std::uint64_t seed, const Vec3& velocity) {
  return insertParticles(system, region, std::vector<double>(n, radius), material, seed, velocity);
}

double settle(System& sys, const SettleOptions& o) {
  const std::size_t n = sys.size();
  if (n == 0) return 0;
  const double dt = sys.timeStep();
  double threshold = o.kineticEnergyPerParticle;
  if (!(threshold > 0)) {
    double mm = 0, dm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      mm += sys.masses()[i];
      dm += 2 * sys.radii()[i];
    }
    const double g = sys.settings().gravity.norm() > 0 ? sys.settings().gravity.norm() : 9.81;
    threshold = 1e-9 * (mm / n) * g * (dm / n);
  }
  // viscous damping while settling = implicit drag beta = m / tau towards u = 0 (Integrator.cpp)
  std::unordered_map<std::int64_t, std::pair<double, Vec3>> saved;
  if (o.dampingTime > 0) {
    for (std::size_t i = 0; i < n; ++i)
      if (sys.dragCoefficients()[i] != 0)
        saved[sys.ids()[i]] = {sys.dragCoefficients()[i], sys.fluidVelocities()[i]};
    for (std::size_t i = 0; i < n; ++i) {
      sys.dragCoefficients()[i] = sys.masses()[i] / o.dampingTime;
      sys.fluidVelocities()[i].setZero();
    }
  }
  const long long chunk = std::max(1LL, std::llround(o.checkInterval / dt));
  const long long maxSteps = std::llround(o.maxTime / dt);
  long long done = 0;
  while (done < maxSteps) {
    const long long k = std::min(chunk, maxSteps - done);
    sys.advance(double(k) * dt);
    done += k;
    // translational energy: the constant-torque rolling model (eq. 7) flips its torque every
    // step once a contact stops rolling, leaving a rotational chatter of ~1e-16 J per particle
    double ke = 0;
    for (std::size_t i = 0; i < sys.size(); ++i)
      ke += 0.5 * sys.masses()[i] * sys.velocities()[i].squaredNorm();
    if (ke / double(n) < threshold) break;
  }
  if (o.dampingTime > 0) {
    for (std::size_t i = 0; i < sys.size(); ++i) {
      auto it = saved.find(sys.ids()[i]);
      sys.dragCoefficients()[i] = it == saved.end() ? 0.0 : it->second.first;
      sys.fluidVelocities()[i] = it == saved.end() ? Vec3::Zero() : it->second.second;
    }
  }
  return double(done) * dt;
}

}  // namespace dem

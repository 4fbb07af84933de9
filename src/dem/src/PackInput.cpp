/**
 * @file PackInput.cpp
 * @brief demPackBed's input file and the packing sequence (insert, fall, damped settle, relax),
 *        which follows the paper's code (dt 5e-6 s) and LIGGGHTS' in.settle of the benchmark.
 */
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <ostream>
#include <cctype>
#include <set>
#include <sstream>
#include <vector>

#include "dem/Insertion.hpp"
#include "dem/PackBed.hpp"

namespace dem {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Levenshtein distance, for "did you mean" on a misspelled key
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

PackSpec readPackSpec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("demPackBed: cannot open input file '" + path + "'");
  PackSpec s;
  std::map<std::string, std::function<void(std::istream&)>> keys;
  auto num = [](double& d) { return [&d](std::istream& is) { is >> d; }; };
  keys["cylinderDiameter"] = num(s.cylinderDiameter);
  keys["cylinderHeight"] = num(s.cylinderHeight);
  keys["cylinderCentre"] = [&](std::istream& is) { is >> s.cx >> s.cy; };
  keys["floorZ"] = num(s.floorZ);
  keys["particleDiameter"] = num(s.particleDiameter);
  keys["density"] = num(s.density);
  keys["count"] = [&](std::istream& is) { is >> s.count; };
  keys["mass"] = num(s.mass);
  std::string shape = "constant";
  keys["diameterDistribution"] = [&](std::istream& is) { is >> shape; };
  keys["diameterStandardDeviation"] = num(s.diameters.stdDev);
  keys["diameterMin"] = num(s.diameters.min);
  keys["diameterMax"] = num(s.diameters.max);
  auto list = [](std::vector<double>& v) {
    return [&v](std::istream& is) {
      double x;
      while (is >> x) v.push_back(x);
      if (!is.eof()) return;  // a word that is not a number: bad value
      is.clear(std::ios::eofbit);
    };
  };
  keys["diameterValues"] = list(s.diameters.values);
  keys["diameterFractions"] = list(s.diameters.fractions);
  keys["youngsModulus"] = num(s.particle.youngsModulus);
  keys["poissonRatio"] = num(s.particle.poissonRatio);
  keys["restitution"] = num(s.particle.restitution);
  keys["slidingFriction"] = num(s.particle.slidingFriction);
  keys["rollingFriction"] = num(s.particle.rollingFriction);
  keys["wallYoungsModulus"] = num(s.wall.youngsModulus);
  keys["wallPoissonRatio"] = num(s.wall.poissonRatio);
  keys["wallRestitution"] = num(s.wall.restitution);
  keys["wallSlidingFriction"] = num(s.wall.slidingFriction);
  keys["wallRollingFriction"] = num(s.wall.rollingFriction);
  keys["timeStep"] = num(s.timeStep);
  keys["runTimeStep"] = num(s.runTimeStep);
  keys["fallTime"] = num(s.fallTime);
  keys["settleTime"] = num(s.settleTime);
  keys["dampingTime"] = num(s.dampingTime);
  keys["relaxTime"] = num(s.relaxTime);
  keys["insertionSolidFraction"] = num(s.insertionSolidFraction);
  keys["insertVelocity"] = num(s.insertVelocity);
  keys["seed"] = [&](std::istream& is) { is >> s.seed; };
  keys["threads"] = [&](std::istream& is) { is >> s.threads; };
  keys["output"] = [&](std::istream& is) { is >> s.output; };
  keys["vtp"] = [&](std::istream& is) { is >> s.vtp; };
  keys["expandFrom"] = [&](std::istream& is) { is >> s.expandFrom; };
  keys["expandSolidFraction"] = num(s.expandSolidFraction);
  std::set<std::string> seen;
  std::map<std::string, int> firstLine;
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream is(line);
    std::string key;
    if (!(is >> key)) continue;
    auto it = keys.find(key);
    const std::string where = path + ":" + std::to_string(ln) + ": ";
    if (it == keys.end()) {
      std::string valid, best;
      std::size_t bestD = std::string::npos;
      for (const auto& k : keys) {
        valid += " " + k.first;
        const std::size_t d = editDistance(key, k.first);
        if (d < bestD) {
          bestD = d;
          best = k.first;
        }
      }
      const std::string hint =
          bestD <= std::max<std::size_t>(2, key.size() / 3) ? " (did you mean '" + best + "'?)" : "";
      throw Error(where + "unknown key '" + key + "'" + hint + "; valid keys:" + valid);
    }
    if (!seen.insert(key).second)
      throw Error(where + "'" + key + "' is given twice (line " + std::to_string(firstLine[key]) +
                  " and here)");
    firstLine[key] = ln;
    it->second(is);
    if (is.fail()) throw Error(where + "bad value for '" + key + "'");
    std::string rest;
    if (is >> rest)
      throw Error(where + "unexpected '" + rest + "' after the value of '" + key + "'");
  }
  try {
    s.diameters.shape = diameterShape(shape);
  } catch (const Error& e) {
    throw Error(path + ": diameterDistribution: " + e.what());
  }
  using Shape = DiameterDistribution::Shape;
  const Shape sh = s.diameters.shape;
  // each shape's own entries, and no other
  const bool spread = sh == Shape::normal || sh == Shape::logNormal;
  auto refuse = [&](bool given, const char* key) {
    if (given)
      throw Error(path + ": '" + key + "' is not an entry of diameterDistribution " + shape);
  };
  refuse(!spread && s.diameters.stdDev != 0, "diameterStandardDeviation");
  refuse(!spread && s.diameters.min != 0, "diameterMin");
  refuse(!spread && s.diameters.max != 0, "diameterMax");
  refuse(sh != Shape::discrete && !s.diameters.values.empty(), "diameterValues");
  refuse(sh != Shape::discrete && !s.diameters.fractions.empty(), "diameterFractions");
  refuse(sh == Shape::discrete && s.particleDiameter != 0, "particleDiameter");
  if (sh != Shape::discrete && !(s.particleDiameter > 0))
    throw Error(path + ": particleDiameter must be given and > 0, got " +
                std::to_string(s.particleDiameter) + " m");
  s.diameters.mean = s.particleDiameter;
  try {
    DiameterEntryNames names;
    names.mean = "particleDiameter";
    names.stdDev = "diameterStandardDeviation";
    names.min = "diameterMin";
    names.max = "diameterMax";
    names.values = "diameterValues";
    names.fractions = "diameterFractions";
    s.diameters.check(names);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  if (sh == Shape::discrete) {
    // the number-mean diameter, for what needs one size (the insertion velocity's scale)
    s.particleDiameter = 0;
    for (std::size_t k = 0; k < s.diameters.values.size(); ++k)
      s.particleDiameter += s.diameters.fractions[k] * s.diameters.values[k];
  }
  if (!(s.density > 0)) throw Error(path + ": density must be given and > 0");
  if ((s.count == 0) == (s.mass == 0))
    throw Error(path + ": give either count (number of particles) or mass (kg), not " +
                std::string(s.count == 0 ? "neither" : "both"));
  if (s.mass < 0) throw Error(path + ": mass must be > 0, got " + std::to_string(s.mass) + " kg");
  if (s.output.empty()) throw Error(path + ": output (restart file to write) must be given");
  if (s.expandFrom.empty() != (s.expandSolidFraction == 0))
    throw Error(path + ": expandFrom and expandSolidFraction go together (" +
                (s.expandFrom.empty() ? "expandSolidFraction without expandFrom"
                                      : "expandFrom without expandSolidFraction") + ")");
  if (!s.expandFrom.empty() && !(s.expandSolidFraction > 0 && s.expandSolidFraction < 1))
    throw Error(path + ": expandSolidFraction must be in (0, 1), got " +
                std::to_string(s.expandSolidFraction));
  const double dMax = s.diameters.largest();
  if (!(s.cylinderDiameter > dMax))
    throw Error(path + ": cylinderDiameter must exceed the largest particle diameter");
  if (!(s.cylinderHeight > s.floorZ + dMax))
    throw Error(path + ": cylinderHeight must exceed floorZ by more than a diameter");
  s.particle.density = s.density;
  return s;
}

int setUpCylinder(System& sys, const PackSpec& spec) {
  Material p = spec.particle;
  p.density = spec.density;
  const int mp = sys.addMaterial(p);
  const int mw = sys.addMaterial(spec.wall);
  // particle-wall properties are the wall's own entries (the paper's input files: e 0.2,
  // mu_s 0.1, mu_r 0.3)
  sys.setPairProperties(mp, mw, spec.wall.restitution, spec.wall.slidingFriction,
                        spec.wall.rollingFriction);
  const double R = 0.5 * spec.cylinderDiameter;
  sys.addCylinderWall(spec.cx, spec.cy, R, 0.0, spec.cylinderHeight, mw, "cylinder");
  // the floor is the coupled column's floating wall (the DEM-only plane above the inlet's
  // calming zone): lsfbDemFoam takes the bed base and the smoothing barrier from it by name
  sys.addPlaneWall(Vec3(spec.cx, spec.cy, spec.floorZ), Vec3::UnitZ(), mw, 0.0, "floating");
  sys.addPlaneWall(Vec3(spec.cx, spec.cy, spec.cylinderHeight), -Vec3::UnitZ(), mw, 0.0, "top");
  return mp;
}

System packBed(const PackSpec& spec, std::ostream* log) {
  if (!spec.expandFrom.empty()) return expandBed(spec, log);
  System sys = insertBed(spec);
  settleBed(sys, spec, log);
  return sys;
}

System expandBed(const PackSpec& spec, std::ostream* log) {
  const System packed = System::readRestart(spec.expandFrom);
  const std::size_t n = packed.size();
  if (n == 0) throw Error("expandFrom " + spec.expandFrom + ": no particles");
  const auto& X = packed.positions();
  const auto& Rr = packed.radii();
  const double R = 0.5 * spec.cylinderDiameter, z0 = spec.floorZ;
  // b: the lowest particle bottom (a bed resting on the floor overlaps it a little)
  double volume = 0, r0 = Rr[0], top = z0, b = X[0][2] - Rr[0];
  std::size_t iTop = 0;
  for (std::size_t i = 0; i < n; ++i) {
    volume += 4.0 / 3.0 * kPi * std::pow(Rr[i], 3);
    r0 = std::min(r0, Rr[i]);
    b = std::min(b, X[i][2] - Rr[i]);
    if (X[i][2] + Rr[i] > top) {
      top = X[i][2] + Rr[i];
      iTop = i;
    }
  }
  // z' = floorZ + r0 + (z - b - r0) s: the lowest particle touches the floor, the top
  // particle's top is at floorZ + H, H the height of the mean solid fraction asked for
  const double H = volume / (spec.expandSolidFraction * kPi * R * R);
  const double from = X[iTop][2] - b - r0, to = H - Rr[iTop] - r0;
  const double packedFraction = volume / (kPi * R * R * (top - b));
  if (!(from > 0) || !(to >= from))
    throw Error("expandSolidFraction " + std::to_string(spec.expandSolidFraction) + ": the packed bed of " +
                spec.expandFrom + " (solid fraction " + std::to_string(packedFraction) +
                " to its top) is not denser than that");
  if (z0 + H > spec.cylinderHeight)
    throw Error("expandSolidFraction " + std::to_string(spec.expandSolidFraction) + ": the bed would reach " +
                std::to_string(z0 + H) + " m, above cylinderHeight " + std::to_string(spec.cylinderHeight) + " m");
  const double s = to / from;
  Settings st;
  st.timeStep = spec.runTimeStep > 0 ? spec.runTimeStep : spec.timeStep;
  st.threads = spec.threads;
  System sys(st);
  const int mp = setUpCylinder(sys, spec);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x(X[i][0], X[i][1], z0 + r0 + (X[i][2] - b - r0) * s);
    sys.addParticle(x, Vec3::Zero(), Rr[i], mp);
  }
  if (log)
    *log << "expanded " << n << " particles of " << spec.expandFrom << " (solid fraction "
         << packedFraction << " to its top) by " << s << " along the axis: solid fraction "
         << spec.expandSolidFraction << " from the floor to " << z0 + H << " m, at rest"
         << std::endl;
  return sys;
}

System insertBed(const PackSpec& spec) {
  Settings st;
  st.timeStep = spec.timeStep;
  st.threads = spec.threads;
  System sys(st);
  const int mp = setUpCylinder(sys, spec);
  DiameterDistribution dist = spec.diameters;
  if (dist.mean == 0 && dist.shape == DiameterDistribution::Shape::constant)
    dist.mean = spec.particleDiameter;  // a PackSpec filled in by code, not by readPackSpec
  const std::vector<double> d =
      spec.count > 0 ? drawDiameters(dist, spec.count, spec.seed)
                     : drawDiametersForMass(dist, spec.mass, spec.density, spec.seed);
  std::vector<double> radii(d.size());
  double volume = 0, rMax = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    radii[i] = 0.5 * d[i];
    rMax = std::max(rMax, radii[i]);
    volume += kPi / 6 * d[i] * d[i] * d[i];
  }
  if (dist.shape == DiameterDistribution::Shape::constant)  // as n V_p, to the last bit
    volume = double(d.size()) * (kPi / 6 * std::pow(dist.mean, 3));
  const double R = 0.5 * spec.cylinderDiameter;
  const double hIns = volume / (spec.insertionSolidFraction * kPi * R * R);
  CylinderRegion reg{spec.cx, spec.cy, R, spec.floorZ,
                     std::min(spec.floorZ + hIns + 2 * rMax, spec.cylinderHeight)};
  insertParticles(sys, reg, radii, mp, spec.seed, Vec3(0, 0, spec.insertVelocity));
  return sys;
}

void settleBed(System& sys, const PackSpec& spec, std::ostream* log) {
  const double R = 0.5 * spec.cylinderDiameter;
  auto report = [&](const char* phase, double time) {
    if (!log) return;
    const BedMeasures b = measureBed(sys, spec.cx, spec.cy, R, spec.floorZ, spec.cylinderHeight);
    *log << phase << ": t = " << time << " s, KE = " << sys.kineticEnergy() << " J, bed height "
         << b.height << " m, top " << b.topZ << " m, contacts/p " << b.contactsPerParticle
         << ", max overlap/d " << b.maxOverlapRatio << std::endl;
  };
  report("inserted", 0);
  SettleOptions fall;
  fall.maxTime = spec.fallTime;
  fall.kineticEnergyPerParticle = 1e-300;  // run the whole fall
  fall.checkInterval = 0.05;
  double tt = settle(sys, fall);
  report("fall", tt);
  if (spec.settleTime > 0) {
    SettleOptions damp;
    damp.maxTime = spec.settleTime;
    damp.dampingTime = spec.dampingTime;
    damp.checkInterval = 0.01;
    tt += settle(sys, damp);
    report("damped settle", tt);
  }
  const double runDt = spec.runTimeStep > 0 ? spec.runTimeStep : spec.timeStep;
  sys.setTimeStep(runDt);
  if (spec.relaxTime > 0) {
    const long long n = std::max(1LL, std::llround(spec.relaxTime / runDt));
    sys.advance(double(n) * runDt);
    tt += double(n) * runDt;
    report("relax", tt);
  }
}

BedMeasures measureBed(const System& sys, double cx, double cy, double radius, double floorZ,
                       double zTop) {
  BedMeasures b;
  const std::size_t n = sys.size();
  if (!n) return b;
  const auto& X = sys.positions();
  const auto& Rr = sys.radii();
  double vol = 0, dmean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    b.meanZ += X[i][2] - floorZ;
    b.topZ = std::max(b.topZ, X[i][2] + Rr[i] - floorZ);
    vol += 4.0 / 3.0 * kPi * std::pow(Rr[i], 3);
    dmean += 2 * Rr[i];
    const double rho = std::hypot(X[i][0] - cx, X[i][1] - cy);
    if (rho > radius || X[i][2] < floorZ || X[i][2] > zTop) ++b.outside;
  }
  b.meanZ /= double(n);
  dmean /= double(n);
  b.height = 2 * b.meanZ;
  b.solidFraction = vol / (kPi * radius * radius * b.height);
  // core: at least 2 d from the side wall, 2 d above the floor, 3 d below the mean top
  const double rc = radius - 2 * dmean, z0 = floorZ + 2 * dmean, z1 = floorZ + b.height - 3 * dmean;
  if (rc > 0 && z1 > z0) {
    double vin = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (std::hypot(X[i][0] - cx, X[i][1] - cy) < rc && X[i][2] > z0 && X[i][2] < z1)
        vin += 4.0 / 3.0 * kPi * std::pow(Rr[i], 3);
    b.coreSolidFraction = vin / (kPi * rc * rc * (z1 - z0));
  }
  b.contactsPerParticle = 2.0 * double(sys.stats().contacts) / double(n);
  b.maxOverlapRatio = sys.stats().maxOverlapRatio;
  return b;
}

}  // namespace dem

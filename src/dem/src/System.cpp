/**
 * @file System.cpp
 * @brief dem::System: set-up, materials and mixing rules (paper Table 1), checks, accessors,
 *        energies. The per-step work lives in the task files named in SystemImpl.hpp.
 */
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "SystemImpl.hpp"

namespace dem {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Hertz-Mindlin constants (paper sec. 2.1, Table 1). Table 1 as printed is garbled; the forms used
// are the standard ones of LIGGGHTS' "gran model hertz" and Lethe's "hertz_mindlin":
//   1/Y* = (1 - nu_i^2)/Y_i + (1 - nu_j^2)/Y_j
//   1/G* = 2 (2 - nu_i)(1 + nu_i)/Y_i + 2 (2 - nu_j)(1 + nu_j)/Y_j
//   k_n = 4/3 Y* sqrt(R* dn),  k_t = 8 G* sqrt(R* dn)
//   gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*),  S_n = 2 Y* sqrt(R* dn)
//   gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*),  S_t = 8 G* sqrt(R* dn)
//   beta = ln e / sqrt(ln^2 e + pi^2)
// With this damping the Hertz impact has restitution exactly e at any impact speed (checked by
// test NormalImpact.*).
// ---------------------------------------------------------------------------------------------
PairConstants makePairConstants(const Material& a, const Material& b, double restitution,
                                double muS, double muR) {
  PairConstants c;
  const double invY = (1 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                      (1 - b.poissonRatio * b.poissonRatio) / b.youngsModulus;
  const double invG = 2 * (2 - a.poissonRatio) * (1 + a.poissonRatio) / a.youngsModulus +
                      2 * (2 - b.poissonRatio) * (1 + b.poissonRatio) / b.youngsModulus;
  const double yStar = 1 / invY, gStar = 1 / invG;
  const double le = std::log(restitution);
  const double betaAbs = restitution >= 1 ? 0.0 : -le / std::sqrt(le * le + kPi * kPi);
  const double c56 = 2 * std::sqrt(5.0 / 6.0) * betaAbs;
  c.knFactor = 4.0 / 3.0 * yStar;
  c.ktFactor = 8.0 * gStar;
  c.gnFactor = c56 * std::sqrt(2 * yStar);
  c.gtFactor = c56 * std::sqrt(8 * gStar);
  c.muS = muS;
  c.muR = muR;
  c.yStar = yStar;
  c.restitution = restitution;
  return c;
}

namespace {
void checkContactPacking(const std::string& choice) {
  if (choice != "auto" && choice != "always" && choice != "never")
    throw Error("Settings::contactPacking '" + choice +
                "' is unknown; valid choices: auto always never");
}
}  // namespace

SystemImpl::SystemImpl(const Settings& s) : settings(s) {
  if (!(s.timeStep > 0)) throw Error("Settings::timeStep must be > 0, got " + fmt(s.timeStep));
  if (!(s.rayleighFraction > 0))
    throw Error("Settings::rayleighFraction must be > 0, got " + fmt(s.rayleighFraction));
  if (!(s.skinFraction > 0))
    throw Error("Settings::skinFraction must be > 0, got " + fmt(s.skinFraction));
  if (s.contactModel != "hertzMindlin")
    throw Error("Settings::contactModel '" + s.contactModel +
                "' is unknown; valid models: hertzMindlin");
  if (s.rollingModel != "constantTorque" && s.rollingModel != "none")
    throw Error("Settings::rollingModel '" + s.rollingModel +
                "' is unknown; valid models: constantTorque none");
  checkContactPacking(s.contactPacking);
  nThreads = s.threads > 0 ? s.threads : omp_get_max_threads();
  if (nThreads < 1) nThreads = 1;
  deferred.resize(nThreads);
}

void SystemImpl::updatePairTable() {
  const std::size_t nm = materials.size();
  pairTable.assign(nm * nm, PairConstants{});
  const bool rolling = settings.rollingModel == "constantTorque";
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b) {
      const Material& A = materials[a];
      const Material& B = materials[b];
      double e = std::min(A.restitution, B.restitution);
      double mus = std::min(A.slidingFriction, B.slidingFriction);
      double mur = std::min(A.rollingFriction, B.rollingFriction);
      for (const auto& o : overrides)
        if ((o.a == int(a) && o.b == int(b)) || (o.a == int(b) && o.b == int(a))) {
          e = o.restitution;
          mus = o.slidingFriction;
          mur = o.rollingFriction;
        }
      pairTable[a * nm + b] = makePairConstants(A, B, e, mus, rolling ? mur : 0.0);
    }
}

void SystemImpl::addParticleSlot(const Vec3& pos, const Vec3& vel, double radius, int material,
                                 std::int64_t pid) {
  originValid = false;  // a slot that no advance() has seen
  const double rho = materials[material].density;
  const double mass = rho * 4.0 / 3.0 * kPi * radius * radius * radius;
  // own particles come before the ghosts: the ghosts go (the lists are rebuilt, with them)
  if (size() > nOwned) truncateParticles(nOwned);
  // every per-particle array grows by a zero slot, then the new particle's own values
  const std::size_t n = size();
  forEachParticleArray([&](auto& a, unsigned) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    if (a.size() == n) a.push_back(zeroOf<T>());
  });
  x.back() = pos;
  v.back() = vel;
  r.back() = radius;
  m.back() = mass;
  invM.back() = 1.0 / mass;
  invI.back() = 1.0 / (0.4 * mass * radius * radius);
  id.back() = pid;
  mat.back() = material;
  xRef.back() = pos;
  nOwned = size();
  invalidate();
}

double SystemImpl::rayleighTime() const {
  // t_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)); smallest over particles.
  double tr = std::numeric_limits<double>::infinity();
  std::vector<double> rmin(materials.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < size(); ++i) rmin[mat[i]] = std::min(rmin[mat[i]], r[i]);
  for (std::size_t k = 0; k < materials.size(); ++k) {
    if (!std::isfinite(rmin[k])) continue;
    const Material& M = materials[k];
    const double G = M.youngsModulus / (2 * (1 + M.poissonRatio));
    tr =
        std::min(tr, kPi * rmin[k] * std::sqrt(M.density / G) / (0.1631 * M.poissonRatio + 0.8766));
  }
  return tr;
}

void SystemImpl::checkTimeStep(double dt) const {
  if (!(dt > 0)) throw Error("time step dt = " + fmt(dt) + " s must be > 0");
  const double tr = rayleighTime();
  if (!std::isfinite(tr)) return;
  if (dt > settings.rayleighFraction * tr)
    throw Error("time step dt = " + fmt(dt) + " s is too large: the Rayleigh time is t_R = " +
                fmt(tr) + " s, the largest safe dt is " + fmt(settings.rayleighFraction * tr) +
                " s (Settings::rayleighFraction = " + fmt(settings.rayleighFraction) + ")");
}

void SystemImpl::blewUp(std::size_t i, const std::string& what) const {
  const double tr = rayleighTime();
  std::ostringstream o;
  o << "the DEM blew up after " << stats.steps << " steps (t = " << fmt(stats.time)
    << " s): particle id " << id[i] << " at (" << x[i].transpose() << "), velocity ("
    << v[i].transpose() << "): " << what << ". dt_DEM = " << fmt(settings.timeStep) << " s is "
    << fmt(settings.timeStep / tr) << " of the Rayleigh time t_R = " << fmt(tr)
    << " s; the deepest overlap since it was last read was " << fmt(peakOverlap)
    << " of the diameter. Use a smaller time step";
  throw Error(o.str());
}

void SystemImpl::checkFinite(const char* where) const {
  for (std::size_t i = 0; i < owned(); ++i)
    if (!x[i].allFinite() || !v[i].allFinite())
      blewUp(i, std::string("a position or velocity is not finite ") + where);
}

void SystemImpl::checkRunaway(double reach) const {
  std::size_t worst = owned();
  double d2 = reach * reach;
  for (std::size_t i = 0; i < owned(); ++i) {
    const double e = (x[i] - xRef[i]).squaredNorm();
    if (!(e <= d2)) {  // (a non-finite one first)
      worst = i;
      if (!std::isfinite(e)) break;
      d2 = e;
    }
  }
  if (worst == owned()) return;
  std::ostringstream o;
  o << "it moved " << fmt(std::sqrt(d2))
    << " m since the neighbour list was built, more than a diameter beyond its skin in one"
       " step (it passes through its neighbours)";
  blewUp(worst, o.str());
}

void SystemImpl::checkSetUp() const {
  for (std::size_t i = 0; i < owned(); ++i)
    if (!x[i].allFinite() || !v[i].allFinite())
      throw Error("particle id " + std::to_string(id[i]) + " has a non-finite position/velocity");
  checkTimeStep(settings.timeStep);
  checkWalls();
  setUpChecked = true;
}

// ---------------------------------------------------------------------------------------------
// System: thin forwarding layer.
// ---------------------------------------------------------------------------------------------
System::System(const Settings& settings) : impl_(std::make_unique<SystemImpl>(settings)) {}
System::~System() = default;
System::System(System&&) noexcept = default;
System& System::operator=(System&&) noexcept = default;

namespace {
/// The checks of a material's values (addMaterial, setMaterialProperties).
void checkMaterialValues(const Material& mt) {
  if (!(mt.youngsModulus > 0))
    throw Error("material '" + mt.name + "': Young's modulus must be > 0, got " +
                fmt(mt.youngsModulus));
  if (!(mt.density >= 0))
    throw Error("material '" + mt.name + "': density must be > 0 (or 0 for a wall-only material), got " +
                fmt(mt.density));
  if (!(mt.poissonRatio > -1 && mt.poissonRatio < 0.5))
    throw Error("material '" + mt.name + "': Poisson ratio must be in (-1, 0.5), got " +
                fmt(mt.poissonRatio));
  if (!(mt.restitution > 0 && mt.restitution <= 1))
    throw Error("material '" + mt.name + "': restitution must be in (0, 1], got " +
                fmt(mt.restitution));
  if (!(mt.slidingFriction >= 0) || !(mt.rollingFriction >= 0))
    throw Error("material '" + mt.name + "': friction coefficients must be >= 0");
}
}  // namespace

int System::addMaterial(const Material& mt) {
  if (mt.name.empty()) throw Error("addMaterial: a material needs a name");
  for (const auto& o : impl_->materials)
    if (o.name == mt.name) throw Error("addMaterial: material '" + mt.name + "' already exists");
  checkMaterialValues(mt);
  impl_->materials.push_back(mt);
  impl_->updatePairTable();
  return int(impl_->materials.size()) - 1;
}

int System::materialIndex(const std::string& name) const {
  std::string known;
  for (std::size_t k = 0; k < impl_->materials.size(); ++k) {
    if (impl_->materials[k].name == name) return int(k);
    known += (k ? " " : "") + impl_->materials[k].name;
  }
  throw Error("unknown material '" + name +
              "'; known materials: " + (known.empty() ? "(none)" : known));
}

namespace {
void checkMaterial(const SystemImpl& s, int k, const char* what) {
  if (k < 0 || k >= int(s.materials.size()))
    throw Error(std::string(what) + ": unknown material index " + std::to_string(k) + " (" +
                std::to_string(s.materials.size()) + " materials defined)");
}
}  // namespace

int System::materialCount() const { return int(impl_->materials.size()); }
const Material& System::material(int k) const {
  checkMaterial(*impl_, k, "material");
  return impl_->materials[k];
}

void System::setMaterialProperties(int k, const Material& mt) {
  checkMaterial(*impl_, k, "setMaterialProperties");
  const Material& now = impl_->materials[k];
  if (mt.name != now.name)
    throw Error("setMaterialProperties: material " + std::to_string(k) + " is '" + now.name +
                "', not '" + mt.name + "' (a material's name cannot change)");
  if (mt.density != now.density)
    throw Error("material '" + now.name + "': the density cannot change (" + fmt(now.density) +
                " -> " + fmt(mt.density) + " kg/m3): the particles' masses hold it; build the "
                "bed again");
  checkMaterialValues(mt);
  impl_->materials[k] = mt;
  // the pair constants (stiffness, damping, friction) follow; an explicit pair override keeps
  // its restitution and friction
  impl_->updatePairTable();
}

void System::setPairProperties(int a, int b, double restitution, double slidingFriction,
                               double rollingFriction) {
  checkMaterial(*impl_, a, "setPairProperties");
  checkMaterial(*impl_, b, "setPairProperties");
  if (!(restitution > 0 && restitution <= 1))
    throw Error("setPairProperties: restitution must be in (0, 1], got " + fmt(restitution));
  if (!(slidingFriction >= 0) || !(rollingFriction >= 0))
    throw Error("setPairProperties: friction coefficients must be >= 0");
  impl_->overrides.push_back({a, b, restitution, slidingFriction, rollingFriction});
  impl_->updatePairTable();
}

int System::addPlaneWall(const Vec3& point, const Vec3& normal, int material, double halfExtent,
                         const std::string& name) {
  checkMaterial(*impl_, material, ("plane wall '" + name + "'").c_str());
  if (!(normal.norm() > 0)) throw Error("plane wall '" + name + "': normal has zero length");
  Wall wl;
  wl.type = WallType::Plane;
  wl.material = material;
  wl.name = name;
  wl.point = point;
  wl.normal = normal.normalized();
  wl.halfExtent = halfExtent;
  wl.history.assign(impl_->size(), Vec3::Zero());
  impl_->walls.push_back(std::move(wl));
  impl_->invalidate();
  return int(impl_->walls.size()) - 1;
}

int System::addCylinderWall(double cx, double cy, double radius, double zMin, double zMax,
                            int material, const std::string& name) {
  checkMaterial(*impl_, material, ("cylinder wall '" + name + "'").c_str());
  if (!(radius > 0)) throw Error("cylinder wall '" + name + "': radius must be > 0");
  if (!(zMax > zMin)) throw Error("cylinder wall '" + name + "': zMax must be > zMin");
  Wall wl;
  wl.type = WallType::Cylinder;
  wl.material = material;
  wl.name = name;
  wl.cx = cx;
  wl.cy = cy;
  wl.radius = radius;
  wl.zMin = zMin;
  wl.zMax = zMax;
  wl.history.assign(impl_->size(), Vec3::Zero());
  impl_->walls.push_back(std::move(wl));
  impl_->invalidate();
  return int(impl_->walls.size()) - 1;
}

int System::addStlWall(const std::string& path, int material, const std::string& name) {
  checkMaterial(*impl_, material, ("STL wall '" + name + "'").c_str());
  Wall wl;
  wl.type = WallType::Stl;
  wl.material = material;
  wl.name = name;
  wl.mesh.tri = readStl(path);
  wl.history.assign(impl_->size(), Vec3::Zero());
  impl_->walls.push_back(std::move(wl));
  impl_->invalidate();
  return int(impl_->walls.size()) - 1;
}

std::int64_t System::addParticle(const Vec3& position, const Vec3& velocity, double radius,
                                 int material) {
  if (!(radius > 0)) throw Error("addParticle: particle radius must be > 0, got " + fmt(radius));
  checkMaterial(*impl_, material, "addParticle");
  if (!(impl_->materials[material].density > 0))
    throw Error("addParticle: material '" + impl_->materials[material].name +
                "' has density 0 (a wall-only material)");
  if (!position.allFinite() || !velocity.allFinite())
    throw Error("addParticle: non-finite position or velocity");
  const std::int64_t pid = impl_->nextId++;
  impl_->addParticleSlot(position, velocity, radius, material, pid);
  return pid;
}

void System::checkSetUp() const { impl_->checkSetUp(); }

std::size_t System::size() const { return impl_->owned(); }
const std::vector<Vec3>& System::positions() const { return impl_->x; }
const std::vector<Vec3>& System::velocities() const { return impl_->v; }
const std::vector<Vec3>& System::angularVelocities() const { return impl_->w; }
const std::vector<Vec3>& System::forces() const { return impl_->f; }
const std::vector<double>& System::radii() const { return impl_->r; }
const std::vector<double>& System::masses() const { return impl_->m; }
const std::vector<std::int64_t>& System::ids() const { return impl_->id; }
const std::vector<int>& System::materials() const { return impl_->mat; }
const std::vector<int>& System::contactCounts() const { return impl_->contactCount; }
void System::setCouplingForce(std::size_t i, const CouplingForce& c) {
  SystemImpl& s = *impl_;
  s.fExt[i] = c.force;
  s.tExt[i] = c.torque;
  s.beta[i] = c.beta;
  s.uFluid[i] = c.fluidVelocity;
}
std::vector<Vec3>& System::externalForces() { return impl_->fExt; }
std::vector<Vec3>& System::externalTorques() { return impl_->tExt; }
std::vector<double>& System::dragCoefficients() { return impl_->beta; }
std::vector<Vec3>& System::fluidVelocities() { return impl_->uFluid; }
std::vector<int> System::previousSlots() const {
  const SystemImpl& s = *impl_;
  if (!s.originValid) return {};
  const std::int64_t me = s.decomp ? std::int64_t(s.decomp->rank()) : 0;
  const std::size_t n = s.origin.size() < s.owned() ? s.origin.size() : s.owned();
  std::vector<int> prev(n);
  for (std::size_t i = 0; i < n; ++i)
    prev[i] = (s.origin[i] >> 32) == me ? int(s.origin[i] & 0xffffffff) : -1;
  return prev;
}
std::vector<ParticleMemory>& System::memory() { return impl_->memory; }
const std::vector<ParticleMemory>& System::memory() const { return impl_->memory; }
const std::vector<Vec3>& System::dragForces() const { return impl_->dragForce; }
std::vector<Vec3>& System::mutableVelocities() { return impl_->v; }
std::vector<Vec3>& System::mutableAngularVelocities() { return impl_->w; }

void System::advance(double dtOuter) { impl_->advance(dtOuter); }
void System::step() {
  if (!impl_->setUpChecked) impl_->checkSetUp();
  impl_->prepareDrag();
  impl_->stepOnce();
}
double System::timeStep() const { return impl_->settings.timeStep; }
void System::setTimeStep(double dt) {
  impl_->checkTimeStep(dt);
  impl_->settings.timeStep = dt;
}
void System::setGravity(const Vec3& g) {
  // the stored forces stay those of the current state: only their gravity part changes
  if (impl_->forcesValid)
    for (std::size_t i = 0; i < impl_->size(); ++i)
      impl_->f[i] += impl_->m[i] * (g - impl_->settings.gravity);
  impl_->settings.gravity = g;
}
void System::setContactPacking(const std::string& choice) {
  checkContactPacking(choice);
  impl_->settings.contactPacking = choice;
}
void System::setRayleighFraction(double fraction) {
  if (!(fraction > 0))
    throw Error("Settings::rayleighFraction must be > 0, got " + fmt(fraction));
  const double before = impl_->settings.rayleighFraction;
  impl_->settings.rayleighFraction = fraction;
  try {
    impl_->checkTimeStep(impl_->settings.timeStep);
  } catch (const Error&) {
    impl_->settings.rayleighFraction = before;
    throw;
  }
}
double System::rayleighTime() const { return impl_->rayleighTime(); }
double System::maxSafeTimeStep() const { return impl_->maxSafeTimeStep(); }
const Stats& System::stats() const { return impl_->stats; }
std::size_t System::heldBytes() const {
  std::size_t b = 0;
  auto add = [&b](const auto& v) { b += v.capacity() * sizeof(v[0]); };
  SystemImpl& s = *impl_;
  s.forEachParticleArray([&](auto& a, unsigned) { add(a); });
  for (const auto& wl : s.walls) {
    add(wl.near);
    add(wl.nearTriStart);
    add(wl.nearTri);
    add(wl.mesh.tri);
    add(wl.mesh.binStart);
    add(wl.mesh.binTri);
  }
  add(s.nbrStart);
  add(s.nbrJ);
  add(s.nbrHist);
  add(s.rowBegin);
  add(s.innerStart);
  add(s.innerK);
  add(s.innerJ);
  add(s.innerI);
  add(s.innerH);
  add(s.xInner);
  add(s.haloSendStart);
  add(s.haloSendIdx);
  add(s.haloRecvStart);
  for (const auto& d : s.deferred) add(d);
  for (const auto& v : s.haloScratch.send) add(v);
  for (const auto& v : s.haloScratch.recv) add(v);
  const auto& n = s.nbrScratch;
  add(n.newToOld);
  add(n.oldStart);
  add(n.oldJ);
  add(n.count);
  add(n.oldHist);
  add(n.xs);
  add(n.rs);
  add(n.keep);
  add(n.weight);
  for (const auto& r : n.rowsJ) add(r);
  add(n.grid.start);
  add(n.grid.items);
  add(n.grid.cellOf);
  add(n.grid.fill);
  return b;
}
const Settings& System::settings() const { return impl_->settings; }
int System::threads() const { return impl_->nThreads; }
void System::setThreads(int n) {
  if (n < 1) throw Error("setThreads: need at least 1 thread, got " + std::to_string(n));
  impl_->nThreads = n;
  impl_->settings.threads = n;
  impl_->deferred.assign(n, {});
  if (impl_->listValid) impl_->partitionRows();
}
void System::setNeighbourSkins(double skinFraction, double innerSkinFraction) {
  if (!(skinFraction > 0))
    throw Error("setNeighbourSkins: skinFraction must be > 0, got " + fmt(skinFraction));
  if (!(innerSkinFraction > 0))
    throw Error("setNeighbourSkins: innerSkinFraction must be > 0, got " +
                fmt(innerSkinFraction));
  SystemImpl& s = *impl_;
  s.settings.skinFraction = skinFraction;
  s.settings.innerSkinFraction = innerSkinFraction;
  // the lists are rebuilt at the next step; the tangential histories are carried over
  s.listValid = false;
  s.innerValid = false;
}
const Timings& System::timings() const { return impl_->timings; }
int System::wallCount() const { return int(impl_->walls.size()); }

std::vector<System::PlaneWall> System::planeWalls() const {
  std::vector<PlaneWall> planes;
  for (const Wall& w : impl_->walls)
    if (w.type == WallType::Plane) planes.push_back(PlaneWall{w.name, w.point, w.normal});
  return planes;
}

std::vector<System::WallLoad> System::wallLoads(bool reset) {
  SystemImpl& s = *impl_;
  std::vector<WallLoad> out;
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const bool have = w < s.wallLoadSum.size() && s.wallLoadSamples > 0;
    out.push_back(WallLoad{s.walls[w].name,
                           have ? Vec3(s.wallLoadSum[w] / double(s.wallLoadSamples))
                                : Vec3(Vec3::Zero()),
                           have ? s.wallLoadSamples : 0});
  }
  if (reset) {
    for (auto& l : s.wallLoadSum) l.setZero();
    s.wallLoadSamples = 0;
  }
  return out;
}

double System::peakOverlapRatio(bool reset) {
  const double p = impl_->peakOverlap;
  if (reset) impl_->peakOverlap = 0;
  return p;
}

double System::kineticEnergy() const {
  const SystemImpl& s = *impl_;
  double e = 0;
  for (std::size_t i = 0; i < s.owned(); ++i)
    e += 0.5 * s.m[i] * s.v[i].squaredNorm() + 0.5 / s.invI[i] * s.w[i].squaredNorm();
  return e;
}

double System::potentialEnergyGravity() const {
  const SystemImpl& s = *impl_;
  double e = 0;
  for (std::size_t i = 0; i < s.owned(); ++i) e -= s.m[i] * s.settings.gravity.dot(s.x[i]);
  return e;
}

double System::elasticEnergy() const {
  return impl_->pairElasticEnergy() + impl_->wallElasticEnergy();
}

}  // namespace dem

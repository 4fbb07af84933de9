/**
 * @file System.hpp
 * @brief The public face of libdem: a soft-sphere DEM system that the
 *        coupling layer (src/demCoupling) drives.
 *
 * This header is the contract between libdem and its callers. libdem knows
 * nothing of OpenFOAM. A caller
 *   1. fills a Settings, adds materials, walls and particles,
 *   2. each coupling step reads positions/velocities/radii, sets per-particle
 *      fluid coupling (explicit force and torque, optionally an implicit drag
 *      coefficient beta and the fluid velocity at the particle),
 *   3. calls advance(dtOuter), which runs dtOuter/dt sub-steps of dt.
 *
 * Units are SI throughout. Vectors are Eigen::Vector3d.
 */
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem {

using Vec3 = Eigen::Vector3d;

/// Any bad input or impossible request: the message names the problem.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Mechanical properties of one particle type or wall (paper Table 1, Table 4).
struct Material {
  std::string name;
  double density = 0.0;          ///< kg/m3 (unused for walls)
  double youngsModulus = 0.0;    ///< Y, Pa
  double poissonRatio = 0.3;     ///< nu
  double restitution = 0.9;      ///< e, against a body of the same material
  double slidingFriction = 0.1;  ///< mu_s, Coulomb limit (eq. 5)
  double rollingFriction = 0.0;  ///< mu_r, constant-torque model (eq. 7)
};

/// Choices made once at start-up (the contact loop is compiled per choice).
struct Settings {
  double timeStep = 1e-5;            ///< dt_DEM, s
  Vec3 gravity = Vec3(0, 0, -9.81);  ///< m/s2
  /// Largest allowed dt as a fraction of the smallest Rayleigh time; a larger
  /// dt is refused with a message giving both.
  double rayleighFraction = 0.35;
  double skinFraction = 0.3;  ///< Verlet skin as a fraction of the largest diameter
  /// Skin of the inner (contact-candidate) list drawn from the Verlet list, as a fraction of the
  /// largest diameter; rebuilt when a particle moved more than half of it (>= skinFraction:
  /// no inner list). Only the cost depends on it, never the result.
  double innerSkinFraction = 0.05;
  int reorderEvery = 1000;  ///< re-sort particles along the cells every N rebuilds (0: never)
  int threads = 0;          ///< OpenMP threads (0: OMP_NUM_THREADS / all)
  /// Contact law: "hertzMindlin" (paper sec. 2.1); room for "linear" etc.
  std::string contactModel = "hertzMindlin";
  /// Rolling resistance: "constantTorque" (eq. 7) or "none"
  std::string rollingModel = "constantTorque";
  /// Contact loop: "auto" packs each block's candidates that may touch before the law while
  /// few of the Verlet list's entries touch (fluidized beds), "always" / "never" force one
  /// path (test_contact). Only the cost and the last bits of a force depend on it, never the
  /// physics. Not in a restart: a restarted system chooses "auto" (see setContactPacking).
  std::string contactPacking = "auto";
  /// Pair properties between two materials: "paper" = Table 1 mixing rules;
  /// restitution/friction of a pair default to the lower of the two unless
  /// set with setPairProperties().
};

/// A caller's record kept with each particle: it follows the particle through the re-orderings
/// and migrations of an advance() (the coupling layer keeps there the forces it set, to give
/// the fluid their reaction afterwards). libdem never reads it; it is not in the restart.
struct ParticleMemory {
  double value[24];
};

/// Read-only per-step statistics.
struct Stats {
  std::uint64_t steps = 0;  ///< sub-steps done since construction/restart
  double time = 0.0;        ///< simulated DEM time, s
  std::uint64_t neighbourRebuilds = 0;
  std::size_t contacts = 0;      ///< particle-particle contacts now
  std::size_t wallContacts = 0;  ///< particle-wall contacts now
  double maxOverlapRatio = 0.0;  ///< max overlap / diameter in the last step
  std::size_t ghosts = 0;        ///< ghost particles held now (decomposed runs)
  std::uint64_t migrated = 0;    ///< particles received from other ranks so far
};

/// Wall-clock seconds spent per task since construction/restart (a cheap built-in profile).
struct Timings {
  double integrate = 0;  ///< kicks, drift, force reset
  double neighbour = 0;  ///< neighbour-list rebuilds (binning, re-ordering, fine search)
  double pairs = 0;      ///< particle-particle contact forces
  double walls = 0;      ///< particle-wall contact forces
  double halo = 0;       ///< ghost refresh, migration and ghost selection (decomposed runs)
};

/**
 * @brief A domain decomposition owned by the caller (lsfbDemFoam: OpenFOAM's mesh
 *        decomposition, over MPI). libdem knows no MPI: it asks the decomposition whether a
 *        point is this rank's and which ranks lie near a point, and moves byte buffers between
 *        neighbouring ranks through it. Every rank calls the collective members in the same
 *        order (they are called from System::advance and System::setDecomposition only).
 *
 * A particle belongs to the rank whose sub-domain holds its centre; copies ("ghosts") of the
 * particles within contact range of a neighbour's sub-domain are refreshed every sub-step; a
 * particle that has left migrates, with its contact histories, at the next neighbour-list
 * build (every particle moves less than half the Verlet skin between two builds).
 */
class Decomposition {
 public:
  virtual ~Decomposition() = default;
  /// This rank.
  virtual int rank() const = 0;
  /// The ranks this one may exchange particles with (fixed for a run; the same relation on both
  /// sides: k is a neighbour of j if and only if j is one of k).
  virtual const std::vector<int>& neighbours() const = 0;
  /// Whether x lies in this rank's sub-domain. Exactly one rank answers yes for a point inside
  /// the domain (a point on a shared face goes to one of the two).
  virtual bool owns(const Vec3& x) const = 0;
  /// Append to `ranks` the neighbour ranks whose sub-domain may come within `range` of x: the
  /// ranks that need a ghost of a particle at x, and (range 0) where a particle that left this
  /// rank may be. More ranks than needed is correct (more ghosts), fewer is not.
  virtual void ranksNear(const Vec3& x, double range, std::vector<int>& ranks) const = 0;
  /// Collective: send[k] goes to neighbours()[k], recv[k] comes from neighbours()[k].
  virtual void exchange(const std::vector<std::vector<char>>& send,
                        std::vector<std::vector<char>>& recv) = 0;
  /// The same when each recv[k] already has the size of the message from neighbours()[k]
  /// (the ghost refresh of every sub-step): an implementation may skip sending the sizes.
  virtual void exchangeKnownSizes(const std::vector<std::vector<char>>& send,
                                  std::vector<std::vector<char>>& recv) {
    exchange(send, recv);
  }
  /// Collective: the sum / the maximum of a value over all ranks.
  virtual double sum(double local) = 0;
  virtual double max(double local) = 0;
};

class SystemImpl;

/**
 * @brief The DEM system. Particles are stored structure-of-arrays; index i is
 *        a storage slot that may change when particles are re-ordered, id(i)
 *        is the stable identity.
 */
class System {
 public:
  explicit System(const Settings& settings);
  ~System();
  System(System&&) noexcept;
  System& operator=(System&&) noexcept;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  // ---- set-up ---------------------------------------------------------------
  /// @return material index; throws on non-positive Y, negative density, nu out of (-1, 0.5),
  /// e out of (0, 1]. Density 0 makes a wall-only material (addParticle refuses it).
  int addMaterial(const Material& m);
  /// @return index of the material with this name; throws Error listing the known names
  int materialIndex(const std::string& name) const;
  /// Number of materials added.
  int materialCount() const;
  /// The material with index k; throws Error on an unknown index.
  const Material& material(int k) const;
  /// Replace the mechanical properties of material k (Y, nu, e, mu_s, mu_r) in a set-up that
  /// exists, e.g. a bed read from a restart: the pair constants follow at once, the contacts
  /// in progress go on with the new law. Throws Error on an unknown index, another name, a
  /// changed density (the particles' masses hold it) or values addMaterial refuses.
  void setMaterialProperties(int k, const Material& m);
  /// Override the restitution/friction used between materials a and b.
  void setPairProperties(int a, int b, double restitution, double slidingFriction,
                         double rollingFriction);

  /// Infinite plane (or bounded to |in-plane offset from point| <= halfExtent
  /// when halfExtent > 0); particles live on the side the normal points to.
  /// @return wall index
  int addPlaneWall(const Vec3& point, const Vec3& normal, int material, double halfExtent = 0.0,
                   const std::string& name = "plane");
  /// Inside of a finite vertical (z-axis) cylinder of the given radius
  /// centred on (cx, cy), from zMin to zMax (the side wall only; add planes
  /// for bottom and top).
  int addCylinderWall(double cx, double cy, double radius, double zMin, double zMax, int material,
                      const std::string& name = "cylinder");
  /// Triangulated surface from an ASCII or binary STL file.
  int addStlWall(const std::string& path, int material, const std::string& name = "stl");

  /// Add one particle; throws Error on radius <= 0 or unknown material.
  /// @return its stable id
  std::int64_t addParticle(const Vec3& position, const Vec3& velocity, double radius, int material);

  /// Throws Error if a particle overlaps a wall by more than its radius or
  /// lies outside every wall-bounded region, or if dt is unsafe. Called by
  /// advance() once automatically.
  void checkSetUp() const;

  // ---- domain decomposition (MPI runs; see Decomposition) --------------------
  /// Run as one rank of a decomposition; collective. A system holding every particle (each
  /// rank read the same packed bed) keeps those of its sub-domain: throws Error unless every
  /// particle is owned by exactly one rank. A system read from this rank's restart keeps its
  /// particles and ghosts (the exact restart of a decomposed run).
  void setDecomposition(std::shared_ptr<Decomposition> decomposition);
  /// Whether setDecomposition() was called.
  bool decomposed() const;
  /// Ghosts held: the per-particle arrays below are size() + ghostCount() long, the ghosts
  /// at the end (their slots change at every neighbour-list build; read-only for the caller).
  std::size_t ghostCount() const;

  // ---- the particles (SoA, index i in [0, size())) -----------------------
  /// Particles of this rank (all particles when not decomposed).
  std::size_t size() const;
  const std::vector<Vec3>& positions() const;
  const std::vector<Vec3>& velocities() const;
  const std::vector<Vec3>& angularVelocities() const;
  const std::vector<Vec3>& forces() const;  ///< total force of the last sub-step
  const std::vector<double>& radii() const;
  const std::vector<double>& masses() const;
  const std::vector<std::int64_t>& ids() const;
  const std::vector<int>& materials() const;
  const std::vector<int>& contactCounts() const;  ///< particle + wall contacts, last step

  // ---- fluid coupling: held constant over one advance() -----------------
  /// What a fluid (the coupling layer) gives one particle for the next advance(): the explicit
  /// force and torque (N, N m), and the implicit drag coefficient beta (kg/s) towards the fluid
  /// velocity u (beta = 0: none). One call sets all four, so none is left from a previous step.
  struct CouplingForce {
    Vec3 force = Vec3::Zero();
    Vec3 torque = Vec3::Zero();
    double beta = 0;
    Vec3 fluidVelocity = Vec3::Zero();
  };
  void setCouplingForce(std::size_t i, const CouplingForce& c);
  /// Explicit external force and torque on each particle (N, N m). Size = size() (plus the
  /// ghosts of a decomposed run: never resize these arrays).
  std::vector<Vec3>& externalForces();
  std::vector<Vec3>& externalTorques();
  /// Optional implicit drag: beta[i] (kg/s) and fluid velocity u[i]; each
  /// sub-step adds beta (u - v) with v treated implicitly in the velocity
  /// update, so a large beta stays stable. beta = 0 switches it off.
  std::vector<double>& dragCoefficients();
  std::vector<Vec3>& fluidVelocities();
  /// For each of this rank's particles now, its slot at the start of the last advance() (the
  /// re-orderings of the advance composed), or -1 for one that arrived from another rank
  /// during it: what a caller keeps per slot (e.g. the particle's cell) follows with this.
  /// Empty before the first advance().
  std::vector<int> previousSlots() const;
  /// The caller's record of each particle (ParticleMemory), zero for a new particle.
  std::vector<ParticleMemory>& memory();
  const std::vector<ParticleMemory>& memory() const;
  /// Mean implicit drag force beta (u - v) actually applied to each particle over the last
  /// advance() (N): its impulse is m dv minus the impulse of all other forces, so the fluid
  /// side can take exactly the opposite momentum. Zero where beta = 0.
  const std::vector<Vec3>& dragForces() const;

  // ---- direct edits (initial conditions, tests) -------------------------------
  /// Writable velocities / angular velocities (e.g. to start a particle rolling).
  std::vector<Vec3>& mutableVelocities();
  std::vector<Vec3>& mutableAngularVelocities();

  // ---- time stepping ---------------------------------------------------------
  /// Run round(dtOuter/dt) sub-steps; throws Error if dtOuter is not an
  /// integer multiple of dt (relative tolerance 1e-9). Decomposed: on return every particle
  /// of this rank lies in its sub-domain (those that crossed have migrated).
  void advance(double dtOuter);
  /// One sub-step of dt.
  void step();
  double timeStep() const;
  /// Change dt (e.g. a bed packed at 5e-6 s then run at 1e-5 s); checked
  /// against the Rayleigh limit like the initial one.
  void setTimeStep(double dt);
  /// Change gravity (e.g. to switch it off in a test).
  void setGravity(const Vec3& g);
  /// Smallest Rayleigh time over the particles, s.
  double rayleighTime() const;
  /// Largest dt accepted: Settings::rayleighFraction * rayleighTime().
  double maxSafeTimeStep() const;
  /// Change the guard of the time step (Settings::rayleighFraction; e.g. a time-step scan that
  /// goes past it on purpose). The current dt is checked against the new limit.
  void setRayleighFraction(double fraction);
  /// Change the contact loop's path (Settings::contactPacking: auto, always, never).
  void setContactPacking(const std::string& choice);
  /// OpenMP threads used.
  int threads() const;
  /// Use n threads from now on (results are deterministic for a given n).
  void setThreads(int n);
  /// Change the Verlet skin and the inner-list skin (fractions of the largest diameter, see
  /// Settings): only the cost changes, not the physics. The lists are rebuilt at the next step.
  void setNeighbourSkins(double skinFraction, double innerSkinFraction);
  /// Time spent per task.
  const Timings& timings() const;
  /// Number of walls added.
  int wallCount() const;
  /// The plane walls (name, a point, the unit normal into the particles' side), in the order
  /// added: the coupling finds the floating wall the bed rests on by its name.
  struct PlaneWall {
    std::string name;
    Vec3 point, normal;
  };
  std::vector<PlaneWall> planeWalls() const;
  /// The force the particles exert on a wall (the sum of its contacts' reactions; a bed at
  /// rest on a floor loads it with its weight), averaged over the force evaluations since the
  /// last call with reset = true (or since construction / restart), walls in the order added.
  /// On a decomposed system: this rank's particles only.
  struct WallLoad {
    std::string name;
    Vec3 force;
    std::uint64_t samples;  ///< force evaluations averaged
  };
  std::vector<WallLoad> wallLoads(bool reset);
  /// The largest overlap over the diameter (pairs: over r_i + r_j) of the force evaluations
  /// since the last call with reset = true (or since construction / restart): how well the
  /// time step resolves the hardest contact of an interval (Stats::maxOverlapRatio is the
  /// last step's only). On a decomposed system: this rank's contacts.
  double peakOverlapRatio(bool reset);
  const Stats& stats() const;
  const Settings& settings() const;
  /// Bytes reserved by the system's containers (capacity, not size): the per-particle arrays,
  /// the neighbour and inner lists with their tangential histories, the walls' lists, the
  /// halo lists and the list builds' scratch. It grows when a list outgrows its capacity and
  /// never shrinks: the memory a long run holds by design, next to the process's heap.
  std::size_t heldBytes() const;

  // ---- energies (tests, logs) --------------------------------------------------
  double kineticEnergy() const;  ///< translational + rotational
  double potentialEnergyGravity() const;
  double elasticEnergy() const;  ///< stored in the normal springs

  // ---- I/O -------------------------------------------------------------------
  /// Exact binary restart: a restarted run continues bit-identically.
  void writeRestart(const std::string& path) const;
  static System readRestart(const std::string& path);
  /// VTK PolyData of the particles (id, diameter, density, velocity, angular
  /// velocity, force, contact count, material), readable by ParaView and python3-vtk9.
  void writeVtp(const std::string& path) const;

 private:
  std::unique_ptr<SystemImpl> impl_;
};

/// Particles as columns (e.g. gathered from the ranks of a decomposed run), for writeVtp.
struct ParticleTable {
  std::vector<std::int64_t> id;
  std::vector<double> r;
  std::vector<Vec3> x, v, w, f;
  std::vector<int> contactCount, material;
  std::vector<double> density;  ///< kg/m3, the particle's material density
};

/// The particles of a table as VTK PolyData (the format of System::writeVtp).
void writeVtp(const std::string& path, const ParticleTable& table);

/// A .pvd time series of .vtp files.
class PvdSeries {
 public:
  explicit PvdSeries(std::string pvdPath);
  /// Append (time, file relative to the .pvd folder) and rewrite the .pvd.
  void add(double time, const std::string& vtpRelativePath);

 private:
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace dem

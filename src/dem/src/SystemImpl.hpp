/**
 * @file SystemImpl.hpp
 * @brief Internal state of a dem::System (not installed; used by the sources in src/).
 *
 * Layout (structure of arrays): one std::vector per per-particle quantity, index i = storage
 * slot. Everything that a restart needs to continue bit-identically lives here, and Restart.cpp
 * writes every member listed in serialise().
 *
 * The work of one sub-step is split by task, one source file each (as in Lethe):
 *   BroadSearch.cpp  cell lists (binning) and the periodic re-ordering along the cells,
 *   FineSearch.cpp   the Verlet (half) neighbour list, wall near-lists, history transfer,
 *   ContactForce.cpp the Hertz-Mindlin pair law (paper sec. 2.1, eqs. 4-7, Table 1),
 *   Walls.cpp        plane / cylinder / STL walls and the particle-wall law,
 *   Integrator.cpp   velocity Verlet with the implicit (exponential) drag update.
 */
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <limits>
#include <vector>

#include "CellGrid.hpp"
#include "dem/System.hpp"

namespace dem {

/// The value of a fresh slot of a per-particle array: zero (a zero vector for Vec3).
template <class T>
inline T zeroOf() {
  if constexpr (std::is_same<T, Vec3>::value)
    return Vec3::Zero();
  else
    return T{};
}

/// Pair constants of the Hertz-Mindlin law for two materials (Table 1 mixing rules).
struct PairConstants {
  double knFactor = 0;  ///< 4/3 Y*: k_n = knFactor sqrt(R* dn)
  double ktFactor = 0;  ///< 8 G*: k_t = ktFactor sqrt(R* dn)
  double gnFactor = 0;  ///< 2 sqrt(5/6) |beta| sqrt(2 Y*): gamma_n = gnFactor sqrt(m* sqrt(R* dn))
  double gtFactor = 0;  ///< 2 sqrt(5/6) |beta| sqrt(8 G*): gamma_t = gtFactor sqrt(m* sqrt(R* dn))
  double muS = 0;       ///< sliding friction (eq. 5)
  double muR = 0;       ///< rolling friction (eq. 7)
  double yStar = 0;     ///< effective Young's modulus Y*
  double restitution = 1;
};

/// Explicit pair override set by setPairProperties().
struct PairOverride {
  int a = 0, b = 0;
  double restitution = 0, slidingFriction = 0, rollingFriction = 0;
};

/// Triangulated wall (STL) with a uniform bin grid over its triangles.
struct TriMesh {
  std::vector<std::array<Vec3, 3>> tri;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  double bin = 0;
  std::array<int, 3> nb = {0, 0, 0};
  std::vector<int> binStart, binTri;  ///< CSR: triangles overlapping each bin
  void buildBins(double binSize);
};

enum class WallType : int { Plane = 0, Cylinder = 1, Stl = 2 };

struct Wall {
  WallType type = WallType::Plane;
  int material = 0;
  std::string name;
  // plane
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitZ();
  double halfExtent = 0;
  // cylinder
  double cx = 0, cy = 0, radius = 0, zMin = 0, zMax = 0;
  // STL
  TriMesh mesh;
  // --- per-particle state -------------------------------------------------
  std::vector<Vec3> history;  ///< tangential overlap of particle i against this wall (size N)
  std::vector<int> near;      ///< particles that may touch this wall until the next rebuild
  std::vector<int> nearTriStart, nearTri;  ///< STL only: candidate triangles of near[k] (CSR)
};

/// A contribution to a particle owned by another thread's range, applied after the loop.
struct Deferred {
  int j;
  double f[3];
  double t[3];
};

class SystemImpl {
 public:
  explicit SystemImpl(const Settings& s);

  // ---- settings, materials, walls ----------------------------------------------
  Settings settings;
  std::vector<Material> materials;
  std::vector<PairOverride> overrides;
  std::vector<PairConstants> pairTable;  ///< nMat x nMat, rebuilt by updatePairTable()
  std::vector<Wall> walls;

  // ---- particles (SoA) -------------------------------------------------------------
  std::vector<Vec3> x, v, w, f, t;  ///< position, velocity, angular velocity, force, torque
  std::vector<Vec3> fExt, tExt;     ///< caller's explicit force and torque
  std::vector<double> beta;         ///< implicit drag coefficient (kg/s)
  std::vector<Vec3> uFluid;         ///< fluid velocity for the implicit drag
  std::vector<Vec3> dragForce;      ///< mean drag force applied over the last advance()
  std::vector<ParticleMemory> memory;  ///< the caller's per-particle record (opaque here)
  /// Where each particle was at the start of the last advance(): rank << 32 | slot (permuted
  /// and migrated with it; System::previousSlots turns it into this rank's slots)
  std::vector<std::int64_t> origin;
  bool originValid = false;  ///< origin describes the last advance() (no particle added since)
  std::vector<double> r, m, invM, invI;
  std::vector<std::int64_t> id;
  std::vector<int> mat;
  std::vector<int> contactCount;
  std::vector<Vec3> xRef;       ///< positions at the last neighbour-list build
  std::vector<double> dragPhi;  ///< (1 - exp(-b h))/b per particle for this advance (scratch)
  std::vector<double> dragPhiFull;  ///< the same for a full step dt (fused kicks)
  /// What a per-particle array takes part in (forEachParticleArray).
  enum ArrayUse : unsigned {
    kPermute = 1,  ///< re-ordered with the particles
    kRestart = 2,  ///< written to / read from the restart file in the particle section
    kMigrate = 4,  ///< travels with a particle that moves to another rank
    kEvery = kPermute | kRestart | kMigrate,
    kRestartedWithWall = 8  ///< in the restart's wall section (the walls' histories)
  };
  /**
   * Every per-particle array, listed once: re-ordering (permute), the restart's particle
   * section (Restart.cpp, in this order), slot addition (addParticleSlot) and the packing of a
   * migrating particle all iterate this list, so a new per-particle quantity is one line here.
   * vis(array, uses) is called for each; an array whose size is not size() is scratch that is
   * not allocated yet (dragPhi before the first advance) and is skipped by the users. The
   * walls' tangential histories are per particle too (restarted with their wall).
   */
  template <class Visitor>
  void forEachParticleArray(Visitor&& vis) {
    vis(x, kEvery);
    vis(v, kEvery);
    vis(w, kEvery);
    vis(f, kEvery);
    vis(t, kEvery);
    vis(fExt, kEvery);
    vis(tExt, kEvery);
    vis(beta, kEvery);
    vis(uFluid, kEvery);
    vis(dragForce, kEvery);
    vis(r, kEvery);
    vis(m, kEvery);
    vis(invM, kEvery);
    vis(invI, kEvery);
    vis(id, kEvery);
    vis(mat, kEvery);
    vis(contactCount, kEvery);
    vis(xRef, kEvery);
    vis(dragPhi, kPermute | kMigrate);      // scratch of one advance(), needed by its kicks
    vis(dragPhiFull, kPermute | kMigrate);  // (a migrant arrives in the middle of one)
    vis(memory, kPermute | kMigrate);       // the caller's, valid between two advance()s
    vis(origin, kPermute | kMigrate);       // set by each advance(), for previousSlots()
    for (auto& wl : walls) vis(wl.history, kPermute | kMigrate | kRestartedWithWall);
  }
  bool hasDrag = false;
  bool hasExternalForce = false;   ///< some fExt is non-zero (set by prepareDrag each advance)
  bool hasExternalTorque = false;  ///< some tExt is non-zero
  std::int64_t nextId = 0;

  // ---- neighbour list (half list, j > i, CSR by i) and tangential histories ---------------
  std::vector<int> nbrStart;  ///< size N+1
  std::vector<int> nbrJ;
  std::vector<Vec3> nbrHist;  ///< tangential overlap of i relative to j (eq. 4, 5)
  /// row range r is [rowBegin[r], rowBegin[r+1]), handled by thread r % nThreads
  std::vector<int> rowBegin;
  /// inner list: the entries k of the Verlet list whose pair is within R_i + R_j + innerSkin
  std::vector<int> innerStart, innerK;
  std::vector<int> innerJ;     ///< partner of each inner entry (= nbrJ[innerK[e]])
  std::vector<int> innerI;     ///< row (particle i) of each inner entry
  /// tangential overlap of each inner entry: while innerHistoryLive, the copy the contact loop
  /// advances; syncInnerHistory() writes it back to nbrHist (rebuilds, restart)
  std::vector<Vec3> innerH;
  bool innerHistoryLive = false;
  std::vector<Vec3> xInner;  ///< positions at the last inner build
  bool innerValid = false;
  double innerSkin = 0;
  double innerRefDisp = 0;  ///< max |xInner - xRef| at the last inner build
  bool listValid = false;
  double skin = 0;
  bool mono = false;  ///< all particles of one radius and mass (set at each build)
  double monoRadius = 0, monoMass = 0;
  int monoMaterial = -1;  ///< the one material of all particles, -1 if several
  std::uint64_t rebuildsSinceReorder = 0;

  // ---- domain decomposition (Halo.cpp); not decomposed: no decomp, nOwned == size() ---------
  std::shared_ptr<Decomposition> decomp;
  bool haloState = false;  ///< the arrays hold ghosts and halo lists (decomposed, or its restart)
  std::size_t nOwned = 0;  ///< slots [0, nOwned) are this rank's particles, the rest ghosts
  /// per neighbour k (index into decomp->neighbours()): the owned slots sent to it as ghosts,
  /// haloSendIdx[haloSendStart[k] .. haloSendStart[k+1]), and the ghosts it sends, slots
  /// nOwned + [haloRecvStart[k], haloRecvStart[k+1]), in the same order
  std::vector<int> haloSendStart, haloSendIdx, haloRecvStart;
  /// Tangential histories that arrived with migrating particles at this build, keyed by the
  /// two ids (history of the first relative to the second); scratch of rebuildNeighbours().
  struct IdPairHash {
    std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& p) const {
      return std::hash<std::int64_t>()(p.first * 1000003 ^ p.second);
    }
  };
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, Vec3, IdPairHash> migratedHistory;
  struct HaloScratch {
    std::vector<std::vector<char>> send, recv;
  } haloScratch;  ///< buffers of the ghost refresh (scratch, not state)
  /// Particles of this rank.
  std::size_t owned() const { return nOwned; }

  // ---- bookkeeping ----------------------------------------------------------------------------
  Stats stats;
  Timings timings;
  bool forcesValid = false;  ///< f, t hold the forces at the current positions
  mutable bool setUpChecked = false;
  int nThreads = 1;
  std::vector<std::vector<Deferred>> deferred;  ///< per row range (scratch, not state)
  /// per thread: the contact block buffers of ContactForce.cpp (scratch, not state)
  struct PairScratch {
    std::shared_ptr<void> in, out;
  };
  /// Buffers of the list builds, kept between builds: fresh allocations of this size are pages
  /// the kernel must fault in each time (tens of ms per build in a VM). Scratch, not state.
  struct NeighbourScratch {
    std::vector<int> newToOld, oldStart, oldJ, count;
    std::vector<Vec3> oldHist, xs;
    std::vector<double> rs;
    std::vector<std::vector<int>> rowsJ;
    std::vector<std::uint8_t> keep;
    std::vector<double> weight;
    CellGrid grid;
  } nbrScratch;
  std::vector<PairScratch> pairScratch;
  /// Whether this force evaluation packs the candidates that may touch before the law
  /// (ContactForce.cpp): set by forces() from the previous evaluation's contacts over the
  /// Verlet list's entries, both held by a restart, so a restarted run chooses as the
  /// continuous one. Not state.
  bool packPairs = true;
  /// force of the particles on each wall summed over the force evaluations since the last
  /// System::wallLoads(reset), and their number (not state: a restart starts a new sum)
  std::vector<Vec3> wallLoadSum;
  std::uint64_t wallLoadSamples = 0;
  std::vector<Vec3> wallLoadScratch;  ///< per row range and wall, of one force evaluation
  /// largest overlap / (r_i + r_j) of the force evaluations since the last
  /// System::peakOverlapRatio(reset) (not state either)
  double peakOverlap = 0;
  /// Farthest a particle may be from its list reference position before it counts as blown
  /// up: skin/2 plus a diameter (set with the Verlet list, whose skin and largest radius it
  /// takes)
  double runawayReach = std::numeric_limits<double>::infinity();

  // ---- operations ----------------------------------------------------------------------------
  std::size_t size() const { return x.size(); }
  void addParticleSlot(const Vec3& pos, const Vec3& vel, double radius, int material,
                       std::int64_t pid);
  void updatePairTable();
  const PairConstants& pair(int a, int b) const {
    return pairTable[static_cast<std::size_t>(a) * materials.size() + b];
  }
  double rayleighTime() const;
  /// Largest particle radius (the lists' cell size and skins are fractions of its diameter).
  double maxRadius() const;
  /// Skin of the inner list, m (Settings::innerSkinFraction, at most the Verlet skin).
  double innerSkinLength() const {
    return std::min(settings.innerSkinFraction, settings.skinFraction) * 2 * maxRadius();
  }
  double maxSafeTimeStep() const { return settings.rayleighFraction * rayleighTime(); }
  void checkTimeStep(double dt) const;
  void checkSetUp() const;
  /// Throws an Error naming the first owned particle whose position or velocity is not finite
  /// (the integration blew up), with dt over the Rayleigh time and the deepest overlap so far
  void checkFinite(const char* where) const;
  /// Throws that Error for the owned particle farthest from its list reference position if it
  /// lies beyond reach (a particle that moved more than a diameter in one step)
  void checkRunaway(double reach) const;
  /// The Error of a blown-up integration, about particle slot i
  [[noreturn]] void blewUp(std::size_t i, const std::string& what) const;
  void invalidate() {
    listValid = false;
    innerValid = false;
    forcesValid = false;
    setUpChecked = false;
  }

  // BroadSearch.cpp
  /// Permutation new index -> old index that sorts the particles along the cells.
  std::vector<int> cellOrder(double cellSize) const;
  /// Apply a permutation (new -> old) to every per-particle array.
  void permute(const std::vector<int>& newToOld);

  // Halo.cpp (decomposed runs)
  /// At a neighbour-list build: drop the ghosts, send away the particles that left this rank
  /// (with their contact histories), take in those that arrived, re-order the particles along
  /// the cells if `reorder`, and fetch the ghosts. newToOld gets, for each slot after it, the
  /// slot the particle had before (-1: it was not here).
  void exchangeHalo(bool reorder, double cellSize, std::vector<int>& newToOld);
  /// Every sub-step after the drift: the ghosts' positions and velocities from their owners.
  /// @return the largest squared displacement of a ghost since the last inner-list build
  double refreshGhosts();
  /// Keep the particles of this rank's sub-domain (setDecomposition on a full system).
  void distribute();
  /// Shrink every per-particle array to its first n slots.
  void truncateParticles(std::size_t n);
  /// Keep the slots with keep[i] != 0, in order.
  void compactParticles(const std::vector<std::uint8_t>& keep);
  /// Whether the collective neighbour-list decision says rebuild (or of the local ones).
  bool anyRank(bool local) const { return decomp ? decomp->max(local ? 1.0 : 0.0) > 0 : local; }

  // FineSearch.cpp
  void rebuildNeighbours();
  /// mono / monoRadius / monoMass / monoMaterial from the particles (the law's fast paths)
  void classifyParticles();
  void rebuildInner();
  void syncInnerHistory();
  void buildWallNearLists();
  void partitionRows();

  // ContactForce.cpp
  /// Pairs, walls, deferred reactions and (kick) the closing half kick, one parallel region.
  /// @return seconds of thread 0 in pairs + walls (profile)
  double forces(double dtHistory, bool kick);
  void pairRange(int range, double dt, std::size_t& contacts, double& maxOv);
  void applyDeferred(int range);
  double pairElasticEnergy() const;

  // Walls.cpp
  /// The walls' contacts of row range `range`; load[w] gets the force the particles exert on
  /// wall w (the sum of the reactions).
  void wallRange(int range, double dt, std::size_t& contacts, double& maxOv, Vec3* load);
  double wallElasticEnergy() const;
  void checkWalls() const;

  // Integrator.cpp
  void prepareDrag();
  void resetForces();
  /// One kick of the particles of a row range (Integrator.cpp): the closing half kick, the
  /// opening half kick and the drift, or inside an advance() the closing half kick of the
  /// previous sub-step fused with the opening one of this sub-step (same forces: one pass).
  enum class Kick { Closing, Opening, Fused };
  void kickRange(int range, Kick kind, double& dispInner2);
  /// One sub-step; inside an advance() the closing half kick of a sub-step is fused with the
  /// opening half kick of the next, so the velocities are synchronised only at its end.
  void stepOnce(bool firstOfAdvance = true, bool lastOfAdvance = true);
  void advance(double dtOuter);
  double maxDisplacement2() const;
};

/// Hertz-Mindlin pair constants for two materials (Table 1), e/mu chosen by the caller.
PairConstants makePairConstants(const Material& a, const Material& b, double restitution,
                                double muS, double muR);

/// Closest point on triangle (a, b, c) to p.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Read an ASCII or binary STL file into triangles; throws Error naming the file.
std::vector<std::array<Vec3, 3>> readStl(const std::string& path);

}  // namespace dem

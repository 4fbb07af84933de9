/**
 * @file test_halo.cpp
 * @brief Domain decomposition (Halo.cpp): ghosts, migration with contact histories, the
 *        particle count, the restart of a decomposed run. The ranks are threads of this process
 *        that exchange their buffers through memory (libdem sees only the Decomposition
 *        interface; lsfbDemFoam implements it over MPI), so the test needs no mpirun. Each
 *        decomposed run is compared with the same system run serially: the reference is the
 *        serial engine, which the other libdem tests check against Hertz theory and LIGGGHTS.
 */
#include <gtest/gtest.h>

#include <condition_variable>
#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include "TestUtil.hpp"
#include "dem/Insertion.hpp"

using namespace demtest;
using dem::Vec3;

namespace {

/// The memory the ranks of one test exchange through, and a barrier.
class Hub {
 public:
  explicit Hub(int n) : n_(n), box_(n, std::vector<std::vector<char>>(n)), val_(n, 0.0) {}
  int size() const { return n_; }
  void barrier() {
    std::unique_lock<std::mutex> l(m_);
    const long gen = gen_;
    if (++count_ == n_) {
      count_ = 0;
      ++gen_;
      cv_.notify_all();
    } else {
      cv_.wait(l, [&] { return gen != gen_; });
    }
  }
  std::vector<char>& box(int from, int to) { return box_[from][to]; }
  double& value(int rank) { return val_[rank]; }
  std::uint64_t messages = 0;  ///< exchange() calls of rank 0 (ghost refreshes + builds)

 private:
  int n_;
  std::mutex m_;
  std::condition_variable cv_;
  int count_ = 0;
  long gen_ = 0;
  std::vector<std::vector<std::vector<char>>> box_;
  std::vector<double> val_;
};

/// Slabs along x: rank k owns cuts[k] <= x < cuts[k+1] (cuts[0] = -inf, cuts[n] = +inf).
class Slabs : public dem::Decomposition {
 public:
  Slabs(Hub& hub, int rank, std::vector<double> cuts) : hub_(hub), rank_(rank), cuts_(cuts) {
    // neighbours: every other rank (the test's ranks are few; ranksNear picks by distance)
    for (int k = 0; k < hub.size(); ++k)
      if (k != rank) nb_.push_back(k);
  }
  int rank() const override { return rank_; }
  const std::vector<int>& neighbours() const override { return nb_; }
  bool owns(const Vec3& x) const override { return slabOf(x[0]) == rank_; }
  void ranksNear(const Vec3& x, double range, std::vector<int>& out) const override {
    for (int k : nb_) {
      const double lo = k == 0 ? -1e300 : cuts_[k - 1], hi = k == hub_.size() - 1 ? 1e300 : cuts_[k];
      const double d = x[0] < lo ? lo - x[0] : (x[0] >= hi ? x[0] - hi : 0.0);
      if (d <= range) out.push_back(k);
    }
  }
  void exchange(const std::vector<std::vector<char>>& send,
                std::vector<std::vector<char>>& recv) override {
    for (std::size_t k = 0; k < nb_.size(); ++k) hub_.box(rank_, nb_[k]) = send[k];
    hub_.barrier();
    recv.resize(nb_.size());
    for (std::size_t k = 0; k < nb_.size(); ++k) recv[k] = hub_.box(nb_[k], rank_);
    if (rank_ == 0) ++hub_.messages;
    hub_.barrier();
  }
  double sum(double v) override { return reduce(v, false); }
  double max(double v) override { return reduce(v, true); }

 private:
  int slabOf(double x) const {
    int k = 0;
    while (k < int(cuts_.size()) && x >= cuts_[k]) ++k;
    return k;
  }
  double reduce(double v, bool isMax) {
    hub_.value(rank_) = v;
    hub_.barrier();
    double r = isMax ? -1e300 : 0.0;
    for (int k = 0; k < hub_.size(); ++k)
      r = isMax ? std::max(r, hub_.value(k)) : r + hub_.value(k);
    hub_.barrier();
    return r;
  }
  Hub& hub_;
  int rank_;
  std::vector<double> cuts_;  ///< interior cuts, size n - 1
  std::vector<int> nb_;
};

/// One thread per rank, each running body(rank, decomposition); rethrows a rank's exception.
void runRanks(int n, std::vector<double> cuts,
              const std::function<void(int, std::shared_ptr<Slabs>)>& body, Hub** hubOut = nullptr) {
  Hub hub(n);
  if (hubOut) *hubOut = nullptr;
  std::vector<std::exception_ptr> err(n);
  std::vector<std::thread> th;
  for (int k = 0; k < n; ++k)
    th.emplace_back([&, k] {
      try {
        body(k, std::make_shared<Slabs>(hub, k, cuts));
      } catch (...) {
        err[k] = std::current_exception();
      }
    });
  for (auto& t : th) t.join();
  for (auto& e : err)
    if (e) std::rethrow_exception(e);
}

struct State {
  Vec3 x, v, w;
};
using ById = std::map<std::int64_t, State>;

void collect(const dem::System& s, ById& out, std::mutex& m) {
  std::lock_guard<std::mutex> l(m);
  for (std::size_t i = 0; i < s.size(); ++i)
    out[s.ids()[i]] = State{s.positions()[i], s.velocities()[i], s.angularVelocities()[i]};
}

double maxDifference(const ById& a, const ById& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (const auto& [pid, s] : a) {
    const auto it = b.find(pid);
    if (it == b.end()) return 1e300;
    d = std::max(d, (s.x - it->second.x).norm());
  }
  return d;
}

const double kR = 0.5 * 3.09e-3;

dem::System box(double dt = 1e-5) {
  dem::Settings st;
  st.timeStep = dt;
  st.threads = 1;
  st.reorderEvery = 3;  // re-ordering between migrations as well
  dem::System s(st);
  const int pm = s.addMaterial(alumina());
  const int wm = s.addMaterial(dem::Material{"wall", 0.0, 1e7, 0.3, 0.2, 0.1, 0.3});
  s.setPairProperties(pm, wm, 0.2, 0.1, 0.3);
  s.addPlaneWall(Vec3::Zero(), Vec3::UnitZ(), wm, 0, "floor");
  return s;
}

}  // namespace

// Two particles collide head on across the boundary x = 0: the same impulse as in serial.
TEST(Halo, CollisionAcrossTheBoundaryAsInSerial) {
  auto make = [] {
    dem::System s = box();
    s.setGravity(Vec3::Zero());
    s.addParticle(Vec3(-1.2 * kR, 0, 0.01), Vec3(0.5, 0, 0), kR, 0);
    s.addParticle(Vec3(1.2 * kR, 2e-4, 0.01), Vec3(-0.5, 0, 0), kR, 0);
    return s;
  };
  ById serial, parallel;
  std::mutex m;
  dem::System a = make();
  a.advance(2e-3);
  collect(a, serial, m);
  runRanks(2, {0.0}, [&](int, std::shared_ptr<Slabs> d) {
    dem::System s = make();
    s.setDecomposition(d);
    EXPECT_EQ(s.size(), 1u);
    s.advance(2e-3);
    collect(s, parallel, m);
  });
  ASSERT_EQ(parallel.size(), 2u);
  for (const auto& [pid, st] : serial) {
    EXPECT_NEAR((st.v - parallel[pid].v).norm(), 0.0, 1e-12) << "velocity of particle " << pid;
    EXPECT_NEAR((st.w - parallel[pid].w).norm(), 0.0, 1e-9) << "spin of particle " << pid;
  }
  EXPECT_LT(serial[0].v[0], 0.0);  // they did collide (and bounced)
}

// Two particles held together by external forces fly across the boundary one after the
// other: pressed together along their line of centres n, sheared along t = z x n below the
// friction limit, with the torques that balance the shear, so they translate without turning
// and their tangential spring stays loaded at T / k_t. The pair is split between the ranks for
// a while, then both migrate with their pair history: without it the spring would let go, and
// the particles would slip and spin.
TEST(Halo, ParticlesCrossingKeepVelocityAndContactHistory) {
  const double m = sphereMass(kR, 3586.0);
  const Vec3 xA(-0.007, 0, 0.01);
  const Vec3 n = Vec3(0.6, std::sqrt(1.0 - 0.36), 0);  // from A to B
  const Vec3 t = Vec3::UnitZ().cross(n);
  auto make = [&] {
    dem::System s = box();
    s.setGravity(Vec3::Zero());
    s.addParticle(xA, Vec3(0.15, 0, 0), kR, 0);
    s.addParticle(xA + 1.99999 * kR * n, Vec3(0.15, 0, 0), kR, 0);
    return s;
  };
  const double F = m * 9.81, T = 0.03 * m * 9.81;  // T < mu_s F = 0.1 F
  auto load = [&](dem::System& s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double sign = s.ids()[i] == 0 ? 1.0 : -1.0;
      s.externalForces()[i] = sign * (F * n + T * t);
      s.externalTorques()[i] = kR * T * Vec3::UnitZ();
    }
  };
  ById serial, parallel;
  std::mutex m2;
  dem::System a = make();
  for (int k = 0; k < 100; ++k) {
    load(a);
    a.advance(1e-3);
  }
  collect(a, serial, m2);
  std::uint64_t migrated = 0;
  runRanks(2, {0.0}, [&](int rank, std::shared_ptr<Slabs> d) {
    dem::System s = make();
    s.setDecomposition(d);
    for (int k = 0; k < 100; ++k) {
      load(s);
      s.advance(1e-3);
    }
    collect(s, parallel, m2);
    std::lock_guard<std::mutex> l(m2);
    if (rank == 1) migrated = s.stats().migrated;
  });
  EXPECT_EQ(migrated, 2u) << "both particles should have moved to rank 1";
  for (const auto& [pid, st] : serial) {
    EXPECT_GT(st.x[0], 0.002) << "particle " << pid << " did not cross";
    EXPECT_LT((st.x - parallel[pid].x).norm(), 1e-11) << "position of particle " << pid;
    EXPECT_LT((st.v - parallel[pid].v).norm(), 1e-9) << "velocity of particle " << pid;
    EXPECT_LT((st.w - parallel[pid].w).norm(), 1e-6) << "spin of particle " << pid;
  }
  // the pair held together through the migration
  EXPECT_LT((serial[1].x - serial[0].x).norm(), 2 * kR);
}

// A bed stirred by a swirling fluid, on three ranks. This granular flow is chaotic (in serial,
// a change of 1e-15 m/s in one particle's velocity grows to 1e-10 m within one coupling step
// and 1e-7 m within two), so the decomposed run is compared with the serial one at round-off
// after the first coupling step, and statistically after ten, with particles migrating; the
// count is conserved.
TEST(Halo, StirredBedOnThreeRanksAsInSerial) {
  auto make = [] {
    dem::System s = box();
    const int wm = 1;
    s.addCylinderWall(0, 0, 0.012, 0, 0.2, wm);
    dem::insertParticles(s, dem::CylinderRegion{0, 0, 0.012, 0, 0.06}, 500, kR, 0, 7,
                         Vec3(0, 0, -0.3));
    s.advance(0.1);  // settled into a bed before the comparison starts
    for (std::size_t i = 0; i < s.size(); ++i) {
      // a swirling fluid (20 rad/s about the axis) that stirs the bed across the cuts
      const Vec3& p = s.positions()[i];
      s.externalForces()[i] = Vec3(0, 0, 0.2 * s.masses()[i] * 9.81);
      s.dragCoefficients()[i] = s.masses()[i] / 0.05;
      s.fluidVelocities()[i] = Vec3(-20 * p[1], 20 * p[0], 0.01);
    }
    return s;
  };
  auto meanOf = [](const ById& b, int d, bool velocity) {
    double m = 0;
    for (const auto& e : b) m += velocity ? e.second.v[d] : e.second.x[d];
    return m / double(b.size());
  };
  ById serial1, serial10, parallel1, parallel10;
  std::mutex m;
  dem::System a = make();
  a.advance(1e-3);
  collect(a, serial1, m);
  for (int k = 1; k < 10; ++k) a.advance(1e-3);
  collect(a, serial10, m);
  std::uint64_t migrated = 0, ghosts = 0;
  runRanks(3, {-0.003, 0.004}, [&](int, std::shared_ptr<Slabs> d) {
    dem::System s = make();
    s.setDecomposition(d);
    s.advance(1e-3);
    collect(s, parallel1, m);
    for (int k = 1; k < 10; ++k) s.advance(1e-3);
    collect(s, parallel10, m);
    std::lock_guard<std::mutex> l(m);
    migrated += s.stats().migrated;
    ghosts += s.ghostCount();
  });
  EXPECT_EQ(parallel10.size(), 500u);
  // the stirred bed's migrations are chaotic in number (exactly 2 in 10 ms on an AMD EPYC,
  // more elsewhere); that one happens is the point here, its exactness is
  // ParticlesCrossingKeepVelocityAndContactHistory's
  EXPECT_GE(migrated, 1u);
  EXPECT_GT(ghosts, 50u);
  EXPECT_GT(a.stats().contacts, 300u);
  EXPECT_LT(maxDifference(serial1, parallel1), 1e-14) << "first coupling step";
  // after ten: the bed's centre and its mean swirl velocity agree (they moved by ~1e-4 m and
  // ~1e-2 m/s over the ten steps)
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(meanOf(serial10, d, false), meanOf(parallel10, d, false), 1e-7) << "centre " << d;
    EXPECT_NEAR(meanOf(serial10, d, true), meanOf(parallel10, d, true), 1e-5) << "velocity " << d;
  }
}

// The exact restart of a decomposed run: each rank writes its own file, reads it back,
// re-attaches the decomposition and continues bit for bit.
TEST(Halo, DecomposedRestartIsExact) {
  auto make = [] {
    dem::System s = box();
    s.addCylinderWall(0, 0, 0.012, 0, 0.2, 1);
    dem::insertParticles(s, dem::CylinderRegion{0, 0, 0.012, 0, 0.06}, 400, kR, 0, 3,
                         Vec3(0, 0, -0.3));
    return s;
  };
  ById whole, split;
  std::mutex m;
  runRanks(2, {0.001}, [&](int, std::shared_ptr<Slabs> d) {
    dem::System s = make();
    s.setDecomposition(d);
    for (int k = 0; k < 6; ++k) s.advance(1e-3);
    collect(s, whole, m);
  });
  runRanks(2, {0.001}, [&](int rank, std::shared_ptr<Slabs> d) {
    const std::string path =
        ::testing::TempDir() + "dem_halo_restart_" + std::to_string(rank) + ".bin";
    {
      dem::System s = make();
      s.setDecomposition(d);
      for (int k = 0; k < 3; ++k) s.advance(1e-3);
      s.writeRestart(path);
    }
    dem::System c = dem::System::readRestart(path);
    EXPECT_THROW(c.advance(1e-3), dem::Error);  // not without its decomposition
    c.setDecomposition(d);
    for (int k = 0; k < 3; ++k) c.advance(1e-3);
    collect(c, split, m);
    std::remove(path.c_str());
  });
  ASSERT_EQ(whole.size(), 400u);
  ASSERT_EQ(split.size(), 400u);
  for (const auto& [pid, st] : whole) {
    ASSERT_EQ(st.x, split[pid].x) << "particle " << pid;
    ASSERT_EQ(st.v, split[pid].v) << "particle " << pid;
  }
}

// Every particle must lie in exactly one sub-domain; one outside all is an error, not a loss.
TEST(Halo, ParticleThatLeavesTheMeshIsAnError) {
  // a "sub-domain" that ends at x = 0.01 on the last rank: a particle flying out leaves it
  class Bounded : public Slabs {
   public:
    using Slabs::Slabs;
    bool owns(const Vec3& x) const override { return x[0] < 0.01 && Slabs::owns(x); }
    void ranksNear(const Vec3& x, double range, std::vector<int>& out) const override {
      if (x[0] < 0.01) Slabs::ranksNear(x, range, out);
    }
  };
  EXPECT_THROW(
      {
        Hub hub(2);
        std::vector<std::exception_ptr> err(2);
        std::vector<std::thread> th;
        for (int k = 0; k < 2; ++k)
          th.emplace_back([&, k] {
            try {
              dem::System s = box();
              s.setGravity(Vec3::Zero());
              s.addParticle(Vec3(0.005, 0, 0.01), Vec3(2.0, 0, 0), kR, 0);
              s.setDecomposition(std::make_shared<Bounded>(hub, k, std::vector<double>{0.0}));
              s.advance(5e-3);
            } catch (...) {
              err[k] = std::current_exception();
            }
          });
        for (auto& t : th) t.join();
        for (auto& e : err)
          if (e) std::rethrow_exception(e);
      },
      dem::Error);
}

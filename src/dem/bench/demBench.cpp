/**
 * @file demBench.cpp
 * @brief Particle-steps per second of libdem on the paper's packed beds (alumina 72,400 p,
 *        alginate 107,960 p; Table 4 properties, dt = 1e-5 s, gravity) on 1 and 2 threads, and of
 *        LIGGGHTS 3.8.0 on the same bed in the same invocation, with the ratio. Prints numbers;
 *        it is never a timed test.
 *
 * usage: demBench [--beds alumina,alginate] [--n N] [--steps S] [--threads 1,2]
 *                 [--workdir DIR] [--liggghts 0|1] [--ligsteps S] [--lig2 0|1]
 *                 [--liggghts-dir DIR] [--pack-threads T] [--skin F] [--inner-skin F]
 *                 [--repeat R] [--restart FILE]
 *   --repeat R each configuration is timed R times (default 3), interleaved; the best counts
 *   One thread runs pinned to core 0 (where LIGGGHTS is pinned: the ratio) and, when 2 threads
 *   are asked for, also to core 1: on a VM the cores are not equally fast (10% apart here), so
 *   the 2-thread rate is given against core 0 and against the mean of both cores.
 *   --n N      particles per bed (default: the paper's count; smaller = a short version in the
 *              same D = 0.10 m column)
 *   --restart FILE  time the state of a libdem restart instead of a packed bed, e.g. a fluidized
 *              bed written by lsfbDemFoam (<case>/<time>/dem/system.restart), at its own dt_DEM
 *              and with the fluid's forces of its last coupling step, which the restart carries
 *              and which hold the bed up over the timed steps as over one coupling interval (a
 *              fluidized bed has far fewer touching pairs per candidate than a packed one, which
 *              changes where the time goes)
 *   The packed bed is cached in WORKDIR as a libdem restart (packing a full bed takes minutes);
 *   LIGGGHTS reads the same bed as a data file and runs src/dem/bench/liggghts/common.in
 *   (the project's LIGGGHTS input: the same contact law, materials and walls).
 */
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dem/PackBed.hpp"

#ifndef LSFB_LIGGGHTS_DIR
#define LSFB_LIGGGHTS_DIR ""
#endif

namespace {

struct Bed {
  std::string name;
  double d, rho;
  std::size_t n;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) out.push_back(tok);
  return out;
}

bool exists(const std::string& p) { return std::ifstream(p).good(); }

dem::PackSpec specFor(const Bed& b, std::size_t n) {
  dem::PackSpec s;
  s.cylinderDiameter = 0.10;
  s.cylinderHeight = 1.10;
  s.particleDiameter = b.d;
  s.density = b.rho;
  s.count = n;
  // settling time steps: 2.5e-5 (alumina) / 2e-5 (alginate), 16 % / 27 % of the Rayleigh time
  s.timeStep = b.name == "alumina" ? 2.5e-5 : 2.0e-5;
  s.runTimeStep = 1e-5;
  s.fallTime = b.name == "alumina" ? 0.4 : 0.28;
  s.settleTime = 0.1;
  s.dampingTime = 0.02;
  s.relaxTime = b.name == "alumina" ? 0.04 : 0.02;
  s.insertionSolidFraction = 0.27;
  s.seed = 32452867;
  s.threads = 1;  // set by --pack-threads
  s.output = "";
  return s;
}

/// --skin / --inner-skin (0: the defaults of dem::Settings)
double gSkin = 0, gInnerSkin = 0;

/// Pins the calling thread to one core while it lives (the 1-thread runs use core 0, the core
/// LIGGGHTS is pinned to: on a VM the cores are not equally fast, a fair ratio needs the same).
struct PinToCore {
  cpu_set_t saved;
  bool ok = false;
  explicit PinToCore(int core) {
    if (sched_getaffinity(0, sizeof saved, &saved) != 0) return;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(core, &one);
    ok = sched_setaffinity(0, sizeof one, &one) == 0;
  }
  ~PinToCore() {
    if (ok) sched_setaffinity(0, sizeof saved, &saved);
  }
};

/// --restart: a state of another run (its own time step and coupling forces)
bool gFromRestart = false;

double timeOurs(const std::string& restart, int threads, int core, int steps,
                double& contactsPerP, dem::Timings& tm, std::uint64_t& rebuilds) {
  std::unique_ptr<PinToCore> pin;
  if (core >= 0) pin = std::make_unique<PinToCore>(core);
  dem::System s = dem::System::readRestart(restart);
  s.setThreads(threads);
  const double dt = gFromRestart ? s.timeStep() : 1e-5;
  if (gSkin > 0 || gInnerSkin > 0)
    s.setNeighbourSkins(gSkin > 0 ? gSkin : s.settings().skinFraction,
                        gInnerSkin > 0 ? gInnerSkin : s.settings().innerSkinFraction);
  s.advance(50 * dt);  // warm-up (first list build, caches)
  const dem::Timings t0 = s.timings();
  const std::uint64_t r0 = s.stats().neighbourRebuilds;
  const auto a = std::chrono::steady_clock::now();
  s.advance(steps * dt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  contactsPerP = 2.0 * double(s.stats().contacts) / double(s.size());
  tm = s.timings();
  tm.integrate -= t0.integrate;
  tm.neighbour -= t0.neighbour;
  tm.pairs -= t0.pairs;
  tm.walls -= t0.walls;
  rebuilds = s.stats().neighbourRebuilds - r0;
  return double(s.size()) * steps / wall;
}

/// LIGGGHTS on the same bed; returns particle-steps/s (0 on failure).
double timeLiggghts(const dem::System& bed, const Bed& b, const std::string& dir,
                    const std::string& ligDir, int steps, int ranks, double& cn) {
  std::system(("mkdir -p " + dir).c_str());
  if (!exists(dir + "/data.bed")) {
    std::ofstream o(dir + "/data.bed");
    o.precision(17);
    o << "libdem packed bed " << b.name << "\n\n"
      << bed.size() << " atoms\n1 atom types\n\n"
      << "-0.051 0.051 xlo xhi\n-0.051 0.051 ylo yhi\n-0.001 1.101 zlo zhi\n\nAtoms\n\n";
    for (std::size_t i = 0; i < bed.size(); ++i)
      o << i + 1 << " 1 " << 2 * bed.radii()[i] << " " << b.rho << " " << bed.positions()[i][0]
        << " " << bed.positions()[i][1] << " " << bed.positions()[i][2] << "\n";
  }
  const std::string common = ligDir + "/common.in";
  if (!exists(common)) {
    std::cerr << "LIGGGHTS inputs not found at " << ligDir << " (use --liggghts-dir)\n";
    return 0;
  }
  std::system(("cp " + common + " " + dir + "/common.in").c_str());
  {
    std::ofstream o(dir + "/in.time");
    o << "# timed segment on libdem's packed bed (the packed bed of libdem, timed in LIGGGHTS)\n"
         "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
         "communicate single vel yes\nunits si\nprocessors * * 1\nread_data data.bed\n"
         "neighbor "
      << 0.3 * b.d
      << " bin\nneigh_modify every 1 delay 0 check yes\n"
         "include common.in\ntimestep 1.0e-5\n"
         "thermo_style custom step atoms ke c_rke v_zmaxv c_cnave cpu\nthermo "
      << steps
      << "\n"
         "thermo_modify lost ignore norm no flush yes\nrun "
      << steps << "\n";
  }
  const std::string log = "log.time" + std::to_string(ranks);
  const std::string launcher =
      ranks == 1 ? "taskset -c 0 liggghts" : "mpirun --allow-run-as-root -np 2 liggghts";
  const std::string cmd =
      "cd " + dir + " && " + launcher + " -in in.time -log " + log + " > screen.time 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "liggghts failed: see " << dir << "/screen.time\n";
    return 0;
  }
  std::ifstream in(dir + "/" + log);
  std::stringstream txt;
  txt << in.rdbuf();
  const std::string t = txt.str();
  std::smatch m;
  std::regex loop(R"(Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms)");
  double ps = 0;
  for (std::sregex_iterator it(t.begin(), t.end(), loop), end; it != end; ++it)
    if (std::stol((*it)[3]) > 0)
      ps = std::stod((*it)[4]) * std::stod((*it)[3]) / std::stod((*it)[1]);
  std::regex th(R"(^\s+\d+\s+\d+\s+\S+\s+\S+\s+\S+\s+(\S+)\s+\S+\s*$)");
  std::istringstream ls(t);
  std::string line;
  while (std::getline(ls, line))
    if (std::regex_match(line, m, th)) cn = std::stod(m[1]);
  return ps;
}

}  // namespace

const char* const usage =
    "usage: demBench [options]\n"
    "  Particle-steps per second of libdem on the paper's packed beds and of LIGGGHTS on the\n"
    "  same beds, in the same invocation (prints numbers; never a timed test).\n"
    "  --beds LIST         beds to run, of alumina,alginate (default: alumina,alginate)\n"
    "  --n N               particles per bed (default: the paper's count, 72400 / 107960)\n"
    "  --steps S           DEM steps timed per run (default: 2000)\n"
    "  --threads LIST      libdem thread counts (default: 1,2)\n"
    "  --repeat R          timings per configuration, interleaved; the best counts (default: 3)\n"
    "  --workdir DIR       packed beds and LIGGGHTS runs (default: /tmp/dem-bench)\n"
    "  --pack-threads T    threads for packing a bed that is not cached yet (default: 1)\n"
    "  --liggghts 0|1      also run LIGGGHTS (default: 1)\n"
    "  --ligsteps S        LIGGGHTS steps (default: the value of --steps)\n"
    "  --lig2 0|1          also LIGGGHTS on 2 MPI ranks (default: 0)\n"
    "  --liggghts-dir DIR  the LIGGGHTS inputs (common.in; default: " LSFB_LIGGGHTS_DIR ")\n"
    "  --skin F            neighbour-list skin over d (default: the library's)\n"
    "  --inner-skin F      inner skin over d (default: the library's)\n"
    "  --restart FILE      time this libdem restart's state (e.g. a fluidized bed that\n"
    "                      lsfbDemFoam wrote: <case>/<time>/dem/system.restart) at its own\n"
    "                      dt_DEM and coupling forces, instead of the packed beds (no LIGGGHTS)\n"
    "  -h, --help          this text\n";

int main(int argc, char** argv) {
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    if (k == "-h" || k == "--help") {
      std::cout << usage;
      return 0;
    }
  }
  if (argc % 2 == 0) {
    std::cerr << "demBench: option " << argv[argc - 1] << " needs a value\n" << usage;
    return 2;
  }
  std::string beds = "alumina,alginate", threads = "1,2", workdir = "/tmp/dem-bench";
  std::string ligDir = LSFB_LIGGGHTS_DIR;
  long n = 0;
  int steps = 2000, ligSteps = -1;
  bool lig = true, lig2 = false;
  int packThreads = 1;
  int repeat = 3;
  std::string fromRestart;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string k = argv[a], v = argv[a + 1];
    if (k == "--beds")
      beds = v;
    else if (k == "--n")
      n = std::atol(v.c_str());
    else if (k == "--steps")
      steps = std::atoi(v.c_str());
    else if (k == "--threads")
      threads = v;
    else if (k == "--workdir")
      workdir = v;
    else if (k == "--liggghts")
      lig = v != "0";
    else if (k == "--ligsteps")
      ligSteps = std::atoi(v.c_str());
    else if (k == "--lig2")
      lig2 = v != "0";
    else if (k == "--repeat")
      repeat = std::max(1, std::atoi(v.c_str()));
    else if (k == "--skin")
      gSkin = std::atof(v.c_str());
    else if (k == "--inner-skin")
      gInnerSkin = std::atof(v.c_str());
    else if (k == "--liggghts-dir")
      ligDir = v;
    else if (k == "--restart")
      fromRestart = v;
    else if (k == "--pack-threads")
      packThreads = std::max(1, std::atoi(v.c_str()));
    else {
      std::cerr << "demBench: unknown option " << k << "\n" << usage;
      return 2;
    }
  }
  if (ligSteps < 0) ligSteps = steps;
  if (!fromRestart.empty()) {
    if (!exists(fromRestart)) {
      std::cerr << "demBench: --restart " << fromRestart << ": no such file\n";
      return 2;
    }
    gFromRestart = true;
    beds = "restart";
    lig = false;  // LIGGGHTS runs the packed beds only
  }
  std::system(("mkdir -p " + workdir).c_str());
  const std::vector<Bed> all = {{"alumina", 3.09e-3, 3586, 72400},
                                {"alginate", 2.66e-3, 1029, 107960},
                                {"restart", 0, 0, 0}};
  try {
    for (const std::string& name : split(beds)) {
      const Bed* b = nullptr;
      for (const auto& x : all)
        if (x.name == name) b = &x;
      if (!b || (name == "restart" && !gFromRestart)) {
        std::cerr << "unknown bed " << name << "\n";
        return 2;
      }
      const std::size_t count = n > 0 ? std::size_t(n) : b->n;
      const std::string restart = gFromRestart
          ? fromRestart
          : workdir + "/" + name + "_" + std::to_string(count) + ".restart";
      dem::PackSpec spec = specFor(*b, count);
      spec.threads = packThreads;
      if (!gFromRestart && !exists(restart)) {
        std::cout << "[" << name << "] packing " << count << " particles (cached in " << restart
                  << ") ..." << std::endl;
        const auto a = std::chrono::steady_clock::now();
        dem::System s = dem::packBed(spec, &std::cout);
        std::cout << "[" << name << "] packed in "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count()
                  << " s (" << packThreads << " thread(s))" << std::endl;
        s.writeRestart(restart);
      }
      dem::System bed = dem::System::readRestart(restart);
      const double dtBed = gFromRestart ? bed.timeStep() : 1e-5;
      if (gFromRestart)
        std::printf("[restart] %s: dt_DEM %g s, its coupling forces held\n", restart.c_str(),
                    dtBed);
      // a restart's floor: its lowest particle bottom (lsfbDemFoam's beds stand at z = 0.1 m)
      double floorZ = 0;
      if (gFromRestart && bed.size() > 0) {
        floorZ = 1e30;
        for (std::size_t i = 0; i < bed.size(); ++i)
          floorZ = std::min(floorZ, bed.positions()[i][2] - bed.radii()[i]);
      }
      const dem::BedMeasures bm = dem::measureBed(bed, 0, 0, 0.05, floorZ, 1.1);
      std::printf(
          "[%s] %zu particles, bed height %.4f m, solid fraction %.4f, contacts/p %.3f, "
          "max overlap/d %.4f\n",
          name.c_str(), bed.size(), bm.height, bm.solidFraction, bm.contactsPerParticle,
          bm.maxOverlapRatio);
      // each configuration runs `repeat` times, interleaved (1 thread, 2 threads, LIGGGHTS, then
      // again): on a shared machine the best of the runs is the one least disturbed by others
      // configurations: 1 thread pinned to core 0 (LIGGGHTS' core: the ratio), 1 thread pinned to
      // core 1 when 2 threads are asked for (the cores of a VM need not be equally fast: the
      // 2-thread run is judged against both), then the other thread counts unpinned
      struct Config {
        int threads, core;
      };
      std::vector<Config> configs;
      const int nCpu = int(std::thread::hardware_concurrency());
      bool want2 = false;
      for (const std::string& ts : split(threads)) want2 |= std::atoi(ts.c_str()) == 2;
      for (const std::string& ts : split(threads)) {
        const int t = std::atoi(ts.c_str());
        if (t == 1) {
          configs.push_back({1, 0});
          if (want2 && nCpu >= 2) configs.push_back({1, 1});
        } else {
          configs.push_back({t, -1});
        }
      }
      // each configuration runs `repeat` times, interleaved (1 thread, 2 threads, LIGGGHTS, then
      // again): on a shared machine the best of the runs is the one least disturbed by others
      std::vector<double> best(configs.size(), 0.0);
      double ligBest = 0, ligCn = 0;
      const std::string ligDirBed = workdir + "/liggghts_" + name + "_" + std::to_string(count);
      auto label = [](const Config& c) {
        return std::to_string(c.threads) + " thread(s)" +
               (c.core >= 0 ? " (core " + std::to_string(c.core) + ")" : std::string());
      };
      for (int rep = 0; rep < repeat; ++rep) {
        for (std::size_t q = 0; q < configs.size(); ++q) {
          double cn;
          dem::Timings tm;
          std::uint64_t rb;
          const double ps = timeOurs(restart, configs[q].threads, configs[q].core, steps, cn, tm, rb);
          best[q] = std::max(best[q], ps);
          const double tot = tm.integrate + tm.neighbour + tm.pairs + tm.walls;
          std::printf(
              "[%s] run %d libdem   %s: %.4g particle-steps/s (%d steps, %.3f "
              "contacts/p, %llu rebuilds) time split: pairs %.1f%% walls %.1f%% integrate "
              "%.1f%% neighbour %.1f%%\n",
              name.c_str(), rep + 1, label(configs[q]).c_str(), ps, steps, cn,
              (unsigned long long)rb, 100 * tm.pairs / tot, 100 * tm.walls / tot,
              100 * tm.integrate / tot, 100 * tm.neighbour / tot);
          std::fflush(stdout);
        }
        if (lig) {
          const double ps1 = timeLiggghts(bed, *b, ligDirBed, ligDir, ligSteps, 1, ligCn);
          ligBest = std::max(ligBest, ps1);
          std::printf("[%s] run %d LIGGGHTS 1 core  : %.4g particle-steps/s (%d steps, %.3f "
                      "contacts/p)\n",
                      name.c_str(), rep + 1, ps1, ligSteps, ligCn);
          std::fflush(stdout);
        }
      }
      double ours1 = 0, ours1core1 = 0;
      for (std::size_t q = 0; q < configs.size(); ++q) {
        if (configs[q].threads == 1 && configs[q].core == 0) ours1 = best[q];
        if (configs[q].threads == 1 && configs[q].core == 1) ours1core1 = best[q];
      }
      for (std::size_t q = 0; q < configs.size(); ++q) {
        const int t = configs[q].threads;
        std::string extra;
        if (t > 1 && ours1 > 0) {
          extra = ", speed-up vs 1 thread (core 0) " + std::to_string(best[q] / ours1);
          if (t == 2 && ours1core1 > 0)
            extra += ", vs the mean of cores 0 and 1 " +
                     std::to_string(2 * best[q] / (ours1 + ours1core1)) +
                     " (parallel efficiency " +
                     std::to_string(best[q] / (ours1 + ours1core1)) + ")";
        }
        std::printf("[%s] best of %d: libdem %s %.4g particle-steps/s, %.3g s per simulated s%s\n",
                    name.c_str(), repeat, label(configs[q]).c_str(), best[q],
                    double(bed.size()) / dtBed / best[q], extra.c_str());
      }
      if (lig) {
        std::printf("[%s] best of %d: LIGGGHTS 1 core %.4g particle-steps/s\n", name.c_str(),
                    repeat, ligBest);
        if (ligBest > 0 && ours1 > 0)
          std::printf("[%s] ratio libdem/LIGGGHTS on 1 core: %.2f\n", name.c_str(),
                      ours1 / ligBest);
        if (lig2) {
          double cn2 = 0;
          const double ps2 = timeLiggghts(bed, *b, ligDirBed, ligDir, ligSteps, 2, cn2);
          std::printf("[%s] LIGGGHTS 2 ranks : %.4g particle-steps/s\n", name.c_str(), ps2);
        }
      }
      std::fflush(stdout);
    }
  } catch (const dem::Error& e) {
    std::cerr << "demBench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

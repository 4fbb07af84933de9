/**
 * @file demPackBed.cpp
 * @brief Packs a bed of spheres in a vertical cylinder from a key-value input file and writes
 *        it as a libdem restart (System::readRestart loads it). Format: src/dem/README.md.
 *
 * usage: demPackBed input-file
 */
#include <chrono>
#include <iostream>
#include <string>

#include "dem/PackBed.hpp"

int main(int argc, char** argv) {
  const char* const usage =
      "usage: demPackBed INPUT\n"
      "  Packs a bed of spheres in a vertical cylinder as INPUT (key-value file, format:\n"
      "  src/dem/README.md) says, and writes it as a libdem restart (entry output) and a VTK\n"
      "  file (entry vtp), then prints the bed's height, solid fraction and contacts.\n"
      "  -h, --help   this text\n";
  if (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::cout << usage;
    return 0;
  }
  if (argc != 2) {
    std::cerr << "demPackBed: one input file expected\n" << usage;
    return 2;
  }
  try {
    const dem::PackSpec spec = dem::readPackSpec(argv[1]);
    const auto t0 = std::chrono::steady_clock::now();
    dem::System sys = dem::packBed(spec, &std::cout);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sys.writeRestart(spec.output);
    if (!spec.vtp.empty()) sys.writeVtp(spec.vtp);
    const dem::BedMeasures b = dem::measureBed(sys, spec.cx, spec.cy, 0.5 * spec.cylinderDiameter,
                                               spec.floorZ, spec.cylinderHeight);
    std::cout << "packed " << sys.size() << " particles in " << wall << " s wall time\n"
              << "bed height (2 mean z) " << b.height << " m, top " << b.topZ
              << " m, solid fraction " << b.solidFraction << " (core " << b.coreSolidFraction
              << "), contacts/particle " << b.contactsPerParticle << ", max overlap/d "
              << b.maxOverlapRatio << ", outside " << b.outside << "\n"
              << "wrote " << spec.output << (spec.vtp.empty() ? "" : " and " + spec.vtp) << "\n";
  } catch (const dem::Error& e) {
    std::cerr << "demPackBed: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

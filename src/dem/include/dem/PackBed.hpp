/**
 * @file PackBed.hpp
 * @brief Packing a bed in a vertical cylinder (the initial state of both paper cases) from a
 *        small key-value input file, and measuring a packed bed. Used by the demPackBed tool,
 *        the tests and the benchmark. Format of the input: src/dem/README.md.
 */
#pragma once

#include <iosfwd>
#include <string>

#include "dem/Distribution.hpp"
#include "dem/System.hpp"

namespace dem {

/// Everything demPackBed reads (SI units); defaults in brackets are those of the paper's beds.
struct PackSpec {
  double cylinderDiameter = 0.10;  ///< m
  double cylinderHeight = 1.10;    ///< m, the cylinder and the top plane end here
  double cx = 0, cy = 0;           ///< axis position
  double floorZ = 0.0;             ///< z of the bottom plane (0.1 for the "floating wall")
  double particleDiameter = 0;     ///< m: the mean diameter (required but for discrete)
  /// the diameters' distribution (its mean is particleDiameter; default: all equal)
  DiameterDistribution diameters;
  double density = 0;              ///< kg/m3 (required)
  std::size_t count = 0;           ///< number of particles (count or mass required)
  double mass = 0;                 ///< kg, total particle mass instead of a count
  Material particle{"particle", 0, 1e7, 0.3, 0.9, 0.1, 0.2};
  Material wall{"wall", 0, 1e7, 0.3, 0.9, 0.1, 0.2};
  double timeStep = 5e-6;                ///< settling dt
  double runTimeStep = 0;                ///< dt stored in the restart (0: = timeStep)
  double fallTime = 0.4;                 ///< s of free fall (no damping)
  double settleTime = 0.1;               ///< s of damped settling (viscous tau = dampingTime)
  double dampingTime = 0.02;             ///< tau of the viscous damping while settling (0: none)
  double relaxTime = 0.04;               ///< s without damping at runTimeStep
  double insertionSolidFraction = 0.27;  ///< fills the cylinder from floorZ up at this fraction
  double insertVelocity = -0.5;          ///< m/s, vertical velocity at insertion
  std::uint64_t seed = 12345;
  int threads = 0;
  std::string output;  ///< restart file written (required)
  std::string vtp;     ///< optional .vtp of the packed bed
  /// An expanded bed instead of a packed one: the packed bed of this restart (written by
  /// demPackBed from the same entries) stretched upwards from the floor to a mean solid
  /// fraction of expandSolidFraction, its particles at rest (expandBed)
  std::string expandFrom;
  double expandSolidFraction = 0;
};

/// Parse a demPackBed input file; throws Error naming the file, line and key on bad input.
PackSpec readPackSpec(const std::string& path);

/// Set up the cylinder, floor and top walls and the materials of spec in an empty system.
/// @return the particle material index
int setUpCylinder(System& sys, const PackSpec& spec);

/// Walls, materials and the inserted (not yet settled) particles of spec.
System insertBed(const PackSpec& spec);
/// Fall, settle with damping, relax (spec's times); optionally log progress to log.
void settleBed(System& sys, const PackSpec& spec, std::ostream* log = nullptr);
/// insertBed + settleBed; or, where spec.expandFrom is given, expandBed.
System packBed(const PackSpec& spec, std::ostream* log = nullptr);
/// The packed bed of spec.expandFrom stretched along the axis from its lowest particle bottom b,
/// z - b - r0 scaled by s >= 1 and put on the floor (r0 the smallest radius: every particle is
/// on or above the floor, and no distance between two particles shrinks, so no contact is
/// made), s such that the bed's mean
/// solid fraction from the floor to its top is spec.expandSolidFraction; every particle at
/// rest. A start for a fluidized bed that is already at its expected porosity. Throws Error
/// where the packed bed is not denser than that or the stretched bed would not fit.
System expandBed(const PackSpec& spec, std::ostream* log = nullptr);

/// Measures of a bed in a vertical cylinder.
struct BedMeasures {
  double meanZ = 0;                ///< mean particle centre height above the floor
  double height = 0;               ///< 2 * meanZ: bed height of a uniform bed
  double topZ = 0;                 ///< highest particle top above the floor
  double solidFraction = 0;        ///< N V_p / (pi R^2 height)
  double coreSolidFraction = 0;    ///< centre count in the core (2 d from walls, top) * V_p / V
  double contactsPerParticle = 0;  ///< particle-particle contacts * 2 / N
  double maxOverlapRatio = 0;      ///< largest overlap / d
  std::size_t outside = 0;  ///< particles whose centre is outside the cylinder or below floor
};
BedMeasures measureBed(const System& sys, double cx, double cy, double radius, double floorZ,
                       double zTop);

}  // namespace dem

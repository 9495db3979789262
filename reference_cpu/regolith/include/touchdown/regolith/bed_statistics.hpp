#pragma once
/// \file
/// Bulk measures of a packed bed of spheres: porosity, bulk density, coordination number.

#include <cstdint>
#include <vector>

#include "touchdown/scene.hpp"

namespace touchdown::regolith {

/// What a bed is measured in: the floor height and the lateral cross-section (a box bed: the
/// side walls' rectangle).
struct BedFrame {
  double floor_height = 0.0;  ///< z of the floor, m
  double lateral_area = 0.0;  ///< area of the horizontal cross-section, m^2
};

/// A bed of rigid clumps and free spheres is measured by grains: a clump is one grain whose
/// solid is the union of its members (their overlap counted once) and whose members' overlaps
/// with each other are not contacts (docs/verification/soil_calibration.md section 11.1).
struct BedStatistics {
  std::int64_t particle_count = 0;  ///< spheres (clump members included)
  std::int64_t grain_count = 0;     ///< free spheres plus clumps (= particle_count without clumps)
  double solid_volume = 0.0;  ///< sum of the grains' volumes (spheres; clumps' unions), m^3
  double mass = 0.0;          ///< kg
  /// Porosity 1 - phi in the core window: the full cross-section between two largest diameters
  /// above the floor and two below the surface (the top of the highest sphere), from the exact
  /// volumes of the sphere slices inside it (the layer next to the floor and the rough surface
  /// are left out).
  double porosity = 0.0;
  double core_lower = 0.0;  ///< z range of the core window, m
  double core_upper = 0.0;
  /// Equivalent bed height: the height of a uniform bed at the core's solid fraction holding the
  /// same solid volume, m above the floor.
  double bed_height = 0.0;
  double bulk_density = 0.0;  ///< particle density times (1 - porosity), kg/m^3
  /// Mean number of contacts (sphere pairs with overlap > 0 between two grains: a clump touching
  /// another at two member pairs has two) per grain, over all grains.
  double coordination_number = 0.0;
  /// The same over the grains whose centres (a clump's centre of mass) lie in the core window.
  double core_coordination_number = 0.0;
  /// Fraction of grains with fewer than two contacts (rattlers carry no load).
  double rattler_fraction = 0.0;
  std::int64_t contacts = 0;  ///< contacts between grains (pairs inside a clump are not counted)
};

/// Measures a bed. `materials` gives the particle densities. Throws InvalidSceneError when the bed
/// is too thin for a core window of at least one diameter (five largest diameters deep).
BedStatistics measure_bed(const ParticleArrays& particles, const std::vector<Material>& materials,
                          const BedFrame& frame);

/// The same for a bed with rigid clumps (Scene::clumps: templates, integration_columns and the
/// bodies whose members are among `particles`): grains, union volumes, contacts between grains.
/// No bodies: the same numbers as above. Throws InvalidSceneError as above, and for clumps whose
/// templates the union integration refuses.
BedStatistics measure_bed(const ParticleArrays& particles, const std::vector<Material>& materials,
                          const BedFrame& frame, const ClumpSet& clumps);

/// Volume of the part of the union of spheres (centres, radii: one clump's members in space)
/// between heights a < b, m^3: the exact slices of the spheres less their overlap, which is
/// integrated exactly along z in each column of a square grid of `columns` cells across the
/// larger lateral extent (midpoint rule across the columns: the union integration of
/// clump_mass_properties, in the space frame). Spheres that overlap nothing are exact.
double union_slice_volume(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                          double a, double b, int columns);

/// Volume of the part of a sphere (centre height zc, radius r) between heights a < b, m^3.
double sphere_slice_volume(double zc, double r, double a, double b);

/// Number of contacts (overlap > 0) of each particle with other particles.
std::vector<std::int32_t> contact_counts(const ParticleArrays& particles);

/// The same leaving out the pairs of two members of one clump (`clump_of[i]`: particle i's clump,
/// -1 for a free sphere; empty: no clumps).
std::vector<std::int32_t> contact_counts(const ParticleArrays& particles,
                                         const std::vector<std::int32_t>& clump_of);

}  // namespace touchdown::regolith

#pragma once
/// \file
/// The contact fabric of a settled bed (docs/verification/soil_calibration.md, section 12): how
/// the grain-grain contact normals are spread over directions, to see the near-vertical columns
/// that a lattice deposition builds (BedPlacement).
///
/// Contacts are the pairs of particles that overlap (distance < r_i + r_j), members of one clump
/// excluded. With the unit normals n_c the fabric tensor is F = <n (x) n> (trace 1, F = I/3 for an
/// isotropic fabric). For a fabric with axial symmetry about z, the normals' density
/// (1/4 pi) [1 + a_c (3 cos^2 theta - 1)/2] gives F_zz = 1/3 + 2 a_c / 15 (Rothenburg & Bathurst
/// 1989), hence the anisotropy a_c = (15/2)(F_zz - 1/3). The same smooth density puts the fraction
///   f_smooth = (1 - k) [1 + a_c k (1 + k) / 2],  k = cos(cone),
/// of the normals within `cone` of the vertical. Columns (grains resting straight on the one
/// below) put a sharp peak at the vertical that the second-order a_c cannot carry: the column
/// excess f_vertical / f_smooth is 1 for a smooth fabric and well above 1 for columns.

#include <cstdint>

#include "touchdown/scene.hpp"

namespace touchdown::regolith {

struct BedFabric {
  std::int64_t contacts = 0;  ///< grain-grain contacts (clump members: between different clumps)
  double cone_degrees = 10.0;
  /// Fraction of the contacts whose normal is within cone_degrees of the vertical (+-z).
  double vertical_fraction = 0.0;
  /// 1 - cos(cone): that fraction for an isotropic fabric.
  double isotropic_vertical_fraction = 0.0;
  double fabric_xx = 0.0, fabric_yy = 0.0, fabric_zz = 0.0;  ///< diagonal of F = <n (x) n>
  double fabric_xy = 0.0, fabric_xz = 0.0, fabric_yz = 0.0;
  /// a_c = (15/2)(F_zz - 1/3): > 0 when the contacts lean to the vertical.
  double vertical_anisotropy = 0.0;
  /// f_smooth above: the vertical fraction the smooth fabric of this a_c has.
  double smooth_vertical_fraction = 0.0;
  /// vertical_fraction / smooth_vertical_fraction (NaN without contacts).
  double column_excess = 0.0;
};

/// The fabric of the scene's particle contacts (planes, meshes and bonds are not read). Only
/// contacts whose midpoint lies in [z_from, z_to] count (the defaults: all). Throws
/// InvalidSceneError for a cone outside (0, 90) deg.
BedFabric measure_fabric(const Scene& scene, double cone_degrees = 10.0,
                         double z_from = -1e300, double z_to = 1e300);

}  // namespace touchdown::regolith

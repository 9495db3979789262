#pragma once
/// \file
/// Mass properties of a clump template: the union of its (overlapping) member spheres at unit
/// density (docs/theory/dem.md, "Clumps": how the overlap is integrated).

#include "touchdown/clump_pose.hpp"
#include "touchdown/scene.hpp"

namespace touchdown {

struct ClumpMassProperties {
  double volume = 0.0;         ///< of the union, m^3 (= mass at unit density)
  Vec3 centre;                 ///< centre of mass in the template frame, m
  /// Inertia tensor about the centre at unit density, template frame, m^5.
  double inertia[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  Vec3 principal_moments;      ///< ascending, m^5 (unit density)
  /// Columns: the principal axes in the template frame (a proper rotation, det = +1), in the
  /// order of principal_moments: template vector = principal_axes * body vector.
  Matrix33 principal_axes;
  /// Largest |offset_k - centre| + r_k: the radius of the sphere about the centre that holds the
  /// clump, m.
  double bounding_radius = 0.0;
};

/// Volume, centre and inertia of the union of the members. The members' exact sphere moments are
/// summed and the moments of the doubly counted overlap are subtracted; the overlap is integrated
/// exactly along z in each column of a square grid of `columns` cells across the larger lateral
/// extent (midpoint rule across the columns). Members that overlap nothing are exact; a
/// one-member template is an exact sphere. Throws InvalidSceneError for an empty template,
/// mismatched arrays, a radius not > 0, a non-finite offset or columns < 8 (key `key`).
ClumpMassProperties clump_mass_properties(const ClumpTemplate& shape, int columns,
                                          const std::string& key = "clumps.templates[?]");

}  // namespace touchdown

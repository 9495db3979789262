#pragma once
/// \file
/// A strut as the soil sees it, carried by a rigid body of the multibody system or following the
/// beam nodes of a flexible structure on that body (docs/theory/coupling.md section 2, "Struts"):
/// a polyline of capsules (segment i joins nodes i and i + 1, swept by the tube's outer radius).
/// Plain data shared by the lander builder and the coupled solver (as body_mesh.hpp).

#include <string>
#include <vector>

#include "touchdown/core/vec3.hpp"
#include "touchdown/fem/types.hpp"

namespace touchdown::coupling {

struct BodyCapsuleChain {
  std::string name;
  int body = 0;  ///< index into the multibody description's bodies
  /// Nodes in the body's frame, in order along the strut (world = R(orientation) X + position of
  /// the body's centre of mass); at least two.
  std::vector<Vec3> body_nodes;
  std::vector<double> radii;  ///< outer radius of each segment, m (body_nodes.size() - 1 of them)
  /// Index into the soil scene's materials; must be set by whoever builds the coupled scene.
  int material = -1;
  /// -1: rigid with the body. Else the index of the flexible structure (on the same body) whose
  /// beam nodes the chain follows: chain node i is structure node structure_nodes[i] (the body
  /// nodes are its undeformed place) and segment i is the structure's beam element
  /// structure_beams[i], joining structure_nodes[i] and [i + 1] in either order. The soil's forces
  /// reach the beam nodes by fem::add_beam_point_force (Eqs. 21-23 and the end moments).
  int structure = -1;
  std::vector<fem::Index> structure_nodes;
  std::vector<fem::Index> structure_beams;
};

/// Node states of a chain at one instant (world): positions, velocities, angular velocities.
struct CapsuleNodeStates {
  std::vector<Vec3> positions, velocities, angular_velocities;
};

}  // namespace touchdown::coupling

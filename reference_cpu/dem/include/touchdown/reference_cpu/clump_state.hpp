#pragma once
/// \file
/// Read-back of the rigid clumps of a CPU reference DEM backend (Scene::clumps,
/// docs/theory/dem.md "Clumps").

#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/clump_pose.hpp"

namespace touchdown {

struct ClumpState {
  double mass = 0.0;            ///< kg (the union's volume times the density)
  Vec3 principal_moments;       ///< kg m^2, ascending
  Vec3 centre_of_mass;          ///< m
  mbd::Quaternion body_orientation;  ///< principal (body) frame -> space
  Vec3 velocity;                ///< of the centre of mass, m/s
  Vec3 angular_velocity;        ///< space frame, rad/s
  Vec3 angular_momentum;        ///< about the centre of mass, space frame, kg m^2/s
  Vec3 force;                   ///< last step's total force (gravity included), N
  Vec3 torque;                  ///< last step's total torque about the centre of mass, N m
  /// The pose and motion as Scene::Clump gives them: the template's origin, its frame and the
  /// origin's velocity (a settled bed's clumps can be written back into a scene with these).
  Vec3 position;
  mbd::Quaternion orientation;
  Vec3 origin_velocity;
};

/// The clumps now, in Scene::clumps.bodies order. Throws std::invalid_argument when `backend`
/// is not the CPU reference DEM.
std::vector<ClumpState> cpu_dem_clump_states(const Backend& backend);

}  // namespace touchdown

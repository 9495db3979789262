#pragma once
// The lander's multibody system (lander::build_lander_model, fidelity rigid_with_buffers) for the
// multibody tests and benchmarks, and a frictionless penalty ground acting on its footpads through
// the coupling interface (begin_step / set_external_load / finish_step), standing in for the DEM
// soil.

#include <algorithm>
#include <array>
#include <stdexcept>

#include "touchdown/lander/lander_model.hpp"
#include "touchdown/mbd/multibody_system.hpp"

namespace touchdown::mbd::test {

/// How the secondary struts enter the multibody system.
enum class SecondaryStruts {
  springs,         ///< the builder's axial spring-dampers, E A / L of the tube (the paper's beams)
  rigid_distance,  ///< the same struts as distance joints: closed loops, one strut per leg redundant
};

/// The default lander (1000 kg, physics.md section 6 geometry) at rest on z = 0 with every body at
/// `velocity`, under lunar gravity. rigid_distance is a test variant made here, not a lander option:
/// rigid struts lock the hinge and over-constrain each leg, which is what the solver's rank
/// handling is checked against; the landings use the flexible struts (springs or beams).
inline lander::LanderModel lunar_lander(SecondaryStruts struts, Vec3 velocity) {
  lander::LanderDescription description;
  description.fidelity = lander::LanderFidelity::rigid_with_buffers;
  description.velocity = velocity;
  lander::LanderModel model = lander::build_lander_model(description);
  model.multibody.gravity = {0.0, 0.0, -1.63};  // the builder leaves gravity to the scene
  if (struts == SecondaryStruts::rigid_distance) {
    MultibodyDescription& mb = model.multibody;
    if (mb.springs.size() != 8) throw std::logic_error("expected 2 secondary struts per leg");
    for (const SpringDamper& s : mb.springs) {
      Joint rod;
      rod.name = s.name;
      rod.type = JointType::distance;
      rod.body_a = s.body_a;
      rod.body_b = s.body_b;
      rod.point = s.point_a;
      rod.point_b = s.point_b;
      mb.joints.push_back(rod);  // after the legs' joints: their indices are unchanged
    }
    mb.springs.clear();
  }
  return model;
}

struct PenaltyGround {
  double stiffness = 2.0e7;  // N/m
  double damping = 1.2e4;    // N s/m (damping ratio about 0.3 on a leg's 20 kg)
  std::array<int, 4> footpad_bodies{};
  /// Lowest point of each dish below its body's centre (body frame, initial orientation), m.
  std::array<double, 4> bottom_below_centre{};

  explicit PenaltyGround(const lander::LanderModel& model) {
    for (std::size_t leg = 0; leg < 4; ++leg) {
      const lander::BodyMesh& mesh =
          model.meshes[static_cast<std::size_t>(model.legs[leg].footpad_mesh)];
      footpad_bodies[leg] = model.legs[leg].footpad_body;
      double lowest = 0.0;
      for (const Vec3& v : mesh.body_vertices) lowest = std::min(lowest, v.z);
      bottom_below_centre[leg] = -lowest;
    }
  }
};

/// One coupled step: move, compute the ground force on each footpad's lowest point at the new
/// pose (translation only: the pads hardly turn in these landings), finish. Returns the vertical
/// ground force on each footpad (N), the load of the step's end.
inline std::array<double, 4> step_on_ground(MultibodySystem& system, const PenaltyGround& ground) {
  std::array<double, 4> forces{};
  system.begin_step();
  for (std::size_t leg = 0; leg < 4; ++leg) {
    const int pad = ground.footpad_bodies[leg];
    const BodyState s = system.body_state(pad);
    const double penetration = -(s.position.z - ground.bottom_below_centre[leg]);
    double force = 0.0;
    if (penetration > 0.0) {
      force = std::max(0.0, ground.stiffness * penetration - ground.damping * s.velocity.z);
    }
    system.set_external_load(pad, {0.0, 0.0, force}, {0.0, 0.0, 0.0});
    forces[leg] = force;
  }
  system.finish_step();
  return forces;
}

}  // namespace touchdown::mbd::test

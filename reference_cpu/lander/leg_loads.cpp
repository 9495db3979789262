#include "touchdown/lander/leg_loads.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace touchdown::lander {
namespace {

const LegIndices& checked_leg(const LanderModel& model, int leg) {
  if (!has_leg_joints(model)) {
    throw std::invalid_argument(
        "leg loads: the rigid lander is one body, it has no hinge, struts or buffers");
  }
  if (leg < 0 || leg > 3) throw std::invalid_argument(fmt::format("leg loads: leg {} is not 0..3", leg));
  return model.legs[static_cast<std::size_t>(leg)];
}

}  // namespace

bool has_leg_joints(const LanderModel& model) {
  return model.description.fidelity != LanderFidelity::rigid && model.legs[0].hinge_joint >= 0;
}

Vec3 leg_force_on_cabin(const mbd::MultibodySystem& bodies, const LanderModel& model, int leg) {
  const LegIndices& ids = checked_leg(model, leg);
  // The hinge's body_a and the struts' body_a are the cabin (lander_model.cpp). Both as the
  // means over the last step, the impulses the integrator applied.
  Vec3 force = bodies.joint_reaction(ids.hinge_joint).force_on_a;
  for (int spring : ids.secondary_springs) force += bodies.spring_output(spring).mean_force_on_a;
  return force;
}

double primary_strut_axial_force(const mbd::MultibodySystem& bodies, const LanderModel& model,
                                 int leg) {
  return bodies.buffer_output(checked_leg(model, leg).buffer).force;
}

}  // namespace touchdown::lander

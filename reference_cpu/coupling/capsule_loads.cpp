#include "touchdown/coupling/capsule_loads.hpp"

#include <string>

#include <fmt/format.h>

#include "touchdown/errors.hpp"
#include "touchdown/fem/nodal_loads.hpp"

namespace touchdown::coupling {
namespace {

Eigen::Vector3d to_eigen(Vec3 v) { return {v.x, v.y, v.z}; }
Vec3 from_eigen(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

BodyLoad capsule_resultant(const std::vector<CapsuleContactForce>& contacts, std::int32_t chain,
                           Vec3 reference_point) {
  BodyLoad load;
  for (const CapsuleContactForce& c : contacts) {
    if (c.chain != chain) continue;
    load.force += c.force;
    load.torque += cross(c.point - reference_point, c.force) + c.torque;
  }
  return load;
}

std::size_t capsule_contact_count(const std::vector<CapsuleContactForce>& contacts,
                                  std::int32_t chain) {
  std::size_t n = 0;
  for (const CapsuleContactForce& c : contacts) n += c.chain == chain ? 1 : 0;
  return n;
}

void add_capsule_beam_loads(const std::vector<CapsuleContactForce>& contacts,
                            std::int32_t scene_chain, const BodyCapsuleChain& chain,
                            const fem::FemModel& model, const Eigen::Matrix3d& rotation,
                            std::vector<Vec3>& loads) {
  const std::size_t n = static_cast<std::size_t>(model.node_count());
  if (loads.size() != 2 * n) {
    throw InvalidSceneError(fmt::format("capsule chain \"{}\": {} load entries for {} nodes (forces "
                                        "and moments: 2 per node)",
                                        chain.name, loads.size(), n));
  }
  Eigen::VectorXd dof = Eigen::VectorXd::Zero(model.dof_count());
  bool any = false;
  const Eigen::Matrix3d rt = rotation.transpose();
  for (const CapsuleContactForce& c : contacts) {
    if (c.chain != scene_chain) continue;
    if (c.segment < 0 || static_cast<std::size_t>(c.segment) >= chain.structure_beams.size()) {
      throw InvalidSceneError(fmt::format("capsule chain \"{}\": contact on segment {}, which does "
                                          "not exist ({} segments)",
                                          chain.name, c.segment, chain.structure_beams.size()));
    }
    const auto s = static_cast<std::size_t>(c.segment);
    const fem::Index element = chain.structure_beams[s];
    const fem::Index node_a = chain.structure_nodes[s];
    const fem::Index node_b = chain.structure_nodes[s + 1];
    const Eigen::Vector3d xa = model.nodes[static_cast<std::size_t>(node_a)];
    const Eigen::Vector3d xb = model.nodes[static_cast<std::size_t>(node_b)];
    // The contact on the undeformed element (the floating frame's linear theory): the axis point
    // at t, and the lever from the axis to the point of action rotated to the body frame.
    const Eigen::Vector3d axis_point = xa + c.axis_parameter * (xb - xa);
    const Eigen::Vector3d lever = rt * to_eigen(c.point - c.axis_point);
    const Eigen::Vector3d force = rt * to_eigen(c.force);
    // The lever's part along the undeformed axis (an end-cap contact's point lies beyond the end
    // node; a bent element's lever is not across the undeformed axis) would move the point of
    // action off the element: the force acts at the axis point plus the lever's cross-axis part,
    // and the along-axis part's moment joins the couple.
    const Eigen::Vector3d axis_unit = (xb - xa).normalized();
    const Eigen::Vector3d lever_along = axis_unit.dot(lever) * axis_unit;
    // The projection then lies on the element to round-off (t in [0, 1]): 1e-9 of its length.
    fem::add_beam_point_force(model, element, axis_point + (lever - lever_along), force, dof,
                              fem::BeamLoadRule::consistent, 1e-9);
    const Eigen::Vector3d couple = rt * to_eigen(c.torque) + lever_along.cross(force);
    dof.segment<3>(fem::dof_index(node_a, 3)) += (1.0 - c.axis_parameter) * couple;
    dof.segment<3>(fem::dof_index(node_b, 3)) += c.axis_parameter * couple;
    any = true;
  }
  if (!any) return;
  for (std::size_t i = 0; i < n; ++i) {
    const auto node = static_cast<fem::Index>(i);
    loads[i] += from_eigen(rotation * dof.segment<3>(fem::dof_index(node, 0)));
    loads[n + i] += from_eigen(rotation * dof.segment<3>(fem::dof_index(node, 3)));
  }
}

double capsule_power(const std::vector<CapsuleContactForce>& contacts, std::int32_t scene_chain,
                     const CapsuleNodeStates& given) {
  double power = 0.0;
  for (const CapsuleContactForce& c : contacts) {
    if (c.chain != scene_chain) continue;
    const auto a = static_cast<std::size_t>(c.segment), b = a + 1;
    const double t = c.axis_parameter;
    const Vec3 w = (1.0 - t) * given.angular_velocities[a] + t * given.angular_velocities[b];
    const Vec3 v = (1.0 - t) * given.velocities[a] + t * given.velocities[b] +
                   cross(w, c.point - c.axis_point);
    power -= dot(c.force, v) + dot(c.torque, w);
  }
  return power;
}

}  // namespace touchdown::coupling

#pragma once
/// \file
/// From the soil's contact forces on capsule (strut) walls to the loads on the structure
/// (docs/theory/coupling.md section 2, "Struts"): the resultant on a rigid body, the nodal loads
/// of a beam chain (the paper's Eqs. 21-23 with the end moments, fem::add_beam_point_force), and
/// the power of the capsules on the particles at the node velocities the soil was given.

#include <cstdint>
#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/coupling/body_capsule.hpp"
#include "touchdown/coupling/contact_loads.hpp"
#include "touchdown/fem/fem_model.hpp"

namespace touchdown::coupling {

/// The resultant of the contacts on scene capsule chain `chain`, with the torque about
/// `reference_point`: each force at its `point`, plus the contact's couple `torque`.
BodyLoad capsule_resultant(const std::vector<CapsuleContactForce>& contacts, std::int32_t chain,
                           Vec3 reference_point);

/// Number of contacts on scene chain `chain`.
std::size_t capsule_contact_count(const std::vector<CapsuleContactForce>& contacts,
                                  std::int32_t chain);

/// Adds the nodal loads of the contacts on scene chain `scene_chain` (description `chain`, which
/// follows a structure) to `loads`: world forces on the structure's nodes in entries
/// 0 .. n-1 and world moments in entries n .. 2n-1 (n = model.node_count(); `loads` must have 2n
/// entries). `body_frame_model`: the structure's model with its nodes in the body frame
/// (FlexibleStructure::body_frame_model()), `rotation`: body -> world. Each contact becomes a
/// force at the undeformed axis point of its axis parameter t plus the rotated lever
/// (point - axis_point) (so its moment about the axis is kept), by fem::add_beam_point_force
/// (consistent rule); its couple `torque` is split linearly between the element's two nodes.
/// Throws InvalidSceneError for a segment or node out of range.
void add_capsule_beam_loads(const std::vector<CapsuleContactForce>& contacts,
                            std::int32_t scene_chain, const BodyCapsuleChain& chain,
                            const fem::FemModel& body_frame_model, const Eigen::Matrix3d& rotation,
                            std::vector<Vec3>& loads);

/// Power of the capsules of scene chain `scene_chain` on the particles (W): minus each contact's
/// force times the capsule's velocity at its point, v(t) + w(t) x (point - axis_point) with the
/// node velocities and angular velocities of `given` interpolated linearly in t (as the soil's
/// contact kinematics, include/touchdown/contact/sphere_capsule.hpp), minus its couple times w(t).
double capsule_power(const std::vector<CapsuleContactForce>& contacts, std::int32_t scene_chain,
                     const CapsuleNodeStates& given);

}  // namespace touchdown::coupling

#pragma once
/// \file
/// What load cells in a leg would read (docs/theory/lander.md, "Leg loads"), from the lander's
/// multibody system at the multibody levels (rigid_with_buffers and flexible; the rigid lander
/// has no legs): the primary strut's axial force (the honeycomb buffer's) and the force the leg
/// puts on the cabin at its three attachments (the hinge and the two secondary struts' cabin
/// corners).

#include "touchdown/core/vec3.hpp"
#include "touchdown/lander/lander_model.hpp"
#include "touchdown/mbd/multibody_system.hpp"

namespace touchdown::lander {

/// The force of leg `leg` on the cabin (world, N), the mean over the last step: the hinge's
/// constraint reaction on the cabin (MultibodySystem::joint_reaction: the step's constraint
/// impulse / h) plus the two secondary struts' mean spring forces on it (SpringOutput::
/// mean_force_on_a). It is the leg's push on the cabin, positive up (along -gravity) for a
/// supported lander: at rest the four sum to the cabin body's weight. By the leg's momentum
/// balance it equals the mean over the step of the other loads on the leg (the soil's on the
/// footpad and struts) plus the leg bodies' weight minus the leg's momentum change / h, to
/// round-off (docs/theory/lander.md, "Leg loads"); it belongs to mid-step, h/2 before the
/// sample's time. At the flexible level it is the same quantity: the joint reactions
/// and the struts' axial springs are the multibody system's, which the one-way floating frame
/// leaves to the rigid bodies (coupling/lander_structures.hpp). Throws std::invalid_argument at
/// the rigid level or for a leg outside 0..3.
Vec3 leg_force_on_cabin(const mbd::MultibodySystem& bodies, const LanderModel& model, int leg);

/// The primary strut's axial force (N, compression positive): the buffer's honeycomb and hard
/// stop force, MultibodySystem::buffer_output(leg's buffer).force. Same throws as above.
double primary_strut_axial_force(const mbd::MultibodySystem& bodies, const LanderModel& model,
                                 int leg);

/// True where the lander has legs with joints (not the rigid level).
bool has_leg_joints(const LanderModel& model);

}  // namespace touchdown::lander

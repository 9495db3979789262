#pragma once
/// \file
/// The flexible level's structures in the form the coupled loop takes (flexible_structure.hpp):
/// every FEM part of a flexible-level lander (lander_model.hpp, docs/theory/lander.md) as its own
/// model on the multibody body that carries it (the floating frame, docs/theory/coupling.md
/// section 6), with the nodes where it meets its joints held to that body. Choices (each marked
/// [choice] in docs/theory/lander.md, "The flexible level in the landing loop"):
///
/// - footpad dish (4, shells): on its footpad body, its rim ring held (the stiff frame through
///   which the dish is carried; the builder gives the dish no node at the spherical joint, which
///   sits at the rim plane's centre); its contact mesh follows the shells' nodes;
/// - cabin skin (1, shells): on the cabin body, held at the three nodes of the skin triangle
///   nearest to each point where a leg meets the cabin (the four hinges and the eight lower
///   corners of the secondary struts: twelve fittings);
/// - upper leg (4, beams): the upper cylinder's beams and the leg's two secondary struts (joined
///   at the attachment node) on the upper-cylinder body, held at the hinge, at the cylinder's
///   lower end (the slider's bearing on the lower cylinder) and at the secondary struts' cabin
///   ends. A secondary strut spans two bodies (cabin and upper cylinder) and the floating frame
///   needs one: it is carried by the upper cylinder and held at both ends, standing in for the
///   cabin corner with the upper cylinder's frame. This neglects the relative motion of its two
///   ends (the hinge's rotation), whose elastic part is the multibody axial spring's energy
///   (already in E1), and the axial deformation is the spring's; the beams add the bending under
///   the struts' own inertia;
/// - lower cylinder (4, beams): on the lower-cylinder body, held at both ends (the slider's
///   bearing inside the upper cylinder and the footpad joint).
///
/// The structures that touch no soil deform only under the inertial loads of their body's motion
/// (the one-way floating frame): the joint reactions of the multibody system (the buffer's force,
/// the secondary struts' spring forces, the hinge's reaction) are carried by the rigid bodies and
/// do not load the beams and the cabin skin. Their strain energy is therefore that of the parts
/// shaken by the landing, not of the parts carrying the landing's loads (docs/landing.md).
///
/// Masses: the carrying bodies keep the masses of the multibody levels (the cabin's includes the
/// skin's steel; the upper cylinder carries half of each secondary strut, the cabin the other
/// half), so the momentum balance of soil and bodies is that of the buffered level; the
/// structures' lumped masses set only their own inertial loads.

#include <cstddef>
#include <vector>

#include "touchdown/coupling/flexible_structure.hpp"
#include "touchdown/lander/lander_model.hpp"

namespace touchdown::coupling {

/// One FlexibleStructureDescription per leg (leg order): the leg's footpad shells
/// (LanderStructure::footpad_shell_elements) extracted from the lander's FEM model with their
/// section, `body` = the footpad body, `mesh` = the leg's footpad mesh (index into
/// LanderModel::meshes, the list handed to CoupledSimulation), `vertex_nodes` from the
/// triangle-element correspondence, `attached_nodes` = the vertices on the dish's boundary (its
/// rim). The footpad body's mass already includes the dish (lander.md), as the floating frame
/// requires. Throws InvalidSceneError if the model is not of the flexible level.
std::vector<FlexibleStructureDescription> footpad_structures(const lander::LanderModel& model);

/// Which part of the lander a structure is.
enum class LanderPart { footpad_dish, cabin_skin, upper_leg, lower_cylinder };
const char* to_string(LanderPart part);

/// The whole flexible structure, split by carrying body.
struct LanderStructures {
  /// In this order: the four footpad dishes (structure k = leg k's dish, as footpad_structures()),
  /// the cabin skin, the four upper legs (upper cylinder + secondary struts), the four lower
  /// cylinders. The description's Rayleigh damping (LanderDescription::structure_damping) is set
  /// on every structure.
  std::vector<FlexibleStructureDescription> structures;
  std::vector<LanderPart> parts;  ///< per structure
  std::vector<int> legs;          ///< per structure (-1: the cabin)
  /// Elements over all structures; equals LanderStructure::element_count() (every element of the
  /// builder's model is in exactly one structure).
  std::size_t element_count() const;
};

/// Splits the flexible lander's FEM model into the structures above. Throws InvalidSceneError if
/// the model is not of the flexible level.
LanderStructures lander_structures(const lander::LanderModel& model);

/// The struts of the flexible level as the soil sees them: for every beam structure of
/// `structures` (the upper legs and the lower cylinders), one capsule chain per run of
/// consecutive beams (beam i + 1 starting where beam i ends: the upper cylinder, each secondary
/// strut, the lower cylinder) that follows the structure's nodes (BodyCapsuleChain::structure =
/// its index), with each element's outer radius (the tube section's outer fibre) and the given
/// soil material; body nodes in the body's initial frame. `legs` receives each chain's leg.
std::vector<BodyCapsuleChain> lander_structure_capsules(const lander::LanderModel& model,
                                                        const LanderStructures& structures,
                                                        int material, std::vector<int>& legs);

}  // namespace touchdown::coupling

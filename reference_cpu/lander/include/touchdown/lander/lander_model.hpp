#pragma once
/// \file
/// The lander built from a LanderDescription (docs/theory/lander.md): a multibody description
/// (one body for the rigid level; 13 bodies, 12 joints and 4 buffers otherwise), the footpad dishes
/// as triangle meshes fixed to their bodies (for the soil contact), the mass budget, and for the
/// flexible level the finite-element structure (shells and beams) with its element count.

#include <array>
#include <string>
#include <vector>

#include "touchdown/core/vec3.hpp"
#include "touchdown/coupling/body_capsule.hpp"
#include "touchdown/coupling/body_mesh.hpp"
#include "touchdown/fem/fem_model.hpp"
#include "touchdown/lander/lander_description.hpp"
#include "touchdown/mbd/multibody_description.hpp"
#include "touchdown/scene.hpp"

namespace touchdown::lander {

/// The footpad meshes are coupling::BodyMesh (vertices in the footpad body's frame; material -1:
/// the coupled scene sets it).
using BodyMesh = coupling::BodyMesh;

/// Indices of one leg's parts in the multibody description (rigid level: all 0 or -1).
struct LegIndices {
  int upper_body = -1, lower_body = -1, footpad_body = -1;
  int hinge_joint = -1, slider_joint = -1, ankle_joint = -1;
  int buffer = -1;
  /// The two secondary struts' axial springs (into MultibodyDescription::springs; body_a the
  /// cabin, body_b the upper cylinder).
  std::array<int, 2> secondary_springs{-1, -1};
  int footpad_mesh = -1;  ///< into LanderModel::meshes
};

/// Masses of the parts, kg (each leg's parts are equal).
struct MassBudget {
  double upper_cylinder = 0.0;
  double lower_cylinder = 0.0;
  double footpad = 0.0;
  double secondary_struts = 0.0;  ///< both struts of one leg
  double legs = 0.0;              ///< four legs (cylinders, footpads, secondary struts)
  double cabin = 0.0;             ///< total - legs
  double total = 0.0;             ///< sum over the bodies
  double leg_fraction() const { return legs / total; }
};

/// The finite-element structure of the flexible level.
struct LanderStructure {
  fem::FemModel model;
  std::size_t shell_elements = 0;
  std::size_t beam_elements = 0;
  std::size_t cabin_shells = 0, footpad_shells = 0;
  std::size_t primary_beams = 0, secondary_beams = 0;
  /// For each footpad (leg order) the FEM shell element of each triangle of its contact mesh.
  std::array<std::vector<fem::Index>, 4> footpad_shell_elements;
  /// Per leg, the beam elements of the upper cylinder (hinge to its lower end), of the lower
  /// cylinder (its upper end to the footpad joint) and of the two secondary struts (cabin corner
  /// to the attachment node on the upper cylinder), each chain in order from its first end.
  /// The cabin's shells are elements 0 .. cabin_shells - 1.
  std::array<std::vector<fem::Index>, 4> upper_strut_beams, lower_strut_beams;
  std::array<std::array<std::vector<fem::Index>, 2>, 4> secondary_strut_beams;
  std::size_t element_count() const { return shell_elements + beam_elements; }
};

struct LanderModel {
  LanderDescription description;
  mbd::MultibodyDescription multibody;  ///< gravity left zero: the scene sets it
  std::vector<BodyMesh> meshes;         ///< the four footpad dishes
  /// The struts as rigid capsules on their bodies (empty when description.strut_contacts is
  /// false): per leg, the upper cylinder (hinge to its lower end, primary_outer radius), the lower
  /// cylinder (its upper end to the footpad joint, primary_inner radius) and the two secondary
  /// struts (cabin corner to the attachment, secondary radius), one segment each; the rigid
  /// level puts them all on its one body, the multibody levels the cylinders on their bodies and
  /// the secondary struts on the upper cylinder (which carries them at the flexible level too).
  /// Material -1: the coupled scene sets it. The flexible level's landing replaces them by chains
  /// that follow the beams (coupling::lander_structure_capsules).
  std::vector<coupling::BodyCapsuleChain> capsules;
  std::vector<int> capsule_legs;  ///< leg of each capsule chain
  std::array<LegIndices, 4> legs;
  MassBudget mass;
  Vec3 centre_of_mass;         ///< world, initial configuration, m
  mbd::InertiaTensor inertia;  ///< of the whole lander about its centre of mass, world axes
  /// Design-frame numbers reported by tests and docs.
  double primary_strut_length = 0.0;       ///< hinge to footpad joint, m
  double primary_strut_angle = 0.0;        ///< from the vertical, rad
  double secondary_strut_length = 0.0;     ///< m
  LanderStructure structure;  ///< empty unless fidelity == flexible
};

/// Builds the lander. Throws InvalidSceneError naming the parameter ("lander.footpad_depth") when
/// the description is not a buildable lander.
LanderModel build_lander_model(const LanderDescription& description);

/// The footpad meshes placed at the bodies' current poses, as Scene::meshes (material index given).
std::vector<TriangleMesh> footpad_scene_meshes(const LanderModel& model, int material);

}  // namespace touchdown::lander

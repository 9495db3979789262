#pragma once
/// \file
/// Plain-data description of the parametric four-leg lander (docs/theory/lander.md). The
/// defaults are the plausible geometry of shared/reference/physics.md section 6 (estimates, not
/// from the paper) with the paper's Table 3 steel and the two-stage honeycomb buffer of Fig. 5;
/// build_lander_model() (lander_model.hpp) turns it into bodies, joints, buffers, footpad meshes
/// and, for the flexible level, a finite-element structure.
///
/// Design frame: z up, the lander's axis on z, the footpad bottoms on z = 0; leg k points along
/// azimuth k * 90 degrees (leg 0 along +x), so its hinge sits at the middle of a cabin side.

#include <string>

#include "touchdown/core/vec3.hpp"
#include "touchdown/mbd/multibody_description.hpp"

namespace touchdown::lander {

/// How much of the structure is modelled ("no more than the scene needs", issue 8).
enum class LanderFidelity {
  /// One rigid body: cabin, legs and footpads locked together (the paper's EDEM comparison).
  rigid,
  /// The multibody system of the paper's Fig. 4: cabin, and per leg an upper cylinder on a revolute
  /// hinge, a lower cylinder in a prismatic joint holding the honeycomb buffer, a footpad on a
  /// spherical joint; secondary struts as axial springs (E A / L).
  rigid_with_buffers,
  /// The multibody system plus the finite-element structure (shell cabin and footpads, beam
  /// struts), each part carried by its body in the floating frame (coupling/lander_structures.hpp).
  flexible,
};

const char* to_string(LanderFidelity fidelity);

/// A thin-walled circular tube.
struct TubeSection {
  double outer_diameter = 0.0;  ///< m
  double wall_thickness = 0.0;  ///< m
  double area() const;          ///< m^2
};

struct LanderMaterial {
  double youngs_modulus = 207.0e9;  ///< Pa (Table 3)
  double poisson_ratio = 0.3;
  double density = 7860.0;          ///< kg/m^3
};

/// Element counts of the finite-element structure (flexible level) and of the contact meshes.
struct LanderResolution {
  int footpad_rings = 10;      ///< rings of the footpad dish from its centre to its rim
  int footpad_sectors = 6;     ///< triangles around the centre; ring i has sectors * i vertices
  int cabin_divisions = 13;    ///< across the cabin's width (square-ish cells on its sides)
  int cabin_height_divisions = 8;
  int beam_elements_per_strut = 10;  ///< primary-strut pieces; secondary struts get 8 each
};

/// Rayleigh damping of the flexible level's structures, C = mass_damping M + stiffness_damping K
/// (coupling::FlexibleStructureDescription); default none, as the paper gives none.
struct StructureDamping {
  double mass_damping = 0.0;       ///< 1/s
  double stiffness_damping = 0.0;  ///< s
};

struct LanderDescription {
  std::string name = "lander";
  double total_mass = 1000.0;  ///< kg, set exactly (Table 3); the cabin takes what the legs leave
  LanderFidelity fidelity = LanderFidelity::rigid_with_buffers;
  LanderMaterial material;

  // Cabin: a box of square plan.
  double cabin_width = 2.0;          ///< m
  double cabin_height = 1.2;         ///< m
  double cabin_bottom_height = 0.9;  ///< m above the footpad bottoms
  /// Shell thickness of the cabin's FEM skin (flexible level) [choice: not in the paper]; the
  /// cabin's mass is set by the budget, not by this.
  double cabin_shell_thickness = 0.004;  ///< m

  // Legs (per physics.md section 6).
  double hinge_radius = 1.0;          ///< m, top hinge of the primary strut (on a cabin side)
  double hinge_height = 1.9;          ///< m
  double footpad_joint_radius = 2.2;  ///< m, spherical joint of the footpad
  double footpad_joint_height = 0.1;  ///< m (the dish's rim plane)
  /// The upper cylinder runs from the hinge to this fraction of the strut length, the lower one
  /// from (upper_fraction - cylinder_overlap) to the footpad joint: the two overlap by
  /// cylinder_overlap of the strut, which must exceed the buffer's stroke.
  double upper_fraction = 0.6;
  double cylinder_overlap = 0.2;
  double secondary_attachment = 0.6;  ///< fraction of the primary strut where secondary struts act
  double corner_offset = 0.7;         ///< m, tangential offset of the secondary struts at the cabin
  TubeSection primary_outer{0.100, 0.003};
  TubeSection primary_inner{0.080, 0.003};
  TubeSection secondary{0.050, 0.002};

  // Footpad dish: a spherical cap, rim diameter and depth, shell thickness.
  double footpad_diameter = 0.45;   ///< m
  double footpad_depth = 0.10;      ///< m, rim plane to bottom
  /// m [choice: not in physics.md]; 2 mm puts the legs at 9.8 % of 1000 kg with the section-6
  /// tubes (3 mm would give 10.4 %, above the 8-10 % of physics.md)
  double footpad_thickness = 0.002;

  /// The buffer of each leg (defaults: the paper's 50 kN / 90 kN stages, 100 + 100 mm).
  mbd::HoneycombBuffer buffer;

  LanderResolution resolution;
  StructureDamping structure_damping;  ///< flexible level only
  /// Flexible level: the soil's contacts on the dishes enter the shells' step matrix
  /// (coupling::CouplingOptions::implicit_exchange; default on: stable for a sphere pinched under
  /// a light shell node at the DEM step) or not (the explicit exchange).
  bool structure_implicit_exchange = true;
  /// Multi-rate coupling (coupling::CouplingOptions::multi_rate_steps): the multibody system and
  /// the flexible structures step once per this many DEM steps, the meshes following cubic
  /// Hermite paths in between (docs/theory/coupling.md, section 7); 1 = the paper's single rate.
  int multi_rate_steps = 1;
  /// The struts touch the soil (docs/theory/lander.md, "Struts as capsules"): the upper and lower
  /// cylinders and the secondary struts as capsule chains of their tubes' outer radii, carried by
  /// their bodies (following the beams at the flexible level). Default on; false: only the
  /// footpads touch the soil (the results before the struts had contacts).
  bool strut_contacts = true;

  // Initial state: the design frame is rotated by `attitude` about the centre of mass, then moved
  // so that the lowest footpad point is `clearance` above z = 0 and the centre of mass is at
  // (x, y) = horizontal_position.
  mbd::Quaternion attitude;
  double clearance = 0.0;  ///< m
  Vec3 horizontal_position;
  Vec3 velocity;          ///< m/s, of every body
  Vec3 angular_velocity;  ///< rad/s, of every body (about the centre of mass)
};

}  // namespace touchdown::lander

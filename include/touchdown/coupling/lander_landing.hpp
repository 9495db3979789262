#pragma once
/// \file
/// A lander (reference_cpu/lander) landing on a soil scene through the coupled loop, with the
/// results the paper reports (issue 8 "Results"): per-leg soil force and the total impact force,
/// the cabin's velocity, the impact depth (descent of the centre of mass after the first contact),
/// footpad penetration, buffer strokes and absorbed energies, and the energy ledger of the paper's
/// Section 5.3 (physics.md section 5; docs/landing.md, "Energy ledger"):
///
///   E0  the lander's mechanical energy before landing;
///   E1  structural strain energy (the secondary struts' axial springs at the buffered level, plus
///       the FEM structures' strain energy 1/2 d^T K d at the flexible level);
///   E2  the lander's mechanical energy (kinetic + gravitational + stored elastic other than E1;
///       at the flexible level plus the structures' kinetic energy relative to their bodies);
///   E3  energy absorbed by the buffers (honeycomb crush work + its elastic energy + dampers; at
///       the flexible level plus the structures' Rayleigh damping);
///   E4 = E0 + W_frame - E1 - E2 - E3, the soil's share, and E4/E0, where W_frame is the work of
///       the floating frame's inertial loads on the structures' elastic motion (the one-way
///       coupling's energy input, docs/theory/coupling.md section 6; 0 below the flexible level);
///
/// with the gravitational potential measured from the lander's initial height (the datum the
/// paper leaves open: the lander starts a few millimetres above the soil, so this is the height
/// at first contact to within the clearance). The soil's share is also measured directly, from
/// the soil side of the contact: the change of the soil's mechanical energy (kinetic, potential,
/// contact elastic) plus the soil's dissipation (contact damping, friction, bond breakage,
/// boundary absorption) minus the work of its moving planes. The closure error (E4 - E4_direct)
/// / E0 is the coupling's own error (the soil and the bodies book the contact work at slightly
/// different velocities, O(dt^2)) plus the two integrators' O(dt^2).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "touchdown/coupling/coupled_simulation.hpp"
#include "touchdown/coupling/lander_structures.hpp"
#include "touchdown/lander/lander_model.hpp"

namespace touchdown::coupling {

/// The energy ledger at one instant (J; lander potentials from the initial height).
struct LandingEnergies {
  double time = 0.0;                 ///< s
  double initial = 0.0;              ///< E0
  double strain = 0.0;               ///< E1
  double lander_mechanical = 0.0;    ///< E2
  double buffer_absorbed = 0.0;      ///< E3
  double soil_share = 0.0;           ///< E4 = E0 - E1 - E2 - E3
  double soil_measured = 0.0;        ///< E4 measured on the soil side
  double soil_mechanical_change = 0.0;  ///< soil kinetic + potential + contact elastic, minus at t = 0
  double soil_dissipated = 0.0;      ///< soil dissipation since t = 0 (damping, friction, bonds, boundaries)
  double soil_plane_work = 0.0;      ///< work of the soil's moving planes since t = 0
  double lander_kinetic = 0.0;       ///< part of E2
  double lander_potential = 0.0;     ///< part of E2, from the initial height
  double buffer_crush_work = 0.0;    ///< part of E3 (plastic)
  // The flexible level's structures (0 below it):
  double structure_strain = 0.0;      ///< part of E1: the FEM strain energy
  double structure_kinetic = 0.0;     ///< part of E2: kinetic energy relative to the bodies
  double structure_damping = 0.0;     ///< part of E3: dissipated by their Rayleigh damping
  double structure_frame_work = 0.0;  ///< W_frame: added to E0 in E4 (see the file comment)
  double absorption_ratio() const { return initial != 0.0 ? soil_share / initial : 0.0; }
  /// (E4 - E4_direct) / E0 (0 when E0 is 0).
  double closure_error() const {
    return initial != 0.0 ? (soil_share - soil_measured) / initial : 0.0;
  }
};

/// What the landing looks like at one step.
struct LandingSample {
  double time = 0.0;                   ///< s
  std::array<Vec3, 4> leg_force{};     ///< soil force on each footpad, N
  Vec3 total_force;                    ///< on all footpads, N
  Vec3 cabin_velocity;                 ///< m/s (body 0)
  double centre_of_mass_height = 0.0;  ///< of the whole lander, along -gravity (z without gravity), m
  double impact_depth = 0.0;           ///< descent of the centre of mass since first contact, m
  /// Depth of each footpad's lowest point below the undisturbed soil surface (the highest particle
  /// top at t = 0, along the scene's z: the bed normal), m; 0 above it.
  std::array<double, 4> footpad_penetration{};
  /// Soil force on each leg's struts (capsules, lander.strut_contacts), N; not in leg_force or
  /// total_force (the footpads'), and the struts' contact count.
  std::array<Vec3, 4> strut_force{};
  Vec3 total_strut_force;
  std::size_t strut_contacts = 0;
  std::array<double, 4> buffer_stroke{};    ///< m (0 for the rigid lander)
  std::array<double, 4> buffer_absorbed{};  ///< honeycomb crush work, J
  /// The two other readings of each leg's load (docs/theory/lander.md, "Leg loads";
  /// lander/leg_loads.hpp): the primary strut's axial force (the buffer's honeycomb and hard
  /// stop, compression positive, N; MultibodySystem::buffer_output(...).force), and the force the
  /// leg puts on the cabin at its hinge and secondary-strut corners (world, N; the mean over the
  /// last multibody step, lander::leg_force_on_cabin). NaN at the rigid level (one body, no
  /// legs), as the validation driver writes them.
  std::array<double, 4> buffer_force{};
  std::array<Vec3, 4> cabin_force{};
  double closure_error = 0.0;          ///< of the coupled energy balance (relative)
  LandingEnergies energies;            ///< the ledger now
};

/// How the instant of the reported ledger is chosen.
enum class LedgerInstant {
  /// The paper's: the largest structural strain energy E1 (levels with strain energy).
  max_strain_energy,
  /// The rigid lander has no strain energy: the largest total impact force instead, which for a
  /// linear-elastic structure is the same instant (strain energy F^2 / 2k).
  max_total_force,
};
const char* to_string(LedgerInstant instant);

/// Peaks over a run.
struct LandingSummary {
  std::array<double, 4> peak_leg_force{};  ///< largest |force| on each footpad, N
  std::array<double, 4> peak_leg_force_time{};  ///< s
  double peak_total_force = 0.0;           ///< largest |total force|, N
  double peak_total_force_time = 0.0;      ///< s
  double first_contact_time = -1.0;        ///< s (-1: no contact yet)
  double max_impact_depth = 0.0;           ///< m
  double peak_total_strut_force = 0.0;     ///< largest |total_strut_force|, N
  std::size_t max_strut_contacts = 0;      ///< most strut contacts at one sample
  std::array<double, 4> max_footpad_penetration{};  ///< m
  std::array<double, 4> max_buffer_stroke{};
  /// Largest buffer_force and |cabin_force| of each leg over the samples, N, with their times
  /// (s); NaN at the rigid level (no legs).
  std::array<double, 4> peak_buffer_force{};
  std::array<double, 4> peak_buffer_force_time{};
  std::array<double, 4> peak_cabin_force{};
  std::array<double, 4> peak_cabin_force_time{};
  double max_closure_error = 0.0;
  LedgerInstant ledger_instant = LedgerInstant::max_total_force;
  LandingEnergies ledger;  ///< at the ledger instant (time -1 until contact)
};

class LanderLanding {
 public:
  /// `soil`: particles, planes, materials (the footpads use `footpad_material`), gravity and time
  /// step. The lander's footpad meshes are added to the scene at their initial poses. At the
  /// flexible level the lander's FEM parts (lander_structures()) ride on their bodies in the
  /// coupled loop (CoupledSimulation's second constructor, single rate), the dishes' meshes
  /// following their shells, with the description's structure_damping and
  /// structure_implicit_exchange (CouplingOptions::implicit_exchange).
  LanderLanding(const Scene& soil, const lander::LanderModel& lander, int footpad_material,
                BackendKind kind = BackendKind::cpu, const BackendOptions& options = {});

  /// Advances `steps` DEM steps, sampling after each multibody step (every DEM step, or every
  /// multi_rate_steps() of them; `steps` must be a multiple of it); returns the last sample.
  const LandingSample& advance(std::int64_t steps);

  const LandingSample& last() const { return last_; }
  const LandingSummary& summary() const { return summary_; }
  const CoupledSimulation& simulation() const { return simulation_; }
  const lander::LanderModel& lander() const { return lander_; }
  /// The undisturbed soil surface (highest particle top at t = 0), m; -inf without particles.
  double soil_surface() const { return soil_surface_; }

  // --- The flexible level's structures, for output writers (0 structures below that level) ---
  // Structure s is lander_structures() entry s: 0-3 the footpad dishes (leg k), 4 the cabin skin,
  // 5-8 the upper legs (upper cylinder + secondary struts), 9-12 the lower cylinders.
  std::size_t structure_count() const { return simulation_.structure_count(); }
  /// E.g. "leg 2 footpad dish", "cabin skin".
  const std::string& structure_name(std::size_t s) const;
  LanderPart structure_part(std::size_t s) const { return structure_parts_[s]; }
  int structure_leg(std::size_t s) const { return structure_legs_[s]; }  ///< -1: the cabin
  /// Deformed node positions (world, m) at the last step: the body's pose plus the elastic
  /// displacement, in the structure's node order (what the triangles and segments index).
  const std::vector<Vec3>& structure_node_positions(std::size_t s) const {
    return simulation_.structure(s).node_positions();
  }
  /// The shell elements as node triples (0-based into structure_node_positions(s)); empty for
  /// the beam-only structures.
  std::vector<std::array<std::int64_t, 3>> structure_triangles(std::size_t s) const;
  /// The beam elements as node pairs; empty for the shell-only structures.
  std::vector<std::array<std::int64_t, 2>> structure_segments(std::size_t s) const;
  /// Von Mises stress per element (Pa) at the last step: the triangles first, then the segments,
  /// in the orders above (shells: the larger surface value at the centroid; beams: the larger
  /// end fibre value; CoupledSimulation::structure_von_mises).
  std::vector<double> structure_von_mises(std::size_t s) const {
    return simulation_.structure_von_mises(s);
  }
  double structure_strain_energy(std::size_t s) const {  ///< J, 1/2 d^T K d
    return simulation_.structure(s).strain_energy();
  }

 private:
  void sample();
  double centre_of_mass_height() const;
  LandingEnergies ledger(const CoupledEnergy& e, double time) const;

  lander::LanderModel lander_;
  std::vector<LanderPart> structure_parts_;  // per structure (set before simulation_)
  std::vector<int> structure_legs_;
  std::vector<int> capsule_legs_;  // leg of each capsule chain (set before simulation_)
  CoupledSimulation simulation_;
  LandingSample last_;
  LandingSummary summary_;
  Vec3 up_;  ///< -gravity / |gravity| (z without gravity)
  double soil_surface_ = 0.0;
  double height_at_contact_ = 0.0;
  double peak_strain_ = -1.0;
  CoupledEnergy initial_energy_;
  double initial_plane_work_ = 0.0;
};

}  // namespace touchdown::coupling

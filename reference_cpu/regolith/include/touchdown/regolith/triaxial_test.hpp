#pragma once
/// \file
/// Calibration: the numerical triaxial test (cubical, servo-controlled walls) of a sphere sample
/// in the state of a landing bed (docs/verification/soil_calibration.md gives the theory, the
/// verification and the calibration of rolling resistance against TJ-1's friction angle).
///
/// Preparation: the bed generator deposits the spheres under gravity in a box with the sample's
/// material on its walls (as a landing bed is made); the bed is struck off (spheres whose centre
/// lies above the cut are removed), six frictionless planes close the faces (the four side walls
/// of the deposition and the floor where they were, a lid on the highest sphere) and gravity is
/// switched off. Consolidation: the six planes are servo-controlled to the isotropic confining
/// stress sigma_3. Shearing: the lid moves down at a constant speed (constant engineering axial
/// strain rate) while the four lateral planes keep sigma_3.
///
/// Stresses come from the plane forces (Backend::plane_forces) over the current face areas (the
/// box between the planes), each averaged over the interval between two records. The servo moves
/// plane k at v_k = alpha (sigma_target - sigma_k) A_k / (K_k dt) along its inward normal, with K_k
/// the summed Hertz normal stiffness S_n = 2 E* sqrt(R delta) of its contacts: alpha is the
/// fraction of the force error the plane's own contact springs would remove in one step, the
/// classic wall servo (Itasca PFC; Cundall's servo for a wall of known stiffness); the speed is
/// capped so that the wall never drives the sample faster than a quasi-static rate.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/bonds.hpp"
#include "touchdown/regolith/bed_fabric.hpp"
#include "touchdown/regolith/bed_generator.hpp"
#include "touchdown/scene.hpp"

namespace touchdown::regolith {

/// Parallel bonds in the sample (docs/verification/soil_calibration.md, "Bonded samples"): the
/// landing beds' bond model and rule (bond_bed(): every pair whose gap is within
/// settings.creation_gap_tolerance of the mean radius, bonded unstressed at rest).
enum class TriaxialBondStage {
  /// Bond the sample consolidated and held at sigma_3 (default): the bonds start unstressed in
  /// the state that is sheared, as a landing bed's start unstressed in the state the pad loads.
  after_consolidation,
  /// Bond the struck-off sample in the closed box, then consolidate it (the bonds take the
  /// consolidation's compression); for comparison.
  before_consolidation,
};

struct TriaxialBonding {
  bool enabled = false;
  /// Strengths (tensile_strength, shear_strength: > 0, +infinity unbreakable), stiffness
  /// (youngs_modulus / poisson_ratio / *_stiffness_per_area; unset: the soil's E and nu, the
  /// drop's default), radius_multiplier, creation_gap_tolerance (the drop: 0.02) and
  /// contact_in_parallel (the drop's default: off, the bond replaces the contact).
  ParallelBondSettings settings = [] {
    ParallelBondSettings b;
    b.creation_gap_tolerance = 0.02;  // touchdown_earth_drop's --gap-tolerance default
    return b;
  }();
  TriaxialBondStage stage = TriaxialBondStage::after_consolidation;
  /// Time step of the bonded stages as a fraction of the Rayleigh step. A bonded pair's critical
  /// step is ~0.42 of it and a sphere with Z bonds ~sqrt(Z / 2) times less (docs/theory/
  /// bonds.md): ~0.25 at Z = 6, so 0.1 keeps a factor 2.5.
  double time_step_fraction = 0.1;
};

struct TriaxialRecord;

struct TriaxialSpec {
  Material soil;  ///< sphere material (friction, restitution, rolling friction)
  SizeDistribution sizes;
  /// Spheres wanted in the sample after the strike-off (the deposition holds more: the sample
  /// side L follows from this count at a solid fraction of 0.58; the bed is deposited L + 3 d_max
  /// deep and cut at L or two largest diameters below the surface, whichever is lower).
  std::int64_t particle_count = 2000;
  double confining_stress = 100e3;  ///< sigma_3, Pa
  /// Axial strain rate, 1/s; 0: the rate that gives `inertial_number` at sigma_3.
  double axial_strain_rate = 0.0;
  /// Target inertial number I = rate d_mean sqrt(rho_s / sigma_3) when the rate is 0 (quasi-static
  /// below 1e-3; GDR MiDi 2004, da Cruz et al. 2005).
  double inertial_number = 1e-3;
  double final_axial_strain = 0.25;  ///< engineering strain at which the test stops
  /// Strain window whose mean stress ratio gives the critical-state (large-strain) angle.
  double critical_state_from = 0.15;
  double critical_state_to = 0.25;
  double record_strain = 0.0025;  ///< axial strain between two records (stress averaged over it)
  /// alpha above, in (0, 1]. The spheres on a plane answer its move within a few steps, not at
  /// once, so the stable alpha shrinks with the step: at 0.1 of the Rayleigh step 0.25 and 0.5
  /// oscillated (the faces' mean stresses stuck 20 % apart) and 0.05 converged; at 0.2, 0.25
  /// converged but agitated the sample more than 0.05 (docs/verification/soil_calibration.md).
  double servo_gain = 0.05;
  /// Servo speed cap as a strain rate of the sample, times the axial rate (consolidation and the
  /// lateral planes while shearing).
  double servo_speed_factor = 2.0;
  /// Consolidated when every plane's stress, averaged over a window (the time the axial stage
  /// takes for one record, at least 100 steps), is within this fraction of sigma_3 for two
  /// windows in a row.
  double consolidation_tolerance = 0.01;
  double max_consolidation_time = 20.0;  ///< s; not consolidated by then: an error
  /// After consolidation the planes stand still for this long (s) and the stress drift is
  /// recorded: whether the sample is at rest (rolling-resistance spheres may rock).
  double hold_time = 0.1;
  Vec3 deposition_gravity{0.0, 0.0, -1.63};  ///< m/s^2 (lunar, as the landing beds)
  /// The bed generator's settlement test (BedSpec::kinetic_energy_tolerance, max_settling_time):
  /// spheres with constant-torque rolling resistance may never come to rest (they rock), so a
  /// looser tolerance can be needed for them.
  double deposition_kinetic_tolerance = 1e-6;
  double max_deposition_time = 20.0;  ///< s
  /// Deposit with rolling friction 0 and switch the soil's rolling friction on for the closed
  /// box, as the landing beds are made (touchdown_earth_drop --rolling-friction). Default off:
  /// the deposition uses the soil as given.
  bool deposit_without_rolling = false;
  /// Clump grains (BedSpec::clump_shape; lengths in units of the drawn radius): particle_count
  /// then counts clumps; the sample side uses the union's volume, the inertial number the
  /// volume-equivalent diameter d_mean (V_union / V_sphere)^(1/3), and the strike-off keeps the
  /// clumps whose centre of mass lies below the cut. Unset: spheres, as before.
  std::optional<ClumpTemplate> clump_shape;
  /// The deposition's placement (BedSpec::placement; default the lattice, as before).
  BedPlacement placement = BedPlacement::lattice;
  /// Called with the settled bed's fabric (the contacts below the strike-off cut) before the
  /// sample is closed, so that a caller sees it even when the test stops later. Optional.
  std::function<void(const BedFabric&)> on_deposited;
  /// Called with each shear record as it is made (a run that stops later has shown its records
  /// up to the stop). Optional.
  std::function<void(const TriaxialRecord&)> on_record;
  std::uint64_t seed = 1;
  double time_step_fraction = 0.2;  ///< of the Rayleigh step
  TriaxialBonding bonding;
  BackendOptions options;
};

/// One record: means over the interval that ends at `axial_strain`.
struct TriaxialRecord {
  double axial_strain = 0.0;       ///< (H0 - H) / H0
  double volumetric_strain = 0.0;  ///< (V0 - V) / V0, > 0 in compaction
  double sigma_1 = 0.0;            ///< mean of the two axial planes, Pa
  double sigma_3 = 0.0;            ///< mean of the four lateral planes, Pa
  double porosity = 0.0;           ///< 1 - V_solid / V
  double friction_angle_degrees = 0.0;  ///< asin((s1 - s3) / (s1 + s3))
};

struct TriaxialResult {
  std::vector<TriaxialRecord> records;
  double peak_friction_angle_degrees = 0.0;
  double peak_axial_strain = 0.0;
  /// The record of the largest deviator stress sigma_1 - sigma_3 (the failure state for a
  /// Mohr-Coulomb envelope; with cohesion it need not be the record of the largest angle).
  TriaxialRecord peak_deviator;
  /// asin of the mean stress ratio (s1 - s3)/(s1 + s3) over the critical-state window (NaN when
  /// no record lies in it).
  double critical_friction_angle_degrees = 0.0;
  /// Standard deviation of the records' angles in that window (fluctuation, not error), deg.
  double critical_friction_angle_spread_degrees = 0.0;
  std::int64_t sample_particles = 0;  ///< spheres (with clumps: their members)
  std::int64_t sample_clumps = 0;     ///< clumps in the sample (0 for spheres)
  double sample_side = 0.0;           ///< L (deposition box side), m
  double initial_height = 0.0;        ///< H0 after consolidation, m
  double initial_porosity = 0.0;      ///< after consolidation
  /// 2 x sphere-sphere contacts / spheres after consolidation; with clumps, 2 x member contacts
  /// (between clumps) / clumps (two clumps touching at two member pairs count two).
  double initial_coordination = 0.0;
  double deposited_porosity = 0.0;    ///< the bed's core porosity before the strike-off
  /// The settled bed's contact fabric below the strike-off cut (measure_fabric, cone 10 deg).
  BedFabric deposited_fabric;
  /// Over the hold: mean stress at its start and end (Pa), and the kinetic energy at its end
  /// relative to sigma_3 V (a measure of rocking).
  double hold_stress_start = 0.0;
  double hold_stress_end = 0.0;
  double hold_kinetic_ratio = 0.0;
  /// At the end of the hold: root mean square of the spheres' speeds |v| and of their surface
  /// speeds |w| r (m/s). Spheres at rest in a static packing have both ~0; a constant-torque
  /// rolling law that flips sign every step keeps |w| r far above |v| (rocking).
  double hold_rms_speed = 0.0;
  double hold_rms_surface_speed = 0.0;
  /// Work dissipated over the whole test (after the deposition) by Coulomb sliding and by the
  /// rolling torques, J: whether the rolling resistance takes part.
  double friction_work = 0.0;
  double rolling_work = 0.0;
  /// The energy ledger over the test: (E + D - W - E0) / (D + B) at the end (E mechanical, D the
  /// backend's dissipated(), which is net of B, W the planes' work, B = bond_break_contact_energy,
  /// so D + B is the dissipation proper); ~0 when the books close.
  double ledger_closure = 0.0;
  /// Bonds (0 without): created, broken over the test, per sphere (2 x created / spheres), the
  /// energy released by breakage (in the ledger's dissipation), stored in the intact bonds at the
  /// end, and the elastic energy of the sphere-sphere contacts that the new, unstressed bonds
  /// replaced when they were created after consolidation (J; it leaves the books there: the
  /// ledger is closed over each backend's own stage and summed).
  std::int64_t bonds_created = 0;
  std::int64_t bonds_broken = 0;
  /// Broken before the shear began: while the new bonds took the contacts' load over (the
  /// re-consolidation and hold), or in the consolidation when bonded before it.
  std::int64_t bonds_broken_before_shear = 0;
  std::int64_t bonds_broken_at_peak = 0;  ///< in the shear, by the end of the peak-deviator record
  double bonds_per_sphere = 0.0;
  double bond_breakage_work = 0.0;
  double bond_elastic_end = 0.0;
  double bonding_contact_energy_removed = 0.0;
  /// The Hertz elastic energy of the pairs whose bond (replacing the contact) broke at an
  /// overlap, at the step it broke (J): the contact law takes the pair back at that overlap, so
  /// this energy enters with no work done for it. The backend books it
  /// (EnergyReport::bond_break_contact_energy, summed over the stages here).
  double bond_break_contact_energy = 0.0;
  double axial_strain_rate = 0.0;     ///< 1/s
  double inertial_number = 0.0;       ///< at sigma_3 with that rate
  double servo_speed_cap = 0.0;       ///< m/s
  double consolidation_time = 0.0;    ///< s
  double time_step = 0.0;             ///< s
  std::int64_t steps = 0;             ///< all stages (not the deposition)
  double wall_seconds = 0.0;          ///< all stages including the deposition
  /// The sample at the end, the six plane stresses of the last step (x-, x+, y-, y+, z-, z+;
  /// Pa, compression > 0) and speeds, the box [lower, upper] between the planes, and the scene it ran
  /// (for the Love-Weber cross-check of the stress measure).
  ParticleSnapshot final_state;
  std::vector<double> final_plane_stress;
  std::vector<double> final_plane_speed;  ///< along each plane's axis at the last step, m/s
  Vec3 final_lower, final_upper;
  Scene scene;
};

/// Runs the test on the CPU reference. Throws InvalidSceneError for a bad spec (naming the key),
/// touchdown::Error when consolidation does not converge within max_consolidation_time, and
/// SimulationBlowUpError if a step becomes unstable.
TriaxialResult triaxial_test(const TriaxialSpec& spec);

}  // namespace touchdown::regolith

#pragma once
/// \file
/// Scenes and measurements shared by the DEM verification cases: closed-form Hertz impact,
/// head-on and plane impacts run step by step, and small helpers.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/scene.hpp"
#include "../split_mix.hpp"

namespace touchdown::verification {

/// A backend that implements only the interface's pure virtual members (no particles, no
/// steps): for the interface's defaults and for functions that must refuse another backend.
class MinimalBackend final : public Backend {
 public:
  std::string name() const override { return "minimal"; }
  void advance(std::int64_t) override {}
  double time() const override { return 0.0; }
  std::int64_t step_count() const override { return 0; }
  ParticleSnapshot read_particles() const override { return {}; }
  EnergyReport energies() const override { return {}; }
  std::vector<Vec3> plane_forces() const override { return {}; }
  ContactStatistics contact_statistics() const override { return {}; }
};

/// Johnson (1985), Sec. 11.4: elastic Hertz impact at approach speed v.
struct HertzImpact {
  double effective_modulus = 0.0;  ///< E*, Pa
  double effective_radius = 0.0;   ///< R*, m
  double effective_mass = 0.0;     ///< m*, kg
  double approach_speed = 0.0;     ///< relative normal speed, m/s

  /// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
  double max_overlap() const;
  /// F_max = (4/3) E* sqrt(R*) delta_max^(3/2)
  double max_force() const;
  /// t_c = 2 (delta_max / v) int_0^1 du / sqrt(1 - u^(5/2)) = 0.8 B(2/5, 1/2) delta_max / v.
  double contact_time() const;
};

/// 0.8 B(2/5, 1/2) = 2.9432752..., from Gamma functions (not typed in).
double hertz_contact_time_factor();

Material make_material(double youngs_modulus, double poisson_ratio, double density,
                       double restitution = 1.0, double friction = 0.0,
                       NormalForceModel model = NormalForceModel::tension_allowed);

double sphere_mass(double radius, double density);

/// 3 x 3 x 6 spheres of radius 4-6 mm of `material` (material 0), with small random offsets and
/// horizontal velocities (seed 12345), above a floor inside four walls 0.06 m apart, under 1 g:
/// the settling bed of the energy-balance cases.
Scene walled_settling_bed(const Material& material, double time_step);

/// Two equal spheres of `material`, radius R, touching at the origin at t = 0 and approaching
/// along x with +-v/2 (relative speed v); optional spins and tangential velocities.
Scene head_on_scene(const Material& material, double radius, double relative_speed,
                    double time_step);

/// One sphere touching the plane z = 0 at t = 0 (or `gap` above it), moving down at `speed`;
/// the plane is of `plane_material`.
Scene plane_impact_scene(const Material& sphere_material, const Material& plane_material,
                         double radius, double speed, double time_step, double gap = 0.0);

/// What a run through one impact gives, measured from the step-by-step samples.
struct ImpactMeasurement {
  double max_overlap_sampled = 0.0;
  double max_force_sampled = 0.0;
  /// Peaks refined by a parabola through the three samples around the largest one (removes the
  /// O(dt^2) sampling error, so that what remains is the integrator's error).
  double max_overlap = 0.0;
  double max_force = 0.0;
  /// From touching to separation, both zero crossings of the overlap linearly interpolated.
  double contact_time = 0.0;
  double rebound_speed = 0.0;  ///< relative normal speed after separation
  std::int64_t contact_steps = 0;
  ParticleSnapshot final_state;
};

/// Head-on impact: overlap = 2R - (x1 - x0), force = |force on particle 1|.
ImpactMeasurement run_head_on_impact(const Scene& scene, const BackendOptions& options = {});

/// Plane impact: overlap = R - z, force = force on the sphere along z.
ImpactMeasurement run_plane_impact(const Scene& scene, const BackendOptions& options = {});

/// Independent reference for the damped Hertz impact with the EDEM/LIGGGHTS damping: the
/// nondimensional equation y'' = -y^(3/2) - sqrt(5) |beta| y^(1/4) y', y(0) = 0, y'(0) = 1
/// (every Hertz impact with gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*) reduces to it; the
/// restitution depends on beta only), integrated by classical Runge-Kutta with `step` (in units
/// of the nondimensional time; the contact lasts about 3.2). Returns the rebound speed, i.e. the
/// realised restitution. `clipped`: the total force is not allowed below zero.
double damped_hertz_restitution_reference(double input_restitution, bool clipped,
                                          double step = 2.5e-5);

/// Least-squares slope of log|error| against log(steps per contact): the convergence order
/// (positive when the error falls as the step shrinks).
double convergence_order(const std::vector<double>& steps_per_contact,
                         const std::vector<double>& errors);

}  // namespace touchdown::verification

/// \file
/// touchdown_triaxial: the servo-controlled cubical triaxial test (triaxial_test.hpp) of the
/// paper's soil, over lists of rolling-friction values, confining stresses and seeds, printing
/// one table row per run (and, with --curves, the records of each run).
///
///   touchdown_triaxial --count 2000 --rolling 0 0.1 0.3 --confining 25e3 100e3 --seeds 1 2
///   touchdown_triaxial --count 500 --friction 0 --rolling 0 --curves   # frictionless spheres

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "touchdown/errors.hpp"
#include "touchdown/regolith/triaxial_test.hpp"

int main(int argc, char** argv) {
  using namespace touchdown;
  CLI::App app{"Servo-controlled cubical triaxial test of a deposited sphere sample"};
  regolith::TriaxialSpec spec;
  spec.soil.youngs_modulus = 48.8e6;  // paper, Table 1
  spec.soil.poisson_ratio = 0.3;
  spec.soil.density = 1370.0;  // the project's default reading: sphere material density
  spec.soil.restitution = 0.35;
  spec.soil.friction = 0.44;
  std::vector<double> rollings{0.0};
  std::vector<double> confinings{100e3};
  std::vector<std::uint64_t> seeds{1};
  std::vector<double> radii{0.0405, 0.0495};  // 45 mm +- 10 %
  double gravity = 1.63;
  int threads = 1;
  bool curves = false;
  app.add_option("--count", spec.particle_count, "spheres in the sample");
  app.add_option("--friction", spec.soil.friction, "sphere-sphere sliding friction (paper: 0.44)");
  app.add_option("--restitution", spec.soil.restitution, "restitution (paper: 0.35)");
  app.add_option("--rolling", rollings, "sphere-sphere rolling friction values (paper: 0)");
  std::string rolling_model = "constant_torque";
  app.add_option("--rolling-model", rolling_model,
                 "rolling law: constant_torque (default) or elastic_plastic (docs/theory/dem.md)")
      ->check(CLI::IsMember({"constant_torque", "elastic_plastic"}));
  app.add_option("--confining", confinings, "confining stresses sigma_3, Pa");
  app.add_option("--radius", radii, "min and max radius, m")->expected(2);
  app.add_option("--inertial-number", spec.inertial_number, "target inertial number");
  app.add_option("--strain-rate", spec.axial_strain_rate, "axial strain rate, 1/s (0: from I)");
  app.add_option("--final-strain", spec.final_axial_strain, "axial strain at the end");
  app.add_option("--critical-from", spec.critical_state_from, "critical-state window start");
  app.add_option("--critical-to", spec.critical_state_to, "critical-state window end");
  app.add_option("--record-strain", spec.record_strain, "axial strain between records");
  app.add_option("--servo-gain", spec.servo_gain, "servo gain alpha");
  app.add_option("--hold-time", spec.hold_time, "s at rest after consolidation");
  app.add_option("--consolidation-tolerance", spec.consolidation_tolerance,
                 "consolidated: each plane's window-mean stress within this fraction of sigma_3");
  app.add_option("--gravity", gravity, "deposition gravity, m/s^2 (downwards; lunar 1.63)");
  app.add_option("--deposition-tolerance", spec.deposition_kinetic_tolerance,
                 "deposition settled: KE below this x M g d_max");
  app.add_option("--deposition-time", spec.max_deposition_time, "s, deposition time limit");
  app.add_option("--seeds", seeds, "random seeds");
  app.add_option("--step-fraction", spec.time_step_fraction, "time step / Rayleigh step");
  app.add_option("--threads", threads, "CPU threads (0: all)");
  app.add_flag("--curves", curves, "print each run's records");
  app.add_flag("--deposit-without-rolling", spec.deposit_without_rolling,
               "deposit at rolling friction 0, then switch it on (as the landing beds)");
  CLI11_PARSE(app, argc, argv);
  spec.soil.rolling_model = rolling_model == "elastic_plastic" ? RollingModel::elastic_plastic
                                                               : RollingModel::constant_torque;
  fmt::print("rolling model: {}\n", rolling_model);
  spec.sizes = {radii[0], radii[1]};
  spec.deposition_gravity = {0.0, 0.0, -gravity};
  spec.options.threads = threads;

  fmt::print("| mu | mu_r | sigma_3 (kPa) | seed | spheres | n0 | Z0 | phi_peak (deg) | at strain "
             "| phi_cs (deg) | cs spread (deg) | rate (1/s) | I | hold drift | hold KE/(s3 V) "
             "| hold rms v (m/s) | hold rms w r (m/s) | rolling work (J) | sliding work (J) | ledger closure | steps "
             "| wall (s) |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  try {
    for (double confining : confinings) {
      for (double rolling : rollings) {
        for (std::uint64_t seed : seeds) {
          spec.confining_stress = confining;
          spec.soil.rolling_friction = rolling;
          spec.seed = seed;
          const regolith::TriaxialResult r = regolith::triaxial_test(spec);
          fmt::print("| {} | {} | {:.0f} | {} | {} | {:.3f} | {:.2f} | {:.1f} | {:.3f} | {:.1f} | {:.1f} "
                     "| {:.3g} | {:.2g} | {:+.2e} | {:.1e} | {:.1e} | {:.1e} | {:.4g} | {:.4g} | {:.1e} | {} | {:.0f} |\n",
                     spec.soil.friction, rolling, confining / 1e3, seed, r.sample_particles,
                     r.initial_porosity, r.initial_coordination, r.peak_friction_angle_degrees,
                     r.peak_axial_strain, r.critical_friction_angle_degrees,
                     r.critical_friction_angle_spread_degrees, r.axial_strain_rate,
                     r.inertial_number,
                     (r.hold_stress_end - r.hold_stress_start) / spec.confining_stress,
                     r.hold_kinetic_ratio, r.hold_rms_speed, r.hold_rms_surface_speed,
                     r.rolling_work, r.friction_work, r.ledger_closure, r.steps,
                     r.wall_seconds);
          if (curves) {
            fmt::print("  axial strain | volumetric strain | sigma_1 (kPa) | sigma_3 (kPa) | "
                       "porosity | phi (deg)\n");
            for (const regolith::TriaxialRecord& c : r.records) {
              fmt::print("  {:.4f} | {:+.4f} | {:.2f} | {:.2f} | {:.4f} | {:.2f}\n", c.axial_strain,
                         c.volumetric_strain, c.sigma_1 / 1e3, c.sigma_3 / 1e3, c.porosity,
                         c.friction_angle_degrees);
            }
          }
          std::fflush(stdout);
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "touchdown_triaxial: %s\n", e.what());
    return 1;
  }
  return 0;
}

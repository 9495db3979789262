/// Not a test: the flexible lander on the four soil patches (coupling_lander_flexible_landing_test's
/// scene) with lander.multi_rate_steps = k, printing the ledger's closure, the peak forces and,
/// with --csv, the per-long-step history (docs/verification/coupling.md, "Multi-rate at the
/// flexible level").
///
///   coupling_multi_rate_landing_study [k ...] [--duration S] [--mass KG] [--speed M/S]
///       [--buffer N1 N2] [--step-scale F] [--max-overlap F] [--dish SPHERES] [--radius MIN MAX]
///       [--dt S] [--explicit] [--history FILE] [--csv FILE]
///   coupling_multi_rate_landing_study --pad [plate thickness, m]
///
/// --csv FILE writes one row per k (error and speed-up against the first k given, normally 1).
/// --dish: one footpad dish on its body over a bed (footpad_drop_support.hpp) instead of the
/// lander. --pad: the flexible pad drop at the bed's step, dt/2 and dt/4 (k = 1): the plate's
/// energy, the closure and the momentum residual with and without the plate's relative momentum
/// S (the two-way inertia experiment of docs/theory/coupling.md section 6).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "footpad_drop_support.hpp"
#include <exception>
#include "four_patches_support.hpp"
#include "touchdown/coupling/lander_landing.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/lander/lander_model.hpp"

namespace touchdown::verification {
namespace {

struct Options {
  std::vector<int> ks;
  double duration = 0.06;
  double mass = 250.0;
  double speed = 1.0;
  bool implicit_exchange = true;
  double max_overlap = 0.0;  ///< safety.max_overlap_fraction if > 0
  double step_scale = 1.0;  ///< the DEM step as a multiple of the patches' (0.2 Rayleigh)
  double crush_force_1 = 1.0e3, crush_force_2 = 2.0e3;  ///< N, the honeycomb's two stages
  double radius_min = 0.018, radius_max = 0.022;  ///< the dish bed's sphere radii, m
  double time_step = 0.0;  ///< s, the DEM step if > 0 (else the scene's times step_scale)
  int dish_spheres = 0;  ///< > 0: one footpad dish on its body over a bed of this many spheres
  std::string history, csv;
};

struct Run {
  int k = 1;
  double time_step = 0.0;  ///< the DEM step, s
  double seconds = 0.0;
  coupling::LandingSummary summary;
  double end_closure = 0.0;
  std::vector<double> time, total_force, cabin_vz;
  bool blew_up = false;
  std::string diagnosis;
};

Run land(const Options& o, int k) {
  lander::LanderDescription d;
  d.fidelity = lander::LanderFidelity::flexible;
  d.total_mass = o.mass;
  d.clearance = patch_top(four_patches()) + 0.005;
  d.velocity = {0.0, 0.0, -o.speed};
  d.buffer.stages = {{o.crush_force_1, 0.05}, {o.crush_force_2, 0.05}};
  d.multi_rate_steps = k;
  d.structure_implicit_exchange = o.implicit_exchange;
  const lander::LanderModel model = lander::build_lander_model(d);
  Scene soil = four_patches();
  soil.time.step = o.time_step > 0.0 ? o.time_step : soil.time.step * o.step_scale;
  if (o.max_overlap > 0.0) soil.safety.max_overlap_fraction = o.max_overlap;
  BackendOptions serial;
  serial.threads = 1;
  Run r;
  r.k = k;
  r.time_step = soil.time.step;
  coupling::LanderLanding landing(soil, model, 1, BackendKind::cpu, serial);
  const std::int64_t steps = static_cast<std::int64_t>(o.duration / soil.time.step) / 16 * 16;
  std::FILE* history = o.history.empty() ? nullptr
                                         : std::fopen((o.history + "_k" + std::to_string(k) + ".csv").c_str(), "w");
  if (history != nullptr) {
    std::fprintf(history, "time,leg0,leg1,leg2,leg3,total,cabin_vz,closure,fem_strain,fem_kinetic,frame_work\n");
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    for (std::int64_t n = 0; n < steps; n += k) {
      const coupling::LandingSample& s = landing.advance(k);
      r.time.push_back(s.time);
      r.total_force.push_back(norm(s.total_force));
      r.cabin_vz.push_back(s.cabin_velocity.z);
      if (history != nullptr) {
        std::fprintf(history, "%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.9e,%.6e,%.6e,%.6e,%.6e\n", s.time,
                     norm(s.leg_force[0]), norm(s.leg_force[1]), norm(s.leg_force[2]),
                     norm(s.leg_force[3]), norm(s.total_force), s.cabin_velocity.z,
                     s.energies.closure_error(), s.energies.structure_strain,
                     s.energies.structure_kinetic, s.energies.structure_frame_work);
      }
    }
  } catch (const SimulationBlowUpError& e) {
    r.blew_up = true;
    r.diagnosis = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (history != nullptr) std::fclose(history);
  r.summary = landing.summary();
  r.end_closure = landing.last().energies.closure_error();
  return r;
}

/// One dish of the default flexible lander on its footpad body (mass o.mass) dropped at o.speed
/// on a settled bed of o.dish_spheres paper-soil spheres (footpad_drop_support.hpp), multi-rate
/// k; the DEM step --dt (else 1e-4 s times --step-scale).
Run drop_dish(const Options& o, int k) {
  FootpadDrop drop = footpad_drop(o.dish_spheres, o.radius_min, o.radius_max, o.mass, o.speed,
                                  o.time_step > 0.0 ? o.time_step : 1e-4 * o.step_scale);
  Scene& scene = drop.soil;
  if (o.max_overlap > 0.0) scene.safety.max_overlap_fraction = o.max_overlap;
  coupling::CouplingOptions options;
  options.multi_rate_steps = k;
  options.implicit_exchange = o.implicit_exchange;
  BackendOptions serial;
  serial.threads = 1;
  coupling::CoupledSimulation sim(scene, drop.bodies, {drop.mesh}, {drop.dish}, options,
                                  BackendKind::cpu, serial);
  Run r;
  r.k = k;
  r.time_step = scene.time.step;
  const std::int64_t steps = static_cast<std::int64_t>(o.duration / scene.time.step) / 16 * 16;
  std::FILE* history = o.history.empty() ? nullptr
                                         : std::fopen((o.history + "_k" + std::to_string(k) + ".csv").c_str(), "w");
  if (history != nullptr) {
    std::fprintf(history, "time,force,body_vz,closure,mismatch,soil_dissipated,plate_kinetic,plate_strain,frame_work\n");
  }
  const double e0 = sim.energy().total();
  std::printf("k = %d: dt %.3e s, E0 %.1f J\n", k, scene.time.step, e0);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    for (std::int64_t n = 0; n < steps; n += k) {
      sim.advance(k);
      const double f = norm(sim.mesh_load(0).force);
      r.time.push_back(sim.time());
      r.total_force.push_back(f);
      r.cabin_vz.push_back(sim.bodies().body_state(0).velocity.z);
      r.summary.peak_total_force = std::max(r.summary.peak_total_force, f);
      r.summary.peak_leg_force[0] = r.summary.peak_total_force;
      const coupling::CoupledEnergy e = sim.energy();
      r.summary.max_closure_error = std::max(r.summary.max_closure_error, std::fabs(e.closure_error()));
      r.end_closure = e.closure_error();
      if (history != nullptr) {
        std::fprintf(history, "%.6e,%.6e,%.9e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", sim.time(), f,
                     sim.bodies().body_state(0).velocity.z, e.closure_error(),
                     e.interaction_work_mismatch() / e0, e.soil.dissipated(), e.structure_kinetic,
                     e.structure_strain, e.structure_frame_work);
      }
    }
  } catch (const SimulationBlowUpError& e) {
    r.blew_up = true;
    r.diagnosis = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (history != nullptr) std::fclose(history);
  return r;
}

/// Mean |difference| of the run's series from the reference's at the run's samples.
double mean_difference(const Run& run, const Run& ref, const std::vector<double> Run::*series) {
  double sum = 0.0;
  std::size_t count = 0;
  const std::size_t stride = static_cast<std::size_t>(run.k / ref.k);
  const std::vector<double>& a = run.*series;
  const std::vector<double>& b = ref.*series;
  for (std::size_t n = 0; n < a.size() && (n + 1) * stride - 1 < b.size(); ++n, ++count) {
    sum += std::fabs(a[n] - b[(n + 1) * stride - 1]);
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

/// Largest difference of `a` (sampled every k_a steps) from the reference (every step of k_ref)
/// at the reference's samples that fall on a's.
double largest_difference(const Run& run, const Run& ref, const std::vector<double> Run::*series) {
  double worst = 0.0;
  const std::size_t stride = static_cast<std::size_t>(run.k / ref.k);
  const std::vector<double>& a = run.*series;
  const std::vector<double>& b = ref.*series;
  for (std::size_t n = 0; n < a.size() && (n + 1) * stride - 1 < b.size(); ++n) {
    worst = std::max(worst, std::fabs(a[n] - b[(n + 1) * stride - 1]));
  }
  return worst;
}

}  // namespace
}  // namespace touchdown::verification

namespace touchdown::verification {
// EXPERIMENT: the flexible pad drop (flexible_pad_support.hpp) at DEM step scale, k, printing the
// plate's energy, the closure and the momentum residual with the plate's relative momentum.
inline void pad_experiment(double step_scale, int k, double duration, double thickness) {
  Scene scene = flexible_test_bed();
  scene.time.step *= step_scale;
  const FlexiblePad pad = flexible_pad(flexible_bed_top(scene) + 0.002, 1.0, 1, thickness);
  coupling::CouplingOptions o;
  o.multi_rate_steps = k;
  BackendOptions serial;
  serial.threads = 1;
  coupling::CoupledSimulation sim(scene, pad.bodies, {pad.mesh}, {pad.structure}, o, BackendKind::cpu, serial);
  const Vec3 p0 = sim.linear_momentum() + sim.structure_relative_momentum();
  double peak = 0.0, worst_p = 0.0, worst_p1 = 0.0;
  const int steps = static_cast<int>(duration / scene.time.step) / k * k;
  try {
    for (int n = 0; n < steps; n += k) {
      sim.advance(k);
      peak = std::max(peak, sim.structure(0).mechanical_energy());
      worst_p = std::max(worst_p, norm(sim.linear_momentum() + sim.structure_relative_momentum() - p0 - sim.external_impulse()));
      worst_p1 = std::max(worst_p1, norm(sim.linear_momentum() - (p0 - Vec3{}) - sim.external_impulse()));
    }
  } catch (const std::exception& e) {
    std::printf("stopped at %.4f s: %.200s\n", sim.time(), e.what());
  }
  const coupling::CoupledEnergy e = sim.energy();
  std::printf("pad dt x %.3g, k = %d: plate energy peak %.3e J, end %.3e J, frame work %.3e J, closure %.3e, "
              "|p + S - p0 - impulse| %.3e, |p - p0 - impulse| %.3e N s (impulse %.3f), body vz %.6f\n",
              step_scale, k, peak, sim.structure(0).mechanical_energy(), e.structure_frame_work,
              e.closure_error(), worst_p, worst_p1, norm(sim.external_impulse()), sim.bodies().body_state(0).velocity.z);
}
}  // namespace touchdown::verification

int main(int argc, char** argv) {
  using namespace touchdown::verification;
  if (argc > 1 && std::string(argv[1]) == "--pad") {
    for (double scale : {1.0, 0.5, 0.25}) pad_experiment(scale, 1, 0.06, argc > 2 ? std::atof(argv[2]) : 0.002);
    return 0;
  }
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--duration" && i + 1 < argc) {
      o.duration = std::atof(argv[++i]);
    } else if (a == "--mass" && i + 1 < argc) {
      o.mass = std::atof(argv[++i]);
    } else if (a == "--speed" && i + 1 < argc) {
      o.speed = std::atof(argv[++i]);
    } else if (a == "--buffer" && i + 2 < argc) {
      o.crush_force_1 = std::atof(argv[++i]);
      o.crush_force_2 = std::atof(argv[++i]);
    } else if (a == "--step-scale" && i + 1 < argc) {
      o.step_scale = std::atof(argv[++i]);
    } else if (a == "--max-overlap" && i + 1 < argc) {
      o.max_overlap = std::atof(argv[++i]);
    } else if (a == "--dish" && i + 1 < argc) {
      o.dish_spheres = std::atoi(argv[++i]);
    } else if (a == "--radius" && i + 2 < argc) {
      o.radius_min = std::atof(argv[++i]);
      o.radius_max = std::atof(argv[++i]);
    } else if (a == "--dt" && i + 1 < argc) {
      o.time_step = std::atof(argv[++i]);
    } else if (a == "--explicit") {
      o.implicit_exchange = false;
    } else if (a == "--history" && i + 1 < argc) {
      o.history = argv[++i];
    } else if (a == "--csv" && i + 1 < argc) {
      o.csv = argv[++i];
    } else {
      o.ks.push_back(std::atoi(a.c_str()));
    }
  }
  if (o.ks.empty()) o.ks = {1, 2, 4, 8};
  std::vector<Run> runs;
  for (int k : o.ks) runs.push_back(o.dish_spheres > 0 ? drop_dish(o, k) : land(o, k));
  std::FILE* csv = o.csv.empty() ? nullptr : std::fopen(o.csv.c_str(), "w");
  if (csv != nullptr) {
    std::fprintf(csv, "k,seconds,speed_up,peak_total_force,peak_force_error,max_force_error,"
                      "max_cabin_vz_error,max_closure,end_closure,blew_up,mean_force_error,long_step_s\n");
  }
  const Run& ref = runs.front();
  std::printf("%3s %8s %7s %10s %30s %10s %10s %10s %10s\n", "k", "wall s", "speedup", "peak F N",
              "legs kN", "dF/Fpk", "dvz m/s", "max|clos|", "end clos");
  for (const Run& r : runs) {
    const double force_error = largest_difference(r, ref, &Run::total_force) / ref.summary.peak_total_force;
    const double vz_error = largest_difference(r, ref, &Run::cabin_vz);
    const auto& p = r.summary.peak_leg_force;
    std::printf("%3d %8.2f %7.2f %10.1f %7.2f/%6.2f/%6.2f/%6.2f %10.3e %10.3e %10.3e %10.3e%s\n", r.k,
                r.seconds, ref.seconds / r.seconds, r.summary.peak_total_force, 1e-3 * p[0],
                1e-3 * p[1], 1e-3 * p[2], 1e-3 * p[3], force_error, vz_error,
                r.summary.max_closure_error, r.end_closure, r.blew_up ? "  BLEW UP" : "");
    if (r.blew_up) std::printf("    %s\n", r.diagnosis.c_str());
    if (csv != nullptr) {
      std::fprintf(csv, "%d,%.4f,%.4f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%d,%.6e,%.6e\n", r.k, r.seconds,
                   ref.seconds / r.seconds, r.summary.peak_total_force,
                   std::fabs(r.summary.peak_total_force - ref.summary.peak_total_force) /
                       ref.summary.peak_total_force,
                   force_error, vz_error, r.summary.max_closure_error, r.end_closure,
                   r.blew_up ? 1 : 0,
                   mean_difference(r, ref, &Run::total_force) / ref.summary.peak_total_force,
                   r.time_step * r.k);
    }
  }
  if (csv != nullptr) std::fclose(csv);
  return 0;
}

// touchdown run, for a scene with a `lander` section: the lander (reference_cpu/lander) lands on
// the scene's soil through coupling::LanderLanding (soil and multibody lander in one loop at the
// DEM step). Writes the usual particle run file (frames, XDMF, time history) and the landing file
// (io/landing_file.hpp: per-leg forces, depth, penetration, strokes, energies, the ledger).
// Stops cleanly on SIGINT/SIGTERM and on a blow-up, with everything written so far readable.
#include "command_landing.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <memory>

#include "exit_codes.hpp"
#include "progress_display.hpp"
#include "stop_signals.hpp"
#include "touchdown/coupling/lander_landing.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/lander_scene.hpp"
#include "touchdown/io/landing_file.hpp"
#include "touchdown/io/lander_meshes.hpp"
#include "touchdown/io/run_driver.hpp"
#include "touchdown/lander/lander_model.hpp"

namespace touchdown::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The run file's standard time-history row (io::history_columns order), filled by column name so
/// that a column this command does not know is an error, never a silent zero.
std::vector<double> history_row(const io::SceneFile& scene, const Backend& soil,
                                const EnergyReport& initial) {
  const EnergyReport e = soil.energies();
  const ContactStatistics c = soil.contact_statistics();
  const std::map<std::string, double> values{
      {"time", soil.time()},
      {"step", static_cast<double>(soil.step_count())},
      {"translational_kinetic_energy", e.translational_kinetic},
      {"rotational_kinetic_energy", e.rotational_kinetic},
      {"gravitational_potential_energy", e.gravitational_potential},
      {"normal_elastic_energy", e.normal_elastic},
      {"tangential_elastic_energy", e.tangential_elastic},
      {"normal_damping_work", e.normal_damping_work},
      {"tangential_damping_work", e.tangential_damping_work},
      {"friction_work", e.friction_work},
      {"rolling_friction_work", e.rolling_friction_work},
      {"bond_elastic_energy", e.bond_elastic},
      {"bond_breakage_work", e.bond_breakage_work},
      {"rolling_elastic_energy", e.rolling_elastic},
      {"bond_break_contact_energy", e.bond_break_contact_energy},
      {"boundary_damping_work", e.boundary_damping_work},
      {"boundary_elastic_energy", e.boundary_elastic},
      {"work_by_moving_walls", e.work_by_moving_walls},
      {"energy_balance_error", io::energy_balance(initial, e).error},
      {"particle_contacts", static_cast<double>(c.particle_contacts)},
      {"wall_contacts", static_cast<double>(c.wall_contacts)},
      {"broken_bonds", static_cast<double>(e.broken_bonds)},
      {"max_overlap_fraction", c.max_overlap_fraction}};
  std::vector<double> row;
  ParticleSnapshot snapshot;
  std::vector<Vec3> walls;
  std::size_t probe = 0, axis = 0;
  for (const io::HistoryColumn& column : io::history_columns(scene)) {
    const auto it = values.find(column.name);
    if (it != values.end()) {
      row.push_back(it->second);
      continue;
    }
    if (probe >= scene.output.probes.size()) {
      throw io::OutputError("the landing run does not know the history column " + column.name);
    }
    const io::Probe& p = scene.output.probes[probe];
    Vec3 v;
    if (p.kind == io::Probe::Kind::wall_force) {
      if (walls.empty()) walls = soil.plane_forces();
      v = walls.at(static_cast<std::size_t>(p.plane));
    } else {
      if (snapshot.particles.size() == 0) snapshot = soil.read_particles();
      const auto i = static_cast<std::size_t>(p.particle);
      switch (p.quantity) {
        case io::ParticleQuantity::position:
          v = snapshot.particles.position.at(i);
          break;
        case io::ParticleQuantity::velocity:
          v = snapshot.particles.velocity.at(i);
          break;
        case io::ParticleQuantity::angular_velocity:
          v = snapshot.particles.angular_velocity.at(i);
          break;
        case io::ParticleQuantity::force:
          v = snapshot.force.at(i);
          break;
      }
    }
    row.push_back(axis == 0 ? v.x : axis == 1 ? v.y : v.z);
    if (++axis == 3) {
      axis = 0;
      ++probe;
    }
  }
  return row;
}

// `legs`: the lander has legs with joints (not the rigid level); without them the legs' readings
// do not exist and their columns are not written (no NaN columns in the output).
std::vector<io::HistoryColumn> landing_columns(bool legs) {
  std::vector<io::HistoryColumn> c{{"time", "s"}, {"step", "1"}};
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("leg{}_force", k), "N"});
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("leg{}_force_up", k), "N"});
  c.insert(c.end(), {{"total_force", "N"},
                     {"total_force_up", "N"},
                     {"cabin_vx", "m/s"},
                     {"cabin_vy", "m/s"},
                     {"cabin_vz", "m/s"},
                     {"centre_of_mass_height", "m"},
                     {"impact_depth", "m"}});
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("footpad{}_penetration", k), "m"});
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("buffer{}_stroke", k), "m"});
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("buffer{}_crush_work", k), "J"});
  c.insert(c.end(), {{"lander_kinetic_energy", "J"},
                     {"lander_potential_energy", "J"},
                     {"E1_strain", "J"},
                     {"E2_lander_mechanical", "J"},
                     {"E3_buffers", "J"},
                     {"E4_soil", "J"},
                     {"E4_soil_measured", "J"},
                     {"soil_mechanical_energy", "J"},
                     {"soil_kinetic_energy", "J"},
                     {"soil_dissipated", "J"},
                     {"ledger_closure_error", "1"},
                     {"coupled_closure_error", "1"},
                     {"mesh_contacts", "1"}});
  // The soil's force on each leg's struts (capsule chains, lander.strut_contacts; not in the
  // leg forces above), their sum and the struts' contact count (zeros without strut contacts).
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("strut{}_force", k), "N"});
  c.insert(c.end(), {{"total_strut_force", "N"}, {"strut_contacts", "1"}});
  // The two other readings of each leg's load (docs/theory/lander.md, "Leg loads"): the primary
  // strut's axial force and the leg's force on the cabin (magnitude, along -gravity, world
  // components); absent at the rigid level (no legs).
  if (!legs) return c;
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("buffer{}_force", k), "N"});
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("cabin{}_force", k), "N"});
  for (int k = 0; k < 4; ++k) c.push_back({fmt::format("cabin{}_force_up", k), "N"});
  for (const char* axis : {"x", "y", "z"}) {
    for (int k = 0; k < 4; ++k) c.push_back({fmt::format("cabin{}_force_{}", k, axis), "N"});
  }
  return c;
}

std::vector<double> landing_row(const coupling::LanderLanding& landing, const Vec3& up, bool legs) {
  const coupling::LandingSample& s = landing.last();
  const coupling::LandingEnergies& l = s.energies;
  const Backend& soil = landing.simulation().soil();
  const EnergyReport e = soil.energies();
  std::vector<double> r{s.time, static_cast<double>(soil.step_count())};
  for (const Vec3& f : s.leg_force) r.push_back(norm(f));
  for (const Vec3& f : s.leg_force) r.push_back(dot(f, up));
  r.insert(r.end(), {norm(s.total_force), dot(s.total_force, up), s.cabin_velocity.x,
                     s.cabin_velocity.y, s.cabin_velocity.z, s.centre_of_mass_height,
                     s.impact_depth});
  r.insert(r.end(), s.footpad_penetration.begin(), s.footpad_penetration.end());
  r.insert(r.end(), s.buffer_stroke.begin(), s.buffer_stroke.end());
  r.insert(r.end(), s.buffer_absorbed.begin(), s.buffer_absorbed.end());
  r.insert(r.end(), {l.lander_kinetic, l.lander_potential, l.strain, l.lander_mechanical,
                     l.buffer_absorbed, l.soil_share, l.soil_measured, l.soil_mechanical_change,
                     e.translational_kinetic + e.rotational_kinetic, l.soil_dissipated,
                     l.closure_error(), s.closure_error,
                     static_cast<double>(soil.mesh_contacts().size())});
  for (const Vec3& f : s.strut_force) r.push_back(norm(f));
  r.insert(r.end(), {norm(s.total_strut_force), static_cast<double>(s.strut_contacts)});
  if (!legs) return r;  // as landing_columns
  r.insert(r.end(), s.buffer_force.begin(), s.buffer_force.end());
  for (const Vec3& f : s.cabin_force) r.push_back(norm(f));
  for (const Vec3& f : s.cabin_force) r.push_back(dot(f, up));
  for (const Vec3& f : s.cabin_force) r.push_back(f.x);
  for (const Vec3& f : s.cabin_force) r.push_back(f.y);
  for (const Vec3& f : s.cabin_force) r.push_back(f.z);
  return r;
}

std::vector<io::LandingValue> ledger_values(const coupling::LandingEnergies& l) {
  return {{"time", l.time, "s"},
          {"E0", l.initial, "J"},
          {"E1", l.strain, "J"},
          {"E2", l.lander_mechanical, "J"},
          {"E3", l.buffer_absorbed, "J"},
          {"E4", l.soil_share, "J"},
          {"E4_over_E0", l.absorption_ratio(), "1"},
          {"E4_measured", l.soil_measured, "J"},
          {"soil_mechanical_change", l.soil_mechanical_change, "J"},
          {"soil_dissipated", l.soil_dissipated, "J"},
          {"soil_plane_work", l.soil_plane_work, "J"},
          {"closure_error", l.closure_error(), "1"},
          {"lander_kinetic", l.lander_kinetic, "J"},
          {"lander_potential", l.lander_potential, "J"},
          {"buffer_crush_work", l.buffer_crush_work, "J"}};
}

/// Largest |strut force| per leg over the samples (every multibody step), N.
using StrutPeaks = std::array<double, 4>;

void update_strut_peaks(const coupling::LandingSample& s, StrutPeaks& peaks) {
  for (std::size_t k = 0; k < peaks.size(); ++k) peaks[k] = std::max(peaks[k], norm(s.strut_force[k]));
}

std::vector<io::LandingValue> summary_values(const coupling::LandingSummary& s,
                                             const StrutPeaks& strut_peaks, double wall,
                                             bool legs) {
  std::vector<io::LandingValue> v;
  for (int k = 0; k < 4; ++k) {
    v.push_back({fmt::format("peak_leg{}_force", k), s.peak_leg_force[k], "N"});
    v.push_back({fmt::format("peak_leg{}_force_time", k), s.peak_leg_force_time[k], "s"});
  }
  v.push_back({"peak_total_force", s.peak_total_force, "N"});
  v.push_back({"peak_total_force_time", s.peak_total_force_time, "s"});
  v.push_back({"first_contact_time", s.first_contact_time, "s"});
  v.push_back({"max_impact_depth", s.max_impact_depth, "m"});
  for (int k = 0; k < 4; ++k) {
    v.push_back({fmt::format("max_footpad{}_penetration", k), s.max_footpad_penetration[k], "m"});
  }
  for (int k = 0; k < 4; ++k) {
    v.push_back({fmt::format("max_buffer{}_stroke", k), s.max_buffer_stroke[k], "m"});
  }
  for (std::size_t k = 0; k < 4; ++k) {
    v.push_back({fmt::format("peak_strut{}_force", k), strut_peaks[k], "N"});
  }
  v.push_back({"peak_total_strut_force", s.peak_total_strut_force, "N"});
  v.push_back({"max_strut_contacts", static_cast<double>(s.max_strut_contacts), "1"});
  for (int k = 0; k < 4 && legs; ++k) {  // absent at the rigid level (no legs)
    v.push_back({fmt::format("peak_buffer{}_force", k), s.peak_buffer_force[k], "N"});
    v.push_back({fmt::format("peak_buffer{}_force_time", k), s.peak_buffer_force_time[k], "s"});
  }
  for (int k = 0; k < 4 && legs; ++k) {
    v.push_back({fmt::format("peak_cabin{}_force", k), s.peak_cabin_force[k], "N"});
    v.push_back({fmt::format("peak_cabin{}_force_time", k), s.peak_cabin_force_time[k], "s"});
  }
  v.push_back({"max_coupled_closure_error", s.max_closure_error, "1"});
  v.push_back({"wall_seconds", wall, "s"});
  return v;
}

/// The wall-time breakdown of the run: the coupled loop's phases (CoupledSimulation::phase_times:
/// the soil's DEM steps, the soil-structure exchange, the flexible structures, the multibody
/// steps, and the rest of the coupled step), the output (frames with their meshes, rows, sidecar)
/// and what is left of the loop's wall time (the landing's sampling, progress polls).
struct TimingRow {
  std::string name;
  double seconds = 0.0;
};

std::vector<TimingRow> timing_rows(const coupling::CoupledSimulation& simulation, double wall,
                                   double output) {
  const coupling::CouplingPhaseTimes& t = simulation.phase_times();
  return {{"soil", t.soil_seconds},
          {"exchange", t.exchange_seconds},
          {"structures", t.structure_seconds},
          {"multibody", t.multibody_seconds},
          {"coupling_bookkeeping", t.total_seconds - t.soil_seconds - t.exchange_seconds -
                                       t.structure_seconds - t.multibody_seconds},
          {"output", output},
          {"sampling_and_other", wall - t.total_seconds - output},
          {"total", wall}};
}

void print_timing(const std::vector<TimingRow>& rows, std::int64_t steps) {
  const double total = rows.back().seconds;
  fmt::print("  wall time by phase          seconds   ms/step   share\n");
  for (const TimingRow& r : rows) {
    fmt::print("    {:<24} {:>9.3f} {:>9.4f} {:>6.1f} %\n", r.name, r.seconds,
               steps > 0 ? 1e3 * r.seconds / static_cast<double>(steps) : 0.0,
               total > 0.0 ? 100.0 * r.seconds / total : 0.0);
  }
}

void print_ledger(const char* what, const coupling::LandingEnergies& l) {
  fmt::print("  {:<16} t = {:.4f} s: E0 {:.1f}, E1 {:.2f}, E2 {:.1f}, E3 {:.1f}, E4 {:.1f} J "
             "(E4/E0 {:.3f}); measured on the soil side {:.1f} J (dissipated {:.1f}, mechanical "
             "{:+.1f}); closure {:.2e}\n",
             what, l.time, l.initial, l.strain, l.lander_mechanical, l.buffer_absorbed,
             l.soil_share, l.absorption_ratio(), l.soil_measured, l.soil_dissipated,
             l.soil_mechanical_change, l.closure_error());
}

}  // namespace

int command_run_landing(const RunOptions& options, const io::SceneFile& scene) {
  // The soil runs on either backend (the CUDA backend has the moving mesh walls of the footpads);
  // the lander (multibody, buffers) always runs on the host.
  const BackendKind kind = options.backend == "cuda" ? BackendKind::cuda : BackendKind::cpu;
  if (kind == BackendKind::cpu && options.precision == "mixed") {
    fmt::print(stderr,
               "touchdown: --precision mixed needs --backend cuda (the CPU reference is double "
               "precision only)\n");
    return exit_usage;
  }
  const io::LanderScene& spec = *scene.lander;
  // The legs' buffer and cabin readings exist where the lander has jointed legs (not rigid).
  const bool legs = spec.description.fidelity != lander::LanderFidelity::rigid;
  BackendOptions backend_options;
  backend_options.threads = options.threads;
  backend_options.precision =
      options.precision == "mixed" ? Precision::mixed : Precision::double_precision;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  std::unique_ptr<coupling::LanderLanding> landing;
  lander::LanderModel model;
  try {
    model = lander::build_lander_model(spec.description);
    landing = std::make_unique<coupling::LanderLanding>(scene.scene, model, spec.footpad_material,
                                                        kind, backend_options);
  } catch (const InvalidSceneError& e) {
    fmt::print(stderr, "touchdown: invalid scene: {}: {}\n(the run did not start)\n",
               options.scene, e.what());
    return exit_invalid_scene;
  } catch (const BackendUnavailableError& e) {
    fmt::print(stderr, "touchdown: backend '{}' unavailable: {}\n", options.backend, e.what());
    return exit_backend_unavailable;
  }
  const Backend& soil = landing->simulation().soil();
  const double g = norm(scene.scene.gravity);
  const Vec3 up = g > 0.0 ? (-1.0 / g) * scene.scene.gravity : Vec3{0.0, 0.0, 1.0};

  const std::filesystem::path scene_path(options.scene);
  const std::string stem = scene_path.stem().string();
  const std::filesystem::path out_dir = options.out.empty() ? std::filesystem::path("runs") / stem
                                                            : std::filesystem::path(options.out);
  const io::RunPaths paths = io::run_paths(out_dir, stem);
  const io::LandingPaths landing_paths = io::landing_paths(out_dir, stem);

  io::RunMetadata metadata;
  metadata.scene_file = options.scene;
  metadata.scene_text = scene.text;
  metadata.backend = soil.name() + " + lander (coupled)";
  metadata.precision = options.precision;
  metadata.threads = threads;
  metadata.time_step = scene.scene.time.step;
  metadata.end_time = scene.scene.time.end_time;
  for (const Material& m : scene.scene.materials) metadata.material_names.push_back(m.name);
  for (const Plane& p : scene.scene.planes) metadata.plane_names.push_back(p.name);

  const double dt = scene.scene.time.step;
  // With multi-rate coupling the run advances in whole multibody steps of k DEM steps (the end
  // rounded up to the next one).
  const std::int64_t k = landing->simulation().multi_rate_steps();
  const std::int64_t total = (io::total_steps(scene.scene) + k - 1) / k * k;
  const std::int64_t frame_every = io::steps_per_interval(scene.output.frame_interval, dt);
  const std::int64_t row_every = io::steps_per_interval(scene.output.history_interval, dt);
  fmt::print("touchdown run {}: landing of a {} lander, {:g} kg at {:g} m/s{} on {} particles; "
             "step {:.4g} s, end {:g} s ({} steps)\n",
             options.scene, lander::to_string(spec.description.fidelity),
             spec.description.total_mass, spec.landing_speed,
             spec.landing_mode.empty() ? std::string() : ", mode " + spec.landing_mode,
             scene.scene.particles.size(), dt, scene.scene.time.end_time, total);
  fmt::print("  backend          {} + multibody lander ({} bodies), {} threads\n", soil.name(),
             model.multibody.bodies.size(), threads);
  fmt::print("  output           {}\n", out_dir.string());
  std::fflush(stdout);

  install_stop_handlers();
  const EnergyReport initial = soil.energies();
  std::string status = "completed", message;
  int stop_signal = 0;
  std::int64_t step = 0;
  double wall = 0.0;
  double output_seconds = 0.0;  // writing frames (particles, meshes), rows and the sidecar
  std::optional<BlowUpDiagnosis> diagnosis;
  std::int64_t frames = 0, rows = 0;
  StrutPeaks strut_peaks{};
  update_strut_peaks(landing->last(), strut_peaks);
  try {
    io::RunWriter writer(paths, metadata, scene.output.fields, io::history_columns(scene));
    io::LandingWriter landing_writer(
        landing_paths, landing_columns(legs),
        {{"scene_file", options.scene},
         {"fidelity", lander::to_string(spec.description.fidelity)},
         {"landing_mode", spec.landing_mode},
         {"ledger_instant", coupling::to_string(landing->summary().ledger_instant)},
         {"particle_file", paths.hdf5.filename().string()}});
    landing_writer.write_group(
        "lander", {{"total_mass", spec.description.total_mass, "kg"},
                   {"landing_speed", spec.landing_speed, "m/s"},
                   {"slope_angle", spec.slope_angle * 180.0 / M_PI, "deg"},
                   {"uphill_azimuth", spec.uphill_azimuth * 180.0 / M_PI, "deg"},
                   {"gravity", g, "m/s^2"},
                   {"soil_surface", spec.soil_surface, "m"},
                   {"leg_mass_fraction", model.mass.leg_fraction(), "1"},
                   {"time_step", dt, "s"}});
    std::int64_t last_frame = -1, last_row = -1, next_frame = 0, next_row = 0;
    const auto write = [&](bool force) {
      const Clock::time_point output_start = Clock::now();
      // Due at the first step at or past each multiple of the interval (every multiple when the
      // loop advances one DEM step at a time).
      if ((force || step >= next_frame) && last_frame != step) {
        // The particles, the soil's bonds and clumps (if any) and the lander's meshes at this
        // instant.
        writer.write_frame(soil.time(), soil.step_count(), soil.read_particles(), soil.read_bonds(),
                           io::coupled_frame_meshes(landing->simulation(), landing->lander().meshes),
                           io::clumps_now(soil, scene.scene.clumps));
        last_frame = step;
        next_frame = (step / frame_every + 1) * frame_every;
      }
      if ((force || step >= next_row) && last_row != step) {
        writer.append_history(history_row(scene, soil, initial));
        landing_writer.append(landing_row(*landing, up, legs));
        last_row = step;
        next_row = (step / row_every + 1) * row_every;
      }
      output_seconds += seconds_since(output_start);
    };
    write(true);
    ProgressDisplay progress(isatty(STDERR_FILENO) == 1, options.status_interval);
    output_seconds = 0.0;  // the breakdown covers the loop (and the last frame), not the first frame
    const Clock::time_point start = Clock::now();
    io::RunProgress p{0, total, soil.time(), scene.scene.time.end_time, 0.0,
                      scene.scene.particles.size()};
    Clock::time_point last_poll = start;
    while (step < total) {
      if (seconds_since(last_poll) > 0.1) {  // a few polls per second keep Ctrl-C responsive
        last_poll = Clock::now();
        stop_signal = requested_stop_signal();
        if (stop_signal != 0) {
          status = "interrupted";
          break;
        }
        p.step = step;
        p.time = soil.time();
        p.wall_seconds = seconds_since(start);
        progress.on_progress(p);
      }
      try {
        landing->advance(k);
      } catch (const SimulationBlowUpError& e) {
        status = "blew_up";
        message = e.what();
        diagnosis = e.diagnosis();
        break;
      }
      step += k;
      update_strut_peaks(landing->last(), strut_peaks);
      write(false);
    }
    progress.finish();
    write(true);  // whatever ended the run, its last state is in both files
    wall = seconds_since(start);
    landing_writer.write_group("summary", summary_values(landing->summary(), strut_peaks, wall, legs));
    landing_writer.write_group(
        "ledger", ledger_values(landing->summary().ledger),
        {{"instant", coupling::to_string(landing->summary().ledger_instant)}});
    landing_writer.write_group("ledger_final", ledger_values(landing->last().energies));
    std::vector<io::LandingValue> timing;
    for (const TimingRow& r : timing_rows(landing->simulation(), wall, output_seconds)) {
      timing.push_back({r.name + "_seconds", r.seconds, "s"});
    }
    timing.push_back({"steps", static_cast<double>(step), "1"});
    landing_writer.write_group("timing", timing);
    if (status == "completed") {
      message = fmt::format("reached t = {:g} s after {} steps", soil.time(), step);
    } else if (status == "interrupted") {
      message = fmt::format("stopped by signal {} at t = {:g} s after {} steps", stop_signal,
                            soil.time(), step);
    }
    frames = writer.frames_written();
    rows = landing_writer.rows_written();
    writer.close(status, message);
    landing_writer.close(status, message);
  } catch (const io::OutputError& e) {
    fmt::print(stderr, "\ntouchdown: output error: {}\n", e.what());
    return exit_output_error;
  }

  const coupling::LandingSummary& s = landing->summary();
  if (status == "completed") {
    fmt::print("touchdown run: landing completed\n");
  } else if (status == "interrupted") {
    fmt::print("touchdown run: stopped by signal {}; the output is complete up to t = {:.6g} s\n",
               stop_signal, soil.time());
  } else {
    fmt::print("touchdown run: the simulation blew up: {}\n", message);
    if (diagnosis) fmt::print("  detected at      step {}, t = {:.6g} s\n", diagnosis->step, diagnosis->time);
  }
  fmt::print("  steps            {} of {} (t = {:.6g} s)\n", step, total, soil.time());
  fmt::print("  wall time        {}\n", format_duration(wall));
  print_timing(timing_rows(landing->simulation(), wall, output_seconds), step);
  fmt::print("  first contact    t = {:.4f} s\n", s.first_contact_time);
  fmt::print("  peak leg force   {:.2f} {:.2f} {:.2f} {:.2f} kN (at {:.4f} {:.4f} {:.4f} {:.4f} s)\n",
             1e-3 * s.peak_leg_force[0], 1e-3 * s.peak_leg_force[1], 1e-3 * s.peak_leg_force[2],
             1e-3 * s.peak_leg_force[3], s.peak_leg_force_time[0], s.peak_leg_force_time[1],
             s.peak_leg_force_time[2], s.peak_leg_force_time[3]);
  fmt::print("  peak total force {:.2f} kN at {:.4f} s\n", 1e-3 * s.peak_total_force,
             s.peak_total_force_time);
  fmt::print("  peak strut force {:.1f} {:.1f} {:.1f} {:.1f} N per leg, {:.1f} N total, {} "
             "contacts at most\n",
             strut_peaks[0], strut_peaks[1], strut_peaks[2], strut_peaks[3],
             s.peak_total_strut_force, s.max_strut_contacts);
  if (!legs) {
    fmt::print("  buffer force     not applicable (rigid lander: no legs)\n");
    fmt::print("  leg on cabin     not applicable (rigid lander: no legs)\n");
  } else {
    fmt::print("  buffer force     {:.2f} {:.2f} {:.2f} {:.2f} kN peak (primary struts, axial)\n",
               1e-3 * s.peak_buffer_force[0], 1e-3 * s.peak_buffer_force[1],
               1e-3 * s.peak_buffer_force[2], 1e-3 * s.peak_buffer_force[3]);
    fmt::print("  leg on cabin     {:.2f} {:.2f} {:.2f} {:.2f} kN peak (at {:.4f} {:.4f} {:.4f} "
               "{:.4f} s)\n",
               1e-3 * s.peak_cabin_force[0], 1e-3 * s.peak_cabin_force[1],
               1e-3 * s.peak_cabin_force[2], 1e-3 * s.peak_cabin_force[3],
               s.peak_cabin_force_time[0], s.peak_cabin_force_time[1], s.peak_cabin_force_time[2],
               s.peak_cabin_force_time[3]);
  }
  fmt::print("  impact depth     {:.1f} mm max, {:.1f} mm at the end (centre of mass, after first "
             "contact)\n",
             1e3 * s.max_impact_depth, 1e3 * landing->last().impact_depth);
  fmt::print("  pad penetration  {:.1f} {:.1f} {:.1f} {:.1f} mm\n",
             1e3 * s.max_footpad_penetration[0], 1e3 * s.max_footpad_penetration[1],
             1e3 * s.max_footpad_penetration[2], 1e3 * s.max_footpad_penetration[3]);
  fmt::print("  buffer strokes   {:.1f} {:.1f} {:.1f} {:.1f} mm\n", 1e3 * s.max_buffer_stroke[0],
             1e3 * s.max_buffer_stroke[1], 1e3 * s.max_buffer_stroke[2],
             1e3 * s.max_buffer_stroke[3]);
  fmt::print("  cabin velocity   {:+.3f} m/s (along gravity: {:+.3f}) at the end\n",
             landing->last().cabin_velocity.z, -dot(landing->last().cabin_velocity, up));
  print_ledger(fmt::format("ledger ({})", coupling::to_string(s.ledger_instant)).c_str(),
               s.ledger);
  print_ledger("ledger (end)", landing->last().energies);
  fmt::print("  coupled closure  {:.2e} max over the run\n", s.max_closure_error);
  fmt::print("  output           {} ({} frames)\n", paths.hdf5.string(), frames);
  fmt::print("                   {} (open in ParaView)\n", paths.xdmf.string());
  fmt::print("                   {} and {} ({} landing rows), {}\n",
             landing_paths.hdf5.string(), landing_paths.csv.string(), rows,
             landing_paths.ledger.string());
  fmt::print("  plots            python3 -m touchdown.plot {} -o {}\n",
             landing_paths.hdf5.string(), (out_dir / "plots").string());
  std::fflush(stdout);
  if (status == "completed") return exit_success;
  if (status == "interrupted") return exit_interrupted_base + stop_signal;
  return exit_blew_up;
}

}  // namespace touchdown::cli

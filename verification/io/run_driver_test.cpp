// The run loop writes frames and history rows on schedule, records probes, and ends cleanly on a
// stop signal or a blow-up; checked with a contact-free backend whose answer is closed-form.
#include "touchdown/io/run_driver.hpp"

#include <gtest/gtest.h>

#include <csignal>

#include "free_flight_backend.hpp"
#include "temporary_folder.hpp"

namespace touchdown::io::test {
namespace {

// Three spheres thrown in free flight for 100 steps of 1e-4 s; a floor far below for the wall
// probe (the free-flight backend ignores walls).
const char* free_flight_scene = R"(schema_version: 1
materials:
  m: {youngs_modulus: 1e7, poisson_ratio: 0.25, density: 1000, restitution: 0.5, friction: 0.4}
planes:
  - {name: floor, point: [0, 0, -100], normal: [0, 0, 1], material: m}
particles:
  - list:
      - {position: [0, 0, 1], radius: 0.01, material: m, velocity: [1, 0, 2]}
      - {position: [1, 0, 1], radius: 0.01, material: m}
      - {position: [2, 0, 1], radius: 0.02, material: m, velocity: [0, -3, 0]}
gravity: [0, 0, -9.81]
time: {end: 0.01, step: 1.0e-4}
output:
  frame_interval: 0.002
  history_interval: 0.0005
  probes:
    - {name: thrown, particle: 0, quantity: position}
    - {name: thrown_v, particle: 0, quantity: velocity}
    - {name: floor, wall: floor}
)";

struct Fixture {
  TemporaryFolder folder;
  SceneFile scene = load_scene_text(free_flight_scene, "free_flight.yaml");
  RunPaths paths = run_paths(folder.path(), "free_flight");
  RunMetadata metadata() const {
    RunMetadata m;
    m.scene_text = scene.text;
    m.material_names = {"m"};
    m.plane_names = {"floor"};
    return m;
  }
};

std::size_t column(const RunHistory& h, const std::string& name) {
  for (std::size_t c = 0; c < h.columns.size(); ++c) {
    if (h.columns[c] == name) return c;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(RunDriver, FramesAndHistoryRowsFollowTheIntervals) {
  Fixture f;
  FreeFlightBackend backend(f.scene.scene);
  RunWriter writer(f.paths, f.metadata(), f.scene.output.fields, history_columns(f.scene));
  const RunResult r = run_scene(backend, f.scene, writer, nullptr, {});
  EXPECT_EQ(r.end, RunEnd::completed);
  EXPECT_EQ(r.steps, 100);
  // Frames every 20 steps including step 0: 0, 20, ..., 100; rows every 5 steps: 21.
  EXPECT_EQ(r.frames, 6);
  EXPECT_EQ(r.history_rows, 21);
  EXPECT_NEAR(read_run_frame(f.paths.hdf5, 3).time, 0.006, 1e-15);
  EXPECT_EQ(read_run_frame(f.paths.hdf5, -1).step, 100);
  EXPECT_EQ(read_run_info(f.paths.hdf5).status, "completed");
}

TEST(RunDriver, ParticleProbeRecordsTheClosedFormFreeFall) {
  Fixture f;
  FreeFlightBackend backend(f.scene.scene);
  RunWriter writer(f.paths, f.metadata(), f.scene.output.fields, history_columns(f.scene));
  run_scene(backend, f.scene, writer, nullptr, {});
  const RunHistory h = read_run_history(f.paths.hdf5);
  const auto& t = h.values[column(h, "time")];
  const auto& x = h.values[column(h, "thrown_x")];
  const auto& z = h.values[column(h, "thrown_z")];
  const auto& vz = h.values[column(h, "thrown_v_z")];
  ASSERT_EQ(t.size(), 21u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    // Velocity Verlet is exact for constant acceleration; 1e-13 m covers the round-off of 100
    // additions of terms of order 1e-4 m.
    EXPECT_NEAR(x[i], 1.0 * t[i], 1e-13);
    EXPECT_NEAR(z[i], 1.0 + 2.0 * t[i] - 0.5 * 9.81 * t[i] * t[i], 1e-13);
    EXPECT_NEAR(vz[i], 2.0 - 9.81 * t[i], 1e-13);
  }
}

TEST(RunDriver, WallForceProbeReadsPlaneForces) {
  Fixture f;
  FreeFlightBackend backend(f.scene.scene);
  RunWriter writer(f.paths, f.metadata(), f.scene.output.fields, history_columns(f.scene));
  run_scene(backend, f.scene, writer, nullptr, {});
  const RunHistory h = read_run_history(f.paths.hdf5);
  // The test backend reports (plane index, 0, step) for every plane.
  EXPECT_EQ(h.values[column(h, "floor_z")], h.values[column(h, "step")]);
  EXPECT_EQ(h.values[column(h, "floor_x")].back(), 0.0);
}

TEST(RunDriver, EnergyBalanceOfFreeFlightClosesToRoundOff) {
  Fixture f;
  FreeFlightBackend backend(f.scene.scene);
  RunWriter writer(f.paths, f.metadata(), f.scene.output.fields, history_columns(f.scene));
  const RunResult r = run_scene(backend, f.scene, writer, nullptr, {});
  // Exact integration conserves T + V exactly in exact arithmetic; 1e-12 of the turnover is
  // round-off of sums over three particles.
  EXPECT_LT(std::fabs(r.balance.relative()), 1e-12);
  EXPECT_GT(r.balance.scale, 0.0);
  const RunHistory h = read_run_history(f.paths.hdf5);
  for (const double e : h.values[column(h, "energy_balance_error")]) {
    EXPECT_LT(std::fabs(e), 1e-12 * r.balance.scale);
  }
}

TEST(RunDriver, EnergyBalanceCountsDissipatedAndWallWork) {
  EnergyReport start;
  start.translational_kinetic = 10.0;
  start.gravitational_potential = 5.0;
  EnergyReport now;
  now.translational_kinetic = 2.0;
  now.gravitational_potential = 4.0;
  now.normal_elastic = 1.0;
  now.friction_work = 5.0;
  now.normal_damping_work = 4.0;
  now.work_by_moving_walls = 1.0;  // the walls put 1 J in
  // E(t) + D - W = 2 + 4 + 1 + 9 - 1 = 15 = E(0).
  const EnergyBalance b = energy_balance(start, now);
  EXPECT_DOUBLE_EQ(b.error, 0.0);
  // Turnover: |dV| 1 + T0 10 + T 2 + elastic 1 + dissipated 9 + |W| 1 = 24.
  EXPECT_DOUBLE_EQ(b.scale, 24.0);
  now.friction_work = 5.5;
  EXPECT_DOUBLE_EQ(energy_balance(start, now).error, 0.5);
}

TEST(RunDriver, StopSignalEndsTheRunWithAFinalFrameAndInterruptedStatus) {
  Fixture f;
  FreeFlightBackend backend(f.scene.scene);
  RunWriter writer(f.paths, f.metadata(), f.scene.output.fields, history_columns(f.scene));
  int polls = 0;
  const RunResult r =
      run_scene(backend, f.scene, writer, nullptr, [&] { return ++polls > 4 ? SIGTERM : 0; });
  EXPECT_EQ(r.end, RunEnd::interrupted);
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_LT(r.steps, 100);
  EXPECT_GT(r.steps, 0);
  const RunFrame last = read_run_frame(f.paths.hdf5, -1);
  EXPECT_EQ(last.step, r.steps);  // the state at the stop is the last frame
  EXPECT_EQ(read_run_history(f.paths.hdf5).values[1].back(), static_cast<double>(r.steps));
  const RunInfo info = read_run_info(f.paths.hdf5);
  EXPECT_EQ(info.status, "interrupted");
  EXPECT_NE(info.status_message.find("signal 15"), std::string::npos);
}

TEST(RunDriver, BlowUpEndsTheRunWithTheDiagnosisAndTheStateAtDetection) {
  Fixture f;
  FreeFlightBackend backend(f.scene.scene, 37);
  RunWriter writer(f.paths, f.metadata(), f.scene.output.fields, history_columns(f.scene));
  const RunResult r = run_scene(backend, f.scene, writer, nullptr, {});
  EXPECT_EQ(r.end, RunEnd::blew_up);
  ASSERT_TRUE(r.diagnosis.has_value());
  EXPECT_EQ(r.diagnosis->particle, 2);
  EXPECT_EQ(r.steps, 37);
  EXPECT_EQ(read_run_frame(f.paths.hdf5, -1).step, 37);
  const RunInfo info = read_run_info(f.paths.hdf5);
  EXPECT_EQ(info.status, "blew_up");
  EXPECT_EQ(info.status_message, "test blow-up of particle 2");
}

TEST(RunDriver, ObserverSeesMonotoneProgressToTheEnd) {
  struct Recorder : RunObserver {
    std::vector<RunProgress> seen;
    void on_progress(const RunProgress& p) override { seen.push_back(p); }
  } recorder;
  Fixture f;
  FreeFlightBackend backend(f.scene.scene);
  RunWriter writer(f.paths, f.metadata(), f.scene.output.fields, history_columns(f.scene));
  run_scene(backend, f.scene, writer, &recorder, {});
  ASSERT_FALSE(recorder.seen.empty());
  for (std::size_t i = 1; i < recorder.seen.size(); ++i) {
    EXPECT_GT(recorder.seen[i].step, recorder.seen[i - 1].step);
  }
  EXPECT_EQ(recorder.seen.back().step, 100);
  EXPECT_EQ(recorder.seen.back().total_steps, 100);
  EXPECT_EQ(recorder.seen.back().particle_count, 3u);
}

TEST(RunDriver, BedLoadedFromARunFrameMatchesThatFrame) {
  Fixture f;
  {
    FreeFlightBackend backend(f.scene.scene);
    RunWriter writer(f.paths, f.metadata(), f.scene.output.fields, history_columns(f.scene));
    run_scene(backend, f.scene, writer, nullptr, {});
  }
  const std::string text = std::string(R"(schema_version: 1
materials:
  other: {youngs_modulus: 1e7, poisson_ratio: 0.25, density: 1000, restitution: 0.5, friction: 0.4}
  m: {youngs_modulus: 1e7, poisson_ratio: 0.25, density: 1000, restitution: 0.5, friction: 0.4}
particles:
  - from_run: {file: )") + f.paths.hdf5.filename().string() +
                           R"(, frame: 2, translate: [0, 0, 0.5]}
time: {end: 0.01, step: 1.0e-4}
)";
  // Relative run-file paths are taken from the scene file's folder.
  const SceneFile bed = load_scene_text(text, f.folder.path() / "bed.yaml");
  const RunFrame frame = read_run_frame(f.paths.hdf5, 2);
  ASSERT_EQ(bed.scene.particles.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(bed.scene.particles.position[i].x, frame.particles.position[i].x);
    EXPECT_EQ(bed.scene.particles.position[i].z, frame.particles.position[i].z + 0.5);
    EXPECT_EQ(bed.scene.particles.radius[i], frame.particles.radius[i]);
    // Material 'm' was index 0 in the run and is index 1 here: matched by name.
    EXPECT_EQ(bed.scene.particles.material[i], 1);
    // Velocities are zeroed unless keep_velocities is set.
    EXPECT_EQ(bed.scene.particles.velocity[i].z, 0.0);
  }
}

TEST(MemoryEstimate, RunFileSizeScalesWithParticlesAndFrames) {
  const SceneFile scene = load_scene_text(free_flight_scene, "free_flight.yaml");
  const MemoryEstimate m = estimate_memory(scene);
  // id, material, radius, position + velocity, angular velocity, force.
  EXPECT_DOUBLE_EQ(m.frame_bytes, 3 * (8 + 4 + 8 + 24 * 4.0));
  EXPECT_EQ(m.frames, 7);
}

TEST(MemoryEstimate, EachBondAddsItsFrameRecord) {
  const SceneFile scene = load_scene_text(free_flight_scene, "free_flight.yaml");
  const double without = estimate_memory(scene).frame_bytes;
  // Per intact bond (run_writer.cpp write_bonds): pair 2 x 8, normal, shear force and bending
  // moment 3 x 24, normal force, twisting moment, two magnitudes and two stresses 6 x 8.
  EXPECT_DOUBLE_EQ(estimate_memory(scene, 10).frame_bytes - without, 10 * 136.0);
}

}  // namespace
}  // namespace touchdown::io::test

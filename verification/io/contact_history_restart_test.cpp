/// Contact history in run frames (docs/scene-format.md "Contact history in frames"): a frictional
/// settling bed (mu 0.44, e 0.35) and a bed under the elastic-plastic rolling law (mu_r 0.5)
/// restarted from a mid-run frame of their own run file (particles: - from_run) continue bitwise
/// as the uninterrupted runs on the CPU reference; the control without the history differs;
/// frames without the group still read; a history that does not belong to the particles is
/// refused naming the file, the frame and the field.
///
/// Why bitwise: the frame holds the positions, velocities and spins of step N as doubles, and the
/// contact_history group the Mindlin springs and rolling torques of every touching pair and
/// plane contact after step N, with each particle's force and torque of step N. The restarted
/// backend puts them back by pair identity after its set-up evaluation, so its first half kick
/// uses the same forces and its first pair loop the same springs as the uninterrupted run's step
/// N + 1; the neighbour rows are in ascending partner order whenever they were built, so every
/// force sum has the same order. Without the group the set-up starts every spring at zero and
/// takes the damping from full-step velocities: the control shows the test can fail.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "contact_history_scenes.hpp"
#include "run_to_file.hpp"
#include "test_folder.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/run_driver.hpp"
#include "touchdown/io/run_file.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::io::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  return io::test::fresh_test_folder("tmp_contact_history_" + name);
}

constexpr std::int64_t kStepsBefore = 3000;  // about 0.1 s: the bed has formed
constexpr std::int64_t kStepsAfter = 3000;

struct RestartOutcome {
  int differing_with_history = -1;
  int differing_without_history = -1;
};

/// The uninterrupted run, its run file to step N, the restart with and without the history.
RestartOutcome restart_bed(bool rolling, const std::string& name) {
  const fs::path folder = fresh_folder(name);
  const double dt = probe_step(folder);
  const SceneFile first = load_scene_text(
      history_first_scene(rolling, history_time_text(dt, kStepsBefore)), folder / "a.yaml");
  EXPECT_EQ(total_steps(first.scene), kStepsBefore);
  const auto whole = make_backend(BackendKind::cpu, first.scene, one_thread());
  whole->advance(kStepsBefore + kStepsAfter);

  const fs::path file = run_to_file(first, folder, "first");
  const RunFrame frame = read_run_frame(file, -1);
  EXPECT_EQ(frame.step, kStepsBefore);
  EXPECT_TRUE(frame.contact_history.has_value());
  if (!frame.contact_history) return {};
  // The frame must hold state for the test to mean anything: springs in pairs and on the floor,
  // and under the rolling law stored rolling torques.
  const ContactHistory& h = *frame.contact_history;
  std::size_t pair_springs = 0, wall_springs = 0, rolling_torques = 0;
  for (const ContactHistory::Pair& c : h.pairs) {
    pair_springs += !is_zero(c.tangential_displacement);
    rolling_torques += !is_zero(c.rolling_torque);
  }
  for (const ContactHistory::Wall& c : h.walls) {
    wall_springs += !is_zero(c.tangential_displacement);
    rolling_torques += !is_zero(c.rolling_torque);
  }
  fmt::print(
      "{}: frame at step {} holds {} pair and {} plane contacts ({} and {} with a spring, "
      "{} rolling torques)\n",
      name, frame.step, h.pairs.size(), h.walls.size(), pair_springs, wall_springs,
      rolling_torques);
  EXPECT_GT(pair_springs, 20u);
  EXPECT_GT(wall_springs, 5u);
  if (rolling) {
    EXPECT_GT(rolling_torques, 20u);
  } else {
    EXPECT_EQ(rolling_torques, 0u);
  }

  RestartOutcome out;
  const SceneFile second =
      load_scene_text(history_restart_scene(rolling, file, "", history_time_text(dt, kStepsAfter)),
                      folder / "b.yaml");
  EXPECT_TRUE(second.scene.contact_history.has_value());
  const auto restarted = make_backend(BackendKind::cpu, second.scene, one_thread());
  {
    // At the set-up the restarted backend holds the run's contact state and forces of step N,
    // bit for bit, and the next steps agree.
    const auto at_n = make_backend(BackendKind::cpu, first.scene, one_thread());
    at_n->advance(kStepsBefore);
    const ContactHistory ha = *at_n->read_contact_history();
    const ContactHistory hb = *restarted->read_contact_history();
    EXPECT_EQ(ha.pairs.size(), hb.pairs.size());
    EXPECT_EQ(ha.walls.size(), hb.walls.size());
    int states = 0;
    for (std::size_t k = 0; k < std::min(ha.pairs.size(), hb.pairs.size()); ++k) {
      states +=
          ha.pairs[k].particle_i != hb.pairs[k].particle_i ||
          ha.pairs[k].particle_j != hb.pairs[k].particle_j ||
          !same_bits(ha.pairs[k].tangential_displacement, hb.pairs[k].tangential_displacement) ||
          !same_bits(ha.pairs[k].rolling_torque, hb.pairs[k].rolling_torque);
    }
    for (std::size_t k = 0; k < std::min(ha.walls.size(), hb.walls.size()); ++k) {
      states +=
          ha.walls[k].particle != hb.walls[k].particle || ha.walls[k].plane != hb.walls[k].plane ||
          !same_bits(ha.walls[k].tangential_displacement, hb.walls[k].tangential_displacement) ||
          !same_bits(ha.walls[k].rolling_torque, hb.walls[k].rolling_torque);
    }
    for (std::size_t k = 0; k < ha.force.size() && k < hb.force.size(); ++k) {
      states += !same_bits(ha.force[k], hb.force[k]) || !same_bits(ha.torque[k], hb.torque[k]);
    }
    EXPECT_EQ(states, 0) << "contact states or forces differing at the restart";
    at_n->advance(1);
    restarted->advance(1);
    EXPECT_EQ(differing(*at_n, *restarted), 0) << "after the first step";
    restarted->advance(kStepsAfter - 1);
  }
  out.differing_with_history = differing(*whole, *restarted);

  const SceneFile control =
      load_scene_text(history_restart_scene(rolling, file, ", contact_history: false",
                                            history_time_text(dt, kStepsAfter)),
                      folder / "c.yaml");
  EXPECT_FALSE(control.scene.contact_history.has_value());
  const auto without = make_backend(BackendKind::cpu, control.scene, one_thread());
  without->advance(kStepsAfter);
  out.differing_without_history = differing(*whole, *without);
  fmt::print(
      "{}: after {} more steps, {} of {} particles differ in any bit with the history, {} "
      "without\n",
      name, kStepsAfter, out.differing_with_history, frame.particles.size(),
      out.differing_without_history);
  return out;
}

TEST(ContactHistoryRestart, FrictionalSettlingBedContinuesBitwise) {
  const RestartOutcome r = restart_bed(false, "frictional");
  EXPECT_EQ(r.differing_with_history, 0);
  EXPECT_GT(r.differing_without_history, 0) << "the control must differ, or the test cannot fail";
}

TEST(ContactHistoryRestart, RollingLawBedContinuesBitwise) {
  const RestartOutcome r = restart_bed(true, "rolling");
  EXPECT_EQ(r.differing_with_history, 0);
  EXPECT_GT(r.differing_without_history, 0) << "the control must differ, or the test cannot fail";
}

TEST(ContactHistoryRestart, AFrameWithoutTheGroupStillReadsAndStartsWithoutHistory) {
  const fs::path folder = fresh_folder("old");
  RunMetadata metadata;
  metadata.material_names = {"grain", "wall"};
  metadata.plane_names = {"floor", "west", "east", "south", "north"};
  metadata.time_step = 1e-5;
  const fs::path file = run_paths(folder, "old").hdf5;
  {
    RunWriter w(run_paths(folder, "old"), metadata, FrameFields{}, {{"time", "s"}});
    ParticleSnapshot s;
    s.particles.add({0.0, 0.0, 0.0025}, 0.0025, 0, {}, {});
    s.particles.add({0.0, 0.0, 0.0075}, 0.0025, 0, {}, {});
    s.force.assign(2, Vec3{});
    s.torque.assign(2, Vec3{});
    w.write_frame(0.0, 0, s);  // as every frame was written before the group existed
  }
  const RunFrame frame = read_run_frame(file, -1);
  EXPECT_FALSE(frame.contact_history.has_value());
  const std::string time = "{step: 1.0e-5, end: 1.0e-4}";
  const SceneFile plain =
      load_scene_text(history_restart_scene(false, file, "", time), folder / "a.yaml");
  EXPECT_FALSE(plain.scene.contact_history.has_value());
  EXPECT_EQ(plain.scene.particles.size(), 2u);
  try {
    load_scene_text(history_restart_scene(false, file, ", contact_history: true", time),
                    folder / "b.yaml");
    ADD_FAILURE() << "contact_history: true on a frame without the group was accepted";
  } catch (const InvalidSceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no contact_history group"), std::string::npos) << m;
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
  }
}

TEST(ContactHistoryRestart, AHistoryThatDoesNotBelongToTheParticlesIsRefused) {
  const fs::path folder = fresh_folder("refused");
  RunMetadata metadata;
  metadata.material_names = {"grain", "wall"};
  metadata.plane_names = {"floor", "west", "east", "south", "north"};
  metadata.time_step = 1e-5;
  // Two spheres resting on each other on the floor, and a third apart.
  ParticleSnapshot s;
  s.particles.add({0.0, 0.0, 0.00249}, 0.0025, 0, {}, {});
  s.particles.add({0.0, 0.0, 0.00748}, 0.0025, 0, {}, {});
  s.particles.add({0.008, 0.0, 0.00249}, 0.0025, 0, {}, {});
  s.force.assign(3, Vec3{});
  s.torque.assign(3, Vec3{});
  const auto write = [&](const std::string& stem, const ContactHistory& h) {
    RunWriter w(run_paths(folder, stem), metadata, FrameFields{}, {{"time", "s"}});
    w.write_frame(0.0, 0, s, {}, {}, ClumpSet{}, h);
    return run_paths(folder, stem).hdf5;
  };
  ContactHistory good;
  good.pairs.push_back({0, 1, {1e-7, 0, 0}, {}});
  good.walls.push_back({0, 0, {0, 1e-7, 0}, {}});
  good.force.assign(3, Vec3{});
  good.torque.assign(3, Vec3{});
  const std::string time = "{step: 1.0e-5, end: 1.0e-4}";
  {
    const fs::path file = write("good", good);
    const SceneFile loaded =
        load_scene_text(history_restart_scene(false, file, "", time), folder / "g.yaml");
    ASSERT_TRUE(loaded.scene.contact_history.has_value());
    EXPECT_EQ(loaded.scene.contact_history->pairs.size(), 1u);
    EXPECT_EQ(loaded.scene.contact_history->walls.size(), 1u);
    EXPECT_NO_THROW(make_backend(BackendKind::cpu, loaded.scene, one_thread()));
  }
  {
    // A pair of spheres that do not touch in the frame: refused by the reader.
    ContactHistory bad = good;
    bad.pairs[0] = {0, 2, {1e-7, 0, 0}, {}};
    const fs::path file = write("apart", bad);
    try {
      read_run_frame(file, -1);
      ADD_FAILURE() << "a pair that does not touch was accepted";
    } catch (const OutputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(file.string()), std::string::npos) << m;
      EXPECT_NE(m.find("frame 0"), std::string::npos) << m;
      EXPECT_NE(m.find("contact_history/pairs[0] = (0, 2)"), std::string::npos) << m;
    }
  }
  {
    // Forces of another count than the frame's particles: the writer refuses them.
    ContactHistory bad = good;
    bad.force.pop_back();
    EXPECT_THROW(write("short", bad), OutputError);
  }
  {
    // The history restored onto particles moved off the floor: the backend refuses the plane
    // contact, naming contact_history.walls[0] and the file and frame.
    const fs::path file = write("moved", good);
    const SceneFile moved =
        load_scene_text(fmt::format(R"({}particles:
  - from_run: {{file: {}, keep_velocities: true, translate: [0, 0, 0.001]}}
time: {}
)",
                                    history_materials(false), file.string(), time),
                        folder / "m.yaml");
    try {
      make_backend(BackendKind::cpu, moved.scene, one_thread());
      ADD_FAILURE() << "a plane contact that does not touch was accepted";
    } catch (const InvalidSceneError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("contact_history.walls[0]"), std::string::npos) << m;
      EXPECT_NE(m.find(file.string() + ", frame 0"), std::string::npos) << m;
    }
  }
  {
    // A rolling torque where this scene has no elastic-plastic pair: refused by the backend.
    ContactHistory bad = good;
    bad.pairs[0].rolling_torque = {0, 1e-9, 0};
    const fs::path file = write("rolling", bad);
    const SceneFile loaded =
        load_scene_text(history_restart_scene(false, file, "", time), folder / "r.yaml");
    try {
      make_backend(BackendKind::cpu, loaded.scene, one_thread());
      ADD_FAILURE() << "a rolling torque without the rolling law was accepted";
    } catch (const InvalidSceneError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("contact_history.pairs[0]"), std::string::npos) << m;
      EXPECT_NE(m.find("rolling_torque"), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace touchdown::io::test

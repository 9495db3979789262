/// Contact history in run frames on the CUDA backend (docs/verification/cuda.md, "Contact history
/// restarts"; docs/scene-format.md, "Contact history in frames"), Ginkgo style. The scenes are
/// those of verification/io/contact_history_restart_test.cpp: 80 spheres settling in a box,
/// frictional (mu 0.44, e 0.35) and under the elastic-plastic rolling law (mu_r 0.5), written to a
/// run file through the run loop and restarted with `particles: - from_run` at step 3000.
///
/// 1. OwnFrameContinuesTheUninterruptedRun: the backend under test writes the frame, restarts from
///    it and runs 3000 more steps: the restored springs, rolling torques and forces are bit for
///    bit the frame's, and the run continues bitwise as the run that wrote the frame (the frame
///    keeps the state in doubles; the mixed mode's floats widen exactly and round back exactly),
///    in double also as one advance of N + M steps; without the history (`contact_history:
///    false`) it differs, so the test can fail. In the double emulation the frame's group is
///    bitwise the CPU reference's.
/// 2. FramesCrossBetweenBackends: the reference's frame restarted on the backend under test, and
///    the backend's frame restarted on the reference, against the run that wrote the frame: after
///    one step and after 400 steps within the cross-backend bounds (Bounds below); the restart
///    without the history is far outside them.
/// 3. AHistoryThatDoesNotBelongIsRefused: the reference's refusals, with the file, frame and field.
///
/// Built twice like the other cross-checks: host emulation (label cpu, CI) and device (label gpu,
/// skipped without a usable GPU).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "../io/contact_history_scenes.hpp"
#include "../io/run_to_file.hpp"
#include "../io/test_folder.hpp"
#include "backend_compare.hpp"
#include "backend_targets.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/run_file.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::backend_tests {
namespace {

namespace fs = std::filesystem;
using io::load_scene_text;
using io::read_run_frame;
using io::RunFrame;
using io::SceneFile;
using io::test::differing;
using io::test::history_first_scene;
using io::test::history_materials;
using io::test::history_restart_scene;
using io::test::history_time_text;
using io::test::is_zero;
using io::test::one_thread;
using io::test::probe_step;
using io::test::same_bits;

fs::path fresh_folder(const std::string& name) {
  return io::test::fresh_test_folder("tmp_backend_contact_history_" + name);
}

std::string precision_name(const Target& t) {
  return t.precision == Precision::mixed ? "mixed" : "double";
}

/// Entries (pairs, plane contacts, forces and torques) in which two histories differ in any bit.
int differing_states(const ContactHistory& a, const ContactHistory& b) {
  int out = static_cast<int>(
      std::max(a.pairs.size(), b.pairs.size()) - std::min(a.pairs.size(), b.pairs.size()) +
      std::max(a.walls.size(), b.walls.size()) - std::min(a.walls.size(), b.walls.size()));
  for (std::size_t k = 0; k < std::min(a.pairs.size(), b.pairs.size()); ++k) {
    out += a.pairs[k].particle_i != b.pairs[k].particle_i ||
           a.pairs[k].particle_j != b.pairs[k].particle_j ||
           !same_bits(a.pairs[k].tangential_displacement, b.pairs[k].tangential_displacement) ||
           !same_bits(a.pairs[k].rolling_torque, b.pairs[k].rolling_torque);
  }
  for (std::size_t k = 0; k < std::min(a.walls.size(), b.walls.size()); ++k) {
    out += a.walls[k].particle != b.walls[k].particle || a.walls[k].plane != b.walls[k].plane ||
           !same_bits(a.walls[k].tangential_displacement, b.walls[k].tangential_displacement) ||
           !same_bits(a.walls[k].rolling_torque, b.walls[k].rolling_torque);
  }
  out += a.force.size() != b.force.size() || a.force_first != b.force_first;
  for (std::size_t k = 0; k < std::min(a.force.size(), b.force.size()); ++k) {
    out += !same_bits(a.force[k], b.force[k]) || !same_bits(a.torque[k], b.torque[k]);
  }
  return out;
}

constexpr std::int64_t kStepsBefore = 3000;  // about 0.1 s: the bed has formed
constexpr std::int64_t kStepsAfter = 3000;
constexpr std::int64_t kCrossSteps = 400;

struct Case {
  std::string name;
  bool rolling = false;
};

std::vector<Case> cases() { return {{"frictional_bed", false}, {"rolling_law_bed", true}}; }

class BackendContactHistory : public ::testing::TestWithParam<TargetCase<Case>> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam().target);
    if (!reason.empty()) GTEST_SKIP() << reason;
  }
  const Target& target() const { return GetParam().target; }
  bool rolling() const { return GetParam().scene.rolling; }
  std::string label() const { return target().name + "_" + GetParam().scene.name; }
};

TEST_P(BackendContactHistory, OwnFrameContinuesTheUninterruptedRun) {
  const fs::path folder = fresh_folder("own_" + label());
  const double dt = probe_step(folder);
  const SceneFile first = load_scene_text(
      history_first_scene(rolling(), history_time_text(dt, kStepsBefore)), folder / "a.yaml");
  const auto whole = make_target(target(), first.scene);
  whole->advance(kStepsBefore + kStepsAfter);

  const auto writer = make_target(target(), first.scene);
  const fs::path file =
      io::test::run_to_file(*writer, first, folder, "first", precision_name(target()));
  const RunFrame frame = read_run_frame(file, -1);
  ASSERT_EQ(frame.step, kStepsBefore);
  ASSERT_TRUE(frame.contact_history.has_value()) << "the backend's frame has no contact_history";
  const touchdown::ContactHistory& h = *frame.contact_history;
  std::size_t pair_springs = 0, wall_springs = 0, rolling_torques = 0;
  for (const auto& c : h.pairs) {
    pair_springs += !is_zero(c.tangential_displacement);
    rolling_torques += !is_zero(c.rolling_torque);
  }
  for (const auto& c : h.walls) {
    wall_springs += !is_zero(c.tangential_displacement);
    rolling_torques += !is_zero(c.rolling_torque);
  }
  fmt::print(
      "{}: frame at step {} holds {} pair and {} plane contacts ({} and {} with a spring, {} "
      "rolling torques)\n",
      label(), frame.step, h.pairs.size(), h.walls.size(), pair_springs, wall_springs,
      rolling_torques);
  // The frame must hold state for the test to mean anything.
  EXPECT_GT(pair_springs, 20u);
  EXPECT_GT(wall_springs, 5u);
  if (rolling()) {
    EXPECT_GT(rolling_torques, 20u);
  } else {
    EXPECT_EQ(rolling_torques, 0u);
  }
  if (target().precision == Precision::double_precision && !target().on_device) {
    // The double emulation reproduces the reference bitwise: the same group, entry for entry.
    const auto reference = make_backend(BackendKind::cpu, first.scene, one_thread());
    reference->advance(kStepsBefore);
    EXPECT_EQ(differing_states(*reference->read_contact_history(), h), 0)
        << "the emulation's contact_history group differs from the reference's";
  }

  const SceneFile second = load_scene_text(
      history_restart_scene(rolling(), file, "", history_time_text(dt, kStepsAfter)),
      folder / "b.yaml");
  ASSERT_TRUE(second.scene.contact_history.has_value());
  const auto restarted = make_target(target(), second.scene);
  // At the set-up the restarted backend holds the frame's springs and forces, bit for bit.
  EXPECT_EQ(differing_states(*restarted->read_contact_history(), h), 0)
      << "contact states or forces differing from the frame's at the restart";
  restarted->advance(kStepsAfter);
  // The writer, at step N after its run, goes on as the uninterrupted run.
  writer->advance(kStepsAfter);
  const int with_history = differing(*writer, *restarted);
  // In double the advances' boundaries do not matter: the run of N + M steps in one advance is
  // the same. The mixed mode rounds v(n) to float at the end of an advance only (a fused step
  // keeps it in double), so there a run continues bitwise as the run that stopped at step N.
  const int against_one_advance = differing(*whole, *restarted);
  const int boundary_effect = differing(*whole, *writer);

  const SceneFile control =
      load_scene_text(history_restart_scene(rolling(), file, ", contact_history: false",
                                            history_time_text(dt, kStepsAfter)),
                      folder / "c.yaml");
  ASSERT_FALSE(control.scene.contact_history.has_value());
  const auto without = make_target(target(), control.scene);
  without->advance(kStepsAfter);
  const int without_history = differing(*writer, *without);
  fmt::print(
      "{}: after {} more steps, {} of {} particles differ in any bit with the history, {} "
      "without; against one advance of N + M steps {} (the writer itself {})\n",
      label(), kStepsAfter, with_history, frame.particles.size(), without_history,
      against_one_advance, boundary_effect);
  EXPECT_EQ(with_history, 0);
  EXPECT_GT(without_history, 0) << "the control must differ, or the test cannot fail";
  if (target().precision == Precision::double_precision) {
    EXPECT_EQ(against_one_advance, 0);
  }
}

/// The cross-backend bounds (backend_rolling_test.cpp's Tolerance). Double precision runs the
/// reference's IEEE operations in its order: the particles' state bitwise in the emulation, the
/// issue's 1e-12 on the device; the plane forces are sums over the particles in another order
/// (the sorted blocks), a few ulps: 1e-11. The mixed mode's float contact law after one step
/// within 1e-6 (the bound of backend_equivalence_test, measured there 1.7e-7 .. 3.1e-7). After
/// hundreds of steps its trajectories part from the reference's (the float law's rounding grows
/// at the Coulomb and rolling caps and at the impacts of this settling bed), so only the plane
/// forces are compared: measured 1.0e-5 .. 6.9e-5 over 400 steps in the emulation (more than
/// the lattice bed's 5.0e-7 over 800 steps of backend_rolling_test, which has no impacts); the
/// bound 5e-4 leaves a factor of about 7 for the device's FMA rounding. The control without the
/// history differs by far more at both checks, so the bounds can fail.
struct Bounds {
  double state_one_step = 1e-12;
  double state_many_steps = 1e-12;
  double plane_one_step = 1e-11;
  double plane_many_steps = 1e-11;
  bool bitwise = false;
  bool per_particle_after_many = true;
};

Bounds bounds_for(const Target& t) {
  Bounds b;
  if (t.precision == Precision::double_precision) {
    b.bitwise = !t.on_device;
    return b;
  }
  b.state_one_step = 1e-6;
  b.plane_one_step = 1e-6;
  b.plane_many_steps = 5e-4;
  b.per_particle_after_many = false;
  return b;
}

std::vector<Vec3> with_total(std::vector<Vec3> forces) {
  Vec3 total{};
  for (const Vec3& f : forces) total = total + f;
  forces.push_back(total);
  return forces;
}

void compare(const char* what, const Backend& tested, const Backend& reference, const Scene& start,
             bool after_many, const Bounds& b) {
  fmt::print(" {} ({}):\n", what, after_many ? "after 400 steps" : "after one step");
  if (!after_many || b.per_particle_after_many) {
    expect_particles_close_to_reference(tested.read_particles(), reference.read_particles(), start,
                                        after_many ? b.state_many_steps : b.state_one_step,
                                        b.bitwise);
  }
  // Sums in another order: never bitwise.
  expect_close_to_reference("plane forces", with_total(tested.plane_forces()),
                            with_total(reference.plane_forces()),
                            after_many ? b.plane_many_steps : b.plane_one_step, false);
}

TEST_P(BackendContactHistory, FramesCrossBetweenBackends) {
  const fs::path folder = fresh_folder("cross_" + label());
  const double dt = probe_step(folder);
  const SceneFile first = load_scene_text(
      history_first_scene(rolling(), history_time_text(dt, kStepsBefore)), folder / "a.yaml");
  // Each writer stays at step N after its run and goes on as the uninterrupted run.
  const auto reference = make_backend(BackendKind::cpu, first.scene, one_thread());
  const fs::path reference_file = io::test::run_to_file(*reference, first, folder, "reference");
  const auto tested = make_target(target(), first.scene);
  const fs::path tested_file =
      io::test::run_to_file(*tested, first, folder, "tested", precision_name(target()));

  const std::string time = history_time_text(dt, kCrossSteps);
  const SceneFile from_reference = load_scene_text(
      history_restart_scene(rolling(), reference_file, "", time), folder / "r.yaml");
  const SceneFile from_tested =
      load_scene_text(history_restart_scene(rolling(), tested_file, "", time), folder / "t.yaml");
  const SceneFile control = load_scene_text(
      history_restart_scene(rolling(), reference_file, ", contact_history: false", time),
      folder / "c.yaml");
  ASSERT_TRUE(from_reference.scene.contact_history.has_value());
  ASSERT_TRUE(from_tested.scene.contact_history.has_value());
  const auto on_target = make_target(target(), from_reference.scene);
  const auto on_reference = make_backend(BackendKind::cpu, from_tested.scene, one_thread());
  const auto on_target_without = make_target(target(), control.scene);
  const Bounds b = bounds_for(target());
  for (const std::int64_t steps : {std::int64_t{1}, kCrossSteps - 1}) {
    const bool many = steps > 1;
    for (Backend* backend : {reference.get(), on_target.get(), tested.get(), on_reference.get(),
                             on_target_without.get()}) {
      backend->advance(steps);
    }
    fmt::print("{}:\n", label());
    compare("the reference's frame on the backend vs the reference", *on_target, *reference,
            from_reference.scene, many, b);
    compare("the backend's frame on the reference vs the backend", *on_reference, *tested,
            from_tested.scene, many, b);
    const double control_difference = relative_difference(
        with_total(on_target_without->plane_forces()), with_total(reference->plane_forces()));
    fmt::print("  control without the history: plane forces relative {:.3e}\n", control_difference);
    EXPECT_GT(control_difference, 10.0 * (many ? b.plane_many_steps : b.plane_one_step))
        << "the control must be far outside the bound, or the bound cannot fail";
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, BackendContactHistory, ::testing::ValuesIn(target_cases(cases())),
                         TargetCaseName());

class BackendContactHistoryRefusal : public ::testing::TestWithParam<Target> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam());
    if (!reason.empty()) GTEST_SKIP() << reason;
  }
};

/// The reference's refusals (verification/io/contact_history_restart_test.cpp) on the backend:
/// each names contact_history.pairs[k] / walls[k], the field and the file and frame.
TEST_P(BackendContactHistoryRefusal, AHistoryThatDoesNotBelongIsRefused) {
  const fs::path folder = fresh_folder("refused_" + GetParam().name);
  io::RunMetadata metadata;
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
  const auto write = [&](const std::string& stem, const touchdown::ContactHistory& h) {
    io::RunWriter w(io::run_paths(folder, stem), metadata, io::FrameFields{}, {{"time", "s"}});
    w.write_frame(0.0, 0, s, {}, {}, ClumpSet{}, h);
    return io::run_paths(folder, stem).hdf5;
  };
  touchdown::ContactHistory good;
  good.pairs.push_back({0, 1, {1e-7, 0, 0}, {}});
  good.walls.push_back({0, 0, {0, 1e-7, 0}, {}});
  good.force.assign(3, Vec3{});
  good.torque.assign(3, Vec3{});
  const std::string time = "{step: 1.0e-5, end: 1.0e-4}";
  const fs::path file = write("good", good);
  const std::string source = file.string() + ", frame 0";
  const SceneFile loaded =
      load_scene_text(history_restart_scene(false, file, "", time), folder / "g.yaml");
  ASSERT_TRUE(loaded.scene.contact_history.has_value());
  {
    const auto accepted = make_target(GetParam(), loaded.scene);
    const touchdown::ContactHistory back = *accepted->read_contact_history();
    ASSERT_EQ(back.pairs.size(), 1u);
    ASSERT_EQ(back.walls.size(), 1u);
    EXPECT_TRUE(same_bits(back.pairs[0].tangential_displacement, Vec3{1e-7, 0, 0}) ||
                GetParam().precision == Precision::mixed);
  }
  const auto refused = [&](const Scene& scene, const std::vector<std::string>& wanted,
                           const char* what) {
    try {
      make_target(GetParam(), scene);
      ADD_FAILURE() << what << " was accepted";
    } catch (const InvalidSceneError& e) {
      const std::string m = e.what();
      for (const std::string& w : wanted) EXPECT_NE(m.find(w), std::string::npos) << m;
    }
  };
  {
    // Lifted off the floor by 0.3 mm (translate; within the skin, 0.2 of the radius): the plane
    // contact's spring does not touch its plane.
    const SceneFile moved =
        load_scene_text(fmt::format(R"({}particles:
  - from_run: {{file: {}, keep_velocities: true, translate: [0, 0, 0.0003]}}
time: {}
)",
                                    history_materials(false), file.string(), time),
                        folder / "m.yaml");
    refused(moved.scene, {"contact_history.walls[0]", source, "does not touch planes[0]"},
            "a plane contact that does not touch");
  }
  {
    // A rolling torque where this scene has no elastic-plastic pair.
    touchdown::ContactHistory bad = good;
    bad.pairs[0].rolling_torque = {0, 1e-9, 0};
    const SceneFile r = load_scene_text(
        history_restart_scene(false, write("rolling", bad), "", time), folder / "r.yaml");
    refused(r.scene, {"contact_history.pairs[0]", "rolling_torque", "elastic_plastic"},
            "a rolling torque without the rolling law");
  }
  {
    // The reader refuses pairs that do not touch in the frame; the backend's own checks see a
    // scene whose particles are not the frame's: a pair farther apart than the skin ...
    Scene scene = loaded.scene;
    scene.contact_history->pairs[0] = {0, 2, {1e-7, 0, 0}, {}};
    refused(scene, {"contact_history.pairs[0]", source, "(0, 2)", "not neighbours"},
            "a pair that is not in the neighbour list");
    // ... and a pair within the skin (gap 0.04 of the radius, the skin is 0.2) that does not
    // touch.
    scene.particles.position[2] = {0.0052, 0.0, 0.00249};
    refused(scene, {"contact_history.pairs[0]", source, "(0, 2)", "do not touch"},
            "a pair of neighbours that do not touch");
    scene = loaded.scene;
    scene.contact_history->walls[0].plane = 7;
    refused(scene, {"contact_history.walls[0]", source, "planes[7] does not exist"},
            "a plane that does not exist");
    scene = loaded.scene;
    scene.contact_history->walls[0].plane = 2;  // east, 15 mm away
    refused(scene, {"contact_history.walls[0]", source, "not near planes[2] (\"east\")"},
            "a plane contact with a plane far away");
    scene = loaded.scene;
    scene.contact_history->force.push_back({});
    refused(scene, {"contact_history (from " + source + "): forces of particles 0 .. 3"},
            "forces of more particles than the scene's");
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, BackendContactHistoryRefusal,
                         ::testing::ValuesIn(targets_of_this_build()),
                         [](const auto& parameter) { return parameter.param.name; });

}  // namespace
}  // namespace touchdown::backend_tests

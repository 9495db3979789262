/// Rigid clumps in run files (docs/scene-format.md "Clumps in frames"): a clump run restarted
/// from its own run file (particles: - from_run) continues bitwise as the uninterrupted run;
/// a clump bed comes back as clumps; files without clumps still read; clump data that disagree
/// with the frame or the scene are refused naming the file and the field.
///
/// Why bitwise: the frame holds the members' positions, velocities and spins and, per clump, the
/// integrator's own state (centre of mass, principal frame, centre velocity, angular momentum) as
/// the doubles it had at step N; the restarted backend takes that state (Clump::body_state) and
/// places the members with the same function, so its forces at step N are the same doubles. The
/// contacts here keep no state a frame lacks: restitution 1 (no damping, whose velocity at the
/// set-up is the full step's rather than the half step's), friction 0 (no tangential spring) and
/// no rolling resistance; the neighbour rows are in ascending partner order whenever they were
/// built, so the force sums have the same order. The control (no body states: the pose rounded
/// through the template frame) shows the test can fail.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "run_to_file.hpp"
#include "test_folder.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/clump_pose.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/run_driver.hpp"
#include "touchdown/io/run_file.hpp"
#include "touchdown/io/scene_file.hpp"
#include "touchdown/regolith/bed_file.hpp"

namespace touchdown::io::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  return io::test::fresh_test_folder("tmp_clump_restart_" + name);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(Vec3 a, Vec3 b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
bool same_bits(const mbd::Quaternion& a, const mbd::Quaternion& b) {
  return same_bits(a.w, b.w) && same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

const char* kMaterials = R"(schema_version: 1
materials:
  grain: {youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2500, restitution: 1.0, friction: 0.0}
  floor: {youngs_modulus: 1.0e8, poisson_ratio: 0.3, density: 7800, restitution: 1.0, friction: 0.0}
planes:
  - {name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: floor}
  - {name: west, point: [-0.03, 0, 0], normal: [1, 0, 0], material: floor}
  - {name: east, point: [0.03, 0, 0], normal: [-1, 0, 0], material: floor}
gravity: [0, 0, -9.81]
)";

/// Templates: an asymmetric trimer (three radii, not in line: a full inertia tensor whose
/// principal frame is not the template's) and a dimer.
const char* kTemplates = R"(  templates:
    trimer:
      members:
        - {offset: [-0.6, 0, 0], radius: 1.0}
        - {offset: [0.5, 0.1, 0], radius: 0.8}
        - {offset: [0.1, 0.7, 0.2], radius: 0.6}
    dimer:
      members:
        - {offset: [-0.5, 0, 0], radius: 1.0}
        - {offset: [0.5, 0, 0], radius: 1.0}
)";

/// Six tumbling clumps and a free sphere in a slot between two walls above a floor: they hit the
/// floor, the walls and each other within the first run.
std::string first_scene(double step, double end) {
  return fmt::format(R"({}particles:
  - list:
      - {{position: [0.0, 0.0, 0.004], radius: 0.003, material: grain, velocity: [0.3, 0, 0]}}
clumps:
{}  bodies:
    - {{template: trimer, material: grain, scale: 0.004, position: [-0.015, 0, 0.012], orientation: [0.9, 0.2, 0.3, 0.1], velocity: [0.4, 0, -0.2], angular_velocity: [20, -35, 50]}}
    - {{template: trimer, material: grain, scale: 0.0035, position: [0.012, 0.001, 0.010], orientation: [0.3, 0.8, -0.2, 0.4], velocity: [-0.5, 0, 0], angular_velocity: [-40, 10, 25]}}
    - {{template: dimer, material: grain, scale: 0.003, position: [0.0, 0.0, 0.020], orientation: [0.7, 0.1, 0.7, 0.0], velocity: [0.1, 0, -0.6], angular_velocity: [0, 60, -15]}}
    - {{template: dimer, material: grain, scale: 0.003, position: [-0.02, 0.0, 0.026], orientation: [1, 0, 0, 0], velocity: [0.6, 0, 0], angular_velocity: [5, 0, 80]}}
    - {{template: trimer, material: grain, scale: 0.003, position: [0.02, 0.0, 0.028], orientation: [0.5, 0.5, 0.5, 0.5], velocity: [-0.3, 0, -0.3], angular_velocity: [30, 30, -30]}}
    - {{template: dimer, material: grain, scale: 0.0025, position: [0.005, 0.0, 0.034], orientation: [0.2, 0.0, 0.0, 1.0], velocity: [0, 0, -0.8], angular_velocity: [-70, 20, 0]}}
time: {{step: {:.17g}, end: {:.17g}}}
output: {{frame_interval: {:.17g}, history_interval: {:.17g}, fields: [velocity, angular_velocity]}}
)",
                     kMaterials, kTemplates, step, end, end / 2.0, end / 4.0);
}

std::string restart_scene(const fs::path& file, const std::string& from_run_extra,
                          const std::string& clumps_section, double step, double end) {
  return fmt::format(R"({}particles:
  - from_run: {{file: {}, keep_velocities: true{}}}
{}time: {{step: {:.17g}, end: {:.17g}}}
output: {{frame_interval: {:.17g}, fields: [velocity, angular_velocity]}}
)",
                     kMaterials, file.string(), from_run_extra, clumps_section, step, end, end);
}

BackendOptions one_thread() {
  BackendOptions options;
  options.threads = 1;
  return options;
}

/// The time step of the first scene (0.2 of its Rayleigh step), written with 17 digits for both.
double probe_step(const fs::path& folder) {
  std::string text = first_scene(1.0, 1.0);
  text.replace(text.find("step: 1, end: 1"), 15, "step_fraction_of_rayleigh: 0.2, end: 0.01");
  const double step = load_scene_text(text, folder / "probe.yaml").scene.time.step;
  fmt::print("time step {:.4g} s\n", step);
  return step;
}

struct Compared {
  int particles = 0;  ///< whose position, velocity or spin differ in any bit
  int clumps = 0;     ///< whose body state differs in any bit
};

Compared compare(const Backend& a, const Backend& b) {
  Compared out;
  const ParticleSnapshot pa = a.read_particles(), pb = b.read_particles();
  EXPECT_EQ(pa.particles.size(), pb.particles.size());
  for (std::size_t i = 0; i < pa.particles.size() && i < pb.particles.size(); ++i) {
    out.particles += !same_bits(pa.particles.position[i], pb.particles.position[i]) ||
                     !same_bits(pa.particles.velocity[i], pb.particles.velocity[i]) ||
                     !same_bits(pa.particles.angular_velocity[i], pb.particles.angular_velocity[i]);
  }
  const std::vector<ClumpBodyState> ca = a.read_clump_body_states(),
                                    cb = b.read_clump_body_states();
  EXPECT_EQ(ca.size(), cb.size());
  for (std::size_t c = 0; c < ca.size() && c < cb.size(); ++c) {
    out.clumps += !same_bits(ca[c].centre_of_mass, cb[c].centre_of_mass) ||
                  !same_bits(ca[c].body_orientation, cb[c].body_orientation) ||
                  !same_bits(ca[c].centre_velocity, cb[c].centre_velocity) ||
                  !same_bits(ca[c].angular_momentum, cb[c].angular_momentum);
  }
  return out;
}

constexpr std::int64_t kStepsBefore = 8000;
constexpr std::int64_t kStepsAfter = 8000;

TEST(ClumpRestart, RestartedClumpRunContinuesBitwise) {
  const fs::path folder = fresh_folder("bitwise");
  const double dt = probe_step(folder);
  const SceneFile first =
      load_scene_text(first_scene(dt, static_cast<double>(kStepsBefore) * dt), folder / "a.yaml");
  ASSERT_EQ(total_steps(first.scene), kStepsBefore);
  const auto whole = make_backend(BackendKind::cpu, first.scene, one_thread());
  // The run must have collisions, between clumps and with the walls, before and after the
  // restart, for the test to mean anything: contacts counted every 10 steps.
  std::int64_t contacts[2][2] = {{0, 0}, {0, 0}};
  for (std::int64_t k = 0; k < (kStepsBefore + kStepsAfter) / 10; ++k) {
    whole->advance(10);
    const ContactStatistics s = whole->contact_statistics();
    const int part = whole->step_count() <= kStepsBefore ? 0 : 1;
    contacts[part][0] += s.particle_contacts;
    contacts[part][1] += s.wall_contacts;
  }
  fmt::print(
      "contacts seen every 10 steps: before the restart {} particle, {} wall; after {} "
      "particle, {} wall\n",
      contacts[0][0], contacts[0][1], contacts[1][0], contacts[1][1]);
  for (const auto& part : contacts) {
    EXPECT_GT(part[0], 0);
    EXPECT_GT(part[1], 0);
  }

  const fs::path file = run_to_file(first, folder, "first");
  const RunFrame last = read_run_frame(file, -1);
  ASSERT_EQ(last.step, kStepsBefore);
  ASSERT_TRUE(last.has_clumps);
  ASSERT_EQ(last.clumps.bodies.size(), 6u);
  ASSERT_EQ(last.clumps.templates.size(), 2u);
  ASSERT_TRUE(last.clumps.bodies[0].body_state.has_value());
  ASSERT_EQ(last.member_clump.size(), 1u + 3u + 3u + 2u + 2u + 3u + 2u);
  EXPECT_EQ(last.member_clump[0], -1);  // the free sphere
  EXPECT_EQ(last.member_clump[1], 0);
  EXPECT_EQ(last.member_clump.back(), 5);

  {
    // The sidecar gives every frame's particles point data `clump` (ParaView colours members by
    // their clump): three frames (0, N/2, N).
    std::ifstream xdmf(run_paths(folder, "first").xdmf);
    const std::string text((std::istreambuf_iterator<char>(xdmf)),
                           std::istreambuf_iterator<char>());
    std::size_t count = 0;
    for (std::size_t at = text.find("/clumps/member_clump"); at != std::string::npos;
         at = text.find("/clumps/member_clump", at + 1)) {
      ++count;
    }
    EXPECT_EQ(count, 3u);
    EXPECT_NE(text.find("<Attribute Name=\"clump\""), std::string::npos);
  }

  const SceneFile second = load_scene_text(
      restart_scene(file, "", "", dt, static_cast<double>(kStepsAfter) * dt), folder / "b.yaml");
  ASSERT_EQ(second.scene.clumps.bodies.size(), 6u);
  ASSERT_TRUE(second.scene.clumps.bodies[3].body_state.has_value());
  const auto restarted = make_backend(BackendKind::cpu, second.scene, one_thread());
  {
    // At the set-up the restarted backend holds the run's state at step N, bit for bit.
    const auto at_n = make_backend(BackendKind::cpu, first.scene, one_thread());
    at_n->advance(kStepsBefore);
    const Compared c = compare(*at_n, *restarted);
    EXPECT_EQ(c.particles, 0) << "particles differing at the restart";
    EXPECT_EQ(c.clumps, 0) << "clumps differing at the restart";
  }
  restarted->advance(kStepsAfter);
  const Compared c = compare(*whole, *restarted);
  EXPECT_EQ(c.particles, 0) << "particles whose state differs after the restart";
  EXPECT_EQ(c.clumps, 0) << "clumps whose state differs after the restart";
}

TEST(ClumpRestart, WithoutTheBodyStatesTheRestartDiffers) {
  // The control: the same restart from the records alone (the pose and motion through the
  // template frame, as read_clumps gives them) rounds the state and the runs part.
  const fs::path folder = fresh_folder("control");
  const double dt = probe_step(folder);
  const SceneFile first =
      load_scene_text(first_scene(dt, static_cast<double>(kStepsBefore) * dt), folder / "a.yaml");
  const fs::path file = run_to_file(first, folder, "first");
  SceneFile second = load_scene_text(
      restart_scene(file, "", "", dt, static_cast<double>(kStepsAfter) * dt), folder / "b.yaml");
  for (Clump& body : second.scene.clumps.bodies) body.body_state.reset();
  const auto whole = make_backend(BackendKind::cpu, first.scene, one_thread());
  whole->advance(kStepsBefore + kStepsAfter);
  const auto restarted = make_backend(BackendKind::cpu, second.scene, one_thread());
  restarted->advance(kStepsAfter);
  const Compared c = compare(*whole, *restarted);
  fmt::print("without body states: {} particles and {} clumps differ\n", c.particles, c.clumps);
  EXPECT_GT(c.clumps, 0);
}

TEST(ClumpRestart, ABedFrameAtRestComesBackAsClumpsOrAsLooseSpheresOnRequest) {
  const fs::path folder = fresh_folder("bed");
  const double dt = probe_step(folder);
  const SceneFile first = load_scene_text(first_scene(dt, 200.0 * dt), folder / "a.yaml");
  const fs::path file = run_to_file(first, folder, "first");
  // Without keep_velocities: the clumps at rest (records and body states), at the frame's pose,
  // shifted by `translate`.
  const SceneFile bed = load_scene_text(fmt::format(R"({}particles:
  - list:
      - {{position: [0.0, 0.02, 0.05], radius: 0.002, material: grain}}
  - from_run: {{file: {}, translate: [0, 0, 0.001]}}
time: {{step: {:.17g}, end: {:.17g}}}
)",
                                                    kMaterials, file.string(), dt, 10.0 * dt),
                                        folder / "bed.yaml");
  const RunFrame last = read_run_frame(file, -1);
  ASSERT_EQ(bed.scene.clumps.bodies.size(), 6u);
  for (std::size_t c = 0; c < 6; ++c) {
    const Clump& body = bed.scene.clumps.bodies[c];
    EXPECT_EQ(body.first_particle, last.clumps.bodies[c].first_particle + 1);  // after the list's
    EXPECT_EQ(body.velocity.x, 0.0);
    ASSERT_TRUE(body.body_state.has_value());
    EXPECT_EQ(norm(body.body_state->angular_momentum), 0.0);
    EXPECT_EQ(body.body_state->centre_of_mass.z,
              last.clumps.bodies[c].body_state->centre_of_mass.z + 0.001);
  }
  const auto backend = make_backend(BackendKind::cpu, bed.scene, one_thread());
  EXPECT_EQ(backend->read_clumps().size(), 6u);
  // clumps: false: the members as loose spheres, as every clump frame was read before run files
  // kept clumps; these members overlap by up to 1.09 of the smaller radius, so loose they are
  // refused by the start-overlap check (members overlapping less would load as loose spheres).
  try {
    load_scene_text(fmt::format("{}particles:\n  - from_run: {{file: {}, clumps: false}}\n"
                                "time: {{step: {:.17g}, end: {:.17g}}}\n",
                                kMaterials, file.string(), dt, 10.0 * dt),
                    folder / "loose.yaml");
    ADD_FAILURE() << "the loose members were accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps particle"), std::string::npos) << e.what();
  }
}

TEST(ClumpRestart, AClumpBedFileComesBackAsClumps) {
  // A clump bed saved by regolith::save_bed, the bed files' writer (records at rest, no body
  // states: a bed is loaded at rest and its pose need not be bitwise), is given back as clumps by
  // from_run.
  const fs::path folder = fresh_folder("bedfile");
  const double dt = probe_step(folder);
  const SceneFile first = load_scene_text(first_scene(dt, 300.0 * dt), folder / "a.yaml");
  const auto backend = make_backend(BackendKind::cpu, first.scene, one_thread());
  backend->advance(300);
  regolith::GeneratedBed bed;
  bed.scene = first.scene;
  bed.scene.particles = backend->read_particles().particles;
  for (Vec3& v : bed.scene.particles.velocity) v = Vec3{};
  for (Vec3& w : bed.scene.particles.angular_velocity) w = Vec3{};
  bed.scene.clumps.bodies = backend->read_clumps();
  for (Clump& c : bed.scene.clumps.bodies) {
    c.velocity = Vec3{};
    c.angular_velocity = Vec3{};
  }
  bed.statistics.grain_count = 7;
  regolith::BedSpec spec;
  const fs::path file = regolith::save_bed(bed, spec, folder, "bed");
  const RunFrame frame = read_run_frame(file, -1);
  ASSERT_TRUE(frame.has_clumps);
  EXPECT_FALSE(frame.clumps.bodies[0].body_state.has_value());
  const SceneFile loaded = load_scene_text(
      fmt::format(
          "{}particles:\n  - from_run: {{file: {}}}\ntime: {{step: {:.17g}, end: {:.17g}}}\n",
          kMaterials, file.string(), dt, 10.0 * dt),
      folder / "load.yaml");
  ASSERT_EQ(loaded.scene.clumps.bodies.size(), 6u);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_EQ(loaded.scene.clumps.bodies[c].first_particle,
              bed.scene.clumps.bodies[c].first_particle);
    EXPECT_EQ(loaded.scene.clumps.bodies[c].position.z, bed.scene.clumps.bodies[c].position.z);
  }
  const auto again = make_backend(BackendKind::cpu, loaded.scene, one_thread());
  const EnergyReport e = again->energies();
  EXPECT_EQ(e.translational_kinetic + e.rotational_kinetic, 0.0);  // at rest, as a clump bed
  EXPECT_NE(read_run_info(file).scene_text.find("7 grains (6 clumps)"), std::string::npos);
}

TEST(ClumpRestart, AFrameWithoutClumpsStillReads) {
  // Files written before frames kept clumps (and every run without clumps) have no clumps
  // group: they read as before, and `clumps: true` asks for what is not there.
  const fs::path folder = fresh_folder("old");
  RunMetadata metadata;
  metadata.material_names = {"grain"};
  {
    RunWriter w(run_paths(folder, "old"), metadata, FrameFields{}, {});
    ParticleSnapshot s;
    s.particles.add({0, 0, 0.01}, 0.003, 0);
    s.particles.add({0.01, 0, 0.01}, 0.003, 0);
    s.force.assign(2, Vec3{});
    s.torque.assign(2, Vec3{});
    w.write_frame(0.0, 0, s);
    w.close("completed", "");
  }
  const RunFrame f = read_run_frame(folder / "old.h5", -1);
  EXPECT_FALSE(f.has_clumps);
  {
    std::ifstream xdmf(folder / "old.xdmf");
    const std::string text((std::istreambuf_iterator<char>(xdmf)),
                           std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("clump"), std::string::npos);  // nothing about clumps in the sidecar
  }
  EXPECT_TRUE(f.member_clump.empty());
  const std::string base = fmt::format("{}time: {{step: 1.0e-6, end: 1.0e-5}}\n", kMaterials);
  const SceneFile plain = load_scene_text(
      fmt::format("{}particles:\n  - from_run: {{file: {}}}\n{}", kMaterials,
                  (folder / "old.h5").string(), "time: {step: 1.0e-6, end: 1.0e-5}\n"),
      folder / "plain.yaml");
  EXPECT_EQ(plain.scene.particles.size(), 2u);
  EXPECT_TRUE(plain.scene.clumps.bodies.empty());
  try {
    load_scene_text(
        fmt::format("{}particles:\n  - from_run: {{file: {}, clumps: true}}\n{}", kMaterials,
                    (folder / "old.h5").string(), "time: {step: 1.0e-6, end: 1.0e-5}\n"),
        folder / "asks.yaml");
    ADD_FAILURE() << "clumps: true on a frame without clumps was accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("has no clumps"), std::string::npos) << e.what();
  }
}

std::string refusal(const std::string& text, const fs::path& where) {
  try {
    load_scene_text(text, where);
  } catch (const InvalidSceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

TEST(ClumpRestart, ClumpDataThatDisagreeWithTheSceneAreRefusedNamingFileAndField) {
  const fs::path folder = fresh_folder("refused");
  const double dt = probe_step(folder);
  const SceneFile first = load_scene_text(first_scene(dt, 100.0 * dt), folder / "a.yaml");
  const fs::path file = run_to_file(first, folder, "first");
  const double end = 10.0 * dt;
  // The scene names a restored template again with other members.
  {
    const std::string e = refusal(
        restart_scene(
            file, "",
            "clumps:\n  templates:\n    dimer:\n      members:\n        - {offset: [-0.5, 0, "
            "0], radius: 1.0}\n        - {offset: [0.5, 0, 0], radius: 0.9}\n",
            dt, end),
        folder / "r1.yaml");
    EXPECT_NE(e.find(file.string()), std::string::npos) << e;
    EXPECT_NE(e.find("template_member_radius of member 1"), std::string::npos) << e;
  }
  // ... with the same members: accepted, the restored bodies kept.
  {
    const SceneFile ok = load_scene_text(
        restart_scene(
            file, "",
            "clumps:\n  templates:\n    dimer:\n      members:\n        - {offset: [-0.5, 0, "
            "0], radius: 1.0}\n        - {offset: [0.5, 0, 0], radius: 1.0}\n",
            dt, end),
        folder / "r2.yaml");
    EXPECT_EQ(ok.scene.clumps.bodies.size(), 6u);
    EXPECT_EQ(ok.scene.clumps.templates.size(), 2u);
  }
  // ... and a section that adds a body of a restored template (no body state: derived) after
  // the restored ones: seven clumps, the new one's members after the frame's particles.
  {
    const SceneFile more = load_scene_text(
        restart_scene(
            file, "",
            "clumps:\n  templates: {}\n  bodies:\n    - {template: dimer, material: grain, "
            "scale: 0.003, position: [0, 0, 0.08]}\n",
            dt, end),
        folder / "r2b.yaml");
    ASSERT_EQ(more.scene.clumps.bodies.size(), 7u);
    EXPECT_FALSE(more.scene.clumps.bodies[6].body_state.has_value());
    EXPECT_EQ(more.scene.clumps.bodies[6].first_particle, 16);
    EXPECT_EQ(more.scene.particles.size(), 18u);
    EXPECT_NO_THROW(make_backend(BackendKind::cpu, more.scene, one_thread()));
  }
  // Another integration grid than the run's.
  {
    const std::string e =
        refusal(restart_scene(file, "",
                              "clumps:\n  integration_columns: 200\n  templates:\n    dimer:\n     "
                              " members:\n        - {offset: [-0.5, 0, 0], radius: 1.0}\n        - "
                              "{offset: [0.5, 0, 0], radius: 1.0}\n",
                              dt, end),
                folder / "r3.yaml");
    EXPECT_NE(e.find(file.string()), std::string::npos) << e;
    EXPECT_NE(e.find("integration_columns"), std::string::npos) << e;
  }
  // A frame whose clumps disagree with its own particles (a clump's scale that does not give
  // its members' radii): the reader names the file, the frame and the field.
  {
    const RunFrame last = read_run_frame(file, -1);
    RunMetadata metadata;
    metadata.material_names = {"grain", "floor"};
    ClumpSet bad = last.clumps;
    bad.bodies[2].scale *= 1.01;
    RunWriter w(run_paths(folder, "bad"), metadata, FrameFields{}, {});
    ParticleSnapshot s;
    s.particles = last.particles;
    s.force.assign(s.particles.size(), Vec3{});
    s.torque.assign(s.particles.size(), Vec3{});
    w.write_frame(0.0, 0, s, {}, {}, bad);
    w.close("completed", "");
    try {
      read_run_frame(folder / "bad.h5", -1);
      ADD_FAILURE() << "a clump scale that disagrees with the radii was accepted";
    } catch (const OutputError& err) {
      const std::string e = err.what();
      EXPECT_NE(e.find((folder / "bad.h5").string()), std::string::npos) << e;
      EXPECT_NE(e.find("template_member_radius"), std::string::npos) << e;
    }
  }
  // A frame whose clump record does not put the members where the frame has them (a turned
  // orientation): the reader names the file and the record's fields.
  {
    const RunFrame last = read_run_frame(file, -1);
    RunMetadata metadata;
    metadata.material_names = {"grain", "floor"};
    ClumpSet bad = last.clumps;
    bad.bodies[4].orientation = bad.bodies[4].orientation * axis_angle({0.0, 0.0, 1.0}, 1e-6);
    RunWriter w(run_paths(folder, "turned"), metadata, FrameFields{}, {});
    ParticleSnapshot s;
    s.particles = last.particles;
    s.force.assign(s.particles.size(), Vec3{});
    s.torque.assign(s.particles.size(), Vec3{});
    w.write_frame(0.0, 0, s, {}, {}, bad);
    w.close("completed", "");
    try {
      read_run_frame(folder / "turned.h5", -1);
      ADD_FAILURE() << "a clump record off its members was accepted";
    } catch (const OutputError& err) {
      const std::string e = err.what();
      EXPECT_NE(e.find((folder / "turned.h5").string()), std::string::npos) << e;
      EXPECT_NE(e.find("clumps/position[4] and orientation[4]"), std::string::npos) << e;
    }
  }
  // A body state that does not belong to the pose: the backend refuses it, naming the field.
  {
    SceneFile s = load_scene_text(restart_scene(file, "", "", dt, end), folder / "r4.yaml");
    s.scene.clumps.bodies[1].body_state->centre_of_mass.x += 1e-6;
    try {
      make_backend(BackendKind::cpu, s.scene, one_thread());
      ADD_FAILURE() << "a body state off the pose was accepted";
    } catch (const InvalidSceneError& err) {
      EXPECT_NE(std::string(err.what()).find("clumps.bodies[1].body_state.centre_of_mass"),
                std::string::npos)
          << err.what();
    }
  }
}

}  // namespace
}  // namespace touchdown::io::test

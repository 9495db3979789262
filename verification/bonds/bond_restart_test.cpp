/// A bonded run restarted from its own run file (particles: - from_run with bonds: true) continues
/// exactly as the uninterrupted run: run N + M steps, against run N steps through the run loop
/// (writing the run file), load its last frame with its bonds into a new scene, and run M steps.
///
/// Why bitwise and not only round-off: the frame holds positions, velocities, angular velocities
/// and every intact bond's state (normal, F_n, F_s, M_t, M_b) as the doubles the backend had at
/// step N; the restarted backend's set-up evaluates the restored bonds without touching their
/// state (bond_set.cpp), so its forces at step N are the same doubles; velocity Verlet needs
/// nothing else. In this scene every force is a bond force (the broken link's spheres never touch
/// again). A scene with Hertz contacts restarts their tangential history from zero and their
/// damping from full-step velocities, so it continues only approximately (not tested here;
/// docs/theory/bonds.md).

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../io/test_folder.hpp"
#include "../io/run_to_file.hpp"
#include "bonded_blocks_scene.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/run_driver.hpp"
#include "touchdown/io/run_file.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::verification {
namespace {

namespace fs = std::filesystem;
using io::test::run_to_file;

/// A fresh folder under the working directory, removed when the test program ends.
fs::path fresh_folder(const std::string& name) { return io::test::fresh_test_folder("tmp_bond_restart_" + name); }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(Vec3 a, Vec3 b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

std::string restart_scene_yaml(const BondedBlocksOptions& o, const fs::path& run_file,
                               const std::string& extra_from_run, const std::string& bonds) {
  return bonded_blocks_frame_yaml(
      o, fmt::format("particles:\n  - from_run: {{file: {}, keep_velocities: true{}}}\n{}",
                     run_file.string(), extra_from_run, bonds));
}

const char* kBondSettings = "bonds: {tensile_strength: 2.0e5, shear_strength: 2.0e5}\n";

TEST(BondRestart, RestartedBondedRunContinuesBitwise) {
  const fs::path folder = fresh_folder("bitwise");
  BondedBlocksOptions o;
  // The step of the first scene (0.1 Rayleigh), written with 17 digits for both runs.
  const io::SceneFile probe = io::load_scene_text(bonded_blocks_scene_yaml(o), folder / "a.yaml");
  o.time_step = probe.scene.time.step;
  const std::int64_t steps_before = 1500, steps_after = 1500;
  o.end_time = static_cast<double>(steps_before) * o.time_step;
  o.frame_interval = o.end_time / 3.0;
  const io::SceneFile first = io::load_scene_text(bonded_blocks_scene_yaml(o), folder / "a.yaml");
  ASSERT_EQ(io::total_steps(first.scene), steps_before);

  // The uninterrupted run.
  BackendOptions options;
  options.threads = 1;
  const auto whole = make_backend(BackendKind::cpu, first.scene, options);
  whole->advance(steps_before + steps_after);

  // N steps to a run file, then a restart from its last frame.
  const fs::path file = run_to_file(first, folder, "first");
  const io::RunFrame last = io::read_run_frame(file, -1);
  ASSERT_EQ(last.step, steps_before);
  ASSERT_TRUE(last.has_bonds);
  // The link broke before the restart and the blocks kept all their 24 bonds: the restart has
  // something to keep broken and bonds loaded in every mode to carry over.
  EXPECT_EQ(last.broken_bonds, 1);
  ASSERT_EQ(last.bonds.size(), 24u);
  double loads[4] = {0, 0, 0, 0};
  for (const BondSnapshot& b : last.bonds) {
    loads[0] = std::max(loads[0], std::fabs(b.normal_force));
    loads[1] = std::max(loads[1], norm(b.shear_force));
    loads[2] = std::max(loads[2], std::fabs(b.twisting_moment));
    loads[3] = std::max(loads[3], norm(b.bending_moment));
  }
  fmt::print("largest restored loads: F_n {:.3g} N, F_s {:.3g} N, M_t {:.3g} N m, M_b {:.3g} N m\n",
             loads[0], loads[1], loads[2], loads[3]);
  for (double load : loads) EXPECT_GT(load, 0.0);

  BondedBlocksOptions after = o;
  after.end_time = static_cast<double>(steps_after) * o.time_step;
  const io::SceneFile second =
      io::load_scene_text(restart_scene_yaml(after, file, ", bonds: true", kBondSettings),
                          folder / "b.yaml");
  ASSERT_EQ(second.scene.bonds.list.size(), 24u);
  ASSERT_EQ(second.scene.bonds.state.size(), 24u);
  const auto restarted = make_backend(BackendKind::cpu, second.scene, options);
  // The restored bonds' energy is there from the start.
  EXPECT_TRUE(same_bits(restarted->energies().bond_elastic, [&] {
    const auto at_n = make_backend(BackendKind::cpu, first.scene, options);
    at_n->advance(steps_before);
    return at_n->energies().bond_elastic;
  }()));
  restarted->advance(steps_after);

  const ParticleSnapshot a = whole->read_particles();
  const ParticleSnapshot b = restarted->read_particles();
  ASSERT_EQ(a.particles.size(), b.particles.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    differing += !same_bits(a.particles.position[i], b.particles.position[i]) ||
                 !same_bits(a.particles.velocity[i], b.particles.velocity[i]) ||
                 !same_bits(a.particles.angular_velocity[i], b.particles.angular_velocity[i]);
  }
  EXPECT_EQ(differing, 0) << "particles whose state differs after the restart";
  std::vector<BondSnapshot> bonds_a;
  for (const BondSnapshot& s : whole->read_bonds()) {
    if (s.intact) bonds_a.push_back(s);
  }
  const std::vector<BondSnapshot> bonds_b = restarted->read_bonds();
  ASSERT_EQ(bonds_a.size(), bonds_b.size());
  int differing_bonds = 0;
  for (std::size_t k = 0; k < bonds_a.size(); ++k) {
    const BondSnapshot& x = bonds_a[k];
    const BondSnapshot& y = bonds_b[k];
    differing_bonds += x.particle_i != y.particle_i || x.particle_j != y.particle_j ||
                       !y.intact || !same_bits(x.normal, y.normal) ||
                       !same_bits(x.normal_force, y.normal_force) ||
                       !same_bits(x.shear_force, y.shear_force) ||
                       !same_bits(x.twisting_moment, y.twisting_moment) ||
                       !same_bits(x.bending_moment, y.bending_moment);
  }
  EXPECT_EQ(differing_bonds, 0) << "bonds whose state differs after the restart";
  // The broken link stays broken: the restart has no bond for it and re-creates none.
  EXPECT_EQ(restarted->energies().broken_bonds, 0);
  EXPECT_EQ(whole->energies().broken_bonds, 1);
}

TEST(BondRestart, WithoutRestoredStateTheRestartDiffers) {
  // The control: the same restart with the bonds re-made unstressed (explicit list, no state)
  // does not continue like the uninterrupted run, so the test above can fail.
  const fs::path folder = fresh_folder("control");
  BondedBlocksOptions o;
  const io::SceneFile probe = io::load_scene_text(bonded_blocks_scene_yaml(o), folder / "a.yaml");
  o.time_step = probe.scene.time.step;
  o.end_time = 1500.0 * o.time_step;
  const io::SceneFile first = io::load_scene_text(bonded_blocks_scene_yaml(o), folder / "a.yaml");
  const fs::path file = run_to_file(first, folder, "first");
  const io::RunFrame last = io::read_run_frame(file, -1);
  std::string list;
  for (const BondSnapshot& b : last.bonds) list += fmt::format("[{}, {}], ", b.particle_i, b.particle_j);
  list.resize(list.size() - 2);
  const io::SceneFile fresh = io::load_scene_text(
      restart_scene_yaml(o, file, "",
                         fmt::format("bonds: {{tensile_strength: 2.0e5, shear_strength: 2.0e5, "
                                     "list: [{}]}}\n", list)),
      folder / "b.yaml");
  BackendOptions options;
  options.threads = 1;
  const auto restored = make_backend(
      BackendKind::cpu,
      io::load_scene_text(restart_scene_yaml(o, file, ", bonds: true", kBondSettings),
                          folder / "c.yaml")
          .scene,
      options);
  const auto unstressed = make_backend(BackendKind::cpu, fresh.scene, options);
  EXPECT_GT(restored->energies().bond_elastic, 0.0);
  EXPECT_EQ(unstressed->energies().bond_elastic, 0.0);
  restored->advance(100);
  unstressed->advance(100);
  double largest = 0.0;
  const ParticleSnapshot a = restored->read_particles();
  const ParticleSnapshot b = unstressed->read_particles();
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    largest = std::max(largest, norm(a.particles.velocity[i] - b.particles.velocity[i]));
  }
  fmt::print("largest velocity difference after 100 steps, unstressed against restored: {:.3g} m/s\n",
             largest);
  EXPECT_GT(largest, 1e-6);
}

TEST(BondRestart, RestoredBondsFollowTheirParticlesWhenOthersComeFirst) {
  const fs::path folder = fresh_folder("offset");
  BondedBlocksOptions o;
  o.end_time = 0.005;
  const io::SceneFile first = io::load_scene_text(bonded_blocks_scene_yaml(o), folder / "a.yaml");
  const fs::path file = run_to_file(first, folder, "first");
  const io::RunFrame last = io::read_run_frame(file, -1);
  // One sphere before the restored ones, and one fresh listed bond after them.
  const std::string text = bonded_blocks_frame_yaml(
      o, fmt::format("particles:\n  - list:\n      - {{position: [2, 2, 2], radius: 0.05, material: "
                     "soil}}\n  - from_run: {{file: {}, keep_velocities: true, bonds: true}}\n"
                     "bonds: {{tensile_strength: 2.0e5, shear_strength: 2.0e5, list: [[0, 1]]}}\n",
                     file.string()));
  const io::SceneFile restart = io::load_scene_text(text, folder / "b.yaml");
  const ParallelBonds& bonds = restart.scene.bonds;
  ASSERT_EQ(bonds.list.size(), last.bonds.size() + 1);
  ASSERT_EQ(bonds.state.size(), bonds.list.size());
  for (std::size_t k = 0; k < last.bonds.size(); ++k) {
    EXPECT_EQ(bonds.list[k].particle_i, last.bonds[k].particle_i + 1);
    EXPECT_EQ(bonds.list[k].particle_j, last.bonds[k].particle_j + 1);
    EXPECT_TRUE(same_bits(bonds.state[k].shear_force, last.bonds[k].shear_force));
  }
  // The listed bond starts fresh (a zero state), and the backend takes the mixture.
  const BondState& fresh = bonds.state.back();
  EXPECT_EQ(bonds.list.back().particle_i, 0);
  EXPECT_EQ(norm(fresh.normal) + std::fabs(fresh.normal_force) + norm(fresh.shear_force), 0.0);
  BackendOptions options;
  options.threads = 1;
  const auto backend = make_backend(BackendKind::cpu, restart.scene, options);
  EXPECT_EQ(backend->read_bonds().size(), bonds.list.size());
}

TEST(BondRestart, RejectsRestoredBondsItCannotHonour) {
  const fs::path folder = fresh_folder("errors");
  BondedBlocksOptions o;
  o.end_time = 0.005;
  const io::SceneFile first = io::load_scene_text(bonded_blocks_scene_yaml(o), folder / "a.yaml");
  const fs::path file = run_to_file(first, folder, "first");
  const auto message = [&](const std::string& text) -> std::string {
    try {
      const io::SceneFile s = io::load_scene_text(text, folder / "r.yaml");
      BackendOptions options;
      options.threads = 1;
      make_backend(BackendKind::cpu, s.scene, options);
    } catch (const InvalidSceneError& e) {
      return e.what();
    }
    return "";
  };
  // No bonds section: the strengths are unknown.
  EXPECT_NE(message(restart_scene_yaml(o, file, ", bonds: true", "")).find("add a `bonds` section"),
            std::string::npos);
  // create_at_start would re-bond the broken link.
  EXPECT_NE(message(restart_scene_yaml(o, file, ", bonds: true",
                                       "bonds: {tensile_strength: 2.0e5, shear_strength: 2.0e5, "
                                       "create_at_start: true}\n"))
                .find("bonds.create_at_start: the particles restored bonds"),
            std::string::npos);
  // Weaker bonds than those of the run: a restored bond is over its new strength.
  EXPECT_NE(message(restart_scene_yaml(o, file, ", bonds: true",
                                       "bonds: {tensile_strength: 1.0, shear_strength: 1.0}\n"))
                .find("are the bond settings those of the earlier run?"),
            std::string::npos);
  // A run without bonds has none to restore.
  BondedBlocksOptions loose = o;
  const std::string loose_text = bonded_blocks_frame_yaml(
      loose, "particles:\n  - list:\n      - {position: [0, 0, 0], radius: 0.05, material: soil}\n");
  const fs::path loose_file =
      run_to_file(io::load_scene_text(loose_text, folder / "l.yaml"), folder, "loose");
  EXPECT_NE(message(restart_scene_yaml(o, loose_file, ", bonds: true", kBondSettings))
                .find("particles[0].from_run.bonds: frame 1 of"),
            std::string::npos)
      << message(restart_scene_yaml(o, loose_file, ", bonds: true", kBondSettings));
}

}  // namespace
}  // namespace touchdown::verification

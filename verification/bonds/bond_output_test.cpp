/// Bonds in the run file: every frame of a bonded run holds its intact bonds (pairs, state,
/// magnitudes) and the broken count, read back bitwise; the XDMF sidecar draws them as a line
/// grid per frame; a run killed mid-way keeps the bonds of every frame written so far.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../io/test_folder.hpp"
#include "bonded_blocks_scene.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/io/run_driver.hpp"
#include "touchdown/io/run_file.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::verification {
namespace {

namespace fs = std::filesystem;

/// A fresh folder under the working directory, removed when the test program ends.
fs::path fresh_folder(const std::string& name) { return io::test::fresh_test_folder("tmp_bond_output_" + name); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(Vec3 a, Vec3 b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

io::RunMetadata metadata_of(const io::SceneFile& scene) {
  io::RunMetadata m;
  m.scene_text = scene.text;
  m.backend = "cpu";
  m.precision = "double";
  m.threads = 1;
  m.time_step = scene.scene.time.step;
  m.end_time = scene.scene.time.end_time;
  for (const Material& material : scene.scene.materials) m.material_names.push_back(material.name);
  return m;
}

std::size_t count_of(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

/// Writes frames of the bonded blocks by hand (the backend's own read-back) and checks each
/// frame's bonds group against the snapshots it was written from.
TEST(BondOutput, FramesHoldTheIntactBondsWithTheirStateBitwise) {
  const fs::path folder = fresh_folder("frames");
  const io::SceneFile scene =
      io::load_scene_text(bonded_blocks_scene_yaml(BondedBlocksOptions{}), folder / "s.yaml");
  BackendOptions options;
  options.threads = 1;
  const auto backend = make_backend(BackendKind::cpu, scene.scene, options);
  const io::RunPaths paths = io::run_paths(folder, "run");
  std::vector<std::vector<BondSnapshot>> written;
  {
    io::RunWriter writer(paths, metadata_of(scene), scene.output.fields, io::history_columns(scene));
    for (int f = 0; f < 3; ++f) {
      written.push_back(backend->read_bonds());
      writer.write_frame(backend->time(), backend->step_count(), backend->read_particles(),
                         written.back());
      backend->advance(40);  // the link breaks at step 18
    }
    writer.close("completed", "");
  }
  for (int f = 0; f < 3; ++f) {
    const io::RunFrame frame = io::read_run_frame(paths.hdf5, f);
    ASSERT_TRUE(frame.has_bonds);
    std::vector<BondSnapshot> intact;
    std::int64_t broken = 0;
    for (const BondSnapshot& b : written[static_cast<std::size_t>(f)]) {
      if (b.intact) intact.push_back(b);
      broken += !b.intact;
    }
    EXPECT_EQ(frame.broken_bonds, broken);
    EXPECT_EQ(broken, f == 0 ? 0 : 1);
    ASSERT_EQ(frame.bonds.size(), intact.size());
    for (std::size_t k = 0; k < intact.size(); ++k) {
      const BondSnapshot& a = intact[k];
      const BondSnapshot& b = frame.bonds[k];
      EXPECT_EQ(a.particle_i, b.particle_i);
      EXPECT_EQ(a.particle_j, b.particle_j);
      EXPECT_TRUE(b.intact);
      EXPECT_TRUE(same_bits(a.normal, b.normal) && same_bits(a.normal_force, b.normal_force) &&
                  same_bits(a.shear_force, b.shear_force) &&
                  same_bits(a.twisting_moment, b.twisting_moment) &&
                  same_bits(a.bending_moment, b.bending_moment) &&
                  same_bits(a.tensile_stress, b.tensile_stress) &&
                  same_bits(a.shear_stress, b.shear_stress))
          << "frame " << f << " bond " << k;
    }
  }
  // What a restart relies on: the stored normal is a unit vector and the shear force lies in the
  // bond plane. (The magnitude datasets ParaView shows are checked by python/tests.)
  const io::RunFrame frame = io::read_run_frame(paths.hdf5, 2);
  for (const BondSnapshot& b : frame.bonds) {
    EXPECT_NEAR(norm(b.normal), 1.0, 1e-15);
    // Re-projected every step: what is left is the round-off of one projection.
    EXPECT_LE(std::fabs(dot(b.shear_force, b.normal)), 1e-15 * norm(b.shear_force) + 1e-300);
  }
}

/// The whole run loop on a bonded scene: the XDMF sidecar gets a second temporal collection of
/// Polyline grids, one per frame, with as many lines as the frame has intact bonds.
TEST(BondOutput, XdmfSidecarDrawsTheBondsAsALineGridPerFrame) {
  const fs::path folder = fresh_folder("xdmf");
  BondedBlocksOptions o;
  o.end_time = 0.02;
  o.frame_interval = 0.005;
  const io::SceneFile scene = io::load_scene_text(bonded_blocks_scene_yaml(o), folder / "s.yaml");
  BackendOptions options;
  options.threads = 1;
  const auto backend = make_backend(BackendKind::cpu, scene.scene, options);
  const io::RunPaths paths = io::run_paths(folder, "run");
  io::RunWriter writer(paths, metadata_of(scene), scene.output.fields, io::history_columns(scene));
  const io::RunResult result = io::run_scene(*backend, scene, writer, nullptr, [] { return 0; });
  ASSERT_EQ(result.end, io::RunEnd::completed);
  const std::string xdmf = read_text(paths.xdmf);
  const io::RunInfo info = io::read_run_info(paths.hdf5);
  ASSERT_GE(info.frame_count, 5);
  EXPECT_EQ(count_of(xdmf, "<Grid Name=\"bonds\" GridType=\"Collection\" CollectionType=\"Temporal\">"), 1u);
  EXPECT_EQ(count_of(xdmf, "TopologyType=\"Polyline\""), static_cast<std::size_t>(info.frame_count));
  EXPECT_EQ(count_of(xdmf, "TopologyType=\"Polyvertex\""), static_cast<std::size_t>(info.frame_count));
  for (std::int64_t f = 0; f < info.frame_count; ++f) {
    const io::RunFrame frame = io::read_run_frame(paths.hdf5, f);
    const std::string group = fmt::format("frame_{:06d}", f);
    EXPECT_NE(xdmf.find(fmt::format("<Grid Name=\"{}_bonds\"", group)), std::string::npos);
    EXPECT_NE(xdmf.find(fmt::format("TopologyType=\"Polyline\" NumberOfElements=\"{}\" "
                                    "NodesPerElement=\"2\">\n          <DataItem Dimensions=\"{} 2\" "
                                    "NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">run.h5:/"
                                    "frames/{}/bonds/pairs",
                                    frame.bonds.size(), frame.bonds.size(), group)),
              std::string::npos)
        << group;
    EXPECT_NE(xdmf.find(fmt::format("run.h5:/frames/{}/bonds/force_magnitude", group)),
              std::string::npos);
  }
  // The first frame has all 25 bonds; the last has 24 (the link broke at step 18).
  EXPECT_EQ(io::read_run_frame(paths.hdf5, 0).bonds.size(), 25u);
  EXPECT_EQ(io::read_run_frame(paths.hdf5, -1).bonds.size(), 24u);
  EXPECT_EQ(io::read_run_frame(paths.hdf5, -1).broken_bonds, 1);
}

TEST(BondOutput, ARunWithoutBondsWritesNoBondsGroupOrLines) {
  const fs::path folder = fresh_folder("none");
  const std::string text = bonded_blocks_frame_yaml(
      BondedBlocksOptions{},
      "particles:\n  - list:\n      - {position: [0, 0, 0], radius: 0.05, material: soil}\n");
  const io::SceneFile scene = io::load_scene_text(text, folder / "s.yaml");
  BackendOptions options;
  options.threads = 1;
  const auto backend = make_backend(BackendKind::cpu, scene.scene, options);
  const io::RunPaths paths = io::run_paths(folder, "run");
  io::RunWriter writer(paths, metadata_of(scene), scene.output.fields, io::history_columns(scene));
  io::run_scene(*backend, scene, writer, nullptr, [] { return 0; });
  EXPECT_FALSE(io::read_run_frame(paths.hdf5, -1).has_bonds);
  EXPECT_EQ(read_text(paths.xdmf).find("Polyline"), std::string::npos);
}

/// The per-frame flush: a writer killed with SIGKILL leaves every frame's bonds readable.
TEST(BondOutput, BondsOfFramesWrittenBeforeAKillAreReadable) {
  const fs::path folder = fresh_folder("kill");
  const io::SceneFile scene =
      io::load_scene_text(bonded_blocks_scene_yaml(BondedBlocksOptions{}), folder / "s.yaml");
  const io::RunPaths paths = io::run_paths(folder, "run");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    BackendOptions options;
    options.threads = 1;
    const auto backend = make_backend(BackendKind::cpu, scene.scene, options);
    io::RunWriter writer(paths, metadata_of(scene), scene.output.fields, io::history_columns(scene));
    for (int f = 0; f < 3; ++f) {
      writer.write_frame(backend->time(), backend->step_count(), backend->read_particles(),
                         backend->read_bonds());
      backend->advance(40);
    }
    std::raise(SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  // The same frames, recomputed here (the backend is deterministic).
  BackendOptions options;
  options.threads = 1;
  const auto backend = make_backend(BackendKind::cpu, scene.scene, options);
  EXPECT_EQ(io::read_run_info(paths.hdf5).frame_count, 3);
  for (int f = 0; f < 3; ++f) {
    const io::RunFrame frame = io::read_run_frame(paths.hdf5, f);
    ASSERT_TRUE(frame.has_bonds);
    std::size_t k = 0;
    for (const BondSnapshot& b : backend->read_bonds()) {
      if (!b.intact) continue;
      ASSERT_LT(k, frame.bonds.size());
      EXPECT_TRUE(same_bits(b.normal_force, frame.bonds[k].normal_force));
      EXPECT_TRUE(same_bits(b.bending_moment, frame.bonds[k].bending_moment));
      ++k;
    }
    EXPECT_EQ(k, frame.bonds.size());
    backend->advance(40);
  }
  EXPECT_NE(read_text(paths.xdmf).find("frame_000002_bonds"), std::string::npos);
}

}  // namespace
}  // namespace touchdown::verification

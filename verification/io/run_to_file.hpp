// Test helper: run a loaded scene through the run loop (on the CPU reference with one thread, or
// on a given backend) into a run file, with the metadata `touchdown run` writes
// (apps/src/command_run.cpp), so restart tests read back what a user's run would have written.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "touchdown/backend.hpp"
#include "touchdown/io/run_driver.hpp"
#include "touchdown/io/run_file.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::io::test {

/// Runs `scene` on `backend` (made from it) into FOLDER/STEM.h5 (its output settings choose the
/// frames) and returns the file; `precision` is the metadata's ("double" or "mixed").
inline std::filesystem::path run_to_file(Backend& backend, const SceneFile& scene,
                                         const std::filesystem::path& folder,
                                         const std::string& stem,
                                         const std::string& precision = "double") {
  RunMetadata metadata;
  metadata.scene_text = scene.text;
  metadata.backend = backend.name();
  metadata.precision = precision;
  metadata.threads = 1;
  metadata.time_step = scene.scene.time.step;
  metadata.end_time = scene.scene.time.end_time;
  for (const Material& m : scene.scene.materials) metadata.material_names.push_back(m.name);
  for (const Plane& p : scene.scene.planes) metadata.plane_names.push_back(p.name);
  const RunPaths paths = run_paths(folder, stem);
  RunWriter writer(paths, metadata, scene.output.fields, history_columns(scene));
  const RunResult result = run_scene(backend, scene, writer, nullptr, [] { return 0; });
  EXPECT_EQ(result.end, RunEnd::completed);
  return paths.hdf5;
}

/// Runs `scene` on the CPU reference (one thread) into FOLDER/STEM.h5 and returns the file.
inline std::filesystem::path run_to_file(const SceneFile& scene,
                                         const std::filesystem::path& folder,
                                         const std::string& stem) {
  BackendOptions options;
  options.threads = 1;
  const auto backend = make_backend(BackendKind::cpu, scene.scene, options);
  return run_to_file(*backend, scene, folder, stem);
}

}  // namespace touchdown::io::test

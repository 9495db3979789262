// Test helper: the settling bed of the contact-history restart tests (the CPU reference's
// verification/io/contact_history_restart_test.cpp and the backends' backend_contact_history_test),
// one text for both so that the two suites restart the same scene.
#pragma once

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>

#include "touchdown/backend.hpp"
#include "touchdown/core/vec3.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::io::test {

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
inline bool same_bits(Vec3 a, Vec3 b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
inline bool is_zero(Vec3 v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

/// Materials and the box: `rolling` adds the elastic-plastic rolling law with mu_r 0.5.
inline std::string history_materials(bool rolling) {
  const std::string law = rolling ? ", rolling_friction: 0.5, rolling_model: elastic_plastic" : "";
  return fmt::format(R"(schema_version: 1
materials:
  grain: {{youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2500, restitution: 0.35, friction: 0.44{0}}}
  wall: {{youngs_modulus: 1.0e8, poisson_ratio: 0.3, density: 7800, restitution: 0.35, friction: 0.44{0}}}
planes:
  - {{name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: wall}}
  - {{name: west, point: [-0.015, 0, 0], normal: [1, 0, 0], material: wall}}
  - {{name: east, point: [0.015, 0, 0], normal: [-1, 0, 0], material: wall}}
  - {{name: south, point: [0, -0.015, 0], normal: [0, 1, 0], material: wall}}
  - {{name: north, point: [0, 0.015, 0], normal: [0, -1, 0], material: wall}}
gravity: [0, 0, -9.81]
)",
                     law);
}

/// 80 spheres dropped from rest into the box: after 0.1 s they rest on the floor and each other
/// while the last ones still land, so the frame has sticking and sliding contacts.
inline std::string history_first_scene(bool rolling, const std::string& time) {
  return fmt::format(R"({}particles:
  - random: {{lower: [-0.015, -0.015, 0.0], upper: [0.015, 0.015, 0.05], count: 80, radius: {{min: 0.002, max: 0.003}}, material: grain, seed: 7}}
time: {}
output: {{fields: [velocity, angular_velocity]}}
)",
                     history_materials(rolling), time);
}

/// The same box restarted from FILE's last frame; `extra` is added to the from_run entry.
inline std::string history_restart_scene(bool rolling, const std::filesystem::path& file,
                                         const std::string& extra, const std::string& time) {
  return fmt::format(R"({}particles:
  - from_run: {{file: {}, keep_velocities: true{}}}
time: {}
output: {{fields: [velocity, angular_velocity]}}
)",
                     history_materials(rolling), file.string(), extra, time);
}

/// A scene's `time` entry for `steps` steps of `step`, written with 17 digits.
inline std::string history_time_text(double step, std::int64_t steps) {
  return fmt::format("{{step: {:.17g}, end: {:.17g}}}", step, static_cast<double>(steps) * step);
}

/// One host thread: the restart tests compare bits.
inline BackendOptions one_thread() {
  BackendOptions options;
  options.threads = 1;
  return options;
}

/// The time step: 0.2 of the bed's Rayleigh step, written with 17 digits for every scene.
inline double probe_step(const std::filesystem::path& folder) {
  const SceneFile s =
      load_scene_text(history_first_scene(false, "{step_fraction_of_rayleigh: 0.2, end: 0.01}"),
                      folder / "probe.yaml");
  return s.scene.time.step;
}

/// Particles whose position, velocity or spin differ in any bit.
inline int differing(const Backend& a, const Backend& b) {
  const ParticleSnapshot pa = a.read_particles(), pb = b.read_particles();
  EXPECT_EQ(pa.particles.size(), pb.particles.size());
  int out = 0;
  for (std::size_t i = 0; i < pa.particles.size() && i < pb.particles.size(); ++i) {
    out += !same_bits(pa.particles.position[i], pb.particles.position[i]) ||
           !same_bits(pa.particles.velocity[i], pb.particles.velocity[i]) ||
           !same_bits(pa.particles.angular_velocity[i], pb.particles.angular_velocity[i]);
  }
  return out;
}

}  // namespace touchdown::io::test

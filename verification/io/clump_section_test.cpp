// Scene files: the `clumps` section (docs/scene-format.md "clumps"): templates by name, bodies
// appended after the particles at the rigid pose, runnable on the CPU reference; mistakes name
// file, line, column and key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "touchdown/clump_pose.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::io::test {
namespace {

std::string clump_scene_text() {
  return R"(schema_version: 1
materials:
  grain:
    youngs_modulus: 1.0e7
    poisson_ratio: 0.3
    density: 2500
    restitution: 0.5
    friction: 0.5
particles:
  - list:
      - position: [0.1, 0.0, 0.0]
        radius: 0.005
        material: grain
clumps:
  templates:
    dimer:
      members:
        - {offset: [-0.5, 0, 0], radius: 1.0}
        - {offset: [0.5, 0, 0], radius: 1.0}
  bodies:
    - template: dimer
      material: grain
      scale: 0.004
      position: [0, 0, 0.02]
      orientation: [2, 0, 0, 2]
      velocity: [0, 0, -0.5]
      angular_velocity: [0, 0, 3]
gravity: [0, 0, -9.81]
time:
  end: 0.001
  step_fraction_of_rayleigh: 0.2
)";
}

SceneFile load_text(const std::string& text) { return load_scene_text(text, "test.yaml"); }

std::string edit(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    load_text(text);
  } catch (const InvalidSceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InvalidSceneError";
  return "";
}

TEST(ClumpSection, BodiesAppendTheirMembersAfterTheParticlesAtTheRigidPose) {
  const SceneFile f = load_text(clump_scene_text());
  const Scene& s = f.scene;
  ASSERT_EQ(s.clumps.templates.size(), 1u);
  ASSERT_EQ(s.clumps.bodies.size(), 1u);
  ASSERT_EQ(s.particles.size(), 3u);
  const Clump& c = s.clumps.bodies[0];
  EXPECT_EQ(c.first_particle, 1);
  EXPECT_DOUBLE_EQ(c.scale, 0.004);
  // [2, 0, 0, 2] normalised: 90 degrees about z, so the dimer's axis is along y.
  EXPECT_NEAR(c.orientation.w, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(s.particles.position[1].y, -0.002, 1e-15);
  EXPECT_NEAR(s.particles.position[2].y, 0.002, 1e-15);
  EXPECT_NEAR(s.particles.position[2].z, 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(s.particles.radius[1], 0.004);
  // Rigid motion: v = V + W x arm, with W = 3 about z and the arm +-0.002 along y.
  EXPECT_NEAR(s.particles.velocity[2].x, -3.0 * 0.002, 1e-15);
  EXPECT_NEAR(s.particles.velocity[2].z, -0.5, 1e-15);
  // The time step's Rayleigh fraction sees the members (r = 4 mm is the smallest).
  BackendOptions options;
  options.threads = 1;
  auto backend = make_cpu_dem_backend(s, options);
  backend->advance(10);
  EXPECT_EQ(backend->read_clumps().size(), 1u);
}

TEST(ClumpSection, MistakesNameTheKey) {
  const std::string text = clump_scene_text();
  EXPECT_NE(error_of(edit(text, "template: dimer", "template: trimer"))
                .find("clumps.bodies[0].template: no template 'trimer'; defined: dimer"),
            std::string::npos);
  EXPECT_NE(error_of(edit(text, "orientation: [2, 0, 0, 2]", "orientation: [0, 0, 0, 0]"))
                .find("clumps.bodies[0].orientation"),
            std::string::npos);
  EXPECT_NE(error_of(edit(text, "radius: 1.0}", "radius: -1.0}"))
                .find("clumps.templates.dimer.members[0].radius"),
            std::string::npos);
  EXPECT_NE(error_of(edit(text, "      scale: 0.004", "      scael: 0.004")).find("scael"),
            std::string::npos);
  EXPECT_NE(error_of(edit(text, "      material: grain\n      scale", "      material: sand\n      scale"))
                .find("clumps.bodies[0].material"),
            std::string::npos);
}

}  // namespace
}  // namespace touchdown::io::test

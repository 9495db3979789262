// The scene-file loader builds the Scene the file describes.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_text.hpp"
#include "touchdown/stable_time_step.hpp"

namespace touchdown::io::test {
namespace {

TEST(SceneLoader, ReadsMaterialsInFileOrderWithAllProperties) {
  const SceneFile f = load(valid_scene_text());
  ASSERT_EQ(f.scene.materials.size(), 2u);
  EXPECT_EQ(f.scene.materials[0].name, "soil");
  EXPECT_DOUBLE_EQ(f.scene.materials[0].youngs_modulus, 5.0e7);
  EXPECT_DOUBLE_EQ(f.scene.materials[0].poisson_ratio, 0.3);
  EXPECT_DOUBLE_EQ(f.scene.materials[0].density, 2500.0);
  EXPECT_DOUBLE_EQ(f.scene.materials[0].restitution, 0.5);
  EXPECT_DOUBLE_EQ(f.scene.materials[0].friction, 0.5);
  EXPECT_DOUBLE_EQ(f.scene.materials[0].rolling_friction, 0.0);
  EXPECT_EQ(f.scene.materials[0].normal_force_model, NormalForceModel::tension_allowed);
  EXPECT_EQ(f.scene.materials[1].name, "steel");
}

TEST(SceneLoader, RollingModelDefaultsToConstantTorqueAndReadsElasticPlastic) {
  EXPECT_EQ(load(valid_scene_text()).scene.materials[0].rolling_model,
            RollingModel::constant_torque);
  std::string text = valid_scene_text();
  text.replace(text.find("    friction: 0.5"), 17,
               "    friction: 0.5\n    rolling_friction: 0.2\n    rolling_model: elastic_plastic");
  const SceneFile f = load(text);
  EXPECT_EQ(f.scene.materials[0].rolling_model, RollingModel::elastic_plastic);
  EXPECT_EQ(f.scene.materials[1].rolling_model, RollingModel::constant_torque);
}

TEST(SceneLoader, PairOverrideNamesBothMaterialsByIndex) {
  const SceneFile f = load(valid_scene_text());
  ASSERT_EQ(f.scene.pair_overrides.size(), 1u);
  EXPECT_EQ(f.scene.pair_overrides[0].material_a, 0);
  EXPECT_EQ(f.scene.pair_overrides[0].material_b, 1);
  ASSERT_TRUE(f.scene.pair_overrides[0].friction.has_value());
  EXPECT_DOUBLE_EQ(*f.scene.pair_overrides[0].friction, 0.2);
  EXPECT_FALSE(f.scene.pair_overrides[0].restitution.has_value());
}

TEST(SceneLoader, OpenTopBoxBecomesFiveInwardPlanes) {
  const SceneFile f = load(valid_scene_text());
  ASSERT_EQ(f.scene.planes.size(), 5u);
  const char* names[] = {"bin/x_min", "bin/x_max", "bin/y_min", "bin/y_max", "bin/z_min"};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(f.scene.planes[i].name, names[i]);
  // The centre of the box is on the inner side of every plane.
  const Vec3 centre{0.05, 0.05, 0.1};
  for (const Plane& p : f.scene.planes) {
    EXPECT_GT(dot(centre - p.point, p.normal), 0.0) << p.name;
    EXPECT_DOUBLE_EQ(norm(p.normal), 1.0);
    EXPECT_EQ(p.material, 1);
  }
}

TEST(SceneLoader, LatticeThenListInOrder) {
  const SceneFile f = load(valid_scene_text());
  ASSERT_EQ(f.scene.particles.size(), 4u * 4u * 2u + 1u);
  // x runs fastest, then y, then z.
  EXPECT_DOUBLE_EQ(f.scene.particles.position[1].x, 0.03);
  EXPECT_DOUBLE_EQ(f.scene.particles.position[4].y, 0.03);
  EXPECT_DOUBLE_EQ(f.scene.particles.position[16].z, 0.03);
  const std::size_t ball = f.scene.particles.size() - 1;
  EXPECT_DOUBLE_EQ(f.scene.particles.radius[ball], 0.01);
  EXPECT_EQ(f.scene.particles.material[ball], 1);
  EXPECT_DOUBLE_EQ(f.scene.particles.velocity[ball].z, -1.0);
}

TEST(SceneLoader, StepIsTheRequestedFractionOfTheSmallestRayleighStep) {
  const SceneFile f = load(valid_scene_text());
  // The 10 mm steel ball (G = 77 GPa) has a far shorter Rayleigh step than the 5 mm soil spheres.
  const double expected = std::min(rayleigh_time_step(0.005, f.scene.materials[0]),
                                   rayleigh_time_step(0.01, f.scene.materials[1]));
  EXPECT_EQ(expected, rayleigh_time_step(0.01, f.scene.materials[1]));
  EXPECT_DOUBLE_EQ(f.time_step.rayleigh_time_step, expected);
  EXPECT_DOUBLE_EQ(f.scene.time.step, 0.2 * expected);
  ASSERT_TRUE(f.time_step.fraction_of_rayleigh.has_value());
  EXPECT_DOUBLE_EQ(*f.time_step.fraction_of_rayleigh, 0.2);
  EXPECT_DOUBLE_EQ(f.scene.time.end_time, 0.01);
  EXPECT_DOUBLE_EQ(f.scene.gravity.z, -9.81);
}

TEST(SceneLoader, ProbesResolveNegativeParticleIndexAndPlaneName) {
  const SceneFile f = load(valid_scene_text());
  ASSERT_EQ(f.output.probes.size(), 2u);
  EXPECT_EQ(f.output.probes[0].kind, Probe::Kind::particle);
  EXPECT_EQ(f.output.probes[0].particle, 32);
  EXPECT_EQ(f.output.probes[1].kind, Probe::Kind::wall_force);
  EXPECT_EQ(f.output.probes[1].plane, 4);
  EXPECT_DOUBLE_EQ(f.output.frame_interval, 0.002);
  EXPECT_DOUBLE_EQ(f.output.history_interval, 0.0005);
}

TEST(SceneLoader, KeepsTheFileTextForTheRunMetadata) {
  const std::string text = valid_scene_text();
  EXPECT_EQ(load(text).text, text);
}

TEST(SceneLoader, OutputDefaultsToHundredFramesAndThousandRows) {
  std::string text = valid_scene_text();
  text = text.substr(0, text.find("output:"));
  const SceneFile f = load(text);
  EXPECT_DOUBLE_EQ(f.output.frame_interval, 0.01 / 100);
  EXPECT_DOUBLE_EQ(f.output.history_interval, 0.01 / 1000);
  EXPECT_TRUE(f.output.fields.velocity && f.output.fields.force);
  EXPECT_FALSE(f.output.fields.torque);
}

TEST(SceneLoader, InclinedPlaneNormalFromDegrees) {
  const std::string text = R"(schema_version: 1
materials:
  m: {youngs_modulus: 1e7, poisson_ratio: 0.25, density: 1000, restitution: 0.5, friction: 0.4}
planes:
  - {name: slope, point: [0, 0, 0], inclination: 30, azimuth: 90, material: m}
time: {end: 1, step: 1e-4}
)";
  const SceneFile f = load(text);
  ASSERT_EQ(f.scene.planes.size(), 1u);
  // 30 degrees from vertical, leaning towards +y: (0, sin 30, cos 30).
  EXPECT_NEAR(f.scene.planes[0].normal.x, 0.0, 1e-15);
  EXPECT_NEAR(f.scene.planes[0].normal.y, 0.5, 1e-15);
  EXPECT_NEAR(f.scene.planes[0].normal.z, std::sqrt(3.0) / 2, 1e-15);
}

TEST(SceneLoader, TotalStepsRoundsUpAndForgivesRoundOff) {
  Scene s;
  s.time.end_time = 1.0;
  s.time.step = 0.1;  // 1.0 / 0.1 = 10.000000000000002 in binary
  EXPECT_EQ(total_steps(s), 10);
  s.time.step = 0.3;
  EXPECT_EQ(total_steps(s), 4);
}

std::string random_scene(int seed, int count, const char* radius) {
  return std::string(R"(schema_version: 1
materials:
  m: {youngs_modulus: 1e7, poisson_ratio: 0.25, density: 1000, restitution: 0.5, friction: 0.4}
particles:
  - random:
      lower: [0, 0, 0]
      upper: [0.1, 0.1, 0.1]
      count: )") +
         std::to_string(count) + "\n      radius: " + radius +
         "\n      material: m\n      seed: " + std::to_string(seed) +
         "\ntime: {end: 1, step_fraction_of_rayleigh: 0.2}\n";
}

TEST(RandomPacking, SameSeedGivesBitwiseTheSamePacking) {
  const SceneFile a = load(random_scene(7, 300, "{min: 0.003, max: 0.005}"));
  const SceneFile b = load(random_scene(7, 300, "{min: 0.003, max: 0.005}"));
  ASSERT_EQ(a.scene.particles.size(), 300u);
  for (std::size_t i = 0; i < 300; ++i) {
    EXPECT_EQ(a.scene.particles.position[i].x, b.scene.particles.position[i].x);
    EXPECT_EQ(a.scene.particles.position[i].z, b.scene.particles.position[i].z);
    EXPECT_EQ(a.scene.particles.radius[i], b.scene.particles.radius[i]);
  }
  const SceneFile c = load(random_scene(8, 300, "{min: 0.003, max: 0.005}"));
  EXPECT_NE(a.scene.particles.position[0].x, c.scene.particles.position[0].x);
}

TEST(RandomPacking, SpheresNeitherOverlapNorLeaveTheRegion) {
  const SceneFile f = load(random_scene(3, 1000, "{min: 0.002, max: 0.004}"));
  const ParticleArrays& p = f.scene.particles;
  ASSERT_EQ(p.size(), 1000u);
  double smallest = 1.0, largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    smallest = std::min(smallest, p.radius[i]);
    largest = std::max(largest, p.radius[i]);
    for (const double c : {p.position[i].x, p.position[i].y, p.position[i].z}) {
      EXPECT_GE(c - p.radius[i], 0.0);
      EXPECT_LE(c + p.radius[i], 0.1);
    }
    for (std::size_t j = 0; j < i; ++j) {
      ASSERT_GE(norm(p.position[i] - p.position[j]), p.radius[i] + p.radius[j]) << i << " " << j;
    }
  }
  // Radii fill the requested range (1000 uniform draws reach within 1 % of both ends with
  // probability 1 - 2 * 0.99^1000 > 0.9999).
  EXPECT_GE(smallest, 0.002);
  EXPECT_LT(smallest, 0.00202);
  EXPECT_LE(largest, 0.004);
  EXPECT_GT(largest, 0.00398);
}

}  // namespace
}  // namespace touchdown::io::test

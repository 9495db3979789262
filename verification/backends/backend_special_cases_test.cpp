/// The CUDA backend's special paths against the CPU reference (docs/verification/cuda.md): a run
/// that blows up, a scene that overlaps too much at the start, neighbour rows that outgrow their
/// capacity (at the first build and in the middle of a run), and the error without a device.
/// Built once per backend like backend_equivalence_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "backend_targets.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/cuda_backend.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::backend_tests {
namespace {

class SpecialCases : public testing::TestWithParam<Target> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam());
    if (!reason.empty()) GTEST_SKIP() << reason;
  }
  bool exact() const { return GetParam().precision == Precision::double_precision; }
};

/// Four spheres in a column above a floor: the lowest touches the floor, the others fall towards
/// it, 0.25 mm apart (more than the 0.2 mm skin), so rows of one entry at the start grow to three
/// when the column closes up.
Scene falling_column() {
  Scene scene;
  Material m;
  m.name = "column";
  m.youngs_modulus = 5.0e7;
  m.poisson_ratio = 0.3;
  m.density = 2500.0;
  m.restitution = 0.5;
  m.friction = 0.5;
  scene.materials.push_back(m);
  const double r = 1.0e-3;
  for (int k = 0; k < 4; ++k) {
    const double z = r + k * (2.0 * r + 0.25e-3);
    const Vec3 v{0.0, 0.0, k == 0 ? 0.0 : -0.5};
    scene.particles.add({1e-5 * k, 0.0, z}, r, 0, v);
  }
  Plane floor;
  floor.name = "floor";
  floor.normal = {0.0, 0.0, 1.0};
  scene.planes.push_back(floor);
  scene.gravity = {0.0, 0.0, -9.81};
  scene.time.step = 2.0e-6;
  return scene;
}

void expect_same_state(const Backend& tested, const Backend& reference, bool exact,
                       bool on_device) {
  const ParticleSnapshot t = tested.read_particles();
  const ParticleSnapshot r = reference.read_particles();
  // Bitwise for the emulation (the reference's compiler and flags); on the device the issue's
  // 1e-12 (measured: bitwise there too, docs/verification/cuda.md).
  const double double_bound = on_device ? 1e-12 : 0.0;
  // Double precision reproduces the reference bitwise (backend_equivalence_test.cpp). Mixed
  // precision: positions to 1e-6 (measured 1e-8 .. 1e-7); the velocities of a column coming to
  // rest after impacts are small differences of float-rounded values (measured 1.7e-3 relative
  // of a near-zero norm), so they are compared in double only.
  EXPECT_LE(relative_difference(t.particles.position, r.particles.position),
            exact ? double_bound : 1e-6);
  if (exact) {
    EXPECT_LE(relative_difference(t.particles.velocity, r.particles.velocity), double_bound);
    EXPECT_LE(relative_difference(t.force, r.force), double_bound);
  }
}

TEST_P(SpecialCases, NeighbourCapacityGrowsAtTheFirstBuild) {
  BedOptions o;
  o.seed = 5;
  o.cells[0] = o.cells[1] = o.cells[2] = 6;
  const Scene scene = make_bed(o);
  Target target = GetParam();
  target.tuning.initial_capacity = 2;  // every row of the bed has about 6 entries
  auto tested = make_target(target, scene);
  EXPECT_GE(cuda_backend_neighbour_capacity(*tested), 6);
  auto reference = make_cpu_dem_backend(scene, {});
  tested->advance(40);
  reference->advance(40);
  expect_same_state(*tested, *reference, exact(), GetParam().on_device);
}

TEST_P(SpecialCases, NeighbourCapacityGrowsDuringARun) {
  const Scene scene = falling_column();
  Target target = GetParam();
  target.tuning.initial_capacity = 1;
  target.tuning.capacity_margin = 0;
  auto tested = make_target(target, scene);
  auto reference = make_cpu_dem_backend(scene, {});
  ASSERT_EQ(cuda_backend_neighbour_capacity(*tested), 1) << "the start fits in one slot";
  std::int64_t most_contacts = 0;
  for (int chunk = 0; chunk < 40; ++chunk) {
    tested->advance(25);
    reference->advance(25);
    const std::int64_t contacts = reference->contact_statistics().particle_contacts;
    most_contacts = std::max(most_contacts, contacts);
    EXPECT_EQ(tested->contact_statistics().particle_contacts, contacts) << "after chunk " << chunk;
  }
  // The column closed up (sphere contacts appeared), so the rows outgrew their one slot.
  EXPECT_GE(most_contacts, 1);
  EXPECT_GE(cuda_backend_neighbour_capacity(*tested), 2);
  expect_same_state(*tested, *reference, exact(), GetParam().on_device);
}

TEST_P(SpecialCases, BlowUpIsDiagnosedLikeTheReference) {
  // A time step far above the stable one: the overlaps run away within a few steps.
  BedOptions o;
  o.seed = 9;
  o.cells[0] = o.cells[1] = o.cells[2] = 4;
  o.time_step = 6.0e-5;  // 1.6 Rayleigh steps: the overlaps run away within some steps
  o.speed = 1.0;
  const Scene scene = make_bed(o);
  auto tested = make_target(GetParam(), scene);
  auto reference = make_cpu_dem_backend(scene, {});
  BlowUpDiagnosis expected;
  try {
    reference->advance(500);
    FAIL() << "the reference did not blow up";
  } catch (const SimulationBlowUpError& e) {
    expected = e.diagnosis();
  }
  try {
    tested->advance(500);
    FAIL() << "the backend did not blow up";
  } catch (const SimulationBlowUpError& e) {
    const BlowUpDiagnosis& d = e.diagnosis();
    std::printf("  %s\n", e.what());
    EXPECT_GT(d.time_step, d.stable_time_step);
    EXPECT_GT(d.rayleigh_time_step, 0.0);
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos);
    if (exact()) {
      // Bitwise the same trajectory: the same step, particle, partner and estimates.
      EXPECT_EQ(d.step, expected.step);
      EXPECT_EQ(d.particle, expected.particle);
      EXPECT_EQ(d.partner, expected.partner);
      EXPECT_EQ(d.what, expected.what);
      EXPECT_DOUBLE_EQ(d.rayleigh_time_step, expected.rayleigh_time_step);
      EXPECT_DOUBLE_EQ(d.contact_time_step, expected.contact_time_step);
      EXPECT_EQ(tested->step_count(), reference->step_count());
    }
  }
  // A stopped run stays stopped, with the same message.
  EXPECT_THROW(tested->advance(1), Error);
}

TEST_P(SpecialCases, InitialOverlapBeyondTheSafetyFractionIsRejected) {
  BedOptions o;
  o.cells[0] = o.cells[1] = o.cells[2] = 4;
  o.spacing_over_diameter = 0.7;  // overlaps of 0.6 of the radius
  const Scene scene = make_bed(o);
  EXPECT_THROW(make_cpu_dem_backend(scene, {}), InvalidSceneError);
  try {
    make_target(GetParam(), scene);
    FAIL() << "accepted";
  } catch (const InvalidSceneError& e) {
    std::printf("  %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("at the start"), std::string::npos);
  }
}

TEST_P(SpecialCases, InvalidSceneNamesTheKey) {
  Scene scene = falling_column();
  scene.particles.radius[2] = -1.0;
  try {
    make_target(GetParam(), scene);
    FAIL() << "accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("particles.radius[2]"), std::string::npos) << e.what();
  }
}

TEST_P(SpecialCases, ScenesWithUnsupportedFeaturesAreRejectedByName) {
  Scene scene = falling_column();
  scene.meshes.push_back(TriangleMesh{});
  try {
    make_target(GetParam(), scene);
    FAIL() << "a scene with a mesh wall was accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("meshes"), std::string::npos) << e.what();
  }
}

TEST(CudaBackendAvailability, WithoutADeviceTheFactoryThrowsWithTheReason) {
  if (cuda_backend_usable()) GTEST_SKIP() << "a CUDA device is usable here";
  const std::string reason = cuda_backend_unavailable_reason();
  EXPECT_FALSE(reason.empty());
  EXPECT_THROW(make_cuda_backend(falling_column(), {}), BackendUnavailableError);
  std::printf("  %s\n", reason.c_str());
}

std::string target_name(const testing::TestParamInfo<Target>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Targets, SpecialCases, testing::ValuesIn(targets_of_this_build()),
                         target_name);

}  // namespace
}  // namespace touchdown::backend_tests

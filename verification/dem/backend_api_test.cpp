/// What the backend interface promises beyond the physics: reading the state or the energies
/// changes nothing, the plane forces balance the weight of a resting bed, the statistics
/// count, the memory is accounted, and make_backend gives the CPU reference.

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "dem_test_support.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/reference_cpu/cpu_dem_memory.hpp"
#if TOUCHDOWN_TEST_FACTORY
#include "touchdown/backend.hpp"
#endif

namespace touchdown::verification {
namespace {

/// A stack of 4 spheres dropped onto a floor with damping and friction; `jitter` offsets them
/// sideways so that the stack topples (a straight one stays straight by symmetry).
Scene stack(double jitter = 0.0002) {
  Scene scene;
  scene.materials.push_back(make_material(1.0e7, 0.3, 2500.0, 0.3, 0.5));
  const double r = 0.005;
  for (int k = 0; k < 4; ++k) {
    scene.particles.add({jitter * k, 0.0, r + 2.05 * r * k}, r, 0, {jitter * 50.0, 0.0, 0.0});
  }
  Plane floor;
  floor.name = "floor";
  floor.normal = {0.0, 0.0, 1.0};
  scene.planes.push_back(floor);
  scene.gravity = {0.0, 0.0, -9.81};
  scene.time.step = 5e-6;
  return scene;
}

TEST(BackendApi, ReadingStateAndEnergiesChangesNothing) {
  auto quiet = make_cpu_dem_backend(stack(), {});
  auto curious = make_cpu_dem_backend(stack(), {});
  quiet->advance(3000);
  for (int k = 0; k < 3000; ++k) {
    curious->advance(1);
    (void)curious->energies();
    (void)curious->read_particles();
    (void)curious->plane_forces();
    (void)curious->contact_statistics();
  }
  const ParticleSnapshot a = quiet->read_particles();
  const ParticleSnapshot b = curious->read_particles();
  for (std::size_t i = 0; i < a.force.size(); ++i) {
    EXPECT_EQ(a.particles.position[i].z, b.particles.position[i].z);
    EXPECT_EQ(a.particles.velocity[i].x, b.particles.velocity[i].x);
    EXPECT_EQ(a.force[i].z, b.force[i].z);
  }
  EXPECT_EQ(quiet->energies().friction_work, curious->energies().friction_work);
  EXPECT_EQ(quiet->energies().normal_damping_work, curious->energies().normal_damping_work);
  EXPECT_EQ(quiet->time(), curious->time());
  EXPECT_EQ(quiet->step_count(), 3000);
}

TEST(BackendApi, PlaneForceBalancesTheWeightOfARestingStack) {
  const Scene scene = stack(0.0);
  auto backend = make_cpu_dem_backend(scene, {});
  backend->advance(100000);  // 0.5 s: the damped stack is at rest
  const double weight = 4.0 * sphere_mass(0.005, 2500.0) * 9.81;
  const Vec3 f = backend->plane_forces()[0];
  // The particles push the floor down with their weight; the residual oscillation of the
  // damped stack after 0.5 s is below 1e-6 of it.
  EXPECT_NEAR(f.z / -weight, 1.0, 1e-6);
  EXPECT_NEAR(f.x, 0.0, 1e-6 * weight);
  const ContactStatistics s = backend->contact_statistics();
  EXPECT_EQ(s.wall_contacts, 1);
  EXPECT_EQ(s.particle_contacts, 3);
  EXPECT_GT(s.max_overlap_fraction, 0.0);
  EXPECT_LT(s.max_overlap_fraction, 0.01);
}

TEST(BackendApi, ForcedRebuildsAreCounted) {
  Scene scene = stack();
  scene.neighbours.forced_rebuild_interval = 10;
  scene.neighbours.skin = 0.01;  // never exhausted here
  auto backend = make_cpu_dem_backend(scene, {});
  backend->advance(1000);
  EXPECT_EQ(backend->contact_statistics().neighbour_rebuilds, 100);
}


TEST(BackendApi, MemoryUsageListsTheArrays) {
  auto backend = make_cpu_dem_backend(stack(), {});
  const MemoryUsage m = cpu_dem_memory_usage(*backend);
  EXPECT_GT(m.total_bytes(), 4u * (15u * sizeof(double)));  // at least the particle state
  EXPECT_GE(m.arrays.size(), 5u);
  EXPECT_THROW(cpu_dem_memory_usage(MinimalBackend{}), std::invalid_argument);
}

#if TOUCHDOWN_TEST_FACTORY
TEST(BackendApi, MakeBackendGivesTheCpuReference) {
  EXPECT_TRUE(backend_available(BackendKind::cpu));
  auto backend = make_backend(BackendKind::cpu, stack());
  EXPECT_EQ(backend->name(), "cpu-reference");
  backend->advance(10);
  EXPECT_EQ(backend->step_count(), 10);
}
#endif

}  // namespace
}  // namespace touchdown::verification

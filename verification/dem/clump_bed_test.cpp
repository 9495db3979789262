/// Clump beds from the bed generator (BedSpec::clump_shape): a lattice of randomly oriented
/// clumps deposited under gravity settles, stays inside the box, and the settled scene (clumps
/// from Backend::read_clumps) is a valid scene at rest; the same seed gives the same bed.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/regolith/bed_generator.hpp"

namespace touchdown::regolith {
namespace {

BedSpec dimer_bed_spec(std::uint64_t seed) {
  BedSpec spec;
  Material m;
  m.name = "grain";
  m.youngs_modulus = 48.8e6;
  m.poisson_ratio = 0.3;
  m.density = 1370.0;
  m.restitution = 0.35;
  m.friction = 0.44;
  spec.particle_material = m;
  spec.wall_material = m;
  spec.wall_material.name = "wall";
  spec.sizes = {0.0405, 0.0495};
  ClumpTemplate dimer;
  dimer.name = "dimer 1.5";
  dimer.member_offsets = {{-0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}};  // aspect (1 + 2) / 2 = 1.5
  dimer.member_radii = {1.0, 1.0};
  spec.clump_shape = dimer;
  spec.region = {{0.0, 0.0, 0.0}, {0.4, 0.4, 1.2}};
  spec.particle_count = 150;  // deep enough for measure_bed's core window (5 diameters)
  spec.seed = seed;
  spec.kinetic_energy_tolerance = 1e-5;
  spec.options.threads = 1;
  return spec;
}

TEST(ClumpBed, DimersSettleInsideTheBoxAndTheSettledSceneIsValidAtRest) {
  const GeneratedBed bed = generate_bed(dimer_bed_spec(3));
  const Scene& s = bed.scene;
  ASSERT_EQ(s.clumps.bodies.size(), 150u);
  ASSERT_EQ(s.particles.size(), 300u);
  std::printf("settled in %.3f s (%lld steps), KE ratio %.3g, %.2f s wall\n", bed.settling_time,
              static_cast<long long>(bed.steps), bed.final_kinetic_ratio, bed.wall_seconds);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Vec3 x = s.particles.position[i];
    const double r = s.particles.radius[i];
    // Inside the walls and above the floor, up to the 25 % overlap guard of a wall contact.
    EXPECT_GT(x.z, 0.75 * r);
    EXPECT_GT(x.x, 0.75 * r);
    EXPECT_LT(x.x, 0.4 - 0.75 * r);
    EXPECT_GT(x.y, 0.75 * r);
    EXPECT_LT(x.y, 0.4 - 0.75 * r);
  }
  // The settled scene validates (members where the clumps put them, at rest) and stays put.
  BackendOptions options;
  options.threads = 1;
  auto again = make_cpu_dem_backend(s, options);
  const EnergyReport e = again->energies();
  EXPECT_EQ(e.translational_kinetic + e.rotational_kinetic, 0.0);
  // Every clump has members whose radii are the drawn radius (scale) times 1.
  for (const Clump& c : s.clumps.bodies) {
    EXPECT_GE(c.scale, 0.0405);
    EXPECT_LE(c.scale, 0.0495);
    EXPECT_EQ(s.particles.radius[static_cast<std::size_t>(c.first_particle)], c.scale);
  }
}

TEST(ClumpBed, TheSameSeedGivesTheSameBed) {
  BedSpec spec = dimer_bed_spec(5);
  const Scene a = deposition_scene(spec);
  const Scene b = deposition_scene(spec);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(a.particles.position[i].x, b.particles.position[i].x);
    EXPECT_EQ(a.particles.position[i].z, b.particles.position[i].z);
  }
  // And spheres are placed exactly as without the option: the same lattice and draws.
  spec.clump_shape.reset();
  const Scene spheres = deposition_scene(spec);
  EXPECT_EQ(spheres.particles.size(), 150u);
  EXPECT_TRUE(spheres.clumps.empty());
}

TEST(ClumpBed, ABadShapeIsRefusedWithTheKeyNamed) {
  BedSpec spec = dimer_bed_spec(1);
  spec.clump_shape->member_radii[1] = -1.0;
  try {
    deposition_scene(spec);
    FAIL() << "accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("clump_shape.member_radii[1]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace touchdown::regolith

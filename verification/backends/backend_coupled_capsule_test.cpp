/// The coupled solver's struts with the soil on the GPU (docs/verification/cuda.md, "Coupled
/// solver"): coupling::CoupledSimulation with a rigid strut body (CouplingOptions::capsules,
/// set_capsule_motion and capsule_contacts every step) and BackendKind::cuda against the same
/// simulation with the CPU reference. Device only (BackendKind::cuda needs a GPU; label gpu): the
/// emulated kernels are checked against the reference by backend_capsule_test. Without a device
/// only the reference run's sanity (the strut lands) is checked, then the test is skipped.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "backend_targets.hpp"
#include "touchdown/coupling/coupled_simulation.hpp"
#include "touchdown/cuda_backend.hpp"

namespace touchdown::backend_tests {
namespace {

/// A 0.5 g steel strut (two capsules of tube radius 1 mm, 12 mm long, bent by 0.3 mm at the
/// shared node) on one body, its lowest point 10 um above a bed of 1 mm spheres (periodic in x and
/// y, a floor), falling at 0.4 m/s and turning slowly (the wall velocity's w x r part and the
/// capsules' own rotation in the rolling resistance).
struct StrutScene {
  Scene soil;
  mbd::MultibodyDescription bodies;
  coupling::CouplingOptions options;
};

StrutScene make_strut_scene() {
  BedOptions bed;
  bed.seed = 77;
  bed.periodic[2] = false;
  bed.cells[0] = bed.cells[1] = 10;
  bed.cells[2] = 4;
  bed.gravity = {0.0, 0.0, -9.81};
  bed.rolling_friction = 0.05;
  StrutScene s;
  s.soil = make_bed(bed);
  std::erase_if(s.soil.planes, [](const Plane& p) { return p.name == "high z"; });
  const double spacing = 2.0 * bed.radius * bed.spacing_over_diameter;
  const double top = (bed.cells[2] - 0.5) * spacing + bed.radius;  // of the highest spheres
  const double centre = 0.5 * bed.cells[0] * spacing;
  mbd::RigidBody b;
  b.name = "strut";
  b.mass = 5.0e-4;
  const double length = 12.0e-3;
  b.inertia = {1e-10, b.mass * length * length / 12.0, b.mass * length * length / 12.0, 0, 0, 0};
  b.position = {centre, centre, top + 1.0e-5 + 1.0e-3};  // the shared node's axis point
  b.velocity = {0.0, 0.0, -0.4};
  b.angular_velocity = {2.0, 0.5, 0.3};
  s.bodies.bodies.push_back(b);
  coupling::BodyCapsuleChain chain;
  chain.name = "strut";
  chain.body = 0;
  chain.material = static_cast<int>(s.soil.materials.size()) - 1;  // the wall material
  chain.body_nodes = {{-6.0e-3, 0.0, 0.3e-3}, {0.0, 0.0, 0.0}, {6.0e-3, 0.0, 0.25e-3}};
  chain.radii = {1.0e-3, 1.0e-3};
  s.options.capsules = {chain};
  return s;
}

TEST(CoupledSolverOnTheDevice, StrutLandingMatchesTheReferenceSoil) {
  const StrutScene s = make_strut_scene();
  BackendOptions serial;
  serial.threads = 1;
  coupling::CoupledSimulation cpu(s.soil, s.bodies, {}, {}, s.options, BackendKind::cpu, serial);
  const bool device = cuda_backend_usable();
  std::unique_ptr<coupling::CoupledSimulation> gpu;
  if (device) {
    gpu = std::make_unique<coupling::CoupledSimulation>(s.soil, s.bodies,
                                                        std::vector<coupling::BodyMesh>{},
                                                        std::vector<coupling::FlexibleStructureDescription>{},
                                                        s.options, BackendKind::cuda, BackendOptions{});
  }
  std::size_t most = 0;
  double peak = 0.0;
  for (int step = 0; step < 400; ++step) {
    cpu.advance(1);
    most = std::max(most, cpu.capsule_contact_count(0));
    peak = std::max(peak, cpu.soil_loads()[0].force.z);
    if (device) gpu->advance(1);
  }
  std::printf("  400 coupled steps (reference): up to %zu capsule contacts, peak soil force "
              "%.4e N\n",
              most, peak);
  EXPECT_GT(most, 2u) << "the strut did not land";
  if (!device) GTEST_SKIP() << cuda_backend_unavailable_reason();
  const mbd::BodyState a = cpu.bodies().body_state(0);
  const mbd::BodyState b = gpu->bodies().body_state(0);
  const double position = norm(b.position - a.position) / norm(a.position);
  const double velocity = norm(b.velocity - a.velocity) / norm(a.velocity);
  const double spin = norm(b.angular_velocity - a.angular_velocity) / norm(a.angular_velocity);
  const double force = norm(gpu->soil_loads()[0].force - cpu.soil_loads()[0].force) /
                       std::max(1e-30, norm(cpu.soil_loads()[0].force));
  const ParticleSnapshot pc = cpu.soil().read_particles();
  const ParticleSnapshot pg = gpu->soil().read_particles();
  const double particles = relative_difference(pg.particles.velocity, pc.particles.velocity);
  std::printf("  strut position %.3e, velocity %.3e, angular velocity %.3e, soil load %.3e, "
              "particle velocities %.3e (relative)\n",
              position, velocity, spin, force, particles);
  // Double precision on the device reproduces the reference's soil bitwise (backend_capsule
  // test); the body is integrated on the host by the same code: the pad landing's 1e-12.
  EXPECT_LE(position, 1e-12);
  EXPECT_LE(velocity, 1e-12);
  EXPECT_LE(spin, 1e-12);
  EXPECT_LE(force, 1e-12);
  EXPECT_LE(particles, 1e-12);
}

}  // namespace
}  // namespace touchdown::backend_tests

/// Rigid clumps against the walls a landing puts around them (docs/theory/dem.md "Clumps",
/// docs/theory/boundaries.md, docs/verification/clumps.md): an absorbing (Lysmer) plane, whose
/// dashpots and static reaction act on members and must reach the clump and the energy ledger; a
/// moving dish of triangles (the footpad's shape) and a moving capsule chain (the struts), whose
/// reported contact forces must be the forces the clump received, with the work of the moving
/// wall in the ledger. CPU reference.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "dem_test_support.hpp"
#include "touchdown/clump_pose.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/reference_cpu/clump_state.hpp"

namespace touchdown::verification {
namespace {

constexpr double kDensity = 2500.0;

ClumpTemplate dimer(double radius, double half_spacing) {
  ClumpTemplate t;
  t.name = "dimer";
  t.member_offsets = {{-half_spacing, 0.0, 0.0}, {half_spacing, 0.0, 0.0}};
  t.member_radii = {radius, radius};
  return t;
}

std::unique_ptr<Backend> cpu(const Scene& scene) {
  BackendOptions options;
  options.threads = 1;
  return make_cpu_dem_backend(scene, options);
}

ClumpState clump_state(const Backend& b) { return cpu_dem_clump_states(b)[0]; }

/// E_mech + dissipated - work by the walls: constant for exact books.
double books(const EnergyReport& e) {
  return e.mechanical() + e.dissipated() - e.work_by_moving_walls;
}

// ---------------------------------------------------------------------------------------------
// Absorbing plane

constexpr double kR = 0.05;            // member radius, m
constexpr double kPWave = 100.0;       // c_p, m/s (given: an unbonded scene has no estimate)
constexpr double kSWave = 50.0;        // c_s, m/s
constexpr double kDropSpeed = 0.1;     // m/s, into the plane

/// A dimer (members r, centres r apart: aspect 1.5) moving down at kDropSpeed onto the absorbing
/// floor z = 0, no gravity, bulk density computed (the box bounding the members). Turned about y
/// by `tilt`: 0 lies flat with both members touching the floor; at 30 deg only the lower member
/// is within the capture gap (the upper one is 0.5 r above it).
Scene dimer_on_absorbing_floor(double tilt, double time_step) {
  Scene s;
  s.materials.push_back(make_material(1.0e7, 0.3, kDensity, 0.5, 0.5));
  s.time.step = time_step;
  Plane floor;
  floor.name = "floor";
  floor.normal = {0.0, 0.0, 1.0};
  s.planes.push_back(floor);
  s.absorbing_boundary.planes = {0};
  s.absorbing_boundary.p_wave_speed = kPWave;
  s.absorbing_boundary.s_wave_speed = kSWave;
  s.clumps.templates.push_back(dimer(kR, 0.5 * kR));
  Clump c;
  c.orientation = axis_angle({0.0, 1.0, 0.0}, tilt);
  c.position = {0.0, 0.0, kR + 0.5 * kR * std::sin(tilt)};
  c.velocity = {0.0, 0.0, -kDropSpeed};
  append_clump(s, c, 0);
  return s;
}

TEST(ClumpOnAbsorbingPlane, AFlatDimerDecaysAtTheRateOfItsBoundaryAreaAndTheLedgerCloses) {
  // Both members are boundary particles; the plane's Hertz contact is replaced by the dashpots,
  // so the clump only feels -c v. The covered face is the dimer's 3r x 2r footprint and the bulk
  // density the clump's mass over its 3r x 2r x 2r bounding box, so the summed normal coefficient
  // is 6 r^2 (M / 12 r^3) c_p = M c_p / (2 r): lambda = c_p / (2 r) = 1000 1/s, whatever the
  // mass. (The members' masses counted as the clump's each would give twice that.)
  const double lambda = kPWave / (2.0 * kR);
  const double duration = 2.0 / lambda;
  std::vector<double> continuum_error, closure;
  for (double dt : {1e-5, 5e-6}) {
    auto b = cpu(dimer_on_absorbing_floor(0.0, dt));
    const EnergyReport e0 = b->energies();
    const auto steps = static_cast<int>(std::lround(duration / dt));
    b->advance(steps);
    const ClumpState c = clump_state(*b);
    const EnergyReport e = b->energies();
    // The scheme's own answer: the force of step n acts on the half-step velocity, so
    // v_{n+1/2} = (1 - lambda dt) v_{n-1/2} after the first half kick, and
    // v_N = v_0 (1 - lambda h)^2 (1 - lambda dt)^(N-1), h = dt / 2.
    const double h = 0.5 * dt;
    const double discrete = -kDropSpeed * (1.0 - lambda * h) * (1.0 - lambda * h) *
                            std::pow(1.0 - lambda * dt, steps - 1);
    const double exact = -kDropSpeed * std::exp(-lambda * duration);
    // Rounding over a few hundred steps of a geometric sequence: bound 1e-12 relative.
    EXPECT_NEAR(c.velocity.z, discrete, 1e-12 * std::fabs(discrete)) << "dt " << dt;
    EXPECT_NEAR(c.velocity.x, 0.0, 1e-15);
    EXPECT_NEAR(norm(c.angular_velocity), 0.0, 1e-12);  // symmetric: no torque
    continuum_error.push_back(std::fabs(c.velocity.z / exact - 1.0));
    const double ke0 = e0.translational_kinetic + e0.rotational_kinetic;
    closure.push_back(std::fabs(books(e) - books(e0)) / ke0);
    std::printf("dt %.1e: v %.9e (exact %.9e), absorbed %.6e of KE0 %.6e J, closure %.3e\n", dt,
                c.velocity.z, exact, e.boundary_damping_work, ke0, closure.back());
    // Nearly all of it was absorbed (exp(-4) of KE0 remains), all of it by the boundary.
    EXPECT_GT(e.boundary_damping_work, 0.95 * ke0);
    EXPECT_EQ(e.normal_damping_work + e.friction_work, 0.0);
  }
  // First order in dt, as any damper in this integrator (docs/theory/dem.md, "Integrator"): the
  // relative error is lambda^2 dt t / 2 to leading order (1 % and 0.5 % here); ratio 2 +- 0.1.
  EXPECT_NEAR(continuum_error[0] / continuum_error[1], 2.0, 0.1);
  EXPECT_NEAR(continuum_error[0], 0.5 * lambda * lambda * 1e-5 * duration, 0.1 * continuum_error[0]);
  // The trapezoid of full-step powers against the discrete kinetic energy: second order, and
  // small (measured 2.5e-5 and 6.3e-6); bound 1e-4, order 2 +- 0.2.
  EXPECT_LT(closure[0], 1e-4);
  EXPECT_NEAR(std::log2(closure[0] / closure[1]), 2.0, 0.2);
}

TEST(ClumpOnAbsorbingPlane, ATiltedDimerIsTurnedByItsOneBoundaryMemberWithTheImpulseAndLedgerExact) {
  // Only the lower member is on the boundary: its dashpot acts off the centre, so the clump turns.
  // The force on the plane (Backend::plane_forces) is minus what the member received: its
  // trapezoid over the steps is exactly the clump's momentum change (the kicks' own sum).
  const double dt = 1e-5;
  auto b = cpu(dimer_on_absorbing_floor(M_PI / 6.0, dt));
  const ClumpState s0 = clump_state(*b);
  const EnergyReport e0 = b->energies();
  Vec3 impulse = (-0.5 * dt) * b->plane_forces()[0];
  const int steps = 400;
  for (int n = 1; n <= steps; ++n) {
    b->advance(1);
    const Vec3 f = b->plane_forces()[0];
    impulse += (n == steps ? -0.5 * dt : -dt) * f;
  }
  const ClumpState s = clump_state(*b);
  const EnergyReport e = b->energies();
  const Vec3 momentum_change = s.mass * (s.velocity - s0.velocity);
  const double ke0 = e0.translational_kinetic + e0.rotational_kinetic;
  std::printf("momentum change (%.6e, %.6e, %.6e), impulse (%.6e, %.6e, %.6e); spin %.4e rad/s; "
              "absorbed %.4e of %.4e J, closure %.3e\n",
              momentum_change.x, momentum_change.y, momentum_change.z, impulse.x, impulse.y,
              impulse.z, norm(s.angular_velocity), e.boundary_damping_work, ke0,
              (books(e) - books(e0)) / ke0);
  // Rounding of 400 sums: bound 1e-11 of the momentum.
  EXPECT_LT(norm(momentum_change - impulse), 1e-11 * s.mass * kDropSpeed);
  EXPECT_GT(norm(s.angular_velocity), 0.1);  // turned: measured 0.85 rad/s (a flat one: 0)
  EXPECT_GT(e.boundary_damping_work, 0.3 * ke0);
  // The dashpot's power at the member's rigid velocity, booked with the rotation: the same
  // second-order trapezoid as the flat case (measured 9.7e-6); bound 1e-4.
  EXPECT_LT(std::fabs(books(e) - books(e0)) / ke0, 1e-4);
}

// ---------------------------------------------------------------------------------------------
// Moving walls: a footpad-shaped dish of triangles and a strut-like capsule chain

constexpr double kMemberRadius = 0.02;  // m
constexpr double kWallSpeed = 1.0;      // m/s, the wall moving down
constexpr double kGrainSpeed = 1.0;     // m/s, the grain moving up

/// A conical dish with the footpad's size (0.45 m across, 0.10 m deep: lander_description.hpp),
/// apex down at z = 0 on the axis, a fan of 12 triangles; shifted by `offset`.
std::vector<Vec3> dish_vertices(Vec3 offset) {
  std::vector<Vec3> v{offset};
  for (int k = 0; k < 12; ++k) {
    const double a = M_PI * k / 6.0;
    v.push_back(offset + Vec3{0.225 * std::cos(a), 0.225 * std::sin(a), 0.10});
  }
  return v;
}

/// The cone's slope dz/drho.
constexpr double kDishSlope = 0.10 / 0.225;

/// A two-element chain along x at z = 0 (nodes at x = -0.2, 0, 0.2), tube radius 0.03 m, shifted
/// by `offset`.
std::vector<Vec3> chain_nodes(Vec3 offset) {
  return {offset + Vec3{-0.2, 0.0, 0.0}, offset, offset + Vec3{0.2, 0.0, 0.0}};
}

enum class Wall { dish, capsule };
enum class Grain { dimer, one_member_clump, sphere };

/// The grain 5 mm (surface to surface) below the wall, moving up at kGrainSpeed with a spin; the
/// wall descends at kWallSpeed. No gravity. A tilted dimer under the dish's slope, or a
/// one-member clump / a sphere there (for the equivalence).
Scene grain_under_wall(Wall wall, Grain grain) {
  Scene s;
  s.materials.push_back(make_material(1.0e7, 0.3, kDensity, 0.4, 0.4));
  s.materials.push_back(make_material(2.0e11, 0.3, 7860.0, 0.4, 0.3));  // steel
  s.time.step = 1e-5;
  const double r = kMemberRadius;
  const double gap = 0.005;
  Vec3 centre;  // of the grain (the dimer's template origin)
  if (wall == Wall::dish) {
    TriangleMesh dish;
    dish.name = "footpad dish";
    dish.vertices = dish_vertices({});
    for (int k = 0; k < 12; ++k) dish.triangles.push_back({0, 1 + k, 1 + (k + 1) % 12});
    dish.material = 1;
    dish.vertex_velocities.assign(dish.vertices.size(), Vec3{0.0, 0.0, -kWallSpeed});
    s.meshes.push_back(dish);
    // The inner member at rho = 0.04 m, on the edge at azimuth 0 between two faces (slope
    // k there); its distance to the cone (k rho - z) / sqrt(1 + k^2) is r + gap.
    const double rho = 0.04 + r * 0.5;
    centre = {rho, 0.003, kDishSlope * 0.04 - std::sqrt(1.0 + kDishSlope * kDishSlope) * (r + gap)};
  } else {
    CapsuleChain chain;
    chain.name = "strut";
    chain.nodes = chain_nodes({});
    chain.segments = {{0, 1}, {1, 2}};
    chain.radii = {0.03, 0.03};
    chain.material = 1;
    chain.node_velocities.assign(3, Vec3{0.0, 0.0, -kWallSpeed});
    chain.node_angular_velocities.assign(3, Vec3{});
    s.capsules.push_back(chain);
    // Under the middle node, a little to one side: the grain meets both elements' ends there.
    centre = {0.012, 0.015, -(0.03 + r + gap)};
  }
  const Vec3 velocity{0.05, -0.02, kGrainSpeed};
  const Vec3 spin{3.0, -5.0, 2.0};
  if (grain == Grain::sphere) {
    s.particles.add(centre, r, 0, velocity, spin);
    return s;
  }
  Clump c;
  c.velocity = velocity;
  c.angular_velocity = spin;
  if (grain == Grain::dimer) {
    s.clumps.templates.push_back(dimer(r, 0.5 * r));
    c.orientation = normalised({0.95, 0.1, -0.2, 0.15});
    c.position = centre - Vec3{0.0, 0.0, 0.006};  // clear of the wall at any of its members
  } else {
    ClumpTemplate single;
    single.name = "one sphere";
    single.member_offsets = {{0.0, 0.0, 0.0}};
    single.member_radii = {r};
    s.clumps.templates.push_back(single);
    c.position = centre;
  }
  append_clump(s, c, 0);
  return s;
}

/// The wall's state at time t (it moves rigidly down at kWallSpeed).
void move_wall(Backend& b, Wall wall, double t) {
  const Vec3 offset{0.0, 0.0, -kWallSpeed * t};
  if (wall == Wall::dish) {
    const std::vector<Vec3> v = dish_vertices(offset);
    b.set_mesh_motion(0, v, std::vector<Vec3>(v.size(), Vec3{0.0, 0.0, -kWallSpeed}));
  } else {
    const std::vector<Vec3> n = chain_nodes(offset);
    b.set_capsule_motion(0, n, std::vector<Vec3>(n.size(), Vec3{0.0, 0.0, -kWallSpeed}),
                         std::vector<Vec3>(n.size(), Vec3{}));
  }
}

/// The summed force on the wall from its reported contacts, and how many there are.
Vec3 wall_force(const Backend& b, Wall wall, int& contacts) {
  Vec3 f;
  contacts = 0;
  if (wall == Wall::dish) {
    for (const MeshContactForce& c : b.mesh_contacts()) {
      f += c.force;
      ++contacts;
    }
  } else {
    for (const CapsuleContactForce& c : b.capsule_contacts()) {
      f += c.force;
      ++contacts;
    }
  }
  return f;
}

struct WallRun {
  Vec3 momentum_change;  ///< M (V_end - V_0) of the grain (the clump's centre)
  Vec3 impulse;          ///< minus the trapezoid of the reported wall forces
  double closure = 0.0;  ///< ledger change / the grain's initial kinetic energy
  double kinetic_start = 0.0;
  double wall_work = 0.0;
  int max_contacts = 0;
  std::vector<Vec3> positions;  ///< the grain's centre every 50 steps (for the equivalence)
  std::vector<Vec3> velocities;
};

WallRun run_against_wall(Wall wall, Grain grain, int steps) {
  const Scene scene = grain_under_wall(wall, grain);
  auto b = cpu(scene);
  const double dt = scene.time.step;
  const bool clump = grain != Grain::sphere;
  const auto centre = [&](Vec3& x, Vec3& v, double& m) {
    if (clump) {
      const ClumpState c = clump_state(*b);
      x = c.centre_of_mass;
      v = c.velocity;
      m = c.mass;
    } else {
      const ParticleSnapshot p = b->read_particles();
      x = p.particles.position[0];
      v = p.particles.velocity[0];
      m = kDensity * (4.0 / 3.0) * M_PI * std::pow(kMemberRadius, 3);
    }
  };
  WallRun out;
  Vec3 x0, v0;
  double mass = 0.0;
  centre(x0, v0, mass);
  const EnergyReport e0 = b->energies();
  int contacts = 0;
  out.impulse = (-0.5 * dt) * wall_force(*b, wall, contacts);
  for (int n = 1; n <= steps; ++n) {
    move_wall(*b, wall, n * dt);  // the state of t_{n+1} before the step (set_mesh_motion)
    b->advance(1);
    out.impulse += (n == steps ? -0.5 * dt : -dt) * wall_force(*b, wall, contacts);
    out.max_contacts = std::max(out.max_contacts, contacts);
    if (n % 50 == 0) {
      Vec3 x, v;
      double m = 0.0;
      centre(x, v, m);
      out.positions.push_back(x);
      out.velocities.push_back(v);
    }
  }
  Vec3 x, v;
  centre(x, v, mass);
  out.momentum_change = mass * (v - v0);
  const EnergyReport e = b->energies();
  out.kinetic_start = e0.translational_kinetic + e0.rotational_kinetic;
  out.closure = (books(e) - books(e0)) / out.kinetic_start;
  out.wall_work = e.work_by_moving_walls - e0.work_by_moving_walls;
  return out;
}

void expect_wall_books(Wall wall, const char* what) {
  // 1500 steps (15 ms): the contact starts after about 3 ms (5 mm at 2 m/s closing speed) and
  // the grain is thrown back down within the run.
  const WallRun r = run_against_wall(wall, Grain::dimer, 1500);
  std::printf("%s: momentum change (%.6e, %.6e, %.6e) N s, impulse (%.6e, %.6e, %.6e); contacts "
              "at most %d; wall work %.4e J on KE0 %.4e J; closure %.3e\n",
              what, r.momentum_change.x, r.momentum_change.y, r.momentum_change.z, r.impulse.x,
              r.impulse.y, r.impulse.z, r.max_contacts, r.wall_work, r.kinetic_start, r.closure);
  // It was hit: the grain's vertical momentum reversed (it moved up at 1 m/s).
  EXPECT_LT(r.momentum_change.z, -norm(r.momentum_change) * 0.5);
  EXPECT_GT(r.max_contacts, 0);
  // The reported forces are the members' (the particle receives the negative) and the clump
  // sums its members' forces: rounding of 1500 sums, bound 1e-10 of the momentum change.
  EXPECT_LT(norm(r.momentum_change - r.impulse), 1e-10 * norm(r.momentum_change));
  // The moving wall did work (the grain leaves faster than it came), and the books close with
  // it, to the O(dt^2) trapezoid of a Hertz impact at this step (measured 3.6e-5 on the dish,
  // 3.0e-5 on the capsule; a sphere there: 4.4e-5 / 4.2e-5); bound 2e-4 of the grain's initial
  // kinetic energy. Without the wall's work in the books the closure would be 5 (0.36 J / 0.07 J).
  EXPECT_GT(std::fabs(r.wall_work), 0.1 * r.kinetic_start);
  EXPECT_LT(std::fabs(r.closure), 2e-4);
}

void expect_one_member_clump_is_a_sphere(Wall wall) {
  const WallRun sphere = run_against_wall(wall, Grain::sphere, 1500);
  const WallRun clump = run_against_wall(wall, Grain::one_member_clump, 1500);
  double worst = 0.0;
  for (std::size_t k = 0; k < sphere.positions.size(); ++k) {
    worst = std::max(worst, norm(sphere.positions[k] - clump.positions[k]) / kMemberRadius);
    worst = std::max(worst, norm(sphere.velocities[k] - clump.velocities[k]) / kGrainSpeed);
  }
  std::printf("one-member clump against the sphere: largest relative difference %.3e; closures "
              "%.3e / %.3e\n",
              worst, sphere.closure, clump.closure);
  EXPECT_GT(sphere.max_contacts, 0);
  // Rounding only (the clump's mass and spin are other products of the same numbers), amplified
  // by the contact: bound 1e-10, as OneMemberClumpReproducesASphere (dem_clump_test).
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(sphere.closure, clump.closure, 1e-9);
}

TEST(ClumpAgainstAMovingDish, TheReportedForcesAreTheClumpsAndTheLedgerHoldsTheWallsWork) {
  expect_wall_books(Wall::dish, "dish");
}

TEST(ClumpAgainstAMovingDish, AOneMemberClumpMovesAsASphere) {
  expect_one_member_clump_is_a_sphere(Wall::dish);
}

TEST(ClumpAgainstAMovingCapsule, TheReportedForcesAreTheClumpsAndTheLedgerHoldsTheWallsWork) {
  expect_wall_books(Wall::capsule, "capsule");
}

TEST(ClumpAgainstAMovingCapsule, AOneMemberClumpMovesAsASphere) {
  expect_one_member_clump_is_a_sphere(Wall::capsule);
}

}  // namespace
}  // namespace touchdown::verification

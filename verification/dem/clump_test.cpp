/// Rigid multi-sphere clumps in the CPU reference (docs/theory/dem.md "Clumps",
/// docs/verification/clumps.md): the union's mass properties, the free rigid rotor against
/// Euler's equations, a drop to rest with the energy ledger, the equivalences with spheres, the
/// exclusion of intra-clump pairs, thread-count invariance and the refusals.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dem_test_support.hpp"
#include "touchdown/clump_pose.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/reference_cpu/clump_mass_properties.hpp"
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

/// A bent trimer of unequal spheres, no symmetry plane through all three centres' axes: three
/// distinct principal moments, principal axes not along the template's.
ClumpTemplate bent_trimer(double r) {
  ClumpTemplate t;
  t.name = "bent trimer";
  t.member_offsets = {{0.0, 0.0, 0.0}, {1.3 * r, 0.2 * r, 0.1 * r}, {-0.3 * r, 1.1 * r, -0.2 * r}};
  t.member_radii = {r, 0.8 * r, 0.6 * r};
  return t;
}

Scene empty_scene(double time_step) {
  Scene s;
  s.materials.push_back(make_material(1.0e7, 0.3, kDensity, 0.5, 0.5));
  s.time.step = time_step;
  return s;
}

std::vector<ClumpState> states(const Backend& b) { return cpu_dem_clump_states(b); }

double total_energy_closure(const EnergyReport& e, const EnergyReport& e0) {
  return (e.mechanical() + e.dissipated() - e.work_by_moving_walls) -
         (e0.mechanical() + e0.dissipated() - e0.work_by_moving_walls);
}

/// Rotation angle between two unit quaternions (the orientation error), robust for small angles.
double angle_between(const mbd::Quaternion& a, const mbd::Quaternion& b) {
  const mbd::Quaternion d = conjugate(a) * b;
  const double v = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return 2.0 * std::atan2(v, std::fabs(d.w));
}

// ---------------------------------------------------------------------------------------------
// Mass properties

/// Two equal spheres of radius r, centres d apart on x: the union is a solid of revolution with
/// slice radius a(x)^2 = r^2 - (|x| - d/2)^2 for |x| <= d/2 + r. Its volume and moments are
/// integrals of polynomials of degree <= 4 in x, exact with 3-point Gauss-Legendre.
struct DimerExact {
  double volume = 0.0;
  double axial = 0.0;       ///< about the x axis, unit density
  double transverse = 0.0;  ///< about a y axis through the centre
};

DimerExact dimer_exact(double r, double d) {
  const double lo = 0.0, hi = 0.5 * d + r;
  const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  DimerExact e;
  for (int k = 0; k < 3; ++k) {
    const double x = 0.5 * (hi + lo) + 0.5 * (hi - lo) * nodes[k];
    const double w = 0.5 * (hi - lo) * weights[k];
    const double a2 = r * r - (x - 0.5 * d) * (x - 0.5 * d);
    e.volume += 2.0 * w * M_PI * a2;
    e.axial += 2.0 * w * M_PI * a2 * a2 / 2.0;
    e.transverse += 2.0 * w * (M_PI * a2 * a2 / 4.0 + M_PI * a2 * x * x);
  }
  return e;
}

TEST(ClumpMassProperties, DimerUnionConvergesToTheExactSolidOfRevolution) {
  const double r = 0.01, d = 0.01;  // aspect ratio (d + 2r) / 2r = 1.5
  const ClumpTemplate t = dimer(r, 0.5 * d);
  const DimerExact exact = dimer_exact(r, d);
  // The lens formula as a check of the exact reference itself.
  const double lens = M_PI * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
  EXPECT_NEAR(exact.volume, 2.0 * (4.0 / 3.0) * M_PI * r * r * r - lens, 1e-15 * exact.volume);
  std::vector<double> errors;
  for (int columns : {50, 100, 200, 400, 800, 1600}) {
    const ClumpMassProperties p = clump_mass_properties(t, columns);
    const double ev = std::fabs(p.volume / exact.volume - 1.0);
    const double ea = std::fabs(p.principal_moments.x / exact.axial - 1.0);  // smallest: axial
    const double et = std::max(std::fabs(p.principal_moments.y / exact.transverse - 1.0),
                               std::fabs(p.principal_moments.z / exact.transverse - 1.0));
    std::printf("columns %4d: volume %.3e, axial %.3e, transverse %.3e\n", columns, ev, ea, et);
    errors.push_back(std::max({ev, ea, et}));
    // Centre on the axis midway: the grid is centred on the template, exact to rounding.
    EXPECT_LT(norm(p.centre), 1e-15 * r);
  }
  // The midpoint rule across columns meets the square-root edge of the overlap's column length:
  // its error is oscillatory (lattice-point counting) rather than a clean power. Measured: 2.8e-4
  // at 50 columns, 5.5e-5 at 200, <= 1.9e-6 from 400 (the default) up. Bounds: 1e-5 from 400
  // columns (5x the measured), and the error at 1600 at least 50x below that at 50.
  for (std::size_t k = 3; k < errors.size(); ++k) EXPECT_LT(errors[k], 1e-5);
  EXPECT_LT(errors.back(), errors.front() / 50.0);
}

TEST(ClumpMassProperties, OneMemberIsAnExactSphere) {
  ClumpTemplate t;
  t.member_offsets = {{0.3, -0.2, 0.1}};
  t.member_radii = {0.7};
  const ClumpMassProperties p = clump_mass_properties(t, 8);
  const double v = (4.0 / 3.0) * M_PI * 0.7 * 0.7 * 0.7;
  // Exact sphere moments (no overlap is integrated); rounding of the parallel-axis shift only.
  EXPECT_NEAR(p.volume, v, 1e-15 * v);
  for (double moment : {p.principal_moments.x, p.principal_moments.y, p.principal_moments.z}) {
    EXPECT_NEAR(moment, 0.4 * v * 0.49, 1e-14 * v * 0.49);
  }
  EXPECT_LT(norm(p.centre - t.member_offsets[0]), 1e-15);
}

TEST(ClumpMassProperties, NonOverlappingMembersAreExact) {
  // Two spheres apart: the union is their sum; the excess is zero column by column.
  ClumpTemplate t;
  t.member_offsets = {{-1.0, 0.0, 0.0}, {1.5, 0.0, 0.0}};
  t.member_radii = {0.5, 0.4};
  const ClumpMassProperties p = clump_mass_properties(t, 16);
  const double v1 = (4.0 / 3.0) * M_PI * 0.125, v2 = (4.0 / 3.0) * M_PI * 0.064;
  EXPECT_NEAR(p.volume, v1 + v2, 1e-15 * (v1 + v2));
  const double cx = (-1.0 * v1 + 1.5 * v2) / (v1 + v2);
  EXPECT_NEAR(p.centre.x, cx, 1e-15);
  const double transverse = 0.4 * v1 * 0.25 + 0.4 * v2 * 0.16 + v1 * (-1.0 - cx) * (-1.0 - cx) +
                            v2 * (1.5 - cx) * (1.5 - cx);
  EXPECT_NEAR(p.principal_moments.z, transverse, 1e-13 * transverse);
}

// ---------------------------------------------------------------------------------------------
// The free asymmetric rigid body

/// Euler's equations in the body frame with the quaternion kinematics, classical RK4.
struct RotorState {
  mbd::Quaternion q;
  Vec3 w;  ///< body frame
};

RotorState rotor_rate(const RotorState& s, const Vec3& moments) {
  RotorState d;
  d.w = {(moments.y - moments.z) * s.w.y * s.w.z / moments.x,
         (moments.z - moments.x) * s.w.z * s.w.x / moments.y,
         (moments.x - moments.y) * s.w.x * s.w.y / moments.z};
  const mbd::Quaternion dq = s.q * mbd::Quaternion{0.0, s.w.x, s.w.y, s.w.z};
  d.q = {0.5 * dq.w, 0.5 * dq.x, 0.5 * dq.y, 0.5 * dq.z};
  return d;
}

RotorState axpy(const RotorState& s, double h, const RotorState& d) {
  return {{s.q.w + h * d.q.w, s.q.x + h * d.q.x, s.q.y + h * d.q.y, s.q.z + h * d.q.z},
          s.w + h * d.w};
}

RotorState euler_reference(RotorState s, const Vec3& moments, double end_time, int steps) {
  const double h = end_time / steps;
  for (int n = 0; n < steps; ++n) {
    const RotorState k1 = rotor_rate(s, moments);
    const RotorState k2 = rotor_rate(axpy(s, 0.5 * h, k1), moments);
    const RotorState k3 = rotor_rate(axpy(s, 0.5 * h, k2), moments);
    const RotorState k4 = rotor_rate(axpy(s, h, k3), moments);
    s.q = normalised({s.q.w + h / 6.0 * (k1.q.w + 2.0 * k2.q.w + 2.0 * k3.q.w + k4.q.w),
                      s.q.x + h / 6.0 * (k1.q.x + 2.0 * k2.q.x + 2.0 * k3.q.x + k4.q.x),
                      s.q.y + h / 6.0 * (k1.q.y + 2.0 * k2.q.y + 2.0 * k3.q.y + k4.q.y),
                      s.q.z + h / 6.0 * (k1.q.z + 2.0 * k2.q.z + 2.0 * k3.q.z + k4.q.z)});
    s.w = s.w + (h / 6.0) * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
  }
  return s;
}

Scene free_rotor_scene(double time_step) {
  Scene s = empty_scene(time_step);
  s.clumps.templates.push_back(bent_trimer(0.01));
  Clump c;
  c.position = {0.1, 0.2, 0.3};
  c.orientation = normalised({0.9, 0.1, -0.3, 0.2});
  c.velocity = {0.2, -0.1, 0.05};
  c.angular_velocity = {3.0, -2.0, 5.0};  // rad/s: off every principal axis
  append_clump(s, c, 0);
  return s;
}

struct RotorRun {
  double orientation_error = 0.0;
  double max_energy_error = 0.0;
  double momentum_change = 0.0;
  double centre_error = 0.0;
};

RotorRun run_rotor(double time_step, double end_time) {
  const Scene scene = free_rotor_scene(time_step);
  BackendOptions options;
  options.threads = 1;
  auto backend = make_cpu_dem_backend(scene, options);
  const ClumpState s0 = states(*backend)[0];
  const double e0 = backend->energies().rotational_kinetic;
  RotorRun out;
  const auto steps = static_cast<std::int64_t>(std::llround(end_time / time_step));
  for (std::int64_t n = 0; n < steps; ++n) {
    backend->advance(1);
    out.max_energy_error =
        std::max(out.max_energy_error, std::fabs(backend->energies().rotational_kinetic / e0 - 1.0));
  }
  const ClumpState s1 = states(*backend)[0];
  out.momentum_change = norm(s1.angular_momentum - s0.angular_momentum);
  out.centre_error = norm(s1.centre_of_mass - (s0.centre_of_mass + end_time * s0.velocity));
  RotorState start;
  start.q = s0.body_orientation;
  start.w = rotation_matrix(s0.body_orientation).transpose_times(s0.angular_velocity);
  const RotorState exact = euler_reference(start, s0.principal_moments, end_time, 200000);
  out.orientation_error = angle_between(exact.q, s1.body_orientation);
  return out;
}

TEST(Clump, TorqueFreeAsymmetricBodyConservesMomentumAndEnergy) {
  const ClumpMassProperties p = clump_mass_properties(bent_trimer(0.01), 400);
  // Three distinct moments: the test is about the asymmetric top.
  EXPECT_GT(p.principal_moments.y / p.principal_moments.x, 1.05);
  EXPECT_GT(p.principal_moments.z / p.principal_moments.y, 1.05);
  const RotorRun run = run_rotor(2e-3, 2.0);
  // No torque acts, and the drift never touches the space angular momentum: exactly constant.
  EXPECT_EQ(run.momentum_change, 0.0);
  // The centre moves at constant velocity: rounding of 1000 additions of 4e-4 m to ~0.3 m
  // (1 ulp = 5.6e-17 m each: <= 5.6e-14 m; measured 2.7e-14).
  EXPECT_LT(run.centre_error, 1e-13);
  // Energy: the splitting's O(dt^2) error, bounded (symplectic); measured 6.5e-6 at this step
  // (|w| dt = 0.012); bound 5e-5 (about 8x).
  std::printf("dt 2e-3: max |E/E0 - 1| = %.3e\n", run.max_energy_error);
  EXPECT_LT(run.max_energy_error, 5e-5);
}

TEST(Clump, FreeRotationConvergesAtSecondOrderToEulersEquations) {
  std::vector<double> errors, energy;
  for (double dt : {4e-3, 2e-3, 1e-3, 5e-4}) {
    const RotorRun run = run_rotor(dt, 2.0);
    std::printf("dt %.1e: orientation error %.4e rad, max energy error %.4e\n", dt,
                run.orientation_error, run.max_energy_error);
    errors.push_back(run.orientation_error);
    energy.push_back(run.max_energy_error);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    const double energy_order = std::log2(energy[k - 1] / energy[k]);
    std::printf("order: orientation %.3f, energy %.3f\n", order, energy_order);
    // NO_SQUISH is second order; the reference (RK4, 2e5 steps) is 1e-12 accurate. 2 +- 0.15
    // (measured 1.99-2.00).
    EXPECT_NEAR(order, 2.0, 0.15);
    EXPECT_NEAR(energy_order, 2.0, 0.15);
  }
  // Absolute accuracy at 1000 steps over 2 s (6 turns): measured in the printout above.
  EXPECT_LT(errors[1], 2e-3);
}

// ---------------------------------------------------------------------------------------------
// Drop on a plane: rest and the ledger

Scene drop_scene(double time_step) {
  Scene s = empty_scene(time_step);
  s.materials[0].restitution = 0.5;
  s.materials[0].friction = 0.5;
  s.gravity = {0.0, 0.0, -9.81};
  Plane floor;
  floor.name = "floor";
  floor.normal = {0.0, 0.0, 1.0};
  s.planes.push_back(floor);
  s.clumps.templates.push_back(bent_trimer(0.005));
  Clump c;
  c.position = {0.0, 0.0, 0.03};
  c.orientation = normalised({0.8, 0.3, 0.4, -0.2});
  c.velocity = {0.1, 0.0, -0.2};
  c.angular_velocity = {2.0, 1.0, -3.0};
  append_clump(s, c, 0);
  return s;
}

struct DropRun {
  double closure = 0.0;         ///< |ledger closure| / initial energy above the rest state
  double kinetic_end = 0.0;     ///< J
  double energy_scale = 0.0;    ///< J
  double dissipated = 0.0;
  double lowest_member = 0.0;   ///< height of the lowest member centre over its radius
};

DropRun run_drop(double time_step, double end_time) {
  const Scene scene = drop_scene(time_step);
  BackendOptions options;
  options.threads = 1;
  auto backend = make_cpu_dem_backend(scene, options);
  const EnergyReport e0 = backend->energies();
  backend->advance(std::llround(end_time / time_step));
  const EnergyReport e = backend->energies();
  DropRun out;
  out.energy_scale = e0.mechanical() - e.gravitational_potential;  // what there is to dissipate
  out.closure = std::fabs(total_energy_closure(e, e0)) / out.energy_scale;
  out.kinetic_end = e.translational_kinetic + e.rotational_kinetic;
  out.dissipated = e.dissipated();
  const ParticleSnapshot p = backend->read_particles();
  out.lowest_member = 1e9;
  for (std::size_t i = 0; i < p.particles.size(); ++i) {
    out.lowest_member = std::min(out.lowest_member, p.particles.position[i].z / p.particles.radius[i]);
  }
  return out;
}

TEST(Clump, DroppedClumpComesToRestAndTheLedgerClosesAtSecondOrder) {
  // Rayleigh step of r = 3 mm at E = 1e7: 2.6e-4 s; the steps are 0.19 ... 0.024 of it.
  std::vector<double> closure;
  DropRun last;
  for (double dt : {5e-5, 2.5e-5, 1.25e-5}) {
    last = run_drop(dt, 1.0);
    std::printf("dt %.3e: closure %.4e of %.4e J, KE end %.3e J, dissipated %.4e J\n", dt,
                last.closure, last.energy_scale, last.kinetic_end, last.dissipated);
    closure.push_back(last.closure);
  }
  for (std::size_t k = 1; k < closure.size(); ++k) {
    const double order = std::log2(closure[k - 1] / closure[k]);
    std::printf("closure order %.3f\n", order);
    // The trapezoid of full-step powers is exact up to the O(dt^2) quadrature of the
    // conservative work, and the rotation's splitting error is O(dt^2): order 2 +- 0.3 (as the
    // sphere cases, docs/verification/dem.md).
    EXPECT_NEAR(order, 2.0, 0.3);
  }
  // Measured 9.5e-5 at the finest step; bound 2e-4.
  EXPECT_LT(closure.back(), 2e-4);
  // At rest after 1 s: KE below 1e-8 of what there was to dissipate (measured printout); resting
  // on the floor (no member centre below its radius minus the 25 % overlap guard).
  EXPECT_LT(last.kinetic_end, 1e-8 * last.energy_scale);
  EXPECT_GT(last.lowest_member, 0.75);
}

// ---------------------------------------------------------------------------------------------
// Equivalences with spheres

/// Particle 0 falls with spin and drift onto a floor and runs into particle 1.
Scene sphere_pair_scene(bool first_as_clump) {
  Scene s = empty_scene(2e-5);
  s.materials[0].restitution = 0.6;
  s.materials[0].friction = 0.4;
  s.materials[0].rolling_friction = 0.1;
  s.materials[0].rolling_model = RollingModel::elastic_plastic;
  s.gravity = {0.0, 0.0, -9.81};
  Plane floor;
  floor.name = "floor";
  floor.normal = {0.0, 0.0, 1.0};
  s.planes.push_back(floor);
  const double r = 0.005;
  const Vec3 x0{0.0, 0.0, 0.012}, v0{0.3, 0.02, -0.1}, w0{5.0, -20.0, 3.0};
  if (first_as_clump) {
    ClumpTemplate single;
    single.member_offsets = {{0.0, 0.0, 0.0}};
    single.member_radii = {r};
    s.clumps.templates.push_back(single);
    Clump c;
    c.position = x0;
    c.velocity = v0;
    c.angular_velocity = w0;
    append_clump(s, c, 0);
  } else {
    s.particles.add(x0, r, 0, v0, w0);
  }
  s.particles.add({0.02, 0.001, 0.005}, r, 0);
  return s;
}

TEST(Clump, OneMemberClumpReproducesASphere) {
  BackendOptions options;
  options.threads = 1;
  auto sphere = make_cpu_dem_backend(sphere_pair_scene(false), options);
  auto clump = make_cpu_dem_backend(sphere_pair_scene(true), options);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    sphere->advance(400);
    clump->advance(400);
    const ParticleSnapshot a = sphere->read_particles(), b = clump->read_particles();
    for (std::size_t i = 0; i < 2; ++i) {
      worst = std::max(worst, norm(a.particles.position[i] - b.particles.position[i]) / 0.005);
      worst = std::max(worst, norm(a.particles.velocity[i] - b.particles.velocity[i]) / 0.3);
      worst = std::max(worst, norm(a.particles.angular_velocity[i] - b.particles.angular_velocity[i]) / 20.0);
    }
  }
  const EnergyReport ea = sphere->energies(), eb = clump->energies();
  std::printf("largest relative difference %.3e; energies %.15e %.15e\n", worst, ea.mechanical(),
              eb.mechanical());
  // Rounding only: the clump's mass is density * volume (the sphere's is a product in another
  // order) and its spin is R (L / I) against w + h T / I: a few ulp per step, amplified by the
  // contacts over 20000 steps (measured 1.1e-11 of the scales). Bound 1e-10.
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(ea.mechanical() + ea.dissipated(), eb.mechanical() + eb.dissipated(),
              1e-10 * (ea.mechanical() + ea.dissipated()));
  EXPECT_GT(sphere->contact_statistics().particle_contacts + sphere->contact_statistics().wall_contacts, 0);
}

/// Two dimers on the x axis approach tip to tip; by symmetry they neither turn nor slide, and the
/// tip contact is that of two spheres of the members' radius with the clumps' masses.
TEST(Clump, AxialCollisionOfTwoDimersMatchesTwoSpheresOfTheClumpMass) {
  const double r = 0.005, speed = 0.5;
  Scene clumps = empty_scene(1e-6);
  clumps.materials[0].restitution = 0.7;
  clumps.clumps.templates.push_back(dimer(r, 0.5 * r));
  const ClumpMassProperties p = clump_mass_properties(clumps.clumps.templates[0], 400);
  const double mass = kDensity * p.volume;
  // Tips 0.1 r apart: member centres at +-(0.05 r + r), clump centres 0.5 r further out.
  Clump a;
  a.position = {-(1.55 * r), 0.0, 0.0};
  a.velocity = {0.5 * speed, 0.0, 0.0};
  append_clump(clumps, a, 0);
  Clump b = a;
  b.position = {1.55 * r, 0.0, 0.0};
  b.velocity = {-0.5 * speed, 0.0, 0.0};
  append_clump(clumps, b, 0);

  Scene spheres = empty_scene(1e-6);
  spheres.materials[0].restitution = 0.7;
  spheres.materials[0].density = mass / ((4.0 / 3.0) * M_PI * r * r * r);
  spheres.particles.add({-1.05 * r, 0.0, 0.0}, r, 0, {0.5 * speed, 0.0, 0.0});
  spheres.particles.add({1.05 * r, 0.0, 0.0}, r, 0, {-0.5 * speed, 0.0, 0.0});

  BackendOptions options;
  options.threads = 1;
  auto with_clumps = make_cpu_dem_backend(clumps, options);
  auto with_spheres = make_cpu_dem_backend(spheres, options);
  double peak_clumps = 0.0, peak_spheres = 0.0;
  for (int n = 0; n < 2000; ++n) {
    with_clumps->advance(1);
    with_spheres->advance(1);
    peak_clumps = std::max(peak_clumps, std::fabs(states(*with_clumps)[1].force.x));
    peak_spheres = std::max(peak_spheres, std::fabs(with_spheres->read_particles().force[1].x));
  }
  const ClumpState ca = states(*with_clumps)[0], cb = states(*with_clumps)[1];
  const ParticleSnapshot s = with_spheres->read_particles();
  std::printf("rebound %.15f / %.15f m/s, peak force %.15e / %.15e N\n", cb.velocity.x,
              s.particles.velocity[1].x, peak_clumps, peak_spheres);
  ASSERT_GT(peak_spheres, 0.0);   // they collided
  EXPECT_GT(cb.velocity.x, 0.0);  // and separated
  // The same contact law with the same R*, m* and overlap, to rounding: a member's centre
  // X + R b rounds differently from a sphere's x (1 ulp, ~1e-18 m), and in the first contact step
  // the overlap is ~1e-13 m, so that step's force differs by ~1e-5 of its (small) value; the
  // rebound then differs by ~1e-9 (measured 8.7e-10). Bound 1e-8 relative.
  EXPECT_NEAR(cb.velocity.x, s.particles.velocity[1].x, 1e-8 * speed);
  EXPECT_NEAR(ca.velocity.x, s.particles.velocity[0].x, 1e-8 * speed);
  EXPECT_NEAR(peak_clumps, peak_spheres, 1e-8 * peak_spheres);
  // No turn, no sideways motion: the arms are on the axis to ~1e-20 m (grid-integrated centre).
  EXPECT_LT(norm(ca.angular_velocity) * r, 1e-12 * speed);
  EXPECT_LT(std::fabs(ca.velocity.y) + std::fabs(ca.velocity.z), 1e-12 * speed);
}

/// The drop scene with its floor as a plane or as a triangle mesh in the same place.
Scene drop_on_floor(bool mesh_floor, double time_step) {
  Scene s = drop_scene(time_step);
  if (!mesh_floor) return s;
  s.planes.clear();
  TriangleMesh floor;
  floor.name = "floor mesh";
  floor.vertices = {{-1.0, -1.0, 0.0}, {1.0, -1.0, 0.0}, {1.0, 1.0, 0.0}, {-1.0, 1.0, 0.0}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes.push_back(floor);
  return s;
}

TEST(Clump, AClumpOnATriangleMeshFloorMovesAsOnThePlane) {
  // Members touch meshes through the mesh contact code: a face contact is the plane's contact
  // (same normal, overlap, lever arm and law), so the clump's motion and books agree to rounding.
  BackendOptions options;
  options.threads = 1;
  auto on_plane = make_cpu_dem_backend(drop_on_floor(false, 2.5e-5), options);
  auto on_mesh = make_cpu_dem_backend(drop_on_floor(true, 2.5e-5), options);
  const EnergyReport e0 = on_mesh->energies();
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    on_plane->advance(500);
    on_mesh->advance(500);
    const ClumpState a = states(*on_plane)[0], b = states(*on_mesh)[0];
    worst = std::max(worst, norm(a.centre_of_mass - b.centre_of_mass) / 0.005);
    worst = std::max(worst, angle_between(a.body_orientation, b.body_orientation));
  }
  const EnergyReport e = on_mesh->energies();
  std::printf("largest difference plane/mesh %.3e; mesh books closure %.3e of %.3e J\n", worst,
              total_energy_closure(e, e0), e0.mechanical() - e.gravitational_potential);
  EXPECT_GT(e.dissipated(), 0.5 * (e0.mechanical() - e.gravitational_potential));  // it landed
  // Rounding in the two contact codes' arithmetic, amplified through the bounces (measured
  // 1.2e-11); bound 1e-8 of the radius or radian.
  EXPECT_LT(worst, 1e-8);
  // The books close on the mesh as on the plane at this step (3.5e-4 of the dissipated, the
  // drop test's dt = 2.5e-5 value): bound 5e-4.
  EXPECT_LT(std::fabs(total_energy_closure(e, e0)) / (e0.mechanical() - e.gravitational_potential),
            5e-4);
}

// ---------------------------------------------------------------------------------------------
// Intra-clump pairs

TEST(Clump, MembersOfOneClumpNeverTouchEachOther) {
  // Members overlapping by 60 % of the radius (beyond the 25 % guard): as contacts they would
  // stop the run at once. Two such clumps collide; only their mutual member pairs may touch.
  const double r = 0.005;
  Scene s = empty_scene(1e-6);
  s.clumps.templates.push_back(dimer(r, 0.7 * r));  // centres 1.4 r apart: overlap 0.6 r
  Clump a;
  a.position = {0.0, 0.0, 0.0};
  a.orientation = normalised({0.9, 0.0, 0.0, 0.4});
  a.velocity = {0.2, 0.0, 0.0};
  a.angular_velocity = {0.0, 0.0, 4.0};
  append_clump(s, a, 0);
  Clump b;
  b.position = {3.6 * r, 0.3 * r, 0.0};
  b.orientation = normalised({0.7, 0.2, 0.7, 0.0});
  b.velocity = {-0.2, 0.0, 0.0};
  append_clump(s, b, 0);
  BackendOptions options;
  options.threads = 1;
  auto backend = make_cpu_dem_backend(s, options);
  std::int64_t touched = 0;
  for (int n = 0; n < 20000; ++n) {
    backend->advance(1);
    const ParticleSnapshot p = backend->read_particles();
    std::int64_t expected = 0;  // inter-clump member pairs in contact, by brute force
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t j = 2; j < 4; ++j) {
        if (norm(p.particles.position[j] - p.particles.position[i]) <
            p.particles.radius[i] + p.particles.radius[j]) {
          ++expected;
        }
      }
    }
    ASSERT_EQ(backend->contact_statistics().particle_contacts, expected) << "step " << n;
    touched += expected;
  }
  EXPECT_GT(touched, 0);  // the clumps did collide
}

TEST(Clump, FreeFlightMembersFeelNoForce) {
  Scene s = free_rotor_scene(1e-3);
  BackendOptions options;
  options.threads = 1;
  auto backend = make_cpu_dem_backend(s, options);
  backend->advance(100);
  const ParticleSnapshot p = backend->read_particles();
  for (std::size_t i = 0; i < p.particles.size(); ++i) {
    EXPECT_EQ(norm(p.force[i]), 0.0);
    EXPECT_EQ(norm(p.torque[i]), 0.0);
  }
  EXPECT_EQ(backend->contact_statistics().particle_contacts, 0);
}

// ---------------------------------------------------------------------------------------------
// Threads

Scene clump_box(int count) {
  Scene s = empty_scene(2e-5);
  s.materials[0].rolling_friction = 0.2;
  s.materials[0].rolling_model = RollingModel::elastic_plastic;
  s.gravity = {0.3, 0.0, -9.81};
  const double r = 0.002, cell = 3.5 * r;  // the bounding spheres (<= 1.7 r) do not overlap
  const int per_side = 8;
  const double side = per_side * cell;
  const char* names[5] = {"floor", "x-", "x+", "y-", "y+"};
  const Vec3 normals[5] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  const Vec3 points[5] = {{0, 0, 0}, {0, 0, 0}, {side, 0, 0}, {0, 0, 0}, {0, side, 0}};
  for (int k = 0; k < 5; ++k) {
    Plane p;
    p.name = names[k];
    p.normal = normals[k];
    p.point = points[k];
    s.planes.push_back(p);
  }
  s.clumps.templates.push_back(dimer(r, 0.5 * r));
  s.clumps.templates.push_back(bent_trimer(0.8 * r));
  SplitMix random(11);
  for (int k = 0; k < count; ++k) {
    const int layer = k / (per_side * per_side), in_layer = k % (per_side * per_side);
    Clump c;
    c.template_index = k % 2;
    c.scale = 0.9 + 0.2 * random.uniform();
    c.position = {(in_layer % per_side + 0.5) * cell, (in_layer / per_side + 0.5) * cell,
                  (layer + 0.5) * cell};
    c.orientation = uniform_rotation(random.uniform(), random.uniform(), random.uniform());
    // Different falling speeds: the layers run into each other within the test's 1000 steps.
    c.velocity = {0.6 * (random.uniform() - 0.5), 0.6 * (random.uniform() - 0.5),
                  0.6 * (random.uniform() - 0.5)};
    c.angular_velocity = {50.0 * (random.uniform() - 0.5), 50.0 * (random.uniform() - 0.5), 0.0};
    append_clump(s, c, 0);
  }
  return s;
}

TEST(Clump, ResultsAreBitwiseTheSameOnAnyThreadCount) {
  // 240 clumps, 600 members: 3 particle blocks of 256 and 2 clump blocks of 128.
  const Scene scene = clump_box(240);
  std::vector<ParticleSnapshot> snapshots;
  std::vector<EnergyReport> energies;
  for (int threads : {1, 2, 3}) {
    BackendOptions options;
    options.threads = threads;
    auto backend = make_cpu_dem_backend(scene, options);
    std::int64_t contacts = 0;  // summed over ten checkpoints: the run must have collisions
    for (int k = 0; k < 10; ++k) {
      backend->advance(100);
      contacts += backend->contact_statistics().particle_contacts;
    }
    std::printf("%d threads: %lld particle contacts at ten checkpoints\n", threads,
                static_cast<long long>(contacts));
    EXPECT_GT(contacts, 30);  // measured 66: the blocks exchange contacts
    snapshots.push_back(backend->read_particles());
    energies.push_back(backend->energies());
  }
  for (std::size_t k = 1; k < snapshots.size(); ++k) {
    for (std::size_t i = 0; i < snapshots[0].particles.size(); ++i) {
      ASSERT_EQ(snapshots[k].particles.position[i].x, snapshots[0].particles.position[i].x) << i;
      ASSERT_EQ(snapshots[k].particles.position[i].z, snapshots[0].particles.position[i].z) << i;
      ASSERT_EQ(snapshots[k].particles.velocity[i].y, snapshots[0].particles.velocity[i].y) << i;
      ASSERT_EQ(snapshots[k].particles.angular_velocity[i].x,
                snapshots[0].particles.angular_velocity[i].x) << i;
    }
    EXPECT_EQ(energies[k].mechanical(), energies[0].mechanical());
    EXPECT_EQ(energies[k].dissipated(), energies[0].dissipated());
  }
}

TEST(Clump, ReadClumpsGivesAPoseThatRestartsTheSameState) {
  // Backend::read_clumps() returns Scene::Clump records: with the particles' snapshot they make
  // a scene that validates (members where the pose puts them, moving rigidly) and starts from
  // the same clump state.
  const Scene scene = drop_scene(2.5e-5);
  BackendOptions options;
  options.threads = 1;
  auto backend = make_cpu_dem_backend(scene, options);
  backend->advance(3000);  // mid-bounce: moving and spinning
  Scene restart = scene;
  restart.particles = backend->read_particles().particles;
  restart.clumps.bodies = backend->read_clumps();
  auto again = make_cpu_dem_backend(restart, options);
  const ClumpState a = states(*backend)[0], b = states(*again)[0];
  // Rounding of the pose's round trip through the template frame (measured ~1e-17 m, 1e-16).
  EXPECT_LT(norm(a.centre_of_mass - b.centre_of_mass), 1e-15);
  EXPECT_LT(angle_between(a.body_orientation, b.body_orientation), 1e-13);
  EXPECT_LT(norm(a.velocity - b.velocity), 1e-13);
  EXPECT_LT(norm(a.angular_velocity - b.angular_velocity), 1e-12 * norm(a.angular_velocity));
  EXPECT_GT(norm(a.angular_velocity), 0.1);
}

// ---------------------------------------------------------------------------------------------
// Refusals and diagnoses

void expect_refused(Scene s, const std::string& key) {
  BackendOptions options;
  options.threads = 1;
  try {
    make_cpu_dem_backend(s, options);
    ADD_FAILURE() << "not refused: " << key;
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(Clump, BadInputIsRefusedWithTheKeyNamed) {
  const Scene good = free_rotor_scene(1e-4);
  {
    Scene s = good;
    s.clumps.bodies[0].template_index = 3;
    expect_refused(s, "clumps.bodies[0].template_index");
  }
  {
    Scene s = good;
    s.clumps.bodies[0].scale = -1.0;
    expect_refused(s, "clumps.bodies[0].scale");
  }
  {
    Scene s = good;
    s.clumps.bodies[0].orientation = {0.0, 0.0, 0.0, 0.0};
    expect_refused(s, "clumps.bodies[0].orientation");
  }
  {
    Scene s = good;
    s.clumps.bodies[0].first_particle = 1;
    expect_refused(s, "clumps.bodies[0].first_particle");
  }
  {
    Scene s = good;
    s.particles.position[1].x += 1e-4;
    expect_refused(s, "particles.position[1]");
  }
  {
    Scene s = good;
    s.particles.velocity[2].y += 1e-3;
    expect_refused(s, "particles.velocity[2]");
  }
  {
    Scene s = good;
    s.particles.radius[0] *= 1.01;
    expect_refused(s, "particles.radius[0]");
  }
  {
    Scene s = good;
    s.clumps.templates[0].member_radii[1] = 0.0;
    expect_refused(s, "clumps.templates[0].member_radii[1]");
  }
  {
    Scene s = good;
    s.clumps.templates[0].member_offsets.pop_back();
    expect_refused(s, "clumps.templates[0].member_offsets");
  }
  {
    Scene s = good;
    s.clumps.integration_columns = 2;
    expect_refused(s, "clumps.integration_columns");
  }
  {
    Scene s = good;
    s.clumps.bodies.push_back(s.clumps.bodies[0]);
    expect_refused(s, "clumps.bodies[1]: particle 0 is already a member of clumps.bodies[0]");
  }
  {
    Scene s = good;
    s.materials.push_back(s.materials[0]);
    s.particles.material[2] = 1;
    expect_refused(s, "particles.material[2]");
  }
  {
    Scene s = good;
    s.periodic_box.periodic = {true, false, false};
    s.periodic_box.upper = {1.0, 1.0, 1.0};
    expect_refused(s, "periodic_box.periodic");
  }
  {
    Scene s = good;
    s.bonds.create_at_start = true;
    expect_refused(s, "(bonds)");
  }
}

TEST(Clump, ABlowUpNamesTheClump) {
  Scene s = drop_scene(2e-4);  // close to the Rayleigh step, and a fast impact
  s.clumps.bodies[0].velocity = {0.0, 0.0, -30.0};
  s.particles = ParticleArrays{};
  s.clumps.bodies.clear();
  Clump c;
  c.position = {0.0, 0.0, 0.012};
  c.velocity = {0.0, 0.0, -30.0};
  append_clump(s, c, 0);
  BackendOptions options;
  options.threads = 1;
  auto backend = make_cpu_dem_backend(s, options);
  try {
    backend->advance(200);
    ADD_FAILURE() << "no blow-up";
  } catch (const SimulationBlowUpError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("of clumps.bodies[0]"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace touchdown::verification

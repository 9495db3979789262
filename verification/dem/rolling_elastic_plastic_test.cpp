/// The elastic-plastic rolling law (Ai, Chen, Rotter & Ooi 2011, type C; LIGGGHTS epsd2 without
/// its viscous part), docs/theory/dem.md "Rolling resistance" and docs/verification/dem.md:
/// the rest state under a torque below the cap, the constant limiting torque above it, the
/// rolling oscillation period sqrt(I_eff / k_r) with its step order, the energy ledger with the
/// stored rolling energy, the constant-torque law unchanged, and the refusals.
///
/// k_r = 2.25 S_n mu_r^2 R*^2 with S_n = 2 E* sqrt(R* delta) (the Hertz tangent stiffness), and
/// |M_r| <= mu_r R* f_n.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dem_test_support.hpp"
#include "touchdown/contact/hertz_mindlin.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::verification {
namespace {

constexpr double kRadius = 0.01;       // m, both spheres
constexpr double kDensity = 2500.0;    // kg/m^3
constexpr double kYoungs = 1.0e7;      // Pa
constexpr double kPoisson = 0.3;
constexpr double kRollingFriction = 0.3;

Material rolling_material(RollingModel model, double rolling_friction, double friction = 0.0,
                          double restitution = 1.0) {
  Material m = make_material(kYoungs, kPoisson, kDensity, restitution, friction);
  m.rolling_friction = rolling_friction;
  m.rolling_model = model;
  return m;
}

/// One sphere-sphere contact at a fixed overlap, its relative rotation integrated in the test by
/// the backend's scheme (velocity Verlet: half kick, rotation, the law at the half-step rates,
/// half kick). `inertia_effective` = I for a partner held fixed, I/2 for two free equal spheres.
struct RollingOscillator {
  PairProperties pair;
  ContactKinematics kinematics;
  double inertia_effective = 0.0;
  double stiffness = 0.0;  ///< k_r
  double limit = 0.0;      ///< mu_r R* f_n
  Vec3 history;            ///< the stored rolling torque
  Vec3 tangential;         ///< xi (unused: mu = 0, no sliding velocity)
  double angle = 0.0;      ///< relative rotation about x, rad
  double rate = 0.0;       ///< relative angular velocity about x, rad/s
  double torque = 0.0;     ///< M_r . x at the last full step, N m
  double work = 0.0;       ///< sum of the law's rolling_work, J
  double stored = 0.0;     ///< rolling_elastic_energy of the last step, J
  bool at_limit = false;

  RollingOscillator(bool partner_fixed, double overlap) {
    const Material m = rolling_material(RollingModel::elastic_plastic, kRollingFriction);
    pair = make_pair_properties(m, m, nullptr);
    const double mass = sphere_mass(kRadius, kDensity);
    kinematics.normal = {0.0, 0.0, 1.0};
    kinematics.overlap = overlap;
    kinematics.effective_radius = 0.5 * kRadius;
    kinematics.effective_mass = 0.5 * mass;
    const double inertia = 0.4 * mass * kRadius * kRadius;
    inertia_effective = partner_fixed ? inertia : 0.5 * inertia;
    const double r = kinematics.effective_radius;
    const double normal_stiffness = 2.0 * pair.effective_youngs_modulus * std::sqrt(r * overlap);
    stiffness = 2.25 * normal_stiffness * kRollingFriction * kRollingFriction * r * r;
    limit = kRollingFriction * r * (2.0 / 3.0) * normal_stiffness * overlap;
  }

  /// One step with the applied relative torque `applied(t)` (on the relative rotation).
  template <class Applied>
  void step(double dt, double t, Applied applied) {
    rate += 0.5 * dt * (torque + applied(t)) / inertia_effective;
    angle += rate * dt;
    kinematics.relative_angular_velocity = {rate, 0.0, 0.0};
    const ContactResponse r = hertz_mindlin(pair, kinematics, tangential, dt, &history);
    torque = r.rolling_torque.x;
    work += r.rolling_work;
    stored = r.rolling_elastic_energy;
    at_limit = r.rolling_at_limit;
    rate += 0.5 * dt * (torque + applied(t + dt)) / inertia_effective;
  }
  double period() const { return 2.0 * M_PI * std::sqrt(inertia_effective / stiffness); }
};

constexpr double kOverlap = 1.0e-4;  // m: 2 % of R*, f_n ~ 4.7 N

// (a) Below the cap: a torque ramped up smoothly over 20 periods and then held. The law has a
// rest state: the sphere stops at M_a / k_r with the spring holding -M_a and storing
// M_a^2 / (2 k_r).
TEST(RollingElasticPlastic, ATorqueBelowTheCapComesToRestOnTheRollingSpring) {
  RollingOscillator o(true, kOverlap);
  const double applied_torque = 0.5 * o.limit;
  const double ramp = 20.0 * o.period();
  const auto applied = [&](double t) {
    return t >= ramp ? applied_torque : 0.5 * applied_torque * (1.0 - std::cos(M_PI * t / ramp));
  };
  const double dt = o.period() / 100.0;
  const auto steps = static_cast<int>(std::lround(25.0 * o.period() / dt));
  double max_angle = 0.0;
  for (int n = 0; n < steps; ++n) {
    o.step(dt, n * dt, applied);
    max_angle = std::max(max_angle, std::fabs(o.angle));
    ASSERT_FALSE(o.at_limit);
  }
  const double rest_angle = applied_torque / o.stiffness;
  std::printf("rest: angle %.6e (expected %.6e), max %.6e, rate x T %.3e, torque %.6e (%.6e), "
              "stored %.6e J (expected %.6e)\n",
              o.angle, rest_angle, max_angle, o.rate * o.period(), o.torque, -applied_torque,
              o.stored, 0.5 * applied_torque * applied_torque / o.stiffness);
  // The cosine ramp over T_ramp = 20 periods jumps in its second derivative at both ends,
  // which leaves an undamped residual oscillation of relative amplitude ~ (T / (2 T_ramp))^2 =
  // 6.3e-4 (measured 6.3e-4 in angle and torque): 1e-3 of the rest angle bounds it. A law without
  // a rest state (the constant torque) fails this at once: it has no stiffness and the rotation
  // grows without bound.
  EXPECT_NEAR(o.angle, rest_angle, 1e-3 * rest_angle);
  EXPECT_LT(max_angle, 1.001 * rest_angle);
  EXPECT_LT(std::fabs(o.rate) * o.period(), 1e-2 * rest_angle);
  EXPECT_NEAR(o.torque, -applied_torque, 1e-3 * applied_torque);
  const double expected_energy = 0.5 * applied_torque * applied_torque / o.stiffness;
  // Twice the torque's relative residual (measured 1.25e-3).
  EXPECT_NEAR(o.stored, expected_energy, 2e-3 * expected_energy);
  // Below the cap nothing is dissipated: the law's work is what the spring stores, up to the
  // law's rectangle rule (rolling_work = -M_{n+1} . w dt): k sum theta_{n+1} dtheta =
  // k theta^2 / 2 + (k/2) sum dtheta^2, an O(dt) excess (measured 6.2e-4; the backend's ledger
  // books the trapezoid instead). Bound 1e-3.
  std::printf("rest: (work - stored) / stored %.3e\n", (o.work - o.stored) / expected_energy);
  EXPECT_NEAR(o.work, o.stored, 1e-3 * expected_energy);
}

// (a) Above the cap: the spring yields at mu_r R* f_n and the sphere rolls on with the constant
// limiting torque, its angular acceleration (M_a - limit) / I; the plastic part dissipates
// limit x (theta - theta_yield).
TEST(RollingElasticPlastic, ATorqueAboveTheCapRollsAgainstTheConstantLimitingTorque) {
  RollingOscillator o(true, kOverlap);
  const double applied_torque = 2.0 * o.limit;
  const auto applied = [&](double) { return applied_torque; };
  const double dt = o.period() / 100.0;
  int steps = 0;
  for (; steps < 400; ++steps) o.step(dt, steps * dt, applied);
  ASSERT_TRUE(o.at_limit);
  const double rate_mid = o.rate, angle_mid = o.angle;
  for (int n = 0; n < 400; ++n) o.step(dt, (steps + n) * dt, applied);
  const double acceleration = (o.rate - rate_mid) / (400 * dt);
  const double expected = (applied_torque - o.limit) / o.inertia_effective;
  std::printf("yield: acceleration %.9e (expected %.9e), torque %.9e (limit %.9e)\n", acceleration,
              expected, o.torque, o.limit);
  // Once capped the torque is exactly -limit each step: only round-off remains (1e-9).
  EXPECT_NEAR(o.torque, -o.limit, 1e-12 * o.limit);
  EXPECT_NEAR(acceleration, expected, 1e-9 * expected);
  // Dissipated (work - stored) against limit (theta - theta_yield): the yield step and the
  // rectangle rule before it differ by at most one step's rotation at the limit over the
  // total rotation (25.6 rad): 1e-3 of limit x theta (measured 2.9e-5).
  const double dissipated = o.work - o.stored;
  const double theta_yield = o.limit / o.stiffness;
  std::printf("yield: dissipated %.6e J, limit x (theta - theta_y) %.6e J, angle %.3f rad\n",
              dissipated, o.limit * (o.angle - theta_yield), o.angle);
  EXPECT_NEAR(dissipated, o.limit * (o.angle - theta_yield), 1e-3 * o.limit * o.angle);
  EXPECT_NEAR(o.stored, 0.5 * o.limit * o.limit / o.stiffness, 1e-12 * o.stored);
  (void)angle_mid;
}

/// Period of the oscillator from the upward zero crossings of the rate, linearly interpolated
/// (the crossing of a sinusoid is where its curvature vanishes: the interpolation error is
/// O(dt^3), below the scheme's O(dt^2)).
double measured_period(RollingOscillator o, double dt, double amplitude_rate, int periods) {
  o.rate = amplitude_rate;  // start at theta = 0 with the rate: zero crossings of the angle
  const auto none = [](double) { return 0.0; };
  std::vector<double> crossings;
  double previous = o.angle;
  for (int n = 0; crossings.size() < static_cast<std::size_t>(periods + 1); ++n) {
    o.step(dt, n * dt, none);
    if (previous < 0.0 && o.angle >= 0.0) {
      crossings.push_back(n * dt + dt * (-previous) / (o.angle - previous));
    }
    previous = o.angle;
    if (n > 1000000) break;
  }
  return (crossings.back() - crossings.front()) / periods;
}

// (b) Two free equal spheres (I_eff = I/2): small-amplitude rolling oscillation at
// 2 pi sqrt(I_eff / k_r); the step error is second order (the scheme is leapfrog on a linear
// spring: T_dt = T (omega dt / 2) / asin(omega dt / 2)).
TEST(RollingElasticPlastic, RollingOscillationPeriodIsTwoPiRootIEffOverKrAtSecondOrder) {
  RollingOscillator o(false, kOverlap);
  const double exact = o.period();
  // Amplitude 10 % of the yield angle: linear (the cap is never reached).
  const double amplitude_rate = 0.1 * (o.limit / o.stiffness) * (2.0 * M_PI / exact);
  std::vector<double> inverse_dt, errors;
  for (double per_period : {10.0, 20.0, 40.0}) {
    const double dt = exact / per_period;
    const double t = measured_period(o, dt, amplitude_rate, 10);
    const double omega_dt = 2.0 * M_PI / per_period;
    const double leapfrog = exact * (0.5 * omega_dt) / std::asin(0.5 * omega_dt);
    std::printf("period: %2.0f steps: %.9e s (exact %.9e, leapfrog %.9e), error %.3e\n", per_period,
                t, exact, leapfrog, (t - exact) / exact);
    inverse_dt.push_back(1.0 / dt);
    errors.push_back(std::fabs(t - exact) / exact);
    // The discrete closed form up to the crossing interpolation, O((omega dt)^3): bounded by
    // 1e-3 (omega dt)^3 (measured 5e-4, 3.5e-4 and 3e-5 of it at 10, 20, 40 steps per period).
    EXPECT_NEAR(t, leapfrog, 1e-3 * std::pow(omega_dt, 3.0) * exact);
  }
  const double order = convergence_order(inverse_dt, errors);
  std::printf("period: order %.3f\n", order);
  EXPECT_NEAR(order, 2.0, 0.05);  // leapfrog's error (omega dt)^2 / 24 + O(dt^4): order 2
  EXPECT_LT(errors.back(), 1.5e-3);  // (2 pi / 40)^2 / 24 = 1.03e-3
}

/// A sphere resting on the plane z = 0 under gravity (at its static Hertz overlap), frictionless
/// (mu = 0: no tangential force), spinning about x: the rolling spring is the only torque.
Scene spinning_on_a_plane(double time_step, double spin) {
  Scene scene;
  scene.materials.push_back(rolling_material(RollingModel::elastic_plastic, kRollingFriction));
  const double mass = sphere_mass(kRadius, kDensity);
  const double g = 9.81;
  const double e_star = 1.0 / (2.0 * (1.0 - kPoisson * kPoisson) / kYoungs);
  const double overlap = std::pow(3.0 * mass * g / (4.0 * e_star * std::sqrt(kRadius)), 2.0 / 3.0);
  scene.particles.add({0.0, 0.0, kRadius - overlap}, kRadius, 0, {}, {spin, 0.0, 0.0});
  Plane floor;
  floor.name = "floor";
  floor.point = {0.0, 0.0, 0.0};
  floor.normal = {0.0, 0.0, 1.0};
  scene.planes.push_back(floor);
  scene.gravity = {0.0, 0.0, -g};
  scene.time.step = time_step;
  return scene;
}

// (b) and (d) through the CPU backend: the sphere-plane rolling oscillation at
// 2 pi sqrt(I / k_r), R* = R; the rotational energy goes into the rolling spring and back, and
// the ledger (with the stored rolling energy) closes.
TEST(RollingElasticPlastic, SphereOnAPlaneOscillatesAtTheRollingPeriodAndTheLedgerCloses) {
  const double mass = sphere_mass(kRadius, kDensity);
  const double inertia = 0.4 * mass * kRadius * kRadius;
  const double e_star = 1.0 / (2.0 * (1.0 - kPoisson * kPoisson) / kYoungs);
  const double overlap = std::pow(3.0 * mass * 9.81 / (4.0 * e_star * std::sqrt(kRadius)), 2.0 / 3.0);
  const double normal_stiffness = 2.0 * e_star * std::sqrt(kRadius * overlap);
  const double stiffness =
      2.25 * normal_stiffness * kRollingFriction * kRollingFriction * kRadius * kRadius;
  const double limit = kRollingFriction * kRadius * mass * 9.81;
  const double exact = 2.0 * M_PI * std::sqrt(inertia / stiffness);
  const double spin = 0.1 * (limit / stiffness) * (2.0 * M_PI / exact);
  std::vector<double> inverse_dt, errors, dissipated;
  for (double per_period : {20.0, 40.0}) {
    const double dt = exact / per_period;
    auto backend = make_cpu_dem_backend(spinning_on_a_plane(dt, spin), {});
    const EnergyReport e0 = backend->energies();
    std::vector<double> crossings;
    double previous = spin, max_error = 0.0;
    for (int n = 1; crossings.size() < 6 && n < 100000; ++n) {
      backend->advance(1);
      const double w = backend->read_particles().particles.angular_velocity[0].x;
      // Downward crossings of w (the first is a quarter period in).
      if (previous > 0.0 && w <= 0.0) crossings.push_back(dt * (n - 1 + previous / (previous - w)));
      previous = w;
      const EnergyReport e = backend->energies();
      const double rotational0 = e0.rotational_kinetic;
      max_error = std::max(max_error, std::fabs(e.mechanical() + e.dissipated() -
                                                e.work_by_moving_walls - e0.mechanical() -
                                                e0.dissipated()) / rotational0);
    }
    ASSERT_EQ(crossings.size(), 6u);
    const double t = (crossings.back() - crossings.front()) / 5.0;
    const EnergyReport e = backend->energies();
    std::printf("plane: %2.0f steps: period %.6e (exact %.6e), error %.2e, closure %.2e of the "
                "spin energy, rolling stored %.3e J, rolling dissipated %.2e J\n",
                per_period, t, exact, (t - exact) / exact, max_error, e.rolling_elastic,
                e.rolling_friction_work);
    inverse_dt.push_back(1.0 / dt);
    errors.push_back(std::fabs(t - exact) / exact);
    // The closure: the stored rolling energy M^2 / (2 k_r) and the kinetic energy are sampled at
    // full steps, where leapfrog's energy oscillates about its conserved shadow energy with
    // relative amplitude (omega dt)^2 / 4 (the trapezoid of -M . w books the same bounded
    // oscillation): measured 0.256 and 0.252 (omega dt)^2 at 20 and 40 steps. Bound 0.3.
    const double omega_dt_sq = std::pow(2.0 * M_PI / per_period, 2.0);
    EXPECT_LT(max_error, 0.3 * omega_dt_sq);
    // Below the cap the law dissipates nothing: what the ledger books as rolling friction is
    // an O(dt^2) step error of the trapezoid against the stored energy (measured 5.0e-2 and
    // 1.2e-2 of the spin energy, 0.50 (omega dt)^2 at both steps). Bound 0.6 (omega dt)^2.
    EXPECT_LT(std::fabs(e.rolling_friction_work), 0.6 * omega_dt_sq * e0.rotational_kinetic);
    dissipated.push_back(std::fabs(e.rolling_friction_work));
  }
  const double order = convergence_order(inverse_dt, errors);
  std::printf("plane: period order %.3f\n", order);
  // As the law-level case: leapfrog (ω dt)^2/24; the backend samples w at full steps.
  EXPECT_NEAR(order, 2.0, 0.1);
  EXPECT_LT(errors.back(), 1.5e-3);
  // The booked rolling friction falls at second order (x 1/4 per halving; measured 4.0): a step
  // error, not a dissipation of the law.
  EXPECT_GT(dissipated[0] / dissipated[1], 3.5);
}

/// 3 x 3 x 6 spheres of radius 4-6 mm above a floor inside four walls (as the energy-balance
/// test's bed), with friction 0.5, restitution 0.5 and the elastic-plastic rolling law.
Scene rolling_bed(RollingModel model, double rolling_friction, double time_step) {
  return walled_settling_bed(rolling_material(model, rolling_friction, 0.5, 0.5), time_step);
}

double balance(const EnergyReport& e) {
  return e.mechanical() + e.dissipated() - e.work_by_moving_walls;
}

// (d) The ledger of a settling bed with the elastic-plastic law on sphere-sphere and
// sphere-plane contacts: it closes at second order in dt, the settled bed holds rolling
// springs (stored energy > 0: the rest state), and the cap has dissipated.
TEST(RollingElasticPlastic, LedgerWithTheStoredRollingEnergyClosesAtSecondOrder) {
  std::vector<double> inverse_dt, errors;
  EnergyReport last;
  for (double dt : {8e-6, 4e-6, 2e-6}) {
    auto backend = make_cpu_dem_backend(rolling_bed(RollingModel::elastic_plastic, 0.3, dt), {});
    const double e0 = balance(backend->energies());
    double max_error = 0.0;
    const auto steps = static_cast<std::int64_t>(std::llround(0.3 / dt));
    for (std::int64_t s = 0; s < steps; s += 50) {
      backend->advance(50);
      max_error = std::max(max_error, std::fabs(balance(backend->energies()) - e0) / std::fabs(e0));
    }
    last = backend->energies();
    std::printf("bed dt = %.1e: closure %.3e, kinetic %.2e + %.2e J, rolling stored %.3e J, "
                "rolling dissipated %.3e J, friction %.3e J\n",
                dt, max_error, last.translational_kinetic, last.rotational_kinetic,
                last.rolling_elastic, last.rolling_friction_work, last.friction_work);
    inverse_dt.push_back(1.0 / dt);
    errors.push_back(max_error);
  }
  const double order = convergence_order(inverse_dt, errors);
  std::printf("bed: closure order %.2f\n", order);
  // As the damped bed of dem_energy_balance_test (order 2.0 +- 0.1 there): the rolling spring
  // adds a trapezoid-booked power and a stored energy, both second order. If the stored part
  // were left out of the ledger, the error would not fall with dt (it is the state, not a step
  // error) and this fails.
  EXPECT_NEAR(order, 2.0, 0.2);
  EXPECT_LT(errors.back(), 1e-5);
  EXPECT_GT(last.rolling_elastic, 0.0);
  EXPECT_GT(last.rolling_friction_work, 0.0);
}

// (c) mu_r = 0 under the elastic-plastic model is bitwise the constant-torque run with mu_r = 0;
// the constant-torque law with a history slot is bitwise the law without and leaves it alone.
TEST(RollingElasticPlastic, ZeroRollingFrictionAndTheConstantTorqueLawAreBitwiseUnchanged) {
  auto a = make_cpu_dem_backend(rolling_bed(RollingModel::constant_torque, 0.0, 8e-6), {});
  auto b = make_cpu_dem_backend(rolling_bed(RollingModel::elastic_plastic, 0.0, 8e-6), {});
  a->advance(5000);
  b->advance(5000);
  const ParticleSnapshot sa = a->read_particles(), sb = b->read_particles();
  ASSERT_EQ(sa.particles.position.size(), sb.particles.position.size());
  EXPECT_EQ(std::memcmp(sa.particles.position.data(), sb.particles.position.data(), sa.particles.position.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(sa.particles.angular_velocity.data(), sb.particles.angular_velocity.data(),
                        sa.particles.angular_velocity.size() * sizeof(Vec3)),
            0);
  EXPECT_EQ(balance(a->energies()), balance(b->energies()));

  const Material m = rolling_material(RollingModel::constant_torque, kRollingFriction, 0.5, 0.5);
  const PairProperties pair = make_pair_properties(m, m, nullptr);
  ContactKinematics k;
  k.normal = {0.0, 0.0, 1.0};
  k.overlap = kOverlap;
  k.effective_radius = 0.5 * kRadius;
  k.effective_mass = 0.5 * sphere_mass(kRadius, kDensity);
  k.relative_velocity = {0.01, -0.02, 0.003};
  k.relative_angular_velocity = {0.7, 0.2, -0.4};
  Vec3 xi_a{1e-6, 0.0, 0.0}, xi_b = xi_a;
  Vec3 untouched{3.0, 4.0, 5.0};
  const ContactResponse ra = hertz_mindlin(pair, k, xi_a, 1e-5);
  const ContactResponse rb = hertz_mindlin(pair, k, xi_b, 1e-5, &untouched);
  EXPECT_EQ(std::memcmp(&ra.force, &rb.force, sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(&ra.rolling_torque, &rb.rolling_torque, sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(&xi_a, &xi_b, sizeof(Vec3)), 0);
  EXPECT_EQ(untouched.x, 3.0);
  EXPECT_EQ(ra.rolling_elastic_energy, 0.0);
}

// The stored torque turns with the contact (kept in the tangent plane, magnitude kept), as xi.
TEST(RollingElasticPlastic, TheStoredTorqueStaysInTheTangentPlaneAsTheContactTurns) {
  const Material m = rolling_material(RollingModel::elastic_plastic, kRollingFriction);
  const PairProperties pair = make_pair_properties(m, m, nullptr);
  ContactKinematics k;
  const double angle = 0.01;  // the normal turned by 10 mrad about y
  k.normal = {std::sin(angle), 0.0, std::cos(angle)};
  k.overlap = kOverlap;
  k.effective_radius = 0.5 * kRadius;
  k.effective_mass = 0.5 * sphere_mass(kRadius, kDensity);
  Vec3 xi, history{1e-4, 0.0, 0.0};  // stored with the old normal (0, 0, 1), below the cap
  const ContactResponse r = hertz_mindlin(pair, k, xi, 1e-5, &history);
  EXPECT_NEAR(dot(history, k.normal), 0.0, 1e-18);
  EXPECT_NEAR(norm(history), 1e-4, 1e-16);  // no rolling rate: only rotated (round-off)
  EXPECT_EQ(r.rolling_torque.x, history.x);
}

// (e) A mesh or capsule wall pair with rolling friction under the elastic-plastic law is refused
// (those contacts keep no rolling history); planes are supported.
TEST(RollingElasticPlastic, MeshAndCapsuleWallPairsUnderTheElasticPlasticLawAreRefused) {
  Scene scene = spinning_on_a_plane(1e-5, 0.0);
  EXPECT_NO_THROW(make_cpu_dem_backend(scene, {}));
  Scene with_mesh = scene;
  TriangleMesh mesh;
  mesh.name = "dish";
  mesh.vertices = {{0.5, 0.5, 0.0}, {0.6, 0.5, 0.0}, {0.5, 0.6, 0.0}};
  mesh.triangles = {{0, 1, 2}};
  mesh.material = 0;
  with_mesh.meshes.push_back(mesh);
  try {
    make_cpu_dem_backend(with_mesh, {});
    ADD_FAILURE() << "no InvalidSceneError";
  } catch (const InvalidSceneError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("meshes[0]"), std::string::npos) << message;
    EXPECT_NE(message.find("elastic_plastic"), std::string::npos) << message;
  }
  Scene with_capsule = scene;
  CapsuleChain chain;
  chain.name = "strut";
  chain.nodes = {{0.5, 0.5, 0.1}, {0.6, 0.5, 0.1}};
  chain.segments = {{0, 1}};
  chain.radii = {0.01};
  chain.material = 0;
  with_capsule.capsules.push_back(chain);
  try {
    make_cpu_dem_backend(with_capsule, {});
    ADD_FAILURE() << "no InvalidSceneError";
  } catch (const InvalidSceneError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("capsules[0]"), std::string::npos) << message;
  }
  // The same mesh with the pair's rolling friction overridden to 0 runs.
  Scene smooth = with_mesh;
  smooth.materials.push_back(smooth.materials[0]);
  smooth.materials[1].name = "wall";
  smooth.meshes[0].material = 1;
  MaterialPairOverride o;
  o.material_a = 0;
  o.material_b = 1;
  o.rolling_friction = 0.0;
  smooth.pair_overrides.push_back(o);
  EXPECT_NO_THROW(make_cpu_dem_backend(smooth, {}));
}

}  // namespace
}  // namespace touchdown::verification

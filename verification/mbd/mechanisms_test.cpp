// Conservative mechanisms: a double pendulum (open chain), a four-bar linkage and a slider-crank
// (closed loops with redundant planar constraints). Energy must be conserved to the integrator's
// accuracy (second order, no drift), constraints must hold to the projection tolerance, and the
// slider-crank's revolution period must match an independent reduced (one-coordinate) solution.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "mechanism_builders.hpp"
#include "pendulum_reference.hpp"
#include "touchdown/mbd/multibody_system.hpp"

namespace touchdown::mbd {
namespace {

constexpr double gravity = 9.81;

struct RunStatistics {
  double max_energy_error = 0.0;        // J, max |E(t) - E(0)|
  double max_position_violation = 0.0;  // m or dimensionless
  double max_velocity_violation = 0.0;  // m/s or rad/s
  double mean_shift = 0.0;              // J, largest |mean of a window - mean of the first|
};

// Runs `windows` windows of `window` seconds; the energy error's mean per window exposes a secular
// drift (it would move by the drift), its maximum the bounded oscillation.
RunStatistics run(const MultibodyDescription& d, double dt, double window, int windows) {
  MultibodySystem system(d, MultibodySettings{dt});
  const double e0 = system.energy().mechanical();
  const auto steps = static_cast<std::int64_t>(std::llround(window / dt));
  RunStatistics s;
  double first_mean = 0.0;
  for (int w = 0; w < windows; ++w) {
    double mean = 0.0;
    for (std::int64_t i = 0; i < steps; ++i) {
      system.step();
      const double err = system.energy().mechanical() - e0;
      mean += err / static_cast<double>(steps);
      s.max_energy_error = std::max(s.max_energy_error, std::abs(err));
      s.max_position_violation = std::max(s.max_position_violation, system.position_violation());
      s.max_velocity_violation = std::max(s.max_velocity_violation, system.velocity_violation());
    }
    if (w == 0) first_mean = mean;
    s.mean_shift = std::max(s.mean_shift, std::abs(mean - first_mean));
  }
  return s;
}

// The assertions shared by the conservative mechanisms; see docs/verification/mbd.md.
void expect_conservative(const char* what, const MultibodyDescription& d, double energy_scale) {
  const RunStatistics longer = run(d, 1e-3, 5.0, 8);  // 40 s at dt = 1e-3
  const RunStatistics fine = run(d, 5e-4, 5.0, 1);    // 5 s at dt = 5e-4
  const RunStatistics coarse = run(d, 1e-3, 5.0, 1);  // the same 5 s at dt = 1e-3
  std::printf(
      "[ measured ] %s: max |dE|/E %.3e over 40 s (dt 1e-3), window-mean shift %.3e J, "
      "max |dE| over 5 s %.3e J (dt 1e-3) / %.3e J (dt 5e-4) = %.2f; position violation "
      "%.2e, velocity violation %.2e\n",
      what, longer.max_energy_error / energy_scale, longer.mean_shift, coarse.max_energy_error,
      fine.max_energy_error, coarse.max_energy_error / fine.max_energy_error,
      longer.max_position_violation, longer.max_velocity_violation);
  // Bounded O(dt^2) error: measured 7.6e-5 (double pendulum), 9.2e-6 (four-bar) and 1.5e-4
  // (slider-crank at 15 rad/s) relative at dt = 1e-3; 5e-4 leaves a factor 3.3 or more.
  EXPECT_LT(longer.max_energy_error / energy_scale, 5e-4);
  // Second order: halving dt divides the error by 4 (3.99 measured); [3, 5.5] admits the
  // higher-order terms but rejects first order (2) and a fixed floor (1).
  const double ratio = coarse.max_energy_error / fine.max_energy_error;
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.5);
  // No drift: a drifting scheme shifts the window means by the amount it drifts. Measured shifts
  // are below 4 % of the oscillation amplitude; 10 % leaves room for the chaotic double pendulum.
  EXPECT_LT(longer.mean_shift, 0.1 * longer.max_energy_error);
  // The projection stops only when every residual is at or below the tolerance.
  EXPECT_LE(longer.max_position_violation, MultibodySettings{}.constraint_tolerance);
  // The velocity projection is linear and exact up to round-off (3e-15 measured).
  EXPECT_LT(longer.max_velocity_violation, 1e-12);
}

MultibodyDescription double_pendulum() {
  MultibodyDescription d;
  d.gravity = {0.0, -gravity, 0.0};
  // Both links horizontal at rest: a chaotic motion through large angles.
  d.bodies.push_back(test::slender_link("upper", {0, 0, 0}, {1, 0, 0}, 1.0));
  d.bodies.push_back(test::slender_link("lower", {1, 0, 0}, {2, 0, 0}, 1.0));
  d.joints.push_back(test::pin("shoulder", ground_body, 0, {0, 0, 0}));
  d.joints.push_back(test::pin("elbow", 0, 1, {1, 0, 0}));
  return d;
}

TEST(DoublePendulum, EnergyIsConservedToSecondOrderWithoutDrift) {
  // Energy scale: the drop of both links' centres of mass from horizontal, (0.5 + 1.5) m g.
  expect_conservative("double pendulum", double_pendulum(), 2.0 * gravity);
}

TEST(FourBar, ClosedLoopWithRedundantPinsHasRankSeventeen) {
  MultibodySystem system(test::four_bar(0.3, 6.0, gravity), MultibodySettings{1e-3});
  EXPECT_EQ(system.constraint_count(), 20);
  EXPECT_EQ(system.constraint_rank(), 17);
  system.advance(1000);
  EXPECT_EQ(system.constraint_rank(), 17);
}

TEST(FourBar, ClosedLoopConservesEnergyAndKeepsItsConstraints) {
  const MultibodyDescription d = test::four_bar(0.3, 6.0, gravity);
  MultibodySystem probe(d, MultibodySettings{1e-3});
  const MultibodyEnergy e = probe.energy();
  expect_conservative("four-bar", d, e.kinetic() + 4.5 * gravity * 1.0);
}

// Slider-crank: crank r = 0.3 m (1 kg) on a ground pin, rod l = 1 m (2 kg), a 3 kg slider on a
// prismatic joint along x through the crank pivot, pins along z, gravity -y. 20 equations, rank
// 17. Its exact motion has one coordinate, the crank angle phi, with kinetic energy
// M(phi) phidot^2 / 2 and potential V(phi), so one revolution takes
// T = integral_0^2pi sqrt(M / (2 (E - V))) dphi, a smooth periodic integrand for which the
// trapezoidal rule converges exponentially: an independent reference for the closed loop.
struct SliderCrank {
  double r = 0.3, l = 1.0, m1 = 1.0, m2 = 2.0, m3 = 3.0;
  double i1 = test::slender_link_transverse_inertia(1.0, 0.3);
  double i2 = test::slender_link_transverse_inertia(2.0, 1.0);
  double i3 = 3.0 * (0.01 + 0.01) / 12.0;  // 0.1 m cube

  struct Kinematics {
    Vec3 g1, g2, b;     // crank and rod centres, slider (pin B)
    Vec3 dg1, dg2, db;  // their derivatives with respect to phi
    double psi, dpsi;   // rod angle and d psi / d phi
  };
  Kinematics at(double phi) const {
    Kinematics k;
    const Vec3 p{r * std::cos(phi), r * std::sin(phi), 0};
    const Vec3 dp{-r * std::sin(phi), r * std::cos(phi), 0};
    const double s = -r / l * std::sin(phi);
    k.psi = std::asin(s);
    k.dpsi = -r / l * std::cos(phi) / std::cos(k.psi);
    const Vec3 e{std::cos(k.psi), std::sin(k.psi), 0};
    const Vec3 de{-std::sin(k.psi) * k.dpsi, std::cos(k.psi) * k.dpsi, 0};
    k.g1 = 0.5 * p;
    k.dg1 = 0.5 * dp;
    k.g2 = p + 0.5 * l * e;
    k.dg2 = dp + 0.5 * l * de;
    k.b = p + l * e;
    k.db = dp + l * de;
    return k;
  }
  double generalized_mass(double phi) const {
    const Kinematics k = at(phi);
    return m1 * squared_norm(k.dg1) + i1 + m2 * squared_norm(k.dg2) + i2 * k.dpsi * k.dpsi +
           m3 * squared_norm(k.db) + 0.0 * i3;
  }
  double potential(double phi) const {
    const Kinematics k = at(phi);
    return gravity * (m1 * k.g1.y + m2 * k.g2.y + m3 * k.b.y);
  }
  double revolution_period(double crank_rate) const {
    const double energy = 0.5 * generalized_mass(0.0) * crank_rate * crank_rate + potential(0.0);
    const int n = 4096;
    double t = 0.0;
    for (int i = 0; i < n; ++i) {
      const double phi = 2.0 * M_PI * i / n;
      t += std::sqrt(generalized_mass(phi) / (2.0 * (energy - potential(phi))));
    }
    return t * 2.0 * M_PI / n;
  }
  MultibodyDescription description(double crank_rate) const {
    const Kinematics k = at(0.0);
    const Vec3 p{r, 0, 0};
    MultibodyDescription d;
    d.gravity = {0.0, -gravity, 0.0};
    d.bodies.push_back(test::slender_link("crank", {0, 0, 0}, p, m1));
    d.bodies.push_back(test::slender_link("rod", p, k.b, m2));
    RigidBody slider;
    slider.name = "slider";
    slider.mass = m3;
    slider.inertia = {i3, i3, i3, 0, 0, 0};
    slider.position = k.b;
    d.bodies.push_back(slider);
    // Consistent initial velocities from the kinematics.
    d.bodies[0].velocity = crank_rate * k.dg1;
    d.bodies[0].angular_velocity = {0, 0, crank_rate};
    d.bodies[1].velocity = crank_rate * k.dg2;
    d.bodies[1].angular_velocity = {0, 0, crank_rate * k.dpsi};
    d.bodies[2].velocity = crank_rate * k.db;
    d.joints.push_back(test::pin("crank pivot", ground_body, 0, {0, 0, 0}));
    d.joints.push_back(test::pin("crank pin", 0, 1, p));
    d.joints.push_back(test::pin("wrist pin", 1, 2, k.b));
    Joint guide;
    guide.name = "guide";
    guide.type = JointType::prismatic;
    guide.body_a = ground_body;
    guide.body_b = 2;
    guide.point = k.b;
    guide.axis = {1, 0, 0};
    d.joints.push_back(guide);
    return d;
  }
};

// Mean time of the first three crank revolutions, from Hermite-interpolated crossings of 2 pi k.
double measured_revolution_period(const MultibodyDescription& d, double dt) {
  MultibodySystem system(d, MultibodySettings{dt});
  double previous_angle = system.joint_coordinate(0);
  double previous_rate = system.body_state(0).angular_velocity.z;
  int revolutions = 0;
  double t_last = 0.0;
  while (revolutions < 3) {
    // The reference requires full revolutions; stop rather than loop if the crank swings back.
    if (system.time() > 10.0) throw std::runtime_error("the crank did not complete 3 revolutions");
    const double t0 = system.time();
    system.step();
    const double angle = system.joint_coordinate(0);
    const double rate = system.body_state(0).angular_velocity.z;
    const double target = 2.0 * M_PI * (revolutions + 1);
    if (angle >= target) {
      t_last = test::hermite_zero_crossing(t0, previous_angle - target, previous_rate,
                                           system.time(), angle - target, rate);
      ++revolutions;
    }
    previous_angle = angle;
    previous_rate = rate;
  }
  return t_last / 3.0;
}

TEST(SliderCrank, RevolutionPeriodMatchesReducedOneCoordinateSolution) {
  const SliderCrank sc;
  // 15 rad/s: the kinetic energy at phi = 0 (10 J) exceeds the potential rise (4.4 J), so the
  // crank revolves.
  const double crank_rate = 15.0;
  const double exact = sc.revolution_period(crank_rate);
  MultibodySystem probe(sc.description(crank_rate), MultibodySettings{1e-3});
  EXPECT_EQ(probe.constraint_count(), 20);
  EXPECT_EQ(probe.constraint_rank(), 17);
  // The initial velocities are consistent, so the projection must not change the energy.
  EXPECT_NEAR(probe.energy().mechanical(),
              0.5 * sc.generalized_mass(0.0) * crank_rate * crank_rate + sc.potential(0.0), 1e-12);
  std::vector<double> errors;
  for (double dt : {2e-3, 1e-3, 5e-4}) {
    errors.push_back(measured_revolution_period(sc.description(crank_rate), dt) / exact - 1.0);
  }
  const double order = std::log2(errors[1] / errors[2]);
  const double extrapolated = (4.0 * errors[2] - errors[1]) / 3.0;  // Richardson, O(dt^4) left
  std::printf(
      "[ measured ] slider-crank revolution period %.9f s (reduced solution); relative "
      "errors %.3e, %.3e, %.3e at dt 2e-3, 1e-3, 5e-4; order %.3f; Richardson-"
      "extrapolated error %.2e\n",
      exact, errors[0], errors[1], errors[2], order, extrapolated);
  // Second-order convergence (2.00 measured on both halvings) ...
  EXPECT_NEAR(order, 2.0, 0.1);
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 2.0, 0.1);
  // ... to the independent solution itself: the extrapolated limit agrees to the O(dt^4) remainder
  // (3e-8 measured; a wrong mass matrix or constraint force would leave an O(1) offset).
  EXPECT_LT(std::abs(extrapolated), 1e-6);
  EXPECT_LT(std::abs(errors[2]), 5e-5);  // 2.7e-5 measured at dt = 5e-4
}

TEST(SliderCrank, ClosedLoopConservesEnergyAndKeepsItsConstraints) {
  const SliderCrank sc;
  const MultibodyDescription d = sc.description(15.0);
  MultibodySystem probe(d, MultibodySettings{1e-3});
  expect_conservative("slider-crank", d, probe.energy().kinetic());
}

}  // namespace
}  // namespace touchdown::mbd

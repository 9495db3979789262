// What a load cell reads: joint reactions (MultibodySystem::joint_reaction, the velocity-stage
// multipliers) and spring-damper forces (spring_output) against closed forms: bodies at rest, a
// swinging physical pendulum, a link held by a hinge and a spring, and the momentum balance of a
// closed-loop four-bar with redundant pins.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mechanism_builders.hpp"
#include "touchdown/mbd/multibody_system.hpp"

namespace touchdown::mbd {
namespace {

constexpr double gravity = 9.81;

double distance(Vec3 a, Vec3 b) { return norm(a - b); }

// A body of mass m with its centre `arm` from a ground joint at the origin, at rest, gravity -y.
MultibodyDescription held_body(JointType type, Vec3 arm, double mass) {
  MultibodyDescription d;
  d.gravity = {0.0, -gravity, 0.0};
  RigidBody body;
  body.name = "body";
  body.mass = mass;
  body.inertia = {0.3, 0.2, 0.25, 0.0, 0.0, 0.0};
  body.position = arm;
  d.bodies.push_back(body);
  Joint j;
  j.name = "joint";
  j.type = type;
  j.body_a = ground_body;
  j.body_b = 0;
  j.point = {0.0, 0.0, 0.0};
  j.point_b = arm;  // distance joints only
  d.joints.push_back(j);
  return d;
}

TEST(JointReaction, BodyHangingAtRestCarriesItsWeightInEveryJointType) {
  const double m = 3.0;
  for (JointType type : {JointType::revolute, JointType::spherical, JointType::distance,
                         JointType::fixed, JointType::prismatic}) {
    // Hanging straight below the joint (the prismatic slides along z, across gravity; the fixed
    // joint also as a cantilever below).
    MultibodySystem system(held_body(type, {0.0, -0.5, 0.0}, m), MultibodySettings{1e-3});
    system.advance(200);
    const JointReaction r = system.joint_reaction(0);
    // At rest the reaction balances the weight exactly: the error is the round-off of the
    // multiplier solve (m g = 29 N; 1e-9 N is about 1e5 ulps of it, a generous round-off bound)
    // plus the projection tolerance's 1e-11 m residual (no stiffness acts on it).
    const Vec3 weight{0.0, -m * gravity, 0.0};
    EXPECT_LT(distance(r.force_on_b, -1.0 * weight), 1e-9) << static_cast<int>(type);
    EXPECT_LT(distance(r.force_on_a, weight), 1e-9) << static_cast<int>(type);
    // The reaction's moment about the body's centre vanishes: the weight acts there.
    EXPECT_LT(norm(r.torque_on_b), 1e-9) << static_cast<int>(type);
    EXPECT_LT(norm(system.body_state(0).velocity), 1e-9) << static_cast<int>(type);
  }
}

TEST(JointReaction, CantileverCarriesTheWeightsMomentAboutTheJoint) {
  const double m = 3.0;
  const Vec3 arm{0.8, 0.1, 0.0};
  MultibodySystem system(held_body(JointType::fixed, arm, m), MultibodySettings{1e-3});
  system.advance(200);
  const JointReaction r = system.joint_reaction(0);
  // Statics about the joint point: the moment on the body balances arm x weight.
  const Vec3 weight{0.0, -m * gravity, 0.0};
  const Vec3 expected_moment = -1.0 * cross(arm, weight);  // (0, 0, 0.8 m g)
  std::printf("[ measured ] cantilever: moment on b %.12f N m (closed form %.12f)\n",
              r.moment_on_b.z, expected_moment.z);
  EXPECT_LT(distance(r.force_on_b, -1.0 * weight), 1e-9);
  EXPECT_LT(distance(r.moment_on_b, expected_moment), 1e-9);  // round-off, as above
  // Ground's side: the opposite force, and about the same point the opposite moment.
  EXPECT_LT(distance(r.moment_on_a, -1.0 * expected_moment), 1e-9);
  EXPECT_LT(distance(r.point_a, r.point_b), 1e-10);
}

// Physical pendulum: m = 1, centre d = 0.5 m below a ground hinge, I_c = 0.25 kg m^2 (about z),
// released from theta0. Gravity -y, the swing in the x-y plane.
struct SwingError {
  double worst_state = 0.0;   // max over the swing of |F - F_exact, mean of the step's ends|, N
  double bottom_error = 0.0;  // |F_y - (m g + m d omega_b^2)| over the step across the bottom, N
  double bottom_bound = 0.0;  // the bound on it from the step (see below), N
  double omega_max = 0.0;
};

SwingError swing(double theta0, double h) {
  const double m = 1.0, d_com = 0.5, ic = 0.25, io = ic + m * d_com * d_com;
  MultibodyDescription desc;
  desc.gravity = {0.0, -gravity, 0.0};
  RigidBody body;
  body.name = "link";
  body.mass = m;
  body.inertia = {ic, ic, ic, 0.0, 0.0, 0.0};
  body.position = {d_com * std::sin(theta0), -d_com * std::cos(theta0), 0.0};
  desc.bodies.push_back(body);
  desc.joints.push_back(test::pin("hinge", ground_body, 0, {0.0, 0.0, 0.0}));
  MultibodySystem system(desc, MultibodySettings{h});
  SwingError out;
  const double omega_bottom = std::sqrt(2.0 * m * gravity * d_com * (1.0 - std::cos(theta0)) / io);
  out.omega_max = omega_bottom;
  const Vec3 g{0.0, -gravity, 0.0};
  // Newton for the centre at a state: m a = F + m g with a = -omega^2 r + alpha x r and
  // alpha = (r x m g) / I_o (rotation about the fixed hinge).
  auto exact_reaction = [&](const BodyState& s) {
    const Vec3 arm = s.position;
    const double omega = s.angular_velocity.z;
    const Vec3 alpha = cross(arm, m * g) / io;
    return m * (-omega * omega * arm + cross(alpha, arm)) - m * g;
  };
  auto angle = [](const BodyState& s) { return std::atan2(s.position.x, -s.position.y); };
  BodyState before = system.body_state(0);
  // A quarter period and a little (T/4 < 0.6 s for these swings): the bottom is passed once.
  const auto steps = static_cast<std::int64_t>(std::llround(0.6 / h));
  for (std::int64_t n = 0; n < steps; ++n) {
    system.step();
    const BodyState after = system.body_state(0);
    const JointReaction r = system.joint_reaction(0);
    // The reaction is the step's mean: against the mean of the closed form at the step's ends
    // (the trapezoidal mean, second order like the mid-step value).
    const Vec3 exact = 0.5 * (exact_reaction(before) + exact_reaction(after));
    out.worst_state = std::max(out.worst_state, distance(r.force_on_b, exact));
    if (angle(before) > 0.0 && angle(after) <= 0.0) {  // the step across the bottom
      out.bottom_error = std::abs(r.force_on_b.y - (m * gravity + m * d_com * omega_bottom *
                                                                       omega_bottom));
      // Bound: within the step the angle is at most omega_b h from the bottom, where the vertical
      // reaction F_y(theta) = m g cos theta (1 + 2 m d^2 / I_o) + const is flat, so
      // |F_y(theta) - F_y(0)| <= m g (1 + 2 m d^2 / I_o) theta^2 / 2, doubled for the tangential
      // part's vertical component (of the same order); the energy error dE of the run shifts
      // omega^2 by 2 dE / I_o, i.e. F_y by 2 m d dE / I_o.
      const double dtheta = omega_bottom * h;
      out.bottom_bound = 2.0 * m * gravity * (1.0 + 2.0 * m * d_com * d_com / io) * 0.5 *
                             dtheta * dtheta +
                         2.0 * m * d_com * std::abs(system.energy().balance_error()) / io;
    }
    before = after;
  }
  return out;
}

TEST(JointReaction, SwingingPendulumMatchesNewtonToSecondOrder) {
  const double theta0 = M_PI / 2.0;  // horizontal release: the hinge load goes from m g / 2 to 2 m g
  const double h = 2e-3;
  const SwingError coarse = swing(theta0, h);
  const SwingError fine = swing(theta0, 0.5 * h);
  const double wh = coarse.omega_max * h;
  std::printf(
      "[ measured ] swinging pendulum from 90 deg: largest |F - F_exact| %.3e N at dt = %g s, "
      "%.3e N at dt/2 (ratio %.2f; (omega_max dt)^2 m g = %.3e N); at the bottom %.3e N (bound "
      "%.3e N), at dt/2 %.3e N (bound %.3e N)\n",
      coarse.worst_state, h, fine.worst_state, coarse.worst_state / fine.worst_state,
      wh * wh * gravity, coarse.bottom_error, coarse.bottom_bound, fine.bottom_error,
      fine.bottom_bound);
  // The step's mean reaction is second order: the error falls 4x per halving of the step (3.5
  // to 4.5 allows the higher-order remainder; either stage's multiplier alone gives 2x) ...
  EXPECT_GT(coarse.worst_state / fine.worst_state, 3.5);
  EXPECT_LT(coarse.worst_state / fine.worst_state, 4.5);
  // ... and of the size of the step's error, (omega h)^2 times the load scale m g: a
  // coefficient below 1 (measured printed above).
  EXPECT_LT(coarse.worst_state, wh * wh * gravity);
  // The closed form at the bottom, m g + m d omega_b^2 = 2 m g, within the bound derived from
  // the step (the angle off the bottom and the energy error) plus the state error above.
  EXPECT_GT(coarse.bottom_bound, 0.0);  // the bottom was crossed
  EXPECT_LT(coarse.bottom_error, coarse.bottom_bound + coarse.worst_state);
  EXPECT_LT(fine.bottom_error, fine.bottom_bound + fine.worst_state);
}

// A horizontal link (2 kg, 1 m along x) on a ground hinge at its left end (axis z), held at its
// right end by a vertical spring-damper from a ground point 1 m above: released with the spring
// at its free length, it settles where the spring carries the load.
TEST(SpringOutput, LinkOnHingeAndSpringSettlesWithTheSpringCarryingItsShare) {
  const double m = 2.0, k = 1.0e4;
  MultibodyDescription d;
  d.gravity = {0.0, -gravity, 0.0};
  d.bodies.push_back(test::slender_link("link", {0, 0, 0}, {1, 0, 0}, m));
  d.joints.push_back(test::pin("hinge", ground_body, 0, {0, 0, 0}));
  SpringDamper spring;
  spring.name = "spring";
  spring.body_a = ground_body;
  spring.body_b = 0;
  spring.point_a = {1.0, 1.0, 0.0};
  spring.point_b = {1.0, 0.0, 0.0};
  spring.stiffness = k;
  // Damping ratio 0.5 of the link's mode omega^2 = k L^2 / I_o (I_o about the hinge).
  const double io = test::slender_link_transverse_inertia(m, 1.0) + m * 0.25;
  const double omega = std::sqrt(k / io);
  spring.damping = 2.0 * 0.5 * io * omega;
  d.springs.push_back(spring);
  const double h = 1e-4;  // omega h = 0.012
  MultibodySystem system(d, MultibodySettings{h});
  // 0.5 s is 30 time constants 1 / (zeta omega): the motion has decayed by e^-30.
  system.advance(5000);
  const SpringOutput so = system.spring_output(0);
  const JointReaction r = system.joint_reaction(0);
  const BodyState s = system.body_state(0);
  // Statics in the settled geometry: moments about the hinge give the tension,
  // T |(P_b x n)_z| = m g x_c with n the spring's unit direction; the hinge takes the rest.
  const Vec3 n = (so.point_a - so.point_b) / norm(so.point_a - so.point_b);
  const double tension = m * gravity * s.position.x / std::abs(cross(so.point_b, n).z);
  std::printf("[ measured ] link on hinge and spring: tension %.9f N (statics %.9f N, m g / 2 = "
              "%.4f N), stretch %.4e m, hinge F_y %.9f N\n",
              so.tension, tension, 0.5 * m * gravity, so.length - 1.0, r.force_on_b.y);
  // Settled to e^-30 of the initial imbalance (m g / 2 = 9.8 N): 1e-9 N is far above that and
  // far below any modelling error (a factor 2 or a sign shows as ~10 N).
  EXPECT_NEAR(so.tension, tension, 1e-9 * m * gravity + 1e-9);
  EXPECT_NEAR(so.tension, k * (so.length - 1.0), 1e-9);  // the rate has died out
  EXPECT_LT(distance(so.force_on_b, so.tension * n), 1e-9);
  EXPECT_LT(distance(so.force_on_a, -1.0 * so.force_on_b), 1e-12);
  // The hinge carries the weight less the spring's force, and the three balance on the link.
  const Vec3 weight{0.0, -m * gravity, 0.0};
  EXPECT_LT(distance(r.force_on_b + so.force_on_b + weight, Vec3{}), 1e-9);
  EXPECT_NEAR(r.force_on_b.y, m * gravity - so.tension * n.y, 1e-9);
}

// World angular momentum about the centre of mass from a body's state and its description.
Vec3 angular_momentum(const RigidBody& body, const BodyState& s) {
  const Quaternion& q = s.orientation;
  // Rotation matrix body -> world of the unit quaternion.
  const double r[3][3] = {
      {1 - 2 * (q.y * q.y + q.z * q.z), 2 * (q.x * q.y - q.w * q.z), 2 * (q.x * q.z + q.w * q.y)},
      {2 * (q.x * q.y + q.w * q.z), 1 - 2 * (q.x * q.x + q.z * q.z), 2 * (q.y * q.z - q.w * q.x)},
      {2 * (q.x * q.z - q.w * q.y), 2 * (q.y * q.z + q.w * q.x), 1 - 2 * (q.x * q.x + q.y * q.y)}};
  const InertiaTensor& t = body.inertia;
  const double ib[3][3] = {{t.xx, t.xy, t.xz}, {t.xy, t.yy, t.yz}, {t.xz, t.yz, t.zz}};
  const double w[3] = {s.angular_velocity.x, s.angular_velocity.y, s.angular_velocity.z};
  double wb[3] = {0, 0, 0}, lb[3] = {0, 0, 0}, l[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) wb[i] += r[k][i] * w[k];  // R^T omega
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) lb[i] += ib[i][k] * wb[k];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) l[i] += r[i][k] * lb[k];
  return {l[0], l[1], l[2]};
}

// A closed loop with redundant pins (rank 17 of 20 rows): the split of the loads between the
// loop's pins is not unique, their sum on each link is: over every step the link's momentum
// change is h (sum of the pins' mean reactions + m g), and its angular momentum change h times
// the sum of their mean torques (gravity has none about the centre).
struct LoopBalance {
  double force = 0.0, torque = 0.0;        // largest residuals, N and N m
  double force_scale = 0.0, torque_scale = 0.0;  // largest reaction sums
};

LoopBalance four_bar_balance(double h) {
  MultibodySystem system(test::four_bar(0.3, 6.0, gravity), MultibodySettings{h});
  const MultibodyDescription& d = system.description();
  LoopBalance out;
  const auto steps = static_cast<std::int64_t>(std::llround(1.0 / h));  // one crank turn and more
  for (std::int64_t n = 0; n < steps; ++n) {
    std::vector<BodyState> before(3);
    for (int b = 0; b < 3; ++b) before[static_cast<std::size_t>(b)] = system.body_state(b);
    system.step();
    std::vector<Vec3> f(3), t(3);
    for (std::size_t j = 0; j < d.joints.size(); ++j) {
      const JointReaction r = system.joint_reaction(static_cast<int>(j));
      if (d.joints[j].body_a != ground_body) {
        f[static_cast<std::size_t>(d.joints[j].body_a)] += r.force_on_a;
        t[static_cast<std::size_t>(d.joints[j].body_a)] += r.torque_on_a;
      }
      if (d.joints[j].body_b != ground_body) {
        f[static_cast<std::size_t>(d.joints[j].body_b)] += r.force_on_b;
        t[static_cast<std::size_t>(d.joints[j].body_b)] += r.torque_on_b;
      }
    }
    for (std::size_t b = 0; b < 3; ++b) {
      const RigidBody& body = d.bodies[b];
      const BodyState after = system.body_state(static_cast<int>(b));
      const Vec3 momentum_rate = body.mass * (after.velocity - before[b].velocity) / h;
      const Vec3 spin_rate =
          (angular_momentum(body, after) - angular_momentum(body, before[b])) / h;
      out.force = std::max(out.force, distance(momentum_rate, f[b] + body.mass * d.gravity));
      out.torque = std::max(out.torque, distance(spin_rate, t[b]));
      out.force_scale = std::max(out.force_scale, norm(f[b]));
      out.torque_scale = std::max(out.torque_scale, norm(t[b]));
    }
  }
  return out;
}

TEST(JointReaction, RedundantFourBarReactionsSumToEachLinksMomentumChange) {
  const LoopBalance r = four_bar_balance(1e-3);
  std::printf("[ measured ] four-bar over a crank turn: largest |m dv/dt - sum of reactions - m g| "
              "%.3e N (reaction sums up to %.1f N), |dL/dt - sum of torques| %.3e N m (up to "
              "%.1f N m)\n",
              r.force, r.force_scale, r.torque, r.torque_scale);
  // The mean reactions are the impulses the integrator applied: the balances close to round-off
  // of velocities (~1e-15 m/s) divided by h = 1e-3 s, times the masses: 1e-9 of the load scale
  // is far above that and far below any lost or doubled pin (the full reaction, 10 N).
  EXPECT_LT(r.force, 1e-9 * r.force_scale);
  // The same for the angular momentum (here rebuilt from the orientation and the world angular
  // velocity, one more rounding): 1e-9 of the torque scale.
  EXPECT_LT(r.torque, 1e-9 * r.torque_scale);
  EXPECT_GT(r.force_scale, 10.0);  // the pins carry load
}

TEST(JointReaction, ZeroBeforeTheFirstStepAndGuardedIndices) {
  MultibodySystem system(held_body(JointType::revolute, {0.0, -0.5, 0.0}, 1.0),
                         MultibodySettings{1e-3});
  EXPECT_EQ(norm(system.joint_reaction(0).force_on_b), 0.0);
  EXPECT_THROW(system.joint_reaction(1), std::out_of_range);
  EXPECT_THROW(system.spring_output(0), std::out_of_range);
  system.begin_step();
  EXPECT_THROW(system.joint_reaction(0), std::logic_error);
  system.finish_step();
  EXPECT_GT(norm(system.joint_reaction(0).force_on_b), 0.0);
}

}  // namespace
}  // namespace touchdown::mbd

// The lander's multibody system (lander::build_lander_model, the builder every landing uses)
// landing vertically on a frictionless penalty ground through the coupling interface: joint
// bookkeeping with and without closed loops, four-fold symmetry of the 4-0 landing, and the energy
// ledger; the legs' forces on the cabin (lander::leg_force_on_cabin) at rest, in free flight and
// against each leg's momentum balance.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lander_ground.hpp"
#include "touchdown/lander/leg_loads.hpp"
#include "touchdown/mbd/multibody_system.hpp"

namespace touchdown::mbd {
namespace {

using test::SecondaryStruts;

lander::LanderModel lunar_vertical(SecondaryStruts struts) {
  return test::lunar_lander(struts, {0.0, 0.0, -4.0});  // 1000 kg at the paper's lunar 4 m/s
}

TEST(LanderModel, JointsAndRanksWithSpringAndRigidSecondaryStruts) {
  MultibodySystem springs(lunar_vertical(SecondaryStruts::springs).multibody,
                          MultibodySettings{1e-5});
  EXPECT_EQ(springs.body_count(), 13u);
  EXPECT_EQ(springs.constraint_count(), 4 * (5 + 5 + 3));
  EXPECT_EQ(springs.constraint_rank(), 52);
  // Rigid struts close a loop per leg: the hinge's freedom is removed by either strut, so one of
  // the two distance rows of each leg is redundant.
  MultibodySystem rigid(lunar_vertical(SecondaryStruts::rigid_distance).multibody,
                        MultibodySettings{1e-5});
  EXPECT_EQ(rigid.constraint_count(), 4 * (5 + 5 + 3 + 2));
  EXPECT_EQ(rigid.constraint_rank(), 56);
}

struct LandingResult {
  double max_stroke_spread = 0.0;  // max over time of (max - min) stroke over the legs, m
  double max_lateral = 0.0;        // cabin centre off the axis, m
  double max_balance_error = 0.0;  // J
  double strokes[4] = {};
  double absorbed[4] = {};
  MultibodyEnergy energy;
  double max_violation = 0.0;
};

LandingResult land(SecondaryStruts struts, double dt, double duration) {
  const lander::LanderModel model = lunar_vertical(struts);
  MultibodySystem system(model.multibody, MultibodySettings{dt});
  const test::PenaltyGround ground(model);
  LandingResult r;
  const auto steps = static_cast<std::int64_t>(std::llround(duration / dt));
  for (std::int64_t i = 0; i < steps; ++i) {
    test::step_on_ground(system, ground);
    double lo = 1e300, hi = -1e300;
    for (int leg = 0; leg < 4; ++leg) {
      const double s = system.buffer_output(model.legs[static_cast<std::size_t>(leg)].buffer).stroke;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    r.max_stroke_spread = std::max(r.max_stroke_spread, hi - lo);
    const BodyState cabin = system.body_state(0);
    r.max_lateral = std::max(r.max_lateral, std::hypot(cabin.position.x, cabin.position.y));
    r.max_balance_error = std::max(r.max_balance_error, std::abs(system.energy().balance_error()));
    r.max_violation = std::max(r.max_violation, system.position_violation());
  }
  for (int leg = 0; leg < 4; ++leg) {
    const int buffer = model.legs[static_cast<std::size_t>(leg)].buffer;
    r.strokes[leg] = system.buffer_output(buffer).crushed[0];
    r.absorbed[leg] = system.buffer_output(buffer).absorbed_energy;
  }
  r.energy = system.energy();
  return r;
}

TEST(LanderModel, VerticalLandingLoadsTheFourLegsEquallyAndClosesTheLedger) {
  for (SecondaryStruts struts : {SecondaryStruts::springs, SecondaryStruts::rigid_distance}) {
    const LandingResult r = land(struts, 2e-5, 0.4);
    const double kinetic0 = 0.5 * 1000.0 * 16.0;
    std::printf(
        "[ measured ] lander 4-0 at 4 m/s (%s struts): crushed %.4f m per leg, absorbed "
        "%.1f J per leg, stroke spread %.1e m, lateral %.1e m, ground work %.1f J, max "
        "balance error %.2e J, position violation %.1e\n",
        struts == SecondaryStruts::springs ? "spring" : "rigid", r.strokes[0], r.absorbed[0],
        r.max_stroke_spread, r.max_lateral, r.energy.external_work, r.max_balance_error,
        r.max_violation);
    // Four-fold symmetry up to the legs' rotated coordinates' rounding and the projection
    // tolerance (1e-11 per step): measured at this dt spreads of 3.5e-10 m (spring struts) and
    // 1.2e-9 m (rigid) in the strokes, 2e-12 m and 6e-12 m off the axis. The rounding grows with
    // dt (2.6e-8 m strokes at dt = 4e-5, 9e-11 m at 1e-5): the bounds hold for dt = 2e-5.
    EXPECT_LT(r.max_stroke_spread, 1e-8);
    EXPECT_LT(r.max_lateral, 1e-9);
    for (int leg = 1; leg < 4; ++leg)
      EXPECT_NEAR(r.absorbed[leg], r.absorbed[0], 1e-6 * r.absorbed[0]);
    // The buffers crush (first stage only: 8 kJ cannot use up 4 x 5 kJ) ...
    EXPECT_GT(r.strokes[0], 0.01);
    EXPECT_LT(r.strokes[0], 0.1);
    // ... and the ledger closes to the integrator's error: measured 0.093 J (spring struts) and
    // 0.24 J (rigid) of 8 kJ at dt = 2e-5, falling about 4x per halving of dt (0.45 / 0.093 /
    // 0.020 J and 0.90 / 0.24 / 0.050 J at dt = 4e-5 / 2e-5 / 1e-5), so 1e-4 of the impact
    // energy (0.8 J) leaves 3x margin on the rigid variant.
    EXPECT_LT(r.max_balance_error, 1e-4 * kinetic0);
    EXPECT_LE(r.max_violation, MultibodySettings{}.constraint_tolerance);
  }
}


constexpr double lunar_gravity = 1.63;  // lunar_lander's

Vec3 sum_of_leg_forces_on_cabin(const MultibodySystem& system, const lander::LanderModel& model) {
  Vec3 sum;
  for (int leg = 0; leg < 4; ++leg) sum += lander::leg_force_on_cabin(system, model, leg);
  return sum;
}

// Rotates v by the inverse of the unit quaternion q (world -> body).
Vec3 rotate_inverse(const Quaternion& q, Vec3 v) {
  const Vec3 u{-q.x, -q.y, -q.z};
  return v + 2.0 * cross(u, cross(u, v) + q.w * v);
}

TEST(LegForceOnCabin, LanderAtRestOnTheGroundCarriesTheCabinsWeight) {
  // Released at rest with the pads touching z = 0, it sinks the ground's static deflection and
  // settles. The ground here pushes at each ankle's point (test::step_on_ground pushes at the
  // pad's centre, below the ankle: over a second the pad, a ball-jointed strut in compression,
  // tips over on the frictionless ground, which the short landings never see) and is damped
  // 8x more than the landings' (the lander's bounce, 4 x 2e7 N/m under about 1000 kg, then has
  // a damping ratio of about 0.7).
  const lander::LanderModel model = test::lunar_lander(SecondaryStruts::springs, {0.0, 0.0, 0.0});
  const double dt = 2e-5;
  MultibodySystem system(model.multibody, MultibodySettings{dt});
  test::PenaltyGround ground(model);
  ground.damping *= 8.0;
  std::array<Vec3, 4> ankle_on_pad{};  // the ankle in the pad's body frame
  for (std::size_t leg = 0; leg < 4; ++leg) {
    const RigidBody& pad = model.multibody.bodies[static_cast<std::size_t>(ground.footpad_bodies[leg])];
    const Vec3 ankle = model.multibody.joints[static_cast<std::size_t>(model.legs[leg].ankle_joint)].point;
    ankle_on_pad[leg] = rotate_inverse(pad.orientation, ankle - pad.position);
  }
  double pads = 0.0;
  auto step = [&]() {
    system.begin_step();
    system.clear_external_loads();
    pads = 0.0;
    for (std::size_t leg = 0; leg < 4; ++leg) {
      const int pad = ground.footpad_bodies[leg];
      const BodyState s = system.body_state(pad);
      const double penetration = ground.bottom_below_centre[leg] - s.position.z;
      const double force = penetration > 0.0 ? std::max(0.0, ground.stiffness * penetration - ground.damping * s.velocity.z) : 0.0;
      pads += force;
      system.add_external_force(pad, {0.0, 0.0, force}, system.world_point(pad, ankle_on_pad[leg]));
    }
    system.finish_step();
  };
  for (int i = 0; i < 50000; ++i) step();  // 1 s
  const double cabin_weight = model.multibody.bodies[0].mass * lunar_gravity;
  const Vec3 sum = sum_of_leg_forces_on_cabin(system, model);
  const double leg0 = lander::leg_force_on_cabin(system, model, 0).z;
  std::printf("[ measured ] lander at rest: legs on cabin %.6f N (cabin weight %.6f N; leg 0 "
              "%.6f N, lateral %.3e N), ground on pads %.6f N (lander weight %.6f N), cabin "
              "v_z %.2e m/s\n",
              sum.z, cabin_weight, leg0, std::hypot(sum.x, sum.y), pads,
              model.mass.total * lunar_gravity, system.body_state(0).velocity.z);
  // Settled: what is left of the bounce is the cabin's acceleration m_c a_c; after 1 s (about
  // 200 e-folds of the bounce) the sum equals the weight to 1e-6 of it (measured difference
  // printed above), and the legs push up; a missing strut (a third of the leg's load or more)
  // or a reaction of the wrong sign fails by far more.
  EXPECT_NEAR(sum.z, cabin_weight, 1e-6 * cabin_weight);
  EXPECT_LT(std::hypot(sum.x, sum.y), 1e-6 * cabin_weight);
  // The four legs share it equally (the lander is four-fold symmetric).
  for (int leg = 1; leg < 4; ++leg) {
    EXPECT_NEAR(lander::leg_force_on_cabin(system, model, leg).z, leg0, 1e-6 * cabin_weight);
  }
  EXPECT_NEAR(pads, model.mass.total * lunar_gravity, 1e-6 * model.mass.total * lunar_gravity);
}

TEST(LegForceOnCabin, ZeroInFreeFlight) {
  // Under uniform gravity every body falls alike: no joint or strut carries a load. What is left
  // is round-off of the multipliers and of the struts' lengths (1e-16 relative of 1.2 m on a
  // stiffness E A / L of about 2e7 N/m: 1e-9 N) and the projection tolerance's 1e-11 m of joint
  // residual (on the same stiffness: 2e-4 N); 1e-3 N is 6e-7 of the cabin's weight.
  const lander::LanderModel model = test::lunar_lander(SecondaryStruts::springs, {0.0, 0.0, -4.0});
  MultibodySystem system(model.multibody, MultibodySettings{2e-5});
  double worst = 0.0;
  for (int i = 0; i < 2500; ++i) {  // 0.05 s
    system.step();
    for (int leg = 0; leg < 4; ++leg) {
      worst = std::max(worst, norm(lander::leg_force_on_cabin(system, model, leg)));
    }
  }
  std::printf("[ measured ] lander in free flight: largest leg force on the cabin %.3e N\n", worst);
  EXPECT_LT(worst, 1e-3);
}

// The leg (upper and lower cylinders, footpad; the upper cylinder carries half of each secondary
// strut's mass) in a landing: the cabin's force on it is minus the leg's on the cabin, so over
// every step F_on_cabin = mean F_pad + M_leg g - (P_n+1 - P_n) / h, the pad force's mean being
// that of the loads set at the step's start and end (what the two half kicks apply).
struct LegBalance {
  double worst = 0.0;  // largest |difference| of the vertical components over the landing, N
  double peak = 0.0;   // largest vertical leg force on the cabin, N
  double peak_pad = 0.0, peak_buffer = 0.0;
  double worst_instant = 0.0;  // the same against the pad force at the step's end alone, N
};

LegBalance leg_balance(double dt) {
  const lander::LanderModel model = lunar_vertical(SecondaryStruts::springs);
  MultibodySystem system(model.multibody, MultibodySettings{dt});
  const test::PenaltyGround ground(model);
  const lander::LegIndices& ids = model.legs[0];
  const int parts[3] = {ids.upper_body, ids.lower_body, ids.footpad_body};
  double leg_mass = 0.0;
  for (int b : parts) leg_mass += model.multibody.bodies[static_cast<std::size_t>(b)].mass;
  auto momentum = [&]() {
    double p = 0.0;
    for (int b : parts) p += model.multibody.bodies[static_cast<std::size_t>(b)].mass * system.body_state(b).velocity.z;
    return p;
  };
  LegBalance out;
  double pad_before = 0.0;  // no load before the first step
  // 0.1 s: from the first contact through the buffers' crush to the rebound's start.
  const auto steps = static_cast<std::int64_t>(std::llround(0.1 / dt));
  for (std::int64_t n = 0; n < steps; ++n) {
    const double p_before = momentum();
    const double pad = test::step_on_ground(system, ground)[0];
    const double cabin = lander::leg_force_on_cabin(system, model, 0).z;
    const double rate = (momentum() - p_before) / dt;
    out.worst = std::max(out.worst, std::abs(cabin - (0.5 * (pad_before + pad) - leg_mass * lunar_gravity - rate)));
    out.worst_instant = std::max(out.worst_instant, std::abs(cabin - (pad - leg_mass * lunar_gravity - rate)));
    out.peak = std::max(out.peak, cabin);
    out.peak_pad = std::max(out.peak_pad, pad);
    out.peak_buffer = std::max(out.peak_buffer, lander::primary_strut_axial_force(system, model, 0));
    pad_before = pad;
  }
  return out;
}

TEST(LegForceOnCabin, MatchesTheLegsMomentumBalanceInALanding) {
  const LegBalance r = leg_balance(2e-5);
  std::printf("[ measured ] lander 4-0 at 4 m/s, leg 0 over 0.1 s: peaks pad %.1f N, buffer %.1f "
              "N, leg on cabin %.1f N; largest |F_cabin - (mean F_pad + M g - dP/dt)| %.3e N (with "
              "the pad force at the step's end instead of the mean: %.3e N)\n",
              r.peak_pad, r.peak_buffer, r.peak, r.worst, r.worst_instant);
  // The hinge reaction and the struts' forces are the impulses the integrator applied: the
  // balance closes to the round-off of the momentum difference (P ~ 100 kg m/s, 1e-16 relative,
  // over h = 2e-5 s: ~1e-9 N per ulp; summing three bodies and the multipliers' solve, 1e-5 N is
  // a generous round-off bound and 1e-9 of the peak). A missing strut or the hinge alone fails
  // by the strut's share of the load, a position- or velocity-stage multiplier alone by its
  // first-order error.
  EXPECT_LT(r.worst, 1e-5);
  EXPECT_GT(r.peak, 1e4);  // the leg carries the landing (the buffer crushes at 50 kN)
  // Against the pad force at the step's end alone, the half-step lag shows: larger by far.
  EXPECT_GT(r.worst_instant, 100.0 * r.worst);
}

}  // namespace
}  // namespace touchdown::mbd

// The lander's multibody system (lander::build_lander_model, the builder every landing uses)
// landing vertically on a frictionless penalty ground through the coupling interface: joint
// bookkeeping with and without closed loops, four-fold symmetry of the 4-0 landing, and the energy
// ledger.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lander_ground.hpp"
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

}  // namespace
}  // namespace touchdown::mbd

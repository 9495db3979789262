/// The lander in the coupled loop (coupling::LanderLanding): the parametric lander, rigid and
/// with buffers, landing vertically on four small soil patches (one under each footpad, in
/// static mesh-walled boxes on a common floor). The total momentum balances to round-off, the
/// energy of soil and lander (with the buffers' crush work) closes, the buffers crush, and the
/// outputs (per-leg force, impact depth) are consistent with each other; the legs' forces on the
/// cabin close the cabin's momentum balance every step and the buffer force is the multibody
/// system's (NaN for both at the rigid level).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "contact_test_support.hpp"
#include "four_patches_support.hpp"
#include "touchdown/coupling/lander_landing.hpp"
#include "touchdown/lander/lander_model.hpp"
#include "touchdown/regolith/bed_generator.hpp"

namespace touchdown::verification {
namespace {

lander::LanderModel test_lander(lander::LanderFidelity fidelity) {
  lander::LanderDescription d;
  d.fidelity = fidelity;
  // 250 kg at 1 m/s: soft soil (48.8 MPa) pinned between a pad and the floor within 0.1 m
  // overlaps beyond the safety limit (a quarter of the radius) under 400 kg at 1.5 m/s.
  d.total_mass = 250.0;
  d.clearance = patch_top(four_patches()) + 0.005;
  d.velocity = {0.0, 0.0, -1.0};
  // Weak honeycomb (1 kN then 2 kN, 50 mm each) so that the buffers crush on these thin patches;
  // the paper's 50/90 kN stages need the full bed.
  d.buffer.stages = {{1.0e3, 0.05}, {2.0e3, 0.05}};
  return lander::build_lander_model(d);
}

struct LandingRun {
  coupling::LandingSummary summary;
  coupling::LandingSample last;
  double momentum_residual = 0.0;
  double impulse_scale = 0.0;
  double crush_work = 0.0;
  // The legs' readings in the sample (LandingSample::buffer_force, cabin_force), every step:
  double cabin_balance_worst = 0.0;  // largest |sum of legs on cabin + m_c g - m_c dv_c/h|, N
  double cabin_force_peak = 0.0;     // largest |sum of the legs' forces on the cabin|, N
  double buffer_mismatch = 0.0;      // largest |buffer_force - buffer_output(...).force|, N
  double buffer_force_peak = 0.0;    // largest buffer_force of any leg, N
  bool readings_nan = true;          // every reading NaN (the rigid level's "no legs")
  double cabin_weight = 0.0;         // m_c |g|, N
  double hinge_only_worst = 0.0;     // the same balance with the hinge reactions alone, N
};

LandingRun land(lander::LanderFidelity fidelity, double duration) {
  const Scene& soil = four_patches();
  BackendOptions serial;
  serial.threads = 1;
  coupling::LanderLanding landing(soil, test_lander(fidelity), 1, BackendKind::cpu, serial);
  const coupling::CoupledSimulation& sim = landing.simulation();
  const Vec3 p0 = sim.linear_momentum();
  LandingRun run;
  const auto steps = static_cast<std::int64_t>(duration / soil.time.step);
  const lander::LanderModel& model = landing.lander();
  const double cabin_mass = model.multibody.bodies[0].mass;
  const Vec3 gravity = sim.bodies().description().gravity;
  const double h = soil.time.step * sim.multi_rate_steps();
  run.cabin_weight = cabin_mass * norm(gravity);
  for (std::int64_t n = 0; n < steps; n += sim.multi_rate_steps()) {
    const Vec3 v_before = landing.last().cabin_velocity;
    landing.advance(sim.multi_rate_steps());
    run.momentum_residual =
        std::max(run.momentum_residual, norm(sim.linear_momentum() - p0 - sim.external_impulse()));
    const coupling::LandingSample& s = landing.last();
    Vec3 on_cabin, hinges;
    for (std::size_t k = 0; k < 4; ++k) {
      on_cabin += s.cabin_force[k];
      if (model.legs[k].hinge_joint >= 0) {
        hinges += sim.bodies().joint_reaction(model.legs[k].hinge_joint).force_on_a;
      }
      run.readings_nan = run.readings_nan && std::isnan(s.buffer_force[k]) &&
                         std::isnan(s.cabin_force[k].x) && std::isnan(s.cabin_force[k].y) &&
                         std::isnan(s.cabin_force[k].z);
      const int buffer = model.legs[k].buffer;
      if (buffer >= 0) {
        run.buffer_mismatch = std::max(
            run.buffer_mismatch, std::fabs(s.buffer_force[k] - sim.bodies().buffer_output(buffer).force));
        run.buffer_force_peak = std::max(run.buffer_force_peak, s.buffer_force[k]);
      }
    }
    // The cabin (body 0) carries no soil contact: its momentum changes by the legs' impulses
    // and its weight's over the step.
    const Vec3 residual = on_cabin + cabin_mass * gravity - (cabin_mass / h) * (s.cabin_velocity - v_before);
    run.cabin_balance_worst = std::max(run.cabin_balance_worst, norm(residual));
    run.hinge_only_worst = std::max(run.hinge_only_worst, norm(residual - on_cabin + hinges));
    run.cabin_force_peak = std::max(run.cabin_force_peak, norm(on_cabin));
  }
  run.impulse_scale = norm(sim.external_impulse()) + norm(p0);
  run.summary = landing.summary();
  run.last = landing.last();
  run.crush_work = sim.energy().bodies.buffer_crush_work;
  std::printf("%s: first contact at %.4f s; peak leg forces %.0f %.0f %.0f %.0f N, total %.0f N; "
              "impact depth %.4f m (now %.4f); strokes %.4f %.4f %.4f %.4f m, crush work %.1f J; "
              "cabin v_z %.3f m/s; max closure %.2e; momentum residual %.2e N s of %.1f\n",
              lander::to_string(fidelity), run.summary.first_contact_time,
              run.summary.peak_leg_force[0], run.summary.peak_leg_force[1],
              run.summary.peak_leg_force[2], run.summary.peak_leg_force[3],
              run.summary.peak_total_force, run.summary.max_impact_depth, run.last.impact_depth,
              run.summary.max_buffer_stroke[0], run.summary.max_buffer_stroke[1],
              run.summary.max_buffer_stroke[2], run.summary.max_buffer_stroke[3], run.crush_work,
              run.last.cabin_velocity.z, run.summary.max_closure_error, run.momentum_residual,
              run.impulse_scale);
  std::printf("%s: legs on cabin: peak |sum| %.1f N, largest |sum + m_c g - m_c dv_c/h| %.3e N "
              "(cabin %.1f kg, h %.3e s; hinges alone %.1f N); peak buffer force %.1f N (vs buffer_output %.1e N); "
              "summary peaks buffer %.1f %.1f %.1f %.1f N, cabin %.1f %.1f %.1f %.1f N\n",
              lander::to_string(fidelity), run.cabin_force_peak, run.cabin_balance_worst,
              cabin_mass, h, run.hinge_only_worst, run.buffer_force_peak, run.buffer_mismatch,
              run.summary.peak_buffer_force[0], run.summary.peak_buffer_force[1],
              run.summary.peak_buffer_force[2], run.summary.peak_buffer_force[3],
              run.summary.peak_cabin_force[0], run.summary.peak_cabin_force[1],
              run.summary.peak_cabin_force[2], run.summary.peak_cabin_force[3]);
  return run;
}

TEST(LanderLanding, BufferedLanderOnFourPatchesBalancesMomentumAndEnergy) {
  const LandingRun r = land(lander::LanderFidelity::rigid_with_buffers, 0.12);
  EXPECT_GE(r.summary.first_contact_time, 0.0);
  // Both sides kick with the same forces (round-off of ~1500 particle momenta and 13 bodies).
  EXPECT_LT(r.momentum_residual, 1e-12 * r.impulse_scale);
  // The buffers crushed (the weak honeycomb of this test) and their plastic work is booked.
  for (int k = 0; k < 4; ++k) EXPECT_GT(r.summary.max_buffer_stroke[k], 1e-3) << "leg " << k;
  EXPECT_GT(r.crush_work, 0.0);
  // Energy of soil + lander, buffers included: the DEM's O(dt^2) ledger error of the impacts
  // (the pad tests: 3e-4 at this 0.2 Rayleigh step) sets the scale; 1e-3 bounds it.
  EXPECT_LT(r.summary.max_closure_error, 1e-3);
  // The impact depth is the centre of mass's descent after first contact: positive, below the
  // fall of the pads through the patches (0.1 m of soil above the floor) plus the strokes.
  EXPECT_GT(r.summary.max_impact_depth, 0.0);
  EXPECT_LT(r.summary.max_impact_depth, 0.1 + 0.1 + 0.02);
  // The legs' readings in the sample: not NaN at this level, the buffer's force is the
  // multibody system's of that step (a copy: exact), and the four legs' forces on the cabin
  // close the cabin's momentum balance. They are the step's impulses / h that the integrator
  // applied, so the balance closes to the round-off of m_c dv_c / h (P_c = 162 kg m/s, an ulp
  // of 3e-14, over h = 1.2e-4 s: 2.4e-10 N; measured 7e-10 N) and of the multipliers' solve;
  // 1e-5 N bounds it, as in mbd_lander_test's leg balance. A missing secondary strut (a share
  // of a leg's 1.3 kN peak), a reaction of the wrong sign, or the step's end force instead of
  // its mean fails by far more.
  EXPECT_FALSE(r.readings_nan);
  EXPECT_EQ(r.buffer_mismatch, 0.0);
  EXPECT_LT(r.cabin_balance_worst, 1e-5);
  // The balance sees the struts: with the hinge reactions alone it misses by their share (1.3 kN
  // measured; 10 N is 1e6 times the bound above).
  EXPECT_GT(r.hinge_only_worst, 10.0);
  // The legs stop the cabin's 1 m/s descent: they push harder than its weight at some instant;
  // each buffer crushed (strokes above), so its force reached the honeycomb's 1 kN first stage.
  EXPECT_GT(r.cabin_force_peak, r.cabin_weight);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_GE(r.summary.peak_buffer_force[k], 1.0e3 * (1.0 - 1e-9)) << "leg " << k;
    EXPECT_GT(r.summary.peak_cabin_force[k], 0.0) << "leg " << k;
    EXPECT_GE(r.summary.peak_cabin_force_time[k], r.summary.first_contact_time) << "leg " << k;
  }
}

TEST(LanderLanding, RigidLanderLoadsItsLegsHarderThanTheBufferedOne) {
  const LandingRun rigid = land(lander::LanderFidelity::rigid, 0.12);
  const LandingRun buffered = land(lander::LanderFidelity::rigid_with_buffers, 0.12);
  EXPECT_LT(rigid.momentum_residual, 1e-12 * rigid.impulse_scale);
  EXPECT_LT(rigid.summary.max_closure_error, 1e-3);
  // One body, no legs: the buffer and cabin readings are NaN, samples and summary alike.
  EXPECT_TRUE(rigid.readings_nan);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_TRUE(std::isnan(rigid.summary.peak_buffer_force[k])) << "leg " << k;
    EXPECT_TRUE(std::isnan(rigid.summary.peak_cabin_force[k])) << "leg " << k;
  }
  // The paper's Table 2 trend (EDEM rigid lander 132 kN against 94 kN with buffers): the buffers
  // cap the leg force near their crush force, the rigid legs meet the soil's full reaction.
  const double rigid_peak = *std::max_element(rigid.summary.peak_leg_force.begin(),
                                              rigid.summary.peak_leg_force.end());
  const double buffered_peak = *std::max_element(buffered.summary.peak_leg_force.begin(),
                                                 buffered.summary.peak_leg_force.end());
  EXPECT_GT(rigid_peak, buffered_peak);
}

}  // namespace
}  // namespace touchdown::verification

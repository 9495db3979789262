/// Energy balance of the CPU reference (docs/theory/dem.md, "Energy"): a bed settling under
/// gravity, elastic and frictionless (mechanical energy conserved), then with damping and
/// friction (dissipated work closes the balance), with a moving plane (its work enters), and
/// in a periodic chute (positions wrapped across the box).
///
/// Closure error = |E(t) + D(t) - W(t) - E(0)| / E(0): E the mechanical energy (kinetic,
/// rotational, gravitational with the floor at z = 0, elastic in contacts), D the cumulative
/// dissipated work, W the work of moving planes.

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "dem_test_support.hpp"
#include "touchdown/cpu_dem_backend.hpp"

namespace touchdown::verification {
namespace {

/// 3 x 3 x 6 spheres of radius 4-6 mm (deterministic pseudo-random radii and offsets) above a
/// floor, inside four walls of a 60 mm square box: a small bed that falls, collides and
/// settles under gravity. The fastest impacts (about 1.2 m/s) last about 1 ms.
Scene settling_bed(double restitution, double friction, double time_step) {
  return walled_settling_bed(make_material(1.0e7, 0.3, 2500.0, restitution, friction), time_step);
}

/// The settling bed in a chute periodic along x and y (no side walls), gravity tilted by about
/// 18 degrees along x: the spheres roll and slide down the chute and cross the periodic
/// boundary, where their positions are wrapped.
Scene periodic_chute(double time_step) {
  Scene scene = settling_bed(0.5, 0.5, time_step);
  scene.planes.resize(1);  // the floor only
  scene.periodic_box.periodic = {true, true, false};
  scene.periodic_box.lower = {0.0, 0.0, 0.0};
  scene.periodic_box.upper = {0.06, 0.06, 1.0};
  scene.gravity = {3.0, 0.0, -9.33};
  return scene;
}

double balance(const EnergyReport& e) {
  return e.mechanical() + e.dissipated() - e.work_by_moving_walls;
}

struct BalanceRun {
  double max_closure_error = 0.0;  ///< max over samples of |balance - E0| / E0
  EnergyReport initial;
  EnergyReport final;
  ParticleSnapshot final_state;
};

/// Runs `duration` and samples the balance every `sample_every` steps.
BalanceRun run_balance(const Scene& scene, double duration, std::int64_t sample_every = 50) {
  auto backend = make_cpu_dem_backend(scene, {});
  BalanceRun run;
  run.initial = backend->energies();
  const double e0 = balance(run.initial);
  const auto steps = static_cast<std::int64_t>(std::llround(duration / scene.time.step));
  for (std::int64_t s = 0; s < steps; s += sample_every) {
    backend->advance(sample_every);
    const double error = std::fabs(balance(backend->energies()) - e0) / std::fabs(e0);
    run.max_closure_error = std::max(run.max_closure_error, error);
  }
  run.final = backend->energies();
  run.final_state = backend->read_particles();
  return run;
}

void print(const char* label, double dt, const BalanceRun& r) {
  const EnergyReport& e = r.final;
  std::printf("%s dt = %.3g: max closure error %.3e | E0 %.4e J; at the end: kinetic %.2e + %.2e, "
              "potential %.4e, elastic %.2e + %.2e, damping %.3e + %.3e, friction %.3e, walls %.3e\n",
              label, dt, r.max_closure_error, balance(r.initial), e.translational_kinetic,
              e.rotational_kinetic, e.gravitational_potential, e.normal_elastic, e.tangential_elastic,
              e.normal_damping_work, e.tangential_damping_work, e.friction_work,
              e.work_by_moving_walls);
}

/// Closure errors at dt, dt/2, dt/4 and their convergence order.
double closure_order(const char* label, const std::vector<double>& steps,
                     const std::vector<BalanceRun>& runs) {
  std::vector<double> inverse_dt, errors;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    print(label, steps[k], runs[k]);
    inverse_dt.push_back(1.0 / steps[k]);
    errors.push_back(runs[k].max_closure_error);
  }
  const double order = convergence_order(inverse_dt, errors);
  std::printf("%s: closure error order %.2f\n", label, order);
  return order;
}

// The bed falls, collides and (when damped) settles within 0.3 s.
constexpr double kDuration = 0.3;
const std::vector<double> kStudySteps{2e-5, 1e-5, 5e-6};  // ~50, 100, 200 steps per impact

TEST(EnergyBalance, ElasticFrictionlessBedConservesEnergy) {
  // Velocity Verlet conserves a shadow energy: the measured energy error is O(dt^2), bounded,
  // plus what each Hertz contact's non-smooth onset leaves behind (higher order, HertzImpact
  // tests). Measured: order 1.8 over this study (less clean than 2: the error is a maximum over
  // time of an oscillating quantity).
  std::vector<BalanceRun> runs;
  for (double dt : kStudySteps) runs.push_back(run_balance(settling_bed(1.0, 0.0, dt), kDuration));
  EXPECT_GT(closure_order("elastic", kStudySteps, runs), 1.7);
  // Issue 2: closes to 1e-6 of the initial energy. From the study (5e-6 at dt = 5e-6, second
  // order) that needs dt <= 2.2e-6; dt = 2e-6 s is about 480 steps per fastest impact.
  const BalanceRun fine = run_balance(settling_bed(1.0, 0.0, 2e-6), kDuration);
  print("elastic", 2e-6, fine);
  EXPECT_LT(fine.max_closure_error, 1e-6);
  EXPECT_EQ(fine.final.dissipated(), 0.0);
}

TEST(EnergyBalance, DampedFrictionalBedClosesWithDissipatedWork) {
  // The ledger is exact for velocity Verlet up to O(dt^2) (docs/theory/dem.md): what remains
  // is the quadrature error of the conservative forces' work along the discrete path, which
  // accumulates in each damped impact (it cancels only in elastic ones). Measured: exactly
  // second order (error x 1/4 per halving of dt), an accumulated drift, not noise.
  std::vector<BalanceRun> runs;
  for (double dt : kStudySteps) runs.push_back(run_balance(settling_bed(0.5, 0.5, dt), kDuration));
  EXPECT_NEAR(closure_order("damped", kStudySteps, runs), 2.0, 0.1);
  // Issue 2: closes to 1e-6. From the study (1.3e-5 at dt = 5e-6) that needs dt <= 1.4e-6;
  // dt = 1e-6 s (about 950 steps per fastest impact) leaves a margin of 2 (measured 5e-7).
  const BalanceRun fine = run_balance(settling_bed(0.5, 0.5, 1e-6), kDuration);
  print("damped", 1e-6, fine);
  EXPECT_LT(fine.max_closure_error, 1e-6);
  // The bed has nearly settled (kinetic energy below 1 % of E0): most of the initial energy
  // went to damping and friction, and every dissipation term is positive.
  EXPECT_GT(fine.final.dissipated(), 0.5 * balance(fine.initial));
  EXPECT_LT(fine.final.translational_kinetic + fine.final.rotational_kinetic,
            1e-2 * balance(fine.initial));
  EXPECT_GT(fine.final.normal_damping_work, 0.0);
  EXPECT_GT(fine.final.tangential_damping_work, 0.0);
  EXPECT_GT(fine.final.friction_work, 0.0);
}

TEST(EnergyBalance, MovingFloorWorkEntersTheBalance) {
  // The floor rises at 20 mm/s and lifts the bed: its work (about 15 % of E0 over 0.3 s) enters
  // the balance. If it were missing or wrong at first order, the closure error would not fall
  // at second order.
  std::vector<BalanceRun> runs;
  const std::vector<double> steps{1e-5, 5e-6, 2.5e-6};
  for (double dt : steps) {
    Scene scene = settling_bed(0.5, 0.5, dt);
    scene.planes[0].velocity = {0.0, 0.0, 0.02};
    runs.push_back(run_balance(scene, kDuration));
  }
  EXPECT_NEAR(closure_order("moving floor", steps, runs), 2.0, 0.2);
  EXPECT_GT(runs.back().final.work_by_moving_walls, 0.03 * balance(runs.back().initial));
  EXPECT_LT(runs.back().max_closure_error, 1e-5);
}

/// Two spheres that overlap at t = 0 and slide past each other at 0.5 m/s: the contact exists at
/// the set-up evaluation, which sees a trial force above the Coulomb limit (the damping alone)
/// and stores the capped force as an elongation of the tangential spring. That elastic energy
/// (1.2e-8 J, 1.4e-4 of E0 here) is part of E0 and is released by the first steps, so the
/// balance still closes at second order (docs/verification/bonds.md, finding 1).
Scene sliding_pair_in_contact(double time_step) {
  Scene scene;
  scene.materials.push_back(make_material(1.0e7, 0.3, 2500.0, 0.5, 0.5));
  const double radius = 0.005;
  scene.particles.add({0.0, 0.0, 0.0}, radius, 0, {-0.25, 0.0, 0.0});
  scene.particles.add({0.0, 0.0, 2.0 * radius - 1e-5}, radius, 0, {0.25, 0.0, 0.0});
  scene.gravity = {0.0, 0.0, 0.0};
  scene.time.step = time_step;
  return scene;
}

TEST(EnergyBalance, AContactSlidingAtTheStartClosesTheBalance) {
  // 0.01 mm overlap and 0.5 m/s relative sliding: the pair separates within a fraction of a
  // millisecond; 5 ms covers the contact and the free flight after it.
  std::vector<BalanceRun> runs;
  const std::vector<double> steps{1e-6, 5e-7, 2.5e-7};
  for (double dt : steps) runs.push_back(run_balance(sliding_pair_in_contact(dt), 5e-3, 10));
  // A second-order closure (as the other cases) shows nothing is booked at first order or as a
  // constant offset; the bound at the finest step is far above the measured 4e-11 and far below
  // the 1.4e-4 of E0 the set-up spring would leave if it were not in E0.
  EXPECT_NEAR(closure_order("sliding pair", steps, runs), 2.0, 0.2);
  EXPECT_LT(runs.back().max_closure_error, 1e-5);
  EXPECT_GT(runs.back().final.friction_work, 0.0);
  EXPECT_GT(runs.back().initial.tangential_elastic, 0.0);  // the spring set at t = 0 (above)
}

TEST(EnergyBalance, PeriodicChuteBalanceClosesAcrossWraps) {
  // Gravity has a component along the periodic x axis, so wrapping a position changes -m g.x;
  // the reported potential is that of the unwrapped positions and stays continuous.
  std::vector<BalanceRun> runs;
  const std::vector<double> steps{1e-5, 5e-6, 2.5e-6};
  for (double dt : steps) runs.push_back(run_balance(periodic_chute(dt), kDuration));
  EXPECT_NEAR(closure_order("periodic chute", steps, runs), 2.0, 0.2);
  EXPECT_LT(runs.back().max_closure_error, 1e-5);
  // The positions read back lie inside the box, and spheres did cross the boundary: the
  // reported potential (of the unwrapped positions) differs from that of the wrapped positions
  // by at least one sphere's m g_x L.
  const Scene start = periodic_chute(2.5e-6);
  const ParticleArrays& p = runs.back().final_state.particles;
  double wrapped_potential = 0.0;
  double smallest_wrap = 1e300;
  for (std::size_t i = 0; i < start.particles.size(); ++i) {
    EXPECT_GE(p.position[i].x, 0.0);
    EXPECT_LT(p.position[i].x, 0.06);
    EXPECT_GE(p.position[i].y, 0.0);
    EXPECT_LT(p.position[i].y, 0.06);
    const double mass = sphere_mass(p.radius[i], 2500.0);
    wrapped_potential -= mass * dot(start.gravity, p.position[i]);
    smallest_wrap = std::min(smallest_wrap, mass * start.gravity.x * 0.06);
  }
  const double unwrapped_potential = runs.back().final.gravitational_potential;
  std::printf("potential: reported %.6e J, of the wrapped positions %.6e J (one wrap >= %.2e J)\n",
              unwrapped_potential, wrapped_potential, smallest_wrap);
  EXPECT_GT(wrapped_potential - unwrapped_potential, 0.99 * smallest_wrap);
}

}  // namespace
}  // namespace touchdown::verification

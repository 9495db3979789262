// Cost of one multibody step (Google Benchmark): a pendulum, the four-bar, and the lander
// (lander::build_lander_model's multibody system) with spring or rigid secondary struts, in free flight and landing on the penalty ground through the
// coupling interface. Prints the table quoted in docs/verification/mbd.md:
//   build/<dir>/bench/mbd/mbd_step_cost --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <cmath>

#include "lander_ground.hpp"
#include "mechanism_builders.hpp"
#include "touchdown/mbd/multibody_system.hpp"

namespace touchdown::mbd {
namespace {

MultibodyDescription pendulum() {
  MultibodyDescription d;
  d.gravity = {0.0, -9.81, 0.0};
  RigidBody bob;
  bob.mass = 1.0;
  bob.inertia = {1e-2, 1e-2, 1e-2, 0, 0, 0};
  bob.position = {1.0, 0.0, 0.0};
  d.bodies.push_back(bob);
  Joint rod;
  rod.type = JointType::distance;
  rod.body_b = 0;
  rod.point_b = bob.position;
  d.joints.push_back(rod);
  return d;
}

MultibodyDescription four_bar() {
  const Vec3 pa{0.5 * std::cos(0.3), 0.5 * std::sin(0.3), 0}, o4{2.0, 0, 0};
  const Vec3 d = o4 - pa;
  const double dist = norm(d), along = (4.0 - 2.25 + dist * dist) / (2 * dist);
  const Vec3 e = d / dist;
  const Vec3 pb = pa + along * e + std::sqrt(4.0 - along * along) * Vec3{-e.y, e.x, 0};
  MultibodyDescription m;
  m.gravity = {0.0, -9.81, 0.0};
  m.bodies.push_back(test::slender_link("crank", {0, 0, 0}, pa, 1.0));
  m.bodies.push_back(test::slender_link("coupler", pa, pb, 2.0));
  m.bodies.push_back(test::slender_link("rocker", o4, pb, 1.5));
  m.bodies[0].angular_velocity = {0, 0, 6.0};
  m.joints.push_back(test::pin("O2", ground_body, 0, {0, 0, 0}));
  m.joints.push_back(test::pin("A", 0, 1, pa));
  m.joints.push_back(test::pin("B", 1, 2, pb));
  m.joints.push_back(test::pin("O4", ground_body, 2, o4));
  return m;
}

void report(benchmark::State& state, const MultibodySystem& system) {
  state.counters["bodies"] = static_cast<double>(system.body_count());
  state.counters["equations"] = system.constraint_count();
  state.counters["rank"] = system.constraint_rank();
  state.counters["iterations"] = system.last_projection_iterations();
}

void BM_Pendulum(benchmark::State& state) {
  MultibodySystem system(pendulum(), MultibodySettings{1e-4});
  for (auto _ : state) system.step();
  report(state, system);
}
BENCHMARK(BM_Pendulum);

void BM_FourBar(benchmark::State& state) {
  MultibodySystem system(four_bar(), MultibodySettings{1e-4});
  for (auto _ : state) system.step();
  report(state, system);
}
BENCHMARK(BM_FourBar);

void BM_LanderLanding(benchmark::State& state) {
  const auto struts = static_cast<test::SecondaryStruts>(state.range(0));
  const lander::LanderModel model = test::lunar_lander(struts, {0.0, 0.0, -4.0});
  MultibodySystem system(model.multibody, MultibodySettings{1e-5});
  const test::PenaltyGround ground(model);
  for (auto _ : state) {
    test::step_on_ground(system, ground);
    if (system.time() > 0.3) {  // restart the landing so every sample includes contact
      state.PauseTiming();
      system = MultibodySystem(model.multibody, MultibodySettings{1e-5});
      state.ResumeTiming();
    }
  }
  report(state, system);
}
BENCHMARK(BM_LanderLanding)
    ->Arg(static_cast<int>(test::SecondaryStruts::springs))
    ->Arg(static_cast<int>(test::SecondaryStruts::rigid_distance));

}  // namespace
}  // namespace touchdown::mbd

BENCHMARK_MAIN();

/// The multi-rate option of the coupled loop (docs/theory/coupling.md section 7): with k = 1 the
/// general loop reproduces the single-rate loop bitwise; with k > 1 the long step's loads give
/// exactly the soil's impulse (momentum to round-off), and the error against k = 1 falls like
/// (k dt)^p with the order p measured; a flexible footpad on the paper bed's heavy spheres keeps
/// its ledger at k = 4 and 8.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "flexible_pad_support.hpp"
#include "footpad_drop_support.hpp"

namespace touchdown::verification {
namespace {

BackendOptions serial() {
  BackendOptions o;
  o.threads = 1;
  return o;
}

/// The flexible pad's mesh on a rigid 10 kg body (no structure).
FlexiblePad rigid_pad(double height, double speed) {
  FlexiblePad p = flexible_pad(height, speed, 1);
  p.bodies.bodies[0].mass = 10.0;
  p.bodies.bodies[0].inertia = {0.025, 0.025, 0.05, 0, 0, 0};
  return p;
}

TEST(MultiRate, OneDemStepPerLongStepReproducesTheSingleRateLoopBitwise) {
  const Scene& scene = flexible_test_bed();
  const FlexiblePad pad = rigid_pad(flexible_bed_top(scene) + 0.002, 1.0);
  coupling::CoupledSimulation single(scene, pad.bodies, {pad.mesh}, BackendKind::cpu, serial());
  coupling::CouplingOptions one;
  one.multi_rate_steps = 1;
  coupling::CoupledSimulation general(scene, pad.bodies, {pad.mesh}, {}, one, BackendKind::cpu, serial());
  const int steps = static_cast<int>(0.04 / scene.time.step);
  single.advance(steps);
  general.advance(steps);
  const ParticleSnapshot a = single.soil().read_particles();
  const ParticleSnapshot b = general.soil().read_particles();
  int differing = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    differing += a.particles.position[i].x != b.particles.position[i].x ||
                 a.particles.position[i].y != b.particles.position[i].y ||
                 a.particles.position[i].z != b.particles.position[i].z ||
                 a.particles.velocity[i].z != b.particles.velocity[i].z ||
                 a.particles.angular_velocity[i].x != b.particles.angular_velocity[i].x;
  }
  const mbd::BodyState sa = single.bodies().body_state(0), sb = general.bodies().body_state(0);
  std::printf("%d steps: %d particles differ; body z %.17g vs %.17g; closure %.6e vs %.6e; soil "
              "force %.17g vs %.17g\n",
              steps, differing, sa.position.z, sb.position.z, single.energy().closure_error(),
              general.energy().closure_error(), single.soil_loads()[0].force.z,
              general.soil_loads()[0].force.z);
  EXPECT_GT(single.soil().mesh_contacts().size(), 0u);  // a landing, not a free fall
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(sa.position.x, sb.position.x);
  EXPECT_EQ(sa.position.z, sb.position.z);
  EXPECT_EQ(sa.velocity.z, sb.velocity.z);
  EXPECT_EQ(sa.angular_velocity.x, sb.angular_velocity.x);
  EXPECT_EQ(single.energy().closure_error(), general.energy().closure_error());
  EXPECT_EQ(single.soil_loads()[0].force.z, general.soil_loads()[0].force.z);
}

TEST(MultiRate, LongStepsDeliverTheSoilsImpulseExactly) {
  const Scene& scene = flexible_test_bed();
  const FlexiblePad pad = rigid_pad(flexible_bed_top(scene) + 0.002, 1.0);
  coupling::CouplingOptions eight;
  eight.multi_rate_steps = 8;
  coupling::CoupledSimulation sim(scene, pad.bodies, {pad.mesh}, {}, eight, BackendKind::cpu, serial());
  const Vec3 p0 = sim.linear_momentum();
  double worst = 0.0;
  for (int n = 0; n < static_cast<int>(0.06 / scene.time.step) / 8; ++n) {
    sim.advance(8);
    worst = std::max(worst, norm(sim.linear_momentum() - p0 - sim.external_impulse()));
  }
  std::printf("k = 8, rigid pad: momentum residual %.2e N s of %.2f N s\n", worst,
              norm(sim.external_impulse()));
  EXPECT_THROW(sim.advance(3), std::invalid_argument);  // not a whole number of long steps
  // Round-off of the sums (as for k = 1).
  EXPECT_LT(worst, 1e-12 * norm(sim.external_impulse()));
}

struct Outcome {
  double z = 0.0, vz = 0.0;
};

Outcome landing(int k, bool flexible, double duration) {
  const Scene& scene = flexible_test_bed();
  const FlexiblePad pad = flexible ? flexible_pad(flexible_bed_top(scene) + 0.002, 1.0, 1)
                                   : rigid_pad(flexible_bed_top(scene) + 0.002, 1.0);
  coupling::CouplingOptions o;
  o.multi_rate_steps = k;
  std::vector<coupling::FlexibleStructureDescription> structures;
  if (flexible) structures.push_back(pad.structure);
  coupling::CoupledSimulation sim(scene, pad.bodies, {pad.mesh}, structures, o, BackendKind::cpu, serial());
  const int steps = static_cast<int>(duration / scene.time.step) / 16 * 16;
  sim.advance(steps);
  const mbd::BodyState s = sim.bodies().body_state(0);
  return {s.position.z, s.velocity.z};
}

TEST(MultiRate, ErrorAgainstTheSingleRateLoopFallsWithTheLongStep) {
  for (bool flexible : {false, true}) {
    const double duration = 0.02;  // the impact: first contact to the peak force
    const Outcome reference = landing(1, flexible, duration);
    std::vector<double> error;
    const std::vector<int> ks = {2, 4, 8};
    for (int k : ks) {
      const Outcome o = landing(k, flexible, duration);
      error.push_back(std::fabs(o.z - reference.z));
      std::printf("%s pad, k = %d: body z error %.3e m, vz error %.3e m/s\n",
                  flexible ? "flexible" : "rigid", k, error.back(), std::fabs(o.vz - reference.vz));
    }
    const double order = std::log(error[2] / error[0]) / std::log(4.0);
    std::printf("%s pad: measured order of the position error in k dt: %.2f\n",
                flexible ? "flexible" : "rigid", order);
    // The error grows with the long step at about second order: the Hermite paths are exact to
    // O(h^4) for the meshes, the long step's loads deliver the soil's impulse exactly, and what
    // remains is the velocity Verlet / trapezoidal split of that impulse, O(h^2) (measured 1.8
    // rigid, 3.8 flexible over k = 2..8 with the elastic part's linear path, 4.4 with the
    // Hermite path before; 1.5 accepted, far from first order).
    EXPECT_GT(error[1], error[0]);
    EXPECT_GT(error[2], error[1]);
    EXPECT_GT(order, 1.5);
  }
}

}  // namespace
}  // namespace touchdown::verification

namespace touchdown::verification {
namespace {

struct FootpadRun {
  double max_closure = 0.0;        ///< largest |closure_error()| over the run
  double soil_dissipated = 0.0;    ///< J at the end
  double vz = 0.0;                 ///< body velocity at the end, m/s
  double impulse = 0.0;            ///< soil's impulse on the dish over the run (from vz), N s
  std::vector<double> force;       ///< soil force on the dish at each multiple of 8 DEM steps, N
  double plate_kinetic_peak = 0.0; ///< J
};

FootpadRun drop_footpad(int k) {
  // The paper bed's sphere size (0.5 kg spheres on the dish's gram nodes), a leg's share of the
  // 1000 kg lander (250 kg) at the paper's 4 m/s, the paper scene's DEM step (0.05 Rayleigh).
  const FootpadDrop drop = footpad_drop(200, 0.0405, 0.0495, 250.0, 4.0, 5.87e-5);
  coupling::CouplingOptions o;
  o.multi_rate_steps = k;
  coupling::CoupledSimulation sim(drop.soil, drop.bodies, {drop.mesh}, {drop.dish}, o,
                                  BackendKind::cpu, serial());
  FootpadRun r;
  const double v0 = drop.bodies.bodies[0].velocity.z;
  const int steps = static_cast<int>(0.06 / drop.soil.time.step) / 16 * 16;
  for (int n = 0; n < steps; n += k) {
    sim.advance(k);
    const coupling::CoupledEnergy e = sim.energy();
    r.max_closure = std::max(r.max_closure, std::fabs(e.closure_error()));
    r.plate_kinetic_peak = std::max(r.plate_kinetic_peak, e.structure_kinetic);
    if ((n + k) % 8 == 0) r.force.push_back(norm(sim.mesh_load(0).force));
  }
  r.soil_dissipated = sim.energy().soil.dissipated();
  r.vz = sim.bodies().body_state(0).velocity.z;
  r.impulse = drop.bodies.bodies[0].mass * (r.vz - v0);
  return r;
}

TEST(MultiRate, FlexibleFootpadOnHeavySpheresKeepsItsLedgerAtLongSteps) {
  const FootpadRun single = drop_footpad(1);
  std::printf("k = 1: max |closure| %.3e, soil dissipated %.2f J, body vz %.6f m/s, plate kinetic "
              "peak %.3e J\n",
              single.max_closure, single.soil_dissipated, single.vz, single.plate_kinetic_peak);
  std::vector<double> vz_error, force_error;
  for (const int k : {2, 4, 8}) {
    const FootpadRun r = drop_footpad(k);
    vz_error.push_back(std::fabs(r.vz - single.vz));
    // Mean |force difference| at the common samples (every 8 DEM steps), relative to the peak.
    double sum = 0.0, peak = 0.0;
    for (std::size_t i = 0; i < std::min(r.force.size(), single.force.size()); ++i) {
      sum += std::fabs(r.force[i] - single.force[i]);
      peak = std::max(peak, single.force[i]);
    }
    force_error.push_back(sum / static_cast<double>(single.force.size()) / peak);
    std::printf("k = %d: max |closure| %.3e, soil dissipated %.2f J (%+.2f %%), body vz %.6f m/s "
                "(error %.3e), mean force error %.3e of the peak, plate kinetic peak %.3e J\n",
                k, r.max_closure, r.soil_dissipated,
                100.0 * (r.soil_dissipated / single.soil_dissipated - 1.0), r.vz, vz_error.back(),
                force_error.back(), r.plate_kinetic_peak);
    // The ledger at k = 4 and 8. The elastic part of the mesh's path is linear in the long step
    // (docs/theory/coupling.md section 7), so the soil's work on it is the structure's own but
    // for the last DEM step's velocity (the trial's): the closure grows about linearly in h from
    // k = 1's 4.6e-4 (measured 4.9e-4, 1.1e-3, 2.2e-3 at k = 2, 4, 8; since the long step's end
    // load takes off the carried contact correction, 1.04e-3, 1.15e-3, 1.36e-3). 5e-3 is 2.3x the k = 8
    // value and fails the Hermite path of the elastic part (the code before: 3.5e-3 and 1.8e-2
    // at k = 4 and 8, the soil dissipating 3.8 % more than at k = 1 at k = 8 for energy that the
    // plate never gave; now +0.15 % and +0.33 %). The 1 % bound on the soil's dissipation is 3x
    // the k = 8 value and below the old 3.8 %.
    if (k >= 4) {
      EXPECT_LT(r.max_closure, 5e-3) << "k = " << k;
      EXPECT_LT(std::fabs(r.soil_dissipated / single.soil_dissipated - 1.0), 1e-2) << "k = " << k;
    }
  }
  // The force history converges towards k = 1: measured 2.5e-3, 6.2e-3, 1.5e-2 of the peak at
  // k = 2, 4, 8, order 1.29 (since the end load takes off the carried correction: 3.0e-3,
  // 5.5e-3, 1.1e-2, order 0.91) (first order is what the sampled contact events allow: a sphere
  // meets the dish up to h - dt later). The errors must grow with k and the order exceed 0.8
  // (the scatter of the contact events; no convergence would give 0).
  const double order = std::log(force_error[2] / force_error[0]) / std::log(4.0);
  std::printf("measured order of the mean force error in k dt (k = 2 to 8): %.2f\n", order);
  EXPECT_GT(force_error[1], force_error[0]);
  EXPECT_GT(force_error[2], force_error[1]);
  EXPECT_GT(order, 0.8);
}

}  // namespace
}  // namespace touchdown::verification

namespace touchdown::verification {
namespace {

/// The structure's elastic displacements (body frame, 6 per node, attached nodes 0).
Eigen::VectorXd displacements(const coupling::FlexibleStructure& s) { return s.elastic_displacement(); }

TEST(MultiRate, LongStepLoadsCarryTheSoilsImpulseWhateverTheCarriedContactCorrection) {
  // The multi-rate long step's end load is F_end = 2/k sum - F_0, made against the soil's start
  // force F_0; restart() adds the implicit exchange's carried correction c (its estimate of the
  // force at the structure's own state) to the start load. The step's two loads must still sum
  // to 2 F_mean, the soil's impulse (docs/theory/coupling.md section 7): with c left in, it acts
  // with weight h/2 where the soil's trapezoids give the start point dt/2, k times over, and the
  // flexible lander's dish at k = 4 on the quick bed rang up without bound (leg 3 at 530 kN).
  // Plate A: a first step with a linearised contact on three centre nodes (so it carries c
  // into the next restart), then a long step (no contact linearised) with start and end loads
  // F_0, F_e. Plate B: the same first step with the load c added explicitly (the same state,
  // no carried correction), then the long step with F_0 + c and F_e - c: the sum the fixed step
  // must see. A and B must agree to round-off; the old end load (A without the long-step flag)
  // must not (it sees F_0 + c and F_e).
  FlexiblePad pad = flexible_pad(1.0, 0.0, 1);
  pad.structure.mesh = -1;
  const double h = 4 * 5.87e-5;  // the quick bed's DEM step at k = 4
  const coupling::BodyPose pose{};  // at rest at the origin: loads only, no frame loads
  const Vec3 no_gravity{0.0, 0.0, 0.0}, zero{0.0, 0.0, 0.0};
  coupling::FlexibleStructure a(pad.structure, pose, no_gravity, h);
  const std::size_t n = a.node_count();
  const std::vector<Vec3> none(n, zero);
  std::vector<Vec3> f1(n, zero), f0(n, zero), fe(n, zero);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i);
    f1[i] = {0.3 * std::sin(s), 0.2 * std::cos(s), -5.0 - std::sin(0.7 * s)};
    f0[i] = {0.1 * std::cos(s), -0.2 * std::sin(s), -8.0 + std::cos(1.3 * s)};
    fe[i] = {-0.2 * std::sin(s), 0.1, -6.0 - 0.5 * std::cos(s)};
  }
  coupling::ContactLinearisation contact;
  contact.nodes = {0, 2, 1};
  contact.weights = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
  contact.normal = {0.0, 0.0, 1.0};
  contact.stiffness = 5.0e6;  // N/m: S_n + 2/h gamma_n of a 0.5 kg sphere at 500 N (section 7)
  std::vector<Vec3> trial_x, trial_v;
  Eigen::VectorXd trial = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * n));
  const auto first_step = [&](coupling::FlexibleStructure& s) {
    s.restart(pose, zero, zero, none);
    s.set_contact_linearisation(pose, {contact});
    s.predict(pose, zero, zero, none, trial_x, trial_v);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d rest = s.body_frame_model().nodes[i];
      const auto r = static_cast<Eigen::Index>(6 * i);
      trial(r) = trial_x[i].x - rest(0);
      trial(r + 1) = trial_x[i].y - rest(1);
      trial(r + 2) = trial_x[i].z - rest(2);
    }
    s.step(pose, zero, zero, f1);
  };
  coupling::FlexibleStructure old(pad.structure, pose, no_gravity, h);
  first_step(a);
  first_step(old);
  // c = -K_c (u - u_trial), K_c = S w w^T along the normal with the area weights.
  const Eigen::VectorXd ua = displacements(a);
  double gap = 0.0;
  for (int j = 0; j < 3; ++j) {
    const auto i = static_cast<Eigen::Index>(6 * contact.nodes[static_cast<std::size_t>(j)] + 2);
    gap += contact.weights[static_cast<std::size_t>(j)] * (ua(i) - trial(i));
  }
  std::vector<Vec3> c(n, zero);
  for (int j = 0; j < 3; ++j) {
    c[static_cast<std::size_t>(contact.nodes[static_cast<std::size_t>(j)])] =
        Vec3{0.0, 0.0, -contact.stiffness * contact.weights[static_cast<std::size_t>(j)] * gap};
  }
  ASSERT_GT(std::fabs(gap), 1e-9);  // the first step leaves a correction to carry
  coupling::FlexibleStructure b(pad.structure, pose, no_gravity, h);
  b.restart(pose, zero, zero, none);
  b.predict(pose, zero, zero, none, trial_x, trial_v);
  std::vector<Vec3> f1c(n), f0c(n), fec(n);
  for (std::size_t i = 0; i < n; ++i) {
    f1c[i] = f1[i] + c[i];
    f0c[i] = f0[i] + c[i];
    fec[i] = fe[i] - c[i];
  }
  b.step(pose, zero, zero, f1c);
  const double scale = ua.norm();
  ASSERT_LT((displacements(b) - ua).norm(), 1e-10 * scale);  // the same state, no correction
  for (coupling::FlexibleStructure* s : {&a, &old}) {
    s->restart(pose, zero, zero, f0);
    s->set_contact_linearisation(pose, {});
    s->predict(pose, zero, zero, f0, trial_x, trial_v);
  }
  a.step(pose, zero, zero, fe, true);
  old.step(pose, zero, zero, fe, false);
  b.restart(pose, zero, zero, f0c);
  b.predict(pose, zero, zero, f0c, trial_x, trial_v);
  b.step(pose, zero, zero, fec);
  const double fixed_error = (displacements(a) - displacements(b)).norm() / displacements(b).norm();
  const double old_error = (displacements(old) - displacements(b)).norm() / displacements(b).norm();
  std::printf("long step after a carried correction: relative difference from the soil's impulse "
              "%.2e (long-step loads), %.2e (the correction kept in the end load)\n",
              fixed_error, old_error);
  // Round-off of two sparse solves (the Woodbury and the plain one) on a 1e-4 m field: 1e-9.
  EXPECT_LT(fixed_error, 1e-9);
  // The old end load keeps c in the step: an O(c / F) difference (measured ~1e-1 here).
  EXPECT_GT(old_error, 1e-3);
}

}  // namespace
}  // namespace touchdown::verification

namespace touchdown::verification {
namespace {

struct HeldDishRun {
  std::vector<double> force;  ///< |soil force on the dish| every 4 DEM steps, N
  Eigen::VectorXd displacement;
  std::vector<double> particle_z;
};

/// The dish on a footpad body of 1e9 kg driven at 1 m/s into 200 of the paper bed's spheres
/// (0.5 kg on the dish's gram nodes), 408 DEM steps of 5.87e-5 s: the
/// body's path is a parabola (lunar gravity; the soil's 1e4 N move it by 1e-5 m/s^2), which the
/// long step's Hermite path reproduces exactly, so a dish stepped at the DEM step inside the long
/// step meets the soil as at k = 1.
HeldDishRun held_dish(int k, bool at_soil_step) {
  FootpadDrop drop = footpad_drop(200, 0.0405, 0.0495, 1e9, 1.0, 5.87e-5);
  // Lowered by 58 mm (the bed's top sphere stands that far above the spheres under the dish's
  // centre): the dish meets the soil after about 60 DEM steps.
  drop.bodies.bodies[0].position.z -= 0.058;
  for (auto& x : drop.dish.model.nodes) x(2) -= 0.058;
  coupling::CouplingOptions o;
  o.multi_rate_steps = k;
  o.mesh_structures_at_soil_step = at_soil_step;
  coupling::CoupledSimulation sim(drop.soil, drop.bodies, {drop.mesh}, {drop.dish}, o,
                                  BackendKind::cpu, serial());
  HeldDishRun r;
  for (int n = 0; n < 408; n += 4) {
    sim.advance(4);
    r.force.push_back(norm(sim.mesh_load(0).force));
  }
  r.displacement = sim.structure(0).elastic_displacement();
  for (const Vec3& x : sim.soil().read_particles().particles.position) r.particle_z.push_back(x.z);
  return r;
}

double largest_force_difference(const HeldDishRun& a, const HeldDishRun& b) {
  double d = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < a.force.size(); ++i) {
    d = std::max(d, std::fabs(a.force[i] - b.force[i]));
    peak = std::max(peak, a.force[i]);
  }
  return d / peak;
}

TEST(MultiRate, DishesAtTheSoilStepMeetTheSoilAsAtSingleRate) {
  // The loop that rang up the flexible lander's dish at k = 4 on the quick bed (docs/theory/
  // coupling.md section 7, "the second loop") is the dish's exchange with the heavy spheres at
  // the long step: the soil's mean force over k DEM steps against a trial that holds the spheres
  // at their start. mesh_structures_at_soil_step steps the structures with a contact mesh at
  // the DEM step inside the long step, with the k = 1 exchange at each; with the carrying body
  // on a path the long step's Hermite interpolation reproduces, the dish and the soil must then
  // follow the k = 1 run to round-off amplified by the soil's contacts, where the dish stepped
  // at the long step differs at first order in h.
  const HeldDishRun single = held_dish(1, false);
  const HeldDishRun single_option = held_dish(1, true);
  // No effect at k = 1: bitwise.
  EXPECT_EQ(single.force, single_option.force);
  EXPECT_EQ(single.particle_z, single_option.particle_z);
  const HeldDishRun sub = held_dish(4, true);
  const HeldDishRun old = held_dish(4, false);
  const double sub_force = largest_force_difference(single, sub);
  const double old_force = largest_force_difference(single, old);
  const double sub_disp = (sub.displacement - single.displacement).norm() / single.displacement.norm();
  const double old_disp = (old.displacement - single.displacement).norm() / single.displacement.norm();
  std::printf("k = 4 against k = 1, largest force difference / peak, dish displacement: at the "
              "soil step %.3e, %.3e; at the long step %.3e, %.3e\n",
              sub_force, sub_disp, old_force, old_disp);
  // Measured: see the printout and docs/theory/coupling.md section 7. The bound 1e-6 is far
  // above round-off amplified over 374 contact steps and far below the long step's first-order
  // difference (percent).
  EXPECT_LT(sub_force, 1e-6);
  EXPECT_LT(sub_disp, 1e-6);
  EXPECT_GT(old_force, 1e-3);
}

}  // namespace
}  // namespace touchdown::verification

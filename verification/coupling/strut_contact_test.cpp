/// Struts touching the soil (coupling::CouplingOptions::capsules, docs/theory/coupling.md
/// section 2, "Struts"): a rigid strut body pressed into a small bed receives exactly minus what
/// the particles receive (momentum to round-off) and the ledger closes at second order in dt; a
/// flexible cantilever beam under a sphere deflects as the static beam under the measured
/// contact force (the loads reach the beam nodes by Eqs. 21-23 with end moments; the exchange is
/// explicit and stable); the lander's strut touches a few spheres under it with the ledger closed.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "contact_test_support.hpp"
#include "flexible_pad_support.hpp"
#include "four_patches_support.hpp"
#include "touchdown/contact/sphere_capsule.hpp"
#include "touchdown/coupling/capsule_loads.hpp"
#include "touchdown/coupling/coupled_simulation.hpp"
#include "touchdown/coupling/lander_landing.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/fem/beam_section.hpp"
#include "touchdown/lander/lander_model.hpp"

namespace touchdown::verification {
namespace {

// --- A rigid strut on a body ---------------------------------------------------------------

/// A 5 kg steel strut: a slightly bent polyline of two capsules (radii 25 and 20 mm, 0.22 m
/// long) along x on one body, its lowest point `gap` above the bed's top, falling at 1 m/s and
/// turning slowly (so the wall velocity has its w x r part).
struct StrutBody {
  mbd::MultibodyDescription bodies;
  coupling::BodyCapsuleChain chain;
};

StrutBody strut_body(double bed_top, double gap) {
  StrutBody s;
  mbd::RigidBody b;
  b.name = "strut";
  b.mass = 5.0;
  const double length = 0.22;
  b.inertia = {1e-3, b.mass * length * length / 12.0, b.mass * length * length / 12.0, 0, 0, 0};
  b.position = {0.01, -0.02, bed_top + gap + 0.025};
  b.velocity = {0.0, 0.0, -1.0};
  b.angular_velocity = {0.3, 1.0, 0.5};
  s.bodies.bodies.push_back(b);
  s.chain.name = "test strut";
  s.chain.body = 0;
  s.chain.material = 1;
  s.chain.body_nodes = {{-0.11, 0.0, 0.004}, {0.0, 0.0, 0.0}, {0.11, 0.0, 0.009}};
  s.chain.radii = {0.025, 0.020};
  return s;
}

Scene strut_bed(double time_step) {
  Scene scene = flexible_test_bed();
  scene.time.step = time_step;
  return scene;
}

TEST(StrutContact, RigidStrutReceivesMinusTheParticlesForcesAndConservesMomentum) {
  const Scene scene = strut_bed(flexible_test_bed().time.step);
  const StrutBody strut = strut_body(flexible_bed_top(scene), 0.002);
  coupling::CouplingOptions options;
  options.capsules = {strut.chain};
  BackendOptions serial;
  serial.threads = 1;
  coupling::CoupledSimulation sim(scene, strut.bodies, {}, {}, options, BackendKind::cpu, serial);
  const Vec3 p0 = sim.linear_momentum();
  double worst_momentum = 0.0, worst_force = 0.0, peak = 0.0;
  std::size_t most = 0;
  const int steps = static_cast<int>(0.06 / scene.time.step);
  for (int n = 0; n < steps; ++n) {
    sim.advance(1);
    worst_momentum =
        std::max(worst_momentum, norm(sim.linear_momentum() - p0 - sim.external_impulse()));
    // The body's load against the sum of the contacts' forces and moments as the soil reports
    // them (the particle receives the negative of each record).
    Vec3 sum;
    for (const CapsuleContactForce& c : sim.soil().capsule_contacts()) sum += c.force;
    worst_force = std::max(worst_force, norm(sim.soil_loads()[0].force - sum));
    peak = std::max(peak, sim.soil_loads()[0].force.z);
    most = std::max(most, sim.capsule_contact_count(0));
  }
  std::printf("%d steps of %.3e s: peak soil force on the strut %.1f N with up to %zu contacts; "
              "body force - sum of contact forces %.2e N; momentum residual %.2e N s (impulses "
              "%.2f N s)\n",
              steps, scene.time.step, peak, most, worst_force, worst_momentum,
              norm(sim.external_impulse()));
  EXPECT_GT(most, 2u);         // the strut did land on several spheres
  EXPECT_GT(peak, 5.0 * 9.81);  // and was stopped by them (more than its weight)
  // The same sums in another order: round-off of a few terms of order 10 N.
  EXPECT_LT(worst_force, 1e-12 * peak);
  // Both sides kick with the same forces: round-off of summing ~100 momenta over the steps
  // (as the pad's coupled_loop_test, 1e-12 of the impulses).
  EXPECT_LT(worst_momentum, 1e-12 * std::max(5.0 * 9.81 * sim.time(), norm(sim.external_impulse())));
}

TEST(StrutContact, RigidStrutLedgerClosesAtSecondOrderInTheTimeStep) {
  std::vector<double> closure, mismatch;
  for (double factor : {1.0, 0.5}) {
    const Scene scene = strut_bed(flexible_test_bed().time.step * factor);
    const StrutBody strut = strut_body(flexible_bed_top(scene), 0.002);
    coupling::CouplingOptions options;
    options.capsules = {strut.chain};
    BackendOptions serial;
    serial.threads = 1;
    coupling::CoupledSimulation sim(scene, strut.bodies, {}, {}, options, BackendKind::cpu, serial);
    double worst = 0.0, worst_mismatch = 0.0;
    const int steps = static_cast<int>(0.06 / scene.time.step);
    for (int n = 0; n < steps; ++n) {
      sim.advance(1);
      const coupling::CoupledEnergy e = sim.energy();
      worst = std::max(worst, std::fabs(e.closure_error()));
      worst_mismatch = std::max(worst_mismatch, std::fabs(e.interaction_work_mismatch()));
    }
    const coupling::CoupledEnergy e = sim.energy();
    std::printf("dt %.3e: closure %.3e of %.3f J; contact work on the strut %.4f J, capsules' "
                "work on the soil %.4f J, interaction mismatch %.2e J\n",
                scene.time.step, worst, e.initial_total, e.contact_work_on_bodies,
                e.mesh_work_on_soil, worst_mismatch);
    closure.push_back(worst);
    mismatch.push_back(worst_mismatch);
  }
  // Second order: halving dt divides both by about 4 (> 3 accepted, as the pad's test).
  EXPECT_GT(closure[0] / closure[1], 3.0);
  EXPECT_GT(mismatch[0] / mismatch[1], 3.0);
  // Small next to what is in play (a few J): the pad's bound at the finer step.
  EXPECT_LT(closure[1], 1e-4);
}

TEST(StrutContact, RigidStrutAtMultiRateConservesMomentumAndClosesItsLedger) {
  // k = 4: the body steps once per 4 DEM steps with the soil's impulse over them, the chain on
  // the Hermite path between its ends (as the meshes: coupling_multi_rate_test).
  const Scene scene = strut_bed(flexible_test_bed().time.step);
  const StrutBody strut = strut_body(flexible_bed_top(scene), 0.002);
  coupling::CouplingOptions options;
  options.capsules = {strut.chain};
  options.multi_rate_steps = 4;
  BackendOptions serial;
  serial.threads = 1;
  coupling::CoupledSimulation sim(scene, strut.bodies, {}, {}, options, BackendKind::cpu, serial);
  const Vec3 p0 = sim.linear_momentum();
  double momentum = 0.0, closure = 0.0;
  std::size_t most = 0;
  const int long_steps = static_cast<int>(0.06 / scene.time.step) / 4;
  for (int n = 0; n < long_steps; ++n) {
    sim.advance(4);
    momentum = std::max(momentum, norm(sim.linear_momentum() - p0 - sim.external_impulse()));
    closure = std::max(closure, std::fabs(sim.energy().closure_error()));
    most = std::max(most, sim.capsule_contact_count(0));
  }
  std::printf("k = 4: %d long steps, up to %zu contacts; momentum residual %.2e N s; max closure "
              "%.2e\n",
              long_steps, most, momentum, closure);
  EXPECT_GT(most, 2u);
  // The long step delivers exactly the soil's impulse: round-off as at k = 1.
  EXPECT_LT(momentum, 1e-12 * std::max(5.0 * 9.81 * sim.time(), norm(sim.external_impulse())));
  // The ledger at k = 4: measured 1.4e-4 (k = 1: 3.5e-4, the DEM's own impact error dominates);
  // 1e-3 bounds it (a capsule path not booked at the given velocities would leave the J-sized
  // contact work, a closure of order 1e-1).
  EXPECT_LT(closure, 1e-3);
}

TEST(StrutContact, InconsistentCapsuleInputIsRejectedByKey) {
  const Scene scene = strut_bed(flexible_test_bed().time.step);
  StrutBody strut = strut_body(flexible_bed_top(scene), 0.01);
  const auto make = [&](const coupling::BodyCapsuleChain& chain) {
    coupling::CouplingOptions options;
    options.capsules = {chain};
    coupling::CoupledSimulation sim(scene, strut.bodies, {}, {}, options);
  };
  coupling::BodyCapsuleChain c = strut.chain;
  c.material = 7;
  EXPECT_THROW(make(c), InvalidSceneError);
  c = strut.chain;
  c.body = 2;
  EXPECT_THROW(make(c), InvalidSceneError);
  c = strut.chain;
  c.radii = {0.02};
  EXPECT_THROW(make(c), InvalidSceneError);
  c = strut.chain;
  c.radii[1] = -0.01;
  EXPECT_THROW(make(c), InvalidSceneError);
  c = strut.chain;
  c.structure = 0;  // there is no structure
  EXPECT_THROW(make(c), InvalidSceneError);
}

// --- A flexible cantilever under a sphere ---------------------------------------------------

constexpr double kBeamLength = 0.5;
constexpr int kBeamElements = 10;
constexpr double kTubeRadius = 0.025, kTubeWall = 0.002;
constexpr double kBeamHeight = 0.3;  // axis height, m

/// A steel tube cantilever along x (0.5 m, 10 Timoshenko elements, 50 x 2 mm), clamped at x = 0
/// to a 2 kg body held to the ground by a fixed joint; mass damping alpha = 40 1/s lets it settle
/// (every mode's amplitude decays as exp(-alpha t / 2): by e^-16 in 0.8 s). One heavy sphere (radius 30 mm,
/// density 7860, soil-like modulus) starts touching the tube's top at x = `load_x` (or far away,
/// x = 5 m, in free fall: the beam under its own weight alone).
struct Cantilever {
  Scene scene;
  mbd::MultibodyDescription bodies;
  coupling::FlexibleStructureDescription beam;
  coupling::BodyCapsuleChain chain;
};

Cantilever cantilever(double load_x, double time_step) {
  Cantilever c;
  Material heavy = paper_soil();
  heavy.name = "heavy sphere";
  heavy.density = 7860.0;
  c.scene.materials = {heavy, paper_steel()};
  c.scene.pair_overrides.push_back(paper_lander_soil_override());
  c.scene.gravity = {0.0, 0.0, -9.81};
  c.scene.time.step = time_step;
  const double r = 0.03;
  // Touching the tube's top with a 1 um overlap (it sinks to its static overlap at once).
  c.scene.particles.add({load_x, 0.0, kBeamHeight + kTubeRadius + r - 1e-6}, r, 0);

  mbd::RigidBody clamp;
  clamp.name = "clamp";
  clamp.mass = 2.0;
  clamp.inertia = {1e-2, 1e-2, 1e-2, 0, 0, 0};
  clamp.position = {0.0, 0.0, kBeamHeight};
  c.bodies.bodies.push_back(clamp);
  mbd::Joint fix;
  fix.name = "ground";
  fix.type = mbd::JointType::fixed;
  fix.body_a = mbd::ground_body;
  fix.body_b = 0;
  fix.point = clamp.position;
  c.bodies.joints.push_back(fix);

  fem::FemModel& m = c.beam.model;
  for (int i = 0; i <= kBeamElements; ++i) {
    m.nodes.emplace_back(kBeamLength * i / kBeamElements, 0.0, kBeamHeight);
  }
  const fem::IsotropicMaterial steel{207.0e9, 0.3, 7860.0};
  m.beam_sections.push_back(
      {fem::circular_tube_section(kTubeRadius, kTubeWall, 0.3), steel, fem::BeamTheory::timoshenko});
  c.chain.name = "cantilever";
  c.chain.body = 0;
  c.chain.material = 1;
  c.chain.structure = 0;
  for (int i = 0; i < kBeamElements; ++i) {
    fem::BeamElement e;
    e.nodes = {i, i + 1};
    e.section = 0;
    m.beams.push_back(e);
    c.chain.structure_beams.push_back(i);
    c.chain.radii.push_back(kTubeRadius);
  }
  for (int i = 0; i <= kBeamElements; ++i) {
    c.chain.structure_nodes.push_back(i);
    c.chain.body_nodes.push_back({kBeamLength * i / kBeamElements, 0.0, 0.0});
  }
  c.beam.name = "cantilever";
  c.beam.body = 0;
  c.beam.attached_nodes = {0};
  c.beam.mass_damping = 40.0;
  return c;
}

struct CantileverRun {
  double tip_deflection = 0.0;  ///< m, down positive
  Vec3 contact_force;           ///< on the beam, N (mean of the last 0.1 s)
  double axis_parameter = 0.0, segment = 0.0;
  double closure = 0.0;
  std::size_t contacts = 0;
};

CantileverRun run_cantilever(double load_x, double time_step, double duration) {
  const Cantilever c = cantilever(load_x, time_step);
  coupling::CouplingOptions options;
  options.capsules = {c.chain};
  BackendOptions serial;
  serial.threads = 1;
  coupling::CoupledSimulation sim(c.scene, c.bodies, {}, {c.beam}, options, BackendKind::cpu, serial);
  const auto steps = static_cast<std::int64_t>(duration / time_step);
  const auto average_from = static_cast<std::int64_t>((duration - 0.1) / time_step);
  CantileverRun run;
  std::int64_t averaged = 0;
  double tip = 0.0;
  for (std::int64_t n = 0; n < steps; ++n) {
    sim.advance(1);
    run.closure = std::max(run.closure, std::fabs(sim.energy().closure_error()));
    if (n < average_from) continue;
    for (const CapsuleContactForce& k : sim.soil().capsule_contacts()) {
      run.contact_force += k.force;
      run.axis_parameter = k.axis_parameter;
      run.segment = k.segment;
    }
    tip += kBeamHeight - sim.structure(0).node_positions()[kBeamElements].z;
    run.contacts = std::max(run.contacts, sim.capsule_contact_count(0));
    ++averaged;
  }
  run.contact_force = (1.0 / static_cast<double>(averaged)) * run.contact_force;
  run.tip_deflection = tip / static_cast<double>(averaged);
  return run;
}

TEST(StrutContact, CantileverUnderASphereDeflectsAsTheStaticBeamUnderTheContactForce) {
  // 1e-4 s is a tenth of the sphere's contact period (~2.8e-3 s under its weight) and far below
  // its Rayleigh step (2e-3 s); the beam is implicit (no step limit of its own).
  const double dt = 1e-4, duration = 0.8;
  const double load_x = 0.425;  // mid-element 8 (a point between nodes: the consistent loads)
  const CantileverRun loaded = run_cantilever(load_x, dt, duration);
  const CantileverRun free = run_cantilever(5.0, dt, duration);  // self-weight only
  // The static cantilever (Timoshenko) with a point load P at a: tip deflection
  // P a^2 (3L - a) / (6 E I) + P a / (kappa G A) (shear; constant beyond the load).
  const fem::BeamSection s = fem::circular_tube_section(kTubeRadius, kTubeWall, 0.3);
  const double youngs = 207.0e9, shear = youngs / (2.0 * 1.3);
  // The load where the sphere sits now (it creeps 0.2 mm towards the tip as the beam bends).
  const double L = kBeamLength;
  const double a = (loaded.segment + loaded.axis_parameter) * L / kBeamElements;
  const double load = -loaded.contact_force.z;
  const double expected = load * a * a * (3.0 * L - a) / (6.0 * youngs * s.second_moment_y) +
                          load * a / (s.shear_coefficient_y * shear * s.area);
  const double measured = loaded.tip_deflection - free.tip_deflection;
  std::printf("cantilever: contact force (%.3e, %.3e, %.5f) N on segment %.0f at t = %.4f "
              "(a = %.5f m, %zu contact); tip deflection %.4e m (self-weight %.4e m), static "
              "%.4e m (%.2e relative); max closure loaded %.2e, free %.2e\n",
              loaded.contact_force.x, loaded.contact_force.y, loaded.contact_force.z,
              loaded.segment, loaded.axis_parameter, a, loaded.contacts, measured,
              free.tip_deflection, expected, (measured - expected) / expected, loaded.closure,
              free.closure);
  ASSERT_EQ(loaded.contacts, 1u);
  // The sphere's weight (0.89 kg x 9.81) carried by the beam at rest.
  const double weight = 7860.0 * (4.0 / 3.0) * M_PI * 0.03 * 0.03 * 0.03 * 9.81;
  EXPECT_NEAR(load, weight, 1e-2 * weight);  // 1 %: the residual oscillation after 0.8 s
  EXPECT_NEAR(a, load_x, 1e-3);  // on the element it was put on, within 1 mm
  // The consistent loads make the nodal displacements of the discretised beam those of the
  // continuum beam for a point load; what is left is the residual oscillation averaged over
  // the last 0.1 s (measured 7e-5 relative): 1e-3.
  EXPECT_NEAR(measured, expected, 1e-3 * expected);
  // The explicit exchange stayed stable over 8000 steps (no blow-up) and the ledger closed.
  EXPECT_LT(loaded.closure, 1e-3);
}

TEST(StrutContact, ASphereOnTheCantileversEndCapLoadsItsLastElement) {
  // Put 10 mm beyond the tip, the sphere falls about 0.9 mm onto the tube's rounded end (the end
  // region: t = 1, the point of action beyond the last node) and slides off it. The end-cap
  // contact's point lies outside the element; its loads must still go to the element (force at
  // the end node, the lever's moment as a couple) and the ledger close. 1e-4 s as above.
  const double dt = 1e-4;
  const Cantilever c = cantilever(kBeamLength + 0.01, dt);
  coupling::CouplingOptions options;
  options.capsules = {c.chain};
  BackendOptions serial;
  serial.threads = 1;
  coupling::CoupledSimulation sim(c.scene, c.bodies, {}, {c.beam}, options, BackendKind::cpu, serial);
  std::size_t end_contacts = 0;
  double closure = 0.0, largest_force = 0.0;
  for (int n = 0; n < 2000; ++n) {
    ASSERT_NO_THROW(sim.advance(1)) << "step " << n;
    closure = std::max(closure, std::fabs(sim.energy().closure_error()));
    for (const CapsuleContactForce& k : sim.soil().capsule_contacts()) {
      EXPECT_EQ(k.segment, kBeamElements - 1);
      if (k.axis_parameter == 1.0) ++end_contacts;
      largest_force = std::max(largest_force, norm(k.force));
    }
  }
  std::printf("end cap: %zu steps in the end region, largest force %.3f N, max closure %.2e\n",
              end_contacts, largest_force, closure);
  EXPECT_GT(end_contacts, 10u);  // it did rest on the end cap for a while
  EXPECT_GT(largest_force, 1.0);
  EXPECT_LT(closure, 1e-3);  // the bound of the side-loaded cantilever above
}

// --- The lander's strut touching soil ---------------------------------------------------------

lander::LanderModel strut_test_lander(lander::LanderFidelity fidelity) {
  lander::LanderDescription d;
  d.fidelity = fidelity;
  // The lander of coupling_lander_landing_test (250 kg at 1 m/s, weak honeycomb).
  d.total_mass = 250.0;
  d.clearance = patch_top(four_patches()) + 0.005;
  d.velocity = {0.0, 0.0, -1.0};
  d.buffer.stages = {{1.0e3, 0.05}, {2.0e3, 0.05}};
  return lander::build_lander_model(d);
}

/// The four patches plus three free spheres right under leg 0's lower cylinder (at its middle),
/// their gaps to the tube 3 mm: the strut meets them as the pads meet the patches (the lander
/// falls 5 mm onto those) and knocks them away (free: a sphere pinched against a support would
/// be crushed by the 250 kg lander). In 0.04 s they fall 1.3 mm under the Moon's gravity.
Scene patches_with_spheres_under_a_strut(const lander::LanderModel& model) {
  Scene s = four_patches();
  const int chain = 1;  // leg 0: upper cylinder, lower cylinder, secondary struts
  const coupling::BodyCapsuleChain& c = model.capsules[chain];
  const mbd::RigidBody& b = model.multibody.bodies[static_cast<std::size_t>(c.body)];
  const Eigen::Quaterniond q(b.orientation.w, b.orientation.x, b.orientation.y, b.orientation.z);
  const auto world = [&](Vec3 v) {
    const Eigen::Vector3d r = q.normalized() * Eigen::Vector3d(v.x, v.y, v.z);
    return b.position + Vec3{r.x(), r.y(), r.z()};
  };
  const Vec3 a = world(c.body_nodes[0]), e = world(c.body_nodes[1]);
  const Vec3 middle = 0.5 * (a + e);
  const double r = 0.022, reach = c.radii[0] + r + 0.003;
  for (double offset : {-0.045, 0.0, 0.045}) {
    const Vec3 column = middle + Vec3{0.0, offset, 0.0};
    // The height at which the sphere's centre is `reach` from the axis (bisection: the distance
    // grows as it goes down).
    double low = column.z - 1.0, high = column.z;
    for (int it = 0; it < 100; ++it) {
      const double z = 0.5 * (low + high);
      const Vec3 p{column.x, column.y, z};
      const double d = norm(closest_point_on_segment(p, a, e) - p);
      (d > reach ? low : high) = z;
    }
    s.particles.add({column.x, column.y, low}, r, 0);
  }
  return s;
}

void land_with_strut_contact(lander::LanderFidelity fidelity, double duration,
                             int multi_rate = 1, double step_factor = 1.0) {
  lander::LanderModel model = strut_test_lander(fidelity);
  model.description.multi_rate_steps = multi_rate;
  ASSERT_EQ(model.capsules.size(), 16u);
  Scene soil = patches_with_spheres_under_a_strut(model);
  soil.time.step *= step_factor;
  BackendOptions serial;
  serial.threads = 1;
  coupling::LanderLanding landing(soil, model, 1, BackendKind::cpu, serial);
  const coupling::CoupledSimulation& sim = landing.simulation();
  const Vec3 p0 = sim.linear_momentum();
  double momentum = 0.0;
  std::array<double, 4> peak_strut{};
  const auto long_steps = static_cast<std::int64_t>(duration / soil.time.step) / multi_rate;
  for (std::int64_t n = 0; n < long_steps; ++n) {
    landing.advance(multi_rate);
    momentum = std::max(momentum, norm(sim.linear_momentum() - p0 - sim.external_impulse()));
    for (std::size_t k = 0; k < 4; ++k) {
      peak_strut[k] = std::max(peak_strut[k], norm(landing.last().strut_force[k]));
    }
  }
  const coupling::LandingSummary& s = landing.summary();
  std::printf("%s, k = %d: %zu capsule chains; strut contacts up to %zu; peak strut force per "
              "leg %.1f %.1f %.1f %.1f N; peak leg (footpad) force %.0f N; max closure %.2e; "
              "momentum residual %.2e N s\n",
              lander::to_string(fidelity), multi_rate, sim.capsule_count(), s.max_strut_contacts,
              peak_strut[0], peak_strut[1], peak_strut[2], peak_strut[3], s.peak_leg_force[0],
              s.max_closure_error, momentum);
  EXPECT_GT(s.max_strut_contacts, 0u);
  EXPECT_GT(peak_strut[0], 0.0);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_EQ(peak_strut[k], 0.0) << "leg " << k;
  // As coupling_lander_landing_test: the DEM's O(dt^2) ledger error of the impacts (3e-4 at this
  // step) sets the scale, 1e-3 bounds it; the momentum to the round-off of ~1500 momenta.
  EXPECT_LT(s.max_closure_error, 1e-3);
  EXPECT_LT(momentum, 1e-12 * (norm(sim.external_impulse()) + norm(p0)));
}

TEST(StrutContact, BufferedLanderStrutTouchesSpheresWithTheLedgerClosed) {
  land_with_strut_contact(lander::LanderFidelity::rigid_with_buffers, 0.04);
}

TEST(StrutContact, FlexibleLanderStrutFollowsItsBeamsWithTheLedgerClosed) {
  land_with_strut_contact(lander::LanderFidelity::flexible, 0.04);
}

TEST(StrutContact, FlexibleLanderStrutKeepsItsLedgerAtFourAndEightDemStepsPerLongStep) {
  // Multi-rate at the flexible level (docs/theory/coupling.md section 7): the chains on the
  // beam nodes move as the dishes' meshes, the rigid part on its Hermite path and the elastic
  // part linear in the long step. The ledger bound inside land_with_strut_contact, 1e-3, is the
  // single-rate one (as LanderMultiRateLanding's FlexibleLandingLedgerClosesAtFourAndEight...):
  // the long step adds no energy error of its own beyond the DEM's impact error. The DEM step
  // is halved (5.8e-5 s) so that k = 8 (h = 4.6e-4 s) stays inside the engaged honeycomb's
  // stable step (8.5e-4 s; at the full step k = 8 blows up in the multibody system).
  for (const int k : {4, 8}) {
    land_with_strut_contact(lander::LanderFidelity::flexible, 0.04, k, 0.5);
  }
}

TEST(StrutContact, StrutContactsOffBuildsNoCapsules) {
  lander::LanderDescription d;
  d.strut_contacts = false;
  EXPECT_TRUE(lander::build_lander_model(d).capsules.empty());
  d.strut_contacts = true;
  const lander::LanderModel m = lander::build_lander_model(d);
  ASSERT_EQ(m.capsules.size(), 16u);
  // The tubes' outer radii (physics.md section 6): 50, 40 and 25 mm.
  EXPECT_DOUBLE_EQ(m.capsules[0].radii[0], 0.05);
  EXPECT_DOUBLE_EQ(m.capsules[1].radii[0], 0.04);
  EXPECT_DOUBLE_EQ(m.capsules[2].radii[0], 0.025);
}

}  // namespace
}  // namespace touchdown::verification

/// Capsule (beam) walls in the CPU reference DEM (Scene::capsules, Backend::set_capsule_motion and
/// capsule_contacts; reference_cpu/dem/capsule_wall_set.cpp, docs/verification/coupling.md
/// "Capsule walls in the DEM backend"): an impact on a strut matches the Hertz closed form with the
/// sphere-on-cylinder radius R*, a sphere sliding along a two-element strut across its joint feels
/// one contact and moves exactly as on a one-element strut, the read-back forces and couples
/// balance the particles' (linear and angular momentum), a moving and spinning strut's work closes
/// the energy ledger at second order in dt, the results do not depend on the thread count, and bad
/// chains are rejected by key.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "contact_test_support.hpp"
#include "dem_test_support.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/contact/sphere_capsule.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/reference_cpu/cpu_dem_memory.hpp"

namespace touchdown::verification {
namespace {

/// A straight strut from `a` to `b` of `elements` equal elements of tube radius `rho`.
CapsuleChain straight_strut(Vec3 a, Vec3 b, int elements, double rho, int material) {
  CapsuleChain c;
  c.name = "strut";
  c.material = material;
  for (int k = 0; k <= elements; ++k) {
    c.nodes.push_back(a + (static_cast<double>(k) / elements) * (b - a));
  }
  for (int k = 0; k < elements; ++k) {
    c.segments.push_back({k, k + 1});
    c.radii.push_back(rho);
  }
  return c;
}

double relative_difference(Vec3 a, Vec3 b) {
  const double scale = std::max(norm(a), norm(b));
  return scale == 0.0 ? 0.0 : norm(a - b) / scale;
}

struct CapsuleImpact {
  double peak_force = 0.0;
  double contact_time = 0.0;
  double rebound_speed = 0.0;
  std::size_t most_contacts = 0;
};

/// A soil sphere (radius r) falling at `speed` onto a fixed horizontal strut (tube radius rho,
/// along x through the origin) at x = `x_impact`, touching at t = 0; no gravity.
CapsuleImpact capsule_impact(double restitution, double x_impact, int elements, double steps_per_contact) {
  Material soil = paper_soil(), steel = paper_steel();
  const double r = 0.045, rho = 0.05, speed = 2.0;
  Scene scene;
  scene.materials = {soil, steel};
  MaterialPairOverride o = paper_lander_soil_override();
  o.restitution = restitution;
  scene.pair_overrides.push_back(o);
  scene.particles.add({x_impact, 0.0, r + rho}, r, 0, {0.0, 0.0, -speed});
  scene.capsules.push_back(straight_strut({-1, 0, 0}, {1, 0, 0}, elements, rho, 1));
  const PairProperties pair = make_pair_properties(soil, steel, &o);
  const HertzImpact exact{pair.effective_youngs_modulus, sphere_cylinder_effective_radius(r, rho),
                          sphere_mass(r, soil.density), speed};
  const double dt = exact.contact_time() / steps_per_contact;
  scene.time.step = dt;
  auto b = make_cpu_dem_backend(scene, {});
  CapsuleImpact out;
  double previous_gap = 0.0;
  // The damped rebound (e = 0.1) leaves the overlap slowly after the force has vanished: 3 contact
  // times cover it.
  const int steps = static_cast<int>(3.0 * steps_per_contact);
  for (int n = 1; n <= steps; ++n) {
    b->advance(1);
    const ParticleSnapshot s = b->read_particles();
    const auto contacts = b->capsule_contacts();
    out.most_contacts = std::max(out.most_contacts, contacts.size());
    if (!contacts.empty()) out.peak_force = std::max(out.peak_force, -contacts[0].force.z);
    const double gap = s.particles.position[0].z - (r + rho);
    if (out.contact_time == 0.0 && previous_gap < 0.0 && gap >= 0.0) {
      out.contact_time = (n - 1) * dt + dt * (-previous_gap) / (gap - previous_gap);
      out.rebound_speed = s.particles.velocity[0].z;
    }
    previous_gap = gap;
  }
  out.peak_force /= exact.max_force();
  out.contact_time /= exact.contact_time();
  out.rebound_speed /= speed;
  return out;
}

TEST(CapsuleWall, ElasticImpactOnAStrutMatchesHertzWithTheSphereOnCylinderRadius) {
  const CapsuleImpact at200 = capsule_impact(1.0, 0.3, 2, 200.0);
  const CapsuleImpact at400 = capsule_impact(1.0, 0.3, 2, 400.0);
  std::printf("elastic impact on a strut, relative errors: peak force %+.3e / %+.3e, contact time "
              "%+.3e / %+.3e (200 / 400 steps per contact)\n",
              at200.peak_force - 1.0, at400.peak_force - 1.0, at200.contact_time - 1.0,
              at400.contact_time - 1.0);
  EXPECT_EQ(at200.most_contacts, 1u);
  // The sampled peak is low by at most (pi/N)^2/2 = 1.2e-4 at N = 200 (the force is ~sin-shaped
  // over the contact), the integrator's own error is O(dt^2) ~1e-5 (the single-contact
  // integrator case of sphere_capsule_test); 3e-4 covers both with margin.
  EXPECT_NEAR(at200.peak_force, 1.0, 3e-4);
  // The contact time from the linearly interpolated zero crossings: O(dt^2), measured ~1e-5.
  EXPECT_NEAR(at200.contact_time, 1.0, 3e-4);
  // Both errors fall with dt (second order: at least a factor 2.5 when halving dt, or already
  // at round-off).
  EXPECT_TRUE(std::fabs(at400.peak_force - 1.0) < std::fabs(at200.peak_force - 1.0) / 2.5 ||
              std::fabs(at400.peak_force - 1.0) < 1e-6);
  // Elastic: the sphere leaves at the speed it came.
  EXPECT_NEAR(at200.rebound_speed, 1.0, 1e-6);
}

TEST(CapsuleWall, ImpactOnTheSharedNodeIsTheImpactBesideIt) {
  // Over the joint of two collinear elements both end contacts are genuine and are one point:
  // one contact, the very same force history as a side impact (same distance to the axis).
  const CapsuleImpact node = capsule_impact(0.1, 0.0, 2, 200.0);
  const CapsuleImpact side = capsule_impact(0.1, 0.3, 2, 200.0);
  const CapsuleImpact one = capsule_impact(0.1, 0.0, 1, 200.0);
  // The plane impact at the same steps per contact time: the damped Hertz law is scale-free (the
  // realised e depends on beta and on dt / t_c only), so the strut must give the plane's e.
  Material soil = paper_soil(), steel = paper_steel();
  const double r = 0.045, speed = 2.0;
  const MaterialPairOverride o = paper_lander_soil_override();
  const PairProperties pair = make_pair_properties(soil, steel, &o);
  const HertzImpact on_plane{pair.effective_youngs_modulus, r, sphere_mass(r, soil.density), speed};
  Scene plane = plane_impact_scene(soil, steel, r, speed, on_plane.contact_time() / 200.0);
  plane.pair_overrides.push_back(o);
  auto p = make_cpu_dem_backend(plane, {});
  p->advance(600);
  const double plane_e = p->read_particles().particles.velocity[0].z / speed;
  std::printf("impact at the joint: peak %.15f vs beside %.15f vs one element %.15f; e = %.9f "
              "(plane %.9f)\n",
              node.peak_force, side.peak_force, one.peak_force, node.rebound_speed, plane_e);
  EXPECT_EQ(node.most_contacts, 1u);
  // Same overlap to the round-off of the axis parameter (1e-16 of coordinates of order 1).
  EXPECT_NEAR(node.peak_force, side.peak_force, 1e-12);
  EXPECT_NEAR(node.peak_force, one.peak_force, 1e-12);
  // The restitution of the lander-soil pair is realised on the strut as on the plane: the same
  // dimensionless problem, equal up to the round-off of the scaling (measured below 1e-12).
  EXPECT_NEAR(node.rebound_speed, plane_e, 1e-9);
  // And both are the target 0.1 within the DEM's restitution test's 1e-3 at 200 steps per contact.
  EXPECT_NEAR(node.rebound_speed, 0.1, 1e-3);
}

/// A sphere resting (static overlap) on top of a horizontal strut along x, sliding and spinning
/// along it under lunar gravity; the strut is of `elements` elements over [-1, 1].
Scene slide_on_strut(int elements, double rolling_friction) {
  Material soil = paper_soil(), steel = paper_steel();
  soil.rolling_friction = steel.rolling_friction = rolling_friction;
  const double r = 0.045, rho = 0.05;
  Scene scene;
  scene.materials = {soil, steel};
  scene.pair_overrides.push_back(paper_lander_soil_override());
  scene.gravity = {0.0, 0.0, -1.63};
  const PairProperties pair = make_pair_properties(soil, steel, &scene.pair_overrides[0]);
  const double mass = sphere_mass(r, soil.density);
  const double r_star = sphere_cylinder_effective_radius(r, rho);
  const double static_overlap =
      std::pow(mass * 1.63 / ((4.0 / 3.0) * pair.effective_youngs_modulus * std::sqrt(r_star)),
               2.0 / 3.0);
  // On the crest (y = 0 exactly: the normal stays -z, no force across), moving towards the joint
  // at x = 0 with a backspin so that it slides first, then rolls.
  scene.particles.add({-0.25, 0.0, r + rho - static_overlap}, r, 0, {0.8, 0.0, 0.0},
                      {0.0, -30.0, 0.0});
  scene.capsules.push_back(straight_strut({-1, 0, 0}, {1, 0, 0}, elements, rho, 1));
  const HertzImpact scale{pair.effective_youngs_modulus, r_star, mass, 0.1};
  scene.time.step = scale.contact_time() / 50.0;
  return scene;
}

TEST(CapsuleWall, SlideAcrossTheJointOfTwoElementsIsOneContactAndThatOfOneElement) {
  const Scene two = slide_on_strut(2, 0.0);
  const Scene one = slide_on_strut(1, 0.0);
  auto a = make_cpu_dem_backend(one, {});
  auto b = make_cpu_dem_backend(two, {});
  const int steps = static_cast<int>(0.6 / two.time.step);
  double worst = 0.0, largest_change = 0.0, change_at_joint = 0.0;
  Vec3 previous_force;
  double previous_x = -1.0;
  bool crossed = false;
  for (int n = 0; n < steps; ++n) {
    a->advance(1);
    b->advance(1);
    const auto contacts = b->capsule_contacts();
    ASSERT_EQ(contacts.size(), 1u) << "step " << n;
    const ParticleSnapshot sa = a->read_particles(), sb = b->read_particles();
    worst = std::max({worst, relative_difference(sa.force[0], sb.force[0]),
                      relative_difference(sa.particles.velocity[0], sb.particles.velocity[0]),
                      relative_difference(sa.particles.angular_velocity[0],
                                          sb.particles.angular_velocity[0])});
    const double x = sb.particles.position[0].x;
    const double change = norm(contacts[0].force - previous_force);
    if (n > 0) {
      if (previous_x < 0.0 && x >= 0.0) {
        change_at_joint = change;
        crossed = true;
      } else {
        largest_change = std::max(largest_change, change);  // every other step
      }
    }
    previous_force = contacts[0].force;
    previous_x = x;
  }
  const EnergyReport ea = a->energies(), eb = b->energies();
  std::printf("slide across the joint: largest relative difference to one element %.2e; force "
              "change at the joint %.3e N, largest in any other step %.3e N (force %.3e N); "
              "friction work %.9e vs %.9e J\n",
              worst, change_at_joint, largest_change, norm(previous_force), eb.friction_work,
              ea.friction_work);
  ASSERT_TRUE(crossed);
  EXPECT_GT(ea.friction_work, 0.0);  // it did slide
  // The same geometry and the history carried across the node: the one-element trajectory to
  // round-off accumulated over 10^4 steps (the axis parameter differs in the last bit).
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(eb.friction_work, ea.friction_work, 1e-9 * ea.friction_work);
  // No jump at the joint: the force changes there no more than in the other steps (here it
  // slides all the way at constant overlap: the changes are round-off, 1e-13 of the force).
  EXPECT_LE(change_at_joint, std::max(largest_change, 1e-12 * norm(previous_force)));
}

TEST(CapsuleWall, ReadBackForcesAndCouplesBalanceTheParticleLinearAndAngularMomentum) {
  // The slide with rolling resistance (a couple on the capsule) and the strut moving and
  // spinning: per step, the capsule's force is minus the particle's, and the pair's moments
  // about the origin cancel (the force acts on both at the one mid-overlap point).
  Scene scene = slide_on_strut(3, 0.05);
  auto b = make_cpu_dem_backend(scene, {});
  const CapsuleChain& chain = scene.capsules[0];
  const Vec3 lift{0.0, 0.0, 0.02}, spin{4.0, 0.0, 0.0};
  double worst_force = 0.0, worst_moment = 0.0, couple = 0.0;
  int touching = 0;
  const int steps = static_cast<int>(0.3 / scene.time.step);
  for (int n = 1; n <= steps; ++n) {
    std::vector<Vec3> x(chain.nodes.size()), v(chain.nodes.size(), lift), w(chain.nodes.size(), spin);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = chain.nodes[k] + (n * scene.time.step) * lift;
    b->set_capsule_motion(0, x, v, w);
    b->advance(1);
    const ParticleSnapshot s = b->read_particles();
    Vec3 force, moment;
    const auto contacts = b->capsule_contacts();
    touching += !contacts.empty();
    for (const CapsuleContactForce& c : contacts) {
      force += c.force;
      moment += cross(c.point, c.force) + c.torque;
      couple = std::max(couple, norm(c.torque));
    }
    // The particle's force less its weight is what the capsule exerts on it.
    const Vec3 weight = sphere_mass(s.particles.radius[0], scene.materials[0].density) * scene.gravity;
    const Vec3 on_particle = s.force[0] - weight;
    const Vec3 particle_moment = cross(s.particles.position[0], on_particle) + s.torque[0];
    const double scale = std::max(norm(on_particle), 1e-300);
    worst_force = std::max(worst_force, norm(force + on_particle) / scale);
    worst_moment = std::max(
        worst_moment,
        norm(moment + particle_moment) /
            std::max(norm(cross(s.particles.position[0], on_particle)), 1e-300));
  }
  std::printf("momentum balance over %d steps in contact of %d: force %.2e, moment %.2e "
              "(relative); largest rolling couple %.3e N m\n",
              touching, steps, worst_force, worst_moment, couple);
  EXPECT_GT(touching, steps / 2);
  EXPECT_GT(couple, 0.0);  // the couple was exercised
  // Force: one contact; the particle's force is its negative plus the weight, which is
  // subtracted again: round-off of the weight's addition (1e-16 relative, times a few).
  EXPECT_LT(worst_force, 1e-14);
  // Moment: c x F + (a n x F_t + M_r) = p x F + M_r with p = c + a n: round-off of the two
  // groupings (1e-16 relative to the moment of the force about the origin, times a few).
  EXPECT_LT(worst_moment, 1e-13);
}

/// A sphere on a strut that rises and spins about its own axis: the strut lifts the sphere, drags
/// it sideways by friction and rolling resistance until it rolls off; energy ledger closure
/// max |E + D - W - E0| / max(W) over the run.
double pushed_closure(double time_step, double& work) {
  Scene scene = slide_on_strut(2, 0.05);
  scene.particles.velocity[0] = {0.1, 0.0, 0.0};
  scene.particles.angular_velocity[0] = {};
  scene.particles.position[0].y = 0.002;  // off the crest: it will roll off
  scene.time.step = time_step;
  auto b = make_cpu_dem_backend(scene, {});
  const CapsuleChain& chain = scene.capsules[0];
  const Vec3 lift{0.0, 0.0, 0.3}, spin{6.0, 0.0, 0.0};
  const double initial = b->energies().mechanical();
  const double duration = 0.25;
  const int steps = static_cast<int>(std::lround(duration / time_step));
  double worst = 0.0;
  work = 0.0;
  for (int n = 1; n <= steps; ++n) {
    std::vector<Vec3> x(chain.nodes.size()), v(chain.nodes.size(), lift), w(chain.nodes.size(), spin);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = chain.nodes[k] + (n * time_step) * lift;
    b->set_capsule_motion(0, x, v, w);
    b->advance(1);
    const EnergyReport e = b->energies();
    worst = std::max(worst,
                     std::fabs(e.mechanical() + e.dissipated() - e.work_by_moving_walls - initial));
    work = std::max(work, std::fabs(e.work_by_moving_walls));
  }
  return worst / work;
}

TEST(CapsuleWall, EnergyLedgerOfASpherePushedByAMovingSpinningStrutClosesAtSecondOrder) {
  const double base = slide_on_strut(2, 0.05).time.step;  // 50 steps per 0.1 m/s contact
  std::vector<double> closures;
  double work = 0.0;
  for (double dt : {2.0 * base, base, 0.5 * base}) {
    closures.push_back(pushed_closure(dt, work));
    std::printf("dt %.3e: closure %.3e of the strut's work (%.4e J)\n", dt, closures.back(), work);
  }
  const double order_1 = std::log2(closures[0] / closures[1]);
  const double order_2 = std::log2(closures[1] / closures[2]);
  std::printf("measured closure order: %.2f, %.2f\n", order_1, order_2);
  EXPECT_GT(work, 0.0);
  // The ledger's error is O(dt^2) (trapezoidal powers of velocity Verlet, docs/theory/dem.md);
  // the measured order must be 2 within 0.3 (the first halving still carries higher-order terms).
  EXPECT_NEAR(order_2, 2.0, 0.3);
  EXPECT_GT(order_1, 1.7);
  // Small in absolute terms at the finest step (measured 9.7e-5 of the strut's work at about 100
  // steps per contact; 3e-4 leaves room for a platform's different round-off, not for an error
  // of booking, which would not fall with dt).
  EXPECT_LT(closures[2], 3e-4);
}

/// A bed of about 400 paper-soil spheres (radius 20-25 mm) falling in a box onto a three-element
/// strut (bent at its joints) lying above the floor, so that the bed has more than one block of
/// 256 particles (the threaded paths run).
Scene bed_on_strut(double time_step) {
  Scene scene;
  scene.materials = {paper_soil(), paper_steel()};
  scene.pair_overrides.push_back(paper_lander_soil_override());
  SplitMix random(77);
  const double spacing = 0.05, side = 0.36;
  for (int k = 0; k < 8; ++k) {
    for (int j = 0; j < 7; ++j) {
      for (int i = 0; i < 7; ++i) {
        const double r = 0.02 + 0.005 * random.uniform();
        scene.particles.add({-0.15 + spacing * i + 0.002 * (random.uniform() - 0.5),
                             -0.15 + spacing * j + 0.002 * (random.uniform() - 0.5),
                             0.16 + spacing * k},
                            r, 0, {0.1 * (random.uniform() - 0.5), 0.1 * (random.uniform() - 0.5), -0.5});
      }
    }
  }
  const auto add_plane = [&](const char* name, Vec3 point, Vec3 normal) {
    Plane p;
    p.name = name;
    p.point = point;
    p.normal = normal;
    p.material = 1;
    scene.planes.push_back(p);
  };
  add_plane("floor", {0, 0, 0}, {0, 0, 1});
  add_plane("x-", {-0.5 * side, 0, 0}, {1, 0, 0});
  add_plane("x+", {0.5 * side, 0, 0}, {-1, 0, 0});
  add_plane("y-", {0, -0.5 * side, 0}, {0, 1, 0});
  add_plane("y+", {0, 0.5 * side, 0}, {0, -1, 0});
  CapsuleChain strut;
  strut.name = "strut";
  strut.material = 1;
  strut.nodes = {{-0.2, -0.05, 0.08}, {-0.05, 0.0, 0.1}, {0.05, 0.02, 0.1}, {0.2, 0.06, 0.07}};
  strut.segments = {{0, 1}, {1, 2}, {2, 3}};
  strut.radii = {0.03, 0.03, 0.03};
  scene.capsules.push_back(strut);
  scene.gravity = {0.0, 0.0, -9.81};
  scene.time.step = time_step;
  return scene;
}

TEST(CapsuleWall, BedOnAStrutBalancesTheReadBackForcesAndDoesNotDependOnTheThreadCount) {
  const Scene scene = bed_on_strut(2e-5);
  ASSERT_GT(scene.particles.size(), 256u);
  BackendOptions one, two;
  one.threads = 1;
  two.threads = 2;
  auto a = make_cpu_dem_backend(scene, one);
  auto b = make_cpu_dem_backend(scene, two);
  std::size_t most = 0;
  double worst = 0.0;
  for (int n = 0; n < 40; ++n) {
    a->advance(50);
    b->advance(50);
    const ParticleSnapshot s = b->read_particles();
    const auto contacts = b->capsule_contacts();
    most = std::max(most, contacts.size());
    // Sum over particles of (force - weight) = pair forces (cancel) + plane + capsule forces.
    Vec3 particles, magnitude;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const double m = sphere_mass(s.particles.radius[i], scene.materials[0].density);
      particles += s.force[i] - m * scene.gravity;
      magnitude += Vec3{std::fabs(s.force[i].x), std::fabs(s.force[i].y), std::fabs(s.force[i].z)};
    }
    Vec3 walls;
    for (const Vec3& f : b->plane_forces()) walls += f;
    for (const CapsuleContactForce& c : contacts) walls += c.force;
    // Newton's third law to the round-off of summing ~10^3 forces in another order.
    worst = std::max(worst, norm(particles + walls) / std::max(norm(magnitude), 1e-300));
  }
  const ParticleSnapshot sa = a->read_particles(), sb = b->read_particles();
  std::printf("bed on a strut: most capsule contacts at once %zu, largest imbalance %.2e\n", most,
              worst);
  EXPECT_GT(most, 5u);  // the strut carries part of the bed (measured 8 at once)
  EXPECT_LT(worst, 1e-13);
  for (std::size_t i = 0; i < sa.particles.size(); ++i) {
    ASSERT_EQ(sa.particles.position[i].x, sb.particles.position[i].x) << i;
    ASSERT_EQ(sa.particles.position[i].z, sb.particles.position[i].z) << i;
    ASSERT_EQ(sa.particles.velocity[i].y, sb.particles.velocity[i].y) << i;
    ASSERT_EQ(sa.particles.angular_velocity[i].x, sb.particles.angular_velocity[i].x) << i;
  }
  const auto ca = a->capsule_contacts(), cb = b->capsule_contacts();
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t k = 0; k < ca.size(); ++k) {
    EXPECT_EQ(ca[k].particle, cb[k].particle);
    EXPECT_EQ(ca[k].force.z, cb[k].force.z);
  }
  const EnergyReport ea = a->energies(), eb = b->energies();
  EXPECT_EQ(ea.work_by_moving_walls, eb.work_by_moving_walls);
  EXPECT_EQ(ea.normal_damping_work, eb.normal_damping_work);
  // The memory report lists the capsule walls: at least their histories and records now.
  std::size_t capsule_bytes = 0;
  for (const MemoryUsage::Entry& e : cpu_dem_memory_usage(*b).arrays) {
    if (e.name.rfind("capsule walls", 0) == 0) capsule_bytes = e.bytes;
  }
  EXPECT_GE(capsule_bytes, cb.size() * sizeof(CapsuleContactForce) +
                               scene.particles.size() * sizeof(std::int32_t));
}

std::string scene_error(const Scene& s) {
  try {
    make_cpu_dem_backend(s, {});
  } catch (const InvalidSceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CapsuleWall, BadChainsAndMotionsAreRejectedByKey) {
  const Scene scene = slide_on_strut(3, 0.0);
  const auto expect_error = [](const Scene& bad, const std::string& key) {
    const std::string message = scene_error(bad);
    EXPECT_NE(message.find(key), std::string::npos) << "expected \"" << key << "\" in: " << message;
  };
  Scene bad = scene;
  bad.capsules[0].segments[2] = {2, 9};
  expect_error(bad, "capsules[0].segments[2] names node 9, but the chain has 4 nodes");
  bad = scene;
  bad.capsules[0].segments[1] = {1, 1};
  expect_error(bad, "capsules[0].segments[1] = (1, 1) has zero length");
  bad = scene;
  bad.capsules[0].nodes[2] = bad.capsules[0].nodes[1];
  expect_error(bad, "capsules[0].segments[1] = (1, 2) has zero length");
  bad = scene;
  bad.capsules[0].radii[1] = 0.0;
  expect_error(bad, "capsules[0].radii[1] = 0 must be > 0 and finite");
  bad = scene;
  bad.capsules[0].radii[2] = std::nan("");
  expect_error(bad, "capsules[0].radii[2] = nan must be > 0 and finite");
  bad = scene;
  bad.capsules[0].radii.pop_back();
  expect_error(bad, "capsules[0].radii has 2 entries but capsules[0].segments has 3");
  bad = scene;
  bad.capsules[0].segments.clear();
  bad.capsules[0].radii.clear();
  expect_error(bad, "capsules[0].segments is empty");
  bad = scene;
  bad.capsules[0].material = 5;
  expect_error(bad, "capsules[0].material = 5 names no material");
  bad = scene;
  bad.capsules[0].node_velocities.assign(3, Vec3{});
  expect_error(bad, "capsules[0].node_velocities has 3 entries but the chain has 4 nodes");
  bad = scene;
  bad.capsules[0].node_angular_velocities.assign(5, Vec3{});
  expect_error(bad, "capsules[0].node_angular_velocities has 5 entries but the chain has 4 nodes");
  bad = scene;
  bad.capsules[0].node_velocities.assign(4, Vec3{});
  bad.capsules[0].node_velocities[3].y = INFINITY;
  expect_error(bad, "capsules[0].node_velocities[3] is not finite");
  bad = scene;
  bad.capsules[0].nodes[0].x = std::nan("");
  expect_error(bad, "capsules[0].nodes[0] is not finite");
  bad = scene;
  bad.particles.position[0].z = 0.06;  // 35 mm into the strut at the start
  expect_error(bad, "at the start: particle 0 overlaps capsules[0] (\"strut\").segments[1]");

  auto b = make_cpu_dem_backend(scene, {});
  const std::vector<Vec3> four(4), three(3);
  EXPECT_THROW(b->set_capsule_motion(1, four, four, four), InvalidSceneError);
  EXPECT_THROW(b->set_capsule_motion(0, four, three, four), InvalidSceneError);
  EXPECT_THROW(b->set_capsule_motion(0, four, four, three), InvalidSceneError);
  std::vector<Vec3> coinciding = scene.capsules[0].nodes;
  coinciding[3] = coinciding[2];
  try {
    b->set_capsule_motion(0, coinciding, four, four);
    ADD_FAILURE() << "a zero-length element was accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("capsules[0] (\"strut\").segments[2] has zero length"),
              std::string::npos)
        << e.what();
  }
  std::vector<Vec3> not_finite = four;
  not_finite[1].z = std::nan("");
  EXPECT_THROW(b->set_capsule_motion(0, scene.capsules[0].nodes, not_finite, four),
               InvalidSceneError);
}

TEST(CapsuleWall, ABlowUpNamesTheParticleAndTheElement) {
  // The strut is driven through the sphere far faster than the contact can push it away.
  Scene scene = slide_on_strut(3, 0.0);
  scene.gravity = {};
  auto b = make_cpu_dem_backend(scene, {});
  const CapsuleChain& chain = scene.capsules[0];
  const Vec3 drive{0.0, 0.0, 400.0};
  try {
    for (int n = 1; n <= 200; ++n) {
      std::vector<Vec3> x(chain.nodes.size()), v(chain.nodes.size(), drive), w(chain.nodes.size());
      for (std::size_t k = 0; k < x.size(); ++k) x[k] = chain.nodes[k] + (n * scene.time.step) * drive;
      b->set_capsule_motion(0, x, v, w);
      b->advance(1);
    }
    ADD_FAILURE() << "no blow-up";
  } catch (const SimulationBlowUpError& e) {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("particle 0 overlaps capsules[0] (\"strut\").segments[1]"),
              std::string::npos)
        << what;
    EXPECT_EQ(e.diagnosis().particle, 0);
  }
}

}  // namespace
}  // namespace touchdown::verification

/// The elastic-plastic rolling law (docs/theory/dem.md, "Rolling resistance") on the CUDA backend
/// against the CPU reference (docs/verification/cuda.md, "Elastic-plastic rolling"), Ginkgo
/// style: seeded beds with the law at the calibrated soil's mu_r = 0.5, sphere-sphere and
/// sphere-plane contacts, advanced through many neighbour rebuilds until the rolling springs sit
/// at their cap; state, forces, the ledger (its stored rolling energy included) and plane forces
/// must agree within named tolerances. The stored torques are per contact and carried across
/// rebuilds by the partner's identity: a backend that dropped them at a rebuild (or kept them in
/// the wrong slot) would part from the reference at the first rebuild with loaded springs, which
/// the bitwise comparison after every chunk catches.
///
/// Built once per backend like backend_equivalence_test.cpp: against the host emulation of the
/// CUDA kernels (label cpu, CI) and against the device (label gpu, skipped without a GPU).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "backend_compare.hpp"
#include "backend_targets.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/cuda_backend.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::backend_tests {
namespace {

/// The calibrated soil's rolling friction (docs/verification/soil_calibration.md).
constexpr double kRollingFriction = 0.5;

struct Tolerance {
  /// Double precision: the reference's IEEE operations in its order (no FMA on either side), so
  /// the emulation is bitwise equal; on the device the 1e-12 (the law adds only
  /// correctly rounded operations: +, *, /, sqrt).
  double state = 1e-12;
  /// Energies are sums over contacts and particles in another order than the reference's
  /// (blocks of the sorted order): a few hundred ulps of the largest term.
  double energy = 1e-11;
  double plane_force = 1e-11;
  /// The rolling ledger (stored energy and rolling friction work) relative to its own size:
  /// the same per-contact terms summed in another order, and the friction work a difference of
  /// the trapezoid sum and the stored energy (cancellation of at most a factor of a few).
  double rolling_ledger = 1e-10;
  bool bitwise = false;
  bool per_particle = true;
};

Tolerance tolerance_for(const Target& target, bool after_many_steps) {
  Tolerance t;
  if (target.precision == Precision::double_precision) {
    t.bitwise = !target.on_device;
    return t;
  }
  // Mixed precision: the float contact law (the rolling spring included: its stored torque is
  // kept in float like the tangential elongation). After one step the float law's few roundings
  // per contact: the bound of backend_equivalence_test (1e-6, measured there 1.7e-7 .. 3.1e-7
  // for forces and torques; measured here in the table of docs/verification/cuda.md).
  t.state = 1e-6;
  t.energy = 1e-6;
  t.plane_force = 1e-6;
  // The rolling ledger after one step: measured 1.3e-8 of its size (emulation).
  t.rolling_ledger = 1e-6;
  if (after_many_steps) {
    // Over hundreds of steps the float rounding is amplified where the law is not smooth (the
    // Coulomb cap, and here the rolling cap at which most springs sit): trajectories part, so
    // only what a user measures is compared. Measured in the emulation over the 800 steps
    // (docs/verification/cuda.md, "Elastic-plastic rolling"), growing about linearly with the
    // steps: energy terms up to 4.8e-7 of the energy scale, plane forces 5.0e-7, the rolling
    // ledger 1.5e-5 of its own size. The bounds leave a factor of about 10 (the device's mixed
    // kernels contract to FMA, so their rounding differs from the emulation's).
    t.per_particle = false;
    t.energy = 5e-6;
    t.plane_force = 5e-6;
    t.rolling_ledger = 1.5e-4;
  }
  return t;
}

struct Case {
  std::string name;
  BedOptions bed;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  {
    // A closed box under gravity settling onto its floor: six walls (sphere-plane contacts with
    // the law), two materials of which the stiffer keeps the constant-torque law (its own pairs
    // use it, its pairs with the soil the elastic-plastic one), a forced rebuild every 25 steps
    // (the history carried many times while the springs load and reach their cap).
    Case c{"walled_settling_bed", {}};
    c.bed.seed = 44;
    c.bed.cells[0] = c.bed.cells[1] = 7;
    c.bed.cells[2] = 6;
    c.bed.periodic[0] = c.bed.periodic[1] = c.bed.periodic[2] = false;
    c.bed.gravity = {0.0, 0.0, -9.81};
    c.bed.two_materials = true;
    c.bed.second_material_constant_torque = true;
    c.bed.rolling_friction = kRollingFriction;
    c.bed.rolling_model = RollingModel::elastic_plastic;
    c.bed.spin = 200.0;
    c.bed.forced_rebuild_interval = 25;
    out.push_back(c);
  }
  {
    // Periodic in x and y with floor and roof, tilted gravity, faster spheres, the clipped normal
    // force and a forced rebuild every 7 steps: positions wrap across the box at the rebuilds
    // (the re-sort moves every row), contacts open and close (the history zeroed and restarted).
    Case c{"periodic_chute", {}};
    c.bed.seed = 55;
    c.bed.periodic[2] = false;
    c.bed.cells[0] = 10;
    c.bed.cells[1] = 6;
    c.bed.cells[2] = 5;
    c.bed.gravity = {4.0, 1.0, -9.0};
    c.bed.speed = 0.2;
    c.bed.spin = 200.0;
    c.bed.clipped_normal_force = true;
    c.bed.rolling_friction = kRollingFriction;
    c.bed.rolling_model = RollingModel::elastic_plastic;
    c.bed.forced_rebuild_interval = 7;
    out.push_back(c);
  }
  return out;
}

using Param = TargetCase<Case>;

std::vector<Param> params() { return target_cases(cases()); }

std::string target_name(const testing::TestParamInfo<Target>& target) {
  return target.param.name;
}

class ElasticPlasticRolling : public testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam().target);
    if (!reason.empty()) GTEST_SKIP() << reason;
    scene_ = make_bed(GetParam().scene.bed);
    reference_ = make_cpu_dem_backend(scene_, BackendOptions{});
    tested_ = make_target(GetParam().target, scene_);
  }

  void advance_both(std::int64_t steps) {
    reference_->advance(steps);
    tested_->advance(steps);
  }

  void compare(const Tolerance& tol) {
    ASSERT_EQ(tested_->step_count(), reference_->step_count());
    const ParticleSnapshot r = reference_->read_particles();
    const ParticleSnapshot t = tested_->read_particles();
    if (tol.per_particle) {
      expect_particles_close_to_reference(t, r, scene_, tol.state, tol.bitwise);
      if (tol.bitwise) {
        EXPECT_EQ(max_ulps(t.particles.position, r.particles.position), 0u) << "positions";
      }
    }
    // A sum over wall contacts in another order: a few ulps, never bitwise.
    expect_close_to_reference("plane forces", tested_->plane_forces(), reference_->plane_forces(),
                              tol.plane_force, false);

    const EnergyReport er = reference_->energies();
    const EnergyReport et = tested_->energies();
    const double scale = std::fabs(er.translational_kinetic) + std::fabs(er.rotational_kinetic) +
                         std::fabs(er.gravitational_potential) + std::fabs(er.normal_elastic) +
                         std::fabs(er.tangential_elastic) + std::fabs(er.rolling_elastic) +
                         std::fabs(er.dissipated()) + std::fabs(er.work_by_moving_walls);
    double worst = 0.0;
    const auto energy = [&](const char* what, double a, double b) {
      worst = std::max(worst, std::fabs(a - b) / scale);
      EXPECT_LE(std::fabs(a - b), tol.energy * scale)
          << what << ": " << a << " vs reference " << b << " (scale " << scale << ")";
    };
    energy("translational kinetic", et.translational_kinetic, er.translational_kinetic);
    energy("rotational kinetic", et.rotational_kinetic, er.rotational_kinetic);
    energy("gravitational potential", et.gravitational_potential, er.gravitational_potential);
    energy("normal elastic", et.normal_elastic, er.normal_elastic);
    energy("tangential elastic", et.tangential_elastic, er.tangential_elastic);
    energy("rolling elastic", et.rolling_elastic, er.rolling_elastic);
    energy("normal damping work", et.normal_damping_work, er.normal_damping_work);
    energy("tangential damping work", et.tangential_damping_work, er.tangential_damping_work);
    energy("friction work", et.friction_work, er.friction_work);
    energy("rolling friction work", et.rolling_friction_work, er.rolling_friction_work);
    energy("work by moving walls", et.work_by_moving_walls, er.work_by_moving_walls);
    // The stored rolling energy on its own scale as well: it is small beside the kinetic and
    // gravitational terms, and a wrong rolling ledger must not hide under them.
    const double rolling_scale = std::fabs(er.rolling_elastic) + std::fabs(er.rolling_friction_work);
    const double rolling_difference = std::fabs(et.rolling_elastic - er.rolling_elastic) +
                                      std::fabs(et.rolling_friction_work - er.rolling_friction_work);
    // Before the first step both are exactly 0 (the history advanced by 0 stores nothing).
    const double rolling_error =
        rolling_scale > 0.0 ? rolling_difference / rolling_scale : rolling_difference;
    std::printf("  %-24s %.3e of the energy scale %.4e J; rolling ledger %.3e of %.4e J\n",
                "worst energy term", worst, scale, rolling_error, rolling_scale);
    EXPECT_LE(rolling_error, tol.rolling_ledger);
    const ContactStatistics sr = reference_->contact_statistics();
    const ContactStatistics st = tested_->contact_statistics();
    if (GetParam().target.precision == Precision::double_precision) {
      EXPECT_EQ(st.particle_contacts, sr.particle_contacts);
      EXPECT_EQ(st.wall_contacts, sr.wall_contacts);
      EXPECT_EQ(st.neighbour_rebuilds, sr.neighbour_rebuilds);
    }
    std::printf("  contacts %lld (reference %lld), wall contacts %lld (%lld), rebuilds %lld (%lld)\n",
                static_cast<long long>(st.particle_contacts),
                static_cast<long long>(sr.particle_contacts),
                static_cast<long long>(st.wall_contacts), static_cast<long long>(sr.wall_contacts),
                static_cast<long long>(st.neighbour_rebuilds),
                static_cast<long long>(sr.neighbour_rebuilds));
  }

  Scene scene_;
  std::unique_ptr<Backend> reference_;
  std::unique_ptr<Backend> tested_;
};

TEST_P(ElasticPlasticRolling, InitialAndOneStepMatchReference) {
  compare(tolerance_for(GetParam().target, false));
  advance_both(1);
  compare(tolerance_for(GetParam().target, false));
  EXPECT_GT(reference_->energies().rolling_elastic, 0.0) << "the rolling springs did not load";
}

TEST_P(ElasticPlasticRolling, SpringsLoadedOverManyRebuildsMatchReference) {
  // Uneven chunks (advance boundaries at different steps from the rebuilds; on the device whole
  // graphs, remainder graphs and single steps), compared after each.
  const std::int64_t chunks[] = {90, 160, 250, 300};
  std::int64_t done = 0;
  std::int64_t rebuilds_before = reference_->contact_statistics().neighbour_rebuilds;
  for (const std::int64_t steps : chunks) {
    advance_both(steps);
    done += steps;
    SCOPED_TRACE("after step " + std::to_string(done));
    compare(tolerance_for(GetParam().target, true));
    // The chunk had rebuilds while the springs were loaded: the carry was exercised.
    const std::int64_t rebuilds = reference_->contact_statistics().neighbour_rebuilds;
    EXPECT_GE(rebuilds - rebuilds_before, 3) << "too few rebuilds in this chunk";
    rebuilds_before = rebuilds;
    EXPECT_GT(reference_->energies().rolling_elastic, 0.0);
  }
  // The rolling torques dissipated (the cap's plastic work; the cap itself is checked against
  // its closed form in SpinningSphereOnTheFloorDeceleratesAtTheCap).
  const EnergyReport e = reference_->energies();
  std::printf("  reference: rolling elastic %.4e J, rolling friction work %.4e J\n",
              e.rolling_elastic, e.rolling_friction_work);
  EXPECT_GT(e.rolling_friction_work, 0.0);
}

TEST_P(ElasticPlasticRolling, RerunIsBitwiseIdentical) {
  tested_->advance(150);
  const ParticleSnapshot first = tested_->read_particles();
  const EnergyReport first_energy = tested_->energies();
  auto again = make_target(GetParam().target, scene_);
  again->advance(150);
  const ParticleSnapshot second = again->read_particles();
  EXPECT_EQ(max_ulps(first.particles.position, second.particles.position), 0u);
  EXPECT_EQ(max_ulps(first.particles.angular_velocity, second.particles.angular_velocity), 0u);
  EXPECT_EQ(max_ulps(first.torque, second.torque), 0u);
  EXPECT_EQ(first_energy.rolling_elastic, again->energies().rolling_elastic);
}

INSTANTIATE_TEST_SUITE_P(Targets, ElasticPlasticRolling, testing::ValuesIn(params()),
                         TargetCaseName());

/// One sphere resting on the floor at its static overlap under gravity, spinning about x, without
/// sliding friction: the rolling spring reaches its cap mu_r R f_n (R* = r against a plane) within
/// about a step (theta_cap = f_n / (2.25 S_n mu_r r) = 1.2e-4 rad against 50 rad/s x 2e-6 s =
/// 1e-4 rad a step) and holds it, so the spin falls linearly at alpha = mu_r r m g / I =
/// 2.5 mu_r g / r. The torque read back is the rolling torque alone (no friction): it must be the
/// cap of the normal force read back, f_n = F_z + m g.
class ElasticPlasticRollingCap : public testing::TestWithParam<Target> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam());
    if (!reason.empty()) GTEST_SKIP() << reason;
  }
};

TEST_P(ElasticPlasticRollingCap, SpinningSphereOnTheFloorDeceleratesAtTheCap) {
  const double radius = 1.0e-3;
  const double youngs_modulus = 5.0e7;
  const double poisson_ratio = 0.3;
  const double density = 2500.0;
  const double g = 9.81;
  const double w0 = 50.0;
  Scene scene;
  Material m;
  m.name = "soil";
  m.youngs_modulus = youngs_modulus;
  m.poisson_ratio = poisson_ratio;
  m.density = density;
  m.restitution = 0.5;
  m.friction = 0.0;
  m.rolling_friction = kRollingFriction;
  m.rolling_model = RollingModel::elastic_plastic;
  scene.materials.push_back(m);
  const double mass = density * (4.0 / 3.0) * M_PI * radius * radius * radius;
  // Static overlap: (4/3) E* sqrt(r) delta^(3/2) = m g, E* = E / (2 (1 - nu^2)) (same material).
  const double e_star = youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
  const double overlap = std::pow(3.0 * mass * g / (4.0 * e_star * std::sqrt(radius)), 2.0 / 3.0);
  scene.particles.add({0.0, 0.0, radius - overlap}, radius, 0, {}, {w0, 0.0, 0.0});
  Plane floor;
  floor.name = "floor";
  floor.normal = {0.0, 0.0, 1.0};
  scene.planes.push_back(floor);
  scene.gravity = {0.0, 0.0, -g};
  scene.time.step = 2.0e-6;
  auto reference = make_cpu_dem_backend(scene, BackendOptions{});
  auto tested = make_target(GetParam(), scene);
  const bool exact = GetParam().precision == Precision::double_precision;
  const double inertia = 0.4 * mass * radius * radius;
  const double alpha = kRollingFriction * radius * mass * g / inertia;
  for (int chunk = 1; chunk <= 4; ++chunk) {
    reference->advance(250);
    tested->advance(250);
    const ParticleSnapshot r = reference->read_particles();
    const ParticleSnapshot t = tested->read_particles();
    const double time = 250.0 * chunk * scene.time.step;
    const double spin = t.particles.angular_velocity[0].x;
    const double normal_force = t.force[0].z + mass * g;
    const double cap = kRollingFriction * radius * normal_force;
    std::printf("  t = %.1e s: spin %.6f rad/s (closed form %.6f), |T| / cap - 1 = %.2e\n", time,
                spin, w0 - alpha * time, norm(t.torque[0]) / cap - 1.0);
    // The closed form's only lag is the first step's loading below the cap: alpha dt of spin.
    // Float (mixed) rounds the spin and the per-step change, 6e-8 relative each step: 1e-4 rad/s
    // over 1000 steps at 50 rad/s is 20 times the worst accumulation of one u a step.
    EXPECT_NEAR(spin, w0 - alpha * time, alpha * scene.time.step + (exact ? 0.0 : 1e-4));
    // At the cap: the stored torque scaled onto mu_r r f_n (a few roundings; float: the law's
    // float roundings of f_n and the scale, a few u = 6e-8).
    EXPECT_NEAR(norm(t.torque[0]) / cap, 1.0, exact ? 1e-12 : 1e-6);
    if (exact) {
      expect_particles_close_to_reference(t, r, scene, GetParam().on_device ? 1e-12 : 0.0,
                                          !GetParam().on_device);
      const EnergyReport et = tested->energies();
      const EnergyReport er = reference->energies();
      // One contact: the same operations, the ledger bitwise in the emulation.
      EXPECT_NEAR(et.rolling_elastic, er.rolling_elastic, 1e-12 * er.rolling_elastic);
      EXPECT_NEAR(et.rolling_friction_work, er.rolling_friction_work,
                  1e-12 * er.rolling_friction_work);
    }
  }
  // Most of the spin energy went into the cap's plastic work.
  const EnergyReport e = tested->energies();
  EXPECT_GT(e.rolling_friction_work, 0.5 * (0.5 * inertia * w0 * w0 - e.rotational_kinetic));
}

/// The rolling history costs 3 reals per neighbour slot in each of the two order buffers, and
/// only where some pair uses the law: the device bytes of a bed with the law minus those of the
/// same bed under the constant-torque law (same rows, same capacity).
TEST_P(ElasticPlasticRollingCap, HistoryCostsSixRealsPerSlotOnlyUnderTheLaw) {
  if (!GetParam().on_device) {
    GTEST_SKIP() << "the host emulation does not count device bytes (bytes_allocated is 0)";
  }
  BedOptions o;
  o.seed = 77;
  o.cells[0] = o.cells[1] = o.cells[2] = 5;
  o.rolling_friction = kRollingFriction;
  o.rolling_model = RollingModel::constant_torque;
  auto constant = make_target(GetParam(), make_bed(o));
  o.rolling_model = RollingModel::elastic_plastic;
  auto elastic_plastic = make_target(GetParam(), make_bed(o));
  const auto capacity =
      static_cast<std::size_t>(cuda_backend_neighbour_capacity(*elastic_plastic));
  ASSERT_EQ(capacity, static_cast<std::size_t>(cuda_backend_neighbour_capacity(*constant)));
  const std::size_t real = GetParam().precision == Precision::mixed ? 4 : 8;
  const std::size_t n = 125;
  EXPECT_EQ(cuda_backend_device_bytes(*elastic_plastic) - cuda_backend_device_bytes(*constant),
            2 * 3 * real * capacity * n);
  std::printf("  capacity %zu slots: %zu B per slot, %zu B per sphere added\n", capacity,
              2 * 3 * real, 2 * 3 * real * capacity);
}

INSTANTIATE_TEST_SUITE_P(Targets, ElasticPlasticRollingCap,
                         testing::ValuesIn(targets_of_this_build()), target_name);

/// Mesh and capsule walls keep no rolling history on either backend: a mesh or capsule pair with
/// rolling friction under the law is refused with the reference's key and message; with the
/// pair's rolling friction overridden to 0 the scene runs.
class ElasticPlasticRollingWalls : public testing::TestWithParam<Target> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam());
    if (!reason.empty()) GTEST_SKIP() << reason;
  }
};

Scene soil_with_walls(bool mesh, bool capsule) {
  BedOptions o;
  o.seed = 66;
  o.cells[0] = o.cells[1] = o.cells[2] = 3;
  o.periodic[0] = o.periodic[1] = o.periodic[2] = false;
  o.rolling_friction = kRollingFriction;
  o.rolling_model = RollingModel::elastic_plastic;
  Scene scene = make_bed(o);
  const int wall = static_cast<int>(scene.materials.size()) - 1;
  const double top = 3.0 * 2.0 * o.radius;
  if (mesh) {
    TriangleMesh pad;
    pad.name = "pad";
    pad.material = wall;
    pad.vertices = {{0.0, 0.0, top + 0.01}, {0.01, 0.0, top + 0.01}, {0.0, 0.01, top + 0.01}};
    pad.triangles = {{0, 1, 2}};
    scene.meshes.push_back(pad);
  }
  if (capsule) {
    CapsuleChain strut;
    strut.name = "strut";
    strut.material = wall;
    strut.nodes = {{0.0, 0.0, top + 0.02}, {0.01, 0.0, top + 0.02}};
    strut.segments = {{0, 1}};
    strut.radii = {1.0e-3};
    scene.capsules.push_back(strut);
  }
  return scene;
}

void expect_refused(const Target& target, const Scene& scene, const std::string& key) {
  try {
    make_target(target, scene);
    ADD_FAILURE() << "accepted a " << key << " pair under the elastic-plastic law";
  } catch (const InvalidSceneError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(key), std::string::npos) << message;
    EXPECT_NE(message.find("elastic_plastic"), std::string::npos) << message;
  }
  // The reference refuses it with the same message.
  EXPECT_THROW(make_cpu_dem_backend(scene, BackendOptions{}), InvalidSceneError);
}

TEST_P(ElasticPlasticRollingWalls, MeshAndCapsulePairsAreRefusedLikeTheReference) {
  expect_refused(GetParam(), soil_with_walls(true, false), "meshes[0]");
  expect_refused(GetParam(), soil_with_walls(false, true), "capsules[0]");
  for (const bool mesh : {true, false}) {
    Scene scene = soil_with_walls(mesh, !mesh);
    const int wall = static_cast<int>(scene.materials.size()) - 1;
    MaterialPairOverride o;
    o.material_a = 0;
    o.material_b = wall;
    o.rolling_friction = 0.0;
    scene.pair_overrides.push_back(o);
    auto backend = make_target(GetParam(), scene);
    backend->advance(5);
    EXPECT_EQ(backend->step_count(), 5);
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, ElasticPlasticRollingWalls,
                         testing::ValuesIn(targets_of_this_build()), target_name);

}  // namespace
}  // namespace touchdown::backend_tests

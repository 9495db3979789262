/// The CUDA backend against the CPU reference (docs/verification/cuda.md), Ginkgo style: one
/// seeded random scene is cloned to the reference and to the backend under test, both advance,
/// and the state, forces, energies and plane forces must agree within a named tolerance.
///
/// This one source is built twice: against the host emulation of the CUDA kernels (label cpu,
/// runs in CI) and against the device (label gpu, skipped without a usable GPU).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "backend_compare.hpp"
#include "backend_targets.hpp"
#include "touchdown/cpu_dem_backend.hpp"

namespace touchdown::backend_tests {
namespace {

/// How close a target must stay to the reference, with the reason for each number.
struct Tolerance {
  /// Double precision runs the reference's IEEE operations in the reference's order (no FMA on
  /// either side), so the state is expected bitwise equal; 1e-12 per step is the issue's
  /// contract, which any reordering of a sum would still meet (a few ulps).
  double state = 1e-12;
  /// Energies are sums over all particles and steps in a different order than the reference's
  /// (blocks of the sorted order): a few hundred ulps of the largest term.
  double energy = 1e-11;
  /// Forces on the planes (sums over all wall contacts), normwise relative.
  double plane_force = 1e-11;
  /// Mean height of the bed, in radii.
  double height = 1e-12;
  /// Contacts in force, relative.
  double contacts = 0.0;
  bool bitwise = false;
  /// Compare particle by particle (else only aggregates: trajectories of a chaotic granular
  /// system diverge, so long mixed-precision runs are compared by what a user measures).
  bool per_particle = true;
};

Tolerance tolerance_for(const Target& target, int steps) {
  Tolerance t;
  if (target.precision == Precision::double_precision) {
    // The emulation is compiled with the reference's compiler and flags: bitwise equal.
    t.bitwise = !target.on_device;
    return t;
  }
  // Mixed precision evaluates the contact law in float and stores velocities, spins and
  // tangential history as float (u = 2^-24 = 6e-8). The overlap, a small difference of the
  // centre distance and r_i + r_j, is formed in double (mixed_sphere_sphere_contact,
  // step_body.hpp), so each contact force carries a few u whatever the overlap; the rest of the
  // law rounds at each float operation. Measured after one step (emulation,
  // docs/verification/cuda.md): forces and torques 1.7e-7 .. 3.1e-7 normwise, positions (as
  // displacements), velocities and spins 3e-8 .. 1.5e-7, energies 3e-8 .. 6e-8 of the scale,
  // plane forces 1.4e-8 .. 1.8e-8. 1e-6 (17 u) leaves a factor 3 on the worst and still catches
  // any wrong term, whose error would be O(1); the float overlap (r_i + r_j) - |d| would not pass
  // (measured 1.2e-5: kappa = (r_i + r_j) / delta ~ 200 times u).
  t.state = 1e-6;
  t.energy = 1e-6;
  t.plane_force = 1e-6;
  t.height = 1e-6;
  t.contacts = 0.0;
  if (steps > 1) {
    // Over hundreds of steps the rounding is amplified where the contact law is not smooth
    // (stick-slip switches of the Coulomb cap, the sign of the rolling torque at zero relative
    // spin), so single trajectories part; the aggregates agree to the measured bounds below.
    // Measured at 300 steps over 6 seeds of each bed (backend_mixed_precision_study, emulation):
    // walled bed (rolling friction, moving lid) plane forces up to 7.8e-4, energy terms 3.1e-5 of
    // the energy scale, mean height 9.4e-6 radii, contacts 2 in 889; periodic chute 2.3e-5,
    // 1.8e-7, 6e-10 radii; periodic bed 1.6e-7 of the scale. The bounds leave factors 2.5 to 10.
    t.per_particle = false;
    t.energy = 1e-4;
    t.plane_force = 2e-3;
    t.height = 1e-4;
    t.contacts = 0.01;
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
    // Fully periodic, no gravity, the benchmark's forced rebuild every 10 steps.
    Case c{"periodic_bed", {}};
    c.bed.seed = 11;
    c.bed.forced_rebuild_interval = 10;
    out.push_back(c);
  }
  {
    // Closed box, gravity, two materials, rolling friction, a moving lid (work of walls and
    // rebuilds forced by a moving plane).
    Case c{"walled_bed", {}};
    c.bed.seed = 22;
    c.bed.periodic[0] = c.bed.periodic[1] = c.bed.periodic[2] = false;
    c.bed.cells[2] = 6;
    c.bed.gravity = {0.0, 0.0, -9.81};
    c.bed.two_materials = true;
    c.bed.rolling_friction = 0.1;
    c.bed.lid_speed = 0.5;
    out.push_back(c);
  }
  {
    // Periodic in x and y with floor and roof, tilted gravity, the clipped normal force and a
    // forced rebuild every 7 steps: positions are wrapped across the box at every rebuild.
    Case c{"periodic_chute", {}};
    c.bed.seed = 33;
    c.bed.periodic[2] = false;
    c.bed.cells[0] = 10;
    c.bed.cells[2] = 5;
    c.bed.gravity = {4.0, 1.0, -9.0};
    c.bed.speed = 0.2;
    c.bed.clipped_normal_force = true;
    c.bed.forced_rebuild_interval = 7;
    out.push_back(c);
  }
  return out;
}

using Param = TargetCase<Case>;

std::vector<Param> params() { return target_cases(cases()); }

class BackendEquivalence : public testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam().target);
    if (!reason.empty()) GTEST_SKIP() << reason;
    scene_ = make_bed(GetParam().scene.bed);
    reference_ = make_cpu_dem_backend(scene_, BackendOptions{});
    tested_ = make_target(GetParam().target, scene_);
  }

  /// Advances both and compares everything the interface reads back.
  void advance_and_compare(std::int64_t steps, int total_steps) {
    reference_->advance(steps);
    tested_->advance(steps);
    compare(tolerance_for(GetParam().target, total_steps));
  }

  void compare(const Tolerance& tol) {
    ASSERT_EQ(tested_->step_count(), reference_->step_count());
    const ParticleSnapshot r = reference_->read_particles();
    const ParticleSnapshot t = tested_->read_particles();
    // Sums over particles (is_sum: plane forces, totals) are added in another order: a few ulps.
    const auto check = [&](const char* what, const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                           double bound, bool is_sum) {
      expect_close_to_reference(what, a, b, bound, tol.bitwise && !is_sum);
    };
    if (tol.per_particle) {
      expect_particles_close_to_reference(t, r, scene_, tol.state, tol.bitwise);
      if (tol.bitwise) {
        EXPECT_EQ(max_ulps(t.particles.position, r.particles.position), 0u) << "positions";
      }
    }
    check("plane forces", tested_->plane_forces(), reference_->plane_forces(), tol.plane_force,
          true);

    // Aggregates: what a user measures of a bed.
    const auto mean_height = [](const ParticleSnapshot& s) {
      double sum = 0.0;
      for (const Vec3& x : s.particles.position) sum += x.z;
      return sum / static_cast<double>(s.particles.position.size());
    };
    const double height_difference =
        std::fabs(mean_height(t) - mean_height(r)) / GetParam().scene.bed.radius;
    std::printf("  %-24s %.3e radii\n", "mean height", height_difference);
    EXPECT_LE(height_difference, tol.height);

    const EnergyReport er = reference_->energies();
    const EnergyReport et = tested_->energies();
    const double scale = std::fabs(er.translational_kinetic) + std::fabs(er.rotational_kinetic) +
                         std::fabs(er.gravitational_potential) + std::fabs(er.normal_elastic) +
                         std::fabs(er.tangential_elastic) + std::fabs(er.dissipated()) +
                         std::fabs(er.work_by_moving_walls);
    double worst_energy = 0.0;
    const auto energy = [&](const char* what, double a, double b) {
      worst_energy = std::max(worst_energy, std::fabs(a - b) / scale);
      EXPECT_LE(std::fabs(a - b), tol.energy * scale)
          << what << ": " << a << " vs reference " << b << " (scale " << scale << ")";
    };
    energy("translational kinetic", et.translational_kinetic, er.translational_kinetic);
    energy("rotational kinetic", et.rotational_kinetic, er.rotational_kinetic);
    energy("gravitational potential", et.gravitational_potential, er.gravitational_potential);
    energy("normal elastic", et.normal_elastic, er.normal_elastic);
    energy("tangential elastic", et.tangential_elastic, er.tangential_elastic);
    energy("normal damping work", et.normal_damping_work, er.normal_damping_work);
    energy("tangential damping work", et.tangential_damping_work, er.tangential_damping_work);
    energy("friction work", et.friction_work, er.friction_work);
    energy("rolling friction work", et.rolling_friction_work, er.rolling_friction_work);
    energy("work by moving walls", et.work_by_moving_walls, er.work_by_moving_walls);
    std::printf("  %-24s %.3e of the energy scale %.4e J\n", "worst energy term", worst_energy,
                scale);

    const ContactStatistics sr = reference_->contact_statistics();
    const ContactStatistics st = tested_->contact_statistics();
    const double contact_difference =
        std::fabs(static_cast<double>(st.particle_contacts - sr.particle_contacts)) /
        static_cast<double>(std::max<std::int64_t>(1, sr.particle_contacts));
    EXPECT_LE(contact_difference, tol.contacts);
    if (GetParam().target.precision == Precision::double_precision) {
      EXPECT_EQ(st.wall_contacts, sr.wall_contacts);
      EXPECT_EQ(st.neighbour_rebuilds, sr.neighbour_rebuilds);
      EXPECT_DOUBLE_EQ(st.max_overlap_fraction, sr.max_overlap_fraction);
    }
    std::printf(
        "  contacts %lld (reference %lld), wall contacts %lld (%lld), rebuilds %lld (%lld)\n",
        static_cast<long long>(st.particle_contacts), static_cast<long long>(sr.particle_contacts),
        static_cast<long long>(st.wall_contacts), static_cast<long long>(sr.wall_contacts),
        static_cast<long long>(st.neighbour_rebuilds),
        static_cast<long long>(sr.neighbour_rebuilds));
  }

  Scene scene_;
  std::unique_ptr<Backend> reference_;
  std::unique_ptr<Backend> tested_;
};

TEST_P(BackendEquivalence, InitialForcesMatchReference) {
  compare(tolerance_for(GetParam().target, 1));
}

TEST_P(BackendEquivalence, OneStepMatchesReference) { advance_and_compare(1, 1); }

TEST_P(BackendEquivalence, ThreeHundredStepsMatchReference) {
  // Uneven chunks: advance boundaries (drift and final kick) fall at different steps, and the
  // device path runs whole graphs, remainder graphs and single steps.
  advance_and_compare(100, 300);
  advance_and_compare(137, 300);
  advance_and_compare(63, 300);
  EXPECT_GT(tested_->contact_statistics().neighbour_rebuilds, 0) << "no rebuild was exercised";
}

TEST_P(BackendEquivalence, RerunIsBitwiseIdentical) {
  tested_->advance(120);
  const ParticleSnapshot first = tested_->read_particles();
  auto again = make_target(GetParam().target, scene_);
  again->advance(120);
  const ParticleSnapshot second = again->read_particles();
  EXPECT_EQ(max_ulps(first.particles.position, second.particles.position), 0u);
  EXPECT_EQ(max_ulps(first.particles.velocity, second.particles.velocity), 0u);
  EXPECT_EQ(max_ulps(first.force, second.force), 0u);
  EXPECT_EQ(max_ulps(first.torque, second.torque), 0u);
}

INSTANTIATE_TEST_SUITE_P(Targets, BackendEquivalence, testing::ValuesIn(params()),
                         TargetCaseName());

}  // namespace
}  // namespace touchdown::backend_tests

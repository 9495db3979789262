/// Bonded restarts on the CUDA backend against the CPU reference (docs/verification/cuda.md,
/// "Bonded restarts"), Ginkgo style. A restart scene is what `particles: - from_run: {...,
/// keep_velocities: true, bonds: true}` makes of a frame: the particles' positions, velocities
/// and spins, and the intact bonds as an explicit list with their state (normal, F_n, F_s, M_t,
/// M_b) in Scene::bonds.state; here it is built from a backend's read-back directly.
///
/// 1. RestartMatchesReferenceRestart: a bonded bed run N steps on the reference, restarted on the
///    reference and on the backend under test from the same state; both must agree at set-up
///    (the restored state untouched, the same forces) and after 1 and 200 steps, bitwise in the
///    double emulation (the same IEEE operations in the same order as the other bond
///    equivalence tests), within the regolith tolerances otherwise.
/// 2. RestartContinuesTheUninterruptedRun: the two bonded blocks of bond_restart_test.cpp, where
///    every force is a bond force: on the backend under test, N + M steps against N steps,
///    restart from its own read-back, M steps; bitwise equal in double (the set-up evaluation
///    of a restored bond leaves its state untouched, so the restarted run computes the same
///    doubles; docs/theory/bonds.md, "Restart").
///
/// Built twice like the other cross-checks: host emulation (label cpu, CI) and device (label
/// gpu, skipped without a usable GPU).

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "../bonds/bonded_blocks_scene.hpp"
#include "backend_compare.hpp"
#include "backend_targets.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::backend_tests {
namespace {

/// What from_run with bonds: true makes of a read-back: `base` with the read-back's particle
/// state and its intact bonds (explicit list, restored state, no create_at_start).
Scene restart_scene(const Scene& base, const ParticleSnapshot& particles,
                    const std::vector<BondSnapshot>& bonds) {
  Scene out = base;
  out.particles.position = particles.particles.position;
  out.particles.velocity = particles.particles.velocity;
  out.particles.angular_velocity = particles.particles.angular_velocity;
  out.bonds.create_at_start = false;
  out.bonds.list.clear();
  out.bonds.state.clear();
  for (const BondSnapshot& b : bonds) {
    if (!b.intact) continue;
    out.bonds.list.push_back({b.particle_i, b.particle_j});
    BondState s;
    s.normal = b.normal;
    s.normal_force = b.normal_force;
    s.shear_force = b.shear_force;
    s.twisting_moment = b.twisting_moment;
    s.bending_moment = b.bending_moment;
    out.bonds.state.push_back(s);
  }
  return out;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same_bits(Vec3 a, Vec3 b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

/// Bonds whose pair, intact flag or any state double differs (bitwise).
int differing_bonds(const std::vector<BondSnapshot>& a, const std::vector<BondSnapshot>& b) {
  if (a.size() != b.size()) return static_cast<int>(std::max(a.size(), b.size()));
  int out = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const BondSnapshot& x = a[k];
    const BondSnapshot& y = b[k];
    out += x.particle_i != y.particle_i || x.particle_j != y.particle_j || x.intact != y.intact ||
           !same_bits(x.normal, y.normal) || !same_bits(x.normal_force, y.normal_force) ||
           !same_bits(x.shear_force, y.shear_force) ||
           !same_bits(x.twisting_moment, y.twisting_moment) ||
           !same_bits(x.bending_moment, y.bending_moment);
  }
  return out;
}

/// The bond loads as vectors (F_n folded into x, M_t into y) for the relative measures.
std::vector<Vec3> bond_forces(const std::vector<BondSnapshot>& bonds) {
  std::vector<Vec3> out;
  for (const BondSnapshot& b : bonds) out.push_back(b.shear_force + Vec3{b.normal_force, 0.0, 0.0});
  return out;
}
std::vector<Vec3> bond_moments(const std::vector<BondSnapshot>& bonds) {
  std::vector<Vec3> out;
  for (const BondSnapshot& b : bonds) {
    out.push_back(b.bending_moment + Vec3{0.0, b.twisting_moment, 0.0});
  }
  return out;
}

std::vector<BondSnapshot> intact_only(const std::vector<BondSnapshot>& bonds) {
  std::vector<BondSnapshot> out;
  for (const BondSnapshot& b : bonds) {
    if (b.intact) out.push_back(b);
  }
  return out;
}

/// The bonded beds restarted in case 1 (BedOptions as in backend_regolith_test.cpp).
struct Case {
  std::string name;
  BedOptions bed;
  double tensile_strength = std::numeric_limits<double>::infinity();
  double shear_strength = std::numeric_limits<double>::infinity();
  std::vector<int> absorbing_planes;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  {
    // Fully periodic, weak bonds: bonds break before and after the restart, their pairs become
    // Hertz contacts; forced rebuilds move particles across the box.
    Case c;
    c.name = "breaking_bonded_bed";
    c.bed.seed = 44;
    c.bed.cells[0] = c.bed.cells[1] = c.bed.cells[2] = 6;
    c.bed.forced_rebuild_interval = 10;
    c.tensile_strength = 2.2e4;
    c.shear_strength = 1.6e4;
    out.push_back(c);
  }
  {
    // Periodic in x and y, gravity, an absorbing floor whose wave speeds come from the restored
    // bonds (the Voigt estimate at the restart's positions).
    Case c;
    c.name = "absorbing_bonded_column";
    c.bed.seed = 66;
    c.bed.periodic[2] = false;
    c.bed.cells[0] = c.bed.cells[1] = 6;
    c.bed.cells[2] = 8;
    c.bed.gravity = {0.0, 0.0, -9.81};
    c.bed.speed = 0.1;
    c.tensile_strength = 3.0e4;
    c.shear_strength = 2.0e4;
    c.absorbing_planes = {0};
    out.push_back(c);
  }
  return out;
}

Scene make_scene(const Case& c) {
  Scene scene = make_bed(c.bed);
  scene.bonds.create_at_start = true;
  scene.bonds.settings.tensile_strength = c.tensile_strength;
  scene.bonds.settings.shear_strength = c.shear_strength;
  // The lattice is at 0.995 d with 1 % jitter: gaps up to about 0.03 r.
  scene.bonds.settings.creation_gap_tolerance = 0.05;
  scene.absorbing_boundary.planes = c.absorbing_planes;
  return scene;
}

using Param = TargetCase<Case>;

std::vector<Param> params() { return target_cases(cases()); }

/// Double: bitwise in the emulation; on the device 1e-12 (the contract; the other bond
/// cross-checks measured 0 ulps there). Mixed: one step from the restart within 1e-6, the
/// one-step bound of the regolith cross-checks (float velocities, spins and history, 6e-8 per
/// store; measured below 2e-7); over 200 steps breakage thresholds and contacts part single
/// trajectories, so mixed is compared after one step only.
struct Tolerance {
  bool bitwise = false;
  double state = 1e-12;
};

Tolerance tolerance_for(const Target& target) {
  Tolerance t;
  if (target.precision == Precision::double_precision) {
    t.bitwise = !target.on_device;
  } else {
    t.state = 1e-6;
  }
  return t;
}

class BondRestartEquivalence : public testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    const std::string reason = skip_reason(GetParam().target);
    if (!reason.empty()) GTEST_SKIP() << reason;
    serial_.threads = 1;
    const Scene scene = make_scene(GetParam().scene);
    const auto before = make_cpu_dem_backend(scene, serial_);
    before->advance(kStepsBefore);
    broken_before_ = before->energies().broken_bonds;
    restart_ = restart_scene(scene, before->read_particles(), before->read_bonds());
    reference_ = make_cpu_dem_backend(restart_, serial_);
    tested_ = make_target(GetParam().target, restart_);
  }

  void compare(const char* when) {
    const Tolerance tol = tolerance_for(GetParam().target);
    std::printf(" %s (step %lld):\n", when, static_cast<long long>(reference_->step_count()));
    ASSERT_EQ(tested_->step_count(), reference_->step_count());
    const auto check = [&](const char* what, const std::vector<Vec3>& a,
                           const std::vector<Vec3>& b) {
      expect_close_to_reference(what, a, b, tol.state, tol.bitwise);
    };
    expect_particles_close_to_reference(tested_->read_particles(), reference_->read_particles(),
                                        restart_, tol.state, tol.bitwise);
    const std::vector<BondSnapshot> br = reference_->read_bonds();
    const std::vector<BondSnapshot> bt = tested_->read_bonds();
    ASSERT_EQ(bt.size(), br.size());
    for (std::size_t k = 0; k < br.size(); ++k) {
      ASSERT_EQ(bt[k].particle_i, br[k].particle_i) << "bond " << k;
      ASSERT_EQ(bt[k].particle_j, br[k].particle_j) << "bond " << k;
      EXPECT_EQ(bt[k].intact, br[k].intact) << "bond " << k;
    }
    check("bond forces", bond_forces(bt), bond_forces(br));
    check("bond moments", bond_moments(bt), bond_moments(br));
    std::vector<Vec3> nr, nt;
    for (std::size_t k = 0; k < br.size(); ++k) {
      nr.push_back(br[k].normal);
      nt.push_back(bt[k].normal);
    }
    check("bond normals", nt, nr);
    const EnergyReport er = reference_->energies();
    const EnergyReport et = tested_->energies();
    // The bond energy is a sum over bonds in another order than the reference's: a few hundred
    // ulps of the largest term in double (as in the regolith cross-checks); mixed as the state.
    const double energy_tolerance =
        GetParam().target.precision == Precision::double_precision ? 1e-11 : tol.state;
    EXPECT_LE(std::fabs(et.bond_elastic - er.bond_elastic), energy_tolerance * er.bond_elastic);
    EXPECT_EQ(et.broken_bonds, er.broken_bonds);
    std::printf("  bonds %zu, broken since the restart %lld (reference %lld), bond elastic "
                "%.6e J (%.6e)\n",
                br.size(), static_cast<long long>(et.broken_bonds),
                static_cast<long long>(er.broken_bonds), et.bond_elastic, er.bond_elastic);
  }

  // 250 steps: bonds have broken in both beds (46 and 740 of them, docs/verification/cuda.md).
  static constexpr std::int64_t kStepsBefore = 250;
  BackendOptions serial_;
  std::int64_t broken_before_ = 0;
  Scene restart_;
  std::unique_ptr<Backend> reference_;
  std::unique_ptr<Backend> tested_;
};

TEST_P(BondRestartEquivalence, RestartMatchesReferenceRestart) {
  // The restart carries loaded bonds, some broken before it: the case can tell a restored state
  // from a fresh one, and a listed bond from a re-created one.
  ASSERT_FALSE(restart_.bonds.state.empty());
  double largest_load = 0.0;
  for (const BondState& s : restart_.bonds.state) {
    largest_load = std::max(largest_load, std::fabs(s.normal_force) + norm(s.shear_force));
  }
  std::printf("  restored bonds %zu (broken before the restart %lld), largest |F_n| + |F_s| "
              "%.3e N\n",
              restart_.bonds.state.size(), static_cast<long long>(broken_before_), largest_load);
  EXPECT_GT(largest_load, 0.0);
  EXPECT_GT(broken_before_, 0);
  // At set-up the restored state is untouched on both backends (bitwise as stored).
  EXPECT_EQ(differing_bonds(tested_->read_bonds(), reference_->read_bonds()), 0);
  if (GetParam().target.precision == Precision::double_precision) {
    std::vector<BondSnapshot> stored;
    for (std::size_t k = 0; k < restart_.bonds.list.size(); ++k) {
      BondSnapshot s;
      s.particle_i = restart_.bonds.list[k].particle_i;
      s.particle_j = restart_.bonds.list[k].particle_j;
      s.normal = restart_.bonds.state[k].normal;
      s.normal_force = restart_.bonds.state[k].normal_force;
      s.shear_force = restart_.bonds.state[k].shear_force;
      s.twisting_moment = restart_.bonds.state[k].twisting_moment;
      s.bending_moment = restart_.bonds.state[k].bending_moment;
      stored.push_back(s);
    }
    EXPECT_EQ(differing_bonds(tested_->read_bonds(), stored), 0)
        << "the set-up changed a restored bond's state";
  }
  compare("at set-up");
  reference_->advance(1);
  tested_->advance(1);
  compare("after 1 step");
  if (GetParam().target.precision != Precision::double_precision) return;
  reference_->advance(200);
  tested_->advance(200);
  compare("after 201 steps");
}

INSTANTIATE_TEST_SUITE_P(Targets, BondRestartEquivalence, testing::ValuesIn(params()),
                         TargetCaseName());

/// Case 2: the bonded blocks (every force a bond force) restarted on the backend under test.
class BondRestartContinuity : public testing::TestWithParam<Target> {};

std::vector<Target> double_targets() {
  std::vector<Target> out;
  for (const Target& t : targets_of_this_build()) {
    if (t.precision == Precision::double_precision) out.push_back(t);
  }
  return out;
}

TEST_P(BondRestartContinuity, RestartContinuesTheUninterruptedRun) {
  const std::string reason = skip_reason(GetParam());
  if (!reason.empty()) GTEST_SKIP() << reason;
  verification::BondedBlocksOptions o;
  const Scene probe =
      io::load_scene_text(verification::bonded_blocks_scene_yaml(o), "blocks.yaml").scene;
  o.time_step = probe.time.step;  // 0.1 of the Rayleigh step, then written with 17 digits
  const Scene scene =
      io::load_scene_text(verification::bonded_blocks_scene_yaml(o), "blocks.yaml").scene;
  const std::int64_t steps_before = 1500, steps_after = 1500;

  const auto whole = make_target(GetParam(), scene);
  whole->advance(steps_before + steps_after);
  const auto first = make_target(GetParam(), scene);
  first->advance(steps_before);
  // The link broke before the restart (step 18) and the blocks kept their 24 loaded bonds.
  ASSERT_EQ(first->energies().broken_bonds, 1);
  const Scene restart = restart_scene(scene, first->read_particles(), first->read_bonds());
  ASSERT_EQ(restart.bonds.list.size(), 24u);
  const auto restarted = make_target(GetParam(), restart);
  // The restored bonds' energy is there from the start: the same per-bond terms; summed in
  // sequence by the emulation (bitwise), by a tree in each block on the device, where the
  // missing broken link shifts the lanes (a few ulps).
  const double energy_restarted = restarted->energies().bond_elastic;
  const double energy_first = first->energies().bond_elastic;
  EXPECT_GT(energy_first, 0.0);
  if (GetParam().on_device) {
    EXPECT_LE(std::fabs(energy_restarted - energy_first), 1e-12 * energy_first);
  } else {
    EXPECT_TRUE(same_bits(energy_restarted, energy_first))
        << energy_restarted << " vs " << energy_first;
  }
  restarted->advance(steps_after);

  const ParticleSnapshot a = whole->read_particles();
  const ParticleSnapshot b = restarted->read_particles();
  ASSERT_EQ(a.particles.size(), b.particles.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    differing += !same_bits(a.particles.position[i], b.particles.position[i]) ||
                 !same_bits(a.particles.velocity[i], b.particles.velocity[i]) ||
                 !same_bits(a.particles.angular_velocity[i], b.particles.angular_velocity[i]);
  }
  const int bonds = differing_bonds(intact_only(whole->read_bonds()), restarted->read_bonds());
  std::printf("  %zu particles, %zu bonds after %lld + %lld steps: %d particles and %d bonds "
              "differ from the uninterrupted run\n",
              a.particles.size(), restarted->read_bonds().size(),
              static_cast<long long>(steps_before), static_cast<long long>(steps_after),
              differing, bonds);
  EXPECT_EQ(differing, 0) << "particles whose state differs after the restart";
  EXPECT_EQ(bonds, 0) << "bonds whose state differs after the restart";
  EXPECT_EQ(restarted->energies().broken_bonds, 0);  // the broken link is not re-made

  // The same restart on the reference continues to the same doubles (the backends agree).
  BackendOptions serial;
  serial.threads = 1;
  const auto reference_whole = make_cpu_dem_backend(scene, serial);
  reference_whole->advance(steps_before + steps_after);
  const ParticleSnapshot c = reference_whole->read_particles();
  if (!GetParam().on_device) {
    EXPECT_EQ(max_ulps(b.particles.position, c.particles.position), 0u);
    EXPECT_EQ(max_ulps(b.particles.velocity, c.particles.velocity), 0u);
    EXPECT_EQ(max_ulps(b.particles.angular_velocity, c.particles.angular_velocity), 0u);
  } else {
    EXPECT_LE(relative_difference(b.particles.velocity, c.particles.velocity), 1e-12);
  }
}

std::string target_name(const testing::TestParamInfo<Target>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Targets, BondRestartContinuity, testing::ValuesIn(double_targets()),
                         target_name);

}  // namespace
}  // namespace touchdown::backend_tests

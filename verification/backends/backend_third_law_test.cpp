/// Newton's third law, bitwise, on every backend variant (docs/verification/cuda.md, "Open on the
/// device: mixed-precision restarts"; docs/architecture.md: a pair term computed by both partners
/// must round the same from either side). The CUDA backend evaluates each sphere pair twice, once
/// from each partner, and relies on the two evaluations being exact negations; the CPU reference
/// evaluates it once. Scenes of isolated pairs (each sphere touches exactly one other, so its
/// force is that one contact's force and nothing is summed in an order that could differ) are
/// read back at the set-up and after 1, 5 and 20 steps, and for every pair:
///  - F_i + F_j == 0 exactly, component by component. Force and torque are composed in double
///    from the same float or double terms on both sides, so a sum of exactly zero is what the
///    design promises, and any asymmetric rounding of the pair's terms breaks it by at least an
///    ulp of the larger term.
///  - Where the pair has no tangential force (friction 0) the torques are the rolling torques
///    alone, functions of w_i - w_j, which negate exactly: tau_i + tau_j == 0 exactly too.
///  - Otherwise the torques act about different centres (tau_i = l_i n x F_t, tau_j = l_j n x F_t,
///    l_i + l_j equal to the centre distance d only in exact arithmetic), so the angular momentum
///    about a fixed point is balanced only up to rounding: (x_i - x_j) x F_i + tau_i + tau_j is
///    bounded by a named multiple of the arithmetic's epsilon (kAngularRoundings, below).
/// The cases exercise the terms that were asymmetric in session 9: spinning spheres (the spin
/// term l_i w_i + l_j w_j of the contact-point velocity, which nvcc had contracted into an FMA
/// whose roles of i and j swap between the partners), unequal radii (l_i != l_j) and unlike
/// materials, tangential history while sticking and while sliding (each partner keeps its own
/// negated copy, carried across the forced rebuilds every 4 steps), both rolling laws, and pairs
/// of dimer clumps (their members go through the same pair path).
///
/// That it can fail: cuda/scripts/fma_probe/reproduce_on_host.sh recompiles the host emulation
/// with the lever sum as nvcc had contracted it, fma(w_i, l_i, l_j w_j), and runs this test
/// against it: every emulated_mixed case fails, at the set-up already (docs/verification/cuda.md).
///
/// Built once per backend like backend_equivalence_test.cpp: against the host emulation of the
/// CUDA kernels (label cpu, CI) and against the device (label gpu, skipped without a GPU); both
/// binaries also run the CPU reference.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "../split_mix.hpp"
#include "backend_targets.hpp"
#include "touchdown/clump_pose.hpp"
#include "touchdown/cpu_dem_backend.hpp"

namespace touchdown::backend_tests {
namespace {

/// Roundings between the two sides of the angular balance, in units of the contact arithmetic's
/// epsilon times the balance's scale d |F_i| + |tau_i| + |tau_j|: the contact normal rounded and
/// normalised (about 3), each lever r - delta/2 (r rounded to float in the mixed mode, then the
/// subtraction: 2 each), the cross product n x F_t (2), the torque's product with the lever (1),
/// the sums of the torque's terms widened to double (1 each): about 11 per component if all went
/// one way, sqrt(3) times that for the norm of the three, 19; 24 is the bound. Measured in the
/// emulation at most 4.0 (double, dimers) and 5.6 (mixed, dimers at the set-up) epsilons. A
/// wrong lever (r for r - delta/2 in the emulation's tangential torque, tried on the host) breaks
/// it by 100 to 1300 times the bound in mixed and more in double, in every case with friction.
/// The double targets use double's epsilon, the mixed one float's.
constexpr double kAngularRoundings = 24.0;

/// A backend variant: the CPU reference, or one of the CUDA backend's targets of this build.
struct Variant {
  std::string name;
  bool reference = false;
  Target target;
};

std::vector<Variant> variants() {
  std::vector<Variant> out{{"cpu", true, {}}};
  for (const Target& t : targets_of_this_build()) out.push_back({t.name, false, t});
  return out;
}

/// Which tangential regime every pair of a case must be in at each check (so that the case
/// exercises what its name says).
enum class Regime { any, sticking, sliding };

struct Case {
  std::string name;
  Scene scene;
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;  ///< the touching particles
  Regime regime = Regime::any;
  double friction = 0.0;           ///< the pairs' mu (both materials have it)
  bool torques_cancel = false;     ///< friction 0: the torques are the rolling torques alone
};

/// The scenes' random numbers (SplitMix64), with the vectors the pairs need.
struct Random : verification::SplitMix {
  using SplitMix::SplitMix;
  Vec3 vector(double half_width) {
    return {half_width * symmetric(), half_width * symmetric(), half_width * symmetric()};
  }
  /// A unit vector, uniform on the sphere (rejection from the cube).
  Vec3 direction() {
    for (;;) {
      const Vec3 v = vector(1.0);
      const double n = norm(v);
      if (n > 0.1 && n <= 1.0) return (1.0 / n) * v;
    }
  }
};

struct PairOptions {
  std::uint64_t seed = 1;
  double speed = 0.05;  ///< m/s, per component, uniform in [-speed, speed]
  double spin = 100.0;  ///< rad/s, per component
  double friction = 0.5;
  double rolling_friction = 0.0;
  RollingModel rolling_model = RollingModel::constant_torque;
};

/// Two unlike materials (modulus, Poisson ratio and restitution differ; the pair law takes
/// means and the effective moduli, which must be the same from both sides), one friction.
void add_materials(Scene& s, const PairOptions& o) {
  Material soft;
  soft.name = "soft";
  soft.youngs_modulus = 5.0e7;
  soft.poisson_ratio = 0.3;
  soft.density = 2500.0;
  soft.restitution = 0.5;
  soft.friction = o.friction;
  soft.rolling_friction = o.rolling_friction;
  soft.rolling_model = o.rolling_model;
  Material stiff = soft;
  stiff.name = "stiff";
  stiff.youngs_modulus = 2.0e8;
  stiff.poisson_ratio = 0.22;
  stiff.density = 2700.0;
  stiff.restitution = 0.7;
  s.materials = {soft, stiff};
  s.time.step = 1.0e-6;  // about 0.1 of the Rayleigh step of the smallest stiff sphere
  s.time.end_time = 1.0e-3;
  s.neighbours.forced_rebuild_interval = 4;  // the histories carried across re-sorts
}

/// 4 x 4 x 4 isolated sphere pairs on a lattice 12 mm apart (no sphere reaches another pair):
/// radii 1 mm times [0.6, 1.4] each (ratios up to 2.3), random line of centres, overlap 0.3 ..
/// 1.5 % of the smaller radius, random materials, velocities and spins.
Case sphere_pairs(std::string name, const PairOptions& o) {
  Case c;
  c.name = std::move(name);
  c.friction = o.friction;
  add_materials(c.scene, o);
  Random random{o.seed};
  const double spacing = 12.0e-3;
  for (int k = 0; k < 64; ++k) {
    const Vec3 centre{(k % 4) * spacing, (k / 4 % 4) * spacing, (k / 16) * spacing};
    const double r_i = 1.0e-3 * (1.0 + 0.4 * random.symmetric());
    const double r_j = 1.0e-3 * (1.0 + 0.4 * random.symmetric());
    const double overlap = (0.003 + 0.012 * random.uniform()) * std::fmin(r_i, r_j);
    const Vec3 n = random.direction();
    const double d = r_i + r_j - overlap;
    const auto i = static_cast<std::int32_t>(c.scene.particles.size());
    const std::int32_t m_i = random.uniform() < 0.5 ? 0 : 1;
    const std::int32_t m_j = random.uniform() < 0.5 ? 0 : 1;
    c.scene.particles.add(centre - (0.5 * d) * n, r_i, m_i, random.vector(o.speed),
                          random.vector(o.spin));
    c.scene.particles.add(centre + (0.5 * d) * n, r_j, m_j, random.vector(o.speed),
                          random.vector(o.spin));
    c.pairs.push_back({i, i + 1});
  }
  return c;
}

/// Which members of a two-member clump template touch: 3 x 3 x 3 pairs of dimers (members +-r/2
/// along the template's x, radius r; scale 0.7 .. 1.3), touching member 1 of the first to member
/// 0 of the second. The second member's direction from the first's touching member is within 60
/// degrees of the first dimer's axis, and the second dimer's axis within 60 degrees of that
/// direction, so that no other members touch (checked by the contact count).
Case dimer_pairs(std::string name, const PairOptions& o) {
  Case c;
  c.name = std::move(name);
  c.friction = o.friction;
  add_materials(c.scene, o);
  const double r = 1.0e-3;
  ClumpTemplate dimer;
  dimer.name = "dimer";
  dimer.member_offsets = {{-0.5 * r, 0.0, 0.0}, {0.5 * r, 0.0, 0.0}};
  dimer.member_radii = {r, r};
  c.scene.clumps.templates.push_back(dimer);
  Random random{o.seed};
  const auto rotation = [&] {
    return uniform_rotation(random.uniform(), random.uniform(), random.uniform());
  };
  const auto axis_of = [](const mbd::Quaternion& q) {
    return rotation_matrix(normalised(q)) * Vec3{1.0, 0.0, 0.0};
  };
  const double spacing = 16.0e-3;
  for (int k = 0; k < 27; ++k) {
    const Vec3 centre{(k % 3) * spacing, (k / 3 % 3) * spacing, (k / 9) * spacing};
    Clump a;
    a.scale = 1.0 + 0.3 * random.symmetric();
    a.orientation = rotation();
    a.position = centre;
    a.velocity = random.vector(o.speed);
    a.angular_velocity = random.vector(o.spin);
    const Vec3 axis_a = axis_of(a.orientation);
    Clump b;
    b.scale = 1.0 + 0.3 * random.symmetric();
    const double r_a = a.scale * r, r_b = b.scale * r;
    Vec3 u = random.direction();
    while (dot(u, axis_a) < 0.5) u = random.direction();
    b.orientation = rotation();
    while (dot(axis_of(b.orientation), u) < 0.5) b.orientation = rotation();
    const double overlap = (0.003 + 0.012 * random.uniform()) * std::fmin(r_a, r_b);
    const Vec3 touching_a = centre + (0.5 * r_a) * axis_a;
    const Vec3 touching_b = touching_a + (r_a + r_b - overlap) * u;
    b.position = touching_b + (0.5 * r_b) * axis_of(b.orientation);
    b.velocity = random.vector(o.speed);
    b.angular_velocity = random.vector(o.spin);
    const std::int32_t m_a = random.uniform() < 0.5 ? 0 : 1;
    const std::int32_t m_b = random.uniform() < 0.5 ? 0 : 1;
    const auto first_a = static_cast<std::int32_t>(c.scene.particles.size());
    append_clump(c.scene, a, m_a);
    const auto first_b = static_cast<std::int32_t>(c.scene.particles.size());
    append_clump(c.scene, b, m_b);
    c.pairs.push_back({first_a + 1, first_b});
  }
  return c;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  {
    // Slow spheres, high friction: every pair sticks through the 20 steps (the spring k_t xi
    // grows to about 20 % of mu f_n; the elongation is carried, rotated, at every step).
    PairOptions o;
    o.seed = 11;
    o.speed = 0.005;
    o.spin = 5.0;
    o.friction = 0.8;
    Case c = sphere_pairs("spinning_sticking", o);
    c.regime = Regime::sticking;
    out.push_back(std::move(c));
  }
  {
    // Fast spin (contact-point speeds up to about 0.5 m/s from the spin term), low friction:
    // every pair slides from the first step (the elongation rescaled to the Coulomb cap; at
    // mu = 0.1 two of the 64 still stuck at the first step).
    PairOptions o;
    o.seed = 12;
    o.speed = 0.05;
    o.spin = 300.0;
    o.friction = 0.03;
    Case c = sphere_pairs("spinning_sliding", o);
    c.regime = Regime::sliding;
    out.push_back(std::move(c));
  }
  for (const bool frictionless : {true, false}) {
    for (const RollingModel model : {RollingModel::constant_torque, RollingModel::elastic_plastic}) {
      // Both rolling laws at the calibrated soil's mu_r = 0.5 with relative spins up to about
      // 500 rad/s: without friction the torques are the rolling torques alone (bitwise), with
      // it the tangential torques join (the angular balance).
      PairOptions o;
      o.seed = 13 + (frictionless ? 0 : 2) + (model == RollingModel::elastic_plastic ? 1 : 0);
      o.spin = 300.0;
      o.friction = frictionless ? 0.0 : 0.5;
      o.rolling_friction = 0.5;
      o.rolling_model = model;
      std::string name = model == RollingModel::constant_torque ? "rolling_constant_torque"
                                                                : "rolling_elastic_plastic";
      Case c = sphere_pairs(name + (frictionless ? "_frictionless" : "_with_friction"), o);
      c.torques_cancel = frictionless;
      out.push_back(std::move(c));
    }
  }
  {
    // Spinning dimers with friction and the elastic-plastic rolling law: the members' velocities
    // are the clumps' rigid motion (V + w x arm), spins the clumps'.
    PairOptions o;
    o.seed = 17;
    o.spin = 300.0;
    o.friction = 0.5;
    o.rolling_friction = 0.5;
    o.rolling_model = RollingModel::elastic_plastic;
    out.push_back(dimer_pairs("dimer_pairs", o));
  }
  return out;
}

struct Param {
  Variant variant;
  std::string case_name;
};

void PrintTo(const Param& p, std::ostream* os) { *os << p.variant.name << " " << p.case_name; }

std::vector<Param> params() {
  std::vector<Param> out;
  for (const Variant& v : variants()) {
    for (const Case& c : cases()) out.push_back({v, c.name});
  }
  return out;
}

Case case_named(const std::string& name) {
  for (Case& c : cases()) {
    if (c.name == name) return std::move(c);
  }
  throw std::logic_error("no case " + name);
}

std::string hex(const Vec3& v) {
  char text[128];
  std::snprintf(text, sizeof text, "(%a, %a, %a)", v.x, v.y, v.z);
  return text;
}

bool is_zero(const Vec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

class ThirdLaw : public testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    const Variant& v = GetParam().variant;
    if (!v.reference) {
      const std::string reason = skip_reason(v.target);
      if (!reason.empty()) GTEST_SKIP() << reason;
    }
    case_ = case_named(GetParam().case_name);
    backend_ = v.reference ? make_cpu_dem_backend(case_.scene, BackendOptions{})
                           : make_target(v.target, case_.scene);
  }

  double epsilon() const {
    const Variant& v = GetParam().variant;
    const bool mixed = !v.reference && v.target.precision == Precision::mixed;
    return mixed ? 0x1.0p-24 : 0x1.0p-53;
  }

  /// The checks of the file's comment on the state now.
  void check_pairs() {
    const ParticleSnapshot s = backend_->read_particles();
    const std::int64_t step = backend_->step_count();
    SCOPED_TRACE("after step " + std::to_string(step));
    // Isolated pairs: exactly one contact per pair (no member of a pair touches another pair,
    // no dimer member other than the chosen two).
    ASSERT_EQ(backend_->contact_statistics().particle_contacts,
              static_cast<std::int64_t>(case_.pairs.size()));
    int force_failures = 0, torque_failures = 0, regime_failures = 0, with_torque = 0;
    double worst_balance = 0.0;  // |angular balance| / its bound
    double least_ratio = INFINITY, most_ratio = 0.0;  // |F_t| / (mu f_n)
    for (std::size_t p = 0; p < case_.pairs.size(); ++p) {
      const auto [i, j] = case_.pairs[p];
      const Vec3 f_i = s.force[static_cast<std::size_t>(i)];
      const Vec3 f_j = s.force[static_cast<std::size_t>(j)];
      const Vec3 t_i = s.torque[static_cast<std::size_t>(i)];
      const Vec3 t_j = s.torque[static_cast<std::size_t>(j)];
      const std::string which = "pair " + std::to_string(p) + " (particles " + std::to_string(i) +
                                ", " + std::to_string(j) + ")";
      ASSERT_FALSE(is_zero(f_i)) << which << ": no contact force";
      // x + y == 0 in IEEE arithmetic exactly when y == -x (with subnormals a nonzero exact sum
      // never rounds to zero): the bitwise third law.
      const Vec3 force_sum = f_i + f_j;
      if (!is_zero(force_sum)) {
        if (++force_failures <= 3) {
          ADD_FAILURE() << which << ": F_i + F_j = " << hex(force_sum) << " (F_i = " << hex(f_i)
                        << ", F_j = " << hex(f_j) << ")";
        }
      }
      const Vec3 torque_sum = t_i + t_j;
      if (!is_zero(t_i)) ++with_torque;
      if (case_.torques_cancel) {
        if (!is_zero(torque_sum) && ++torque_failures <= 3) {
          ADD_FAILURE() << which << ": tau_i + tau_j = " << hex(torque_sum)
                        << " (tau_i = " << hex(t_i) << ", tau_j = " << hex(t_j) << ")";
        }
      }
      // Angular momentum about x_j (any fixed point gives the same sum once F_i + F_j = 0).
      const Vec3 x_i = s.particles.position[static_cast<std::size_t>(i)];
      const Vec3 x_j = s.particles.position[static_cast<std::size_t>(j)];
      const Vec3 balance = cross(x_i - x_j, f_i) + torque_sum;
      const double bound =
          kAngularRoundings * epsilon() * (norm(x_i - x_j) * norm(f_i) + norm(t_i) + norm(t_j));
      worst_balance = std::fmax(worst_balance, norm(balance) / bound);
      EXPECT_LE(norm(balance), bound) << which << ": angular balance " << hex(balance);
      // The tangential regime, from the force: f_n = -F_i . n (the normal force on i is along
      // -n, n from i towards j; damping included, as in the Coulomb limit).
      const Vec3 n = (1.0 / norm(x_j - x_i)) * (x_j - x_i);
      const double f_n = -dot(f_i, n);
      const double f_t = norm(f_i + f_n * n);
      if (case_.friction > 0.0 && f_n > 0.0) {
        const double ratio = f_t / (case_.friction * f_n);
        least_ratio = std::fmin(least_ratio, ratio);
        most_ratio = std::fmax(most_ratio, ratio);
        // Sliding: |F_t| = mu f_n up to the float law's rounding and the float normal's angle
        // to the double line of centres (1e-4 leaves a factor of about 100 on float's).
        const bool wrong = (case_.regime == Regime::sliding && std::fabs(ratio - 1.0) > 1e-4) ||
                           (case_.regime == Regime::sticking && ratio > 0.9);
        if (wrong && ++regime_failures <= 3) {
          ADD_FAILURE() << which << ": |F_t| / (mu f_n) = " << ratio << ", not "
                        << (case_.regime == Regime::sliding ? "sliding" : "sticking");
        }
      }
    }
    std::printf("  step %3lld: %zu pairs (%d with torque), F_i + F_j != 0 in %d, tau_i + tau_j "
                "!= 0 in %d%s, angular balance <= %.3f of its bound, |F_t|/(mu f_n) in "
                "[%.4f, %.4f]\n",
                static_cast<long long>(step), case_.pairs.size(), with_torque, force_failures,
                torque_failures, case_.torques_cancel ? "" : " (not required)", worst_balance,
                std::isfinite(least_ratio) ? least_ratio : 0.0, most_ratio);
    EXPECT_EQ(force_failures, 0) << "pairs whose forces are not exact negations";
    EXPECT_EQ(torque_failures, 0) << "frictionless pairs whose torques are not exact negations";
    EXPECT_EQ(regime_failures, 0);
    // A pair pulled apart by its damping (f_n <= 0) has no rolling torque and its elastic-plastic
    // spring is cleared; most pairs must carry one for the torque check to mean something (from
    // the first step: at the set-up the elastic-plastic springs are advanced by 0 and hold none).
    if (case_.torques_cancel && step > 0) {
      EXPECT_GE(2 * with_torque, static_cast<int>(case_.pairs.size())) << "too few rolling torques";
    }
  }

  Case case_;
  std::unique_ptr<Backend> backend_;
};

TEST_P(ThirdLaw, HoldsBitwiseForIsolatedPairs) {
  // At the set-up (the initial evaluation, its own kernel on the device), after one step (the
  // history of one step), a few, and a few more across forced rebuilds.
  check_pairs();
  if (HasFatalFailure()) return;
  for (const std::int64_t steps : {1, 4, 15}) {
    backend_->advance(steps);
    check_pairs();
    if (HasFatalFailure()) return;
  }
  // The histories were carried across re-sorts (a rebuild every 4 steps: 5 by step 20).
  EXPECT_GE(backend_->contact_statistics().neighbour_rebuilds, 5);
}

/// GoogleTest's test name of a parameter: variant_case.
struct ParamName {
  std::string operator()(const testing::TestParamInfo<Param>& param) const {
    return param.param.variant.name + "_" + param.param.case_name;
  }
};

INSTANTIATE_TEST_SUITE_P(Variants, ThirdLaw, testing::ValuesIn(params()), ParamName{});

}  // namespace
}  // namespace touchdown::backend_tests

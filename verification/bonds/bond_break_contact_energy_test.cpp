/// EnergyReport::bond_break_contact_energy in the CPU reference (docs/theory/bonds.md, "Energy"):
/// a bond that replaces its pair's contact and breaks while the spheres overlap hands the pair to
/// the Hertz law at that overlap, and the contact's normal elastic energy appears with no work done
/// for it. The backend books it, so E + D - W = E(0) closes through such a break; without the
/// term (the balance as it was before) the same runs miss by that energy.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "bond_scenes.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/contact/pair_properties.hpp"

namespace touchdown::verification {
namespace {

constexpr double kRadius = 0.05;     // m
constexpr double kYoungs = 1.0e7;    // Pa
constexpr double kPoisson = 0.3;
constexpr double kDensity = 1000.0;  // kg/m^3

std::unique_ptr<Backend> cpu(const Scene& scene) {
  BackendOptions options;
  options.threads = 1;
  return make_backend(BackendKind::cpu, scene, options);
}

double balance(const EnergyReport& e) { return e.mechanical() + e.dissipated() - e.work_by_moving_walls; }

/// (8/15) E* sqrt(R*) s^(5/2) of two equal spheres of the test's material at overlap s.
double hertz_energy(double overlap) {
  const Material m = bond_test_material(kYoungs, kPoisson, kDensity);
  const double e_star = make_pair_properties(m, m, nullptr).effective_youngs_modulus;
  return (8.0 / 15.0) * e_star * std::sqrt(0.5 * kRadius) * std::pow(overlap, 2.5);
}

/// (4/3) E* sqrt(R*) s^(3/2), N.
double hertz_force(double overlap) { return 2.5 * hertz_energy(overlap) / overlap; }

/// Case "pulled": two equal spheres bonded (unstressed) at an overlap of 2 % of r, moving apart at
/// +-0.5 m/s; the tensile strength breaks the bond when the stretch reaches half the initial
/// overlap (sigma = k_n d with k_n = E / 2r), so the pair is still 1 % of r into contact.
/// Restitution 1 and no friction: after the break only the elastic Hertz contact acts.
Scene pulled_pair(double dt) {
  const double overlap_0 = 0.02 * kRadius;
  ParallelBondSettings settings = unbreakable_bonds();
  settings.tensile_strength = kYoungs / (2.0 * kRadius) * 0.5 * overlap_0;
  Scene scene = bonded_chain(1, kRadius, bond_test_material(kYoungs, kPoisson, kDensity), settings, dt);
  scene.particles.position[1].x -= overlap_0;
  scene.particles.velocity[0] = {-0.5, 0.0, 0.0};
  scene.particles.velocity[1] = {0.5, 0.0, 0.0};
  return scene;
}

/// Case "pressed and sheared": bonded touching, driven together at +-0.2 m/s and sheared at
/// +-0.3 m/s with some spin, restitution 0.35 and friction 0.44; the shear strength is the shear
/// stress the unbreakable bond reaches at step `break_step` (measured on an unbreakable run), so
/// the bond breaks there, in compression, with the spheres overlapping.
Scene pressed_sheared_pair(double dt, double shear_strength) {
  ParallelBondSettings settings = unbreakable_bonds();
  settings.shear_strength = shear_strength;
  Scene scene = bonded_chain(1, kRadius, bond_test_material(kYoungs, kPoisson, kDensity, 0.35, 0.44),
                             settings, dt);
  scene.particles.velocity[0] = {0.2, 0.3, -0.1};
  scene.particles.velocity[1] = {-0.2, -0.3, 0.1};
  scene.particles.angular_velocity[0] = {1.0, -2.0, 3.0};
  scene.particles.angular_velocity[1] = {-0.5, 1.0, -1.5};
  return scene;
}

struct BreakRun {
  std::int64_t break_step = -1;   ///< the step the bond broke in
  double overlap_at_break = 0.0;  ///< m, at the end of that step
  double step_residual = 0.0;     ///< balance(after) - balance(before) over that step, J
  double closure = 0.0;           ///< (balance(end) - balance(0)) / E0 with the term
  double closure_without = 0.0;   ///< the same with the term left out
  double initial = 0.0;           ///< E0 = mechanical energy at t = 0, J
  EnergyReport end;
};

BreakRun run(const Scene& scene, std::int64_t steps) {
  auto backend = cpu(scene);
  const EnergyReport e0 = backend->energies();
  BreakRun out;
  for (std::int64_t n = 1; n <= steps; ++n) {
    const double before = balance(backend->energies());
    backend->advance(1);
    const EnergyReport e = backend->energies();
    if (out.break_step < 0 && e.broken_bonds == 1) {
      out.break_step = n;
      out.step_residual = balance(e) - before;
      const ParticleSnapshot s = backend->read_particles();
      out.overlap_at_break =
          2.0 * kRadius - norm(s.particles.position[1] - s.particles.position[0]);
    }
  }
  out.end = backend->energies();
  out.initial = e0.mechanical();
  out.closure = (balance(out.end) - balance(e0)) / e0.mechanical();
  out.closure_without =
      (balance(out.end) + out.end.bond_break_contact_energy - balance(e0)) / e0.mechanical();
  return out;
}

TEST(BondBreakContactEnergy, PulledPairClosesThroughABreakAtOverlapAndFailsWithoutTheTerm) {
  // 0.01 s: the bond breaks after ~0.3 ms, then the Hertz contact pushes the pair out of contact.
  // Bond mode omega = sqrt(k_n A / m*) ~ 1.7e3 rad/s, omega dt = 0.017 and 0.0087.
  const BreakRun coarse = run(pulled_pair(1e-5), 1000);
  const BreakRun fine = run(pulled_pair(5e-6), 2000);
  for (const BreakRun* r : {&coarse, &fine}) {
    ASSERT_GT(r->break_step, 0);
    EXPECT_EQ(r->end.broken_bonds, 1);
    // The stretch at the break is half the initial overlap: 1 % of r still in contact, to within
    // the step's advance (relative speed <= 1 m/s x dt <= 1e-5 m).
    EXPECT_NEAR(r->overlap_at_break, 0.01 * kRadius, 1e-5);
    // The booked energy is the Hertz energy at that overlap (the pair loop's own double; the
    // closed form here differs only by the last bits of the pow).
    EXPECT_NEAR(r->end.bond_break_contact_energy, hertz_energy(r->overlap_at_break),
                1e-12 * hertz_energy(r->overlap_at_break));
  }
  const double order = std::log2(std::fabs(coarse.closure) / std::fabs(fine.closure));
  std::printf("pulled: E_contact at break %.4e J (%.2e of E0); closure with the term %.3e (dt) "
              "%.3e (dt/2), order %.2f; without %.3e; break-step residual %.3e J (%.3e J)\n",
              fine.end.bond_break_contact_energy,
              fine.end.bond_break_contact_energy / fine.initial,
              coarse.closure, fine.closure, order, fine.closure_without, coarse.step_residual,
              fine.step_residual);
  // Left out, the balance misses by E_contact / E0 ~ 2e-2 (0.0026 J of 0.131 J): the case fails.
  EXPECT_GT(std::fabs(fine.closure_without), 1e-2);
  // Booked, what is left is velocity Verlet's error, whose largest part is the break step itself:
  // the force switches from bond to Hertz inside one step, an O(dt) error of at most
  // F_H x (relative speed) x dt / 2 = 13 N x 1 m/s x 1e-5 s / 2 = 6.5e-5 J at dt = 1e-5 s (5e-4
  // of E0). The break step's own residual is bounded by twice that estimate, the whole run's
  // closure by 1e-3 of E0 at dt (2x the estimate; measured 2.5e-4) and half that at dt/2, and it
  // must fall at least at first order when dt is halved (measured 0.98).
  for (const BreakRun* r : {&coarse, &fine}) {
    const double dt = r == &coarse ? 1e-5 : 5e-6;
    EXPECT_LT(std::fabs(r->step_residual), hertz_force(r->overlap_at_break) * 1.0 * dt);
    // Left out, the step's residual is the whole contact energy.
    EXPECT_GT(std::fabs(r->step_residual + r->end.bond_break_contact_energy),
              10.0 * std::fabs(r->step_residual));
  }
  EXPECT_LT(std::fabs(coarse.closure), 1e-3);
  EXPECT_LT(std::fabs(fine.closure), 5e-4);
  EXPECT_GT(order, 0.8);
}

TEST(BondBreakContactEnergy, PressedAndShearedPairClosesThroughABreakInCompression) {
  const double dt = 1e-5;
  const std::int64_t break_step = 40;  // 0.4 ms: the pair is ~1.6e-4 m = 0.3 % of r into contact
  double shear_strength = 0.0;
  {
    auto unbreakable = cpu(pressed_sheared_pair(dt, std::numeric_limits<double>::infinity()));
    unbreakable->advance(break_step);
    shear_strength = unbreakable->read_bonds()[0].shear_stress;
  }
  const Scene scene = pressed_sheared_pair(dt, shear_strength);
  const BreakRun r = run(scene, 1000);
  ASSERT_EQ(r.break_step, break_step);  // the shear stress grows monotonically until then
  ASSERT_GT(r.overlap_at_break, 0.0);
  EXPECT_EQ(r.end.broken_bonds, 1);
  // The friction and damping of the contact act after the break: the books must hold them.
  EXPECT_GT(r.end.normal_damping_work, 0.0);
  std::printf("pressed+sheared: overlap at break %.3e m, E_contact %.4e J (%.2e of E0 %.4e J), "
              "breakage %.4e J, friction %.4e J, normal damping %.4e J; closure %.3e, without "
              "%.3e; break-step residual %.3e J\n",
              r.overlap_at_break, r.end.bond_break_contact_energy,
              r.end.bond_break_contact_energy / r.initial, r.initial,
              r.end.bond_breakage_work, r.end.friction_work, r.end.normal_damping_work, r.closure,
              r.closure_without, r.step_residual);
  EXPECT_NEAR(r.end.bond_break_contact_energy, hertz_energy(r.overlap_at_break),
              1e-12 * hertz_energy(r.overlap_at_break));
  // Without the term the balance misses by E_contact (1.5e-3 of E0), the case fails.
  EXPECT_GT(std::fabs(r.closure_without), 1e-3);
  // With it: the break step's O(dt) error F_H x (normal speed) x dt / 2 = 2.1 N x 0.4 m/s x
  // 5e-6 s = 4e-6 J (5e-5 of E0; measured -4.8e-6 J in that step, closure -4.4e-5 at the end);
  // bound 2e-4 of E0, 4x the estimate, and the step's residual by twice the estimate.
  EXPECT_LT(std::fabs(r.closure), 2e-4);
  EXPECT_LT(std::fabs(r.step_residual), hertz_force(r.overlap_at_break) * 0.4 * dt);
}

TEST(BondBreakContactEnergy, ABondBreakingOutOfContactBooksNothing) {
  // Bonded touching, pulled apart: the bond breaks in tension with a gap, so no contact appears.
  ParallelBondSettings settings = unbreakable_bonds();
  settings.tensile_strength = 1e4;  // Pa: at a stretch of 1e-4 m (k_n = 1e8 Pa/m), ~10 steps
  Scene scene = bonded_chain(1, kRadius, bond_test_material(kYoungs, kPoisson, kDensity), settings, 1e-5);
  scene.particles.velocity[0] = {-0.5, 0.0, 0.0};
  scene.particles.velocity[1] = {0.5, 0.0, 0.0};
  auto backend = cpu(scene);
  backend->advance(200);
  const EnergyReport e = backend->energies();
  EXPECT_EQ(e.broken_bonds, 1);
  EXPECT_GT(e.bond_breakage_work, 0.0);
  EXPECT_EQ(e.bond_break_contact_energy, 0.0);
}

TEST(BondBreakContactEnergy, ContactInParallelBooksNothingAtTheBreak) {
  // With the contact acting beside the bond its energy was in the books all along: the break
  // hands over nothing new.
  Scene scene = pulled_pair(1e-5);
  scene.bonds.settings.contact_in_parallel = true;
  auto backend = cpu(scene);
  const EnergyReport e0 = backend->energies();
  backend->advance(1000);
  const EnergyReport e = backend->energies();
  EXPECT_EQ(e.broken_bonds, 1);
  EXPECT_EQ(e.bond_break_contact_energy, 0.0);
  // Reason for 2e-3: as in the pulled case (O(dt) of the break step, 8e-4 of E0 estimated).
  EXPECT_LT(std::fabs((balance(e) - balance(e0)) / e0.mechanical()), 2e-3);
}

}  // namespace
}  // namespace touchdown::verification

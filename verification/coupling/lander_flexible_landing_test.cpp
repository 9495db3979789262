/// The flexible level in the landing loop (coupling::lander_structures, coupling::LanderLanding at
/// `fidelity: flexible`; docs/landing.md, docs/theory/lander.md):
///
/// 1. the whole FEM model is split into structures on the bodies that carry them, every element in
///    exactly one, and the thirteen structures fall freely without strain;
/// 2. the flexible lander lands on four small soil patches with every structure in the loop: it
///    stays stable, the ledger (with the structures' strain, kinetic, damping and frame-work terms)
///    closes against the soil side, the structures store strain energy and their von Mises
///    stresses are finite;
/// 3. with the FEM's Young's modulus scaled up, the flexible landing approaches the
///    rigid_with_buffers one (the same bodies, joints and buffers): a convergence in the
///    structure's compliance.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "contact_test_support.hpp"
#include "four_patches_support.hpp"
#include "touchdown/coupling/lander_landing.hpp"
#include "touchdown/coupling/lander_structures.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/lander/lander_model.hpp"
#include "touchdown/regolith/bed_generator.hpp"

namespace touchdown::verification {
namespace {

/// 250 kg at 1 m/s with the weak 1/2 kN honeycomb, as coupling_lander_landing_test. `stiffening`
/// scales the FEM sections' Young's modulus only (the secondary struts' axial springs, part of
/// the multibody model shared with rigid_with_buffers, keep theirs).
lander::LanderModel patch_lander(lander::LanderFidelity fidelity, double stiffening = 1.0) {
  lander::LanderDescription d;
  d.fidelity = fidelity;
  d.total_mass = 250.0;
  d.clearance = patch_top(four_patches()) + 0.005;
  d.velocity = {0.0, 0.0, -1.0};
  d.buffer.stages = {{1.0e3, 0.05}, {2.0e3, 0.05}};
  lander::LanderModel model = lander::build_lander_model(d);
  for (auto& s : model.structure.model.shell_sections) s.material.youngs_modulus *= stiffening;
  for (auto& b : model.structure.model.beam_sections) b.material.youngs_modulus *= stiffening;
  return model;
}

TEST(LanderFlexibleLanding, EveryElementRidesOnOneBodyAndFallsWithoutStrain) {
  lander::LanderDescription d;
  d.fidelity = lander::LanderFidelity::flexible;
  d.clearance = 1.0;
  d.velocity = {0.0, 0.0, -1.0};
  const lander::LanderModel model = lander::build_lander_model(d);
  const coupling::LanderStructures s = coupling::lander_structures(model);
  ASSERT_EQ(s.structures.size(), 13u);
  // The builder's count at the default resolution (docs/theory/lander.md: 4052 against the
  // paper's 4084), every element in exactly one structure.
  EXPECT_EQ(model.structure.element_count(), 4052u);
  EXPECT_EQ(s.element_count(), model.structure.element_count());
  std::size_t shells = 0, beams = 0;
  for (std::size_t i = 0; i < s.structures.size(); ++i) {
    const coupling::FlexibleStructureDescription& st = s.structures[i];
    shells += st.model.shells.size();
    beams += st.model.beams.size();
    std::printf("structure %2zu %-40s body %2d: %4zu shells %3zu beams %4zu nodes, %3zu held\n", i,
                st.name.c_str(), st.body, st.model.shells.size(), st.model.beams.size(),
                st.model.nodes.size(), st.attached_nodes.size());
  }
  EXPECT_EQ(shells, model.structure.shell_elements);
  EXPECT_EQ(beams, model.structure.beam_elements);
  // Each structure on the body the multibody model gives its part.
  EXPECT_EQ(s.parts[4], coupling::LanderPart::cabin_skin);
  EXPECT_EQ(s.structures[4].body, 0);
  EXPECT_EQ(s.structures[4].model.shells.size(), model.structure.cabin_shells);
  // Twelve fittings of three nodes (the default geometry puts no two fittings on one triangle).
  EXPECT_EQ(s.structures[4].attached_nodes.size(), 36u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(s.structures[k].body, model.legs[k].footpad_body);
    EXPECT_EQ(s.structures[5 + k].body, model.legs[k].upper_body);
    EXPECT_EQ(s.structures[9 + k].body, model.legs[k].lower_body);
    EXPECT_EQ(s.structures[5 + k].attached_nodes.size(), 4u);  // hinge, lower end, two corners
    EXPECT_EQ(s.structures[9 + k].attached_nodes.size(), 2u);  // both ends
    EXPECT_EQ(s.legs[5 + k], static_cast<int>(k));
  }
  // Free fall in zero-soil space: the body frames carry the rigid motion, the structures store
  // nothing (round-off of the back-substitutions).
  Scene far;
  far.materials = {paper_soil(), paper_steel()};
  far.gravity = {0.0, 0.0, -1.63};
  far.time.step = 5e-5;
  far.particles.add({0.0, 0.0, -5.0}, 0.02, 0);
  BackendOptions serial;
  serial.threads = 1;
  coupling::LanderLanding landing(far, model, 1, BackendKind::cpu, serial);
  ASSERT_EQ(landing.structure_count(), 13u);  // 4 dishes, the cabin skin, 4 upper legs, 4 lower cylinders
  double strain = 0.0, soil_share = 0.0;
  for (int n = 0; n < 100; ++n) {
    landing.advance(1);
    strain = std::max(strain, landing.last().energies.structure_strain);
    soil_share = std::max(soil_share, std::fabs(landing.last().energies.soil_share));
  }
  std::printf("free fall, 100 steps: largest strain %.3e J, largest |E4| %.3e J of E0 %.1f J\n",
              strain, soil_share, landing.last().energies.initial);
  EXPECT_LT(strain, 1e-12);
  EXPECT_LT(soil_share, 1e-9 * landing.last().energies.initial);
  // The accessors for output: node positions, triangles/segments and one stress per element.
  for (std::size_t i = 0; i < landing.structure_count(); ++i) {
    const auto tri = landing.structure_triangles(i);
    const auto seg = landing.structure_segments(i);
    EXPECT_EQ(landing.structure_von_mises(i).size(), tri.size() + seg.size());
    EXPECT_EQ(landing.structure_node_positions(i).size(), s.structures[i].model.nodes.size());
  }
}

struct FlexibleRun {
  coupling::LandingSummary summary;
  coupling::LandingSample last;
  double max_structure_strain = 0.0;
  double max_von_mises = 0.0;
  bool stresses_finite = true;
  double seconds = 0.0;
  std::int64_t steps = 0;
  std::vector<double> cabin_vz;  // per step
};

FlexibleRun land(const lander::LanderModel& model, double duration, int threads = 1) {
  const Scene& soil = four_patches();
  BackendOptions serial;
  serial.threads = threads;
  coupling::LanderLanding landing(soil, model, 1, BackendKind::cpu, serial);
  FlexibleRun run;
  // Whole long steps (lander.multi_rate_steps DEM steps each), sampled after each.
  const std::int64_t k = std::max(1, model.description.multi_rate_steps);
  run.steps = static_cast<std::int64_t>(duration / soil.time.step) / k * k;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t n = 0; n < run.steps; n += k) {
    landing.advance(k);
    run.cabin_vz.push_back(landing.last().cabin_velocity.z);
    run.max_structure_strain =
        std::max(run.max_structure_strain, landing.last().energies.structure_strain);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t s = 0; s < landing.structure_count(); ++s) {
    for (double v : landing.structure_von_mises(s)) {
      run.stresses_finite = run.stresses_finite && std::isfinite(v);
      run.max_von_mises = std::max(run.max_von_mises, v);
    }
  }
  run.summary = landing.summary();
  run.last = landing.last();
  return run;
}

TEST(LanderFlexibleLanding, FlexibleLanderLandsStablyAndItsLedgerCloses) {
  const double duration = 0.06;
  const FlexibleRun r = land(patch_lander(lander::LanderFidelity::flexible), duration);
  const coupling::LandingEnergies& a = r.summary.ledger;
  const coupling::LandingEnergies& e = r.last.energies;
  std::printf("flexible on four patches, %lld steps of %.3e s: %.2f ms per step; first contact "
              "%.4f s; peak total force %.0f N; strokes %.4f m; ledger at t = %.4f s: E1 %.4f "
              "(FEM %.3e), E2 %.3f, E3 %.3f, E4 %.3f J, measured %.3f, closure %.2e; end: FEM "
              "strain %.3e, kinetic %.3e, frame work %.3e J, E4 %.3f, closure %.2e; largest "
              "coupled closure %.2e; von Mises up to %.3e Pa\n",
              static_cast<long long>(r.steps), four_patches().time.step,
              1e3 * r.seconds / static_cast<double>(r.steps), r.summary.first_contact_time,
              r.summary.peak_total_force, r.summary.max_buffer_stroke[0], a.time, a.strain,
              a.structure_strain, a.lander_mechanical, a.buffer_absorbed, a.soil_share,
              a.soil_measured, a.closure_error(), e.structure_strain, e.structure_kinetic,
              e.structure_frame_work, e.soil_share, e.closure_error(), r.summary.max_closure_error,
              r.max_von_mises);
  EXPECT_GE(r.summary.first_contact_time, 0.0);
  EXPECT_GT(r.summary.peak_total_force, 0.0);
  EXPECT_GT(r.max_structure_strain, 0.0);
  EXPECT_TRUE(r.stresses_finite);
  EXPECT_GT(r.max_von_mises, 0.0);
  EXPECT_EQ(r.summary.ledger_instant, coupling::LedgerInstant::max_strain_energy);
  // The ledger against the soil side. Its terms are booked exactly for the trapezoidal rule
  // (strain, relative kinetic energy, frame work, damping), so what is left is the coupling's
  // O(dt^2) interaction mismatch at this 0.2 Rayleigh step, as for the buffered lander on these
  // patches (coupling_lander_landing_test bounds it by 1e-3, the pad tests measure 3e-4 at this
  // step). Measured: ledger -3.6e-4 of E0 with the implicit exchange, -5.6e-4 with the explicit
  // one; the coupled loop's own closure 6e-5 / 1.0e-4 (its denominator includes the soil's
  // energy). 1e-3 bounds both with the same margin as the buffered test, and is tight enough to
  // catch a mis-booked structure term: the frame work is 3.1e-2 of E0 here, the structures'
  // relative kinetic energy 2.4e-2, their strain 0.9e-2.
  EXPECT_LT(std::fabs(e.closure_error()), 1e-3);
  EXPECT_LT(r.summary.max_closure_error, 1e-3);
}

/// Two runs that must agree bit for bit (the cabin's velocity at every sample, the structures'
/// largest strain and stress), with the dishes loaded.
void expect_same_bits(const FlexibleRun& one, const FlexibleRun& other) {
  ASSERT_EQ(one.cabin_vz.size(), other.cabin_vz.size());
  for (std::size_t n = 0; n < one.cabin_vz.size(); ++n) {
    ASSERT_EQ(one.cabin_vz[n], other.cabin_vz[n]) << "sample " << n;
  }
  EXPECT_EQ(one.max_structure_strain, other.max_structure_strain);
  EXPECT_EQ(one.max_von_mises, other.max_von_mises);
  EXPECT_GT(one.max_structure_strain, 0.0);  // the dishes were loaded
}

TEST(LanderFlexibleLanding, StructureSolvesGiveTheSameBitsOnAnyThreadCount) {
  // The 13 structures are solved in parallel (one per thread) and the soil's CPU reference is
  // deterministic for any thread count: a landing through the first contacts must not change a
  // bit between 1 and 3 threads.
  const lander::LanderModel model = patch_lander(lander::LanderFidelity::flexible);
  expect_same_bits(land(model, 0.02, 1), land(model, 0.02, 3));
}

TEST(LanderFlexibleLanding, DishesAtTheSoilStepGiveTheSameBitsOnAnyThreadCount) {
  // At multi_rate_steps > 1 the dishes step at every DEM step inside the long step, one per
  // thread (CouplingOptions::mesh_structures_at_soil_step): still independent, so 1 and 3
  // threads must give the same bits.
  lander::LanderModel model = patch_lander(lander::LanderFidelity::flexible);
  model.description.multi_rate_steps = 4;
  expect_same_bits(land(model, 0.03, 1), land(model, 0.03, 3));
}

/// Largest |v_z(flexible) - v_z(buffered)| of the cabin over the run, per step.
double cabin_velocity_difference(const FlexibleRun& a, const FlexibleRun& b) {
  double d = 0.0;
  for (std::size_t n = 0; n < std::min(a.cabin_vz.size(), b.cabin_vz.size()); ++n) {
    d = std::max(d, std::fabs(a.cabin_vz[n] - b.cabin_vz[n]));
  }
  return d;
}

TEST(LanderFlexibleLanding, StiffenedFlexibleLanderApproachesTheBufferedOne) {
  const double duration = 0.06;
  const FlexibleRun buffered = land(patch_lander(lander::LanderFidelity::rigid_with_buffers), duration);
  const double change = std::fabs(buffered.cabin_vz.back() - buffered.cabin_vz.front());
  std::vector<double> differences;
  for (const double stiffening : {1.0, 10.0, 100.0, 1000.0}) {
    const FlexibleRun flexible = land(patch_lander(lander::LanderFidelity::flexible, stiffening), duration);
    differences.push_back(cabin_velocity_difference(flexible, buffered));
    std::printf("E x %6.0f: largest cabin v_z difference %.3e m/s (of the buffered run's change "
                "%.3e m/s), peak total force %.1f N (buffered %.1f N), largest FEM strain %.3e J\n",
                stiffening, differences.back(), change, flexible.summary.peak_total_force,
                buffered.summary.peak_total_force, flexible.max_structure_strain);
  }
  std::printf("buffered: ledger closure at the end %.2e\n", buffered.last.energies.closure_error());
  // Only the dishes touch the soil and the other structures do not load their bodies (one-way
  // inertia), so the difference from the buffered run is the dishes' deflection, proportional to
  // their compliance 1/E: first order, a factor 10 per decade of stiffening. Measured: implicit
  // exchange (the default) 8.71e-4, 6.82e-5, 1.06e-5, 1.28e-6 m/s (ratios 12.8, 6.4, 8.3);
  // explicit 9.98e-4, 6.74e-5, 1.06e-5, 1.29e-6 (14.8, 6.4, 8.2): the soil's contact events
  // respond to the small changes unevenly. A factor 3 per decade separates first order
  // from no convergence (ratio 1) with that scatter; at E x 1000 the difference must be below
  // 1e-4 of the cabin's velocity change (measured 8e-6).
  for (std::size_t i = 0; i + 1 < differences.size(); ++i) {
    EXPECT_LT(differences[i + 1], differences[i] / 3.0) << "decade " << i;
  }
  EXPECT_LT(differences.back(), 1e-4 * change);
  EXPECT_GT(differences.front(), 0.0);  // the flexible dishes do change the landing
}

/// The buffered landing on the patches with the multibody system stepping once per k DEM steps
/// (lander.multi_rate_steps): its peak total force and the cabin's velocity at 0.06 s.
struct MultiRateRun {
  double peak_total_force = 0.0;
  double final_cabin_vz = 0.0;
  double closure = 0.0;
};

MultiRateRun land_multi_rate(int k) {
  lander::LanderModel model = patch_lander(lander::LanderFidelity::rigid_with_buffers);
  model.description.multi_rate_steps = k;
  const Scene& soil = four_patches();
  BackendOptions serial;
  serial.threads = 1;
  coupling::LanderLanding landing(soil, model, 1, BackendKind::cpu, serial);
  const std::int64_t steps = 512;  // 0.06 s at this step, a multiple of every k below
  landing.advance(steps);
  if (k > 1) {
    EXPECT_THROW(landing.advance(k + 1), std::invalid_argument) << "k = " << k;
  }
  return {landing.summary().peak_total_force, landing.last().cabin_velocity.z,
          landing.last().energies.closure_error()};
}

TEST(LanderMultiRateLanding, MultiRateLandingConvergesToTheSingleRateOne) {
  const MultiRateRun single = land_multi_rate(1);
  std::vector<double> force_error, velocity_error;
  for (const int k : {2, 4}) {
    const MultiRateRun r = land_multi_rate(k);
    force_error.push_back(std::fabs(r.peak_total_force - single.peak_total_force) /
                          single.peak_total_force);
    velocity_error.push_back(std::fabs(r.final_cabin_vz - single.final_cabin_vz));
    std::printf("k = %d: peak total force %.2f N (single rate %.2f N, rel. diff. %.3e), cabin v_z "
                "at 0.06 s %.6f m/s (%.6f, diff. %.3e), closure %.2e\n",
                k, r.peak_total_force, single.peak_total_force, force_error.back(),
                r.final_cabin_vz, single.final_cabin_vz, velocity_error.back(), r.closure);
  }
  // Measured: peak force 7.6e-4 / 1.6e-3 (k = 2 / 4: first order, the peak is also sampled only
  // once per multibody step), cabin velocity 1.6e-5 / 7.7e-5 m/s (ratio 4.7: second order, as the
  // multi-rate study of docs/verification/coupling.md). Bounds: both errors grow with k (a factor
  // 1.5 leaves room for the scatter of the soil's contact events), the velocity error by more
  // than 3 (second order gives 4, first order 2), and at k = 2 the force is within 2e-3 (2.6x the
  // measured value) and the velocity within 1e-4 of its 0.85 m/s.
  EXPECT_GT(force_error[1], 1.5 * force_error[0]);
  EXPECT_GT(velocity_error[1], 3.0 * velocity_error[0]);
  EXPECT_LT(force_error[0], 2e-3);
  EXPECT_LT(velocity_error[0], 1e-4 * std::fabs(single.final_cabin_vz));
  // k = 8 takes the multibody step (0.93 ms) past the engaged honeycomb's stable step (0.85 ms):
  // the run must stop at once, naming the buffer, not integrate an unstable spring.
  try {
    land_multi_rate(8);
    ADD_FAILURE() << "k = 8 ran past the buffer's stable step";
  } catch (const SimulationBlowUpError& e) {
    EXPECT_NE(std::string(e.what()).find("leg 1 buffer"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace touchdown::verification

namespace touchdown::verification {
namespace {

TEST(LanderMultiRateLanding, FlexibleLandingLedgerClosesAtFourAndEightDemStepsPerLongStep) {
  // The flexible lander (every structure in the loop) on the patches with the multibody system and
  // the structures once per k DEM steps. The patches' DEM step is halved (5.8e-5 s, the paper
  // scene's) so that k = 8 (h = 4.6e-4 s) stays inside the engaged honeycomb's stable step
  // (8.5e-4 s). The ledger bound is the single-rate test's 1e-3 (the coupling's interaction
  // mismatch; measured here at 0.0599 s: -4.6e-4 at k = 4, -5.5e-4 at k = 8, the coupled
  // closure up to 1.0e-4; k = 1 at this step -2.2e-4, docs/verification/coupling.md "Multi-rate
  // at the flexible level"; since the dishes step at the DEM step inside the long step,
  // CouplingOptions::mesh_structures_at_soil_step: -2.7e-4 and -3.7e-4, the coupled closure up
  // to 4.7e-5 and 6.6e-5). These light spheres
  // (R = 20-24 mm) hardly damp the dishes, so this case does not separate the fixed path of the
  // dishes' meshes from the old one; coupling_multi_rate_test's footpad on the paper bed's heavy
  // spheres does.
  for (const int k : {4, 8}) {
    lander::LanderModel model = patch_lander(lander::LanderFidelity::flexible);
    model.description.multi_rate_steps = k;
    Scene soil = four_patches();
    soil.time.step *= 0.5;
    BackendOptions serial;
    serial.threads = 1;
    coupling::LanderLanding landing(soil, model, 1, BackendKind::cpu, serial);
    const std::int64_t steps = static_cast<std::int64_t>(0.06 / soil.time.step) / 8 * 8;
    landing.advance(steps);
    const coupling::LandingEnergies& e = landing.last().energies;
    std::printf("flexible, k = %d: peak total force %.1f N, ledger closure at %.4f s %.3e, largest "
                "coupled closure %.3e, FEM strain at the ledger instant %.3e J\n",
                k, landing.summary().peak_total_force, e.time, e.closure_error(),
                landing.summary().max_closure_error, landing.summary().ledger.structure_strain);
    EXPECT_GT(landing.summary().peak_total_force, 0.0) << "k = " << k;
    EXPECT_GT(landing.summary().ledger.structure_strain, 0.0) << "k = " << k;
    EXPECT_LT(std::fabs(e.closure_error()), 1e-3) << "k = " << k;
    EXPECT_LT(landing.summary().max_closure_error, 1e-3) << "k = " << k;
  }
}

}  // namespace
}  // namespace touchdown::verification

/// The triaxial test of bonded samples (docs/verification/soil_calibration.md, "Bonded samples"):
/// parallel bonds made by the landing beds' rule after consolidation (or before it), the energy
/// books closed with the bonds' energy and breakage in them, a peak strength at low confinement
/// that rises with the bond strength (it fails if the bonds were not made or carried nothing),
/// and bad bond input refused with its key. Small samples at a faster rate than the calibration.

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "touchdown/errors.hpp"
#include "touchdown/regolith/triaxial_test.hpp"

namespace touchdown::regolith {
namespace {

/// The paper's soil (Table 1) at 5 kPa, 400 spheres, I = 2e-3, 6 % strain: a bonded sample's
/// peak comes within 1-3 % strain, an unbonded one's later (its value at 6 % is a lower bound).
TriaxialSpec small_sample(double tensile_strength) {
  TriaxialSpec spec;
  spec.soil.youngs_modulus = 48.8e6;
  spec.soil.poisson_ratio = 0.3;
  spec.soil.density = 1370.0;
  spec.soil.restitution = 0.35;
  spec.soil.friction = 0.44;
  spec.sizes = {0.0405, 0.0495};
  spec.particle_count = 400;
  spec.confining_stress = 5e3;
  spec.inertial_number = 2e-3;
  spec.final_axial_strain = 0.06;
  spec.critical_state_from = 0.04;
  spec.critical_state_to = 0.06;
  spec.record_strain = 0.005;
  spec.hold_time = 0.02;
  spec.seed = 1;
  spec.options.threads = 1;
  if (tensile_strength > 0.0) {
    spec.bonding.enabled = true;
    spec.bonding.settings.tensile_strength = tensile_strength;
    spec.bonding.settings.shear_strength = 0.25 * tensile_strength;  // Table 1's 1.2 : 0.3 MPa
  }
  return spec;
}

// Bond tensile strengths of the strength test (shear a quarter of it) and the margins. Measured
// with this spec (seed 1, 16:26 UTC): peak deviator 5.21 kPa unbonded, 13.68 kPa at 100 kPa and
// 47.7 kPa at 300 kPa, ratios 2.6 and 3.5. Bonds weaker than ~30 kPa mostly break while they take
// the contacts' load over after the bonding (the bond replaces the contact; 8 kPa: 847 of 873
// before the shear) and give no strength (q 4.2-5.0 kPa). Bounds 1.5 and 2: below the measured
// ratios by more than the ~10 % seed scatter of a 400-sphere peak; a sample without bonds, or
// with bonds that carry nothing, has ratio ~1 and fails both.
constexpr double kWeak = 100e3;
constexpr double kStrong = 300e3;
constexpr double kWeakGain = 1.5;
constexpr double kStrongGain = 2.0;

/// Each sample is run once for the whole file.
const TriaxialResult& run(double tensile_strength, bool before = false) {
  static std::map<std::pair<double, bool>, TriaxialResult> cache;
  const auto key = std::make_pair(tensile_strength, before);
  auto it = cache.find(key);
  if (it == cache.end()) {
    TriaxialSpec spec = small_sample(tensile_strength);
    if (before) spec.bonding.stage = TriaxialBondStage::before_consolidation;
    it = cache.emplace(key, triaxial_test(spec)).first;
    const TriaxialResult& r = it->second;
    fmt::print("tensile {:.4g} kPa{}: q_peak {:.3f} kPa at {:.3f} (s3 {:.3f} kPa), phi_peak {:.2f} deg, "
               "bonds {} ({:.2f} per sphere), broken {} before the shear, {} in it by the peak, {} in all; breakage work "
               "{:.4g} J, bond energy at the end {:.4g} J, contact energy removed at bonding {:.4g} J, "
               "ledger closure {:+.2e}, hold drift {:+.2e}, {} steps, {:.1f} s\n",
               tensile_strength / 1e3, before ? " (bonded before consolidation)" : "",
               (r.peak_deviator.sigma_1 - r.peak_deviator.sigma_3) / 1e3, r.peak_deviator.axial_strain,
               r.peak_deviator.sigma_3 / 1e3, r.peak_friction_angle_degrees, r.bonds_created,
               r.bonds_per_sphere, r.bonds_broken_before_shear, r.bonds_broken_at_peak, r.bonds_broken,
               r.bond_breakage_work,
               r.bond_elastic_end, r.bonding_contact_energy_removed, r.ledger_closure,
               (r.hold_stress_end - r.hold_stress_start) / 5e3, r.steps, r.wall_seconds);
  }
  return it->second;
}

double peak_deviator(const TriaxialResult& r) { return r.peak_deviator.sigma_1 - r.peak_deviator.sigma_3; }

TEST(BondedTriaxial, PeakStrengthAtLowConfinementRisesWithBondStrength) {
  const TriaxialResult& none = run(0.0);
  const TriaxialResult& weak = run(kWeak);
  const TriaxialResult& strong = run(kStrong);
  EXPECT_EQ(none.bonds_created, 0);
  // The landing rule bonds every contact of the consolidated sample and the pairs within 2 % of
  // the mean radius: more bonds per sphere than the sample's ~4-5 load-bearing contacts.
  EXPECT_GT(weak.bonds_per_sphere, 4.0);
  EXPECT_LT(weak.bonds_per_sphere, 9.0);
  EXPECT_EQ(weak.bonds_created, strong.bonds_created);  // the same sample, the same rule
  // Bonds that carry load break in the shear; the weak ones more than the strong ones.
  EXPECT_GT(weak.bonds_broken, 0);
  EXPECT_GT(weak.bonds_broken, strong.bonds_broken);
  EXPECT_GT(weak.bond_breakage_work, 0.0);
  // The strength: see kWeak / kStrong for the measured values and the margins.
  EXPECT_GT(peak_deviator(weak), kWeakGain * peak_deviator(none));
  EXPECT_GT(peak_deviator(strong), kStrongGain * peak_deviator(weak));
}

TEST(BondedTriaxial, WeakBondsBreakWhileTakingOverTheContactsLoad) {
  // A bond replaces its contact unstressed, so after the bonding it must take over the contact's
  // load, tangential part included (docs/verification/soil_calibration.md 10.2): at 5 kPa the
  // contacts' friction forces over the bond area are up to ~3.5 kPa of shear stress, far above
  // a 2 kPa shear strength (8 kPa tensile). Measured: 847 of 873 break before the shear starts.
  // More than half is the bound: strong bonds (100 kPa) lose 1 there (the print of the strength
  // test), so a sample whose bonds were not loaded, or a count that missed the re-consolidation,
  // fails it.
  const TriaxialResult& weak = run(8e3);
  EXPECT_GT(weak.bonds_broken_before_shear, weak.bonds_created / 2);
  EXPECT_LT(run(kWeak).bonds_broken_before_shear, run(kWeak).bonds_created / 10);
}

TEST(BondedTriaxial, LedgerClosesWithBondEnergyAndBreakage) {
  for (const TriaxialResult* r : {&run(kWeak), &run(kWeak, true)}) {
    // The books of the two stages (before bonding, bonded), each on its own backend, summed:
    // tolerance as the unbonded test's (5e-3 of the dissipation, second-order quadrature;
    // measured in the print above).
    EXPECT_LT(std::fabs(r->ledger_closure), 5e-3);
    EXPECT_GT(r->bond_breakage_work, 0.0);
    EXPECT_GT(r->bond_elastic_end, 0.0);
  }
  // Bonded after consolidation, the loaded contacts' elastic energy leaves with them (the new
  // bonds start unstressed): positive and reported.
  EXPECT_GT(run(kWeak).bonding_contact_energy_removed, 0.0);
}

std::string refusal(const TriaxialSpec& spec) {
  try {
    triaxial_test(spec);
  } catch (const InvalidSceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(BondedTriaxial, BadBondInputIsRefusedWithTheKeyNamed) {
  const TriaxialSpec good = small_sample(4e3);
  std::vector<std::pair<const char*, TriaxialSpec>> cases;
  const auto with = [&](const char* key, auto change) {
    TriaxialSpec s = good;
    change(s);
    cases.emplace_back(key, s);
  };
  with("bonding.settings.tensile_strength", [](TriaxialSpec& s) { s.bonding.settings.tensile_strength = 0.0; });
  with("bonding.settings.tensile_strength", [](TriaxialSpec& s) { s.bonding.settings.tensile_strength = std::nan(""); });
  with("bonding.settings.shear_strength", [](TriaxialSpec& s) { s.bonding.settings.shear_strength = -1.0; });
  with("bonding.settings.radius_multiplier", [](TriaxialSpec& s) { s.bonding.settings.radius_multiplier = 0.0; });
  with("bonding.settings.creation_gap_tolerance",
       [](TriaxialSpec& s) { s.bonding.settings.creation_gap_tolerance = -0.01; });
  with("bonding.settings.youngs_modulus", [](TriaxialSpec& s) { s.bonding.settings.youngs_modulus = -1.0; });
  with("bonding.settings.poisson_ratio", [](TriaxialSpec& s) { s.bonding.settings.poisson_ratio = 0.7; });
  with("bonding.settings.normal_stiffness_per_area",
       [](TriaxialSpec& s) { s.bonding.settings.normal_stiffness_per_area = 0.0; });
  with("bonding.time_step_fraction", [](TriaxialSpec& s) { s.bonding.time_step_fraction = 0.8; });
  for (const auto& [key, spec] : cases) {
    const std::string message = refusal(spec);
    EXPECT_NE(message.find(key), std::string::npos) << key << ": " << message;
  }
  // Unbonded, the bond settings are not read.
  TriaxialSpec off = good;
  off.bonding.enabled = false;
  off.bonding.settings.tensile_strength = -1.0;
  off.particle_count = 10;  // refused for its own reason, not the bond's
  EXPECT_NE(refusal(off).find("particle_count"), std::string::npos);
}

}  // namespace
}  // namespace touchdown::regolith

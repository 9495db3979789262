/// The servo-controlled triaxial test (docs/verification/soil_calibration.md): its stress measure
/// agrees with the Love-Weber average stress of the contacts, frictionless spheres shear at a
/// small friction angle, the angle rises with rolling resistance, and bad input is refused with
/// the key named. Small samples (a few hundred spheres, ~7 diameters wide) at a faster rate than
/// the calibration, so that each case takes seconds; the calibration itself is the
/// touchdown_triaxial sweep on the docs page.

#include <cmath>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "touchdown/contact/hertz_mindlin.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/regolith/triaxial_test.hpp"

namespace touchdown::regolith {
namespace {

/// The paper's soil (Table 1) with the given sliding and rolling friction, a small sample.
TriaxialSpec small_sample(double friction, double rolling, std::uint64_t seed) {
  TriaxialSpec spec;
  spec.soil.youngs_modulus = 48.8e6;
  spec.soil.poisson_ratio = 0.3;
  spec.soil.density = 1370.0;
  spec.soil.restitution = 0.35;
  spec.soil.friction = friction;
  spec.soil.rolling_friction = rolling;
  spec.sizes = {0.0405, 0.0495};
  spec.particle_count = 400;
  spec.confining_stress = 100e3;
  spec.inertial_number = 2e-3;
  spec.final_axial_strain = 0.12;
  spec.critical_state_from = 0.08;
  spec.critical_state_to = 0.12;
  spec.record_strain = 0.005;
  spec.hold_time = 0.02;
  spec.seed = seed;
  spec.options.threads = 1;
  return spec;
}

struct StressDiagonal {
  double love_weber[3] = {0.0, 0.0, 0.0};  ///< (1/V) sum over contacts, compression > 0, Pa
  double inertial[3] = {0.0, 0.0, 0.0};    ///< (1/V) sum_p x_p (m a)_p, Pa
  double boundary[3] = {0.0, 0.0, 0.0};    ///< (1/V) (X+ F+ - X- F-) from the plane forces, Pa
  double plane[3] = {0.0, 0.0, 0.0};       ///< the test's measure: mean of the two faces, Pa
};

/// Love-Weber average stress (compression > 0) of a frictionless, rolling-free sample at its last
/// step: the contact forces are the Hertz spring plus the normal damping, recomputed from the
/// positions with the contact law's formulas and with the velocities the step used (the
/// half-step velocities v - (dt/2) F/m of velocity Verlet, and the planes' speeds). A sphere-
/// sphere contact contributes F |l| n n (l the branch vector); a sphere-plane contact F g n n,
/// g = r - delta the distance from the centre to the plane along n. With the contact points so
/// placed, sum_p x_p (m a)_p = V (love_weber - boundary) exactly (the virial identity): the
/// stress of the contacts inside the sample and the plane forces are one measure, up to the
/// sample's inertia.
StressDiagonal stresses(const TriaxialResult& r) {
  const Scene& scene = r.scene;
  const ParticleArrays& p = r.final_state.particles;
  const PairProperties soil = make_pair_properties(scene.materials[0], scene.materials[0], nullptr);
  const PairProperties wall =
      make_pair_properties(scene.materials[0], scene.materials[1], &scene.pair_overrides[0]);
  const std::size_t count = p.size();
  std::vector<double> mass(count);
  std::vector<Vec3> velocity(count);
  for (std::size_t i = 0; i < count; ++i) {
    mass[i] = scene.materials[0].density * (4.0 / 3.0) * M_PI * std::pow(p.radius[i], 3);
    velocity[i] = p.velocity[i] - (0.5 * r.time_step / mass[i]) * r.final_state.force[i];
  }
  const auto normal_force = [](const PairProperties& pp, double overlap, double r_eff,
                               double m_eff, double approach) {
    const double s_n = 2.0 * pp.effective_youngs_modulus * std::sqrt(r_eff * overlap);
    const double spring = (2.0 / 3.0) * s_n * overlap;
    const double gamma = -kHertzDampingFactor * pp.damping_ratio_beta * std::sqrt(s_n * m_eff);
    return spring + gamma * approach;
  };
  StressDiagonal out;
  const double lower[3] = {r.final_lower.x, r.final_lower.y, r.final_lower.z};
  const double upper[3] = {r.final_upper.x, r.final_upper.y, r.final_upper.z};
  const double volume = (upper[0] - lower[0]) * (upper[1] - lower[1]) * (upper[2] - lower[2]);
  const auto add = [&](double f, Vec3 n, double arm) {
    out.love_weber[0] += f * arm * n.x * n.x / volume;
    out.love_weber[1] += f * arm * n.y * n.y / volume;
    out.love_weber[2] += f * arm * n.z * n.z / volume;
  };
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t j = i + 1; j < count; ++j) {
      const Vec3 l = p.position[j] - p.position[i];
      const double distance = norm(l);
      const double overlap = p.radius[i] + p.radius[j] - distance;
      if (!(overlap > 0.0)) continue;
      const Vec3 n = l / distance;
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      const double m_eff = mass[i] * mass[j] / (mass[i] + mass[j]);
      add(normal_force(soil, overlap, r_eff, m_eff, dot(velocity[i] - velocity[j], n)), n,
          distance);
    }
    const double x[3] = {p.position[i].x, p.position[i].y, p.position[i].z};
    const double v[3] = {velocity[i].x, velocity[i].y, velocity[i].z};
    for (int a = 0; a < 3; ++a) {
      for (int side = 0; side < 2; ++side) {
        const std::size_t k = static_cast<std::size_t>(2 * a + side);
        const double gap = side == 0 ? x[a] - lower[a] : upper[a] - x[a];
        const double overlap = p.radius[i] - gap;
        if (!(overlap > 0.0)) continue;
        const double towards_wall = side == 0 ? -1.0 : 1.0;  // n from the centre into the wall
        const Vec3 n{a == 0 ? towards_wall : 0.0, a == 1 ? towards_wall : 0.0,
                     a == 2 ? towards_wall : 0.0};
        const double approach = towards_wall * (v[a] - r.final_plane_speed[k]);
        add(normal_force(wall, overlap, p.radius[i], mass[i], approach), n, gap);
      }
      out.inertial[a] += x[a] * (a == 0 ? r.final_state.force[i].x
                                        : (a == 1 ? r.final_state.force[i].y
                                                  : r.final_state.force[i].z)) /
                         volume;
    }
  }
  for (int a = 0; a < 3; ++a) {
    const double length = upper[a] - lower[a];
    const double area = volume / length;
    const double low = r.final_plane_stress[static_cast<std::size_t>(2 * a)];
    const double high = r.final_plane_stress[static_cast<std::size_t>(2 * a + 1)];
    out.boundary[a] = (upper[a] * high - lower[a] * low) * area / volume;
    out.plane[a] = 0.5 * (low + high);
  }
  return out;
}

TEST(TriaxialTest, PlaneStressesAgreeWithTheLoveWeberStressOfTheContacts) {
  // Frictionless and rolling-free, so that every contact force follows from the positions and
  // velocities; 3 % axial strain into shearing (the lid moving, the sides servo-controlled).
  TriaxialSpec spec = small_sample(0.0, 0.0, 1);
  spec.final_axial_strain = 0.03;
  spec.critical_state_from = 0.0;
  spec.critical_state_to = 0.03;
  const TriaxialResult r = triaxial_test(spec);
  const StressDiagonal s = stresses(r);
  for (int a = 0; a < 3; ++a) {
    const double identity = (s.love_weber[a] - s.inertial[a] - s.boundary[a]) / s.plane[a];
    const double measure = (s.love_weber[a] - s.plane[a]) / s.plane[a];
    fmt::print("axis {}: planes {:.6g} Pa, Love-Weber {:.6g} Pa ({:+.2e}), inertial term {:+.2e}, "
               "virial identity residual {:+.2e}\n",
               "xyz"[a], s.plane[a], s.love_weber[a], measure, s.inertial[a] / s.plane[a], identity);
    // The identity is exact algebra on the forces of one step; what is left is round-off of
    // sums of ~2000 terms of ~1e5 Pa cancelling to the inertial term (measured <= 1.3e-12):
    // 1e-9 fails on any wrong sign, area, face or force reading (each an error of > 1e-3).
    EXPECT_NEAR(identity, 0.0, 1e-9);
    // The measure itself: the plane stress differs from the contacts' stress by the inertial
    // term and the face imbalance (the two faces' forces differ by the sample's momentum change),
    // both set by the inertial number (I = 2e-3 here): measured 0.01-0.03 % (0.02-0.12 % with
    // servo gain 0.25); 0.5 % is four times the largest of either, and far below the 2-6 % of the
    // stress ratio (s1 - s3)/(s1 + s3) that one
    // degree of friction angle is between 45 and 17 degrees.
    EXPECT_NEAR(measure, 0.0, 0.005);
  }
}

TEST(TriaxialTest, FrictionlessSpheresShearAtASmallFrictionAngle) {
  // Frictionless spheres (mu = 0, mu_r = 0) have a small but non-zero macroscopic friction from
  // the packing's geometry alone: sin(phi) ~ 0.1, phi ~ 5-8 deg (Peyneau & Roux, Phys. Rev. E 78,
  // 011307, 2008; Azema et al. 2013). Measured with this spec over seeds 1-4: peak 8.1, 8.7, 8.7,
  // 8.6 deg, critical (8-12 % strain) 6.3, 7.8, 7.6, 7.6 deg (servo gain 0.25: peak 7.1-9.1,
  // critical 5.6-7.6). Bounds: peak below 12 deg and critical below 10 deg (about 3 standard
  // deviations of the seeds, over both gains, above their largest value), and both above 3 deg
  // (a sample with no shear strength at all, or a stress sign error,
  // fails it); frictional spheres (mu = 0.44) measure 17-20 deg, far outside.
  const TriaxialResult r = triaxial_test(small_sample(0.0, 0.0, 1));
  fmt::print("frictionless: phi_peak {:.2f} deg at {:.3f}, phi_cs {:.2f} +- {:.2f} deg, n0 {:.3f}, "
             "Z0 {:.2f}, {} steps\n",
             r.peak_friction_angle_degrees, r.peak_axial_strain, r.critical_friction_angle_degrees,
             r.critical_friction_angle_spread_degrees, r.initial_porosity, r.initial_coordination,
             r.steps);
  EXPECT_LT(r.peak_friction_angle_degrees, 12.0);
  EXPECT_GT(r.peak_friction_angle_degrees, 3.0);
  EXPECT_LT(r.critical_friction_angle_degrees, 10.0);
  EXPECT_GT(r.critical_friction_angle_degrees, 3.0);
  // Frictionless spheres jam isostatic: Z = 2 d = 6 contacts per sphere (rattlers included
  // and the soft contacts at 100 kPa add a few: measured 6.37-6.46 over the seeds). 5.5-7.5
  // separates them from frictional packings (Z 4.2-5.5 here).
  EXPECT_GT(r.initial_coordination, 5.5);
  EXPECT_LT(r.initial_coordination, 7.5);
}

TEST(TriaxialTest, LedgerClosesWithRollingResistance) {
  // With rolling resistance (mu_r = 0.1) the energy books of the whole test (consolidation, hold,
  // shear; planes changing speed every step) close: measured (E + D - W - E0) / D = -1.35e-3 at
  // 100 kPa (-1.9e-4 at 25 kPa; the O(dt^2) quadrature of velocity Verlet, docs/theory/dem.md);
  // 5e-3 is about four times the larger. The sliding work is the books' remainder
  // (EnergyReport::friction_work), so what this checks is the booking of the normal springs and
  // dampers, the rolling torques and the planes' work. It comes out negative with the
  // constant-torque rolling law (-2.3e4 J here against +636 J without rolling resistance): the
  // tangential forces and rolling torques together feed the spheres energy
  // (docs/verification/soil_calibration.md, "Finding"); the closing books say that this is the
  // discrete dynamics, not a booking error.
  const TriaxialResult r = triaxial_test(small_sample(0.44, 0.1, 1));
  fmt::print("mu_r 0.1: ledger closure {:+.2e}, rolling work {:.4g} J, sliding work {:.4g} J, "
             "phi_peak {:.2f} deg\n",
             r.ledger_closure, r.rolling_work, r.friction_work, r.peak_friction_angle_degrees);
  EXPECT_LT(std::fabs(r.ledger_closure), 5e-3);
  EXPECT_GT(r.rolling_work, 0.0);  // each rolling torque opposes its rolling rate
}

// Expected of a rolling-resistance law (the brief's case (c)): the friction angle rises with
// mu_r over 0, 0.1, 0.3. The constant-torque law fails it at the landing time step (measured,
// 1750-1900 spheres at 25 kPa: phi_peak 20.2, 18.5, 17.0 deg; docs/verification/
// soil_calibration.md): with it the tangential forces and rolling torques feed the spheres
// energy and the sample is agitated. The elastic-plastic law (a rest state) passes it
// (soil_calibration.md section 7; with the constant-torque law this test fails).
TEST(TriaxialTest, FrictionAngleRisesWithElasticPlasticRollingResistance) {
  double last = -1.0;
  for (double rolling : {0.0, 0.1, 0.3}) {
    TriaxialSpec spec = small_sample(0.44, rolling, 1);
    spec.soil.rolling_model = RollingModel::elastic_plastic;
    spec.confining_stress = 25e3;
    spec.deposition_kinetic_tolerance = 1e-4;
    const TriaxialResult r = triaxial_test(spec);
    fmt::print("mu_r {}: phi_peak {:.2f} deg\n", rolling, r.peak_friction_angle_degrees);
    // One degree: above the seed scatter of the peak (~1 deg for these small samples).
    EXPECT_GT(r.peak_friction_angle_degrees, last + 1.0);
    last = r.peak_friction_angle_degrees;
  }
}

std::string refusal(const TriaxialSpec& spec) {
  try {
    triaxial_test(spec);
  } catch (const InvalidSceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(TriaxialTest, BadInputIsRefusedWithTheKeyNamed) {
  const TriaxialSpec good = small_sample(0.44, 0.0, 1);
  struct Case {
    const char* key;
    TriaxialSpec spec;
  };
  std::vector<Case> cases;
  const auto with = [&](const char* key, auto change) {
    TriaxialSpec s = good;
    change(s);
    cases.push_back({key, s});
  };
  with("confining_stress", [](TriaxialSpec& s) { s.confining_stress = -1.0; });
  with("confining_stress", [](TriaxialSpec& s) { s.confining_stress = std::nan(""); });
  with("inertial_number", [](TriaxialSpec& s) { s.inertial_number = 0.0; });
  with("axial_strain_rate", [](TriaxialSpec& s) { s.axial_strain_rate = -0.1; });
  with("final_axial_strain", [](TriaxialSpec& s) { s.final_axial_strain = 0.9; });
  with("critical_state_to", [](TriaxialSpec& s) { s.critical_state_to = 0.01; });
  with("servo_gain", [](TriaxialSpec& s) { s.servo_gain = 2.0; });
  with("particle_count", [](TriaxialSpec& s) { s.particle_count = 10; });
  with("sizes.max_radius", [](TriaxialSpec& s) { s.sizes.max_radius = 0.01; });
  with("soil.rolling_friction", [](TriaxialSpec& s) { s.soil.rolling_friction = -0.1; });
  with("soil.friction", [](TriaxialSpec& s) { s.soil.friction = -0.44; });
  with("time_step_fraction", [](TriaxialSpec& s) { s.time_step_fraction = 0.9; });
  with("hold_time", [](TriaxialSpec& s) { s.hold_time = -1.0; });
  for (const Case& c : cases) {
    const std::string message = refusal(c.spec);
    EXPECT_NE(message.find(c.key), std::string::npos) << c.key << ": " << message;
  }
}

}  // namespace
}  // namespace touchdown::regolith

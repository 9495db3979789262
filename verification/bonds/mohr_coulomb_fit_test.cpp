/// The least-squares Mohr-Coulomb envelope of triaxial failure states (mohr_coulomb_fit.hpp;
/// docs/verification/soil_calibration.md, "Bonded samples"): exact circles give back their c and
/// phi, the reported standard errors are the scatter of the fit over noisy repeats, and bad
/// input is refused.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "touchdown/errors.hpp"
#include "touchdown/regolith/mohr_coulomb_fit.hpp"

namespace touchdown::regolith {
namespace {

constexpr double kRadians = M_PI / 180.0;

/// The failure state at sigma_3 of a Mohr-Coulomb soil (c, phi): the circle tangent to
/// tau = c + sigma tan(phi) has sigma_1 = sigma_3 N + 2 c sqrt(N), N = (1 + sin phi)/(1 - sin phi).
FailureState failure(double cohesion, double phi_degrees, double sigma_3) {
  const double s = std::sin(phi_degrees * kRadians);
  const double n = (1.0 + s) / (1.0 - s);
  return {sigma_3 * n + 2.0 * cohesion * std::sqrt(n), sigma_3};
}

TEST(MohrCoulombFit, ExactCirclesGiveBackTheirCohesionAndFrictionAngle) {
  for (const double c : {0.0, 860.0, 5e3}) {
    for (const double phi : {20.0, 35.0, 47.6}) {
      std::vector<FailureState> states;
      for (const double s3 : {5e3, 12.5e3, 25e3}) states.push_back(failure(c, phi, s3));
      const MohrCoulombFit f = fit_mohr_coulomb(states);
      // Exact data: only round-off of sums of ~1e4-1e5 Pa (relative 1e-16 each) remains;
      // 1e-9 Pa and 1e-11 deg are a million times that and far below any physical resolution.
      EXPECT_NEAR(f.cohesion, c, 1e-6) << c << " " << phi;
      EXPECT_NEAR(f.friction_angle_degrees, phi, 1e-9) << c << " " << phi;
      EXPECT_LT(f.residual_rms, 1e-6);
      EXPECT_EQ(f.points, 3);
    }
  }
  // Two states: an exact line, no scatter to estimate errors from.
  const MohrCoulombFit two = fit_mohr_coulomb({failure(860.0, 35.0, 5e3), failure(860.0, 35.0, 25e3)});
  EXPECT_NEAR(two.cohesion, 860.0, 1e-6);
  EXPECT_TRUE(std::isnan(two.cohesion_error));
}

TEST(MohrCoulombFit, StandardErrorsAreTheScatterOfTheFitOverNoisyRepeats) {
  // A soil of c = 0.86 kPa, phi = 35 deg tested at 5, 12.5, 25 kPa, each peak's t with a
  // Gaussian error of 300 Pa (about the seed scatter of a 1000-sphere peak at 12.5 kPa) at its
  // s (sigma_1 + e, sigma_3 - e): the model least squares assumes. Over 4000 repeats the root
  // mean square of the reported errors must match the standard deviation of the fitted c and
  // phi: the variance estimate is unbiased for the linear a and b, and the first-order carry to
  // c and phi is good while the errors are small. Tolerance 10 %: the sampling error of a
  // standard deviation over 4000 repeats is 1/sqrt(8000) = 1.1 %, and the first-order carry of
  // the non-linear c(a, b), phi(b) adds a few per cent (measured: the ratios printed). With a
  // scatter that grows with sigma_3 (3 % of sigma_1, as real peaks have) the same check gives
  // 1.14 for c and 0.68 for phi: the reported errors are then only indicative.
  std::mt19937_64 random(12345);
  std::normal_distribution<double> noise(0.0, 300.0);
  const int repeats = 4000;
  double sum_c = 0.0, sum_c2 = 0.0, sum_phi = 0.0, sum_phi2 = 0.0, err_c2 = 0.0, err_phi2 = 0.0;
  for (int k = 0; k < repeats; ++k) {
    std::vector<FailureState> states;
    for (const double s3 : {5e3, 12.5e3, 25e3}) {
      FailureState f = failure(860.0, 35.0, s3);
      const double e = noise(random);
      f.sigma_1 += e;
      f.sigma_3 -= e;
      states.push_back(f);
    }
    const MohrCoulombFit f = fit_mohr_coulomb(states);
    sum_c += f.cohesion;
    sum_c2 += f.cohesion * f.cohesion;
    sum_phi += f.friction_angle_degrees;
    sum_phi2 += f.friction_angle_degrees * f.friction_angle_degrees;
    err_c2 += f.cohesion_error * f.cohesion_error;
    err_phi2 += f.friction_angle_error_degrees * f.friction_angle_error_degrees;
  }
  const double n = repeats;
  const double sd_c = std::sqrt(sum_c2 / n - (sum_c / n) * (sum_c / n));
  const double sd_phi = std::sqrt(sum_phi2 / n - (sum_phi / n) * (sum_phi / n));
  const double rms_err_c = std::sqrt(err_c2 / n), rms_err_phi = std::sqrt(err_phi2 / n);
  fmt::print("c: mean {:.1f} Pa, sd {:.1f} Pa, rms reported error {:.1f} Pa (ratio {:.3f}); phi: mean "
             "{:.3f} deg, sd {:.3f}, rms reported {:.3f} (ratio {:.3f})\n",
             sum_c / n, sd_c, rms_err_c, rms_err_c / sd_c, sum_phi / n, sd_phi, rms_err_phi,
             rms_err_phi / sd_phi);
  EXPECT_NEAR(rms_err_c / sd_c, 1.0, 0.10);
  EXPECT_NEAR(rms_err_phi / sd_phi, 1.0, 0.10);
  // Unbiased to within the sampling error of the mean (sd / sqrt(4000) = 1.6 % of sd) plus the
  // first-order bias: 0.1 sd.
  EXPECT_NEAR(sum_c / n, 860.0, 0.1 * sd_c);
  EXPECT_NEAR(sum_phi / n, 35.0, 0.1 * sd_phi);
}

std::string refusal(const std::vector<FailureState>& states) {
  try {
    fit_mohr_coulomb(states);
  } catch (const InvalidSceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(MohrCoulombFit, BadStatesAreRefused) {
  EXPECT_NE(refusal({failure(0.0, 30.0, 5e3)}).find("at least 2"), std::string::npos);
  EXPECT_NE(refusal({failure(0.0, 30.0, 5e3), {std::nan(""), 5e3}}).find("state 1"), std::string::npos);
  EXPECT_NE(refusal({failure(0.0, 30.0, 5e3), {4e3, 5e3}}).find("state 1"), std::string::npos);
  EXPECT_NE(refusal({failure(0.0, 30.0, 5e3), failure(0.0, 30.0, 5e3)}).find("same mean stress"),
            std::string::npos);
  // Strength falling with pressure: no friction angle.
  EXPECT_NE(refusal({{20e3, 5e3}, {26e3, 25e3}}).find("slope"), std::string::npos);
}

}  // namespace
}  // namespace touchdown::regolith

// Least-squares Mohr-Coulomb envelope of triaxial failure states (mohr_coulomb_fit.hpp).
#include "touchdown/regolith/mohr_coulomb_fit.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "touchdown/errors.hpp"

namespace touchdown::regolith {

MohrCoulombFit fit_mohr_coulomb(const std::vector<FailureState>& states) {
  const std::size_t n = states.size();
  if (n < 2) {
    throw InvalidSceneError(fmt::format("Mohr-Coulomb fit: {} failure states, at least 2 needed", n));
  }
  double mean_s = 0.0, mean_t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const FailureState& f = states[i];
    if (!std::isfinite(f.sigma_1) || !std::isfinite(f.sigma_3) || f.sigma_3 < 0.0 || f.sigma_1 < f.sigma_3) {
      throw InvalidSceneError(fmt::format(
          "Mohr-Coulomb fit: state {} (sigma_1 = {}, sigma_3 = {}) needs finite 0 <= sigma_3 <= sigma_1", i,
          f.sigma_1, f.sigma_3));
    }
    mean_s += 0.5 * (f.sigma_1 + f.sigma_3) / static_cast<double>(n);
    mean_t += 0.5 * (f.sigma_1 - f.sigma_3) / static_cast<double>(n);
  }
  double sxx = 0.0, sxy = 0.0;
  for (const FailureState& f : states) {
    const double ds = 0.5 * (f.sigma_1 + f.sigma_3) - mean_s;
    sxx += ds * ds;
    sxy += ds * (0.5 * (f.sigma_1 - f.sigma_3) - mean_t);
  }
  if (!(sxx > 0.0)) {
    throw InvalidSceneError("Mohr-Coulomb fit: all failure states at the same mean stress s");
  }
  MohrCoulombFit out;
  out.points = static_cast<int>(n);
  out.slope = sxy / sxx;
  out.intercept = mean_t - out.slope * mean_s;
  if (!(out.slope >= 0.0 && out.slope < 1.0)) {
    throw InvalidSceneError(fmt::format("Mohr-Coulomb fit: slope sin(phi) = {} outside [0, 1)", out.slope));
  }
  const double cos_phi = std::sqrt(1.0 - out.slope * out.slope);
  out.friction_angle_degrees = std::asin(out.slope) * 180.0 / M_PI;
  out.cohesion = out.intercept / cos_phi;
  if (n == 2) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.intercept_error = out.slope_error = out.cohesion_error = out.friction_angle_error_degrees = nan;
    out.residual_rms = nan;
    return out;
  }
  double rss = 0.0;
  for (const FailureState& f : states) {
    const double r = 0.5 * (f.sigma_1 - f.sigma_3) - (out.intercept + out.slope * 0.5 * (f.sigma_1 + f.sigma_3));
    rss += r * r;
  }
  const double variance = rss / static_cast<double>(n - 2);
  out.residual_rms = std::sqrt(variance);
  const double var_b = variance / sxx;
  const double var_a = variance * (1.0 / static_cast<double>(n) + mean_s * mean_s / sxx);
  const double cov_ab = -mean_s * variance / sxx;
  out.intercept_error = std::sqrt(var_a);
  out.slope_error = std::sqrt(var_b);
  // First order: phi = asin(b), c = a / sqrt(1 - b^2).
  const double dphi_db = 1.0 / cos_phi;
  const double dc_da = 1.0 / cos_phi;
  const double dc_db = out.intercept * out.slope / (cos_phi * cos_phi * cos_phi);
  out.friction_angle_error_degrees = dphi_db * std::sqrt(var_b) * 180.0 / M_PI;
  out.cohesion_error =
      std::sqrt(std::fmax(0.0, dc_da * dc_da * var_a + dc_db * dc_db * var_b + 2.0 * dc_da * dc_db * cov_ab));
  return out;
}

}  // namespace touchdown::regolith

#pragma once
/// \file
/// The Mohr-Coulomb envelope of a set of triaxial failure states: a least-squares line through
/// their (s, t) points, s = (sigma_1 + sigma_3) / 2, t = (sigma_1 - sigma_3) / 2. A circle of
/// centre s and radius t touches the line tau = c + sigma tan(phi) exactly when
/// t = c cos(phi) + s sin(phi), so the line t = a + b s is the envelope with
/// sin(phi) = b and c = a / cos(phi) (the K_f line; docs/verification/soil_calibration.md).

#include <vector>

namespace touchdown::regolith {

struct FailureState {
  double sigma_1 = 0.0;  ///< Pa, compression > 0
  double sigma_3 = 0.0;  ///< Pa
};

struct MohrCoulombFit {
  double intercept = 0.0;        ///< a, Pa
  double slope = 0.0;            ///< b = sin(phi)
  double cohesion = 0.0;         ///< c, Pa
  double friction_angle_degrees = 0.0;
  /// One standard error (the residual scatter about the line, n - 2 degrees of freedom, carried
  /// to c and phi to first order with the covariance of a and b); NaN with two points (an exact
  /// line has no scatter to measure).
  double intercept_error = 0.0;
  double slope_error = 0.0;
  double cohesion_error = 0.0;
  double friction_angle_error_degrees = 0.0;
  double residual_rms = 0.0;  ///< sqrt(sum r^2 / (n - 2)), Pa (NaN with two points)
  int points = 0;
};

/// Least squares of t on s. Throws InvalidSceneError (naming the state) for fewer than two
/// states, a non-finite or negative stress, sigma_1 < sigma_3, all states at one s, or a slope
/// outside [0, 1) (no friction angle).
MohrCoulombFit fit_mohr_coulomb(const std::vector<FailureState>& states);

}  // namespace touchdown::regolith

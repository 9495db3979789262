#pragma once
/// \file
/// Contact properties of a material pair, computed once per pair of materials on the host and
/// then used by the per-contact kernels of every backend.

#include <cmath>
#include <vector>

#include "touchdown/core/host_device.hpp"
#include "touchdown/scene.hpp"

namespace touchdown {

/// Everything the Hertz-Mindlin law needs that depends only on the two materials, in the scalar
/// type of the law (contact_real.hpp). Computed in double (make_pair_properties); a float law
/// takes pair_properties_as<float>(p).
template <class Real>
struct PairPropertiesT {
  Real effective_youngs_modulus = 0;  ///< E* = [(1-nu1^2)/E1 + (1-nu2^2)/E2]^-1, Pa
  Real effective_shear_modulus = 0;   ///< G* = [2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2]^-1, Pa
  Real friction = 0;                  ///< mu
  Real rolling_friction = 0;          ///< mu_r (0: off)
  /// The rolling law: false = constant torque, true = elastic-plastic spring (RollingModel).
  bool rolling_elastic_plastic = false;
  /// beta = ln(e) / sqrt(ln(e)^2 + pi^2), <= 0; 0 for e = 1.
  Real damping_ratio_beta = 0;
  bool tension_allowed = true;
};

using PairProperties = PairPropertiesT<double>;

/// The properties rounded to `Real` (each value to nearest; identity for double).
template <class Real>
TD_HOST_DEVICE inline PairPropertiesT<Real> pair_properties_as(const PairProperties& p) {
  PairPropertiesT<Real> out;
  out.effective_youngs_modulus = static_cast<Real>(p.effective_youngs_modulus);
  out.effective_shear_modulus = static_cast<Real>(p.effective_shear_modulus);
  out.friction = static_cast<Real>(p.friction);
  out.rolling_friction = static_cast<Real>(p.rolling_friction);
  out.rolling_elastic_plastic = p.rolling_elastic_plastic;
  out.damping_ratio_beta = static_cast<Real>(p.damping_ratio_beta);
  out.tension_allowed = p.tension_allowed;
  return out;
}

/// beta of the EDEM/LIGGGHTS damping model for restitution e in (0, 1].
inline double damping_beta_from_restitution(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double log_e = std::log(restitution);
  return log_e / std::sqrt(log_e * log_e + M_PI * M_PI);
}

/// Properties of the pair (a, b). Friction and restitution are the arithmetic means of the two
/// materials' values unless an override names the pair (in either order); the tension-allowed
/// variant applies only when both materials select it.
inline PairProperties make_pair_properties(const Material& a, const Material& b,
                                           const MaterialPairOverride* override_or_null) {
  PairProperties p;
  p.effective_youngs_modulus =
      1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
             (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  p.effective_shear_modulus =
      1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
             2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
  double friction = 0.5 * (a.friction + b.friction);
  double restitution = 0.5 * (a.restitution + b.restitution);
  double rolling = 0.5 * (a.rolling_friction + b.rolling_friction);
  if (override_or_null != nullptr) {
    if (override_or_null->friction) friction = *override_or_null->friction;
    if (override_or_null->restitution) restitution = *override_or_null->restitution;
    if (override_or_null->rolling_friction) rolling = *override_or_null->rolling_friction;
  }
  p.friction = friction;
  p.rolling_friction = rolling;
  p.rolling_elastic_plastic = a.rolling_model == RollingModel::elastic_plastic ||
                              b.rolling_model == RollingModel::elastic_plastic;
  p.damping_ratio_beta = damping_beta_from_restitution(restitution);
  p.tension_allowed = a.normal_force_model == NormalForceModel::tension_allowed &&
                      b.normal_force_model == NormalForceModel::tension_allowed;
  return p;
}

/// The symmetric table of pair properties for all materials of a scene, row-major,
/// table[a * n + b].
inline std::vector<PairProperties> make_pair_property_table(const Scene& scene) {
  const std::size_t n = scene.materials.size();
  std::vector<PairProperties> table(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      const MaterialPairOverride* found = nullptr;
      for (const auto& o : scene.pair_overrides) {
        if ((o.material_a == static_cast<int>(a) && o.material_b == static_cast<int>(b)) ||
            (o.material_a == static_cast<int>(b) && o.material_b == static_cast<int>(a))) {
          found = &o;
        }
      }
      table[a * n + b] = make_pair_properties(scene.materials[a], scene.materials[b], found);
    }
  }
  return table;
}

}  // namespace touchdown

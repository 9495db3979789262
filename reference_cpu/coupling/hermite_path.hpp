#pragma once
/// \file
/// The cubic Hermite path of the multi-rate long step (docs/theory/coupling.md section 7): a point
/// moving from (x0, v0) at the long step's start to (x1, v1) at its end, at the fraction s of the
/// step h, with the velocity the path's own derivative.

#include "touchdown/core/vec3.hpp"

namespace touchdown::coupling {

/// The Hermite basis at s in [0, 1]: h.. for the position, d.. for its derivative times h.
struct HermiteWeights {
  double h00, h10, h01, h11;
  double d00, d10, d01, d11;
};

inline HermiteWeights hermite_weights(double s) {
  HermiteWeights w;
  w.h00 = (2.0 * s - 3.0) * s * s + 1.0;
  w.h10 = ((s - 2.0) * s + 1.0) * s;
  w.h01 = (3.0 - 2.0 * s) * s * s;
  w.h11 = (s - 1.0) * s * s;
  w.d00 = 6.0 * s * (s - 1.0);
  w.d10 = (3.0 * s - 4.0) * s + 1.0;
  w.d01 = -w.d00;
  w.d11 = (3.0 * s - 2.0) * s;
  return w;
}

inline Vec3 hermite_position(const HermiteWeights& w, double h, const Vec3& x0, const Vec3& v0,
                             const Vec3& x1, const Vec3& v1) {
  return w.h00 * x0 + (w.h10 * h) * v0 + w.h01 * x1 + (w.h11 * h) * v1;
}

inline Vec3 hermite_velocity(const HermiteWeights& w, double h, const Vec3& x0, const Vec3& v0,
                             const Vec3& x1, const Vec3& v1) {
  return (w.d00 / h) * x0 + w.d10 * v0 + (w.d01 / h) * x1 + w.d11 * v1;
}

}  // namespace touchdown::coupling

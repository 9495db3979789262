#include "touchdown/dem_setup/clump_body_state.hpp"

#include <fmt/core.h>

#include <cmath>

#include "touchdown/clump_pose.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::dem_setup {
namespace {

std::string text(Vec3 v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_close(const std::string& field, Vec3 given, Vec3 derived, double tolerance,
                 const char* what) {
  const double off = norm(given - derived);
  if (!(off <= tolerance)) {
    throw InvalidSceneError(
        fmt::format("{} = {} disagrees with the clump's {} {} (off by {:.3g}, tolerance {:.3g}): "
                    "the state does "
                    "not belong to this pose and motion",
                    field, text(given), what, text(derived), off, tolerance));
  }
}

}  // namespace

ClumpBodyState take_clump_body_state(const ClumpBodyState& derived, const Clump& clump,
                                     double length_scale, double largest_moment,
                                     const std::string& key) {
  if (!clump.body_state) return derived;
  const ClumpBodyState& given = *clump.body_state;
  const std::string base = key + ".body_state.";
  const auto require_finite = [&](const char* field, Vec3 v) {
    if (!finite(v))
      throw InvalidSceneError(fmt::format("{}{} = {} must be finite", base, field, text(v)));
  };
  require_finite("centre_of_mass", given.centre_of_mass);
  require_finite("centre_velocity", given.centre_velocity);
  require_finite("angular_momentum", given.angular_momentum);
  const mbd::Quaternion& q = given.body_orientation;
  const double q_norm = quaternion_norm(q);
  // A normalised quaternion is unit to a few ulps; the state is taken as it is (no normalising,
  // which would round), so it must be unit already.
  if (!std::isfinite(q_norm) || !(std::fabs(q_norm - 1.0) <= 1e-12)) {
    throw InvalidSceneError(
        fmt::format("{}body_orientation = ({}, {}, {}, {}) must be a unit "
                    "quaternion (norm {})",
                    base, q.w, q.x, q.y, q.z, q_norm));
  }
  // The pose: the centre within 1e-9 of the clump's size (plus the rounding of a far position),
  // the frame within 1e-9 rad (q and -q are the same rotation).
  check_close(base + "centre_of_mass", given.centre_of_mass, derived.centre_of_mass,
              1e-9 * length_scale + 1e-12 * norm(derived.centre_of_mass),
              "centre of mass from the pose");
  const mbd::Quaternion& d = derived.body_orientation;
  const double dot = q.w * d.w + q.x * d.x + q.y * d.y + q.z * d.z;
  const double sign = dot < 0.0 ? -1.0 : 1.0;
  const double off =
      std::sqrt((q.w - sign * d.w) * (q.w - sign * d.w) + (q.x - sign * d.x) * (q.x - sign * d.x) +
                (q.y - sign * d.y) * (q.y - sign * d.y) + (q.z - sign * d.z) * (q.z - sign * d.z));
  if (!(off <= 1e-9)) {
    throw InvalidSceneError(fmt::format(
        "{}body_orientation = ({}, {}, {}, {}) disagrees with the clump's principal frame from the "
        "pose ({}, {}, {}, {}) by {:.3g} (tolerance 1e-9)",
        base, q.w, q.x, q.y, q.z, d.w, d.x, d.y, d.z, off));
  }
  // The motion: the record's velocity and spin at the same relative rounding.
  const double spin = norm(clump.angular_velocity);
  check_close(base + "centre_velocity", given.centre_velocity, derived.centre_velocity,
              1e-9 * (norm(clump.velocity) + spin * length_scale) + 1e-12,
              "centre velocity from the motion");
  check_close(base + "angular_momentum", given.angular_momentum, derived.angular_momentum,
              1e-9 * norm(derived.angular_momentum) + 1e-12 * largest_moment,
              "angular momentum from the spin");
  return given;
}

}  // namespace touchdown::dem_setup

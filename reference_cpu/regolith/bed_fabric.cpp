#include "touchdown/regolith/bed_fabric.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <fmt/core.h>

#include "near_pairs.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::regolith {

BedFabric measure_fabric(const Scene& scene, double cone_degrees, double z_from, double z_to) {
  if (!(cone_degrees > 0.0 && cone_degrees < 90.0)) {
    throw InvalidSceneError(fmt::format("measure_fabric: cone_degrees = {} must be in (0, 90)", cone_degrees));
  }
  const ParticleArrays& p = scene.particles;
  // Clump of each particle (-1: a free sphere): pairs within one clump are not contacts.
  std::vector<std::int64_t> body(p.size(), -1);
  for (std::size_t c = 0; c < scene.clumps.bodies.size(); ++c) {
    const Clump& clump = scene.clumps.bodies[c];
    const std::size_t members =
        scene.clumps.templates.at(static_cast<std::size_t>(clump.template_index)).member_radii.size();
    for (std::size_t k = 0; k < members; ++k) {
      body.at(static_cast<std::size_t>(clump.first_particle) + k) = static_cast<std::int64_t>(c);
    }
  }
  BedFabric out;
  out.cone_degrees = cone_degrees;
  const double k = std::cos(cone_degrees * M_PI / 180.0);
  std::int64_t vertical = 0;
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;
  detail::for_each_near_pair(p, 0.0, [&](std::size_t i, std::size_t j, Vec3 offset) {
    if (body[i] >= 0 && body[i] == body[j]) return;
    const double touch = p.radius[i] + p.radius[j];
    const double distance = norm(offset);
    if (!(distance < touch) || distance <= 0.0) return;
    const double mid_z = p.position[i].z + offset.z * p.radius[i] / touch;
    if (mid_z < z_from || mid_z > z_to) return;
    const Vec3 n = offset / distance;
    ++out.contacts;
    if (std::abs(n.z) >= k) ++vertical;
    xx += n.x * n.x;
    yy += n.y * n.y;
    zz += n.z * n.z;
    xy += n.x * n.y;
    xz += n.x * n.z;
    yz += n.y * n.z;
  });
  out.isotropic_vertical_fraction = 1.0 - k;
  if (out.contacts == 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.vertical_fraction = out.vertical_anisotropy = out.smooth_vertical_fraction = nan;
    out.column_excess = nan;
    return out;
  }
  const auto n = static_cast<double>(out.contacts);
  out.vertical_fraction = static_cast<double>(vertical) / n;
  out.fabric_xx = xx / n;
  out.fabric_yy = yy / n;
  out.fabric_zz = zz / n;
  out.fabric_xy = xy / n;
  out.fabric_xz = xz / n;
  out.fabric_yz = yz / n;
  out.vertical_anisotropy = 7.5 * (out.fabric_zz - 1.0 / 3.0);
  out.smooth_vertical_fraction = (1.0 - k) * (1.0 + 0.5 * out.vertical_anisotropy * k * (1.0 + k));
  out.column_excess = out.vertical_fraction / out.smooth_vertical_fraction;
  return out;
}

}  // namespace touchdown::regolith

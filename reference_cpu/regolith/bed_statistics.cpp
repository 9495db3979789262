#include "touchdown/regolith/bed_statistics.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "near_pairs.hpp"
#include "touchdown/clump_pose.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/reference_cpu/clump_mass_properties.hpp"

namespace touchdown::regolith {

double sphere_slice_volume(double zc, double r, double a, double b) {
  // Antiderivative of the disk area pi (r^2 - s^2) over s = z - zc, clamped to [-r, r].
  const auto primitive = [r](double s) {
    const double t = std::clamp(s, -r, r);
    return M_PI * (r * r * t - t * t * t / 3.0);
  };
  if (!(b > a)) return 0.0;
  return primitive(b - zc) - primitive(a - zc);
}

std::vector<std::int32_t> contact_counts(const ParticleArrays& particles) {
  return contact_counts(particles, {});
}

std::vector<std::int32_t> contact_counts(const ParticleArrays& particles,
                                         const std::vector<std::int32_t>& clump_of) {
  std::vector<std::int32_t> count(particles.size(), 0);
  // Overlap > 0, as the contact law counts it: d^2 < (r_i + r_j)^2; two members of one clump
  // never interact (their overlap is the clump's shape).
  detail::for_each_near_pair(particles, 0.0, [&](std::size_t i, std::size_t j, Vec3 offset) {
    if (!clump_of.empty() && clump_of[i] >= 0 && clump_of[i] == clump_of[j]) return;
    const double reach = particles.radius[i] + particles.radius[j];
    if (squared_norm(offset) >= reach * reach) return;
    ++count[i];
    ++count[j];
  });
  return count;
}

namespace {

/// Length of the union of intervals (sorted by their lower end here).
double union_length(std::vector<std::array<double, 2>>& intervals) {
  std::sort(intervals.begin(), intervals.end());
  double total = 0.0, low = 0.0, high = 0.0;
  bool open = false;
  for (const auto& [a, b] : intervals) {
    if (!open || a > high) {
      if (open) total += high - low;
      low = a;
      high = b;
      open = true;
    } else {
      high = std::max(high, b);
    }
  }
  if (open) total += high - low;
  return total;
}

}  // namespace

double union_slice_volume(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                          double a, double b, int columns) {
  const std::size_t n = radii.size();
  if (!(b > a) || n == 0) return 0.0;
  double volume = 0.0;
  for (std::size_t k = 0; k < n; ++k) volume += sphere_slice_volume(centres[k].z, radii[k], a, b);
  if (n == 1) return volume;
  // The overlap: only spheres that overlap another one (inside the slab's reach) take part.
  std::vector<bool> overlapping(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t m = k + 1; m < n; ++m) {
      const double reach = radii[k] + radii[m];
      if (squared_norm(centres[k] - centres[m]) < reach * reach)
        overlapping[k] = overlapping[m] = true;
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  double lower_x = inf, upper_x = -inf, lower_y = inf, upper_y = -inf;
  for (std::size_t k = 0; k < n; ++k) {
    if (!overlapping[k]) continue;
    lower_x = std::min(lower_x, centres[k].x - radii[k]);
    upper_x = std::max(upper_x, centres[k].x + radii[k]);
    lower_y = std::min(lower_y, centres[k].y - radii[k]);
    upper_y = std::max(upper_y, centres[k].y + radii[k]);
  }
  if (!(upper_x > lower_x)) return volume;
  const double cell = std::max(upper_x - lower_x, upper_y - lower_y) / static_cast<double>(columns);
  const auto nx = static_cast<std::int64_t>(std::ceil((upper_x - lower_x) / cell));
  const auto ny = static_cast<std::int64_t>(std::ceil((upper_y - lower_y) / cell));
  double excess = 0.0;  // sum over columns of (sum of lengths - union length), m
  std::vector<std::array<double, 2>> intervals;
  for (std::int64_t ix = 0; ix < nx; ++ix) {
    const double x = lower_x + (static_cast<double>(ix) + 0.5) * cell;
    for (std::int64_t iy = 0; iy < ny; ++iy) {
      const double y = lower_y + (static_cast<double>(iy) + 0.5) * cell;
      intervals.clear();
      double sum = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        if (!overlapping[k]) continue;
        const double dx = x - centres[k].x, dy = y - centres[k].y;
        const double h2 = radii[k] * radii[k] - dx * dx - dy * dy;
        if (!(h2 > 0.0)) continue;
        const double h = std::sqrt(h2);
        const double low = std::max(a, centres[k].z - h), high = std::min(b, centres[k].z + h);
        if (!(high > low)) continue;
        intervals.push_back({low, high});
        sum += high - low;
      }
      if (intervals.size() < 2) continue;  // one interval: no excess, exactly
      excess += sum - union_length(intervals);
    }
  }
  return volume - excess * cell * cell;
}

BedStatistics measure_bed(const ParticleArrays& p, const std::vector<Material>& materials,
                          const BedFrame& frame) {
  return measure_bed(p, materials, frame, ClumpSet{});
}

BedStatistics measure_bed(const ParticleArrays& p, const std::vector<Material>& materials,
                          const BedFrame& frame, const ClumpSet& clumps) {
  BedStatistics s;
  const std::size_t n = p.size();
  s.particle_count = static_cast<std::int64_t>(n);
  if (n == 0) throw InvalidSceneError("measure_bed: the bed has no particles");
  if (!(frame.lateral_area > 0.0)) {
    throw InvalidSceneError(fmt::format("measure_bed: lateral_area = {} must be > 0", frame.lateral_area));
  }
  // Grains: a free sphere, or a clump (its members, its union volume and centre of mass).
  std::vector<std::int32_t> clump_of(clumps.bodies.empty() ? 0 : n, -1);
  std::vector<double> union_volume(clumps.bodies.size(), 0.0);
  std::vector<Vec3> centre_of_mass(clumps.bodies.size());
  std::vector<ClumpMassProperties> shapes;
  for (std::size_t t = 0; t < clumps.templates.size() && !clumps.bodies.empty(); ++t) {
    shapes.push_back(clump_mass_properties(clumps.templates[t], clumps.integration_columns,
                                           fmt::format("clumps.templates[{}]", t)));
  }
  for (std::size_t c = 0; c < clumps.bodies.size(); ++c) {
    const Clump& body = clumps.bodies[c];
    if (body.template_index < 0 || static_cast<std::size_t>(body.template_index) >= shapes.size()) {
      throw InvalidSceneError(
          fmt::format("measure_bed: clumps.bodies[{}].template_index = {} names no template", c,
                      body.template_index));
    }
    const ClumpMassProperties& mp = shapes[static_cast<std::size_t>(body.template_index)];
    const std::size_t members =
        clumps.templates[static_cast<std::size_t>(body.template_index)].member_radii.size();
    if (body.first_particle < 0 || static_cast<std::size_t>(body.first_particle) + members > n) {
      throw InvalidSceneError(fmt::format(
          "measure_bed: clumps.bodies[{}]: members {} + {} outside the bed's {} particles", c,
          body.first_particle, members, n));
    }
    for (std::size_t k = 0; k < members; ++k) {
      clump_of[static_cast<std::size_t>(body.first_particle) + k] = static_cast<std::int32_t>(c);
    }
    union_volume[c] = mp.volume * body.scale * body.scale * body.scale;
    centre_of_mass[c] =
        body.position + rotation_matrix(normalised(body.orientation)) * (body.scale * mp.centre);
  }
  const auto grain_of = [&](std::size_t i) { return clump_of.empty() ? -1 : clump_of[i]; };
  const auto first_member = [&](std::size_t i) {
    const std::int32_t c = grain_of(i);
    return c < 0 ||
           static_cast<std::size_t>(clumps.bodies[static_cast<std::size_t>(c)].first_particle) == i;
  };
  double r_max = 0.0;
  double density_weighted = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, p.radius[i]);
    if (!first_member(i)) continue;  // a clump counts once, at its first member
    const std::int32_t c = grain_of(i);
    const double r = p.radius[i];
    const double v =
        c < 0 ? (4.0 / 3.0) * M_PI * r * r * r : union_volume[static_cast<std::size_t>(c)];
    const double rho = materials.at(static_cast<std::size_t>(p.material[i])).density;
    s.solid_volume += v;
    s.mass += rho * v;
    density_weighted += rho * v;
    ++s.grain_count;
  }
  const double particle_density = density_weighted / s.solid_volume;
  // The core window leaves out two largest diameters next to the floor and below the surface
  // (the top of the highest sphere): the wall layer and the rough top are looser than the bulk.
  const double margin = 4.0 * r_max;
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) top = std::max(top, p.position[i].z + p.radius[i]);
  s.core_lower = frame.floor_height + margin;
  s.core_upper = top - margin;
  if (!(s.core_upper - s.core_lower >= 2.0 * r_max)) {
    throw InvalidSceneError(fmt::format(
        "measure_bed: the bed is {:.3g} m deep; a core window needs at least five largest diameters "
        "({:.3g} m)",
        top - frame.floor_height, 10.0 * r_max));
  }
  double core_solid = 0.0;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  for (std::size_t i = 0; i < n; ++i) {
    if (!first_member(i)) continue;
    const std::int32_t c = grain_of(i);
    if (c < 0) {
      core_solid += sphere_slice_volume(p.position[i].z, p.radius[i], s.core_lower, s.core_upper);
      continue;
    }
    const Clump& body = clumps.bodies[static_cast<std::size_t>(c)];
    const std::size_t members =
        clumps.templates[static_cast<std::size_t>(body.template_index)].member_radii.size();
    double low = std::numeric_limits<double>::infinity(), high = -low;
    centres.clear();
    radii.clear();
    for (std::size_t k = 0; k < members; ++k) {
      const std::size_t m = i + k;
      low = std::min(low, p.position[m].z - p.radius[m]);
      high = std::max(high, p.position[m].z + p.radius[m]);
      centres.push_back(p.position[m]);
      radii.push_back(p.radius[m]);
    }
    if (high <= s.core_lower || low >= s.core_upper) continue;  // outside the window
    if (low >= s.core_lower && high <= s.core_upper) {
      core_solid += union_volume[static_cast<std::size_t>(c)];  // inside: the union, whole
      continue;
    }
    core_solid +=
        union_slice_volume(centres, radii, s.core_lower, s.core_upper, clumps.integration_columns);
  }
  const double solid_fraction = core_solid / (frame.lateral_area * (s.core_upper - s.core_lower));
  s.porosity = 1.0 - solid_fraction;
  s.bed_height = s.solid_volume / (frame.lateral_area * solid_fraction);
  s.bulk_density = particle_density * solid_fraction;

  const std::vector<std::int32_t> counts = contact_counts(p, clump_of);
  // Per grain: the sum of its spheres' contacts (with other grains).
  std::int64_t total = 0, core_total = 0, core_grains = 0, rattlers = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!first_member(i)) continue;
    const std::int32_t c = grain_of(i);
    std::int64_t grain_contacts = counts[i];
    double z = p.position[i].z;
    if (c >= 0) {
      const Clump& body = clumps.bodies[static_cast<std::size_t>(c)];
      const std::size_t members =
          clumps.templates[static_cast<std::size_t>(body.template_index)].member_radii.size();
      for (std::size_t k = 1; k < members; ++k) grain_contacts += counts[i + k];
      z = centre_of_mass[static_cast<std::size_t>(c)].z;
    }
    total += grain_contacts;
    if (grain_contacts < 2) ++rattlers;
    if (z >= s.core_lower && z <= s.core_upper) {
      core_total += grain_contacts;
      ++core_grains;
    }
  }
  const auto grains = static_cast<double>(s.grain_count);
  s.contacts = total / 2;
  s.coordination_number = static_cast<double>(total) / grains;
  s.core_coordination_number =
      core_grains > 0 ? static_cast<double>(core_total) / static_cast<double>(core_grains) : 0.0;
  s.rattler_fraction = static_cast<double>(rattlers) / grains;
  return s;
}

}  // namespace touchdown::regolith

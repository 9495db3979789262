// Mass properties of the union of a clump's member spheres (clump_mass_properties.hpp).
#include "touchdown/reference_cpu/clump_mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <fmt/core.h>

#include "touchdown/errors.hpp"

namespace touchdown {
namespace {

/// The z-moments of [a, b]: its length, int z dz and int z^2 dz. One function for the members'
/// intervals and the union's, so that a column covered by one member has exactly zero excess.
struct ColumnMoments {
  double length = 0.0;
  double first = 0.0;
  double second = 0.0;
};

ColumnMoments interval_moments(double a, double b) {
  return {b - a, 0.5 * (b * b - a * a), (b * b * b - a * a * a) / 3.0};
}

struct Interval {
  double low;
  double high;
};

}  // namespace

ClumpMassProperties clump_mass_properties(const ClumpTemplate& shape, int columns,
                                          const std::string& key) {
  const std::size_t n = shape.member_radii.size();
  if (n == 0) throw InvalidSceneError(fmt::format("{} (\"{}\") has no members", key, shape.name));
  if (shape.member_offsets.size() != n) {
    throw InvalidSceneError(fmt::format("{}.member_offsets has {} entries but member_radii has {}",
                                        key, shape.member_offsets.size(), n));
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double r = shape.member_radii[k];
    if (!(r > 0.0) || !std::isfinite(r)) {
      throw InvalidSceneError(fmt::format("{}.member_radii[{}] = {} must be > 0", key, k, r));
    }
    const Vec3 c = shape.member_offsets[k];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) {
      throw InvalidSceneError(fmt::format("{}.member_offsets[{}] = ({}, {}, {}) must be finite",
                                          key, k, c.x, c.y, c.z));
    }
  }
  if (columns < 8) {
    throw InvalidSceneError(
        fmt::format("clumps.integration_columns = {} must be >= 8", columns));
  }

  // Exact moments of the members as if they did not overlap (unit density).
  double volume = 0.0;
  Vec3 first;
  double second[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  double lower_x = shape.member_offsets[0].x - shape.member_radii[0];
  double upper_x = shape.member_offsets[0].x + shape.member_radii[0];
  double lower_y = shape.member_offsets[0].y - shape.member_radii[0];
  double upper_y = shape.member_offsets[0].y + shape.member_radii[0];
  for (std::size_t k = 0; k < n; ++k) {
    const double r = shape.member_radii[k];
    const Vec3 c = shape.member_offsets[k];
    const double v = (4.0 / 3.0) * M_PI * r * r * r;
    volume += v;
    first += v * c;
    const double cc[3] = {c.x, c.y, c.z};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) second[i][j] += v * (cc[i] * cc[j] + (i == j ? 0.2 * r * r : 0.0));
    }
    lower_x = std::min(lower_x, c.x - r);
    upper_x = std::max(upper_x, c.x + r);
    lower_y = std::min(lower_y, c.y - r);
    upper_y = std::max(upper_y, c.y + r);
  }

  // Minus the doubly counted overlap: per column, the members' z-intervals summed minus their
  // union, integrated exactly in z; midpoint rule over the columns.
  if (n > 1) {
    const double h = std::max(upper_x - lower_x, upper_y - lower_y) / columns;
    const auto nx = static_cast<int>(std::ceil((upper_x - lower_x) / h));
    const auto ny = static_cast<int>(std::ceil((upper_y - lower_y) / h));
    // The grid is centred on the members' lateral bounding box, so that a template symmetric
    // about it is integrated symmetrically (its centre and axes come out exact to rounding).
    const double start_x = 0.5 * (lower_x + upper_x) - 0.5 * nx * h;
    const double start_y = 0.5 * (lower_y + upper_y) - 0.5 * ny * h;
    const double area = h * h;
    double ex_volume = 0.0;
    double ex_first[3] = {0.0, 0.0, 0.0};
    double ex_second[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    std::vector<Interval> intervals;
    intervals.reserve(n);
    for (int ix = 0; ix < nx; ++ix) {
      const double x = start_x + (ix + 0.5) * h;
      for (int iy = 0; iy < ny; ++iy) {
        const double y = start_y + (iy + 0.5) * h;
        intervals.clear();
        for (std::size_t k = 0; k < n; ++k) {
          const Vec3 c = shape.member_offsets[k];
          const double r = shape.member_radii[k];
          const double rho2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
          if (rho2 >= r * r) continue;
          const double s = std::sqrt(r * r - rho2);
          intervals.push_back({c.z - s, c.z + s});
        }
        if (intervals.size() < 2) continue;  // no overlap in this column: exactly zero excess
        std::sort(intervals.begin(), intervals.end(),
                  [](const Interval& a, const Interval& b) { return a.low < b.low; });
        ColumnMoments sum, merged;
        for (const Interval& i : intervals) {
          const ColumnMoments m = interval_moments(i.low, i.high);
          sum.length += m.length;
          sum.first += m.first;
          sum.second += m.second;
        }
        Interval current = intervals[0];
        for (std::size_t k = 1; k <= intervals.size(); ++k) {
          if (k < intervals.size() && intervals[k].low <= current.high) {
            current.high = std::max(current.high, intervals[k].high);
            continue;
          }
          const ColumnMoments m = interval_moments(current.low, current.high);
          merged.length += m.length;
          merged.first += m.first;
          merged.second += m.second;
          if (k < intervals.size()) current = intervals[k];
        }
        const double dl = area * (sum.length - merged.length);
        const double d1 = area * (sum.first - merged.first);
        const double d2 = area * (sum.second - merged.second);
        ex_volume += dl;
        ex_first[0] += x * dl;
        ex_first[1] += y * dl;
        ex_first[2] += d1;
        ex_second[0][0] += x * x * dl;
        ex_second[1][1] += y * y * dl;
        ex_second[2][2] += d2;
        ex_second[0][1] += x * y * dl;
        ex_second[0][2] += x * d1;
        ex_second[1][2] += y * d1;
      }
    }
    ex_second[1][0] = ex_second[0][1];
    ex_second[2][0] = ex_second[0][2];
    ex_second[2][1] = ex_second[1][2];
    volume -= ex_volume;
    first -= Vec3{ex_first[0], ex_first[1], ex_first[2]};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) second[i][j] -= ex_second[i][j];
    }
  }

  ClumpMassProperties out;
  out.volume = volume;
  out.centre = first / volume;
  // Inertia about the origin, tr(S) 1 - S, shifted to the centre (parallel-axis theorem).
  const double c[3] = {out.centre.x, out.centre.y, out.centre.z};
  const double trace = second[0][0] + second[1][1] + second[2][2];
  const double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double delta = i == j ? 1.0 : 0.0;
      out.inertia[i][j] = (trace * delta - second[i][j]) - volume * (cc * delta - c[i] * c[j]);
    }
  }
  Eigen::Matrix3d j;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) j(a, b) = 0.5 * (out.inertia[a][b] + out.inertia[b][a]);
  }
  const bool diagonal = j(0, 1) == 0.0 && j(0, 2) == 0.0 && j(1, 2) == 0.0;
  Eigen::Vector3d moments;
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  if (diagonal) {
    // Already principal (a sphere, or a template laid out along its axes): keep the template's
    // axes, in ascending order of the moments.
    int order[3] = {0, 1, 2};
    std::stable_sort(order, order + 3, [&j](int a, int b) { return j(a, a) < j(b, b); });
    for (int k = 0; k < 3; ++k) {
      moments(k) = j(order[k], order[k]);
      axes.col(k) = Eigen::Matrix3d::Identity().col(order[k]);
    }
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(j);
    moments = solver.eigenvalues();
    axes = solver.eigenvectors();
  }
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  out.principal_moments = {moments(0), moments(1), moments(2)};
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) out.principal_axes.m[a][b] = axes(a, b);
  }
  for (std::size_t k = 0; k < n; ++k) {
    out.bounding_radius =
        std::max(out.bounding_radius, norm(shape.member_offsets[k] - out.centre) + shape.member_radii[k]);
  }
  return out;
}

}  // namespace touchdown

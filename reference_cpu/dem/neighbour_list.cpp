#include "neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <omp.h>

#include "touchdown/errors.hpp"

namespace touchdown::reference_cpu {
namespace {

template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

double axis_value(Vec3 v, int axis) { return PeriodicImages::component(v, axis); }

/// The contiguous range of rows that thread `t` of `threads` handles. Only the work split depends
/// on the thread count; the rows' content does not.
void row_range(std::size_t rows, int t, int threads, std::size_t& begin, std::size_t& end) {
  begin = rows * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
  end = rows * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
}

std::int32_t checked_offset(std::size_t value) {
  if (value > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw Error("neighbour list: more than 2^31 - 1 candidate pairs; the scene is too large for "
                "the CPU reference's 32-bit pair indices");
  }
  return static_cast<std::int32_t>(value);
}

}  // namespace

void carry_history(const std::vector<std::int32_t>& old_start,
                   const std::vector<std::int32_t>& old_key, const std::vector<Vec3>& old_history,
                   const std::vector<std::int32_t>& new_start,
                   const std::vector<std::int32_t>& new_key, std::vector<Vec3>& new_history,
                   int threads) {
  const std::size_t rows = new_start.size() - 1;
  new_history.assign(new_key.size(), Vec3{});
  if (old_start.size() != new_start.size()) return;
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
  for (std::size_t i = 0; i < rows; ++i) {
    std::int32_t q = old_start[i];
    const std::int32_t q_end = old_start[i + 1];
    for (std::int32_t p = new_start[i]; p < new_start[i + 1]; ++p) {
      while (q < q_end && old_key[q] < new_key[p]) ++q;
      if (q < q_end && old_key[q] == new_key[p]) new_history[p] = old_history[q];
    }
  }
}

std::size_t PairList::memory_bytes() const {
  return bytes_of(row_start) + bytes_of(partner) + bytes_of(image) + bytes_of(history) +
         bytes_of(rolling_history) +
         bytes_of(partner_row_start) + bytes_of(partner_pairs);
}

std::size_t WallList::memory_bytes() const {
  return bytes_of(row_start) + bytes_of(plane) + bytes_of(history) + bytes_of(rolling_history);
}

std::size_t NeighbourFinder::memory_bytes() const {
  std::size_t bytes = bytes_of(particle_cell_) + bytes_of(cell_start_) + bytes_of(cell_particles_) +
                      bytes_of(row_count_) + bytes_of(cursor_);
  for (const auto& v : thread_partner_) bytes += bytes_of(v);
  for (const auto& v : thread_image_) bytes += bytes_of(v);
  return bytes;
}

void NeighbourFinder::bin_particles(const std::vector<Vec3>& position, double cell_size,
                                    const PeriodicImages& images) {
  const std::size_t n = position.size();
  double extent[3];
  for (int axis = 0; axis < 3; ++axis) {
    if (images.periodic(axis)) {
      origin_[axis] = images.lower(axis);
      extent[axis] = images.length(axis);
    } else {
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (const Vec3& x : position) {
        lo = std::min(lo, axis_value(x, axis));
        hi = std::max(hi, axis_value(x, axis));
      }
      if (n == 0) lo = hi = 0.0;
      origin_[axis] = lo;
      extent[axis] = hi - lo;
    }
  }
  // Cells at least as large as the cutoff, so that neighbours lie in the 27 adjacent cells. A
  // sparse open scene would get more cells than particles; the cell size grows until the grid
  // holds at most 4 cells per particle.
  const double max_cells = std::max(27.0, 4.0 * static_cast<double>(n));
  double size = cell_size;
  for (;;) {
    double total = 1.0;
    for (int axis = 0; axis < 3; ++axis) {
      double count = std::max(1.0, std::floor(extent[axis] / size));
      // A periodic axis with fewer than 3 cells is one cell: with 2, the cells on either side
      // would be the same cell and pairs would be found twice.
      if (images.periodic(axis) && count < 3.0) count = 1.0;
      cells_[axis] = static_cast<int>(std::min(count, 1.0e9));
      total *= cells_[axis];
    }
    if (total <= max_cells) break;
    size *= std::cbrt(total / max_cells) * 1.01;
  }
  for (int axis = 0; axis < 3; ++axis) {
    cell_size_[axis] = extent[axis] > 0.0 ? extent[axis] / cells_[axis] : 1.0;
  }

  const std::size_t cell_count =
      static_cast<std::size_t>(cells_[0]) * static_cast<std::size_t>(cells_[1]) *
      static_cast<std::size_t>(cells_[2]);
  particle_cell_.resize(n);
  cell_start_.assign(cell_count + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int axis = 0; axis < 3; ++axis) {
      const double s = std::floor((axis_value(position[i], axis) - origin_[axis]) / cell_size_[axis]);
      c[axis] = static_cast<int>(std::clamp(s, 0.0, static_cast<double>(cells_[axis] - 1)));
    }
    const std::int32_t cell = c[0] + cells_[0] * (c[1] + cells_[1] * c[2]);
    particle_cell_[i] = cell;
    ++cell_start_[static_cast<std::size_t>(cell) + 1];
  }
  for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  std::vector<std::int32_t> cursor(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    cell_particles_[cursor[particle_cell_[i]]++] = static_cast<std::int32_t>(i);
  }
}

void NeighbourFinder::single_cell_minimum_image(const PeriodicImages& images, Vec3& offset,
                                                std::uint8_t& code) const {
  double d[3] = {offset.x, offset.y, offset.z};
  int weight = 1;  // 3^axis: the axis' digit in the image code
  for (int axis = 0; axis < 3; ++axis, weight *= 3) {
    if (!single_cell_periodic_[axis]) continue;
    const double l = images.length(axis);
    if (d[axis] > 0.5 * l) {
      d[axis] -= l;
      code = static_cast<std::uint8_t>(code - weight);
    } else if (d[axis] < -0.5 * l) {
      d[axis] += l;
      code = static_cast<std::uint8_t>(code + weight);
    }
  }
  offset = Vec3{d[0], d[1], d[2]};
}

void NeighbourFinder::set_up_axis_neighbours(const PeriodicImages& images) {
  for (int axis = 0; axis < 3; ++axis) {
    const int n = cells_[axis];
    single_cell_periodic_[axis] = images.periodic(axis) && n == 1;
    axis_neighbours_[axis].assign(static_cast<std::size_t>(3 * n), AxisNeighbour{});
    for (int c = 0; c < n; ++c) {
      for (int d = -1; d <= 1; ++d) {
        AxisNeighbour& a = axis_neighbours_[axis][static_cast<std::size_t>(3 * c + d + 1)];
        if (n == 1) {
          // One cell: offset 0 only (the caller applies the minimum image if periodic).
          if (d == 0) a.cell = 0;
          continue;
        }
        const int nc = c + d;
        if (nc >= 0 && nc < n) {
          a.cell = nc;
        } else if (images.periodic(axis)) {
          // Across the boundary (n >= 3 here): the partner's image next to the particle.
          a.cell = nc < 0 ? nc + n : nc - n;
          a.image = nc < 0 ? -1 : 1;
          a.shift = a.image * images.length(axis);
        }
      }
    }
  }
}

PairList NeighbourFinder::build_pairs(const std::vector<Vec3>& position,
                                      const std::vector<double>& radius, double skin,
                                      const PeriodicImages& images, int threads,
                                      const PairList& previous) {
  PairList list;
  build_pairs_in_place(position, radius, skin, images, threads, list);
  carry_history(previous.row_start, previous.partner, previous.history, list.row_start,
                list.partner, list.history, threads);
  return list;
}

void NeighbourFinder::build_pairs_in_place(const std::vector<Vec3>& position,
                                           const std::vector<double>& radius, double skin,
                                           const PeriodicImages& images, int threads,
                                           PairList& list, const std::int32_t* exclusion_group) {
  const std::size_t n = position.size();
  double largest_radius = 0.0;
  for (double r : radius) largest_radius = std::max(largest_radius, r);
  bin_particles(position, 2.0 * largest_radius + skin, images);
  set_up_axis_neighbours(images);

  const bool periodic = images.any();
  const bool any_single_cell =
      single_cell_periodic_[0] || single_cell_periodic_[1] || single_cell_periodic_[2];
  row_count_.assign(n, 0);
  thread_partner_.resize(static_cast<std::size_t>(threads));
  thread_image_.resize(static_cast<std::size_t>(threads));

#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int t = omp_get_thread_num();
    std::size_t begin = 0;
    std::size_t end = 0;
    row_range(n, t, threads, begin, end);
    std::vector<std::int32_t>& partners = thread_partner_[static_cast<std::size_t>(t)];
    std::vector<std::uint8_t>& codes = thread_image_[static_cast<std::size_t>(t)];
    partners.clear();
    codes.clear();
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t row_begin = partners.size();
      const Vec3 xi = position[i];
      const double reach_i = radius[i] + skin;
      const std::int32_t cell = particle_cell_[i];
      const int c[3] = {cell % cells_[0], (cell / cells_[0]) % cells_[1],
                        cell / (cells_[0] * cells_[1])};
      const AxisNeighbour* ax = &axis_neighbours_[0][static_cast<std::size_t>(3 * c[0])];
      const AxisNeighbour* ay = &axis_neighbours_[1][static_cast<std::size_t>(3 * c[1])];
      const AxisNeighbour* az = &axis_neighbours_[2][static_cast<std::size_t>(3 * c[2])];
      for (int dz = 0; dz < 3; ++dz) {
        if (az[dz].cell < 0) continue;
        for (int dy = 0; dy < 3; ++dy) {
          if (ay[dy].cell < 0) continue;
          for (int dx = 0; dx < 3; ++dx) {
            if (ax[dx].cell < 0) continue;
            const std::size_t neighbour_cell = static_cast<std::size_t>(
                ax[dx].cell + cells_[0] * (ay[dy].cell + cells_[1] * az[dz].cell));
            const Vec3 shift{ax[dx].shift, ay[dy].shift, az[dz].shift};
            const std::uint8_t cell_code = static_cast<std::uint8_t>(
                (ax[dx].image + 1) + 3 * (ay[dy].image + 1) + 9 * (az[dz].image + 1));
            for (std::int32_t k = cell_start_[neighbour_cell]; k < cell_start_[neighbour_cell + 1];
                 ++k) {
              const std::int32_t j = cell_particles_[k];
              if (static_cast<std::size_t>(j) <= i) continue;
              if (exclusion_group != nullptr && exclusion_group[i] >= 0 &&
                  exclusion_group[j] == exclusion_group[i]) {
                continue;  // members of one clump never interact
              }
              // The image implied by the neighbour cell is the minimum image of any partner
              // within the cutoff (3 or more cells per periodic axis, box >= 2 cutoffs).
              Vec3 offset = (position[j] - xi) + shift;
              std::uint8_t code = cell_code;
              if (any_single_cell) single_cell_minimum_image(images, offset, code);
              const double reach = reach_i + radius[j];
              if (squared_norm(offset) < reach * reach) {
                partners.push_back(j);
                if (periodic) codes.push_back(code);
              }
            }
          }
        }
      }
      // Partners ascending within the row (insertion sort: rows are short). A partner appears
      // once: only one image lies within the cutoff (the box is at least twice the cutoff).
      for (std::size_t a = row_begin + 1; a < partners.size(); ++a) {
        const std::int32_t j = partners[a];
        const std::uint8_t code = periodic ? codes[a] : kNoImageShift;
        std::size_t b = a;
        for (; b > row_begin && partners[b - 1] > j; --b) {
          partners[b] = partners[b - 1];
          if (periodic) codes[b] = codes[b - 1];
        }
        partners[b] = j;
        if (periodic) codes[b] = code;
      }
      row_count_[i] = static_cast<std::int32_t>(partners.size() - row_begin);
    }
  }

  list.row_start.resize(n + 1);
  std::size_t total = 0;
  list.row_start[0] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += static_cast<std::size_t>(row_count_[i]);
    list.row_start[i + 1] = checked_offset(total);
  }
  list.partner.resize(total);
  list.image.resize(periodic ? total : 0);
  std::size_t offset = 0;
  for (int t = 0; t < threads; ++t) {
    const auto& partners = thread_partner_[static_cast<std::size_t>(t)];
    std::copy(partners.begin(), partners.end(),
              list.partner.begin() + static_cast<std::ptrdiff_t>(offset));
    if (periodic) {
      const auto& codes = thread_image_[static_cast<std::size_t>(t)];
      std::copy(codes.begin(), codes.end(), list.image.begin() + static_cast<std::ptrdiff_t>(offset));
    }
    offset += partners.size();
  }
  list.history.assign(total, Vec3{});

  // Transpose: for each particle the pairs in which it is j, in ascending pair order.
  list.partner_row_start.assign(n + 1, 0);
  for (std::int32_t j : list.partner) ++list.partner_row_start[static_cast<std::size_t>(j) + 1];
  for (std::size_t i = 0; i < n; ++i) list.partner_row_start[i + 1] += list.partner_row_start[i];
  list.partner_pairs.resize(total);
  cursor_.assign(list.partner_row_start.begin(), list.partner_row_start.end() - 1);
  for (std::size_t p = 0; p < total; ++p) {
    list.partner_pairs[cursor_[list.partner[p]]++] = static_cast<std::int32_t>(p);
  }
}

WallList NeighbourFinder::build_walls(const std::vector<Vec3>& position,
                                      const std::vector<double>& radius, double skin,
                                      const std::vector<PlaneState>& planes, int threads,
                                      const WallList& previous) {
  const std::size_t n = position.size();
  WallList list;
  list.row_start.assign(n + 1, 0);
  if (planes.empty()) return list;
  std::vector<std::int32_t> count(n, 0);
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t c = 0;
    for (const PlaneState& plane : planes) {
      const double gap = dot(position[i] - plane.point, plane.normal) - radius[i];
      if (gap < skin) ++c;
    }
    count[i] = c;
  }
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += static_cast<std::size_t>(count[i]);
    list.row_start[i + 1] = checked_offset(total);
  }
  list.plane.resize(total);
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t p = list.row_start[i];
    for (std::size_t k = 0; k < planes.size(); ++k) {
      const double gap = dot(position[i] - planes[k].point, planes[k].normal) - radius[i];
      if (gap < skin) list.plane[p++] = static_cast<std::int32_t>(k);
    }
  }
  carry_history(previous.row_start, previous.plane, previous.history, list.row_start, list.plane,
                list.history, threads);
  return list;
}

}  // namespace touchdown::reference_cpu

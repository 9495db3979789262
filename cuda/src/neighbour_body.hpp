#pragma once
// The per-particle work of a neighbour-list rebuild (host and device), and the single-thread
// control decisions. A rebuild: bounds -> grid -> cell keys -> stable radix sort by cell ->
// permute particles into sorted order (the periodic re-sort for locality happens at every
// rebuild) -> cell ranges -> build each row and carry the tangential (and elastic-plastic rolling)
// history of every entry that was already in the particle's old row (matched by the partner's
// identity) -> flip buffers.

#include <cstdint>

#include "layout.hpp"
#include "step_body.hpp"

namespace touchdown::cuda_dem {

/// Wraps one coordinate into [lower, lower + length) and returns the shift applied (the CPU
/// reference's rule, so that both backends wrap to bitwise the same positions).
TD_HOST_DEVICE TD_INLINE double wrap_coordinate(double& x, double lower, double length) {
  double shift = 0.0;
  const double k = floor((x - lower) / length);
  if (k != 0.0) {
    shift = -k * length;
    x += shift;
  }
  if (x >= lower + length) {  // round-off can leave x == upper; the box is half open
    x -= length;
    shift -= length;
  }
  if (x < lower) x = lower;
  return shift;
}

/// Wraps a position into the periodic box; returns the shift applied.
TD_HOST_DEVICE TD_INLINE Vec3 wrap_into_box(Vec3& x, const RunConstants& c) {
  Vec3 shift{};
  if (c.periodic[0] != 0) shift.x = wrap_coordinate(x.x, c.box_lower[0], c.box_length[0]);
  if (c.periodic[1] != 0) shift.y = wrap_coordinate(x.y, c.box_lower[1], c.box_length[1]);
  if (c.periodic[2] != 0) shift.z = wrap_coordinate(x.z, c.box_lower[2], c.box_length[2]);
  return shift;
}

TD_HOST_DEVICE TD_INLINE bool any_periodic(const RunConstants& c) {
  return c.periodic[0] != 0 || c.periodic[1] != 0 || c.periodic[2] != 0;
}

TD_HOST_DEVICE TD_INLINE double axis_value(Vec3 v, int axis) {
  return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}

/// The cell grid for particles inside [lower, upper] (non-periodic axes) and the periodic box.
/// Cells are at least `neighbour_cutoff` wide; when more than `cell_capacity` cells would be
/// needed, they are made coarser (slower, never wrong).
TD_HOST_DEVICE TD_INLINE GridParameters compute_grid(const RunConstants& c, Vec3 lower,
                                                     Vec3 upper) {
  GridParameters g{};
  double cell = c.neighbour_cutoff;
  for (int attempt = 0; attempt < 200; ++attempt) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      double cells;
      if (c.periodic[a] != 0) {
        cells = floor(c.box_length[a] / cell);
        if (cells < 1.0) cells = 1.0;
        g.origin[a] = c.box_lower[a];
        g.inverse_cell_size[a] = cells / c.box_length[a];
      } else {
        double extent = axis_value(upper, a) - axis_value(lower, a);
        if (!(extent >= 0.0)) extent = 0.0;  // also catches NaN
        cells = floor(extent / cell) + 1.0;
        if (cells > 1.0e7) cells = 1.0e7;
        g.origin[a] = axis_value(lower, a);
        g.inverse_cell_size[a] = 1.0 / cell;
      }
      g.cells[a] = static_cast<std::int32_t>(cells);
      total *= cells;
    }
    if (total <= static_cast<double>(c.cell_capacity)) return g;
    const double ratio = cbrt(total / static_cast<double>(c.cell_capacity));
    cell *= ratio > 1.01 ? ratio : 1.01;
  }
  return g;
}

TD_HOST_DEVICE TD_INLINE std::int32_t cell_coordinate(double x, int axis, const GridParameters& g) {
  double u = floor((x - g.origin[axis]) * g.inverse_cell_size[axis]);
  const double top = static_cast<double>(g.cells[axis] - 1);
  if (!(u >= 0.0)) u = 0.0;
  if (u > top) u = top;
  return static_cast<std::int32_t>(u);
}

TD_HOST_DEVICE TD_INLINE std::uint32_t cell_key(std::int32_t cx, std::int32_t cy, std::int32_t cz,
                                                const GridParameters& g) {
  return static_cast<std::uint32_t>((cz * g.cells[1] + cy) * g.cells[0] + cx);
}

TD_HOST_DEVICE TD_INLINE std::uint32_t cell_key_of(Vec3 x, const GridParameters& g) {
  return cell_key(cell_coordinate(x.x, 0, g), cell_coordinate(x.y, 1, g),
                  cell_coordinate(x.z, 2, g), g);
}

/// The distinct cells next to `coordinate` along one axis: `start`, then `span` consecutive cells,
/// wrapped on periodic axes (fewer than 3 cells along a periodic axis are visited once each).
struct AxisSpan {
  std::int32_t start;
  std::int32_t span;
};

TD_HOST_DEVICE TD_INLINE AxisSpan neighbour_span(std::int32_t coordinate, std::int32_t cells,
                                                 bool periodic) {
  if (periodic) {
    if (cells >= 3) return {coordinate - 1, 3};
    return {0, cells};
  }
  const std::int32_t lo = coordinate > 0 ? coordinate - 1 : 0;
  const std::int32_t hi = coordinate + 1 < cells ? coordinate + 1 : cells - 1;
  return {lo, hi - lo + 1};
}

TD_HOST_DEVICE TD_INLINE std::int32_t wrap_cell(std::int32_t c, std::int32_t cells) {
  if (c < 0) return c + cells;
  if (c >= cells) return c - cells;
  return c;
}

/// Step 1 of a rebuild: the cell key of (wrapped) particle k of the current order.
template <typename Real>
TD_HOST_DEVICE TD_INLINE void compute_cell_key(const KernelArguments<Real>& a, std::uint32_t parity,
                                               std::uint32_t k) {
  Vec3 x = position_of(a.state[parity].position_radius[k]);
  wrap_into_box(x, a.constants);
  a.cell_key[k] = cell_key_of(x, a.control->grid);
  a.order[k] = k;
}

/// Step 2 (after the sort): particle k of the new order is old particle order_sorted[k]; it is
/// wrapped into the periodic box. Returns m g . shift, the jump of -m g . x that the wrap hides
/// (the gravitational potential is that of the unwrapped positions).
template <typename Real>
TD_HOST_DEVICE TD_INLINE double permute_particle(const KernelArguments<Real>& a,
                                                 std::uint32_t parity, std::uint32_t list_parity,
                                                 std::uint32_t k) {
  const std::uint32_t old = a.order_sorted[k];
  const ParticleBuffer<Real>& from = a.state[parity];
  const ParticleBuffer<Real>& to = a.state[1u - parity];
  const Double4 p = from.position_radius[old];
  Vec3 x = position_of(p);
  double potential_offset = 0.0;
  const Double4 mass = a.list[list_parity].mass[old];
  if (any_periodic(a.constants)) {
    const Vec3 shift = wrap_into_box(x, a.constants);
    potential_offset = mass.x * dot(a.constants.gravity, shift);
  }
  const Double4 wrapped{x.x, x.y, x.z, p.w};
  to.position_radius[k] = wrapped;
  to.velocity[k] = from.velocity[old];
  to.angular_velocity[k] = from.angular_velocity[old];
  a.list[1u - list_parity].mass[k] = mass;
  const Int2 id = a.list[list_parity].material_id[old];
  a.list[1u - list_parity].material_id[k] = id;
  a.list[1u - list_parity].sorted_of_identity[id.y] = k;
  a.reference_position[k] = wrapped;
  return potential_offset;
}

/// Step 3: first and one-past-last sorted index of each occupied cell.
template <typename Real>
TD_HOST_DEVICE TD_INLINE void mark_cell_range(const KernelArguments<Real>& a, std::uint32_t k) {
  const std::uint32_t n = a.constants.particle_count;
  const std::uint32_t key = a.cell_key_sorted[k];
  if (k == 0 || a.cell_key_sorted[k - 1] != key) a.cell_start[key] = k;
  if (k + 1 == n || a.cell_key_sorted[k + 1] != key) a.cell_end[key] = k + 1;
}

/// Step 4: the new row of sorted particle k (spheres closer than r_i + r_j + skin, planes with a
/// gap below the skin), in the reference's order, then its history carried over from its old row
/// (matched by the partner's identity). Returns the number of entries found, which may exceed
/// the capacity: then the row is incomplete and the caller halts the run.
template <typename Real>
TD_HOST_DEVICE TD_INLINE std::uint32_t build_row(const KernelArguments<Real>& a,
                                                 std::uint32_t parity, std::uint32_t list_parity,
                                                 std::int64_t step, std::uint32_t k) {
  const RunConstants& c = a.constants;
  const GridParameters& g = a.control->grid;
  const std::uint32_t n = c.particle_count;
  const std::uint32_t capacity = c.capacity;
  const ParticleBuffer<Real>& s = a.state[1u - parity];  // already in the new order
  const OrderedBuffer<Real>& row = a.list[1u - list_parity];
  const OrderedBuffer<Real>& old_row = a.list[list_parity];
  const Double4 me = s.position_radius[k];
  const Vec3 x = position_of(me);
  const std::int32_t identity = row.material_id[k].y;
  // Members of one clump never interact (the reference leaves their pairs out of its list).
  const std::int32_t own_clump = c.clumps.count != 0u ? c.clumps.clump_of[identity] : -1;
  std::uint32_t found = 0;

  const std::int32_t cx = cell_coordinate(x.x, 0, g);
  const std::int32_t cy = cell_coordinate(x.y, 1, g);
  const std::int32_t cz = cell_coordinate(x.z, 2, g);
  const AxisSpan sx = neighbour_span(cx, g.cells[0], c.periodic[0] != 0);
  const AxisSpan sy = neighbour_span(cy, g.cells[1], c.periodic[1] != 0);
  const AxisSpan sz = neighbour_span(cz, g.cells[2], c.periodic[2] != 0);
  for (std::int32_t dz = 0; dz < sz.span; ++dz) {
    const std::int32_t qz = wrap_cell(sz.start + dz, g.cells[2]);
    for (std::int32_t dy = 0; dy < sy.span; ++dy) {
      const std::int32_t qy = wrap_cell(sy.start + dy, g.cells[1]);
      for (std::int32_t dx = 0; dx < sx.span; ++dx) {
        const std::int32_t qx = wrap_cell(sx.start + dx, g.cells[0]);
        const std::uint32_t key = cell_key(qx, qy, qz, g);
        const std::uint32_t first = a.cell_start[key];
        if (first == ~0u) continue;
        const std::uint32_t last = a.cell_end[key];
        for (std::uint32_t j = first; j < last; ++j) {
          if (j == k) continue;
          const Double4 other = s.position_radius[j];
          const Vec3 d = separation(x, position_of(other), c);
          const double reach = me.w + other.w + c.skin;
          if (!(squared_norm(d) < reach * reach)) continue;
          if (own_clump >= 0 && c.clumps.clump_of[row.material_id[j].y] == own_clump) continue;
          if (found < capacity) {
            // Insertion into the sorted row (rows are short: a few to a few tens of entries).
            const std::uint32_t key_j = row_key(identity, row.material_id[j].y);
            std::uint32_t e = found;
            while (e > 0) {
              const std::uint32_t before = row.index[static_cast<std::size_t>(e - 1) * n + k];
              if (row_key(identity, row.material_id[before].y) < key_j) break;
              row.index[static_cast<std::size_t>(e) * n + k] = before;
              --e;
            }
            row.index[static_cast<std::size_t>(e) * n + k] = j;
          }
          ++found;
        }
      }
    }
  }
  const double time = step_time(c, step);
  for (std::int32_t p = 0; p < c.plane_count; ++p) {
    const DevicePlane plane = c.planes[p];
    const double gap = dot(x - plane_point_at(plane, time), plane.normal) - me.w;
    if (gap < c.skin) {
      if (found < capacity) {
        row.index[static_cast<std::size_t>(found) * n + k] =
            kPlaneEntryBit | static_cast<std::uint32_t>(p);
      }
      ++found;
    }
  }
  const std::uint32_t entries = found < capacity ? found : capacity;
  row.count[k] = entries;
  if (found > capacity) return found;

  // Carry the history of the entries that were in the old row of the same particle. Both rows
  // are sorted by the same key (row_key for spheres, then the planes), so one merge pass finds
  // every match.
  const std::uint32_t old_k = a.order_sorted[k];
  const std::uint32_t old_entries = old_row.count[old_k];
  const auto key_of = [identity](const OrderedBuffer<Real>& o, std::uint32_t entry) {
    if ((entry & kPlaneEntryBit) != 0u) {
      return (1ull << 32) | static_cast<unsigned long long>(entry & ~kPlaneEntryBit);
    }
    return static_cast<unsigned long long>(row_key(identity, o.material_id[entry].y));
  };
  const auto old_key_at = [&](std::uint32_t f) {
    return f < old_entries ? key_of(old_row, old_row.index[static_cast<std::size_t>(f) * n + old_k])
                           : ~0ull;
  };
  std::uint32_t f = 0;
  unsigned long long old_key = old_key_at(0);
  for (std::uint32_t e = 0; e < entries; ++e) {
    const std::size_t slot = static_cast<std::size_t>(e) * n + k;
    const unsigned long long wanted = key_of(row, row.index[slot]);
    while (old_key < wanted) old_key = old_key_at(++f);
    Real hx = Real(0);
    Real hy = Real(0);
    Real hz = Real(0);
    if (old_key == wanted) {
      const std::size_t old_slot = static_cast<std::size_t>(f) * n + old_k;
      hx = old_row.history_x[old_slot];
      hy = old_row.history_y[old_slot];
      hz = old_row.history_z[old_slot];
    }
    row.history_x[slot] = hx;
    row.history_y[slot] = hy;
    row.history_z[slot] = hz;
    if (c.rolling_history_enabled != 0) {
      // The stored rolling torque travels with the same identity (the reference carries its
      // rolling history beside the tangential one, pairs and planes alike).
      Real mx = Real(0);
      Real my = Real(0);
      Real mz = Real(0);
      if (old_key == wanted) {
        const std::size_t old_slot = static_cast<std::size_t>(f) * n + old_k;
        mx = old_row.rolling_x[old_slot];
        my = old_row.rolling_y[old_slot];
        mz = old_row.rolling_z[old_slot];
      }
      row.rolling_x[slot] = mx;
      row.rolling_y[slot] = my;
      row.rolling_z[slot] = mz;
    }
  }
  return found;
}

/// Single-thread decision after a position update (drift or fused step): make the new state
/// current, count the step, and say whether the list must be rebuilt before the next force
/// evaluation, by the reference's rules: the forced interval divides the step, a particle moved
/// more than half the skin since the last build, or a moving plane moved more than half the skin.
TD_HOST_DEVICE TD_INLINE bool decide_after_position_update(DeviceControl& control,
                                                           const RunConstants& c) {
  control.rebuild_pending = 0u;
  if (control.halt_reason != kHaltNone) return false;
  control.state_parity ^= 1u;
  control.step += 1;
  bool rebuild = control.rebuild_requested != 0u;
  if (c.forced_rebuild_interval > 0 && control.step % c.forced_rebuild_interval == 0) {
    rebuild = true;
  }
  const double elapsed =
      static_cast<double>(control.step - control.last_rebuild_step) * c.time_step;
  for (std::int32_t p = 0; p < c.plane_count; ++p) {
    if (norm(c.planes[p].velocity) * elapsed > c.half_skin) rebuild = true;
  }
  control.rebuild_requested = 0u;
  control.rebuild_pending = rebuild ? 1u : 0u;
  return rebuild;
}

/// Single-thread end of a rebuild: the sorted state and the new rows become current.
TD_HOST_DEVICE TD_INLINE void finish_rebuild(DeviceControl& control) {
  if (control.halt_reason != kHaltNone) return;
  control.state_parity ^= 1u;
  control.list_parity ^= 1u;
  control.rebuilds += 1;
  control.last_rebuild_step = control.step;
  control.rebuild_requested = 0u;
}

/// Single-thread end of a final or initial evaluation (which wrote the other state buffer).
TD_HOST_DEVICE TD_INLINE void finish_evaluation(DeviceControl& control) {
  if (control.halt_reason != kHaltNone) return;
  control.state_parity ^= 1u;
}

}  // namespace touchdown::cuda_dem

#pragma once
/// \file
/// Neighbour search of the CPU reference: a cell list builds a Verlet list with a skin.
///
/// The pair list is a half list (i < j) stored by rows: the pairs of particle i are
/// partner[row_start[i] .. row_start[i+1]), with partners ascending. Its content depends only on
/// the positions (never on the thread count), so every loop over it is deterministic. The
/// tangential history of a pair travels with the pair identity (i, j) from one build to the next.
/// The transpose (for each particle, the pairs in which it is the partner j, ascending) lets the
/// force gather sum each particle's contacts in a fixed order without atomics.

#include <cstdint>
#include <vector>

#include "periodic_images.hpp"
#include "touchdown/core/vec3.hpp"
#include "touchdown/scene.hpp"

namespace touchdown::reference_cpu {

struct PairList {
  std::vector<std::int32_t> row_start;          ///< N + 1 offsets into the pair arrays
  std::vector<std::int32_t> partner;            ///< j > i of each pair
  std::vector<std::uint8_t> image;              ///< periodic image code of j (empty: none)
  std::vector<Vec3> history;                    ///< tangential displacement xi of each pair, m
  /// Stored rolling torque on i of each pair (elastic-plastic rolling law), N m; empty without
  /// such a pair. The finder leaves it alone: CpuDemSimulation::rebuild carries it like history.
  std::vector<Vec3> rolling_history;
  std::vector<std::int32_t> partner_row_start;  ///< N + 1 offsets into partner_pairs
  std::vector<std::int32_t> partner_pairs;      ///< pairs in which the particle is j, ascending

  std::size_t size() const { return partner.size(); }
  std::size_t memory_bytes() const;
};

/// Sphere-plane candidates: the planes near each particle, with their tangential history.
struct WallList {
  std::vector<std::int32_t> row_start;  ///< N + 1 offsets
  std::vector<std::int32_t> plane;      ///< index into Scene::planes
  std::vector<Vec3> history;            ///< tangential displacement of each candidate, m
  /// Stored rolling torque of each candidate (elastic-plastic rolling law), N m; empty without
  /// it. build_walls leaves it empty: CpuDemSimulation::rebuild carries it.
  std::vector<Vec3> rolling_history;

  std::size_t size() const { return plane.size(); }
  std::size_t memory_bytes() const;
};

/// The current position of each plane (moving planes translate), with its normal.
struct PlaneState {
  Vec3 point;
  Vec3 normal;
};

class NeighbourFinder {
 public:
  /// Builds the pairs closer than r_i + r_j + skin (positions wrapped into the periodic box),
  /// carrying each pair's history from `previous` by identity (i, j).
  PairList build_pairs(const std::vector<Vec3>& position, const std::vector<double>& radius,
                       double skin, const PeriodicImages& images, int threads,
                       const PairList& previous);

  /// The same into `list`, reusing its memory (no allocation once the capacity suffices); the
  /// history is left zero for the caller to carry. With `exclusion_group` (one entry per
  /// particle), two particles of the same group >= 0 are never a pair (the members of a clump).
  void build_pairs_in_place(const std::vector<Vec3>& position, const std::vector<double>& radius,
                            double skin, const PeriodicImages& images, int threads,
                            PairList& list, const std::int32_t* exclusion_group = nullptr);

  /// Builds the sphere-plane candidates with a gap below the skin, carrying history by
  /// identity (particle, plane).
  static WallList build_walls(const std::vector<Vec3>& position, const std::vector<double>& radius,
                              double skin, const std::vector<PlaneState>& planes, int threads,
                              const WallList& previous);

  std::size_t memory_bytes() const;

 private:
  void bin_particles(const std::vector<Vec3>& position, double cell_size,
                     const PeriodicImages& images);

  /// The neighbour of a cell coordinate along one axis at offset -1, 0 or +1: its coordinate
  /// (-1: outside a non-periodic grid) and the shift by which a partner there is moved next to
  /// the particle (a box length when the neighbour is across the periodic boundary).
  struct AxisNeighbour {
    int cell = -1;
    double shift = 0.0;
    int image = 0;  ///< -1, 0, +1 box lengths
  };
  void set_up_axis_neighbours(const PeriodicImages& images);
  /// The minimum image along the single-cell periodic axes, updating the image code.
  void single_cell_minimum_image(const PeriodicImages& images, Vec3& offset,
                                 std::uint8_t& code) const;

  int cells_[3] = {1, 1, 1};
  double origin_[3] = {0.0, 0.0, 0.0};
  double cell_size_[3] = {1.0, 1.0, 1.0};
  std::vector<AxisNeighbour> axis_neighbours_[3];  ///< 3 per cell coordinate
  /// Periodic axes of a single cell: there the image is the minimum image of each candidate.
  bool single_cell_periodic_[3] = {false, false, false};
  std::vector<std::int32_t> particle_cell_;   ///< cell of each particle
  std::vector<std::int32_t> cell_start_;      ///< offsets into cell_particles_
  std::vector<std::int32_t> cell_particles_;  ///< particles by cell, ascending within a cell
  // Work space kept between builds, so that a rebuild allocates nothing in steady state.
  std::vector<std::int32_t> row_count_;
  std::vector<std::vector<std::int32_t>> thread_partner_;
  std::vector<std::vector<std::uint8_t>> thread_image_;
  std::vector<std::int32_t> cursor_;
};

/// Copies the history of each new entry from the old entry with the same key in the same row;
/// both rows sorted by key (pairs: partner j; walls: plane index).
void carry_history(const std::vector<std::int32_t>& old_start,
                   const std::vector<std::int32_t>& old_key, const std::vector<Vec3>& old_history,
                   const std::vector<std::int32_t>& new_start,
                   const std::vector<std::int32_t>& new_key, std::vector<Vec3>& new_history,
                   int threads);

}  // namespace touchdown::reference_cpu

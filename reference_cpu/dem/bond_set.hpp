#pragma once
/// \file
/// The parallel bonds of the CPU reference (docs/theory/bonds.md): a fixed list of bonds with
/// their state, updated once per step by the shared law (contact/parallel_bond.hpp), and gathered
/// per particle in a fixed order (bonds in which the particle is i, ascending, then those in which
/// it is j, ascending), so the sums are the same for any thread count. Bonds may start from a state
/// restored from an earlier run (Scene::bonds.state); the set-up evaluation leaves such a state
/// untouched, so a restart continues bitwise.
///
/// While a bond is intact its pair carries the bond force instead of the Hertz contact: after
/// each neighbour-list build, attach() marks the list's pairs that are intact bonds, and a bond
/// that breaks clears its mark in the same step, so the pair is an ordinary contact from then on.
/// With bonds.settings.contact_in_parallel the marks are not used (contact_replaced() is false):
/// the Hertz-Mindlin contact acts on every overlapping pair, bonded or not, beside the bond.

#include <cstdint>
#include <vector>

#include "neighbour_list.hpp"
#include "periodic_images.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/contact/absorbing_boundary.hpp"
#include "touchdown/contact/parallel_bond.hpp"
#include "touchdown/scene.hpp"

namespace touchdown::reference_cpu {

/// What one bond leaves for the gather: the force on i (j gets its negative) and the torques.
struct BondContribution {
  Vec3 force;
  Vec3 torque_i;
  Vec3 torque_j;
};

/// Per-block partial sums of the bond loop.
struct BondBlockTotals {
  double elastic = 0.0;
  double released = 0.0;
  std::int64_t broke = 0;
  double max_frequency_squared = 0.0;
};

class BondSet {
 public:
  /// Validates scene.bonds (naming the key of the first error), takes the explicit list and, with
  /// create_at_start, every pair within the creation tolerance at the scene's positions (wrapped
  /// into the periodic box): the shared host set-up (touchdown/dem_setup/bond_setup.hpp), with
  /// this backend's neighbour finder for the candidates. `masses` are the particles' masses.
  BondSet(const Scene& scene, const std::vector<double>& masses, const PeriodicImages& images,
          int threads);
  BondSet() = default;

  bool empty() const { return bonds_.empty(); }
  std::size_t size() const { return bonds_.size(); }

  /// Marks the pairs of `pairs` that are intact bonds (call after every build of the list).
  void attach(const PairList& pairs);
  /// 1 for each pair of the last attached list that an intact bond joins (the Hertz law skips it).
  const std::vector<std::uint8_t>& bonded_pairs() const { return bonded_pair_; }
  /// True when an intact bond replaces its pair's Hertz contact (the default); false with
  /// bonds.settings.contact_in_parallel (the contact then acts beside the bond).
  bool contact_replaced() const { return !bonds_.empty() && !contact_in_parallel_; }

  /// Updates every intact bond for a step of length dt (0: evaluate the state at set-up) at the
  /// given positions (offsets by minimum image) and half-step velocities.
  void update(const std::vector<Vec3>& position, const std::vector<Vec3>& velocity,
              const std::vector<Vec3>& angular_velocity, const std::vector<double>& radius,
              const PeriodicImages& images, double dt, int threads);

  /// Adds particle i's bond forces and torques (fixed order).
  void add_to_particle(std::size_t i, Vec3& force, Vec3& torque) const;

  /// Pairs (indices into the attached list) whose bond broke in the last update, in bond order;
  /// the Hertz law acts on them in the same step. Empty when the contact acts in parallel.
  const std::vector<std::int32_t>& pairs_broken_now() const { return pairs_broken_now_; }
  /// Books the contact energy that appears at this step's breaks (J; see EnergyReport).
  void add_break_contact_energy(double energy) { break_contact_energy_ += energy; }
  double break_contact_energy() const { return break_contact_energy_; }  ///< J, cumulative

  double elastic_energy() const { return elastic_energy_; }      ///< J, now
  double released_energy() const { return released_energy_; }    ///< J, cumulative
  std::int64_t broken_count() const { return broken_; }            ///< since the start
  std::int64_t intact_count() const { return static_cast<std::int64_t>(bonds_.size()) - broken_; }
  /// Largest omega^2 = max(K_n, 2.5 K_s) / m* over the intact bonds (the stiffest pair mode of two
  /// equal bonded spheres: axial, or shear with rotation), 1/s^2.
  double max_frequency_squared() const { return max_frequency_squared_; }

  /// The bonds as the output sees them.
  std::vector<BondSnapshot> snapshot() const;
  /// The bonds as linear springs (branch vector, K_n, K_s) at the given positions, for the
  /// wave-speed estimate of the absorbing boundary.
  std::vector<SpringBranch> springs(const std::vector<Vec3>& position,
                                    const PeriodicImages& images) const;

  std::size_t memory_bytes() const;

 private:
  std::vector<Bond> bonds_;  ///< i < j, ascending
  std::vector<ParallelBondProperties> properties_;
  std::vector<ParallelBondState> state_;
  std::vector<double> effective_mass_;
  std::vector<double> frequency_squared_;  ///< max(K_n, 2.5 K_s) / m*, fixed per bond
  std::vector<std::int32_t> pair_of_bond_;    ///< index into the attached pair list, or -1
  std::vector<std::uint8_t> bonded_pair_;     ///< per attached pair
  std::vector<std::uint8_t> restored_;        ///< per bond: state restored (empty: none are)
  std::vector<BondContribution> contribution_;
  // Per-particle rows: the bonds in which the particle is i (ascending), then j (ascending).
  std::vector<std::int32_t> row_start_i_, bonds_as_i_;
  std::vector<std::int32_t> row_start_j_, bonds_as_j_;
  std::vector<BondBlockTotals> block_totals_;
  std::vector<std::vector<std::int32_t>> block_broken_pairs_;  ///< per block, this update
  std::vector<std::int32_t> pairs_broken_now_;
  double break_contact_energy_ = 0.0;
  double elastic_energy_ = 0.0;
  double released_energy_ = 0.0;
  std::int64_t broken_ = 0;
  double max_frequency_squared_ = 0.0;
  bool contact_in_parallel_ = false;
};

}  // namespace touchdown::reference_cpu

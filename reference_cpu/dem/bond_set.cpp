#include "bond_set.hpp"

#include <algorithm>
#include <utility>

#include "touchdown/dem_setup/bond_setup.hpp"

namespace touchdown::reference_cpu {
namespace {

/// Bonds per block of the deterministic reductions.
constexpr std::size_t kBondBlock = 512;

/// Rows of a CSR index: for each particle, the bonds whose `end` is that particle, ascending.
void build_rows(const std::vector<Bond>& bonds, std::size_t n, bool by_i,
                std::vector<std::int32_t>& row_start, std::vector<std::int32_t>& members) {
  row_start.assign(n + 1, 0);
  for (const Bond& b : bonds) ++row_start[static_cast<std::size_t>(by_i ? b.particle_i : b.particle_j) + 1];
  for (std::size_t i = 0; i < n; ++i) row_start[i + 1] += row_start[i];
  members.assign(bonds.size(), 0);
  std::vector<std::int32_t> fill(row_start.begin(), row_start.end() - 1);
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const auto end = static_cast<std::size_t>(by_i ? bonds[k].particle_i : bonds[k].particle_j);
    members[static_cast<std::size_t>(fill[end]++)] = static_cast<std::int32_t>(k);
  }
}

}  // namespace

BondSet::BondSet(const Scene& scene, const std::vector<double>& masses,
                 const PeriodicImages& images, int threads) {
  // The checks, the list, the properties and the state at t = 0 (fresh or restored) are the
  // shared host set-up of every backend; the candidates of create_at_start come from this
  // backend's neighbour finder.
  const auto candidates = [&](const std::vector<Vec3>& position, const std::vector<double>& radius,
                              double reach) {
    NeighbourFinder finder;
    const PairList pairs = finder.build_pairs(position, radius, reach, images, threads, PairList{});
    std::vector<Bond> out;
    out.reserve(pairs.size());
    for (std::size_t i = 0; i + 1 < pairs.row_start.size(); ++i) {
      for (std::int32_t p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p) {
        out.push_back({static_cast<std::int32_t>(i), pairs.partner[static_cast<std::size_t>(p)]});
      }
    }
    return out;
  };
  dem_setup::BondSetup setup = dem_setup::make_bond_setup(scene, masses, images, candidates);
  if (!scene.bonds.any()) return;
  contact_in_parallel_ = scene.bonds.settings.contact_in_parallel;
  const std::size_t n = scene.particles.size();
  const std::size_t m = setup.bonds.size();
  bonds_ = std::move(setup.bonds);
  properties_ = std::move(setup.properties);
  state_ = std::move(setup.state);
  restored_ = std::move(setup.restored);
  effective_mass_ = std::move(setup.effective_mass);
  frequency_squared_ = std::move(setup.frequency_squared);
  pair_of_bond_.assign(m, -1);
  contribution_.assign(m, BondContribution{});
  build_rows(bonds_, n, true, row_start_i_, bonds_as_i_);
  build_rows(bonds_, n, false, row_start_j_, bonds_as_j_);
}

void BondSet::attach(const PairList& pairs) {
  if (bonds_.empty()) return;
  bonded_pair_.assign(pairs.size(), 0);
  std::fill(pair_of_bond_.begin(), pair_of_bond_.end(), -1);
  const std::size_t n = row_start_i_.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    // Both rows are ascending in the partner j: one merge walk.
    std::int32_t p = pairs.row_start[i];
    const std::int32_t p_end = pairs.row_start[i + 1];
    for (std::int32_t q = row_start_i_[i]; q < row_start_i_[i + 1]; ++q) {
      const auto k = static_cast<std::size_t>(bonds_as_i_[static_cast<std::size_t>(q)]);
      const std::int32_t j = bonds_[k].particle_j;
      while (p < p_end && pairs.partner[static_cast<std::size_t>(p)] < j) ++p;
      if (p < p_end && pairs.partner[static_cast<std::size_t>(p)] == j) {
        pair_of_bond_[k] = p;
        bonded_pair_[static_cast<std::size_t>(p)] = state_[k].intact ? 1 : 0;
      }
    }
  }
}

void BondSet::update(const std::vector<Vec3>& position, const std::vector<Vec3>& velocity,
                     const std::vector<Vec3>& angular_velocity, const std::vector<double>& radius,
                     const PeriodicImages& images, double dt, int threads) {
  const std::size_t m = bonds_.size();
  if (m == 0) return;
  const auto blocks = static_cast<std::int64_t>((m + kBondBlock - 1) / kBondBlock);
  std::vector<BondBlockTotals>& totals = block_totals_;
  totals.assign(static_cast<std::size_t>(blocks), BondBlockTotals{});
  block_broken_pairs_.resize(static_cast<std::size_t>(blocks));
  pairs_broken_now_.clear();
  std::uint8_t* bonded = bonded_pair_.data();
  const auto body = [&](std::int64_t block) {
    BondBlockTotals t;
    std::vector<std::int32_t>& broken_pairs = block_broken_pairs_[static_cast<std::size_t>(block)];
    broken_pairs.clear();
    const std::size_t begin = static_cast<std::size_t>(block) * kBondBlock;
    const std::size_t end = std::min(m, begin + kBondBlock);
    for (std::size_t k = begin; k < end; ++k) {
      ParallelBondState& state = state_[k];
      if (!state.intact) continue;
      const auto i = static_cast<std::size_t>(bonds_[k].particle_i);
      const auto j = static_cast<std::size_t>(bonds_[k].particle_j);
      BondKinematics kin;
      double lever_i = 0.0, lever_j = 0.0;
      if (!bond_kinematics(dem_setup::bond_offset(position, images, bonds_[k]), radius[i], radius[j],
                           velocity[i], velocity[j], angular_velocity[i], angular_velocity[j], kin,
                           lever_i, lever_j)) {
        // Coincident centres: no bond frame. The overlap check of the step reports the pair.
        contribution_[k] = BondContribution{};
        continue;
      }
      BondResponse r;
      if (dt == 0.0 && !restored_.empty() && restored_[k] != 0) {
        // The set-up evaluation of a restored bond leaves its state exactly as the earlier run
        // left it (no frame rotation, not even the identity's round-off), so a restart
        // continues bitwise: the forces are those the earlier run computed from this state.
        r = restored_bond_response(properties_[k], kin, state);
      } else {
        r = update_parallel_bond(properties_[k], kin, state, dt);
      }
      if (r.broke) {
        contribution_[k] = BondContribution{};
        t.released += r.released_energy;
        ++t.broke;
        if (pair_of_bond_[k] >= 0) {
          bonded[pair_of_bond_[k]] = 0;  // an ordinary contact now
          // Its contact energy at this overlap enters the books (booked after the pair loop).
          if (!contact_in_parallel_) broken_pairs.push_back(pair_of_bond_[k]);
        }
        continue;
      }
      const Vec3 arm = cross(kin.normal, r.shear_force);
      contribution_[k] = BondContribution{r.force, lever_i * arm + r.moment, lever_j * arm - r.moment};
      t.elastic += r.elastic_energy;
      t.max_frequency_squared = std::max(t.max_frequency_squared, frequency_squared_[k]);
    }
    totals[static_cast<std::size_t>(block)] = t;
  };
  // Like the rest of the reference: a single block never enters an OpenMP region.
  if (threads > 1 && blocks > 1) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::int64_t block = 0; block < blocks; ++block) body(block);
  } else {
    for (std::int64_t block = 0; block < blocks; ++block) body(block);
  }
  double elastic = 0.0;
  double max_frequency_squared = 0.0;
  for (const BondBlockTotals& t : totals) {
    elastic += t.elastic;
    released_energy_ += t.released;
    broken_ += t.broke;
    max_frequency_squared = std::max(max_frequency_squared, t.max_frequency_squared);
  }
  for (const std::vector<std::int32_t>& b : block_broken_pairs_) {
    pairs_broken_now_.insert(pairs_broken_now_.end(), b.begin(), b.end());
  }
  elastic_energy_ = elastic;
  max_frequency_squared_ = max_frequency_squared;
}

void BondSet::add_to_particle(std::size_t i, Vec3& force, Vec3& torque) const {
  if (bonds_.empty()) return;
  for (std::int32_t q = row_start_i_[i]; q < row_start_i_[i + 1]; ++q) {
    const BondContribution& c = contribution_[static_cast<std::size_t>(bonds_as_i_[static_cast<std::size_t>(q)])];
    force += c.force;
    torque += c.torque_i;
  }
  for (std::int32_t q = row_start_j_[i]; q < row_start_j_[i + 1]; ++q) {
    const BondContribution& c = contribution_[static_cast<std::size_t>(bonds_as_j_[static_cast<std::size_t>(q)])];
    force -= c.force;
    torque += c.torque_j;
  }
}

std::vector<BondSnapshot> BondSet::snapshot() const {
  std::vector<BondSnapshot> out(bonds_.size());
  for (std::size_t k = 0; k < bonds_.size(); ++k) {
    const ParallelBondState& s = state_[k];
    BondSnapshot& o = out[k];
    o.particle_i = bonds_[k].particle_i;
    o.particle_j = bonds_[k].particle_j;
    o.intact = s.intact;
    o.normal = s.normal;
    o.normal_force = s.normal_force;
    o.shear_force = s.shear_force;
    o.twisting_moment = s.twisting_moment;
    o.bending_moment = s.bending_moment;
    o.tensile_stress = s.intact ? bond_tensile_stress(properties_[k], s) : 0.0;
    o.shear_stress = s.intact ? bond_shear_stress(properties_[k], s) : 0.0;
  }
  return out;
}

std::vector<SpringBranch> BondSet::springs(const std::vector<Vec3>& position,
                                           const PeriodicImages& images) const {
  return dem_setup::bond_springs(bonds_, properties_, state_, position, images);
}

std::size_t BondSet::memory_bytes() const {
  return bonds_.capacity() * sizeof(Bond) + properties_.capacity() * sizeof(ParallelBondProperties) +
         state_.capacity() * sizeof(ParallelBondState) +
         (effective_mass_.capacity() + frequency_squared_.capacity()) * sizeof(double) +
         pair_of_bond_.capacity() * sizeof(std::int32_t) + bonded_pair_.capacity() +
         restored_.capacity() + pairs_broken_now_.capacity() * sizeof(std::int32_t) +
         contribution_.capacity() * sizeof(BondContribution) +
         (row_start_i_.capacity() + bonds_as_i_.capacity() + row_start_j_.capacity() +
          bonds_as_j_.capacity()) *
             sizeof(std::int32_t);
}

}  // namespace touchdown::reference_cpu

// The contact state of a restart (touchdown/contact_history.hpp): read back from the pair and
// wall lists, and given back to them by identity (docs/scene-format.md, "Contact history in
// frames").
#include <fmt/core.h>

#include <algorithm>

#include "cpu_dem_simulation.hpp"

namespace touchdown::reference_cpu {

namespace {

bool is_zero(Vec3 v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

}  // namespace

std::optional<ContactHistory> CpuDemSimulation::read_contact_history() const {
  ContactHistory out;
  const std::size_t n = position_.size();
  const bool rolling = rolling_history_enabled_;
  // Pairs that do not touch, or are bonded, have a zero history (pair_rows clears it), so the
  // nonzero entries are exactly the contacts that carry state.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::int32_t p = pairs_.row_start[i]; p < pairs_.row_start[i + 1]; ++p) {
      const auto q = static_cast<std::size_t>(p);
      const Vec3 xi = pairs_.history[q];
      const Vec3 m = rolling ? pairs_.rolling_history[q] : Vec3{};
      if (is_zero(xi) && is_zero(m)) continue;
      out.pairs.push_back({static_cast<std::int64_t>(i), pairs_.partner[q], xi, m});
    }
    for (std::int32_t w = walls_.row_start[i]; w < walls_.row_start[i + 1]; ++w) {
      const auto q = static_cast<std::size_t>(w);
      const Vec3 xi = walls_.history[q];
      const Vec3 m = rolling ? walls_.rolling_history[q] : Vec3{};
      if (is_zero(xi) && is_zero(m)) continue;
      out.walls.push_back({static_cast<std::int64_t>(i), walls_.plane[q], xi, m});
    }
  }
  out.force_first = 0;
  out.force = force_;
  out.torque = torque_;
  return out;
}

void CpuDemSimulation::restore_contact_history(const ContactHistory& h, bool with_forces) {
  const auto n = static_cast<std::int64_t>(position_.size());
  const bool rolling = rolling_history_enabled_;
  const std::string from = h.source.empty() ? std::string() : " (from " + h.source + ")";
  const auto no_rolling = [&](Vec3 m, const std::string& key) {
    if (!rolling && !is_zero(m)) {
      throw InvalidSceneError(
          fmt::format("{} = ({}, {}, {}) is not zero, but no pair of this scene uses rolling_model "
                      "elastic_plastic (the run that wrote it did)",
                      key, m.x, m.y, m.z));
    }
  };
  // After the set-up evaluation the state of step N is the records and zero elsewhere: the
  // set-up may have given a spring to a contact that had none (its Coulomb cap from full-step
  // damping), so every spring is cleared first. The plane contacts' touch check needs the set-up's
  // springs, so it is taken before.
  std::vector<bool> plane_contact_cleared;
  if (with_forces) {
    plane_contact_cleared.resize(h.walls.size());
    for (std::size_t k = 0; k < h.walls.size(); ++k) {
      const ContactHistory::Wall& c = h.walls[k];
      if (!(c.particle >= 0 && c.particle < n)) continue;  // refused below
      const auto i = static_cast<std::size_t>(c.particle);
      for (std::int32_t w = walls_.row_start[i]; w < walls_.row_start[i + 1]; ++w) {
        if (walls_.plane[static_cast<std::size_t>(w)] == c.plane) {
          plane_contact_cleared[k] = is_zero(walls_.history[static_cast<std::size_t>(w)]);
        }
      }
    }
    std::fill(pairs_.history.begin(), pairs_.history.end(), Vec3{});
    std::fill(pairs_.rolling_history.begin(), pairs_.rolling_history.end(), Vec3{});
    std::fill(walls_.history.begin(), walls_.history.end(), Vec3{});
    std::fill(walls_.rolling_history.begin(), walls_.rolling_history.end(), Vec3{});
  }
  for (std::size_t k = 0; k < h.pairs.size(); ++k) {
    const ContactHistory::Pair& c = h.pairs[k];
    const std::string key = fmt::format("contact_history.pairs[{}]{}", k, from);
    if (!(c.particle_i >= 0 && c.particle_i < c.particle_j && c.particle_j < n)) {
      throw InvalidSceneError(fmt::format("{} = ({}, {}) is not a pair i < j of the {} particles",
                                          key, c.particle_i, c.particle_j, n));
    }
    no_rolling(c.rolling_torque, key + ".rolling_torque");
    const auto i = static_cast<std::size_t>(c.particle_i);
    std::int32_t found = -1;
    for (std::int32_t p = pairs_.row_start[i]; p < pairs_.row_start[i + 1]; ++p) {
      if (pairs_.partner[static_cast<std::size_t>(p)] == c.particle_j) found = p;
    }
    if (found < 0) {
      throw InvalidSceneError(fmt::format(
          "{} = ({}, {}): the particles are not neighbours here (farther apart than the skin), "
          "so they cannot be in contact; the history does not belong to these particles",
          key, c.particle_i, c.particle_j));
    }
    // After the set-up evaluation (same positions as the run at step N, bit for bit): a pair
    // that carried state then touches now.
    if (with_forces && !(contributions_[static_cast<std::size_t>(found)].overlap > 0.0)) {
      throw InvalidSceneError(fmt::format(
          "{} = ({}, {}): the particles do not touch here, so the history does not belong to "
          "these particles",
          key, c.particle_i, c.particle_j));
    }
    pairs_.history[static_cast<std::size_t>(found)] = c.tangential_displacement;
    if (rolling) pairs_.rolling_history[static_cast<std::size_t>(found)] = c.rolling_torque;
  }
  for (std::size_t k = 0; k < h.walls.size(); ++k) {
    const ContactHistory::Wall& c = h.walls[k];
    const std::string key = fmt::format("contact_history.walls[{}]{}", k, from);
    if (!(c.particle >= 0 && c.particle < n)) {
      throw InvalidSceneError(
          fmt::format("{}: particle {} is not one of the {} particles", key, c.particle, n));
    }
    if (!(c.plane >= 0 && static_cast<std::size_t>(c.plane) < planes_.size())) {
      throw InvalidSceneError(fmt::format("{}: planes[{}] does not exist (the scene has {} planes)",
                                          key, c.plane, planes_.size()));
    }
    no_rolling(c.rolling_torque, key + ".rolling_torque");
    const auto i = static_cast<std::size_t>(c.particle);
    std::int32_t found = -1;
    for (std::int32_t w = walls_.row_start[i]; w < walls_.row_start[i + 1]; ++w) {
      if (walls_.plane[static_cast<std::size_t>(w)] == c.plane) found = w;
    }
    if (found < 0) {
      throw InvalidSceneError(fmt::format(
          "{}: particle {} is not near planes[{}] (\"{}\") here, so it cannot touch it; the "
          "history does not belong to this scene",
          key, c.particle, c.plane, planes_[static_cast<std::size_t>(c.plane)].name));
    }
    // The set-up evaluation clears the spring of a plane contact that does not touch.
    if (with_forces && !is_zero(c.tangential_displacement) && plane_contact_cleared[k]) {
      throw InvalidSceneError(fmt::format(
          "{}: particle {} does not touch planes[{}] (\"{}\") here, so the history does not "
          "belong to this scene",
          key, c.particle, c.plane, planes_[static_cast<std::size_t>(c.plane)].name));
    }
    walls_.history[static_cast<std::size_t>(found)] = c.tangential_displacement;
    if (rolling) walls_.rolling_history[static_cast<std::size_t>(found)] = c.rolling_torque;
  }
  const auto count = static_cast<std::int64_t>(h.force.size());
  if (h.force_first < 0 || h.force_first + count > n || h.torque.size() != h.force.size()) {
    throw InvalidSceneError(fmt::format(
        "contact_history{}: forces of particles {} .. {} ({} torques) for a scene of {} particles",
        from, h.force_first, h.force_first + count - 1, h.torque.size(), n));
  }
  if (!with_forces) return;
  for (std::int64_t k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(h.force_first + k);
    // A clump member's loads enter its body's, which the set-up evaluated (not restored).
    if (!clump_of_.empty() && clump_of_[i] >= 0) continue;
    force_[i] = h.force[static_cast<std::size_t>(k)];
    torque_[i] = h.torque[static_cast<std::size_t>(k)];
  }
}

}  // namespace touchdown::reference_cpu

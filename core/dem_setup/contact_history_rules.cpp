// The rules of a restart's contact history, shared by the DEM backends (one implementation, one
// set of messages: the reference's, reference_cpu/dem/contact_history_state.cpp before the move).
#include "touchdown/dem_setup/contact_history_rules.hpp"

#include <fmt/core.h>

#include <string>

#include "touchdown/errors.hpp"

namespace touchdown::dem_setup {

namespace {

bool is_zero(Vec3 v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

}  // namespace

void check_contact_history(const ContactHistory& h, std::int64_t n,
                           const std::vector<Plane>& planes, bool rolling,
                           bool after_setup_evaluation, const ContactHistoryLists& lists) {
  const std::string from = h.source.empty() ? std::string() : " (from " + h.source + ")";
  const auto no_rolling = [&](Vec3 m, const std::string& key) {
    if (!rolling && !is_zero(m)) {
      throw InvalidSceneError(
          fmt::format("{} = ({}, {}, {}) is not zero, but no pair of this scene uses rolling_model "
                      "elastic_plastic (the run that wrote it did)",
                      key, m.x, m.y, m.z));
    }
  };
  for (std::size_t k = 0; k < h.pairs.size(); ++k) {
    const ContactHistory::Pair& c = h.pairs[k];
    const std::string key = fmt::format("contact_history.pairs[{}]{}", k, from);
    if (!(c.particle_i >= 0 && c.particle_i < c.particle_j && c.particle_j < n)) {
      throw InvalidSceneError(fmt::format("{} = ({}, {}) is not a pair i < j of the {} particles",
                                          key, c.particle_i, c.particle_j, n));
    }
    no_rolling(c.rolling_torque, key + ".rolling_torque");
    if (!lists.are_neighbours(c.particle_i, c.particle_j)) {
      throw InvalidSceneError(fmt::format(
          "{} = ({}, {}): the particles are not neighbours here (farther apart than the skin), "
          "so they cannot be in contact; the history does not belong to these particles",
          key, c.particle_i, c.particle_j));
    }
    // After the set-up evaluation (same positions as the run at step N, bit for bit): a pair
    // that carried state then touches now.
    if (after_setup_evaluation && !lists.touch(c.particle_i, c.particle_j)) {
      throw InvalidSceneError(fmt::format(
          "{} = ({}, {}): the particles do not touch here, so the history does not belong to "
          "these particles",
          key, c.particle_i, c.particle_j));
    }
  }
  for (std::size_t k = 0; k < h.walls.size(); ++k) {
    const ContactHistory::Wall& c = h.walls[k];
    const std::string key = fmt::format("contact_history.walls[{}]{}", k, from);
    if (!(c.particle >= 0 && c.particle < n)) {
      throw InvalidSceneError(
          fmt::format("{}: particle {} is not one of the {} particles", key, c.particle, n));
    }
    if (!(c.plane >= 0 && static_cast<std::size_t>(c.plane) < planes.size())) {
      throw InvalidSceneError(fmt::format("{}: planes[{}] does not exist (the scene has {} planes)",
                                          key, c.plane, planes.size()));
    }
    no_rolling(c.rolling_torque, key + ".rolling_torque");
    const std::string& plane_name = planes[static_cast<std::size_t>(c.plane)].name;
    if (!lists.is_near_plane(c.particle, c.plane)) {
      throw InvalidSceneError(fmt::format(
          "{}: particle {} is not near planes[{}] (\"{}\") here, so it cannot touch it; the "
          "history does not belong to this scene",
          key, c.particle, c.plane, plane_name));
    }
    // The set-up evaluation clears the spring of a plane contact that does not touch.
    if (after_setup_evaluation && !is_zero(c.tangential_displacement) &&
        lists.plane_spring_cleared(c.particle, c.plane)) {
      throw InvalidSceneError(fmt::format(
          "{}: particle {} does not touch planes[{}] (\"{}\") here, so the history does not "
          "belong to this scene",
          key, c.particle, c.plane, plane_name));
    }
  }
  const auto count = static_cast<std::int64_t>(h.force.size());
  if (h.force_first < 0 || h.force_first + count > n || h.torque.size() != h.force.size()) {
    throw InvalidSceneError(fmt::format(
        "contact_history{}: forces of particles {} .. {} ({} torques) for a scene of {} particles",
        from, h.force_first, h.force_first + count - 1, h.torque.size(), n));
  }
}

}  // namespace touchdown::dem_setup

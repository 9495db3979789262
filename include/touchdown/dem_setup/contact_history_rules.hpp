#pragma once
/// \file
/// The rules of a restart's contact history (Scene::contact_history, docs/scene-format.md,
/// "Contact history in frames") that every DEM backend applies with the same messages: which
/// restored entry is refused, and why, naming contact_history.pairs[k] / walls[k], the field and
/// the source file and frame. Host only. The facts that depend on a backend's lists (neighbours,
/// touching, near a plane) come through ContactHistoryLists; putting the entries into the slots
/// stays with the backend.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "touchdown/contact_history.hpp"
#include "touchdown/scene.hpp"

namespace touchdown::dem_setup {

/// What a backend's contact lists say of a restored entry, asked after its build (the touch
/// queries only after the set-up evaluation). Every index passed is in range.
class ContactHistoryLists {
 public:
  virtual ~ContactHistoryLists() = default;
  /// Particles i < j are in each other's neighbour lists (within the skin).
  [[nodiscard]] virtual bool are_neighbours(std::int64_t i, std::int64_t j) const = 0;
  /// Neighbours i < j overlap at the set-up positions (the run's of step N, bit for bit).
  [[nodiscard]] virtual bool touch(std::int64_t i, std::int64_t j) const = 0;
  /// The particle's list holds plane `plane`.
  [[nodiscard]] virtual bool is_near_plane(std::int64_t particle, std::int32_t plane) const = 0;
  /// The set-up evaluation left the spring of this listed plane contact zero (it does not touch).
  [[nodiscard]] virtual bool plane_spring_cleared(std::int64_t particle,
                                                  std::int32_t plane) const = 0;
};

/// Throws InvalidSceneError for the first entry of `history` the scene cannot take, in this order:
/// each pair (i < j in range; no rolling torque unless `rolling_history_enabled`; neighbours; and
/// `after_setup_evaluation`, touching), then each plane contact (particle and plane in range; no
/// rolling torque; near the plane; and after the set-up evaluation, a nonzero spring only where
/// the contact touches), then the forces' particle range and the torques' count.
void check_contact_history(const ContactHistory& history, std::int64_t particle_count,
                           const std::vector<Plane>& planes, bool rolling_history_enabled,
                           bool after_setup_evaluation, const ContactHistoryLists& lists);

/// Whether a restart's force and torque of `particle` replace the set-up evaluation's: not for a
/// clump member, whose loads enter its body's, which the set-up evaluated. `clump_of`: [n] the
/// particle's clump or -1, or empty without clumps.
[[nodiscard]] inline bool takes_restored_loads(const std::vector<std::int32_t>& clump_of,
                                               std::size_t particle) {
  return clump_of.empty() || clump_of[particle] < 0;
}

}  // namespace touchdown::dem_setup

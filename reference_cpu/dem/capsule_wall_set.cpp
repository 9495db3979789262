#include "capsule_wall_set.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/core.h>

#include "touchdown/errors.hpp"

namespace touchdown::reference_cpu {
namespace {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct Box {
  Vec3 lower{1e300, 1e300, 1e300};
  Vec3 upper{-1e300, -1e300, -1e300};
  void grow(Vec3 p) {
    lower = {std::min(lower.x, p.x), std::min(lower.y, p.y), std::min(lower.z, p.z)};
    upper = {std::max(upper.x, p.x), std::max(upper.y, p.y), std::max(upper.z, p.z)};
  }
  bool reaches(Vec3 p, double r) const {
    return p.x >= lower.x - r && p.x <= upper.x + r && p.y >= lower.y - r && p.y <= upper.y + r &&
           p.z >= lower.z - r && p.z <= upper.z + r;
  }
};

/// Node velocities or angular velocities of a chain from the scene: empty means at rest.
std::vector<Vec3> node_rates(const std::vector<Vec3>& given, std::size_t nodes,
                             const std::string& key, const char* field) {
  if (given.empty()) return std::vector<Vec3>(nodes, Vec3{});
  if (given.size() != nodes) {
    throw InvalidSceneError(fmt::format("{}.{} has {} entries but the chain has {} nodes", key,
                                        field, given.size(), nodes));
  }
  for (std::size_t v = 0; v < nodes; ++v) {
    if (!finite(given[v])) {
      throw InvalidSceneError(fmt::format("{}.{}[{}] is not finite", key, field, v));
    }
  }
  return given;
}

}  // namespace

CapsuleWallSet::CapsuleWallSet(const Scene& scene) {
  for (std::size_t k = 0; k < scene.capsules.size(); ++k) {
    const CapsuleChain& in = scene.capsules[k];
    const std::string key = fmt::format("capsules[{}]", k);
    const std::string named = fmt::format("(chain \"{}\")", in.name);
    if (in.material < 0 || static_cast<std::size_t>(in.material) >= scene.materials.size()) {
      throw InvalidSceneError(fmt::format("{}.material = {} names no material (the scene has {}) {}",
                                          key, in.material, scene.materials.size(), named));
    }
    if (in.segments.empty()) throw InvalidSceneError(fmt::format("{}.segments is empty {}", key, named));
    if (in.radii.size() != in.segments.size()) {
      throw InvalidSceneError(fmt::format("{}.radii has {} entries but {}.segments has {} {}", key,
                                          in.radii.size(), key, in.segments.size(), named));
    }
    Chain c;
    c.name = in.name;
    c.material = in.material;
    c.positions = in.nodes;
    for (std::size_t v = 0; v < in.nodes.size(); ++v) {
      if (!finite(in.nodes[v])) {
        throw InvalidSceneError(fmt::format("{}.nodes[{}] is not finite {}", key, v, named));
      }
    }
    c.velocities = node_rates(in.node_velocities, in.nodes.size(), key, "node_velocities");
    c.angular_velocities =
        node_rates(in.node_angular_velocities, in.nodes.size(), key, "node_angular_velocities");
    for (std::size_t s = 0; s < in.segments.size(); ++s) {
      const double rho = in.radii[s];
      if (!(rho > 0.0) || !std::isfinite(rho)) {
        throw InvalidSceneError(
            fmt::format("{}.radii[{}] = {} must be > 0 and finite {}", key, s, rho, named));
      }
      for (std::int32_t id : in.segments[s]) {
        if (id < 0 || static_cast<std::size_t>(id) >= in.nodes.size()) {
          throw InvalidSceneError(fmt::format("{}.segments[{}] names node {}, but the chain has {} "
                                              "nodes {}",
                                              key, s, id, in.nodes.size(), named));
        }
      }
      const Vec3 a = in.nodes[static_cast<std::size_t>(in.segments[s][0])];
      const Vec3 b = in.nodes[static_cast<std::size_t>(in.segments[s][1])];
      // No axis direction: the closest-point parameter t would divide by zero.
      if (!(squared_norm(b - a) > 0.0)) {
        throw InvalidSceneError(fmt::format("{}.segments[{}] = ({}, {}) has zero length {}", key, s,
                                            in.segments[s][0], in.segments[s][1], named));
      }
      c.segment_nodes.push_back(in.segments[s][0]);
      c.segment_nodes.push_back(in.segments[s][1]);
      c.radii.push_back(rho);
      c.largest_radius = std::max(c.largest_radius, rho);
    }
    const int node_count = static_cast<int>(c.positions.size());
    const int segment_count = static_cast<int>(c.radii.size());
    c.node_segment_start.resize(static_cast<std::size_t>(node_count) + 1);
    c.node_segments.resize(c.segment_nodes.size());
    build_node_segments(c.segment_nodes.data(), segment_count, node_count,
                        c.node_segment_start.data(), c.node_segments.data());
    chains_.push_back(std::move(c));
  }
  if (!chains_.empty()) slot_of_particle_.assign(scene.particles.size(), -1);
}

void CapsuleWallSet::set_motion(std::size_t chain, const std::vector<Vec3>& positions,
                                const std::vector<Vec3>& velocities,
                                const std::vector<Vec3>& angular_velocities) {
  if (chain >= chains_.size()) {
    throw InvalidSceneError(fmt::format(
        "set_capsule_motion: capsules[{}] does not exist (the scene has {} capsule chains)", chain,
        chains_.size()));
  }
  Chain& c = chains_[chain];
  const std::size_t nodes = c.positions.size();
  if (positions.size() != nodes || velocities.size() != nodes ||
      angular_velocities.size() != nodes) {
    throw InvalidSceneError(fmt::format(
        "set_capsule_motion: capsules[{}] (\"{}\") has {} nodes; got {} positions, {} velocities "
        "and {} angular velocities",
        chain, c.name, nodes, positions.size(), velocities.size(), angular_velocities.size()));
  }
  for (std::size_t v = 0; v < nodes; ++v) {
    if (!finite(positions[v]) || !finite(velocities[v]) || !finite(angular_velocities[v])) {
      throw InvalidSceneError(fmt::format(
          "set_capsule_motion: capsules[{}] (\"{}\") node {} has a non-finite position, velocity "
          "or angular velocity",
          chain, c.name, v));
    }
  }
  for (std::size_t s = 0; s < c.radii.size(); ++s) {
    const Vec3 a = positions[static_cast<std::size_t>(c.segment_nodes[2 * s])];
    const Vec3 b = positions[static_cast<std::size_t>(c.segment_nodes[2 * s + 1])];
    if (!(squared_norm(b - a) > 0.0)) {
      throw InvalidSceneError(fmt::format(
          "set_capsule_motion: capsules[{}] (\"{}\").segments[{}] has zero length (its nodes "
          "coincide)",
          chain, c.name, s));
    }
  }
  c.positions = positions;
  c.velocities = velocities;
  c.angular_velocities = angular_velocities;
}

CapsuleWallSet::Alarm CapsuleWallSet::evaluate(const std::vector<Vec3>& position,
                                               const std::vector<Vec3>& velocity,
                                               const std::vector<Vec3>& angular_velocity,
                                               const std::vector<double>& radius,
                                               const std::vector<double>& mass,
                                               const std::vector<std::int32_t>& material,
                                               const std::vector<PairProperties>& pair_table,
                                               std::size_t material_count, double history_dt) {
  Alarm alarm;
  for (std::int64_t i : touched_particles_) slot_of_particle_[static_cast<std::size_t>(i)] = -1;
  touched_particles_.clear();
  contributions_.clear();
  records_.clear();
  if (chains_.empty()) return alarm;

  // Bounding boxes of the chains (grown by their largest tube radius) and of their elements
  // (grown by the element's radius) at this step.
  std::vector<Box> chain_box(chains_.size());
  std::vector<std::vector<Box>> segment_box(chains_.size());
  for (std::size_t k = 0; k < chains_.size(); ++k) {
    const Chain& c = chains_[k];
    segment_box[k].resize(c.radii.size());
    for (std::size_t s = 0; s < c.radii.size(); ++s) {
      const Vec3 grow{c.radii[s], c.radii[s], c.radii[s]};
      for (int e = 0; e < 2; ++e) {
        const Vec3 x = c.positions[static_cast<std::size_t>(c.segment_nodes[2 * s + static_cast<std::size_t>(e)])];
        segment_box[k][s].grow(x - grow);
        segment_box[k][s].grow(x + grow);
        chain_box[k].grow(x - grow);
        chain_box[k].grow(x + grow);
      }
    }
  }

  std::vector<ParticleHistory> next_history;
  std::size_t cursor = 0;  // into history_, sorted by (particle, chain) like the visiting order
  std::vector<int> candidates;
  CapsuleContactHistory new_history[kMaxCapsuleContactsPerSphere];
  CapsuleChainContactResult results[kMaxCapsuleContactsPerSphere];
  for (std::size_t i = 0; i < position.size(); ++i) {
    const Vec3 centre = position[i];
    const double r = radius[i];
    const std::int64_t id = static_cast<std::int64_t>(i);
    CapsuleParticleContribution sum;  // this particle's, over the chains in order
    for (std::size_t k = 0; k < chains_.size(); ++k) {
      if (!chain_box[k].reaches(centre, r)) continue;
      const Chain& c = chains_[k];
      candidates.clear();
      for (std::size_t s = 0; s < segment_box[k].size(); ++s) {
        if (segment_box[k][s].reaches(centre, r)) candidates.push_back(static_cast<int>(s));
      }
      if (candidates.empty()) continue;
      // The old history of (i, k), if any: history_ is in visiting order, so a cursor finds it.
      const std::int32_t chain_id = static_cast<std::int32_t>(k);
      while (cursor < history_.size() &&
             (history_[cursor].particle < id ||
              (history_[cursor].particle == id && history_[cursor].chain < chain_id))) {
        ++cursor;
      }
      const CapsuleContactHistory* old = nullptr;
      int old_count = 0;
      if (cursor < history_.size() && history_[cursor].particle == id &&
          history_[cursor].chain == chain_id) {
        old = history_[cursor].contacts;
        old_count = history_[cursor].count;
      }
      const CapsuleChainView view{c.positions.data(),     c.velocities.data(),
                                  c.angular_velocities.data(), c.segment_nodes.data(),
                                  c.radii.data(),         c.node_segment_start.data(),
                                  c.node_segments.data()};
      const PairProperties& pair =
          pair_table[static_cast<std::size_t>(material[i]) * material_count +
                     static_cast<std::size_t>(c.material)];
      const int kept = sphere_capsule_chain_contacts(
          centre, r, mass[i], velocity[i], angular_velocity[i], view, candidates.data(),
          static_cast<int>(candidates.size()), pair, history_dt, old, old_count, new_history,
          results, sum);
      if (kept < 0) {
        if (alarm.over_capacity_particle < 0) {
          alarm.over_capacity_particle = id;
          alarm.over_capacity_chain = chain_id;
        }
        continue;
      }
      if (kept == 0) continue;

      ParticleHistory h;
      h.particle = id;
      h.chain = chain_id;
      h.count = kept;
      std::copy(new_history, new_history + kept, h.contacts);
      next_history.push_back(h);

      for (int q = 0; q < kept; ++q) {
        const CapsuleChainContactResult& res = results[q];
        const ContactResponse& resp = res.response;
        const double rho = c.radii[static_cast<std::size_t>(res.segment)];
        const double ratio = res.overlap / std::min(r, rho);
        if (ratio > alarm.worst_overlap_ratio) {
          alarm.worst_overlap_ratio = ratio;
          alarm.worst_particle = id;
          alarm.worst_chain = chain_id;
          alarm.worst_segment = res.segment;
        }
        alarm.max_frequency_squared =
            std::max(alarm.max_frequency_squared, resp.normal_stiffness / mass[i]);
        if (alarm.first_non_finite < 0 && !(finite(resp.force) && finite(res.torque))) {
          alarm.first_non_finite = id;
          alarm.non_finite_chain = chain_id;
          alarm.non_finite_segment = res.segment;
        }
        CapsuleContactForce record;
        record.chain = chain_id;
        record.segment = res.segment;
        record.particle = id;
        record.point = res.geometry.contact_point;
        record.axis_point = res.geometry.axis_point;
        record.axis_parameter = res.geometry.axis_parameter;
        record.force = -resp.force;
        record.torque = -resp.rolling_torque;
        record.overlap = res.overlap;
        records_.push_back(record);
      }
    }
    if (sum.contacts > 0) {
      slot_of_particle_[i] = static_cast<std::int32_t>(contributions_.size());
      contributions_.push_back(sum);
      touched_particles_.push_back(id);
    }
  }
  history_ = std::move(next_history);
  return alarm;
}

std::size_t CapsuleWallSet::memory_bytes() const {
  std::size_t bytes = slot_of_particle_.capacity() * sizeof(std::int32_t) +
                      history_.capacity() * sizeof(ParticleHistory) +
                      contributions_.capacity() * sizeof(CapsuleParticleContribution) +
                      records_.capacity() * sizeof(CapsuleContactForce) +
                      touched_particles_.capacity() * sizeof(std::int64_t);
  for (const Chain& c : chains_) {
    bytes += (c.positions.capacity() + c.velocities.capacity() + c.angular_velocities.capacity()) *
                 sizeof(Vec3) +
             c.radii.capacity() * sizeof(double) +
             (c.segment_nodes.capacity() + c.node_segment_start.capacity() +
              c.node_segments.capacity()) *
                 sizeof(int);
  }
  return bytes;
}

}  // namespace touchdown::reference_cpu

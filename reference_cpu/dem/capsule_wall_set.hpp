#pragma once
/// \file
/// Capsule (beam) walls of the CPU reference (Scene::capsules; docs/theory/coupling.md section 2):
/// struts as chains of beam elements, each the capsule of its axis segment swept by the tube's
/// outer radius, moved every step by a coupled solver (set_motion) and read back as contact forces
/// at the mid-overlap points (contacts), for the beams' nodal loads.
///
/// Each step, after the drift and before the gather, evaluate() finds the particles near each
/// chain (bounding box of its nodes grown by its largest tube radius and the particle's radius),
/// their candidate elements (the element's box grown by its radius and the particle's), and
/// evaluates every particle's contacts with sphere_capsule_chain_contacts() (the shared kernel of
/// include/touchdown/contact/sphere_capsule_chain.hpp: genuine contacts at shared nodes, shallow
/// bends, history across elements, Hertz-Mindlin). The gather then adds each particle's sum like
/// its mesh contacts. Particles are visited in index order and each writes only its own entry, so
/// the results do not depend on the thread count (the pass runs serially: the particles near the
/// struts are few next to the bed).

#include <cstdint>
#include <string>
#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/contact/sphere_capsule_chain.hpp"
#include "touchdown/scene.hpp"

namespace touchdown::reference_cpu {

class CapsuleWallSet {
 public:
  CapsuleWallSet() = default;
  /// Validates Scene::capsules (InvalidSceneError naming "capsules[k].segments[j]",
  /// "capsules[k].radii", ...) and sets them up.
  explicit CapsuleWallSet(const Scene& scene);

  bool empty() const { return chains_.empty(); }
  std::size_t chain_count() const { return chains_.size(); }
  const std::string& name(std::size_t chain) const { return chains_[chain].name; }

  /// Throws InvalidSceneError for a wrong chain index, wrong array sizes, non-finite values or an
  /// element whose two nodes coincide.
  void set_motion(std::size_t chain, const std::vector<Vec3>& positions,
                  const std::vector<Vec3>& velocities,
                  const std::vector<Vec3>& angular_velocities);

  /// What an evaluation found that may stop the run.
  struct Alarm {
    std::int64_t over_capacity_particle = -1;  ///< first particle touching too many elements
    std::int32_t over_capacity_chain = -1;
    /// Largest overlap / min(particle radius, tube radius) of any capsule contact, and where.
    double worst_overlap_ratio = 0.0;
    std::int64_t worst_particle = -1;
    std::int32_t worst_chain = -1;
    std::int32_t worst_segment = -1;
    double max_frequency_squared = 0.0;  ///< S_n / m of the stiffest capsule contact
    std::int64_t first_non_finite = -1;  ///< first particle with a non-finite capsule force
    std::int32_t non_finite_chain = -1;
    std::int32_t non_finite_segment = -1;
  };

  /// Evaluates all capsule contacts at the given particle state; `history_dt` is the step the
  /// tangential history advances by (0 at setup).
  Alarm evaluate(const std::vector<Vec3>& position, const std::vector<Vec3>& velocity,
                 const std::vector<Vec3>& angular_velocity, const std::vector<double>& radius,
                 const std::vector<double>& mass, const std::vector<std::int32_t>& material,
                 const std::vector<PairProperties>& pair_table, std::size_t material_count,
                 double history_dt);

  /// The sum of particle i's capsule contacts, or nullptr when it touches none.
  const CapsuleParticleContribution* contribution(std::size_t i) const {
    const std::int32_t slot = slot_of_particle_.empty() ? -1 : slot_of_particle_[i];
    return slot < 0 ? nullptr : &contributions_[static_cast<std::size_t>(slot)];
  }

  /// The contacts of the last evaluation, in particle order, then chain, then contact order.
  const std::vector<CapsuleContactForce>& contacts() const { return records_; }

  std::size_t memory_bytes() const;

 private:
  struct Chain {
    std::string name;
    std::vector<Vec3> positions;
    std::vector<Vec3> velocities;
    std::vector<Vec3> angular_velocities;
    std::vector<int> segment_nodes;  // 2 per element
    std::vector<double> radii;
    std::vector<int> node_segment_start;
    std::vector<int> node_segments;
    double largest_radius = 0.0;
    int material = 0;
  };
  /// History of one particle with one chain, kept between steps.
  struct ParticleHistory {
    std::int64_t particle = 0;
    std::int32_t chain = 0;
    std::int32_t count = 0;
    CapsuleContactHistory contacts[kMaxCapsuleContactsPerSphere];
  };

  std::vector<Chain> chains_;
  std::vector<ParticleHistory> history_;         // sorted by (particle, chain)
  std::vector<std::int32_t> slot_of_particle_;   // -1 or index into contributions_
  std::vector<std::int64_t> touched_particles_;  // particles with a slot at the last evaluation
  std::vector<CapsuleParticleContribution> contributions_;
  std::vector<CapsuleContactForce> records_;
};

}  // namespace touchdown::reference_cpu

#pragma once
// The per-particle work of the capsule (beam) chain walls (host and device), in two passes
// before every force evaluation, after the triangle-mesh passes (the reference's order):
// 1. clear_wall_slots and scan_capsule_particle, one thread per sorted particle k: clears its share
//    of the new slots (by flat index, coalesced) and k's contribution
//    and tells whether its centre lies in the box of some chain grown by its radius (on the
//    device those particles are listed for pass 2; the others have no capsule contact).
// 2. evaluate_capsule_particle_team, a team of lanes per listed particle (a warp on the device,
//    one thread in the host emulation): for each chain whose grown box holds the centre, the
//    lanes test the elements' grown boxes (ascending), then run the stages of the shared routine
//    sphere_capsule_chain_contacts (contact/sphere_capsule_chain.hpp): the per-candidate and
//    per-contact stages spread over the lanes, the serial ones (selection, history matching, the
//    sums) on lane 0, in the order the routine runs them, so the results are the reference's bit
//    for bit. It writes the kept contacts (history and record) to the other pool and the sum of
//    the particle's contacts for the gather (step_body.hpp adds it after the mesh contribution).
//
// The candidates are the elements whose box (capsule box grown by the sphere radius) holds the
// centre, in ascending order: every element the sphere touches is among them, and a candidate it
// does not touch adds nothing, so the result does not depend on how generous the cull is.

#include <cstdint>

#include "layout.hpp"
#include "mesh_body.hpp"
#include "step_body.hpp"
#include "touchdown/contact/sphere_capsule_chain.hpp"

namespace touchdown::cuda_dem {

/// What a capsule evaluation of one particle reports (lane 0's terms; the others stay empty).
struct CapsuleThreadTerms {
  unsigned long long alarm = ~0ull;  ///< smallest mesh_alarm_key (kind, identity, chain)
  bool pool_overflow = false;
  bool candidates_overflow = false;
  std::uint32_t needed = 0;  ///< entries asked for when the pool overflowed

  TD_HOST_DEVICE TD_INLINE void flag(std::uint32_t kind, std::int32_t identity,
                                     std::int32_t chain) {
    const unsigned long long key = mesh_alarm_key(kind, identity, chain);
    if (key < alarm) alarm = key;
  }
};

/// The scratch of one team for one particle and chain (shared memory on the device). Plain data.
struct CapsuleScratch {
  int candidates[kMaxCapsuleCandidates];
  SphereCapsuleContact touching[kMaxCapsuleContactsPerSphere];
  MeshFeature features[kMaxCapsuleContactsPerSphere];
  int segments[kMaxCapsuleContactsPerSphere];
  bool genuine[kMaxCapsuleContactsPerSphere];
  bool left_out[kMaxCapsuleContactsPerSphere];
  MeshFeature new_features[kMaxCapsuleContactsPerSphere];
  Vec3 new_points[kMaxCapsuleContactsPerSphere];
  int kept_index[kMaxCapsuleContactsPerSphere];
  MeshFeature old_features[kMaxCapsuleContactsPerSphere];
  Vec3 old_points[kMaxCapsuleContactsPerSphere];
  int source[kMaxCapsuleContactsPerSphere];
  bool old_used[kMaxCapsuleContactsPerSphere];
  CapsuleChainContactResult results[kMaxCapsuleContactsPerSphere];
  int kept;            ///< lane 0 to all: contacts kept
  std::uint32_t base;  ///< lane 0 to all: their first pool entry
  std::uint32_t pad[2];
};

/// The shared routine's view of a device chain.
TD_HOST_DEVICE TD_INLINE CapsuleChainView chain_view(const DeviceCapsuleChain& chain) {
  CapsuleChainView view;
  view.positions = chain.positions;
  view.velocities = chain.velocities;
  view.angular_velocities = chain.angular_velocities;
  view.segment_nodes = chain.segment_nodes;
  view.radii = chain.radii;
  view.node_segment_start = chain.node_segment_start;
  view.node_segments = chain.node_segments;
  return view;
}

/// Pass 1 for sorted particle k (after clear_wall_slots of the capsule slots, mesh_body.hpp):
/// clears its contribution and returns whether its centre lies in some chain's box grown by its
/// radius.
template <typename Real>
TD_HOST_DEVICE TD_INLINE bool scan_capsule_particle(const KernelArguments<Real>& a,
                                                    std::uint32_t parity,
                                                    std::uint32_t list_parity,
                                                    std::uint32_t capsule_parity,
                                                    std::uint32_t k) {
  const DeviceCapsules& capsules = a.constants.capsules;
  (void)list_parity;  // the slots are cleared by clear_wall_slots
  (void)capsule_parity;
  const Double4 p = a.state[parity].position_radius[k];
  const Vec3 centre = position_of(p);
  bool near = false;
  for (std::int32_t m = 0; m < capsules.count; ++m) {
    const DeviceCapsuleChain& chain = capsules.chains[m];
    near = near || box_reaches(chain.lower, chain.upper, centre, p.w);
  }
  capsules.contribution_of[k] = -1;
  return near;
}

/// Pass 2: the capsule contacts of sorted particle k (after scan_capsule_particle), by a team
/// whose lanes all call it with the same k and their own `team.lane`. `take(counter, amount)`
/// returns the first of `amount` consecutive places from `counter` (an atomic add on the device,
/// a plain one on the host); only lane 0 calls it. Every return is taken by all lanes together.
template <typename Real, typename Team, typename Take>
TD_HOST_DEVICE TD_INLINE void evaluate_capsule_particle_team(
    const KernelArguments<Real>& a, std::uint32_t parity, std::uint32_t list_parity,
    std::uint32_t capsule_parity, double dt, std::uint32_t k, CapsuleThreadTerms& t, Take&& take,
    const Team& team, CapsuleScratch& s) {
  const RunConstants& c = a.constants;
  const DeviceCapsules& capsules = c.capsules;
  const ParticleBuffer<Real>& state = a.state[parity];
  const OrderedBuffer<Real>& o = a.list[list_parity];
  const Double4 p = state.position_radius[k];
  const Vec3 centre = position_of(p);
  const double r = p.w;
  const std::int32_t identity = o.material_id[k].y;
  const std::int32_t material = o.material_id[k].x;
  const double mass = o.mass[k].x;
  const Vec3 velocity = to_vec3(state.velocity[k]);
  const Vec3 omega = to_vec3(state.angular_velocity[k]);
  const CapsulePoolEntry* old_pool = capsules.pool[capsule_parity];
  CapsulePoolEntry* new_pool = capsules.pool[1u - capsule_parity];
  const Int2* old_slot = capsules.slot[capsule_parity];
  Int2* new_slot = capsules.slot[1u - capsule_parity];
  const std::size_t row =
      static_cast<std::size_t>(identity) * static_cast<std::size_t>(capsules.count);
  const bool leader = team.lane == 0;
  const double tolerance = kMeshContactPointTolerance * r;  // the routine's

  CapsuleContribution sum{};
  bool touched = false;
  for (std::int32_t m = 0; m < capsules.count; ++m) {
    const DeviceCapsuleChain chain = capsules.chains[m];
    if (!box_reaches(chain.lower, chain.upper, centre, r)) continue;
    // Candidates: the elements whose grown boxes hold the centre, ascending.
    int candidate_count = 0;
    for (std::int32_t first = 0; first < chain.segment_count; first += Team::size) {
      const std::int32_t e = first + team.lane;
      const std::int32_t load = e < chain.segment_count ? e : chain.segment_count - 1;
      const bool hit = e < chain.segment_count &&
                       box_reaches(chain.segment_lower[load], chain.segment_upper[load], centre, r);
      const std::uint32_t mask = team.ballot(hit);
      const int place = candidate_count + team.rank(mask);
      if (hit && place < kMaxCapsuleCandidates) s.candidates[place] = e;
      candidate_count += team.count(mask);
    }
    if (candidate_count > kMaxCapsuleCandidates) {
      if (leader) t.candidates_overflow = true;
      return;
    }
    if (candidate_count == 0) continue;
    team.sync();
    const CapsuleChainView view = chain_view(chain);
    // Stage 1 (per candidate): the touching elements, in candidate order.
    int count = 0;
    for (int first = 0; first < candidate_count; first += Team::size) {
      const int q = first + team.lane;
      SphereCapsuleContact contact;
      MeshFeature feature;
      int segment = -1;
      bool hit = false;
      if (q < candidate_count) {
        segment = s.candidates[q];
        hit = sphere_chain_candidate_contact(centre, r, mass, velocity, omega, view, segment,
                                             contact, feature);
      }
      const std::uint32_t mask = team.ballot(hit);
      const int place = count + team.rank(mask);
      if (hit && place < kMaxCapsuleContactsPerSphere) {
        s.touching[place] = contact;
        s.features[place] = feature;
        s.segments[place] = segment;
      }
      count += team.count(mask);
    }
    if (count > kMaxCapsuleContactsPerSphere) {  // sphere_capsule_chain_contacts returns -1
      if (leader) t.flag(kMeshAlarmOverCapacity, identity, m);
      team.sync();
      continue;
    }
    if (count == 0) {
      team.sync();
      continue;
    }
    team.sync();
    // Stage 2 (per touching contact): the genuine rule, then the ghost and shallow-bend rule.
    for (int q = team.lane; q < count; q += Team::size) {
      s.genuine[q] = is_genuine_chain_contact(centre, s.touching[q].axis_point,
                                              s.touching[q].region, s.segments[q], view,
                                              tolerance);
    }
    // The history of (particle, chain) from the last evaluation.
    const Int2 old = old_slot[row + static_cast<std::size_t>(m)];
    const int old_count = old.x >= 0 ? old.y : 0;
    for (int j = team.lane; j < old_count; j += Team::size) {
      s.old_features[j] = old_pool[old.x + j].history.feature;
      s.old_points[j] = old_pool[old.x + j].history.point;
    }
    team.sync();
    for (int q = team.lane; q < count; q += Team::size) {
      s.left_out[q] = chain_contact_left_out(s.touching, s.features, s.segments, s.genuine, count,
                                             q, view);
    }
    team.sync();
    // Stage 3 (lane 0): selection, history matching, the pool entries.
    if (leader) {
      const int kept = select_chain_contacts(s.touching, s.features, s.left_out, count, tolerance,
                                             s.new_features, s.new_points, s.kept_index);
      match_mesh_contact_history(s.old_features, s.old_points, old_count, s.new_features,
                                 s.new_points, kept, r, s.source, s.old_used);
      s.kept = kept;
      s.base = kept > 0 ? take(0, static_cast<std::uint32_t>(kept)) : 0u;
    }
    team.sync();
    const int kept = s.kept;
    const std::uint32_t base = s.base;
    if (kept == 0) {
      team.sync();
      continue;
    }
    if (base + static_cast<std::uint32_t>(kept) > capsules.capacity) {
      if (leader) {
        t.pool_overflow = true;
        t.needed = base + static_cast<std::uint32_t>(kept);
      }
      return;
    }
    // Stage 4 (per kept contact): the contact law, its record and the pool entry.
    const PairProperties& pair = c.pair_table[material * c.material_count + chain.material];
    for (int q = team.lane; q < kept; q += Team::size) {
      const int source = s.source[q];
      const Vec3 xi =
          source >= 0 ? old_pool[old.x + source].history.tangential_displacement : Vec3{};
      const int index = s.kept_index[q];
      CapsuleChainContactResult& res = s.results[q];
      CapsuleContactHistory history;
      chain_contact_result(s.touching[index], s.segments[index], s.new_features[q], view, pair,
                           xi, dt, res, history);
      CapsulePoolEntry& e = new_pool[base + static_cast<std::uint32_t>(q)];
      e.history = history;
      e.point = res.geometry.contact_point;
      e.axis_point = res.geometry.axis_point;
      e.force_on_capsule = -res.response.force;
      e.torque_on_capsule = -res.response.rolling_torque;
      e.axis_parameter = res.geometry.axis_parameter;
      e.overlap = res.overlap;
      e.segment = res.segment;
      e.particle = identity;
      e.chain = m;
      e.order = q;
    }
    team.sync();
    // The sums (lane 0), in contact order as the routine adds them.
    if (leader) {
      new_slot[row + static_cast<std::size_t>(m)] = {static_cast<std::int32_t>(base), kept};
      touched = true;
      for (int q = 0; q < kept; ++q) {
        const CapsuleChainContactResult& res = s.results[q];
        add_capsule_contact(res, sum.sum);
        const double frequency_squared = res.response.normal_stiffness / mass;
        if (frequency_squared > sum.max_frequency_squared) {
          sum.max_frequency_squared = frequency_squared;
        }
        // The reference's ratio: overlap / min(particle radius, tube radius).
        const double rho = chain.radii[res.segment];
        if (res.overlap / (rho < r ? rho : r) > c.max_overlap_fraction) {
          t.flag(kMeshAlarmOverlap, identity, m);
        }
        if (!(is_finite(res.response.force) && is_finite(res.torque))) {
          t.flag(kMeshAlarmNonFinite, identity, m);
        }
      }
    }
    team.sync();
  }
  if (!leader || !touched) return;  // scan_capsule_particle left contribution_of[k] = -1
  const std::uint32_t place = take(1, 1u);
  if (place >= capsules.capacity) {  // cannot happen: contributions <= entries
    t.pool_overflow = true;
    t.needed = place + 1;
    return;
  }
  capsules.contribution[place] = sum;
  capsules.contribution_of[k] = static_cast<std::int32_t>(place);
}

/// Both passes for sorted particle k on one thread (the host emulation of the two kernels; with
/// -DTOUCHDOWN_MESH_WARP_EMULATION a team of 32 host threads, as for the meshes).
template <typename Real, typename Take>
TD_HOST_DEVICE TD_INLINE void evaluate_capsule_particle(const KernelArguments<Real>& a,
                                                        std::uint32_t parity,
                                                        std::uint32_t list_parity,
                                                        std::uint32_t capsule_parity, double dt,
                                                        std::uint32_t k, CapsuleThreadTerms& t,
                                                        Take&& take) {
  if (!scan_capsule_particle(a, parity, list_parity, capsule_parity, k)) return;
  CapsuleScratch scratch;
#if defined(TOUCHDOWN_MESH_WARP_EMULATION) && !defined(__CUDACC__)
  std::barrier<> barrier(ThreadedWarpTeam::size);
  std::uint32_t votes[ThreadedWarpTeam::size] = {};
  CapsuleThreadTerms lane_terms[ThreadedWarpTeam::size];
  std::vector<std::thread> lanes;
  for (int lane = 1; lane < ThreadedWarpTeam::size; ++lane) {
    lanes.emplace_back([&, lane] {
      evaluate_capsule_particle_team(a, parity, list_parity, capsule_parity, dt, k,
                                     lane_terms[lane], take,
                                     ThreadedWarpTeam{lane, &barrier, votes}, scratch);
    });
  }
  evaluate_capsule_particle_team(a, parity, list_parity, capsule_parity, dt, k, t, take,
                                 ThreadedWarpTeam{0, &barrier, votes}, scratch);
  for (std::thread& lane : lanes) lane.join();
  for (int lane = 1; lane < ThreadedWarpTeam::size; ++lane) {  // only lane 0 reports
    const CapsuleThreadTerms& other = lane_terms[lane];
    if (other.alarm != ~0ull || other.pool_overflow || other.candidates_overflow) std::abort();
  }
#else
  evaluate_capsule_particle_team(a, parity, list_parity, capsule_parity, dt, k, t, take,
                                 SerialMeshTeam{}, scratch);
#endif
}

/// Single-thread end of a capsule evaluation: the new pools (capsules and, when the scene has
/// meshes, the mesh pool whose finish was deferred) become current and the old ones' counters
/// are reset for the next evaluation.
TD_HOST_DEVICE TD_INLINE void finish_capsule_evaluation(DeviceControl& control, bool with_meshes) {
  if (control.halt_reason != kHaltNone) return;
  control.capsule_parity ^= 1u;
  control.capsule_used[1u - control.capsule_parity] = 0u;
  control.capsule_contributions = 0u;
  if (with_meshes) {
    control.mesh_parity ^= 1u;
    control.mesh_used[1u - control.mesh_parity] = 0u;
    control.mesh_contributions = 0u;
  }
}

}  // namespace touchdown::cuda_dem

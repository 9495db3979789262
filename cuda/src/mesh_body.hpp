#pragma once
// The per-particle work of the triangle-mesh walls (host and device), in two passes before every
// force evaluation:
// 1. clear_wall_slots and scan_mesh_particle, one thread per sorted particle k: clears its share of
//    the new slots (by flat index, coalesced) and k's contribution, and tells whether its
//    centre lies in the bounding box of some mesh grown by its radius (on the device those
//    particles are listed for pass 2; the others have no mesh contact).
// 2. evaluate_mesh_particle_team, a team of lanes per listed particle (a warp on the device, one
//    thread in the host emulation): for each mesh whose grown box holds the centre, the lanes test
//    the triangles' grown boxes (in ascending order), then run the stages of the shared
//    sphere-mesh routine (contact/sphere_triangle.hpp): the per-candidate and per-contact stages
//    spread over the lanes, the serial ones (selection, history matching, the sums) on lane 0, in
//    the order sphere_mesh_contacts runs them, so the results are the reference's bit for bit.
//    It writes the kept contacts (history and record) to the other pool and the sum of the
//    particle's contacts for the gather (step_body.hpp adds it after the absorbing planes, as the
//    reference does). The culling, the candidate order and the sums are MeshWallSet::evaluate's.

#include <cstdint>
#if defined(TOUCHDOWN_MESH_WARP_EMULATION) && !defined(__CUDACC__)
#include <barrier>
#include <bit>
#include <cstdlib>
#include <thread>
#include <vector>
#endif

#include "layout.hpp"
#include "step_body.hpp"
#include "touchdown/contact/sphere_triangle.hpp"

namespace touchdown::cuda_dem {

/// The reference's box test: the centre lies in the box grown by r.
TD_HOST_DEVICE TD_INLINE bool box_reaches(Vec3 lower, Vec3 upper, Vec3 p, double r) {
  return p.x >= lower.x - r && p.x <= upper.x + r && p.y >= lower.y - r && p.y <= upper.y + r &&
         p.z >= lower.z - r && p.z <= upper.z + r;
}

/// What a mesh evaluation of one particle reports (lane 0's terms; the other lanes' stay empty).
struct MeshThreadTerms {
  unsigned long long alarm = ~0ull;  ///< smallest mesh_alarm_key
  bool pool_overflow = false;
  bool candidates_overflow = false;
  std::uint32_t needed = 0;  ///< entries asked for when the pool overflowed

  TD_HOST_DEVICE TD_INLINE void flag(std::uint32_t kind, std::int32_t identity, std::int32_t mesh) {
    const unsigned long long key = mesh_alarm_key(kind, identity, mesh);
    if (key < alarm) alarm = key;
  }
};

/// A team of one: the host emulation runs pass 2 on a single thread.
struct SerialMeshTeam {
  static constexpr int size = 1;
  int lane = 0;
  TD_HOST_DEVICE TD_INLINE void sync() const {}
  TD_HOST_DEVICE TD_INLINE std::uint32_t ballot(bool predicate) const {
    return predicate ? 1u : 0u;
  }
  /// Set lanes of `mask` below this lane, and all set lanes.
  TD_HOST_DEVICE TD_INLINE int rank(std::uint32_t) const { return 0; }
  TD_HOST_DEVICE TD_INLINE int count(std::uint32_t mask) const { return static_cast<int>(mask); }
};

/// What lane 0 needs of kept contact q for the ordered sums of MeshWallSet::evaluate (computed by
/// the lane that evaluated q, with the reference's expressions).
struct MeshSumTerm {
  Vec3 force;
  Vec3 torque;
  Vec3 damping;  ///< -(f_n - f_spring) n
  Vec3 tangential_force;
  Vec3 rolling_torque;
  Vec3 wall_velocity;
  double normal_elastic;
  double tangential_elastic;
  double tangential_damping_work;
  double normal_stiffness;
  double overlap;
  int finite;  ///< force and torque finite
};

/// The scratch of one team for one particle and mesh (shared memory on the device). Plain data:
/// the device keeps it in a raw shared buffer.
struct MeshScratch {
  int candidates[kMaxMeshCandidates];
  SphereTriangleContact touching[kMaxMeshContactsPerSphere];
  MeshFeature features[kMaxMeshContactsPerSphere];
  int triangles[kMaxMeshContactsPerSphere];
  bool genuine[kMaxMeshContactsPerSphere];
  bool left_out[kMaxMeshContactsPerSphere];
  MeshFeature new_features[kMaxMeshContactsPerSphere];
  Vec3 new_points[kMaxMeshContactsPerSphere];
  int kept_index[kMaxMeshContactsPerSphere];
  MeshFeature old_features[kMaxMeshContactsPerSphere];
  Vec3 old_points[kMaxMeshContactsPerSphere];
  int source[kMaxMeshContactsPerSphere];
  bool old_used[kMaxMeshContactsPerSphere];
  MeshSumTerm terms[kMaxMeshContactsPerSphere];
  int kept;            ///< lane 0 to all: contacts kept
  std::uint32_t base;  ///< lane 0 to all: their first pool entry
  std::uint32_t pad[2];
};

/// Pass 1, the clear: slot elements k, k + n, k + 2n, ... of the new n x count slot array (every
/// (identity, mesh) pair of the array, by flat index) mean no history. Scan thread k clears them
/// after the flat index, not sphere k's own row, so that a warp's stores are contiguous (32
/// consecutive elements per store instead of 32 rows); the host emulation clears the whole array
/// before its per-particle loop, as the device's scan kernel ends before the contact kernel.
TD_HOST_DEVICE TD_INLINE void clear_wall_slots(Int2* new_slot, std::int32_t count,
                                               std::uint32_t particle_count, std::uint32_t k) {
  for (std::int32_t m = 0; m < count; ++m) {
    new_slot[static_cast<std::size_t>(m) * particle_count + k] = {-1, 0};
  }
}

/// Pass 1, the triangle boxes: the box of triangle `t` of all meshes (counted over the meshes in
/// order) from its three vertices' positions, with the reference's min/max in vertex order (the
/// host formerly computed them at set_mesh_motion the same way). The scan kernel's threads make
/// them (grid-stride) before the contact kernel reads them; the host emulation before its loop.
TD_HOST_DEVICE TD_INLINE void mesh_triangle_box(const DeviceMeshes& meshes, std::uint32_t t) {
  std::int32_t m = 0;
  while (m < meshes.count && t >= static_cast<std::uint32_t>(meshes.meshes[m].triangle_count)) {
    t -= static_cast<std::uint32_t>(meshes.meshes[m].triangle_count);
    ++m;
  }
  if (m == meshes.count) return;
  const DeviceMesh& mesh = meshes.meshes[m];
  Vec3 lo{1e300, 1e300, 1e300};
  Vec3 hi{-1e300, -1e300, -1e300};
  for (int c = 0; c < 3; ++c) {
    const Vec3 x = mesh.positions[mesh.triangle_vertices[3u * t + static_cast<std::uint32_t>(c)]];
    lo = {x.x < lo.x ? x.x : lo.x, x.y < lo.y ? x.y : lo.y, x.z < lo.z ? x.z : lo.z};  // std::min
    hi = {hi.x < x.x ? x.x : hi.x, hi.y < x.y ? x.y : hi.y, hi.z < x.z ? x.z : hi.z};  // std::max
  }
  mesh.triangle_lower[t] = lo;
  mesh.triangle_upper[t] = hi;
}

/// Pass 1 for sorted particle k (after clear_wall_slots of the mesh slots): clears its
/// contribution and returns whether its centre lies in some mesh's box grown by its radius.
template <typename Real>
TD_HOST_DEVICE TD_INLINE bool scan_mesh_particle(const KernelArguments<Real>& a,
                                                 std::uint32_t parity, std::uint32_t list_parity,
                                                 std::uint32_t mesh_parity, std::uint32_t k) {
  const DeviceMeshes& meshes = a.constants.meshes;
  (void)list_parity;  // the slots are cleared by clear_wall_slots
  (void)mesh_parity;
  const Double4 p = a.state[parity].position_radius[k];
  const Vec3 centre = position_of(p);
  bool near = false;
  for (std::int32_t m = 0; m < meshes.count; ++m) {
    const DeviceMesh& mesh = meshes.meshes[m];
    near = near || box_reaches(mesh.lower, mesh.upper, centre, p.w);
  }
  meshes.contribution_of[k] = -1;
  return near;
}

/// Pass 2: the mesh contacts of sorted particle k (after scan_mesh_particle), by a team whose
/// lanes all call it with the same k and their own `team.lane`. `take(counter, amount)` returns
/// the first of `amount` consecutive places from `counter` (an atomic add on the device, a plain
/// one on the host); only lane 0 calls it. Every return is taken by all lanes together.
template <typename Real, typename Team, typename Take>
TD_HOST_DEVICE TD_INLINE void evaluate_mesh_particle_team(const KernelArguments<Real>& a,
                                                          std::uint32_t parity,
                                                          std::uint32_t list_parity,
                                                          std::uint32_t mesh_parity, double dt,
                                                          std::uint32_t k, MeshThreadTerms& t,
                                                          Take&& take, const Team& team,
                                                          MeshScratch& s) {
  const RunConstants& c = a.constants;
  const DeviceMeshes& meshes = c.meshes;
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
  const MeshPoolEntry* old_pool = meshes.pool[mesh_parity];
  MeshPoolEntry* new_pool = meshes.pool[1u - mesh_parity];
  const Int2* old_slot = meshes.slot[mesh_parity];
  Int2* new_slot = meshes.slot[1u - mesh_parity];
  const std::size_t row = static_cast<std::size_t>(identity) * static_cast<std::size_t>(meshes.count);
  const bool leader = team.lane == 0;
  const double tolerance = kMeshContactPointTolerance * r;

  MeshContribution sum{};
  bool touched = false;
  for (std::int32_t m = 0; m < meshes.count; ++m) {
    const DeviceMesh mesh = meshes.meshes[m];
    if (!box_reaches(mesh.lower, mesh.upper, centre, r)) continue;
    // Candidates: the triangles whose grown boxes hold the centre, ascending. Four rounds of
    // boxes are loaded before the first test (unconditional loads of a clamped index), so their
    // latencies overlap instead of adding up.
    int candidate_count = 0;
    constexpr int kRounds = 4;
    for (std::int32_t first = 0; first < mesh.triangle_count; first += kRounds * Team::size) {
      bool hit[kRounds];
      for (int u = 0; u < kRounds; ++u) {
        const std::int32_t tri = first + u * Team::size + team.lane;
        const std::int32_t load = tri < mesh.triangle_count ? tri : mesh.triangle_count - 1;
        const Vec3 lower = mesh.triangle_lower[load];
        const Vec3 upper = mesh.triangle_upper[load];
        hit[u] = tri < mesh.triangle_count && box_reaches(lower, upper, centre, r);
      }
      for (int u = 0; u < kRounds; ++u) {
        const std::uint32_t mask = team.ballot(hit[u]);
        const int place = candidate_count + team.rank(mask);
        if (hit[u] && place < kMaxMeshCandidates) {
          s.candidates[place] = first + u * Team::size + team.lane;
        }
        candidate_count += team.count(mask);
      }
    }
    if (candidate_count > kMaxMeshCandidates) {
      if (leader) t.candidates_overflow = true;
      return;
    }
    if (candidate_count == 0) continue;
    team.sync();
    const MeshView view{mesh.positions, mesh.velocities, mesh.triangle_vertices,
                        mesh.vertex_triangle_start, mesh.vertex_triangles};
    // Stage 1 (per candidate): the touching triangles, in candidate order.
    int count = 0;
    for (int first = 0; first < candidate_count; first += Team::size) {
      const int q = first + team.lane;
      SphereTriangleContact contact;
      MeshFeature feature;
      int tri = -1;
      bool hit = false;
      if (q < candidate_count) {
        tri = s.candidates[q];
        hit = sphere_mesh_candidate_contact(centre, r, mass, velocity, omega, view, tri, contact,
                                            feature);
      }
      const std::uint32_t mask = team.ballot(hit);
      const int place = count + team.rank(mask);
      if (hit && place < kMaxMeshContactsPerSphere) {
        s.touching[place] = contact;
        s.features[place] = feature;
        s.triangles[place] = tri;
      }
      count += team.count(mask);
    }
    if (count > kMaxMeshContactsPerSphere) {  // sphere_mesh_contacts returns -1
      if (leader) t.flag(kMeshAlarmOverCapacity, identity, m);
      team.sync();
      continue;
    }
    if (count == 0) {
      team.sync();
      continue;
    }
    team.sync();
    // Stage 2 (per touching contact): the genuine-feature rule, then the shallow creases.
    for (int q = team.lane; q < count; q += Team::size) {
      s.genuine[q] = is_genuine_mesh_contact(centre, s.touching[q].closest.point, s.features[q],
                                             s.triangles[q], view, tolerance);
    }
    // The history of (particle, mesh) from the last evaluation.
    const Int2 old = old_slot[row + static_cast<std::size_t>(m)];
    const int old_count = old.x >= 0 ? old.y : 0;
    for (int j = team.lane; j < old_count; j += Team::size) {
      s.old_features[j] = old_pool[old.x + j].history.feature;
      s.old_points[j] = old_pool[old.x + j].history.point;
    }
    team.sync();
    for (int q = team.lane; q < count; q += Team::size) {
      s.left_out[q] = mesh_contact_left_out(s.touching, s.features, s.triangles, s.genuine, count,
                                            q, view);
    }
    team.sync();
    // Stage 3 (lane 0): selection, history matching, the pool entries.
    if (leader) {
      const int kept = select_mesh_contacts(s.touching, s.features, s.left_out, count, tolerance,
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
    if (base + static_cast<std::uint32_t>(kept) > meshes.capacity) {
      if (leader) {
        t.pool_overflow = true;
        t.needed = base + static_cast<std::uint32_t>(kept);
      }
      return;
    }
    // Stage 4 (per kept contact): the contact law, the pool entry and the terms of the sums.
    const PairProperties& pair = c.pair_table[material * c.material_count + mesh.material];
    for (int q = team.lane; q < kept; q += Team::size) {
      const int source = s.source[q];
      const Vec3 xi =
          source >= 0 ? old_pool[old.x + source].history.tangential_displacement : Vec3{};
      const int index = s.kept_index[q];
      MeshContactResult res;
      MeshContactHistory history;
      mesh_contact_result(s.touching[index], s.triangles[index], s.new_features[q], pair, xi, dt,
                          res, history);
      const ContactResponse& resp = res.response;
      MeshSumTerm& term = s.terms[q];
      term.force = resp.force;
      term.torque = res.torque;
      term.damping = (-(resp.normal_force - resp.normal_spring_force)) * res.normal;
      term.tangential_force = resp.tangential_force;
      term.rolling_torque = resp.rolling_torque;
      term.wall_velocity = res.wall_velocity;
      term.normal_elastic = resp.normal_elastic_energy;
      term.tangential_elastic = resp.tangential_elastic_energy;
      term.tangential_damping_work = resp.tangential_damping_work;
      term.normal_stiffness = resp.normal_stiffness;
      term.overlap = res.overlap;
      term.finite = is_finite(resp.force) && is_finite(res.torque) ? 1 : 0;
      MeshPoolEntry& e = new_pool[base + static_cast<std::uint32_t>(q)];
      e.history = history;
      e.force_on_wall = -resp.force;
      for (int v = 0; v < 3; ++v) e.area_coordinates[v] = res.closest.area_coordinates[v];
      e.overlap = res.overlap;
      e.triangle = res.triangle;
      e.particle = identity;
      e.mesh = m;
      e.order = q;
    }
    team.sync();
    // The sums (lane 0), in contact order as the reference adds them.
    if (leader) {
      new_slot[row + static_cast<std::size_t>(m)] = {static_cast<std::int32_t>(base), kept};
      touched = true;
      for (int q = 0; q < kept; ++q) {
        const MeshSumTerm& term = s.terms[q];
        sum.force += term.force;
        sum.torque += term.torque;
        sum.damping_force += term.damping;
        sum.tangential_force += term.tangential_force;
        sum.tangential_torque += term.torque - term.rolling_torque;
        sum.rolling_torque += term.rolling_torque;
        sum.damping_wall_power += dot(term.damping, term.wall_velocity);
        sum.tangential_wall_power += dot(term.tangential_force, term.wall_velocity);
        sum.wall_power += dot(term.force, term.wall_velocity);
        sum.normal_elastic += term.normal_elastic;
        sum.tangential_elastic += term.tangential_elastic;
        sum.tangential_damping_work += term.tangential_damping_work;
        const double frequency_squared = term.normal_stiffness / mass;
        if (frequency_squared > sum.max_frequency_squared) {
          sum.max_frequency_squared = frequency_squared;
        }
        if (term.overlap / r > c.max_overlap_fraction) t.flag(kMeshAlarmOverlap, identity, m);
        if (term.finite == 0) t.flag(kMeshAlarmNonFinite, identity, m);
      }
    }
    team.sync();
  }
  if (!leader || !touched) return;  // scan_mesh_particle left contribution_of[k] = -1
  const std::uint32_t place = take(1, 1u);
  if (place >= meshes.capacity) {  // cannot happen: contributions <= entries
    t.pool_overflow = true;
    t.needed = place + 1;
    return;
  }
  meshes.contribution[place] = sum;
  meshes.contribution_of[k] = static_cast<std::int32_t>(place);
}

#if defined(TOUCHDOWN_MESH_WARP_EMULATION) && !defined(__CUDACC__)
/// Check build only (-DTOUCHDOWN_MESH_WARP_EMULATION, host code): a team of 32 host threads with
/// a barrier for __syncwarp and a vote array for __ballot_sync, so the emulated cross-checks run
/// pass 2 with the device's lane count and synchronisation points.
struct ThreadedWarpTeam {
  static constexpr int size = 32;
  int lane = 0;
  std::barrier<>* barrier = nullptr;
  std::uint32_t* votes = nullptr;  ///< [32], shared by the team
  void sync() const { barrier->arrive_and_wait(); }
  std::uint32_t ballot(bool predicate) const {
    votes[lane] = predicate ? 1u : 0u;
    sync();
    std::uint32_t mask = 0;
    for (int q = 0; q < size; ++q) mask |= votes[q] << q;
    sync();
    return mask;
  }
  int rank(std::uint32_t mask) const { return std::popcount(mask & ((1u << lane) - 1u)); }
  int count(std::uint32_t mask) const { return std::popcount(mask); }
};
#endif

/// Both passes for sorted particle k on one thread (the host emulation of the two kernels).
template <typename Real, typename Take>
TD_HOST_DEVICE TD_INLINE void evaluate_mesh_particle(const KernelArguments<Real>& a,
                                                     std::uint32_t parity,
                                                     std::uint32_t list_parity,
                                                     std::uint32_t mesh_parity, double dt,
                                                     std::uint32_t k, MeshThreadTerms& t,
                                                     Take&& take) {
  if (!scan_mesh_particle(a, parity, list_parity, mesh_parity, k)) return;
  MeshScratch scratch;
#if defined(TOUCHDOWN_MESH_WARP_EMULATION) && !defined(__CUDACC__)
  std::barrier<> barrier(ThreadedWarpTeam::size);
  std::uint32_t votes[ThreadedWarpTeam::size] = {};
  MeshThreadTerms lane_terms[ThreadedWarpTeam::size];
  std::vector<std::thread> lanes;
  for (int lane = 1; lane < ThreadedWarpTeam::size; ++lane) {
    lanes.emplace_back([&, lane] {
      evaluate_mesh_particle_team(a, parity, list_parity, mesh_parity, dt, k, lane_terms[lane],
                                  take, ThreadedWarpTeam{lane, &barrier, votes}, scratch);
    });
  }
  evaluate_mesh_particle_team(a, parity, list_parity, mesh_parity, dt, k, t, take,
                              ThreadedWarpTeam{0, &barrier, votes}, scratch);
  for (std::thread& lane : lanes) lane.join();
  for (int lane = 1; lane < ThreadedWarpTeam::size; ++lane) {  // only lane 0 reports
    const MeshThreadTerms& o = lane_terms[lane];
    if (o.alarm != ~0ull || o.pool_overflow || o.candidates_overflow) std::abort();
  }
#else
  evaluate_mesh_particle_team(a, parity, list_parity, mesh_parity, dt, k, t, take,
                              SerialMeshTeam{}, scratch);
#endif
}

/// Single-thread end of a mesh evaluation: the new pool becomes current and the old one's
/// counter is reset for the next evaluation. With capsule walls the capsule evaluation that
/// follows makes both current together (`deferred`), so that either halting for a pool growth
/// leaves the step's history untouched.
TD_HOST_DEVICE TD_INLINE void finish_mesh_evaluation(DeviceControl& control,
                                                     bool deferred = false) {
  if (control.halt_reason != kHaltNone || deferred) return;
  control.mesh_parity ^= 1u;
  control.mesh_used[1u - control.mesh_parity] = 0u;
  control.mesh_contributions = 0u;
}

}  // namespace touchdown::cuda_dem

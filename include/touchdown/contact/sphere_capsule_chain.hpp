#pragma once
/// \file
/// One sphere against the nearby elements of one capsule chain (a strut meshed as beam elements,
/// Scene::capsules), for host and device: the contact of each candidate element
/// (sphere_capsule_contact), the rule that counts a point touched by two elements once, shallow
/// concave bends, the tangential history carried from element to element, and the Hertz-Mindlin
/// law of the pair (particle material x chain material) with R* = sphere_cylinder_effective_radius.
/// Written once, in plain structs, for the CPU reference (reference_cpu/dem/capsule_wall_set.cpp)
/// and the CUDA backend, so that both give the same bits (docs/theory/coupling.md section 2).
///
/// Conventions are those of sphere_capsule.hpp: the normal points from the sphere centre towards
/// the closest axis point q; both bodies meet at the mid-overlap point p, where the force acts on
/// both (the capsule gets minus the sphere's force, at p, and minus its rolling torque); the
/// capsule's velocity at p is v(t) + w(t) x (p - q) from its node velocities and angular
/// velocities; effective mass the sphere's (the chain is driven by its own solver, like a mesh).
///
/// Features (for the history and for one contact per point) reuse MeshFeature of
/// sphere_triangle.hpp: kind 0 is the side of element `first`; kind 2 is the chain's node
/// `first` (an end contact at a node). The element's end a is node segment_nodes[2 s], end b node
/// segment_nodes[2 s + 1].

#include "touchdown/contact/contact_geometry.hpp"
#include "touchdown/contact/hertz_mindlin.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/contact/sphere_capsule.hpp"
#include "touchdown/contact/sphere_triangle.hpp"
#include "touchdown/core/host_device.hpp"
#include "touchdown/core/vec3.hpp"

namespace touchdown {

/// A chain as the contact kernel sees it: node positions, velocities and angular velocities
/// (world, current step), the node numbers of each element (2 per element, a then b), each
/// element's outer radius, and the elements meeting at each node (compressed rows: those of node
/// v are node_segments[node_segment_start[v] .. node_segment_start[v + 1]), ascending; build them
/// with build_node_segments()).
struct CapsuleChainView {
  const Vec3* positions = nullptr;
  const Vec3* velocities = nullptr;
  const Vec3* angular_velocities = nullptr;
  const int* segment_nodes = nullptr;
  const double* radii = nullptr;
  const int* node_segment_start = nullptr;
  const int* node_segments = nullptr;
};

/// The most elements of one chain that one sphere may touch at a time. The genuine contacts are
/// one or two (two on the inside of a sharp bend); touching elements are those whose capsule the
/// sphere reaches: with elements no shorter than the tube radius a sphere of the soil's size
/// touches at most a handful. More is reported as an error by the caller, never truncated.
inline constexpr int kMaxCapsuleContactsPerSphere = 16;

/// Tangential history of one sphere-chain contact, carried from step to step.
struct CapsuleContactHistory {
  MeshFeature feature;           ///< side of an element (kind 0) or a node (kind 2)
  Vec3 point;                    ///< closest axis point q at the last step, m
  Vec3 tangential_displacement;  ///< xi of the Mindlin spring, m
};

/// One kept contact of a sphere with a chain.
struct CapsuleChainContactResult {
  int segment = -1;
  MeshFeature feature;
  SphereCapsuleContact geometry;  ///< q, t, region, p (where the forces act), capsule velocity at p
  ContactResponse response;       ///< force on the sphere etc. (the capsule gets -force at p)
  Vec3 normal;                    ///< unit, from the sphere centre towards q
  Vec3 torque;                    ///< torque on the sphere about its centre (lever arm + rolling)
  Vec3 wall_velocity;             ///< of the capsule's material point at p, m/s
  Vec3 wall_angular_velocity;     ///< w(t) of the capsule's axis at q, rad/s
  double overlap = 0.0;           ///< m
};

/// The sum of one particle's chain contacts, in the parts the gather and the energy ledger need
/// (as MeshParticleContribution, plus the rolling power of a rotating capsule).
struct CapsuleParticleContribution {
  Vec3 force;              ///< total on the particle, N
  Vec3 torque;             ///< total on the particle (lever arms, rolling), N m
  Vec3 damping_force;      ///< the normal damping parts of `force`
  Vec3 tangential_force;   ///< the tangential parts of `force`
  Vec3 tangential_torque;  ///< their torques
  Vec3 rolling_torque;
  /// Sums over the contacts of N . V, F_t . V, M_r . W and F . V + M_r . W (V the capsule's
  /// velocity at p, W its angular velocity): the capsules' share of the dissipated powers and
  /// their power on the particle, W.
  double damping_wall_power = 0.0;
  double tangential_wall_power = 0.0;
  double rolling_wall_power = 0.0;
  double wall_power = 0.0;
  double normal_elastic = 0.0;
  double tangential_elastic = 0.0;
  double tangential_damping_work = 0.0;
  int contacts = 0;
};

/// Adds contact r to the particle's sum (the one order both backends use: chain by chain, then
/// contact by contact).
TD_HOST_DEVICE TD_INLINE void add_capsule_contact(const CapsuleChainContactResult& r,
                                                  CapsuleParticleContribution& c) {
  const ContactResponse& resp = r.response;
  const Vec3 damping = (-(resp.normal_force - resp.normal_spring_force)) * r.normal;
  c.force += resp.force;
  c.torque += r.torque;
  c.damping_force += damping;
  c.tangential_force += resp.tangential_force;
  c.tangential_torque += r.torque - resp.rolling_torque;
  c.rolling_torque += resp.rolling_torque;
  const double rolling_power = dot(resp.rolling_torque, r.wall_angular_velocity);
  c.damping_wall_power += dot(damping, r.wall_velocity);
  c.tangential_wall_power += dot(resp.tangential_force, r.wall_velocity);
  c.rolling_wall_power += rolling_power;
  c.wall_power += dot(resp.force, r.wall_velocity) + rolling_power;
  c.normal_elastic += resp.normal_elastic_energy;
  c.tangential_elastic += resp.tangential_elastic_energy;
  c.tangential_damping_work += resp.tangential_damping_work;
  ++c.contacts;
}

/// Whether an end contact of element `segment` at node `node` (axis point q = that node) is
/// genuine: every other element meeting at the node must have its own closest point to the sphere
/// centre p at the node too (within `tolerance`, m). Otherwise p lies beside that neighbour, whose
/// side contact is the real one (it is deeper when the radii are equal). A side contact always
/// is. For a polyline (element s joining nodes s and s + 1) this is is_genuine_polyline_contact.
TD_HOST_DEVICE TD_INLINE bool is_genuine_chain_contact(Vec3 p, Vec3 axis_point,
                                                       CapsuleRegion region, int segment,
                                                       CapsuleChainView chain, double tolerance) {
  if (region == CapsuleRegion::side) return true;
  const int node = chain.segment_nodes[2 * segment + (region == CapsuleRegion::end_a ? 0 : 1)];
  const double tolerance_sq = tolerance * tolerance;
  for (int s = chain.node_segment_start[node]; s < chain.node_segment_start[node + 1]; ++s) {
    const int other = chain.node_segments[s];
    if (other == segment) continue;
    const Vec3 q = closest_point_on_segment(p, chain.positions[chain.segment_nodes[2 * other]],
                                            chain.positions[chain.segment_nodes[2 * other + 1]]);
    if (squared_norm(q - axis_point) > tolerance_sq) return false;
  }
  return true;
}

/// The feature of a contact of element `segment` in `region`.
TD_HOST_DEVICE TD_INLINE MeshFeature capsule_feature(int segment, CapsuleRegion region,
                                                     CapsuleChainView chain) {
  MeshFeature f;
  if (region == CapsuleRegion::side) {
    f.kind = 0;
    f.first = segment;
  } else {
    f.kind = 2;
    f.first = chain.segment_nodes[2 * segment + (region == CapsuleRegion::end_a ? 0 : 1)];
  }
  return f;
}

// The stages of sphere_capsule_chain_contacts, as for the meshes (sphere_triangle.hpp): the
// per-candidate and per-contact stages depend only on their own inputs (a device may run them on
// several threads), the serial stages take the arrays in index order. The CPU reference runs them
// one after the other.

/// Stage 1, per candidate element s: the contact of the sphere with s and its feature. Returns
/// false when they do not overlap.
TD_HOST_DEVICE TD_INLINE bool sphere_chain_candidate_contact(Vec3 centre, double radius,
                                                             double mass, Vec3 velocity,
                                                             Vec3 omega, CapsuleChainView chain,
                                                             int s, SphereCapsuleContact& contact,
                                                             MeshFeature& feature) {
  const int a = chain.segment_nodes[2 * s];
  const int b = chain.segment_nodes[2 * s + 1];
  if (!sphere_capsule_contact(centre, radius, mass, velocity, omega, chain.positions[a],
                              chain.positions[b], chain.radii[s], chain.velocities[a],
                              chain.velocities[b], chain.angular_velocities[a],
                              chain.angular_velocities[b], contact)) {
    return false;
  }
  feature = capsule_feature(s, contact.region, chain);
  return true;
}

/// Whether two elements share a node.
TD_HOST_DEVICE TD_INLINE bool segments_share_node(int s, int other, CapsuleChainView chain) {
  const int* x = chain.segment_nodes + 2 * s;
  const int* y = chain.segment_nodes + 2 * other;
  return x[0] == y[0] || x[0] == y[1] || x[1] == y[0] || x[1] == y[1];
}

/// Whether genuine side contact k is superseded by a deeper genuine side contact j on an element
/// sharing a node with k's, whose contact normal is within the shallow-crease angle of the meshes
/// (kShallowCreaseCosine, 10 degrees; ties: the lower index wins). On the inside of a slight bend
/// of a strut a sphere overlaps both elements by nearly the same amount and the overlap of their
/// union is the larger, not the sum. Keeping the deeper one is continuous: a side contact starts
/// (the centre's projection enters its element at the shared node) no deeper than its neighbour's
/// (the centre is then at least as close to the neighbour's axis as to the node), and the deeper
/// one changes hands at equal overlaps.
TD_HOST_DEVICE TD_INLINE bool shallow_bend_superseded(const SphereCapsuleContact* touching,
                                                      const MeshFeature* features,
                                                      const int* segments, const bool* genuine,
                                                      int count, int k, CapsuleChainView chain) {
  const double own_overlap = touching[k].contact.kinematics.overlap;
  const Vec3 own_normal = touching[k].contact.kinematics.normal;
  for (int j = 0; j < count; ++j) {
    if (j == k || !genuine[j] || features[j].kind != 0) continue;
    const double overlap = touching[j].contact.kinematics.overlap;
    if (overlap < own_overlap || (overlap == own_overlap && j > k)) continue;
    if (dot(touching[j].contact.kinematics.normal, own_normal) < kShallowCreaseCosine) continue;
    if (segments_share_node(segments[k], segments[j], chain)) return true;
  }
  return false;
}

/// Stage 2b, per touching contact k (after the genuine flags of all of them are known): whether k
/// is left out, as a ghost end contact or a superseded side contact in a shallow bend.
TD_HOST_DEVICE TD_INLINE bool chain_contact_left_out(const SphereCapsuleContact* touching,
                                                     const MeshFeature* features,
                                                     const int* segments, const bool* genuine,
                                                     int count, int k, CapsuleChainView chain) {
  if (!genuine[k]) return true;
  return features[k].kind == 0 &&
         shallow_bend_superseded(touching, features, segments, genuine, count, k, chain);
}

/// Stage 3, serial: the contacts kept (not left out, one per axis point within `tolerance`, m:
/// the two genuine end contacts at a node are one), in index order: their features, axis points
/// and indices into the touching arrays. Returns the number.
TD_HOST_DEVICE TD_INLINE int select_chain_contacts(const SphereCapsuleContact* touching,
                                                   const MeshFeature* features,
                                                   const bool* left_out, int count,
                                                   double tolerance, MeshFeature* new_features,
                                                   Vec3* new_points, int* kept_index) {
  int kept = 0;
  for (int k = 0; k < count; ++k) {
    if (left_out[k]) continue;
    const Vec3 q = touching[k].axis_point;
    bool duplicate = false;
    for (int m = 0; m < kept && !duplicate; ++m) {
      duplicate = squared_norm(new_points[m] - q) <= tolerance * tolerance;
    }
    if (duplicate) continue;
    new_features[kept] = features[k];
    new_points[kept] = q;
    kept_index[kept] = k;
    ++kept;
  }
  return kept;
}

/// Stage 4 (after the history matching), per kept contact: the Hertz-Mindlin law with the
/// tangential displacement xi it continues, the contact's record and its new history.
TD_HOST_DEVICE TD_INLINE void chain_contact_result(const SphereCapsuleContact& contact,
                                                   int segment, MeshFeature feature,
                                                   CapsuleChainView chain,
                                                   const PairProperties& pair, Vec3 xi, double dt,
                                                   CapsuleChainContactResult& r,
                                                   CapsuleContactHistory& history) {
  r.segment = segment;
  r.feature = feature;
  r.geometry = contact;
  r.response = hertz_mindlin(pair, contact.contact.kinematics, xi, dt);
  r.normal = contact.contact.kinematics.normal;
  r.torque = cross(contact.contact.lever_i * r.normal, r.response.tangential_force) +
             r.response.rolling_torque;
  r.wall_velocity = contact.wall_velocity;
  // w(t), interpolated as in sphere_capsule_contact (the same bits).
  const double t = contact.axis_parameter;
  r.wall_angular_velocity = (1.0 - t) * chain.angular_velocities[chain.segment_nodes[2 * segment]] +
                            t * chain.angular_velocities[chain.segment_nodes[2 * segment + 1]];
  r.overlap = contact.contact.kinematics.overlap;
  history.feature = feature;
  history.point = contact.axis_point;
  history.tangential_displacement = xi;
}

/// All contacts of one sphere with one chain for a step of length `dt`: the contacts with the
/// `candidate_count` candidate elements (each at most once), the rule of is_genuine_chain_contact,
/// shallow bends (shallow_bend_superseded), one contact per point, the history matching
/// (match_mesh_contact_history, reach = the sphere radius: a sphere sliding along the chain takes
/// its tangential spring from element to node to element) and the Hertz-Mindlin law of `pair`.
/// Old history in old_history[0..old_count), new history written to new_history and the kept
/// contacts to results (both of capacity kMaxCapsuleContactsPerSphere); the kept contacts are
/// added, in order, to `sum` (add_capsule_contact). Returns the number kept, or -1 (nothing
/// written to `sum`) when more than kMaxCapsuleContactsPerSphere elements touch.
/// `omega` enters the rolling resistance relative to the capsule's own rotation w(t).
TD_HOST_DEVICE TD_INLINE int sphere_capsule_chain_contacts(
    Vec3 centre, double radius, double mass, Vec3 velocity, Vec3 omega, CapsuleChainView chain,
    const int* candidate_segments, int candidate_count, const PairProperties& pair, double dt,
    const CapsuleContactHistory* old_history, int old_count, CapsuleContactHistory* new_history,
    CapsuleChainContactResult* results, CapsuleParticleContribution& sum) {
  SphereCapsuleContact touching[kMaxCapsuleContactsPerSphere];
  MeshFeature features[kMaxCapsuleContactsPerSphere];
  int segments[kMaxCapsuleContactsPerSphere];
  int count = 0;
  for (int c = 0; c < candidate_count; ++c) {
    const int s = candidate_segments[c];
    SphereCapsuleContact contact;
    MeshFeature feature;
    if (!sphere_chain_candidate_contact(centre, radius, mass, velocity, omega, chain, s, contact,
                                        feature)) {
      continue;
    }
    if (count == kMaxCapsuleContactsPerSphere) return -1;
    touching[count] = contact;
    segments[count] = s;
    features[count] = feature;
    ++count;
  }

  const double tolerance = kMeshContactPointTolerance * radius;
  bool genuine[kMaxCapsuleContactsPerSphere];
  for (int k = 0; k < count; ++k) {
    genuine[k] = is_genuine_chain_contact(centre, touching[k].axis_point, touching[k].region,
                                          segments[k], chain, tolerance);
  }
  bool left_out[kMaxCapsuleContactsPerSphere];
  for (int k = 0; k < count; ++k) {
    left_out[k] = chain_contact_left_out(touching, features, segments, genuine, count, k, chain);
  }
  MeshFeature new_features[kMaxCapsuleContactsPerSphere];
  Vec3 new_points[kMaxCapsuleContactsPerSphere];
  int kept_index[kMaxCapsuleContactsPerSphere];
  const int kept = select_chain_contacts(touching, features, left_out, count, tolerance,
                                         new_features, new_points, kept_index);
  MeshFeature old_features[kMaxCapsuleContactsPerSphere];
  Vec3 old_points[kMaxCapsuleContactsPerSphere];
  for (int j = 0; j < old_count; ++j) {
    old_features[j] = old_history[j].feature;
    old_points[j] = old_history[j].point;
  }
  int source[kMaxCapsuleContactsPerSphere];
  bool old_used[kMaxCapsuleContactsPerSphere];
  match_mesh_contact_history(old_features, old_points, old_count, new_features, new_points, kept,
                             radius, source, old_used);

  for (int m = 0; m < kept; ++m) {
    const Vec3 xi = source[m] >= 0 ? old_history[source[m]].tangential_displacement : Vec3{};
    chain_contact_result(touching[kept_index[m]], segments[kept_index[m]], new_features[m], chain,
                         pair, xi, dt, results[m], new_history[m]);
    add_capsule_contact(results[m], sum);
  }
  return kept;
}

/// The elements meeting at each node as the compressed rows of CapsuleChainView, from the node
/// numbers of `segment_count` elements (2 each, all in [0, node_count)): `start` has node_count + 1
/// entries, `segments` 2 segment_count; the elements of a node come in ascending order. Host set-up
/// on plain arrays (the caller owns them); the two nodes of an element differ (validated).
inline void build_node_segments(const int* segment_nodes, int segment_count, int node_count,
                                int* start, int* segments) {
  for (int v = 0; v <= node_count; ++v) start[v] = 0;
  for (int k = 0; k < 2 * segment_count; ++k) ++start[segment_nodes[k] + 1];
  for (int v = 0; v < node_count; ++v) start[v + 1] += start[v];
  // Fill in element order, each into the first free slot of its node's row: ascending rows.
  for (int k = 0; k < 2 * segment_count; ++k) segments[k] = -1;
  for (int s = 0; s < segment_count; ++s) {
    for (int e = 0; e < 2; ++e) {
      const int v = segment_nodes[2 * s + e];
      int slot = start[v];
      while (segments[slot] != -1) ++slot;
      segments[slot] = s;
    }
  }
}

}  // namespace touchdown

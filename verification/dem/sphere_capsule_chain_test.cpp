/// The shared per-particle chain routine (include/touchdown/contact/sphere_capsule_chain.hpp):
/// the genuine-contact rule on any element topology (equal to is_genuine_polyline_contact on a
/// polyline), one contact at a convex joint, one continuous contact through a shallow concave
/// bend, two at a sharp one, the history carried from element to node to element, the summed
/// contribution, and the capacity alarm.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "contact_test_support.hpp"
#include "touchdown/contact/sphere_capsule_chain.hpp"

namespace touchdown::verification {
namespace {

/// A chain held in vectors, with its view.
struct TestChain {
  std::vector<Vec3> positions, velocities, angular_velocities;
  std::vector<int> segment_nodes;
  std::vector<double> radii;
  std::vector<int> start, segments;

  TestChain(std::vector<Vec3> nodes, std::vector<int> pairs, double rho)
      : positions(std::move(nodes)), segment_nodes(std::move(pairs)) {
    velocities.assign(positions.size(), Vec3{});
    angular_velocities.assign(positions.size(), Vec3{});
    radii.assign(segment_nodes.size() / 2, rho);
    start.resize(positions.size() + 1);
    segments.resize(segment_nodes.size());
    build_node_segments(segment_nodes.data(), static_cast<int>(radii.size()),
                        static_cast<int>(positions.size()), start.data(), segments.data());
  }
  CapsuleChainView view() const {
    return {positions.data(), velocities.data(),  angular_velocities.data(), segment_nodes.data(),
            radii.data(),     start.data(),       segments.data()};
  }
  std::vector<int> all_segments() const {
    std::vector<int> s(radii.size());
    for (std::size_t k = 0; k < s.size(); ++k) s[k] = static_cast<int>(k);
    return s;
  }
};

/// A sphere moved along a path against a chain, step by step with its history.
struct Walk {
  int fewest = 1 << 20, most = 0;
  double largest_magnitude_change = 0.0;  ///< of |F| between steps, N
  double largest_force = 0.0;
  double largest_xi = 0.0;  ///< |xi| reached, m
  Vec3 last_xi;
};

template <class Path>
Walk walk(const TestChain& chain, double radius, Vec3 velocity, int steps, double dt, Path path) {
  const PairProperties pair = paper_lander_soil_pair();
  const std::vector<int> candidates = chain.all_segments();
  CapsuleContactHistory old[kMaxCapsuleContactsPerSphere], next[kMaxCapsuleContactsPerSphere];
  CapsuleChainContactResult results[kMaxCapsuleContactsPerSphere];
  int old_count = 0;
  Walk w;
  double previous = -1.0;
  for (int n = 0; n <= steps; ++n) {
    CapsuleParticleContribution sum;
    const int kept = sphere_capsule_chain_contacts(
        path(n), radius, 1.0, velocity, Vec3{}, chain.view(), candidates.data(),
        static_cast<int>(candidates.size()), pair, dt, old, old_count, next, results, sum);
    EXPECT_GE(kept, 0);
    w.fewest = std::min(w.fewest, kept);
    w.most = std::max(w.most, kept);
    for (int k = 0; k < kept; ++k) old[k] = next[k];
    old_count = kept;
    const double magnitude = norm(sum.force);
    if (previous >= 0.0) {
      w.largest_magnitude_change = std::max(w.largest_magnitude_change, std::fabs(magnitude - previous));
    }
    w.largest_force = std::max(w.largest_force, magnitude);
    previous = magnitude;
    if (kept > 0) {
      w.last_xi = next[0].tangential_displacement;
      w.largest_xi = std::max(w.largest_xi, norm(next[0].tangential_displacement));
    }
  }
  return w;
}

TEST(SphereCapsuleChain, GenuineRuleIsThePolylineRuleOnAPolyline) {
  // A zig-zag polyline of 5 elements; many sphere centres around it: the general rule (elements
  // at each node from the compressed rows) and is_genuine_polyline_contact agree everywhere.
  const std::vector<Vec3> nodes = {{0, 0, 0},      {0.3, 0.1, 0}, {0.6, -0.05, 0.1},
                                   {0.9, 0.2, 0.0}, {1.2, 0.2, 0.3}, {1.4, 0.0, 0.3}};
  const TestChain chain(nodes, {0, 1, 1, 2, 2, 3, 3, 4, 4, 5}, 0.05);
  int ends = 0, ghosts = 0;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 9; ++j) {
      for (int k = 0; k < 9; ++k) {
        const Vec3 p{-0.1 + 0.026 * i, -0.1 + 0.05 * j, -0.1 + 0.06 * k};
        for (int s = 0; s < 5; ++s) {
          SphereCapsuleContact c;
          if (!sphere_capsule_contact(p, 0.1, 1.0, {}, {}, nodes[s], nodes[s + 1], 0.05, {}, {}, {},
                                      {}, c)) {
            continue;
          }
          const bool general =
              is_genuine_chain_contact(p, c.axis_point, c.region, s, chain.view(), 1e-12);
          const bool polyline =
              is_genuine_polyline_contact(p, c.axis_point, c.region, s, nodes.data(), 6, 1e-12);
          ASSERT_EQ(general, polyline) << "p = (" << p.x << ", " << p.y << ", " << p.z << ")";
          ends += c.region != CapsuleRegion::side;
          ghosts += !general;
        }
      }
    }
  }
  std::printf("end contacts tried %d, of which ghosts %d\n", ends, ghosts);
  EXPECT_GT(ghosts, 100);  // both outcomes were exercised
  EXPECT_GT(ends - ghosts, 100);
}

TEST(SphereCapsuleChain, NodeRowsListTheElementsOfEachNodeInOrder) {
  // A branching strut (node 1 joins three elements), elements given out of node order.
  const TestChain chain({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}}, {2, 1, 1, 0, 1, 3}, 0.05);
  const std::vector<int> start = {0, 1, 4, 5, 6}, rows = {1, 0, 1, 2, 0, 2};
  EXPECT_EQ(chain.start, start);
  EXPECT_EQ(chain.segments, rows);
}

TEST(SphereCapsuleChain, OverAConvexJointTheTwoEndContactsAreOne) {
  // Elements bent down by 20 degrees at node 1; a sphere pressed onto the crest over the node
  // and moved across it: one contact throughout, its magnitude continuous.
  const double bend = 20.0 * M_PI / 180.0, r = 0.045, rho = 0.05, depth = 0.002;
  const TestChain chain({{-std::cos(bend), -std::sin(bend), 0}, {0, 0, 0},
                         {std::cos(bend), -std::sin(bend), 0}},
                        {0, 1, 1, 2}, rho);
  // The path: at constant distance r + rho - depth from the chain's surface (outside the bend
  // that is the node's sphere between the two element normals, the elements' sides elsewhere).
  const double distance = r + rho - depth;
  // At rest (no damping, no tangential spring): the force is the Hertz force of the depth.
  const Walk w = walk(chain, r, {}, 400, 1e-5, [&](int n) {
    const double angle = -0.6 + 0.003 * n;  // from the crest's normal, radians
    if (angle >= -bend && angle <= bend) {
      return Vec3{distance * std::sin(angle), distance * std::cos(angle), 0.0};
    }
    // Beyond the node's region: along the element's side, at the same distance from its axis.
    const double sign = angle < 0.0 ? -1.0 : 1.0;
    const Vec3 direction{sign * std::cos(bend), -std::sin(bend), 0.0};
    const Vec3 outward{sign * std::sin(bend), std::cos(bend), 0.0};
    return (std::fabs(angle) - bend) * direction + distance * outward;
  });
  std::printf("convex joint: %d..%d contacts, largest |F| change %.3e of %.3e N\n", w.fewest,
              w.most, w.largest_magnitude_change, w.largest_force);
  EXPECT_EQ(w.fewest, 1);
  EXPECT_EQ(w.most, 1);
  // Constant depth everywhere on the path: the magnitude is constant to round-off.
  EXPECT_LT(w.largest_magnitude_change, 1e-9 * w.largest_force);
}

TEST(SphereCapsuleChain, AShallowConcaveBendGivesOneContinuousContactAndASharpOneTwo) {
  const double r = 0.045, rho = 0.05;
  for (const double degrees : {3.0, 40.0}) {
    const double bend = degrees * M_PI / 180.0;
    // Elements bent up by `degrees` each (a kink of twice that, the shallow-crease limit being
    // 10 degrees): the sphere runs along the inside at a fixed height, passing the node, at rest
    // in each position (the force is the Hertz force of the overlap).
    const TestChain chain({{-std::cos(bend), std::sin(bend), 0}, {0, 0, 0},
                           {std::cos(bend), std::sin(bend), 0}},
                          {0, 1, 1, 2}, rho);
    const double height = r + rho - 0.003;
    const Walk w = walk(chain, r, {}, 400, 1e-5,
                        [&](int n) { return Vec3{-0.1 + 0.0005 * n, height, 0.0}; });
    std::printf("concave bend %.0f deg: %d..%d contacts, largest |F| change %.3e of %.3e N\n",
                degrees, w.fewest, w.most, w.largest_magnitude_change, w.largest_force);
    if (degrees < 5.0) {
      EXPECT_EQ(w.fewest, 1);
      EXPECT_EQ(w.most, 1);
      // The path climbs the elements' sides linearly: the overlap changes by at most
      // 0.5 mm x sin(3 deg) = 2.6e-5 m per step, so the force by 1.5 x 2.6e-5 / 3 mm = 1.3 % of
      // the force at the node (the smallest) or less; the hand-over at equal overlaps adds
      // nothing. 2 % of the largest force bounds the change; a double count would add 100 %.
      EXPECT_LT(w.largest_magnitude_change, 0.02 * w.largest_force);
    } else {
      EXPECT_EQ(w.most, 2);  // a V-groove: two genuine contacts
    }
  }
}

TEST(SphereCapsuleChain, TheTangentialSpringIsCarriedFromElementToNodeToElement) {
  // A sphere sliding along a straight two-element chain (stuck in friction: tiny steps): the
  // spring xi keeps growing across the joint as on one element.
  const double r = 0.045, rho = 0.05, distance = r + rho - 0.003;
  const TestChain two({{-1, 0, 0}, {0, 0, 0}, {1, 0, 0}}, {0, 1, 1, 2}, rho);
  const TestChain one({{-1, 0, 0}, {1, 0, 0}}, {0, 1}, rho);
  const auto path = [&](int n) { return Vec3{-1e-5 + 1e-7 * n, distance, 0.0}; };
  const Walk a = walk(two, r, {0.01, 0, 0}, 200, 1e-5, path);
  const Walk b = walk(one, r, {0.01, 0, 0}, 200, 1e-5, path);
  std::printf("spring across the joint: |xi| %.6e (two elements) vs %.6e m (one)\n", a.largest_xi,
              b.largest_xi);
  EXPECT_EQ(a.most, 1);
  EXPECT_GT(a.largest_xi, 0.0);
  // The same increments v dt each step: equal to round-off.
  EXPECT_NEAR(a.last_xi.x, b.last_xi.x, 1e-15);
}

TEST(SphereCapsuleChain, MoreTouchingElementsThanTheCapacityAreReported) {
  // A strut of many elements shorter than the sphere: more than kMaxCapsuleContactsPerSphere
  // capsules reach the sphere at once.
  std::vector<Vec3> nodes;
  std::vector<int> pairs;
  const int elements = 2 * kMaxCapsuleContactsPerSphere;
  for (int k = 0; k <= elements; ++k) nodes.push_back({-0.05 + 0.1 * k / elements, 0, 0});
  for (int k = 0; k < elements; ++k) {
    pairs.push_back(k);
    pairs.push_back(k + 1);
  }
  const TestChain chain(nodes, pairs, 0.02);
  const std::vector<int> candidates = chain.all_segments();
  CapsuleContactHistory next[kMaxCapsuleContactsPerSphere];
  CapsuleChainContactResult results[kMaxCapsuleContactsPerSphere];
  CapsuleParticleContribution sum;
  const int kept = sphere_capsule_chain_contacts(
      {0, 0.05, 0}, 0.045, 1.0, {}, {}, chain.view(), candidates.data(),
      static_cast<int>(candidates.size()), paper_lander_soil_pair(), 1e-5, nullptr, 0, next,
      results, sum);
  EXPECT_EQ(kept, -1);
  EXPECT_EQ(sum.contacts, 0);
}

}  // namespace
}  // namespace touchdown::verification

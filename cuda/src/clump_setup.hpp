#pragma once
// Host side of the rigid clumps on the CUDA backend (docs/theory/cuda.md, "Clumps"): the bodies
// set up from Scene::clumps exactly as the CPU reference's set_up_clumps does (same union mass
// properties, same operations), the members placed rigidly, and the read-back as Scene::Clump.

#include <cstdint>
#include <vector>

#include "clump_body.hpp"
#include "layout.hpp"
#include "touchdown/scene.hpp"

namespace touchdown::cuda_dem {

struct HostClumps {
  std::vector<DeviceClumpBody> bodies;
  std::vector<std::int32_t> clump_of;  ///< [n] by identity, -1 for a free sphere
  std::vector<Vec3> body_offset;       ///< [n] member centre in the body frame
  std::vector<Vec3> arm;               ///< [n] R b at the set-up
  // For the read-back (the reference's ClumpBody::template_in_body, centre_in_template).
  std::vector<ClumpQuaternion> template_in_body;
  std::vector<Vec3> centre_in_template;
  std::vector<Clump> scene_bodies;

  bool empty() const { return bodies.empty(); }
};

/// The clumps of a checked scene (empty without clumps). Throws InvalidSceneError for a template
/// the union mass properties refuse.
HostClumps make_host_clumps(const Scene& scene);

/// Each particle's share of the bed's mass for the absorbing planes' bulk density
/// (dem_setup::clump_mass_shares, the reference's too): a clump member's part of its clump's,
/// M r_k^3 / sum r^3, so that a clump counts once. Only for the clump members: call it with
/// clumps, after make_host_clumps; a free sphere's entry is its own sphere mass, `masses`.
std::vector<double> clump_mass_shares(const HostClumps& clumps, const std::vector<double>& masses,
                                      const std::vector<double>& radius);

/// Member m of clump `body`: position, velocity and spin of the rigid motion (the reference's
/// place_members).
struct PlacedMember {
  Vec3 position;
  Vec3 velocity;
  Vec3 angular_velocity;
  Vec3 arm;
};
PlacedMember place_member(const DeviceClumpBody& body, const Vec3& body_offset);

/// The clumps' pose and motion as Scene::Clump records from the device bodies (the reference's
/// read_clumps).
std::vector<Clump> clumps_as_scene(const HostClumps& clumps,
                                   const std::vector<DeviceClumpBody>& now);

/// The device bodies' exact state (the reference's read_clump_body_states).
std::vector<ClumpBodyState> clump_body_states(const std::vector<DeviceClumpBody>& now);

}  // namespace touchdown::cuda_dem

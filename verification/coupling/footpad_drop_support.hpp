#pragma once
/// \file
/// One footpad dish of the default flexible lander (600 shells, 331 nodes, the rim held) on its
/// footpad body alone, the body carrying a leg's share of the lander's mass, dropped on a settled
/// bed of paper-soil spheres under the dish's footprint (coupling_multi_rate_test,
/// coupling_multi_rate_landing_study). With the paper bed's sphere size (R = 40.5-49.5 mm,
/// 0.5 kg) the heavy spheres on the dish's gram-sized nodes are the regime of the paper scene.

#include <algorithm>
#include <map>
#include <tuple>

#include "flexible_pad_support.hpp"
#include "touchdown/coupling/lander_structures.hpp"
#include "touchdown/lander/lander_model.hpp"

namespace touchdown::verification {

struct FootpadDrop {
  Scene soil;
  mbd::MultibodyDescription bodies;
  coupling::BodyMesh mesh;
  coupling::FlexibleStructureDescription dish;
};

/// `spheres` spheres of radius `radius_min`..`radius_max` settled 0.6 s under 9.81 m/s^2 in a
/// box 20 mm wider than the dish (settled once per process and parameter set), then lunar
/// gravity, the DEM step `time_step`; the dish 2 mm above the bed's top, its body of `mass` kg
/// (inertia scaled alike) falling at `speed`.
inline FootpadDrop footpad_drop(int spheres, double radius_min, double radius_max, double mass,
                                double speed, double time_step) {
  lander::LanderDescription d;
  d.fidelity = lander::LanderFidelity::flexible;
  d.clearance = 1.0;
  const lander::LanderModel model = lander::build_lander_model(d);
  FootpadDrop out;
  out.dish = coupling::footpad_structures(model)[0];
  out.mesh = model.meshes[static_cast<std::size_t>(out.dish.mesh)];
  out.bodies.bodies.push_back(model.multibody.bodies[static_cast<std::size_t>(out.dish.body)]);
  mbd::RigidBody& body = out.bodies.bodies[0];
  body.velocity = {0.0, 0.0, -speed};
  body.angular_velocity = {0.0, 0.0, 0.0};
  const double scale = mass / body.mass;
  body.mass *= scale;
  auto& j = body.inertia;
  j = {j.xx * scale, j.yy * scale, j.zz * scale, j.xy * scale, j.xz * scale, j.yz * scale};
  out.dish.body = 0;
  out.dish.mesh = 0;
  out.mesh.body = 0;
  out.mesh.material = 1;
  double lower[3] = {1e300, 1e300, 1e300}, upper[3] = {-1e300, -1e300, -1e300};
  for (const auto& x : out.dish.model.nodes) {
    for (int c = 0; c < 3; ++c) {
      lower[c] = std::min(lower[c], x(c));
      upper[c] = std::max(upper[c], x(c));
    }
  }
  static std::map<std::tuple<int, double, double>, Scene> beds;
  const auto key = std::make_tuple(spheres, radius_min, radius_max);
  auto it = beds.find(key);
  if (it == beds.end()) {
    regolith::BedSpec spec;
    spec.particle_material = paper_soil();
    spec.wall_material = paper_steel();
    spec.sizes = {radius_min, radius_max};
    spec.region.lower = {lower[0] - 0.02, lower[1] - 0.02, 0.0};
    spec.region.upper = {upper[0] + 0.02, upper[1] + 0.02, 0.6};
    spec.particle_count = spheres;
    spec.gravity = {0.0, 0.0, -9.81};
    spec.seed = 11;
    Scene bed = settled_deposition(spec, 0.6);
    bed.pair_overrides.push_back(paper_lander_soil_override());
    bed.gravity = {0.0, 0.0, -1.63};
    it = beds.emplace(key, std::move(bed)).first;
  }
  out.soil = it->second;
  out.soil.time.step = time_step;
  const double shift = flexible_bed_top(out.soil) + 0.002 - lower[2];
  body.position.z += shift;
  for (auto& x : out.dish.model.nodes) x(2) += shift;
  return out;
}

}  // namespace touchdown::verification

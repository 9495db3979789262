#include "touchdown/dem_setup/scene_rules.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <fmt/core.h>

#include "touchdown/clump_pose.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::dem_setup {
namespace {

[[noreturn]] void reject(const std::string& message) { throw InvalidSceneError(message); }

std::string text(Vec3 v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }

void positive(const std::string& key, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    reject(fmt::format("{} = {} must be > 0 and finite", key, value));
  }
}

void finite_vector(const std::string& key, Vec3 value) {
  if (!(std::isfinite(value.x) && std::isfinite(value.y) && std::isfinite(value.z))) {
    reject(fmt::format("{} = {} must be finite", key, text(value)));
  }
}

}  // namespace

/// The elastic-plastic rolling law keeps a torque per contact, which the sphere-sphere and
/// sphere-plane contacts store: a mesh or capsule pair with rolling friction under it is refused.
void validate_rolling_models(const Scene& scene, const std::vector<bool>& used_by_particles) {
  bool any = false;
  for (const Material& m : scene.materials) any |= m.rolling_model == RollingModel::elastic_plastic;
  if (!any) return;
  const std::vector<PairProperties> table = make_pair_property_table(scene);
  const std::size_t n = scene.materials.size();
  const auto check = [&](const std::string& wall_key, int wall_material) {
    // A bad index is refused where each backend sets the wall up.
    if (wall_material < 0 || static_cast<std::size_t>(wall_material) >= n) return;
    for (std::size_t m = 0; m < n; ++m) {
      if (!used_by_particles[m]) continue;
      const PairProperties& p = table[m * n + static_cast<std::size_t>(wall_material)];
      if (p.rolling_friction > 0.0 && p.rolling_elastic_plastic) {
        reject(fmt::format(
            "{} (material \"{}\") and particle material \"{}\": rolling_model elastic_plastic "
            "with rolling_friction {} is implemented for sphere-sphere and sphere-plane "
            "contacts only; set the pair's rolling_friction to 0 (material_pairs; for a lander: "
            "lander.soil_contact.rolling_friction) or use rolling_model constant_torque",
            wall_key, scene.materials[static_cast<std::size_t>(wall_material)].name,
            scene.materials[m].name, p.rolling_friction));
      }
    }
  };
  for (std::size_t k = 0; k < scene.meshes.size(); ++k) {
    check(fmt::format("meshes[{}]", k), scene.meshes[k].material);
  }
  for (std::size_t k = 0; k < scene.capsules.size(); ++k) {
    check(fmt::format("capsules[{}]", k), scene.capsules[k].material);
  }
}

/// Clumps (docs/theory/dem.md, "Clumps"): the templates, the bodies, and their members as the
/// particles say. The members must sit where the pose puts them and move rigidly with it: the
/// tolerances below are rounding of a caller's placement (append_clump places them exactly).
void validate_clumps(Scene& scene) {
  ClumpSet& c = scene.clumps;
  if (c.bodies.empty()) return;
  if (scene.periodic_box.any()) {
    reject(fmt::format("clumps: {} clumps in a periodic box: the CPU reference runs clumps only "
                       "without periodic axes (periodic_box.periodic)",
                       c.bodies.size()));
  }
  if (scene.bonds.any()) {
    reject("clumps: the CPU reference runs clumps without parallel bonds (bonds)");
  }
  if (c.integration_columns < 8) {
    reject(fmt::format("clumps.integration_columns = {} must be >= 8", c.integration_columns));
  }
  for (std::size_t t = 0; t < c.templates.size(); ++t) {
    const ClumpTemplate& shape = c.templates[t];
    const std::string key = fmt::format("clumps.templates[{}]", t);
    if (shape.member_radii.empty()) reject(fmt::format("{} (\"{}\") has no members", key, shape.name));
    if (shape.member_offsets.size() != shape.member_radii.size()) {
      reject(fmt::format("{}.member_offsets has {} entries but member_radii has {}", key,
                         shape.member_offsets.size(), shape.member_radii.size()));
    }
    for (std::size_t k = 0; k < shape.member_radii.size(); ++k) {
      positive(fmt::format("{}.member_radii[{}]", key, k), shape.member_radii[k]);
      finite_vector(fmt::format("{}.member_offsets[{}]", key, k), shape.member_offsets[k]);
    }
  }
  const ParticleArrays& p = scene.particles;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  std::vector<std::int64_t> owner(p.size(), -1);
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    Clump& body = c.bodies[b];
    const std::string key = fmt::format("clumps.bodies[{}]", b);
    if (body.template_index < 0 || static_cast<std::size_t>(body.template_index) >= c.templates.size()) {
      reject(fmt::format("{}.template_index = {} names no template (there are {})", key,
                         body.template_index, c.templates.size()));
    }
    const ClumpTemplate& shape = c.templates[static_cast<std::size_t>(body.template_index)];
    positive(key + ".scale", body.scale);
    finite_vector(key + ".position", body.position);
    finite_vector(key + ".velocity", body.velocity);
    finite_vector(key + ".angular_velocity", body.angular_velocity);
    const mbd::Quaternion q = body.orientation;
    const double q_norm = quaternion_norm(q);
    if (!std::isfinite(q_norm) || !(q_norm > 0.0)) {
      reject(fmt::format("{}.orientation = ({}, {}, {}, {}) must be a finite, non-zero quaternion",
                         key, q.w, q.x, q.y, q.z));
    }
    body.orientation = normalised(q);
    const auto members = static_cast<std::int64_t>(shape.member_radii.size());
    if (body.first_particle < 0 || body.first_particle + members > n) {
      reject(fmt::format("{}.first_particle = {}: its {} members (template {}) must be particles "
                         "0 ... {}",
                         key, body.first_particle, members, body.template_index, n - 1));
    }
    const Matrix33 r = rotation_matrix(body.orientation);
    double reach = 0.0;
    for (std::size_t k = 0; k < shape.member_offsets.size(); ++k) {
      reach = std::max(reach, body.scale * norm(shape.member_offsets[k]));
    }
    const double speed_scale = norm(body.velocity) + norm(body.angular_velocity) * reach;
    for (std::int64_t k = 0; k < members; ++k) {
      const auto i = static_cast<std::size_t>(body.first_particle + k);
      const auto ks = static_cast<std::size_t>(k);
      if (owner[i] >= 0) {
        reject(fmt::format("{}: particle {} is already a member of clumps.bodies[{}]", key, i,
                           owner[i]));
      }
      owner[i] = static_cast<std::int64_t>(b);
      if (p.material[i] != p.material[static_cast<std::size_t>(body.first_particle)]) {
        reject(fmt::format("{}: particles.material[{}] = {} differs from the first member's {} "
                           "(one material per clump)",
                           key, i, p.material[i], p.material[static_cast<std::size_t>(body.first_particle)]));
      }
      const double radius = body.scale * shape.member_radii[ks];
      if (std::fabs(p.radius[i] - radius) > 1e-12 * radius) {
        reject(fmt::format("{}: particles.radius[{}] = {} must be the member's scale * "
                           "member_radii[{}] = {}",
                           key, i, p.radius[i], k, radius));
      }
      const Vec3 arm = r * (body.scale * shape.member_offsets[ks]);
      const Vec3 x = body.position + arm;
      if (norm(p.position[i] - x) > 1e-9 * radius) {
        reject(fmt::format("{}: particles.position[{}] = {} is not where the clump puts member {} "
                           "({}, off by {:.3g} m)",
                           key, i, text(p.position[i]), k, text(x),
                           norm(p.position[i] - x)));
      }
      const Vec3 v = body.velocity + cross(body.angular_velocity, arm);
      if (norm(p.velocity[i] - v) > 1e-9 * speed_scale + 1e-12 ||
          norm(p.angular_velocity[i] - body.angular_velocity) > 1e-9 * norm(body.angular_velocity) + 1e-12) {
        reject(fmt::format("{}: particles.velocity[{}] / angular_velocity[{}] do not follow the "
                           "clump's rigid motion (velocity {} and spin {} expected)",
                           key, i, i, text(v), text(body.angular_velocity)));
      }
    }
  }
}

}  // namespace touchdown::dem_setup

#include "scene_checks.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "touchdown/clump_pose.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::cuda_dem {
namespace {

[[noreturn]] void reject(const std::string& message) { throw InvalidSceneError(message); }

std::string text(Vec3 v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void positive(const std::string& key, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    reject(fmt::format("{} = {} must be > 0 and finite", key, value));
  }
}

void non_negative(const std::string& key, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    reject(fmt::format("{} = {} must be >= 0 and finite", key, value));
  }
}

void restitution(const std::string& key, double value) {
  if (!(value > 0.0 && value <= 1.0)) reject(fmt::format("{} = {} must be in (0, 1]", key, value));
}

void finite_vector(const std::string& key, Vec3 value) {
  if (!finite(value)) reject(fmt::format("{} = {} must be finite", key, text(value)));
}

void material_index(const std::string& key, std::int64_t index, std::size_t count) {
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    reject(fmt::format("{} = {} names no material (the scene has {} material{})", key, index, count,
                       count == 1 ? "" : "s"));
  }
}

double largest_radius(const Scene& scene) {
  double r = 0.0;
  for (double radius : scene.particles.radius) r = std::max(r, radius);
  return r;
}

void check_particles(const Scene& scene) {
  const ParticleArrays& p = scene.particles;
  const std::size_t n = p.radius.size();
  const auto same_size = [&](const char* name, std::size_t size) {
    if (size != n) {
      reject(fmt::format("particles.{} has {} entries but particles.radius has {}", name, size, n));
    }
  };
  same_size("position", p.position.size());
  same_size("velocity", p.velocity.size());
  same_size("angular_velocity", p.angular_velocity.size());
  same_size("material", p.material.size());
  // The neighbour entries keep one bit to mark planes: identities must fit in 31 bits.
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    reject(fmt::format("particles: {} particles exceed the limit of 2^31 - 1", n));
  }
  // Key strings are formatted only for an offending element (a scene has millions).
  const auto material_count = static_cast<std::int64_t>(scene.materials.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.radius[i] > 0.0) || !std::isfinite(p.radius[i])) {
      reject(fmt::format("particles.radius[{}] = {} must be > 0", i, p.radius[i]));
    }
    if (p.material[i] < 0 || p.material[i] >= material_count) {
      material_index(fmt::format("particles.material[{}]", i), p.material[i],
                     scene.materials.size());
    }
    if (!finite(p.position[i])) {
      finite_vector(fmt::format("particles.position[{}]", i), p.position[i]);
    }
    if (!finite(p.velocity[i])) {
      finite_vector(fmt::format("particles.velocity[{}]", i), p.velocity[i]);
    }
    if (!finite(p.angular_velocity[i])) {
      finite_vector(fmt::format("particles.angular_velocity[{}]", i), p.angular_velocity[i]);
    }
  }
}

void check_material(const Material& m, std::size_t index, bool used_by_particles) {
  const std::string key = fmt::format("materials[{}]", index);
  positive(key + ".youngs_modulus", m.youngs_modulus);
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5)) {
    reject(fmt::format("{}.poisson_ratio = {} must be in (-1, 0.5)", key, m.poisson_ratio));
  }
  if (used_by_particles && (!(m.density > 0.0) || !std::isfinite(m.density))) {
    reject(fmt::format("{}.density = {} must be > 0 and finite (the material is used by particles)",
                       key, m.density));
  }
  restitution(key + ".restitution", m.restitution);
  non_negative(key + ".friction", m.friction);
  non_negative(key + ".rolling_friction", m.rolling_friction);
}

void check_overrides(const Scene& scene) {
  for (std::size_t k = 0; k < scene.pair_overrides.size(); ++k) {
    const MaterialPairOverride& o = scene.pair_overrides[k];
    const std::string key = fmt::format("pair_overrides[{}]", k);
    material_index(key + ".material_a", o.material_a, scene.materials.size());
    material_index(key + ".material_b", o.material_b, scene.materials.size());
    if (o.friction) non_negative(key + ".friction", *o.friction);
    if (o.restitution) restitution(key + ".restitution", *o.restitution);
    if (o.rolling_friction) non_negative(key + ".rolling_friction", *o.rolling_friction);
  }
}

void check_periodic_box(const Scene& scene, double skin) {
  const PeriodicBox& box = scene.periodic_box;
  if (!box.any()) return;
  const char* axis_name[3] = {"x", "y", "z"};
  const double lower[3] = {box.lower.x, box.lower.y, box.lower.z};
  const double upper[3] = {box.upper.x, box.upper.y, box.upper.z};
  const double cutoff = 2.0 * largest_radius(scene) + skin;
  for (int axis = 0; axis < 3; ++axis) {
    if (!box.periodic[axis]) continue;
    if (!std::isfinite(lower[axis]) || !std::isfinite(upper[axis]) ||
        !(upper[axis] > lower[axis])) {
      reject(fmt::format("periodic_box: upper.{0} = {1} must be finite and > lower.{0} = {2}",
                         axis_name[axis], upper[axis], lower[axis]));
    }
    // One image at most within the cutoff: a pair is one identity and its minimum image.
    const double length = upper[axis] - lower[axis];
    if (length < 2.0 * cutoff) {
      reject(fmt::format(
          "periodic_box: length along {} = {} must be at least 2 (2 r_max + skin) = {} "
          "(r_max = {}, skin = {}), so that a sphere meets at most one image of another",
          axis_name[axis], length, 2.0 * cutoff, largest_radius(scene), skin));
    }
  }
}

void check_planes(Scene& scene) {
  const PeriodicBox& box = scene.periodic_box;
  for (std::size_t k = 0; k < scene.planes.size(); ++k) {
    Plane& plane = scene.planes[k];
    const std::string key = fmt::format("planes[{}]", k);
    material_index(key + ".material", plane.material, scene.materials.size());
    finite_vector(key + ".point", plane.point);
    finite_vector(key + ".velocity", plane.velocity);
    finite_vector(key + ".normal", plane.normal);
    const double length = norm(plane.normal);
    if (!(length > 0.0)) reject(fmt::format("{}.normal = (0, 0, 0) must be non-zero", key));
    plane.normal = plane.normal / length;
    const double components[3] = {plane.normal.x, plane.normal.y, plane.normal.z};
    const char* axis_name[3] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
      if (box.periodic[axis] && std::fabs(components[axis]) > 1e-12) {
        reject(
            fmt::format("{}.normal = {} has a component along the periodic axis {}; a plane must "
                        "be parallel to every periodic axis",
                        key, text(plane.normal), axis_name[axis]));
      }
    }
  }
  // The neighbour entries keep the plane index in 31 bits.
  if (scene.planes.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    reject("planes: too many planes");
  }
}

/// The elastic-plastic rolling law keeps a torque per contact, which the sphere-sphere and
/// sphere-plane slots store (layout.hpp, OrderedBuffer::rolling_x); the mesh and capsule pools
/// keep none, so a mesh or capsule pair with rolling friction under the law is refused, with the
/// CPU reference's rule and message.
void check_rolling_models(const Scene& scene, const std::vector<bool>& used_by_particles) {
  bool any = false;
  for (const Material& m : scene.materials) any |= m.rolling_model == RollingModel::elastic_plastic;
  if (!any) return;
  const std::vector<PairProperties> table = make_pair_property_table(scene);
  const std::size_t n = scene.materials.size();
  const auto check = [&](const std::string& wall_key, int wall_material) {
    // A bad index is refused where the wall is set up (engine.cpp).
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

/// Clumps: the CPU reference's rules and messages (its validate_clumps): no periodic axes, bonds
/// or absorbing planes with clumps; templates and bodies well formed; the members where the pose
/// puts them and moving rigidly with it. Normalises each body's orientation, as the reference.
/// The templates' own arrays are checked again by clump_mass_properties at the set-up.
void check_clumps(Scene& scene) {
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
  if (!scene.absorbing_boundary.planes.empty()) {
    reject("clumps: the CPU reference runs clumps without absorbing planes "
           "(absorbing_boundary.planes)");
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
  const auto n = static_cast<std::int64_t>(p.size());
  std::vector<std::int64_t> owner(p.size(), -1);
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    Clump& body = c.bodies[b];
    const std::string key = fmt::format("clumps.bodies[{}]", b);
    if (body.template_index < 0 ||
        static_cast<std::size_t>(body.template_index) >= c.templates.size()) {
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
    for (const Vec3& offset : shape.member_offsets) reach = std::max(reach, body.scale * norm(offset));
    const double speed_scale = norm(body.velocity) + norm(body.angular_velocity) * reach;
    const auto first = static_cast<std::size_t>(body.first_particle);
    for (std::int64_t k = 0; k < members; ++k) {
      const auto i = static_cast<std::size_t>(body.first_particle + k);
      const auto ks = static_cast<std::size_t>(k);
      if (owner[i] >= 0) {
        reject(fmt::format("{}: particle {} is already a member of clumps.bodies[{}]", key, i,
                           owner[i]));
      }
      owner[i] = static_cast<std::int64_t>(b);
      if (p.material[i] != p.material[first]) {
        reject(fmt::format("{}: particles.material[{}] = {} differs from the first member's {} "
                           "(one material per clump)",
                           key, i, p.material[i], p.material[first]));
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
                           key, i, text(p.position[i]), k, text(x), norm(p.position[i] - x)));
      }
      const Vec3 v = body.velocity + cross(body.angular_velocity, arm);
      if (norm(p.velocity[i] - v) > 1e-9 * speed_scale + 1e-12 ||
          norm(p.angular_velocity[i] - body.angular_velocity) >
              1e-9 * norm(body.angular_velocity) + 1e-12) {
        reject(fmt::format("{}: particles.velocity[{}] / angular_velocity[{}] do not follow the "
                           "clump's rigid motion (velocity {} and spin {} expected)",
                           key, i, i, text(v), text(body.angular_velocity)));
      }
    }
  }
}

}  // namespace

double effective_skin(const Scene& scene) {
  if (scene.neighbours.skin) return *scene.neighbours.skin;
  const double r = largest_radius(scene);
  return r > 0.0 ? 0.2 * r : 1.0;
}

Scene checked_scene(const Scene& input) {
  Scene scene = input;
  check_particles(scene);
  std::vector<bool> used(scene.materials.size(), false);
  for (std::int32_t m : scene.particles.material) used[static_cast<std::size_t>(m)] = true;
  for (std::size_t k = 0; k < scene.materials.size(); ++k) {
    check_material(scene.materials[k], k, used[k]);
  }
  check_overrides(scene);
  check_rolling_models(scene, used);
  finite_vector("gravity", scene.gravity);
  positive("time.step", scene.time.step);
  if (scene.neighbours.skin) positive("neighbours.skin", *scene.neighbours.skin);
  if (scene.neighbours.forced_rebuild_interval < 0) {
    reject(fmt::format("neighbours.forced_rebuild_interval = {} must be >= 0",
                       scene.neighbours.forced_rebuild_interval));
  }
  const double fraction = scene.safety.max_overlap_fraction;
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    reject(fmt::format("safety.max_overlap_fraction = {} must be in (0, 1]", fraction));
  }
  check_periodic_box(scene, effective_skin(scene));
  check_planes(scene);
  check_clumps(scene);  // after the particles: it reads their arrays
  // Bonds, absorbing planes, triangle-mesh walls and capsule chains are validated where they are
  // set up (bond_setup.cpp, engine.cpp), with the reference's rules and messages.
  return scene;
}

}  // namespace touchdown::cuda_dem

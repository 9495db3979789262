#include "scene_checks.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "touchdown/clump_pose.hpp"
#include "touchdown/dem_setup/scene_rules.hpp"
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
  dem_setup::validate_rolling_models(scene, used);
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
  dem_setup::validate_clumps(scene);  // after the particles: it reads their arrays
  // The CPU reference restores a restart's contact history; the device lists do not take one
  // yet (docs/scene-format.md, "Contact history in frames").
  // Bonds, absorbing planes, triangle-mesh walls and capsule chains are validated where they are
  // set up (bond_setup.cpp, engine.cpp), with the reference's rules and messages.
  return scene;
}

}  // namespace touchdown::cuda_dem

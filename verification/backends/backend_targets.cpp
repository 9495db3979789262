#include "backend_targets.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "touchdown/cuda_backend.hpp"
#include "../split_mix.hpp"

namespace touchdown::backend_tests {
namespace {

using verification::SplitMix;

Material material(double youngs_modulus, const BedOptions& o) {
  Material m;
  m.name = "bed";
  m.youngs_modulus = youngs_modulus;
  m.poisson_ratio = 0.3;
  m.density = 2500.0;
  m.restitution = o.restitution;
  m.friction = o.friction;
  m.rolling_friction = o.rolling_friction;
  m.rolling_model = o.rolling_model;
  m.normal_force_model = o.clipped_normal_force ? NormalForceModel::clipped_at_zero
                                                : NormalForceModel::tension_allowed;
  return m;
}

std::uint64_t ordered_bits(double x) {
  // Maps doubles to integers that order like the doubles (and -0 next to +0).
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return (bits & 0x8000000000000000ULL) != 0 ? ~bits : bits | 0x8000000000000000ULL;
}

std::uint64_t ulps(double a, double b) {
  if (a == b) return 0;
  const std::uint64_t x = ordered_bits(a);
  const std::uint64_t y = ordered_bits(b);
  return x > y ? x - y : y - x;
}

}  // namespace

std::vector<Target> targets_of_this_build() {
#if defined(TOUCHDOWN_BACKEND_TESTS_ON_DEVICE)
  CudaTuning stream;
  stream.use_graphs = false;
  return {{"device_double", true, Precision::double_precision, {}},
          {"device_double_stream", true, Precision::double_precision, stream},
          {"device_mixed", true, Precision::mixed, {}}};
#else
  return {{"emulated_double", false, Precision::double_precision, {}},
          {"emulated_mixed", false, Precision::mixed, {}}};
#endif
}

std::string skip_reason(const Target& target) {
  if (!target.on_device) return "";
  return cuda_backend_usable() ? "" : cuda_backend_unavailable_reason();
}

std::unique_ptr<Backend> make_target(const Target& target, const Scene& scene) {
  BackendOptions options;
  options.precision = target.precision;
  if (target.on_device) return make_cuda_backend_tuned(scene, options, target.tuning);
  return make_cuda_emulated_backend(scene, options, target.tuning);
}

Scene make_bed(const BedOptions& o) {
  Scene scene;
  scene.materials.push_back(material(5.0e7, o));
  if (o.two_materials) {
    scene.materials.push_back(material(2.0e8, o));
    if (o.second_material_constant_torque) {
      scene.materials.back().rolling_model = RollingModel::constant_torque;
    }
  }
  Material wall = material(1.0e8, o);
  wall.name = "wall";
  scene.materials.push_back(wall);
  const auto wall_material = static_cast<int>(scene.materials.size() - 1);
  SplitMix random(o.seed);
  const double spacing = 2.0 * o.radius * o.spacing_over_diameter;
  for (int k = 0; k < o.cells[2]; ++k) {
    for (int j = 0; j < o.cells[1]; ++j) {
      for (int i = 0; i < o.cells[0]; ++i) {
        const double r = o.radius * (1.0 + o.radius_spread * random.symmetric());
        const Vec3 x{(i + 0.5) * spacing + o.jitter * o.radius * random.symmetric(),
                     (j + 0.5) * spacing + o.jitter * o.radius * random.symmetric(),
                     (k + 0.5) * spacing + o.jitter * o.radius * random.symmetric()};
        const Vec3 v{o.speed * random.symmetric(), o.speed * random.symmetric(),
                     o.speed * random.symmetric()};
        const Vec3 w{o.spin * random.symmetric(), o.spin * random.symmetric(),
                     o.spin * random.symmetric()};
        const int m = o.two_materials && (i + j + k) % 3 == 0 ? 1 : 0;
        scene.particles.add(x, r, m, v, w);
      }
    }
  }
  const Vec3 upper{o.cells[0] * spacing, o.cells[1] * spacing, o.cells[2] * spacing};
  for (int axis = 0; axis < 3; ++axis) {
    scene.periodic_box.periodic[static_cast<std::size_t>(axis)] = o.periodic[axis];
    if (o.periodic[axis]) continue;
    Vec3 normal{};
    Vec3 top{};
    const double length = axis == 0 ? upper.x : (axis == 1 ? upper.y : upper.z);
    (axis == 0 ? normal.x : (axis == 1 ? normal.y : normal.z)) = 1.0;
    (axis == 0 ? top.x : (axis == 1 ? top.y : top.z)) = length;
    Plane low;
    low.name = std::string("low ") + static_cast<char>('x' + axis);
    low.normal = normal;
    low.material = wall_material;
    Plane high;
    high.name = std::string("high ") + static_cast<char>('x' + axis);
    high.point = top;
    high.normal = -1.0 * normal;
    high.material = wall_material;
    if (axis == 2 && o.lid_speed > 0.0) high.velocity = {0.0, 0.0, -o.lid_speed};
    scene.planes.push_back(low);
    scene.planes.push_back(high);
  }
  scene.periodic_box.lower = {};
  scene.periodic_box.upper = upper;
  scene.gravity = o.gravity;
  scene.time.step = o.time_step;
  scene.time.end_time = 1000.0 * o.time_step;
  scene.neighbours.forced_rebuild_interval = o.forced_rebuild_interval;
  return scene;
}

double relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double difference = 0.0;
  double reference = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    difference += squared_norm(a[i] - b[i]);
    reference += squared_norm(b[i]);
  }
  if (a.size() != b.size()) return INFINITY;
  if (reference == 0.0) return difference == 0.0 ? 0.0 : INFINITY;
  return std::sqrt(difference / reference);
}

std::uint64_t max_ulps(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::uint64_t worst = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    worst = std::max({worst, ulps(a[i].x, b[i].x), ulps(a[i].y, b[i].y), ulps(a[i].z, b[i].z)});
  }
  return a.size() == b.size() ? worst : ~0ULL;
}

std::vector<Vec3> displacement(const std::vector<Vec3>& position, const std::vector<Vec3>& start,
                               const Scene& scene) {
  // Minimum image along periodic axes: a sphere that crossed the box edge moved a little, not a
  // box length.
  const Vec3 length = scene.periodic_box.upper - scene.periodic_box.lower;
  const auto image = [](double d, bool periodic, double l) {
    if (!periodic) return d;
    return d - l * std::round(d / l);
  };
  std::vector<Vec3> out(position.size());
  for (std::size_t i = 0; i < position.size() && i < start.size(); ++i) {
    const Vec3 d = position[i] - start[i];
    out[i] = {image(d.x, scene.periodic_box.periodic[0], length.x),
              image(d.y, scene.periodic_box.periodic[1], length.y),
              image(d.z, scene.periodic_box.periodic[2], length.z)};
  }
  return out;
}

}  // namespace touchdown::backend_tests

#pragma once
/// \file
/// Cross-backend test support (Ginkgo style): the backends under test, seeded random scenes cloned
/// to the CPU reference and to a backend under test, and the error measures the tests assert on.

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "touchdown/backend.hpp"
#include "touchdown/scene.hpp"
#include "touchdown_cuda/tuning.hpp"

namespace touchdown::backend_tests {

/// A backend under test: the CUDA backend on the device, or its kernels emulated on the host.
struct Target {
  std::string name;
  bool on_device = false;
  Precision precision = Precision::double_precision;
  CudaTuning tuning;
};

/// For GoogleTest's messages: the target's name, not its bytes.
inline void PrintTo(const Target& target, std::ostream* os) { *os << target.name; }

/// The targets this test binary checks: the host emulation (CI) or the device (label gpu).
std::vector<Target> targets_of_this_build();

/// One parameter of a cross-backend suite: a target and one of the suite's named cases (a type
/// with a `name`), printed and named "target case".
template <class Case>
struct TargetCase {
  Target target;
  Case scene;
};

template <class Case>
void PrintTo(const TargetCase<Case>& p, std::ostream* os) {
  *os << p.target.name << " " << p.scene.name;
}

/// Every target of this build with every case, targets outermost.
template <class Case>
std::vector<TargetCase<Case>> target_cases(const std::vector<Case>& cases) {
  std::vector<TargetCase<Case>> out;
  for (const Target& t : targets_of_this_build()) {
    for (const Case& c : cases) out.push_back({t, c});
  }
  return out;
}

/// GoogleTest's test name of a TargetCase parameter: target_case.
struct TargetCaseName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return info.param.target.name + "_" + info.param.scene.name;
  }
};

/// Why `target` cannot run here ("" when it can): the device targets need a usable GPU.
std::string skip_reason(const Target& target);

std::unique_ptr<Backend> make_target(const Target& target, const Scene& scene);

/// A seeded random bed of spheres on a jittered simple-cubic lattice: nearly every sphere touches
/// its lattice neighbours (overlaps up to a few per cent of the radius), with random radii,
/// velocities and spins. Axes that are not periodic get a pair of planes (walls) at the ends.
struct BedOptions {
  std::uint64_t seed = 1;
  int cells[3] = {8, 8, 8};
  bool periodic[3] = {true, true, true};
  double radius = 1.0e-3;                ///< m
  double radius_spread = 0.02;           ///< relative half width of the uniform radius range
  double spacing_over_diameter = 0.995;  ///< lattice spacing / (2 radius)
  double jitter = 0.01;                  ///< of the radius, uniform per component
  double speed = 0.05;                   ///< m/s, per component, uniform in [-speed, speed]
  double spin = 20.0;                    ///< rad/s, per component
  double restitution = 0.5;
  double friction = 0.5;
  double rolling_friction = 0.0;
  /// The rolling law of every material (Material::rolling_model).
  RollingModel rolling_model = RollingModel::constant_torque;
  bool two_materials = false;  ///< every third sphere of a stiffer material
  /// With two_materials: the stiffer material keeps the constant-torque law whatever
  /// rolling_model says (its own pairs then use that law, its pairs with the others the
  /// elastic-plastic one: a pair uses elastic_plastic when either material selects it).
  bool second_material_constant_torque = false;
  bool clipped_normal_force = false;
  Vec3 gravity{};
  double lid_speed = 0.0;     ///< > 0: the top wall (z) moves down at this speed
  double time_step = 2.0e-6;  ///< s (about 0.05 of the Rayleigh step)
  std::int64_t forced_rebuild_interval = 0;
};

Scene make_bed(const BedOptions& options);

/// Normwise relative difference ||a - b|| / ||b|| (0 when both are zero).
double relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b);
/// Largest distance in units in the last place over all components (0: bitwise equal).
std::uint64_t max_ulps(const std::vector<Vec3>& a, const std::vector<Vec3>& b);
/// Positions compared as displacements from `start` (positions are O(box), motion is small).
std::vector<Vec3> displacement(const std::vector<Vec3>& position, const std::vector<Vec3>& start,
                               const Scene& scene);

}  // namespace touchdown::backend_tests

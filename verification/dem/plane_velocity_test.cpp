/// Backend::set_plane_velocity on the CPU reference (include/touchdown/backend.hpp): a
/// plane whose velocity changes moves on from where it is (its position stays continuous), the
/// energy ledger books its work as it now moves (the balance still closes at second order in dt
/// on a plate that changes speed many times), and bad calls are refused with the plane named.

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dem_test_support.hpp"
#include "touchdown/cpu_dem_backend.hpp"

namespace touchdown::verification {
namespace {

Plane make_plane(const char* name, Vec3 point, Vec3 normal) {
  Plane p;
  p.name = name;
  p.point = point;
  p.normal = normal;
  return p;
}

/// One sphere (R = 5 mm) resting on a floor at z = 0 under gravity, well damped (e = 0.1).
Scene sphere_on_floor(double time_step) {
  Scene scene;
  scene.materials.push_back(make_material(1.0e7, 0.3, 2500.0, 0.1, 0.3));
  const double radius = 0.005;
  scene.particles.add({0.0, 0.0, radius}, radius, 0);
  scene.planes.push_back(make_plane("floor", {0, 0, 0}, {0, 0, 1}));
  scene.gravity = {0.0, 0.0, -9.81};
  scene.time.step = time_step;
  return scene;
}

TEST(PlaneVelocity, APlaneMovesOnFromWhereItIsWhenItsVelocityChanges) {
  const double dt = 1e-6;
  auto backend = make_cpu_dem_backend(sphere_on_floor(dt), {});
  backend->advance(50000);  // 0.05 s: the sphere settles on the floor (contact period ~0.1 ms)
  const double rest_height = backend->read_particles().particles.position[0].z;
  // Up at 10 mm/s for 0.1 s, down at 5 mm/s for 0.1 s (slower than the sphere could fall: it
  // stays in contact), then at rest for 0.05 s: the floor ends 0.5 mm above where it started.
  // Had the plane been put at point0 + t v (no re-anchoring), it would jump by 0.5 mm (first
  // change, t = 0.05 s) and 0.75 mm (second) and end at -0.25 mm.
  backend->set_plane_velocity(0, {0.0, 0.0, 0.01});
  backend->advance(100000);
  backend->set_plane_velocity(0, {0.0, 0.0, -0.005});
  backend->advance(100000);
  backend->set_plane_velocity(0, {0.0, 0.0, 0.0});
  backend->advance(50000);
  const ParticleSnapshot s = backend->read_particles();
  const double lift = s.particles.position[0].z - rest_height;
  std::printf("floor lift read from the resting sphere: %.9e m (expected 5e-4), speed %.2e m/s\n",
              lift, norm(s.particles.velocity[0]));
  // The plane's end position is exact up to round-off (1e-19 m per step over 2.5e5 steps); the
  // sphere is back at rest on it (its residual velocity is < 1e-9 m/s, a damped contact mode
  // after 0.05 s), so its height above the floor is the same static overlap as at the start, to
  // far below 1 nm. 1 nm is 1/500000 of the lift and 1/250000 of the error a jump would make.
  EXPECT_NEAR(lift, 5e-4, 1e-9);
  EXPECT_LT(norm(s.particles.velocity[0]), 1e-6);
}

/// 3 x 3 x 4 spheres (R 4-6 mm) in a 60 mm box, settled briefly, on a floor that is then driven
/// up and down: its velocity changes every 0.01 s (a servo's pattern, in time, so that the number
/// of changes does not grow as dt falls).
Scene small_bed(double time_step) {
  Scene scene;
  scene.materials.push_back(make_material(1.0e7, 0.3, 2500.0, 0.5, 0.5));
  SplitMix random(4242);
  const double spacing = 0.0135;
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) {
        const double radius = 0.004 + 0.002 * random.uniform();
        scene.particles.add({0.0165 + spacing * i + 0.001 * (random.uniform() - 0.5),
                             0.0165 + spacing * j + 0.001 * (random.uniform() - 0.5),
                             0.008 + spacing * k},
                            radius, 0);
      }
    }
  }
  const double side = 0.06;
  scene.planes.push_back(make_plane("floor", {0, 0, 0}, {0, 0, 1}));
  scene.planes.push_back(make_plane("x-", {0, 0, 0}, {1, 0, 0}));
  scene.planes.push_back(make_plane("x+", {side, 0, 0}, {-1, 0, 0}));
  scene.planes.push_back(make_plane("y-", {0, 0, 0}, {0, 1, 0}));
  scene.planes.push_back(make_plane("y+", {0, side, 0}, {0, -1, 0}));
  scene.gravity = {0.0, 0.0, -9.81};
  scene.time.step = time_step;
  return scene;
}

double balance(const EnergyReport& e) {
  return e.mechanical() + e.dissipated() - e.work_by_moving_walls;
}

struct DrivenRun {
  double max_closure_error = 0.0;
  double wall_work = 0.0;
  double initial = 0.0;
};

/// The floor's speed pattern, m/s: 30 changes over 0.3 s between -20 and +40 mm/s.
double floor_speed(int interval) {
  static const double pattern[] = {0.04, -0.02, 0.03, 0.0, -0.015, 0.025};
  return pattern[interval % 6];
}

DrivenRun run_driven_floor(double dt) {
  auto backend = make_cpu_dem_backend(small_bed(dt), {});
  DrivenRun run;
  const double e0 = balance(backend->energies());
  run.initial = e0;
  const auto steps_per_interval = static_cast<std::int64_t>(std::llround(0.01 / dt));
  for (int interval = 0; interval < 30; ++interval) {
    backend->set_plane_velocity(0, {0.0, 0.0, floor_speed(interval)});
    for (int sample = 0; sample < 10; ++sample) {
      backend->advance(steps_per_interval / 10);
      const double error = std::fabs(balance(backend->energies()) - e0) / std::fabs(e0);
      run.max_closure_error = std::max(run.max_closure_error, error);
    }
  }
  run.wall_work = backend->energies().work_by_moving_walls;
  return run;
}

TEST(PlaneVelocity, TheLedgerClosesOnAPlateThatChangesSpeed) {
  // Each change re-takes the current step's rates with the new velocity (wall power -F . V and
  // the N . V, F_t . V parts of the dissipation). Without that, each change leaves an error
  // 0.5 dt (F . dV) in the ledger, 30 changes: first order in dt. With it, the ledger keeps the
  // second order of the constant-velocity case (EnergyBalance.MovingFloorWorkEntersTheBalance).
  const std::vector<double> steps{1e-5, 5e-6, 2.5e-6};
  std::vector<double> inverse_dt, errors;
  DrivenRun last;
  for (double dt : steps) {
    last = run_driven_floor(dt);
    std::printf("driven floor dt = %.3g: max closure error %.3e, wall work %.4e J of E0 %.4e J\n",
                dt, last.max_closure_error, last.wall_work, last.initial);
    inverse_dt.push_back(1.0 / dt);
    errors.push_back(last.max_closure_error);
  }
  const double order = convergence_order(inverse_dt, errors);
  std::printf("driven floor: closure error order %.2f\n", order);
  // The constant-velocity case measures 2.0 +- 0.2 (same bed family, same dt study).
  EXPECT_NEAR(order, 2.0, 0.3);
  // The floor's work is not negligible (measured ~2 % of E0): the test sees it.
  EXPECT_GT(std::fabs(last.wall_work), 1e-3 * std::fabs(last.initial));
  // The constant-velocity bound of the same study (1e-5 at dt = 2.5e-6).
  EXPECT_LT(last.max_closure_error, 1e-5);
}

TEST(PlaneVelocity, RefusesAMissingPlaneANonFiniteVelocityAndAnAbsorbingPlane) {
  auto backend = make_cpu_dem_backend(sphere_on_floor(1e-6), {});
  const auto message = [&](std::size_t plane, Vec3 v) -> std::string {
    try {
      backend->set_plane_velocity(plane, v);
    } catch (const InvalidSceneError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(1, {0, 0, 0}).find("planes[1] does not exist"), std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(0, {nan, 0, 0}).find("\"floor\""), std::string::npos);
  EXPECT_NE(message(0, {0, inf, 0}).find("not finite"), std::string::npos);
  // A refused call changes nothing: the plane still stands.
  backend->advance(20000);
  EXPECT_NEAR(backend->read_particles().particles.position[0].z, 0.005, 1e-5);

  Scene absorbing = sphere_on_floor(1e-6);
  absorbing.absorbing_boundary.planes = {0};
  absorbing.absorbing_boundary.bulk_density = 1500.0;
  absorbing.absorbing_boundary.p_wave_speed = 100.0;
  absorbing.absorbing_boundary.s_wave_speed = 60.0;
  auto absorbing_backend = make_cpu_dem_backend(absorbing, {});
  try {
    absorbing_backend->set_plane_velocity(0, {0.0, 0.0, 0.01});
    ADD_FAILURE() << "an absorbing plane was accepted";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("absorbing"), std::string::npos) << e.what();
  }
}

TEST(PlaneVelocity, ABackendWithoutItSaysSo) {
  // The CUDA backend keeps this default today.
  MinimalBackend backend;
  EXPECT_THROW(backend.set_plane_velocity(0, {0.0, 0.0, 1.0}), BackendUnavailableError);
}

}  // namespace
}  // namespace touchdown::verification

/// Not a test: the wall time of each flexible structure of the default lander in its three phases
/// of a step (FlexibleStructure::restart, predict, step), without soil contacts, at the paper
/// scene's DEM step (docs/landing.md, "the cabin skin beside the DEM steps"). One thread.
///
///   coupling_structure_step_cost_study [repetitions (default 200)]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <Eigen/Geometry>

#include "touchdown/coupling/flexible_structure.hpp"
#include "touchdown/coupling/lander_structures.hpp"
#include "touchdown/lander/lander_model.hpp"

using namespace touchdown;

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 200;
  if (repetitions < 1) {
    std::fprintf(stderr, "repetitions must be >= 1\n");
    return 2;
  }
  lander::LanderDescription d;
  d.fidelity = lander::LanderFidelity::flexible;
  const lander::LanderModel model = lander::build_lander_model(d);
  const coupling::LanderStructures structures = coupling::lander_structures(model);
  const double dt = 5.872e-5;  // the paper scene's DEM step (0.05 of the Rayleigh step)
  const Vec3 gravity{0.0, 0.0, -1.63};
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::duration t) { return 1e3 * std::chrono::duration<double>(t).count(); };
  std::printf("| structure | nodes | free DOFs | restart (ms) | predict (ms) | step (ms) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const coupling::FlexibleStructureDescription& description : structures.structures) {
    const mbd::RigidBody& body = model.multibody.bodies[static_cast<std::size_t>(description.body)];
    coupling::BodyPose pose;
    pose.position = body.position;
    pose.rotation = Eigen::Quaterniond(body.orientation.w, body.orientation.x, body.orientation.y,
                                       body.orientation.z)
                        .normalized()
                        .toRotationMatrix();
    coupling::FlexibleStructure s(description, pose, gravity, dt);
    const std::vector<Vec3> forces(s.node_count());
    std::vector<Vec3> positions, velocities;
    Clock::duration restart{}, predict{}, step{};
    for (int n = 0; n < repetitions; ++n) {
      const Clock::time_point t0 = Clock::now();
      s.restart(pose, gravity, {}, forces);
      const Clock::time_point t1 = Clock::now();
      s.predict(pose, gravity, {}, forces, positions, velocities);
      const Clock::time_point t2 = Clock::now();
      s.step(pose, gravity, {}, forces);
      const Clock::time_point t3 = Clock::now();
      restart += t1 - t0;
      predict += t2 - t1;
      step += t3 - t2;
    }
    std::printf("| %s | %zu | %zu | %.3f | %.3f | %.3f |\n", description.name.c_str(), s.node_count(),
                s.free_dofs().size(), ms(restart) / repetitions, ms(predict) / repetitions,
                ms(step) / repetitions);
  }
  return 0;
}

/// The CUDA backend has no rigid clumps: a scene with any (Scene::clumps.bodies) is refused with
/// the key named, on the host emulation (CI) and on the device; the CPU reference runs it.

#include <string>

#include <gtest/gtest.h>

#include "backend_targets.hpp"
#include "touchdown/clump_pose.hpp"
#include "touchdown/cpu_dem_backend.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::backend_tests {
namespace {

Scene one_dimer() {
  Scene s;
  Material m;
  m.name = "grain";
  m.youngs_modulus = 1e7;
  m.poisson_ratio = 0.3;
  m.density = 2500.0;
  m.restitution = 0.5;
  m.friction = 0.5;
  s.materials.push_back(m);
  ClumpTemplate t;
  t.member_offsets = {{-0.0025, 0.0, 0.0}, {0.0025, 0.0, 0.0}};
  t.member_radii = {0.005, 0.005};
  s.clumps.templates.push_back(t);
  append_clump(s, Clump{}, 0);
  s.time.step = 1e-5;
  return s;
}

class ClumpRefusal : public testing::TestWithParam<Target> {};

TEST_P(ClumpRefusal, ASceneWithClumpsIsRefusedWithTheKeyNamed) {
  if (const std::string reason = skip_reason(GetParam()); !reason.empty()) GTEST_SKIP() << reason;
  try {
    make_target(GetParam(), one_dimer());
    FAIL() << "a scene with clumps was accepted";
  } catch (const BackendUnavailableError& e) {
    EXPECT_NE(std::string(e.what()).find("clumps.bodies"), std::string::npos) << e.what();
  }
  BackendOptions options;
  options.threads = 1;
  EXPECT_NO_THROW(make_cpu_dem_backend(one_dimer(), options));
}

std::string target_name(const testing::TestParamInfo<Target>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Targets, ClumpRefusal, testing::ValuesIn(targets_of_this_build()),
                         target_name);

}  // namespace
}  // namespace touchdown::backend_tests

// Every backend variant against the golden files of regression/goldens/.
//
// A golden file is produced by the CPU reference on one thread (TOUCHDOWN_REGENERATE_GOLDENS=1);
// each variant then reruns the case and compares every checkpoint with its own tolerance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "golden_file.hpp"
#include "regression_cases.hpp"
#include "touchdown/backend.hpp"
#include "touchdown/build_info.hpp"
#include "touchdown/cuda_backend.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::regression {
namespace {

struct Variant {
  std::string name;
  BackendKind kind;
  int threads;
  Precision precision;
  /// Largest accepted difference relative to the field's largest magnitude.
  double tolerance;
  const char* tolerance_reason;
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> list = {
      {"cpu_1_thread", BackendKind::cpu, 1, Precision::double_precision, 1e-12,
       "the reference is built without FMA contraction and uses only IEEE-exact sqrt, so the "
       "same case reproduces to the last bit on any x86-64 build; 1e-12 leaves room for a "
       "different libm log() in the damping coefficient, amplified over at most 900 steps"},
      {"cpu_2_threads", BackendKind::cpu, 2, Precision::double_precision, 1e-12,
       "the reference is bitwise independent of the thread count (fixed-order reductions)"},
      {"cuda_double", BackendKind::cuda, 0, Precision::double_precision, 1e-8,
       "the device kernels are built with -fmad=false and the reference's operation order, so "
       "particle states agree to the last bit (docs/verification/cuda.md), but block reductions "
       "(plane forces, energies) sum in another order: a few ulps that dense-bed dynamics could "
       "amplify by about 1e3-1e4 over the checkpoints used here"},
      {"cuda_mixed", BackendKind::cuda, 0, Precision::mixed, 5e-2,
       "float contact law, velocities and history: a few 1e-7 per step (docs/verification/"
       "cuda.md). Measured on the emulated kernels: periodic beds 3e-7 .. 1.2e-5 over 60 steps; "
       "box_moving_floor 3.8e-4 at step 300 and 2.3e-2 at step 900 in torques and spins (also "
       "before the float law: 2.3e-2), where the rolling torque turns with the sign of the "
       "relative spin and single particles part; 5e-2 covers that by 2x and still catches an "
       "O(1) error (the earlier 5e-3 did not hold at step 900)"},
  };
  return list;
}

bool regenerating() {
  const char* flag = std::getenv("TOUCHDOWN_REGENERATE_GOLDENS");
  return flag != nullptr && std::string(flag) == "1";
}

// TOUCHDOWN_GOLDEN_DIR in the environment overrides the source path compiled in, for binaries run
// on another machine than the one they were built on (cuda/scripts/device_check.sh sets it).
std::string golden_dir() {
  const char* dir = std::getenv("TOUCHDOWN_GOLDEN_DIR");
  return dir != nullptr && *dir != '\0' ? std::string(dir) : std::string(TOUCHDOWN_GOLDEN_DIR);
}

std::string golden_path(const std::string& case_name) {
  return golden_dir() + "/" + case_name + ".yaml";
}

double largest_magnitude(const std::vector<Vec3>& values) {
  double m = 0.0;
  for (const Vec3& v : values) m = std::max(m, norm(v));
  return m;
}

using Param = std::tuple<std::size_t, std::size_t>;  // case index, variant index

class GoldenRegression : public ::testing::TestWithParam<Param> {};

TEST_P(GoldenRegression, MatchesGoldenFileAtEveryCheckpoint) {
  const RegressionCase test_case = regression_cases().at(std::get<0>(GetParam()));
  const Variant& variant = variants().at(std::get<1>(GetParam()));
  if (variant.kind == BackendKind::cuda && !cuda_backend_usable()) {
    GTEST_SKIP() << cuda_backend_unavailable_reason();
  }
  BackendOptions options;
  options.threads = variant.threads;
  options.precision = variant.precision;
  std::unique_ptr<Backend> backend;
  try {
    backend = make_backend(variant.kind, test_case.scene, options);
  } catch (const BackendUnavailableError& e) {
    GTEST_SKIP() << e.what();
  }

  GoldenFile computed;
  computed.case_name = test_case.name;
  computed.description = test_case.description;
  computed.generated_by = fmt::format("{} backend, {} thread(s), touchdown {} ({})",
                                      backend->name(), variant.threads, build_info::version,
                                      build_info::git_revision);
  std::int64_t done = 0;
  for (std::int64_t checkpoint : test_case.checkpoints) {
    backend->advance(checkpoint - done);
    done = checkpoint;
    computed.checkpoints.push_back(capture_checkpoint(*backend));
  }

  if (regenerating()) {
    if (variant.name != "cpu_1_thread") GTEST_SKIP() << "only cpu_1_thread writes goldens";
    write_golden_file(golden_path(test_case.name), computed);
    GTEST_SKIP() << "regenerated " << golden_path(test_case.name);
  }

  ASSERT_TRUE(std::filesystem::exists(golden_path(test_case.name)))
      << golden_path(test_case.name)
      << " is missing: run the test with TOUCHDOWN_REGENERATE_GOLDENS=1 and commit the file";
  const GoldenFile golden = read_golden_file(golden_path(test_case.name));
  ASSERT_EQ(golden.checkpoints.size(), computed.checkpoints.size());
  SCOPED_TRACE(fmt::format("variant {}: tolerance {:g} because {}", variant.name,
                           variant.tolerance, variant.tolerance_reason));
  for (std::size_t c = 0; c < golden.checkpoints.size(); ++c) {
    const Checkpoint& expected = golden.checkpoints[c];
    const Checkpoint& actual = computed.checkpoints[c];
    ASSERT_EQ(expected.step, actual.step);
    double energy_scale = 0.0;
    for (const auto& [name, value] : expected.energies) {
      energy_scale = std::max(energy_scale, std::abs(value));
    }
    for (const auto& [name, value] : expected.energies) {
      ASSERT_TRUE(actual.energies.count(name)) << name;
      EXPECT_LE(std::abs(actual.energies.at(name) - value), variant.tolerance * energy_scale)
          << "energy " << name << " at step " << expected.step;
    }
    for (const auto& [name, values] : expected.vectors) {
      ASSERT_TRUE(actual.vectors.count(name)) << name;
      const std::vector<Vec3>& got = actual.vectors.at(name);
      ASSERT_EQ(got.size(), values.size()) << name;
      const double scale = largest_magnitude(values);
      double worst = 0.0;
      std::size_t worst_index = 0;
      for (std::size_t k = 0; k < values.size(); ++k) {
        const double d = norm(got[k] - values[k]);
        if (d > worst) {
          worst = d;
          worst_index = k;
        }
      }
      EXPECT_LE(worst, variant.tolerance * scale)
          << name << " at step " << expected.step << ": entry " << worst_index << " differs by "
          << worst << " (field scale " << scale << ")";
    }
  }
}

std::string param_name(const ::testing::TestParamInfo<Param>& info) {
  return regression_cases().at(std::get<0>(info.param)).name + "_" +
         variants().at(std::get<1>(info.param)).name;
}

INSTANTIATE_TEST_SUITE_P(AllCasesAllVariants, GoldenRegression,
                         ::testing::Combine(::testing::Range<std::size_t>(0, 3),
                                            ::testing::Range<std::size_t>(0, 4)),
                         param_name);

TEST(GoldenRegressionCases, EveryCaseIsCovered) {
  // The instantiation above enumerates cases by index; keep it in step with the case list.
  EXPECT_EQ(regression_cases().size(), 3u);
}

}  // namespace
}  // namespace touchdown::regression

// Every mistake in a scene file is an InvalidSceneError naming file, line, column and key path.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scene_text.hpp"
#include "touchdown/errors.hpp"

namespace touchdown::io::test {
namespace {

/// `text` with the first occurrence of `from` replaced by `to` (which must exist).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// "LINE:COLUMN" (1-based) of the first occurrence of `marker` in `text`, plus `offset` columns
/// (to point past "key: " at the value).
std::string location_of(const std::string& text, const std::string& marker,
                        std::size_t offset = 0) {
  const std::size_t at = text.find(marker) + offset;
  EXPECT_NE(at, std::string::npos) << marker;
  const std::size_t line_start = text.rfind('\n', at);
  const std::size_t column = line_start == std::string::npos ? at + 1 : at - line_start;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  return fmt::format("{}:{}", line, column);
}

/// The message of the InvalidSceneError that loading `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    load(text);
  } catch (const InvalidSceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InvalidSceneError for:\n" << text;
  return "";
}

void expect_error(const std::string& text, const std::string& expected_prefix,
                  const std::string& expected_words) {
  const std::string message = error_of(text);
  EXPECT_EQ(message.rfind(expected_prefix, 0), 0u)
      << "message: " << message << "\nexpected to start with: " << expected_prefix;
  EXPECT_NE(message.find(expected_words), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << expected_words;
}

TEST(SceneErrors, ValidSceneLoadsWithoutError) { EXPECT_NO_THROW(load(valid_scene_text())); }

TEST(SceneErrors, UnknownKeyNamesFileLineColumnAndKeyPath) {
  // Line 8, column 5 of the valid scene is soil's `friction` (counted by hand).
  const std::string text = edit(valid_scene_text(), "    friction: 0.5", "    frction: 0.5");
  expect_error(text, "test.yaml:8:5: materials.soil.frction: ",
               "unknown key 'frction' (did you mean 'friction'?)");
}

TEST(SceneErrors, UnknownTopLevelSectionIsReportedBeforeAnythingElse) {
  const std::string text = edit(valid_scene_text(), "particles:", "partcles:");
  expect_error(text, "test.yaml:" + location_of(text, "partcles") + ": partcles: ",
               "did you mean 'particles'?");
}

TEST(SceneErrors, UnknownKeyInsideAListEntryHasItsIndexInThePath) {
  const std::string text =
      edit(valid_scene_text(), "        velocity: [0, 0, -1]", "        velocty: [0, 0, -1]");
  expect_error(text,
               "test.yaml:" + location_of(text, "velocty") + ": particles[1].list[0].velocty: ",
               "unknown key");
}

TEST(SceneErrors, WrongTypeNumberExpected) {
  const std::string text = edit(valid_scene_text(), "density: 2500", "density: heavy");
  expect_error(text, "test.yaml:" + location_of(text, "heavy") + ": materials.soil.density: ",
               "expected a number, got 'heavy'");
}

TEST(SceneErrors, WrongTypeIntegerExpected) {
  const std::string text = edit(valid_scene_text(), "counts: [4, 4, 2]", "counts: [4, 4.5, 2]");
  expect_error(text, "test.yaml:" + location_of(text, "4.5") + ": particles[0].lattice.counts[1]: ",
               "expected an integer, got '4.5'");
}

TEST(SceneErrors, WrongTypeVectorOfThreeExpected) {
  const std::string text =
      edit(valid_scene_text(), "origin: [0.01, 0.01, 0.01]", "origin: [0.01, 0.01]");
  expect_error(text,
               "test.yaml:" + location_of(text, "[0.01, 0.01]") + ": particles[0].lattice.origin: ",
               "expected a list of three numbers");
}

TEST(SceneErrors, WrongTypeBooleanExpected) {
  const std::string text = edit(valid_scene_text(), "open_top: true", "open_top: maybe");
  expect_error(text, "test.yaml:" + location_of(text, "maybe") + ": boxes[0].open_top: ",
               "expected true or false");
}

TEST(SceneErrors, WrongTypeMappingExpected) {
  const std::string text = edit(
      valid_scene_text(), "time:\n  end: 0.01\n  step_fraction_of_rayleigh: 0.2", "time: 0.01");
  expect_error(text,
               "test.yaml:" + location_of(text, "0.01\noutput") + ": time: ", "expected a mapping");
}

TEST(SceneErrors, MissingRequiredKeyPointsAtItsMapping) {
  const std::string text = edit(valid_scene_text(), "    density: 2500\n", "");
  // The mapping of `soil` starts at its first key, youngs_modulus (line 4, column 5).
  expect_error(text, "test.yaml:4:5: materials.soil: ", "missing required key 'density'");
}

TEST(SceneErrors, MissingRequiredSection) {
  std::string text = valid_scene_text();
  text = edit(text, "time:\n  end: 0.01\n  step_fraction_of_rayleigh: 0.2\n", "");
  expect_error(text, "test.yaml:1:1: (top level): ", "missing required section 'time'");
}

TEST(SceneErrors, NegativeRadiusIsOutOfRange) {
  const std::string text = edit(valid_scene_text(), "radius: 0.005", "radius: -0.005");
  expect_error(text, "test.yaml:" + location_of(text, "-0.005") + ": particles[0].lattice.radius: ",
               "must be > 0, got -0.005");
}

TEST(SceneErrors, RestitutionOutsideZeroToOneIsOutOfRange) {
  for (const char* bad : {"1.5", "0", "-0.2"}) {
    const std::string text =
        edit(valid_scene_text(), "restitution: 0.5", std::string("restitution: ") + bad);
    // Value errors point at the value: line 7, column 18.
    expect_error(text, "test.yaml:7:18: materials.soil.restitution: ", "must be in (0, 1]");
  }
  // Exactly 1 (elastic) is allowed.
  EXPECT_NO_THROW(load(edit(valid_scene_text(), "restitution: 0.5", "restitution: 1")));
}

TEST(SceneErrors, PoissonRatioOutsideMinusOneToHalfIsOutOfRange) {
  for (const char* bad : {"0.5", "-1", "0.7"}) {
    const std::string text =
        edit(valid_scene_text(), "poisson_ratio: 0.3", std::string("poisson_ratio: ") + bad);
    expect_error(text, "test.yaml:5:20: materials.soil.poisson_ratio: ", "must be in (-1, 0.5)");
  }
}

TEST(SceneErrors, PairOverrideRestitutionOutOfRange) {
  const std::string text =
      edit(valid_scene_text(), "    friction: 0.2\n", "    friction: 0.2\n    restitution: 2\n");
  expect_error(
      text,
      "test.yaml:" + location_of(text, "restitution: 2", 13) + ": material_pairs[0].restitution: ",
      "must be in (0, 1]");
}

TEST(SceneErrors, TimeStepAboveTheRayleighLimitIsRejected) {
  // The Rayleigh step of the 5 mm soil spheres is about 1.9e-4 s; 1e-3 s is far above it.
  const std::string text =
      edit(valid_scene_text(), "step_fraction_of_rayleigh: 0.2", "step: 1.0e-3");
  expect_error(
      text, "test.yaml:" + location_of(text, "1.0e-3") + ": time.step: ", "above the stable limit");
  const std::string fraction =
      edit(valid_scene_text(), "step_fraction_of_rayleigh: 0.2", "step_fraction_of_rayleigh: 1.5");
  expect_error(fraction,
               "test.yaml:" + location_of(fraction, "1.5") + ": time.step_fraction_of_rayleigh: ",
               "must be in (0, 1]");
}

TEST(SceneErrors, BothStepAndFractionIsAnError) {
  const std::string text = edit(valid_scene_text(), "  step_fraction_of_rayleigh: 0.2",
                                "  step_fraction_of_rayleigh: 0.2\n  step: 1e-6");
  expect_error(text, "test.yaml:", "give only one of 'step' and 'step_fraction_of_rayleigh'");
}

TEST(SceneErrors, UnknownMaterialNameListsTheDefinedOnes) {
  const std::string text = edit(valid_scene_text(), "      material: soil", "      material: sand");
  expect_error(text, "test.yaml:" + location_of(text, "sand") + ": particles[0].lattice.material: ",
               "unknown material 'sand'; materials defined: soil, steel");
}

TEST(SceneErrors, MalformedYamlNamesTheLine) {
  const std::string text = edit(valid_scene_text(), "counts: [4, 4, 2]", "counts: [4, 4, 2");
  const std::string message = error_of(text);
  EXPECT_EQ(message.rfind("test.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
}

TEST(SceneErrors, TabIndentationIsMalformedYaml) {
  const std::string message = error_of("schema_version: 1\nmaterials:\n\tsoil: {}\n");
  EXPECT_NE(message.find("test.yaml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
}

TEST(SceneErrors, DuplicateKeyIsAnError) {
  const std::string text =
      edit(valid_scene_text(), "    density: 2500\n", "    density: 2500\n    density: 2600\n");
  expect_error(text,
               "test.yaml:" + location_of(text, "density: 2600") + ": materials.soil.density: ",
               "duplicate key 'density'");
}

TEST(SceneErrors, UnsupportedSchemaVersion) {
  const std::string text = edit(valid_scene_text(), "schema_version: 1", "schema_version: 2");
  expect_error(text, "test.yaml:1:17: schema_version: ", "unsupported schema_version 2");
}

TEST(SceneErrors, EmptyFile) { expect_error("", "test.yaml:1:1: (top level): ", "empty"); }

TEST(SceneErrors, ParticleBehindAWallIsRejected) {
  const std::string text =
      edit(valid_scene_text(), "position: [0.05, 0.05, 0.15]", "position: [0.05, -0.05, 0.15]");
  expect_error(text, "test.yaml:" + location_of(text, "- position") + ": particles[1].list: ",
               "lies behind plane 'bin/y_min'");
}

TEST(SceneErrors, StartingOverlapBeyondTheBlowUpLimitIsRejected) {
  // Spacing 0.006 m for radius 0.005 m: overlap 0.4 of the radius > the default limit 0.25.
  const std::string text = edit(valid_scene_text(), "spacing: 0.02", "spacing: 0.006");
  expect_error(text, "test.yaml:", "overlaps particle");
}

TEST(SceneErrors, OverfullRandomPackingSaysItJammed) {
  const std::string text = R"(schema_version: 1
materials:
  m: {youngs_modulus: 1e7, poisson_ratio: 0.25, density: 1000, restitution: 0.5, friction: 0.4}
particles:
  - random: {lower: [0, 0, 0], upper: [0.1, 0.1, 0.1], count: 1000, radius: 0.006, material: m,
             seed: 1, attempts_per_sphere: 200}
time: {end: 1, step_fraction_of_rayleigh: 0.2}
)";
  expect_error(text,
               "test.yaml:" + location_of(text, "count: 1000", 7) + ": particles[0].random.count: ",
               "the region is too full");
}

TEST(SceneErrors, MissingRunFileForABed) {
  const std::string text =
      edit(valid_scene_text(), "  - list:", "  - from_run: {file: no_such_run.h5}\n  - list:");
  expect_error(
      text, "test.yaml:" + location_of(text, "no_such_run.h5") + ": particles[1].from_run.file: ",
      "does not exist");
}

TEST(SceneErrors, ProbeOfAnUnknownWall) {
  const std::string text = edit(valid_scene_text(), "wall: bin/z_min", "wall: bin/z_max");
  expect_error(text, "test.yaml:" + location_of(text, "bin/z_max") + ": output.probes[1].wall: ",
               "unknown plane 'bin/z_max'");
}

TEST(SceneErrors, ProbeOfAParticleThatDoesNotExist) {
  const std::string text = edit(valid_scene_text(), "particle: -1", "particle: 33");
  expect_error(text, "test.yaml:" + location_of(text, "33") + ": output.probes[0].particle: ",
               "no such particle: the scene has 33");
}

TEST(SceneErrors, UnknownRollingModelNamesFileLineAndKey) {
  const std::string text =
      edit(valid_scene_text(), "    friction: 0.5", "    friction: 0.5\n    rolling_model: spring");
  expect_error(text,
               "test.yaml:" + location_of(text, "spring") + ": materials.soil.rolling_model: ",
               "expected one of: constant_torque, elastic_plastic");
}

TEST(SceneErrors, UnknownWordForAnEnumListsTheChoices) {
  const std::string text = edit(valid_scene_text(), "quantity: position", "quantity: place");
  expect_error(text, "test.yaml:" + location_of(text, "place") + ": output.probes[0].quantity: ",
               "expected one of: position, velocity, angular_velocity, force");
}

TEST(SceneErrors, NonFiniteNumberIsRejected) {
  const std::string text =
      edit(valid_scene_text(), "youngs_modulus: 5.0e7", "youngs_modulus: .inf");
  expect_error(text, "test.yaml:4:21: materials.soil.youngs_modulus: ", "finite");
}

TEST(SceneErrors, MissingFileIsAnInvalidSceneError) {
  try {
    load_scene_file("/nonexistent/scene.yaml");
    FAIL() << "no error";
  } catch (const InvalidSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml: cannot open"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace touchdown::io::test

// The `lander` section of a scene file (docs/scene-format.md#lander): what it resolves to, and
// that every mistake is an InvalidSceneError naming FILE:LINE:COL and the key path.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "lander_scene_text.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/lander_scene.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::io::test {
namespace {

SceneFile load(const std::string& text) { return load_scene_text(text, "landing.yaml"); }

std::string edit(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    load(text);
  } catch (const InvalidSceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InvalidSceneError for:\n" << text;
  return "";
}

/// The error starts with "landing.yaml:LINE:" where LINE is that of `marker`, and names `path`
/// and contains `words`.
void expect_error(const std::string& text, const std::string& marker, const std::string& path,
                  const std::string& words) {
  const std::string message = error_of(text);
  const std::size_t at = text.find(marker);
  ASSERT_NE(at, std::string::npos) << marker;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  EXPECT_EQ(message.rfind(fmt::format("landing.yaml:{}:", line), 0), 0u)
      << message << "\nexpected line " << line;
  EXPECT_NE(message.find(path + ":"), std::string::npos) << message;
  EXPECT_NE(message.find(words), std::string::npos) << message << "\nexpected: " << words;
}

TEST(LanderSection, ResolvesTheLanderOnTheSoil) {
  const SceneFile f = load(lander_scene_text());
  ASSERT_TRUE(f.lander);
  const LanderScene& l = *f.lander;
  EXPECT_EQ(l.description.total_mass, 200.0);
  EXPECT_EQ(l.description.fidelity, lander::LanderFidelity::rigid_with_buffers);
  EXPECT_EQ(l.footpad_material, 1);
  // Placed 1 mm above the highest particle top (0.05 + 0.05 m), centred over the bed.
  EXPECT_DOUBLE_EQ(l.soil_surface, 0.1);
  EXPECT_DOUBLE_EQ(l.description.clearance, 0.101);
  EXPECT_NEAR(l.description.horizontal_position.x, 0.0, 1e-15);
  EXPECT_NEAR(l.description.horizontal_position.y, 0.0, 1e-15);
  EXPECT_EQ(l.description.velocity.z, -1.0);
  // The paper's honeycomb stages by default (50 kN, 90 kN).
  ASSERT_EQ(l.description.buffer.stages.size(), 2u);
  EXPECT_EQ(l.description.buffer.stages[0].crush_force, 50.0e3);
  // The lander-soil pair of Table 3 for the soil material.
  ASSERT_EQ(f.scene.pair_overrides.size(), 1u);
  const MaterialPairOverride& o = f.scene.pair_overrides[0];
  EXPECT_EQ(o.material_a, 0);
  EXPECT_EQ(o.material_b, 1);
  EXPECT_EQ(*o.friction, 0.3);
  EXPECT_EQ(*o.restitution, 0.1);
}

TEST(LanderSection, SlopeTiltsGravityAndTheLanderAlongIt) {
  const std::string text = edit(lander_scene_text(), "  footpad_material: steel\n",
                                "  footpad_material: steel\n  slope_angle: 5\n"
                                "  landing_mode: 1-2-1\n"
                                "  buffer:\n    stages: [{crush_force: 1000, crush_length: 0.05}]\n");
  const SceneFile f = load(text);
  const double theta = 5.0 * M_PI / 180.0, g = 1.63;
  // 1-2-1: leg 0 (azimuth 0) uphill; the true vertical leans towards +x.
  EXPECT_NEAR(f.scene.gravity.x, -g * std::sin(theta), 1e-15);
  EXPECT_NEAR(f.scene.gravity.y, 0.0, 1e-15);
  EXPECT_NEAR(f.scene.gravity.z, -g * std::cos(theta), 1e-15);
  const lander::LanderDescription& d = f.lander->description;
  EXPECT_NEAR(d.velocity.x, -std::sin(theta), 1e-15);
  EXPECT_NEAR(d.velocity.z, -std::cos(theta), 1e-15);
  // The attitude turns the lander's axis z onto the true vertical: a rotation by theta about y.
  EXPECT_NEAR(d.attitude.w, std::cos(0.5 * theta), 1e-15);
  EXPECT_NEAR(d.attitude.y, std::sin(0.5 * theta), 1e-15);
  EXPECT_NEAR(d.attitude.x, 0.0, 1e-15);
  EXPECT_EQ(d.buffer.stages.size(), 1u);
  EXPECT_EQ(f.lander->landing_mode, "1-2-1");
  // 2-2: uphill between legs 0 and 1.
  const SceneFile two = load(edit(text, "landing_mode: 1-2-1", "landing_mode: 2-2"));
  EXPECT_NEAR(two.scene.gravity.x, two.scene.gravity.y, 1e-15);
  EXPECT_NEAR(two.lander->uphill_azimuth, M_PI / 4.0, 1e-15);
}

TEST(LanderSection, MistakesNameTheKey) {
  const std::string t = lander_scene_text();
  // A section-level error points at the section's first key.
  expect_error(edit(t, "  mass: 200\n", ""), "fidelity:", "lander", "mass");
  expect_error(edit(t, "mass: 200", "mass: -1"), "mass: -1", "lander.mass", "> 0");
  // `flexible` is accepted (in the landing loop); its damping needs it.
  EXPECT_EQ(load(edit(t, "fidelity: rigid_with_buffers", "fidelity: flexible")).lander->description.fidelity,
            lander::LanderFidelity::flexible);
  expect_error(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  structure_damping: {mass_damping: 1}\n"),
               "structure_damping", "lander.structure_damping", "fidelity: flexible");
  expect_error(edit(edit(t, "fidelity: rigid_with_buffers", "fidelity: flexible"), "  clearance: 0.001\n",
                    "  clearance: 0.001\n  structure_damping: {stiffness_damping: -1}\n"),
               "stiffness_damping", "lander.structure_damping.stiffness_damping", ">= 0");
  EXPECT_FALSE(load(edit(edit(t, "fidelity: rigid_with_buffers", "fidelity: flexible"),
                         "  clearance: 0.001\n",
                         "  clearance: 0.001\n  structure_implicit_exchange: false\n"))
                   .lander->description.structure_implicit_exchange);
  const std::string flexible = edit(t, "fidelity: rigid_with_buffers", "fidelity: flexible");
  EXPECT_EQ(load(edit(flexible, "  clearance: 0.001\n", "  clearance: 0.001\n  multi_rate_steps: 2\n"))
                .lander->description.multi_rate_steps,
            2);
  EXPECT_EQ(load(edit(flexible, "  clearance: 0.001\n", "  clearance: 0.001\n  multi_rate_steps: 4\n"))
                .lander->description.multi_rate_steps,
            4);  // the dishes at the DEM step inside the long step (theory/coupling.md section 7)
  expect_error(edit(flexible, "  clearance: 0.001\n", "  clearance: 0.001\n  multi_rate_steps: 5\n"),
               "multi_rate_steps", "lander.multi_rate_steps", "not verified");
  EXPECT_EQ(load(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  multi_rate_steps: 4\n"))
                .lander->description.multi_rate_steps,
            4);  // the buffered lander at k = 4 follows single rate (docs/landing.md)
  expect_error(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  structure_implicit_exchange: false\n"),
               "structure_implicit_exchange", "lander.structure_implicit_exchange", "fidelity: flexible");
  expect_error(edit(t, "fidelity: rigid_with_buffers", "fidelity: wobbly"), "fidelity:",
               "lander.fidelity", "rigid, rigid_with_buffers, flexible");
  expect_error(edit(t, "footpad_material: steel", "footpad_material: gold"), "footpad_material",
               "lander.footpad_material", "gold");
  expect_error(edit(t, "footpad_material: steel", "footpad_material: soil"), "footpad_material",
               "lander.footpad_material", "own material");
  expect_error(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  landing_mode: 2-2\n"),
               "landing_mode", "lander.landing_mode", "needs a slope");
  expect_error(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  landing_mode: 3-1\n"),
               "landing_mode", "lander.landing_mode", "4-0, 2-2, 1-2-1");
  expect_error(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  position: [2.0, 0]\n"),
               "position:", "lander.position", "outside the bed");
}

TEST(LanderSection, StrutContactsAreOnByDefaultAndCanBeSwitchedOff) {
  const std::string t = lander_scene_text();
  EXPECT_TRUE(load(t).lander->description.strut_contacts);
  EXPECT_FALSE(load(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  strut_contacts: false\n"))
                   .lander->description.strut_contacts);
  expect_error(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  strut_contacts: maybe\n"),
               "strut_contacts", "lander.strut_contacts", "");
}

TEST(LanderSection, SlopeNeedsVerticalGravityAndOnePairDefinition) {
  const std::string t = lander_scene_text();
  const std::string sloped =
      edit(edit(t, "gravity: [0, 0, -1.63]", "gravity: [0.1, 0, -1.63]"), "  clearance: 0.001\n",
           "  clearance: 0.001\n  slope_angle: 5\n");
  expect_error(sloped, "slope_angle", "lander.slope_angle", "[0, 0, -g]");
  const std::string paired =
      edit(t, "boxes:", "material_pairs:\n  - materials: [soil, steel]\n    friction: 0.2\nboxes:");
  expect_error(paired, "footpad_material", "lander.footpad_material", "one place");
  expect_error(edit(t, "  clearance: 0.001\n", "  clearance: 0.001\n  clearence: 0.001\n"),
               "clearence", "lander.clearence", "clearance");
  const std::string with_bodies = edit(
      t, "output:", "multibody:\n  bodies:\n    - {name: b, mass: 1, inertia: [1, 1, 1], "
                    "position: [0, 0, 3]}\noutput:");
  expect_error(with_bodies, "mass: 200", "lander", "not both");
}

}  // namespace
}  // namespace touchdown::io::test

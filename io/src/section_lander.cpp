// Section `lander`: the parametric four-leg lander (reference_cpu/lander, docs/theory/lander.md)
// and its initial state on the scene's soil: mass, fidelity level, landing speed, attitude, slope,
// position, buffer stages, footpad material and the lander-soil contact pair (Table 3: friction
// 0.3, restitution 0.1). Processed after `particles` (the lander is placed on the soil's top),
// `gravity` (a slope tilts it) and `time` (the buffers' stable step is checked against it).
// Format: docs/scene-format.md#lander.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "scene_sections.hpp"
#include "touchdown/io/lander_scene.hpp"
#include "touchdown/lander/lander_model.hpp"
#include "touchdown/mbd/multibody_system.hpp"

namespace touchdown::io::detail {

namespace {

constexpr double kDegree = M_PI / 180.0;

mbd::Quaternion axis_angle(Vec3 axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z};
}

/// a * b: rotation b first, then a.
mbd::Quaternion compose(const mbd::Quaternion& a, const mbd::Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Vec3 rotate(const mbd::Quaternion& q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

mbd::Quaternion read_attitude(const Value& v) {
  MapReader m(v);
  const Value axis_value = m.required("axis");
  const Vec3 axis = axis_value.as_vec3();
  const double angle = m.required_number("angle", Bounds::closed(-180.0, 180.0));
  m.finish();
  const double length = norm(axis);
  if (!(length > 0.0)) axis_value.fail("the rotation axis must not be zero");
  return axis_angle((1.0 / length) * axis, angle * kDegree);
}

mbd::HoneycombBuffer read_buffer(const Value& v) {
  MapReader m(v);
  mbd::HoneycombBuffer b;
  if (const auto stages = m.optional("stages")) {
    b.stages.clear();
    for (const Value& stage : stages->elements()) {
      MapReader s(stage);
      mbd::HoneycombStage st;
      st.crush_force = s.required_number("crush_force", Bounds::positive());
      st.crush_length = s.required_number("crush_length", Bounds::positive());
      s.finish();
      b.stages.push_back(st);
    }
    if (b.stages.empty()) {
      stages->fail("give at least one stage (or leave stages out for the paper's 50/90 kN)");
    }
  }
  b.elastic_stiffness = m.number("elastic_stiffness", b.elastic_stiffness, Bounds::positive());
  b.hard_stop_stiffness =
      m.number("hard_stop_stiffness", b.hard_stop_stiffness, Bounds::positive());
  b.initiation_peak_factor =
      m.number("initiation_peak_factor", b.initiation_peak_factor, Bounds{1.0, true, {}, true});
  b.initiation_length = m.number("initiation_length", b.initiation_length, Bounds::non_negative());
  m.finish();
  return b;
}

lander::LanderResolution read_resolution(const Value& v) {
  MapReader m(v);
  lander::LanderResolution r;
  const auto count = [&m](const char* key, int fallback, int lower) {
    if (const auto value = m.optional(key)) return static_cast<int>(value->as_int(lower, 1000));
    return fallback;
  };
  r.footpad_rings = count("footpad_rings", r.footpad_rings, 1);
  r.footpad_sectors = count("footpad_sectors", r.footpad_sectors, 3);
  r.cabin_divisions = count("cabin_divisions", r.cabin_divisions, 1);
  r.cabin_height_divisions = count("cabin_height_divisions", r.cabin_height_divisions, 1);
  r.beam_elements_per_strut = count("beam_elements_per_strut", r.beam_elements_per_strut, 1);
  m.finish();
  return r;
}

}  // namespace

void parse_lander(const std::optional<Value>& section, SceneBuilder& builder) {
  if (!section) return;
  Scene& scene = builder.out.scene;
  MapReader m(*section);
  auto out = std::make_shared<LanderScene>();
  lander::LanderDescription& d = out->description;
  std::map<std::string, Value> where;  // description field -> the value that set it

  const Value mass = m.required("mass");
  d.total_mass = mass.as_double(Bounds::positive());
  where.emplace("total_mass", mass);
  if (const auto v = m.optional("name")) d.name = v->as_string();
  if (const auto v = m.optional("fidelity")) {
    d.fidelity = v->as_enum<lander::LanderFidelity>(
        {{"rigid", lander::LanderFidelity::rigid},
         {"rigid_with_buffers", lander::LanderFidelity::rigid_with_buffers},
         {"flexible", lander::LanderFidelity::flexible}});
  }
  const Value speed = m.required("landing_speed");
  out->landing_speed = speed.as_double(Bounds::non_negative());
  Vec3 horizontal;
  if (const auto v = m.optional("horizontal_velocity")) {
    const std::vector<Value> xy = v->elements();
    if (xy.size() != 2) v->fail(fmt::format("expected [vx, vy], got {} numbers", xy.size()));
    horizontal = {xy[0].as_double(), xy[1].as_double(), 0.0};
  }
  mbd::Quaternion attitude;
  if (const auto v = m.optional("attitude")) attitude = read_attitude(*v);
  if (const auto v = m.optional("angular_velocity")) d.angular_velocity = v->as_vec3();

  // Slope: the bed surface stays the plane z = const of the scene; the true vertical leans by
  // the slope angle towards the uphill azimuth, so gravity and the lander's axis tilt with it.
  const std::optional<Value> slope_value = m.optional("slope_angle");
  if (slope_value) out->slope_angle = slope_value->as_double(Bounds::closed(0.0, 45.0)) * kDegree;
  std::optional<Value> mode_value = m.optional("landing_mode");
  std::optional<Value> azimuth_value = m.optional("uphill_azimuth");
  if (mode_value) {
    out->landing_mode = mode_value->as_string();
    if (azimuth_value) {
      azimuth_value->fail("give either landing_mode or uphill_azimuth, not both");
    }
    if (out->landing_mode == "4-0") {
      if (out->slope_angle != 0.0) {
        mode_value->fail("4-0 (all four legs at once) is the level landing: slope_angle must be 0");
      }
    } else if (out->landing_mode == "2-2") {
      out->uphill_azimuth = 45.0 * kDegree;  // legs 0 and 1 uphill: they touch first
    } else if (out->landing_mode == "1-2-1") {
      out->uphill_azimuth = 0.0;  // leg 0 uphill: it touches first, legs 1 and 3, then leg 2
    } else {
      mode_value->fail("unknown value '" + out->landing_mode + "'; expected one of: 4-0, 2-2, 1-2-1");
    }
    if (out->landing_mode != "4-0" && out->slope_angle == 0.0) {
      mode_value->fail(fmt::format("{} needs a slope: set slope_angle (the paper uses 5 degrees)",
                                   out->landing_mode));
    }
  } else if (azimuth_value) {
    out->uphill_azimuth = azimuth_value->as_double(Bounds::closed(-360.0, 360.0)) * kDegree;
  }

  std::optional<Value> position_value = m.optional("position");
  const double clearance = m.number("clearance", 0.005, Bounds::non_negative());
  if (const auto v = m.optional("buffer")) {
    d.buffer = read_buffer(*v);
    where.emplace("buffer", *v);
  }
  if (const auto v = m.optional("resolution")) {
    d.resolution = read_resolution(*v);
    where.emplace("resolution", *v);
  }
  if (const auto v = m.optional("structure_damping")) {
    // Rayleigh damping of the flexible level's FEM structures (C = alpha M + beta K).
    if (d.fidelity != lander::LanderFidelity::flexible) {
      v->fail("structure_damping damps the FEM structure of `fidelity: flexible`; this lander is " +
              std::string(lander::to_string(d.fidelity)));
    }
    MapReader damping(*v);
    d.structure_damping.mass_damping =
        damping.number("mass_damping", 0.0, Bounds::non_negative());
    d.structure_damping.stiffness_damping =
        damping.number("stiffness_damping", 0.0, Bounds::non_negative());
    damping.finish();
    where.emplace("structure_damping", *v);
  }
  if (const auto v = m.optional("structure_implicit_exchange")) {
    if (d.fidelity != lander::LanderFidelity::flexible) {
      v->fail("structure_implicit_exchange is the soil-structure exchange of `fidelity: flexible`; "
              "this lander is " + std::string(lander::to_string(d.fidelity)));
    }
    d.structure_implicit_exchange = v->as_bool();
  }
  if (const auto v = m.optional("multi_rate_steps")) {
    d.multi_rate_steps = static_cast<int>(v->as_int(1, 1000));
    // Measured (docs/landing.md, multi-rate; theory/coupling.md section 7): at the flexible level
    // the footpad dishes rang up at k = 4 while they stepped at the long step (before b7ff460
    // without bound; after it the quick scene's closure still rose past 6e-3 in 0.1 s). Since
    // the dishes step at the DEM step inside the long step from k = 3 (LanderLanding), k = 2, 3, 4
    // follow single rate on the quick scene (closure 3.5e-4 with the long-step dishes at k = 2,
    // 1.5e-4 and 5.3e-4 at k = 3, 4, against 1.4e-4 at k = 1, at 0.1 s; the paper scene at k = 4
    // -5.8e-4 against -5.2e-4); larger k is not verified on a lander-scale bed.
    constexpr int verified_flexible_multi_rate = 4;
    if (d.fidelity == lander::LanderFidelity::flexible &&
        d.multi_rate_steps > verified_flexible_multi_rate) {
      v->fail(fmt::format("multi_rate_steps {} at `fidelity: flexible`: above {} the soil-shell "
                          "exchange is not verified on lander-scale soil beds (docs/landing.md, "
                          "\"Multi-rate\"); use 1 to {}",
                          d.multi_rate_steps, verified_flexible_multi_rate,
                          verified_flexible_multi_rate));
    }
  }
  if (const auto v = m.optional("strut_contacts")) {
    // The struts as capsules touching the soil (default on); false: the footpads alone.
    d.strut_contacts = v->as_bool();
  }
  const Value footpad_value = m.required("footpad_material");
  out->footpad_material = builder.material(footpad_value);
  MaterialPairOverride contact;
  contact.friction = 0.3;     // Table 3
  contact.restitution = 0.1;  // Table 3
  std::optional<Value> contact_value = m.optional("soil_contact");
  if (contact_value) {
    MapReader c(*contact_value);
    contact.friction = c.number("friction", 0.3, Bounds::non_negative());
    contact.restitution = c.number("restitution", 0.1, Bounds::open_closed(0.0, 1.0));
    if (const auto v = c.optional("rolling_friction")) {
      contact.rolling_friction = v->as_double(Bounds::non_negative());
    }
    c.finish();
  }
  m.finish();

  // Needs soil, and nothing else that moves bodies.
  if (scene.particles.size() == 0) {
    section->fail("the lander lands on the scene's particles, and the scene has none");
  }
  if (!scene.multibody.bodies.empty()) {
    section->fail("a scene has either a lander or a multibody section, not both");
  }

  // The lander-soil pair for every particle material.
  std::set<int> soil_materials(scene.particles.material.begin(), scene.particles.material.end());
  for (const int soil : soil_materials) {
    if (soil == out->footpad_material) {
      footpad_value.fail("the footpad material is also a particle material; give the footpads "
                         "their own material");
    }
    for (const MaterialPairOverride& earlier : scene.pair_overrides) {
      const bool same = (earlier.material_a == soil && earlier.material_b == out->footpad_material) ||
                        (earlier.material_b == soil && earlier.material_a == out->footpad_material);
      if (same) {
        (contact_value ? *contact_value : footpad_value)
            .fail(fmt::format("material_pairs already overrides the pair ({}, {}); give the "
                              "lander-soil contact in one place (here: lander.soil_contact)",
                              scene.materials[static_cast<std::size_t>(soil)].name,
                              scene.materials[static_cast<std::size_t>(out->footpad_material)].name));
      }
    }
    MaterialPairOverride o = contact;
    o.material_a = soil;
    o.material_b = out->footpad_material;
    scene.pair_overrides.push_back(o);
  }

  // The slope tilts gravity: U = cos(theta) z + sin(theta) h, h the uphill direction.
  const double g = norm(scene.gravity);
  const Vec3 uphill{std::cos(out->uphill_azimuth), std::sin(out->uphill_azimuth), 0.0};
  mbd::Quaternion slope;
  if (out->slope_angle > 0.0) {
    if (!(g > 0.0) || std::fabs(scene.gravity.x) + std::fabs(scene.gravity.y) > 1e-12 * g ||
        scene.gravity.z > 0.0) {
      slope_value->fail("a slope tilts the scene's gravity, so give gravity as [0, 0, -g]");
    }
    slope = axis_angle({-uphill.y, uphill.x, 0.0}, out->slope_angle);
    const Vec3 up = rotate(slope, {0.0, 0.0, 1.0});
    scene.gravity = -g * up;
    builder.out.notes.push_back(fmt::format(
        "{}: a {:g} degree slope rising towards azimuth {:g} degrees: gravity tilted to "
        "[{:.4f}, {:.4f}, {:.4f}] m/s^2, the lander's axis and velocity along it",
        section->path(), out->slope_angle / kDegree, out->uphill_azimuth / kDegree,
        scene.gravity.x, scene.gravity.y, scene.gravity.z));
  }
  const Vec3 up = g > 0.0 ? (-1.0 / g) * scene.gravity : Vec3{0.0, 0.0, 1.0};
  d.attitude = compose(slope, attitude);
  d.velocity = -out->landing_speed * up + rotate(slope, horizontal);

  // Placement on the soil: the lowest footpad point `clearance` above the highest particle top;
  // the centre of mass over the middle of the bed (the particles' x-y extent) unless given.
  double top = -std::numeric_limits<double>::infinity();
  Vec3 lower{1e300, 1e300, 0.0}, upper{-1e300, -1e300, 0.0};
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const Vec3& x = scene.particles.position[i];
    top = std::max(top, x.z + scene.particles.radius[i]);
    const double r = scene.particles.radius[i];
    lower = {std::min(lower.x, x.x - r), std::min(lower.y, x.y - r), 0.0};
    upper = {std::max(upper.x, x.x + r), std::max(upper.y, x.y + r), 0.0};
  }
  out->soil_surface = top;
  d.clearance = top + clearance;
  d.horizontal_position = 0.5 * (lower + upper);
  if (position_value) {
    const std::vector<Value> xy = position_value->elements();
    if (xy.size() != 2) {
      position_value->fail(fmt::format("expected [x, y], got {} numbers", xy.size()));
    }
    d.horizontal_position = {xy[0].as_double(), xy[1].as_double(), 0.0};
  }

  // Build it once: the builder's own checks (named lander.<field>), the footprint on the bed and
  // the buffers' stable step.
  try {
    const lander::LanderModel model = lander::build_lander_model(d);
    for (std::size_t k = 0; k < model.meshes.size(); ++k) {
      const coupling::BodyMesh& pad = model.meshes[k];
      const mbd::RigidBody& body = model.multibody.bodies[static_cast<std::size_t>(pad.body)];
      Vec3 centre;
      for (const Vec3& v : pad.body_vertices) centre += rotate(body.orientation, v);
      centre = body.position + (1.0 / static_cast<double>(pad.body_vertices.size())) * centre;
      const bool inside = centre.x >= lower.x && centre.x <= upper.x && centre.y >= lower.y &&
                          centre.y <= upper.y;
      if (!inside) {
        (position_value ? *position_value : *section)
            .fail(fmt::format("footpad {} at ({:.3f}, {:.3f}) m is outside the bed's particles "
                              "(x {:.3f}..{:.3f}, y {:.3f}..{:.3f} m)",
                              k, centre.x, centre.y, lower.x, upper.x, lower.y, upper.y));
      }
    }
    mbd::MultibodyDescription bodies = model.multibody;
    bodies.gravity = scene.gravity;
    const mbd::MultibodySystem system(bodies, mbd::MultibodySettings{scene.time.step});
    const mbd::StableTimeStepEstimate estimate = system.stable_time_step_estimate();
    if (scene.time.step > estimate.time_step) {
      section->fail(fmt::format(
          "the time step {:.4g} s is above the lander's stable step {:.4g} s set by {} '{}' in "
          "its stiffest state (lower time.step)",
          scene.time.step, estimate.time_step, mbd::element_kind_name(estimate.limiting.kind),
          estimate.limiting.name));
    }
    builder.out.notes.push_back(fmt::format(
        "{}: {} lander of {:g} kg (legs {:.1f} %, {} bodies{}), landing at {:g} m/s{}, lowest "
        "footpad {:g} m above the soil top z = {:.4f} m",
        section->path(), lander::to_string(d.fidelity), d.total_mass,
        100.0 * model.mass.leg_fraction(), model.multibody.bodies.size(),
        d.fidelity == lander::LanderFidelity::flexible
            ? fmt::format(", {} finite elements ({} shells, {} beams) on {} bodies",
                          model.structure.element_count(), model.structure.shell_elements,
                          model.structure.beam_elements,
                          model.multibody.bodies.size())
            : std::string(),
        out->landing_speed,
        out->landing_mode.empty() ? std::string() : " (mode " + out->landing_mode + ")",
        clearance, top));
  } catch (const InvalidSceneError& error) {
    const std::string message = error.what();
    if (message.rfind(builder.source.display_name, 0) == 0) throw;  // already located
    for (const auto& [field, value] : where) {
      if (message.find("lander." + field) != std::string::npos) value.fail(message);
    }
    section->fail(message);
  }
  builder.out.lander = std::move(out);
}

}  // namespace touchdown::io::detail

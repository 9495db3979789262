// Section `clumps`: rigid multi-sphere clumps (docs/theory/dem.md "Clumps"): templates by name,
// bodies placing them. Each body's members are appended to the particles, after those of the
// `particles` section, in template order, at the rigid pose and motion (append_clump).
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <string>

#include "scene_sections.hpp"
#include "touchdown/clump_pose.hpp"

namespace touchdown::io::detail {
namespace {

mbd::Quaternion read_orientation(const Value& v) {
  const std::vector<Value> q = v.elements();
  if (q.size() != 4) v.fail(fmt::format("expected [w, x, y, z], got {} numbers", q.size()));
  const mbd::Quaternion out{q[0].as_double(), q[1].as_double(), q[2].as_double(), q[3].as_double()};
  const double n = quaternion_norm(out);
  if (!(n > 0.0) || !std::isfinite(n)) v.fail("the quaternion must be finite and non-zero");
  return normalised(out);
}

}  // namespace

void parse_clumps(const std::optional<Value>& section, SceneBuilder& builder) {
  if (!section) return;
  Scene& scene = builder.out.scene;
  MapReader m(*section);
  const int columns = static_cast<int>(
      m.number("integration_columns", scene.clumps.integration_columns, Bounds::closed(8.0, 1e5)));
  if (!builder.clumps_from_file.empty() && columns != scene.clumps.integration_columns) {
    section->fail(
        fmt::format("integration_columns = {} disagrees with the clumps restored from {} "
                    "(clumps/integration_columns = {}): the union's mass properties "
                    "would differ from the run's",
                    columns, builder.clumps_from_file, scene.clumps.integration_columns));
  }
  scene.clumps.integration_columns = columns;
  std::map<std::string, int> template_index;
  for (std::size_t t = 0; t < scene.clumps.templates.size(); ++t) {
    template_index[scene.clumps.templates[t].name] = static_cast<int>(t);  // restored (from_run)
  }
  // With clumps restored by from_run the templates may all come from the run file.
  const bool restored_templates = !builder.clump_template_file.empty();
  const std::optional<Value> templates_value =
      restored_templates ? m.optional("templates") : std::optional<Value>(m.required("templates"));
  const Value templates = templates_value ? *templates_value : *section;
  if (!restored_templates && (templates.is_null() || templates.node().size() == 0)) {
    templates.fail("define at least one template");
  }
  MapReader names(templates);
  for (auto it = templates.node().begin();
       templates_value && !templates.is_null() && it != templates.node().end(); ++it) {
    const std::string name = it->first.Scalar();
    names.has(name);
    const Value value = templates.child(it->second, name, it->first.Mark());
    MapReader t(value);
    ClumpTemplate shape;
    shape.name = name;
    const Value members = t.required("members");
    for (const Value& item : members.elements()) {
      MapReader member(item);
      shape.member_offsets.push_back(member.required("offset").as_vec3());
      shape.member_radii.push_back(member.required_number("radius", Bounds::positive()));
      member.finish();
    }
    if (shape.member_radii.empty()) members.fail("list at least one member");
    t.finish();
    // A template restored from a run file (particles: - from_run) may be named again here; it
    // must have the same members (restore_clump_template refuses it otherwise).
    const auto restored = builder.clump_template_file.find(name);
    if (restored != builder.clump_template_file.end()) {
      template_index[name] = restore_clump_template(shape, restored->second, value, builder, false);
      continue;
    }
    template_index[name] = static_cast<int>(scene.clumps.templates.size());
    scene.clumps.templates.push_back(shape);
  }
  if (templates_value) names.finish();
  // Restored clumps (from_run) need no new bodies: the section may only name their templates
  // (which are then checked) and set integration_columns.
  const std::size_t restored_bodies = scene.clumps.bodies.size();
  if (restored_bodies > 0 && !m.optional("bodies")) {
    m.finish();
    return;
  }
  const Value bodies = m.required("bodies");
  for (const Value& item : bodies.elements()) {
    MapReader b(item);
    const Value template_name = b.required("template");
    const auto found = template_index.find(template_name.as_string());
    if (found == template_index.end()) {
      std::string list;
      for (const auto& [name, index] : template_index) list += (list.empty() ? "" : ", ") + name;
      template_name.fail(fmt::format("no template '{}'; defined: {}", template_name.as_string(), list));
    }
    Clump c;
    c.template_index = found->second;
    const int material = builder.material(b.required("material"));
    c.scale = b.number("scale", 1.0, Bounds::positive());
    c.position = b.required("position").as_vec3();
    if (const auto v = b.optional("orientation")) c.orientation = read_orientation(*v);
    if (const auto v = b.optional("velocity")) c.velocity = v->as_vec3();
    if (const auto v = b.optional("angular_velocity")) c.angular_velocity = v->as_vec3();
    b.finish();
    append_clump(scene, c, material);
  }
  if (scene.clumps.bodies.size() == restored_bodies) bodies.fail("list at least one body");
  m.finish();
}

}  // namespace touchdown::io::detail

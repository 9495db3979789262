// Entry points of the scene-file reader: YAML parsing, top-level key checks, section dispatch.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scene_sections.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/io/scene_file.hpp"

namespace touchdown::io {

namespace detail {

int SceneBuilder::material(const Value& value) const {
  const std::string name = value.as_string();
  const auto it = material_index.find(name);
  if (it != material_index.end()) return it->second;
  std::vector<std::string> names;
  std::string list;
  for (const auto& [n, index] : material_index) {
    names.push_back(n);
    list += (list.empty() ? "" : ", ") + n;
  }
  const std::string near = nearest_word(name, names);
  value.fail("unknown material '" + name + "'" +
             (near.empty() ? std::string() : " (did you mean '" + near + "'?)") +
             "; materials defined: " + list);
}

int SceneBuilder::plane(const Value& value) const {
  const std::string name = value.as_string();
  const auto it = plane_index.find(name);
  if (it != plane_index.end()) return it->second;
  std::vector<std::string> names;
  std::string list;
  for (const Plane& p : out.scene.planes) {
    names.push_back(p.name);
    list += (list.empty() ? "" : ", ") + p.name;
  }
  const std::string near = nearest_word(name, names);
  value.fail("unknown plane '" + name + "'" +
             (near.empty() ? std::string() : " (did you mean '" + near + "'?)") +
             "; planes defined: " + (list.empty() ? std::string("none") : list));
}

void SceneBuilder::add_plane(Plane plane, const Value& where) {
  if (plane_index.count(plane.name) != 0) {
    where.fail("a plane named '" + plane.name + "' already exists");
  }
  plane_index[plane.name] = static_cast<int>(out.scene.planes.size());
  out.scene.planes.push_back(std::move(plane));
}

void parse_schema_version(const std::optional<Value>& section, SceneBuilder&) {
  const std::int64_t version = section->as_int();
  if (version != scene_schema_version) {
    section->fail(fmt::format("unsupported schema_version {}; this touchdown reads version {}",
                              version, scene_schema_version));
  }
}

}  // namespace detail

namespace {

using detail::MapReader;
using detail::SourceFile;
using detail::Value;

SceneFile parse(const std::string& text, const std::filesystem::path& path) {
  SceneFile out;
  out.path = path;
  out.text = text;
  SourceFile source{path.string(), path.parent_path()};

  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.is_null() ? source.display_name
                                               : fmt::format("{}:{}:{}", source.display_name,
                                                             e.mark.line + 1, e.mark.column + 1);
    throw InvalidSceneError(fmt::format("{}: malformed YAML: {}", where, e.msg));
  }
  const Value top(root, "", &source, YAML::Mark());
  if (top.is_null()) top.fail("the scene file is empty");
  MapReader reader(top);

  // Unknown top-level keys first: a misspelt section must not surface as a confusing later error.
  for (const detail::SectionEntry& entry : detail::scene_sections()) reader.has(entry.key);
  reader.finish();

  // A structural analysis alone (a `structure` section, no particles) needs neither particle
  // materials nor the DEM time settings (docs/scene-format.md#structure).
  const bool structure_only = reader.has("structure") && !reader.has("particles");
  detail::SceneBuilder builder{out, source, {}, {}, {}, {}};
  for (const detail::SectionEntry& entry : detail::scene_sections()) {
    std::optional<Value> section = reader.optional(entry.key);
    const std::string key = entry.key;
    if (!section && structure_only && (key == "materials" || key == "time")) continue;
    if (!section && entry.required) {
      top.fail(fmt::format("missing required section '{}'", entry.key));
    }
    entry.parse(section, builder);
  }
  return out;
}

}  // namespace

SceneFile load_scene_text(const std::string& text, const std::filesystem::path& path) {
  return parse(text, path);
}

SceneFile load_scene_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidSceneError(fmt::format("{}: cannot open the scene file", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

std::int64_t total_steps(const Scene& scene) {
  // Round up, but forgive the round-off of end_time / step landing just above an integer.
  const double ratio = scene.time.end_time / scene.time.step;
  return static_cast<std::int64_t>(std::ceil(ratio * (1.0 - 1e-12)));
}

}  // namespace touchdown::io

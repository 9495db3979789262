#pragma once
// The sections of a scene file. Each top-level key has one parse function in its own source file
// (section_*.cpp); scene_sections.cpp lists them in one table, in the order they are processed.
// A later part of the project adds a section by writing its file and adding one table row.

#include <map>
#include <optional>
#include <span>
#include <string>

#include "touchdown/io/scene_file.hpp"
#include "yaml_value.hpp"

namespace touchdown::io::detail {

/// What the sections build, and what they share: name tables filled by earlier sections and
/// looked up by later ones.
struct SceneBuilder {
  SceneFile& out;
  const SourceFile& source;
  std::map<std::string, int> material_index;  ///< filled by `materials`
  std::map<std::string, int> plane_index;     ///< filled by `planes` and `boxes`
  /// The run file whose clumps `particles: - from_run` restored (empty: none), and each restored
  /// template's file: the `clumps` section must agree with them (same integration_columns, a
  /// template of the same name the same members).
  std::string clumps_from_file;
  std::map<std::string, std::string> clump_template_file;

  /// The material named by `value` (a word); fails with the list of defined materials.
  int material(const Value& value) const;
  /// The plane named by `value`; fails with the list of defined planes.
  int plane(const Value& value) const;
  /// Adds a plane, rejecting a duplicate name at `where`.
  void add_plane(Plane plane, const Value& where);
};

/// Adds clump template `shape` restored from run file `file` to the scene, or finds the scene's
/// template of the same name, which must have bitwise the same members (else fails at `where`
/// naming the file and the field). `shape_from_file`: `shape` is the file's (else the scene's,
/// checked against the one restored before). Returns its index in Scene::clumps.templates.
int restore_clump_template(const ClumpTemplate& shape, const std::string& file, const Value& where,
                           SceneBuilder& builder, bool shape_from_file);

/// Parses one section. `section` is empty when the file does not have the key (sections with
/// defaults set them then; required sections are rejected before the call).
using SectionParser = void (*)(const std::optional<Value>& section, SceneBuilder& builder);

struct SectionEntry {
  const char* key;
  SectionParser parse;
  bool required;
};

/// All sections, in processing order (materials before what names them, particles before time,
/// time before output).
std::span<const SectionEntry> scene_sections();

void parse_schema_version(const std::optional<Value>& section, SceneBuilder& builder);
void parse_materials(const std::optional<Value>& section, SceneBuilder& builder);
void parse_material_pairs(const std::optional<Value>& section, SceneBuilder& builder);
void parse_particles(const std::optional<Value>& section, SceneBuilder& builder);
void parse_clumps(const std::optional<Value>& section, SceneBuilder& builder);
void parse_bonds(const std::optional<Value>& section, SceneBuilder& builder);
void parse_boundaries(const std::optional<Value>& section, SceneBuilder& builder);
void parse_planes(const std::optional<Value>& section, SceneBuilder& builder);
void parse_boxes(const std::optional<Value>& section, SceneBuilder& builder);
void parse_periodic_box(const std::optional<Value>& section, SceneBuilder& builder);
void parse_gravity(const std::optional<Value>& section, SceneBuilder& builder);
void parse_neighbours(const std::optional<Value>& section, SceneBuilder& builder);
void parse_safety(const std::optional<Value>& section, SceneBuilder& builder);
void parse_time(const std::optional<Value>& section, SceneBuilder& builder);
void parse_multibody(const std::optional<Value>& section, SceneBuilder& builder);
void parse_structure(const std::optional<Value>& section, SceneBuilder& builder);
void parse_lander(const std::optional<Value>& section, SceneBuilder& builder);
void parse_output(const std::optional<Value>& section, SceneBuilder& builder);

}  // namespace touchdown::io::detail

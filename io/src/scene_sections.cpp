#include "scene_sections.hpp"

#include <array>

namespace touchdown::io::detail {

std::span<const SectionEntry> scene_sections() {
  // Processing order matters: names are defined before they are used, particles exist before the
  // time step is checked against their Rayleigh step, and the end time is known before output
  // defaults are derived from it.
  static constexpr std::array<SectionEntry, 18> table{{
      {"schema_version", parse_schema_version, true},
      {"materials", parse_materials, true},
      {"material_pairs", parse_material_pairs, false},
      {"planes", parse_planes, false},
      {"boxes", parse_boxes, false},
      {"periodic_box", parse_periodic_box, false},
      {"neighbours", parse_neighbours, false},
      {"safety", parse_safety, false},
      {"particles", parse_particles, false},
      {"clumps", parse_clumps, false},
      {"bonds", parse_bonds, false},
      {"boundaries", parse_boundaries, false},
      {"gravity", parse_gravity, false},
      {"time", parse_time, true},
      {"multibody", parse_multibody, false},
      {"structure", parse_structure, false},
      {"lander", parse_lander, false},
      {"output", parse_output, false},
  }};
  return table;
}

}  // namespace touchdown::io::detail

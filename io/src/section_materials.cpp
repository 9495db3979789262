// Sections `materials` (by name) and `material_pairs` (pairwise overrides).
#include <fmt/format.h>

#include "scene_sections.hpp"

namespace touchdown::io::detail {

void parse_materials(const std::optional<Value>& section, SceneBuilder& builder) {
  MapReader materials(*section);
  if (section->is_null() || section->node().size() == 0) {
    section->fail("define at least one material");
  }
  for (auto it = section->node().begin(); it != section->node().end(); ++it) {
    const std::string name = it->first.Scalar();
    materials.has(name);
    const Value value = section->child(it->second, name, it->first.Mark());
    MapReader m(value);
    Material material;
    material.name = name;
    material.youngs_modulus = m.required_number("youngs_modulus", Bounds::positive());
    // Thermodynamic bounds of an isotropic solid; 0.5 (incompressible) makes Hertz singular.
    material.poisson_ratio = m.required_number("poisson_ratio", Bounds::open(-1.0, 0.5));
    material.density = m.required_number("density", Bounds::positive());
    material.restitution = m.required_number("restitution", Bounds::open_closed(0.0, 1.0));
    material.friction = m.required_number("friction", Bounds::non_negative());
    material.rolling_friction = m.number("rolling_friction", 0.0, Bounds::non_negative());
    if (const auto model = m.optional("rolling_model")) {
      material.rolling_model = model->as_enum<RollingModel>(
          {{"constant_torque", RollingModel::constant_torque},
           {"elastic_plastic", RollingModel::elastic_plastic}});
    }
    if (const auto model = m.optional("normal_force_model")) {
      material.normal_force_model = model->as_enum<NormalForceModel>(
          {{"tension_allowed", NormalForceModel::tension_allowed},
           {"clipped_at_zero", NormalForceModel::clipped_at_zero}});
    }
    m.finish();
    builder.material_index[name] = static_cast<int>(builder.out.scene.materials.size());
    builder.out.scene.materials.push_back(material);
  }
  materials.finish();
}

void parse_material_pairs(const std::optional<Value>& section, SceneBuilder& builder) {
  if (!section) return;
  for (const Value& item : section->elements()) {
    MapReader m(item);
    const Value names = m.required("materials");
    const std::vector<Value> pair = names.elements();
    if (pair.size() != 2)
      names.fail(fmt::format("expected two material names, got {}", pair.size()));
    MaterialPairOverride o;
    o.material_a = builder.material(pair[0]);
    o.material_b = builder.material(pair[1]);
    if (const auto v = m.optional("friction")) o.friction = v->as_double(Bounds::non_negative());
    if (const auto v = m.optional("restitution")) {
      o.restitution = v->as_double(Bounds::open_closed(0.0, 1.0));
    }
    if (const auto v = m.optional("rolling_friction")) {
      o.rolling_friction = v->as_double(Bounds::non_negative());
    }
    m.finish();
    if (!o.friction && !o.restitution && !o.rolling_friction) {
      item.fail(
          "a material pair must override at least one of friction, restitution, "
          "rolling_friction");
    }
    for (const MaterialPairOverride& earlier : builder.out.scene.pair_overrides) {
      const bool same =
          (earlier.material_a == o.material_a && earlier.material_b == o.material_b) ||
          (earlier.material_a == o.material_b && earlier.material_b == o.material_a);
      if (same) names.fail("this pair of materials is already overridden above");
    }
    builder.out.scene.pair_overrides.push_back(o);
  }
}

}  // namespace touchdown::io::detail

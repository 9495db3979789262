#include "touchdown/coupling/lander_structures.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "touchdown/errors.hpp"

namespace touchdown::coupling {
namespace {

void require_flexible(const lander::LanderModel& model) {
  if (model.description.fidelity != lander::LanderFidelity::flexible ||
      model.structure.model.shells.empty()) {
    throw InvalidSceneError(
        "lander.fidelity: the lander's structures need the flexible level (the FEM structure is "
        "empty)");
  }
}

/// The elements `shells` and `beams` of the lander's model as a model of their own (nodes
/// renumbered in order of first use, sections copied as used); `renumber` maps lander nodes to
/// the new ones.
FlexibleStructureDescription extract(const fem::FemModel& whole, const std::vector<fem::Index>& shells,
                                     const std::vector<fem::Index>& beams, std::string name, int body,
                                     std::map<fem::Index, fem::Index>& renumber) {
  FlexibleStructureDescription d;
  d.name = std::move(name);
  d.body = body;
  const auto node = [&](fem::Index n) {
    auto it = renumber.find(n);
    if (it == renumber.end()) {
      it = renumber.emplace(n, static_cast<fem::Index>(d.model.nodes.size())).first;
      d.model.nodes.push_back(whole.nodes[static_cast<std::size_t>(n)]);
    }
    return it->second;
  };
  std::map<fem::Index, fem::Index> shell_section, beam_section;
  for (const fem::Index i : shells) {
    const fem::ShellElement& e = whole.shells[static_cast<std::size_t>(i)];
    if (shell_section.count(e.section) == 0) {
      shell_section[e.section] = static_cast<fem::Index>(d.model.shell_sections.size());
      d.model.shell_sections.push_back(whole.shell_sections[static_cast<std::size_t>(e.section)]);
    }
    d.model.shells.push_back({{node(e.nodes[0]), node(e.nodes[1]), node(e.nodes[2])},
                              shell_section[e.section]});
  }
  for (const fem::Index i : beams) {
    const fem::BeamElement& e = whole.beams[static_cast<std::size_t>(i)];
    if (beam_section.count(e.section) == 0) {
      beam_section[e.section] = static_cast<fem::Index>(d.model.beam_sections.size());
      d.model.beam_sections.push_back(whole.beam_sections[static_cast<std::size_t>(e.section)]);
    }
    fem::BeamElement local = e;
    local.nodes = {node(e.nodes[0]), node(e.nodes[1])};
    local.section = beam_section[e.section];
    d.model.beams.push_back(local);
  }
  return d;
}

void attach(FlexibleStructureDescription& d, const std::map<fem::Index, fem::Index>& renumber,
            fem::Index lander_node) {
  const fem::Index n = renumber.at(lander_node);
  if (std::find(d.attached_nodes.begin(), d.attached_nodes.end(), n) == d.attached_nodes.end()) {
    d.attached_nodes.push_back(n);
  }
}

}  // namespace

const char* to_string(LanderPart part) {
  switch (part) {
    case LanderPart::footpad_dish: return "footpad_dish";
    case LanderPart::cabin_skin: return "cabin_skin";
    case LanderPart::upper_leg: return "upper_leg";
    case LanderPart::lower_cylinder: return "lower_cylinder";
  }
  return "?";
}

std::size_t LanderStructures::element_count() const {
  std::size_t n = 0;
  for (const FlexibleStructureDescription& d : structures) n += d.model.shells.size() + d.model.beams.size();
  return n;
}

LanderStructures lander_structures(const lander::LanderModel& model) {
  require_flexible(model);
  const lander::LanderStructure& st = model.structure;
  const fem::FemModel& whole = st.model;
  const mbd::MultibodyDescription& mb = model.multibody;
  LanderStructures out;
  const auto add = [&out](FlexibleStructureDescription d, LanderPart part, int leg) {
    out.structures.push_back(std::move(d));
    out.parts.push_back(part);
    out.legs.push_back(leg);
  };
  std::vector<FlexibleStructureDescription> dishes = footpad_structures(model);
  for (std::size_t k = 0; k < 4; ++k) add(std::move(dishes[k]), LanderPart::footpad_dish, static_cast<int>(k));

  // Cabin skin: shells 0 .. cabin_shells - 1 of the builder's model, held at the triangle whose
  // centroid is nearest to each hinge and each secondary strut's cabin end [choice].
  {
    std::vector<fem::Index> shells;
    for (std::size_t i = 0; i < st.cabin_shells; ++i) shells.push_back(static_cast<fem::Index>(i));
    std::map<fem::Index, fem::Index> renumber;
    FlexibleStructureDescription d = extract(whole, shells, {}, "cabin skin", 0, renumber);
    std::vector<Vec3> fittings;
    for (const lander::LegIndices& leg : model.legs) {
      fittings.push_back(mb.joints[static_cast<std::size_t>(leg.hinge_joint)].point);
    }
    for (const mbd::SpringDamper& strut : mb.springs) {
      if (strut.body_a == 0) fittings.push_back(strut.point_a);
    }
    for (const Vec3& p : fittings) {
      const Eigen::Vector3d x(p.x, p.y, p.z);
      std::size_t best = 0;
      double best_distance = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < shells.size(); ++i) {
        const fem::ShellElement& e = whole.shells[i];
        const Eigen::Vector3d c = (whole.nodes[static_cast<std::size_t>(e.nodes[0])] +
                                   whole.nodes[static_cast<std::size_t>(e.nodes[1])] +
                                   whole.nodes[static_cast<std::size_t>(e.nodes[2])]) /
                                  3.0;
        const double distance = (c - x).norm();
        if (distance < best_distance) {
          best_distance = distance;
          best = i;
        }
      }
      for (const fem::Index n : whole.shells[best].nodes) attach(d, renumber, n);
    }
    add(std::move(d), LanderPart::cabin_skin, -1);
  }

  for (std::size_t k = 0; k < 4; ++k) {
    const lander::LegIndices& leg = model.legs[k];
    const auto first_node = [&whole](const std::vector<fem::Index>& chain) {
      return whole.beams[static_cast<std::size_t>(chain.front())].nodes[0];
    };
    const auto last_node = [&whole](const std::vector<fem::Index>& chain) {
      return whole.beams[static_cast<std::size_t>(chain.back())].nodes[1];
    };
    // Upper leg: the upper cylinder and both secondary struts on the upper-cylinder body, held at
    // the hinge, the cylinder's lower end and the struts' cabin ends [choice].
    {
      std::vector<fem::Index> beams = st.upper_strut_beams[k];
      for (const auto& chain : st.secondary_strut_beams[k]) beams.insert(beams.end(), chain.begin(), chain.end());
      std::map<fem::Index, fem::Index> renumber;
      FlexibleStructureDescription d =
          extract(whole, {}, beams, fmt::format("leg {} upper cylinder and secondary struts", k),
                  leg.upper_body, renumber);
      attach(d, renumber, first_node(st.upper_strut_beams[k]));
      attach(d, renumber, last_node(st.upper_strut_beams[k]));
      for (const auto& chain : st.secondary_strut_beams[k]) attach(d, renumber, first_node(chain));
      add(std::move(d), LanderPart::upper_leg, static_cast<int>(k));
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    // Lower cylinder on its body, held at both ends [choice].
    const std::vector<fem::Index>& chain = st.lower_strut_beams[k];
    std::map<fem::Index, fem::Index> renumber;
    FlexibleStructureDescription d = extract(whole, {}, chain, fmt::format("leg {} lower cylinder", k),
                                             model.legs[k].lower_body, renumber);
    attach(d, renumber, whole.beams[static_cast<std::size_t>(chain.front())].nodes[0]);
    attach(d, renumber, whole.beams[static_cast<std::size_t>(chain.back())].nodes[1]);
    add(std::move(d), LanderPart::lower_cylinder, static_cast<int>(k));
  }
  for (FlexibleStructureDescription& d : out.structures) {
    d.mass_damping = model.description.structure_damping.mass_damping;
    d.stiffness_damping = model.description.structure_damping.stiffness_damping;
  }
  if (out.element_count() != st.element_count()) {
    throw InvalidSceneError(fmt::format("lander: the structures hold {} elements of the model's {}",
                                        out.element_count(), st.element_count()));
  }
  return out;
}

std::vector<FlexibleStructureDescription> footpad_structures(const lander::LanderModel& model) {
  require_flexible(model);
  const lander::LanderStructure& st = model.structure;
  std::vector<FlexibleStructureDescription> out;
  for (std::size_t k = 0; k < 4; ++k) {
    const lander::LegIndices& leg = model.legs[k];
    const BodyMesh& mesh = model.meshes[static_cast<std::size_t>(leg.footpad_mesh)];
    const std::vector<fem::Index>& elements = st.footpad_shell_elements[k];
    if (elements.size() != mesh.triangles.size()) {
      throw InvalidSceneError(fmt::format("lander: footpad {} has {} shells for {} mesh triangles", k,
                                          elements.size(), mesh.triangles.size()));
    }
    FlexibleStructureDescription d;
    d.name = fmt::format("leg {} footpad dish", k);
    d.body = leg.footpad_body;
    d.mesh = leg.footpad_mesh;
    d.vertex_nodes.assign(mesh.body_vertices.size(), -1);
    std::map<fem::Index, fem::Index> renumber;  // lander node -> dish node
    std::map<fem::Index, fem::Index> section;   // lander section -> dish section
    for (std::size_t t = 0; t < elements.size(); ++t) {
      const fem::ShellElement& e = st.model.shells[static_cast<std::size_t>(elements[t])];
      if (section.count(e.section) == 0) {
        section[e.section] = static_cast<fem::Index>(d.model.shell_sections.size());
        d.model.shell_sections.push_back(st.model.shell_sections[static_cast<std::size_t>(e.section)]);
      }
      fem::ShellElement local{{0, 0, 0}, section[e.section]};
      for (std::size_t j = 0; j < 3; ++j) {
        const fem::Index n = e.nodes[j];
        auto it = renumber.find(n);
        if (it == renumber.end()) {
          it = renumber.emplace(n, static_cast<fem::Index>(d.model.nodes.size())).first;
          d.model.nodes.push_back(st.model.nodes[static_cast<std::size_t>(n)]);
        }
        local.nodes[j] = it->second;
        // Triangle t of the mesh is element t of the dish, vertex by vertex.
        d.vertex_nodes[static_cast<std::size_t>(mesh.triangles[t][j])] = it->second;
      }
      d.model.shells.push_back(local);
    }
    // The rim: vertices of edges that belong to one triangle only.
    std::map<std::pair<std::int32_t, std::int32_t>, int> edges;
    for (const auto& t : mesh.triangles) {
      for (std::size_t j = 0; j < 3; ++j) {
        const std::int32_t a = t[j], b = t[(j + 1) % 3];
        ++edges[{std::min(a, b), std::max(a, b)}];
      }
    }
    std::vector<bool> rim(mesh.body_vertices.size(), false);
    for (const auto& [edge, count] : edges) {
      if (count == 1) rim[static_cast<std::size_t>(edge.first)] = rim[static_cast<std::size_t>(edge.second)] = true;
    }
    for (std::size_t v = 0; v < rim.size(); ++v) {
      if (rim[v]) d.attached_nodes.push_back(d.vertex_nodes[v]);
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<BodyCapsuleChain> lander_structure_capsules(const lander::LanderModel& model,
                                                        const LanderStructures& structures,
                                                        int material, std::vector<int>& legs) {
  std::vector<BodyCapsuleChain> out;
  for (std::size_t s = 0; s < structures.structures.size(); ++s) {
    const FlexibleStructureDescription& d = structures.structures[s];
    const fem::FemModel& m = d.model;
    if (m.beams.empty()) continue;
    const mbd::RigidBody& body = model.multibody.bodies[static_cast<std::size_t>(d.body)];
    const Eigen::Matrix3d rt =
        Eigen::Quaterniond(body.orientation.w, body.orientation.x, body.orientation.y,
                           body.orientation.z)
            .normalized()
            .toRotationMatrix()
            .transpose();
    const Eigen::Vector3d centre(body.position.x, body.position.y, body.position.z);
    const auto body_node = [&](fem::Index n) {
      const Eigen::Vector3d x = rt * (m.nodes[static_cast<std::size_t>(n)] - centre);
      return Vec3{x.x(), x.y(), x.z()};
    };
    BodyCapsuleChain chain;
    const auto finish = [&]() {
      if (chain.structure_beams.empty()) return;
      chain.name = fmt::format("{} strut {}", d.name, out.size());
      out.push_back(chain);
      legs.push_back(structures.legs[s]);
      chain = BodyCapsuleChain{};
    };
    for (std::size_t e = 0; e < m.beams.size(); ++e) {
      const fem::BeamElement& b = m.beams[e];
      if (chain.structure_beams.empty() || chain.structure_nodes.back() != b.nodes[0]) {
        finish();
        chain.body = d.body;
        chain.material = material;
        chain.structure = static_cast<int>(s);
        chain.structure_nodes.push_back(b.nodes[0]);
        chain.body_nodes.push_back(body_node(b.nodes[0]));
      }
      chain.structure_nodes.push_back(b.nodes[1]);
      chain.body_nodes.push_back(body_node(b.nodes[1]));
      chain.structure_beams.push_back(static_cast<fem::Index>(e));
      chain.radii.push_back(m.beam_sections[static_cast<std::size_t>(b.section)].section.outer_fibre_y);
    }
    finish();
  }
  return out;
}

}  // namespace touchdown::coupling

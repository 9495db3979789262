#include "touchdown/lander/lander_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "lander_geometry.hpp"
#include "touchdown/errors.hpp"
#include "touchdown/fem/beam_section.hpp"

namespace touchdown::lander {
namespace {

[[noreturn]] void reject(const std::string& key, double value, const std::string& why) {
  throw InvalidSceneError(fmt::format("lander.{} = {} {}", key, value, why));
}

void require_positive(const std::string& key, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) reject(key, value, "must be > 0 and finite");
}

void require_fraction(const std::string& key, double value) {
  if (!(value > 0.0 && value < 1.0)) reject(key, value, "must be in (0, 1)");
}

void validate(const LanderDescription& d) {
  require_positive("total_mass", d.total_mass);
  require_positive("material.youngs_modulus", d.material.youngs_modulus);
  require_positive("material.density", d.material.density);
  if (!(d.material.poisson_ratio > -1.0 && d.material.poisson_ratio < 0.5)) {
    reject("material.poisson_ratio", d.material.poisson_ratio, "must be in (-1, 0.5)");
  }
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"cabin_width", d.cabin_width},
        {"cabin_height", d.cabin_height},
        {"cabin_bottom_height", d.cabin_bottom_height},
        {"cabin_shell_thickness", d.cabin_shell_thickness},
        {"hinge_radius", d.hinge_radius},
        {"footpad_joint_radius", d.footpad_joint_radius},
        {"footpad_diameter", d.footpad_diameter},
        {"footpad_depth", d.footpad_depth},
        {"footpad_thickness", d.footpad_thickness},
        {"primary_outer.outer_diameter", d.primary_outer.outer_diameter},
        {"primary_outer.wall_thickness", d.primary_outer.wall_thickness},
        {"primary_inner.outer_diameter", d.primary_inner.outer_diameter},
        {"primary_inner.wall_thickness", d.primary_inner.wall_thickness},
        {"secondary.outer_diameter", d.secondary.outer_diameter},
        {"secondary.wall_thickness", d.secondary.wall_thickness}}) {
    require_positive(key, value);
  }
  for (const auto& [key, tube] : {std::pair<const char*, TubeSection>{"primary_outer", d.primary_outer},
                                  {"primary_inner", d.primary_inner},
                                  {"secondary", d.secondary}}) {
    if (!(2.0 * tube.wall_thickness < tube.outer_diameter)) {
      reject(std::string(key) + ".wall_thickness", tube.wall_thickness,
             "must be less than half the outer diameter");
    }
  }
  if (!(d.primary_inner.outer_diameter <= d.primary_outer.outer_diameter -
                                              2.0 * d.primary_outer.wall_thickness)) {
    reject("primary_inner.outer_diameter", d.primary_inner.outer_diameter,
           "must fit inside the outer cylinder's bore");
  }
  if (!(d.footpad_depth < 0.5 * d.footpad_diameter)) {
    reject("footpad_depth", d.footpad_depth, "must be less than the dish's rim radius (a cap)");
  }
  if (!(d.hinge_height > d.footpad_joint_height)) {
    reject("hinge_height", d.hinge_height, "must be above footpad_joint_height");
  }
  if (!(d.hinge_radius <= 0.5 * d.cabin_width + 1e-12)) {
    reject("hinge_radius", d.hinge_radius, "must not lie outside the cabin (half its width)");
  }
  if (!(d.cabin_bottom_height < d.hinge_height &&
        d.hinge_height <= d.cabin_bottom_height + d.cabin_height)) {
    reject("hinge_height", d.hinge_height, "must lie on the cabin's side (between its bottom and top)");
  }
  require_fraction("upper_fraction", d.upper_fraction);
  require_fraction("cylinder_overlap", d.cylinder_overlap);
  require_fraction("secondary_attachment", d.secondary_attachment);
  if (!(d.cylinder_overlap < d.upper_fraction)) {
    reject("cylinder_overlap", d.cylinder_overlap, "must be less than upper_fraction");
  }
  if (!(d.secondary_attachment <= d.upper_fraction)) {
    reject("secondary_attachment", d.secondary_attachment,
           "must lie on the upper cylinder (<= upper_fraction)");
  }
  if (!(std::fabs(d.corner_offset) <= 0.5 * d.cabin_width + 1e-12)) {
    reject("corner_offset", d.corner_offset, "must not lie outside the cabin (half its width)");
  }
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"structure_damping.mass_damping",
                                       d.structure_damping.mass_damping},
        {"structure_damping.stiffness_damping", d.structure_damping.stiffness_damping}}) {
    if (!(value >= 0.0) || !std::isfinite(value)) reject(key, value, "must be >= 0 and finite");
  }
  if (d.multi_rate_steps < 1) reject("multi_rate_steps", d.multi_rate_steps, "must be >= 1");
  const LanderResolution& r = d.resolution;
  if (r.footpad_rings < 1) reject("resolution.footpad_rings", r.footpad_rings, "must be >= 1");
  if (r.footpad_sectors < 3) reject("resolution.footpad_sectors", r.footpad_sectors, "must be >= 3");
  if (r.cabin_divisions < 1) reject("resolution.cabin_divisions", r.cabin_divisions, "must be >= 1");
  if (r.cabin_height_divisions < 1) {
    reject("resolution.cabin_height_divisions", r.cabin_height_divisions, "must be >= 1");
  }
  if (r.beam_elements_per_strut < 1) {
    reject("resolution.beam_elements_per_strut", r.beam_elements_per_strut, "must be >= 1");
  }
  const double qn = std::sqrt(d.attitude.w * d.attitude.w + d.attitude.x * d.attitude.x +
                              d.attitude.y * d.attitude.y + d.attitude.z * d.attitude.z);
  if (!(qn > 0.0) || !std::isfinite(qn)) reject("attitude (norm)", qn, "must be a nonzero quaternion");
}

Eigen::Matrix3d rotation_matrix(const mbd::Quaternion& q) {
  Eigen::Quaterniond e(q.w, q.x, q.y, q.z);
  e.normalize();
  return e.toRotationMatrix();
}

mbd::InertiaTensor to_tensor(const Eigen::Matrix3d& j) {
  return {j(0, 0), j(1, 1), j(2, 2), j(0, 1), j(0, 2), j(1, 2)};
}

/// The geometry of one leg in the design frame.
struct LegGeometry {
  Vec3 radial, tangential;
  Vec3 hinge, ankle, axis;  // axis: unit, hinge -> ankle
  double length = 0.0;
  Vec3 upper_end, lower_start, attachment;
  Vec3 corners[2];
};

LegGeometry leg_geometry(const LanderDescription& d, int k) {
  LegGeometry g;
  const double azimuth = 0.5 * M_PI * k;
  g.radial = {std::cos(azimuth), std::sin(azimuth), 0.0};
  g.tangential = {-std::sin(azimuth), std::cos(azimuth), 0.0};
  const Vec3 up{0.0, 0.0, 1.0};
  g.hinge = d.hinge_radius * g.radial + d.hinge_height * up;
  g.ankle = d.footpad_joint_radius * g.radial + d.footpad_joint_height * up;
  g.length = norm(g.ankle - g.hinge);
  g.axis = (g.ankle - g.hinge) / g.length;
  g.upper_end = g.hinge + (d.upper_fraction * g.length) * g.axis;
  g.lower_start = g.hinge + ((d.upper_fraction - d.cylinder_overlap) * g.length) * g.axis;
  g.attachment = g.hinge + (d.secondary_attachment * g.length) * g.axis;
  for (int s = 0; s < 2; ++s) {
    const double side = s == 0 ? -1.0 : 1.0;
    g.corners[s] = d.hinge_radius * g.radial + (side * d.corner_offset) * g.tangential +
                   d.cabin_bottom_height * up;
  }
  return g;
}

/// Adds a chain of `elements` beams from a to b (with extra nodes at the given points on it) and
/// returns the node numbers along it.
std::vector<fem::Index> add_beam_chain(fem::FemModel& m, Vec3 a, Vec3 b, int elements,
                                       fem::Index section, std::vector<double> extra_fractions = {}) {
  std::vector<double> fractions;
  for (int i = 0; i <= elements; ++i) fractions.push_back(static_cast<double>(i) / elements);
  for (double f : extra_fractions) fractions.push_back(f);
  std::sort(fractions.begin(), fractions.end());
  fractions.erase(std::unique(fractions.begin(), fractions.end(),
                              [](double x, double y) { return std::fabs(x - y) < 1e-9; }),
                  fractions.end());
  std::vector<fem::Index> nodes;
  for (double f : fractions) {
    const Vec3 p = a + f * (b - a);
    nodes.push_back(m.node_count());
    m.nodes.emplace_back(p.x, p.y, p.z);
  }
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    fem::BeamElement e;
    e.nodes = {nodes[i], nodes[i + 1]};
    e.section = section;
    m.beams.push_back(e);
  }
  return nodes;
}

}  // namespace

const char* to_string(LanderFidelity fidelity) {
  switch (fidelity) {
    case LanderFidelity::rigid: return "rigid";
    case LanderFidelity::rigid_with_buffers: return "rigid_with_buffers";
    case LanderFidelity::flexible: return "flexible";
  }
  return "?";
}

double TubeSection::area() const {
  const double ro = 0.5 * outer_diameter, ri = ro - wall_thickness;
  return M_PI * (ro * ro - ri * ri);
}

LanderModel build_lander_model(const LanderDescription& d) {
  validate(d);
  LanderModel model;
  model.description = d;
  const double rho = d.material.density;
  const LanderResolution& res = d.resolution;

  // --- Parts in the design frame ----------------------------------------------------------
  std::array<LegGeometry, 4> legs;
  for (int k = 0; k < 4; ++k) legs[static_cast<std::size_t>(k)] = leg_geometry(d, k);
  const TriangleSurface dish =
      footpad_dish(d.footpad_diameter, d.footpad_depth, res.footpad_rings, res.footpad_sectors);

  struct LegParts {
    MassElement upper, lower, footpad, secondary[2];
  };
  std::array<LegParts, 4> parts;
  double leg_mass = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const LegGeometry& g = legs[k];
    LegParts& p = parts[k];
    p.upper = tube_element(rho, d.primary_outer.area(), d.primary_outer.outer_diameter,
                           d.primary_outer.wall_thickness, g.hinge, g.upper_end);
    p.lower = tube_element(rho, d.primary_inner.area(), d.primary_inner.outer_diameter,
                           d.primary_inner.wall_thickness, g.lower_start, g.ankle);
    p.footpad = shell_element(rho, d.footpad_thickness, dish, g.ankle);
    for (int s = 0; s < 2; ++s) {
      p.secondary[s] = tube_element(rho, d.secondary.area(), d.secondary.outer_diameter,
                                    d.secondary.wall_thickness, g.corners[s], g.attachment);
    }
    leg_mass += p.upper.mass + p.lower.mass + p.footpad.mass + p.secondary[0].mass +
                p.secondary[1].mass;
  }
  const double cabin_mass = d.total_mass - leg_mass;
  if (!(cabin_mass > 0.0)) {
    reject("total_mass", d.total_mass,
           fmt::format("is not more than the legs' {:.3f} kg (tubes and dishes of steel)", leg_mass));
  }
  const MassElement cabin = solid_box_element(
      cabin_mass, d.cabin_width, d.cabin_height,
      {0.0, 0.0, d.cabin_bottom_height + 0.5 * d.cabin_height});

  model.mass.upper_cylinder = parts[0].upper.mass;
  model.mass.lower_cylinder = parts[0].lower.mass;
  model.mass.footpad = parts[0].footpad.mass;
  model.mass.secondary_struts = parts[0].secondary[0].mass + parts[0].secondary[1].mass;
  model.mass.legs = leg_mass;
  model.mass.cabin = cabin_mass;
  model.primary_strut_length = legs[0].length;
  model.primary_strut_angle = std::acos(std::fabs(legs[0].axis.z));
  model.secondary_strut_length = norm(legs[0].attachment - legs[0].corners[0]);

  // --- Bodies (design frame), as mass elements -------------------------------------------
  // Rigid: everything in one body. Multibody: each secondary strut's mass is split between its
  // ends, half to the cabin and half to the upper cylinder (the strut itself is a spring).
  std::vector<MassElement> bodies;
  std::vector<std::string> names;
  if (d.fidelity == LanderFidelity::rigid) {
    std::vector<MassElement> all{cabin};
    for (const LegParts& p : parts) {
      all.insert(all.end(), {p.upper, p.lower, p.footpad, p.secondary[0], p.secondary[1]});
    }
    bodies.push_back(combine(all));
    names.push_back(d.name);
  } else {
    std::vector<MassElement> cabin_parts{cabin};
    for (std::size_t k = 0; k < 4; ++k) {
      for (int s = 0; s < 2; ++s) {
        cabin_parts.push_back(point_mass_element(0.5 * parts[k].secondary[s].mass, legs[k].corners[s]));
      }
    }
    bodies.push_back(combine(cabin_parts));
    names.push_back("cabin");
    for (std::size_t k = 0; k < 4; ++k) {
      const std::string leg = fmt::format("leg {} ", k);
      bodies.push_back(combine({parts[k].upper,
                                point_mass_element(0.5 * parts[k].secondary[0].mass, legs[k].attachment),
                                point_mass_element(0.5 * parts[k].secondary[1].mass, legs[k].attachment)}));
      names.push_back(leg + "upper cylinder");
      bodies.push_back(parts[k].lower);
      names.push_back(leg + "lower cylinder");
      bodies.push_back(parts[k].footpad);
      names.push_back(leg + "footpad");
    }
  }
  const MassElement whole = combine(bodies);

  // --- Placement: rotate about the centre of mass, then lift and move -------------------
  const Eigen::Matrix3d rotation = rotation_matrix(d.attitude);
  const Eigen::Vector3d design_com = whole.centre;
  double lowest = 1e300;
  for (const LegGeometry& g : legs) {
    for (const Vec3& v : dish.vertices) {
      const Eigen::Vector3d p = rotation * (to_eigen(v + g.ankle) - design_com);
      lowest = std::min(lowest, p.z());
    }
  }
  const Eigen::Vector3d world_com(d.horizontal_position.x, d.horizontal_position.y,
                                  d.clearance - lowest);
  const auto place = [&](Vec3 p) { return from_eigen(rotation * (to_eigen(p) - design_com) + world_com); };
  const auto turn = [&](Vec3 v) { return from_eigen(rotation * to_eigen(v)); };
  Eigen::Quaterniond q(d.attitude.w, d.attitude.x, d.attitude.y, d.attitude.z);
  q.normalize();
  const mbd::Quaternion orientation{q.w(), q.x(), q.y(), q.z()};

  model.centre_of_mass = from_eigen(world_com);
  model.inertia = to_tensor(rotation * whole.inertia * rotation.transpose());

  mbd::MultibodyDescription& mb = model.multibody;
  double total = 0.0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    mbd::RigidBody body;
    body.name = names[b];
    body.mass = bodies[b].mass;
    body.inertia = to_tensor(bodies[b].inertia);  // body frame = design axes
    const Vec3 x = place(from_eigen(bodies[b].centre));
    body.position = x;
    body.orientation = orientation;
    body.velocity = d.velocity + cross(d.angular_velocity, x - model.centre_of_mass);
    body.angular_velocity = d.angular_velocity;
    mb.bodies.push_back(body);
    total += body.mass;
  }
  model.mass.total = total;

  // --- Joints, buffers and secondary struts (multibody levels) -----------------------------
  for (int k = 0; k < 4; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    const LegGeometry& g = legs[kk];
    LegIndices& ids = model.legs[kk];
    if (d.fidelity == LanderFidelity::rigid) {
      ids.footpad_body = 0;
    } else {
      ids.upper_body = 1 + 3 * k;
      ids.lower_body = 2 + 3 * k;
      ids.footpad_body = 3 + 3 * k;
      const std::string leg = fmt::format("leg {} ", k);
      mbd::Joint hinge;
      hinge.name = leg + "hinge";
      hinge.type = mbd::JointType::revolute;
      hinge.body_a = 0;
      hinge.body_b = ids.upper_body;
      hinge.point = place(g.hinge);
      hinge.axis = turn(g.tangential);
      ids.hinge_joint = static_cast<int>(mb.joints.size());
      mb.joints.push_back(hinge);
      mbd::Joint slider;
      slider.name = leg + "buffer slider";
      slider.type = mbd::JointType::prismatic;
      slider.body_a = ids.upper_body;
      slider.body_b = ids.lower_body;
      slider.point = place(g.lower_start);
      slider.axis = turn(g.axis);  // the slide decreases as the lower cylinder moves up
      ids.slider_joint = static_cast<int>(mb.joints.size());
      mb.joints.push_back(slider);
      mbd::Joint ankle;
      ankle.name = leg + "footpad ankle";
      ankle.type = mbd::JointType::spherical;
      ankle.body_a = ids.lower_body;
      ankle.body_b = ids.footpad_body;
      ankle.point = place(g.ankle);
      ids.ankle_joint = static_cast<int>(mb.joints.size());
      mb.joints.push_back(ankle);
      mbd::HoneycombBuffer buffer = d.buffer;
      buffer.name = leg + "buffer";
      buffer.joint = ids.slider_joint;
      buffer.compresses_when_slide_decreases = true;
      ids.buffer = static_cast<int>(mb.buffers.size());
      mb.buffers.push_back(buffer);
      for (int s = 0; s < 2; ++s) {
        mbd::SpringDamper strut;
        strut.name = leg + (s == 0 ? "secondary strut -" : "secondary strut +");
        strut.body_a = 0;
        strut.body_b = ids.upper_body;
        strut.point_a = place(g.corners[s]);
        strut.point_b = place(g.attachment);
        // An axial tube: E A / L (its bending is not carried by a spring).
        strut.stiffness = d.material.youngs_modulus * d.secondary.area() /
                          norm(g.attachment - g.corners[s]);
        ids.secondary_springs[static_cast<std::size_t>(s)] = static_cast<int>(mb.springs.size());
        mb.springs.push_back(strut);
      }
    }
    BodyMesh mesh;
    mesh.name = fmt::format("leg {} footpad", k);
    mesh.body = ids.footpad_body;
    const Eigen::Vector3d body_centre = bodies[static_cast<std::size_t>(ids.footpad_body)].centre;
    for (const Vec3& v : dish.vertices) mesh.body_vertices.push_back(v + g.ankle - from_eigen(body_centre));
    mesh.triangles = dish.triangles;
    ids.footpad_mesh = static_cast<int>(model.meshes.size());
    model.meshes.push_back(mesh);
    if (d.strut_contacts) {
      // The struts as capsules of their tubes' outer radii, in their bodies' frames.
      const auto chain = [&](const std::string& part, int body, Vec3 a, Vec3 b, const TubeSection& t) {
        coupling::BodyCapsuleChain c;
        c.name = fmt::format("leg {} {}", k, part);
        c.body = body;
        const Vec3 centre = from_eigen(bodies[static_cast<std::size_t>(body)].centre);
        c.body_nodes = {a - centre, b - centre};
        c.radii = {0.5 * t.outer_diameter};
        model.capsules.push_back(c);
        model.capsule_legs.push_back(k);
      };
      const bool one_body = d.fidelity == LanderFidelity::rigid;
      const int upper = one_body ? 0 : ids.upper_body, lower = one_body ? 0 : ids.lower_body;
      chain("upper cylinder", upper, g.hinge, g.upper_end, d.primary_outer);
      chain("lower cylinder", lower, g.lower_start, g.ankle, d.primary_inner);
      chain("secondary strut -", upper, g.corners[0], g.attachment, d.secondary);
      chain("secondary strut +", upper, g.corners[1], g.attachment, d.secondary);
    }
  }

  // --- Finite-element structure (flexible level) ------------------------------------------
  if (d.fidelity == LanderFidelity::flexible) {
    LanderStructure& st = model.structure;
    fem::FemModel& m = st.model;
    const fem::IsotropicMaterial steel{d.material.youngs_modulus, d.material.poisson_ratio, rho};
    fem::ShellSection pad_section;
    pad_section.thickness = d.footpad_thickness;
    pad_section.material = steel;
    pad_section.formulation = fem::ShellFormulation::gt9_tmt;  // the paper's pair
    fem::ShellSection cabin_section = pad_section;
    cabin_section.thickness = d.cabin_shell_thickness;
    m.shell_sections = {pad_section, cabin_section};
    const auto tube = [&](const TubeSection& t) {
      return fem::BeamProperties{
          fem::circular_tube_section(0.5 * t.outer_diameter, t.wall_thickness, d.material.poisson_ratio),
          steel, fem::BeamTheory::timoshenko};
    };
    m.beam_sections = {tube(d.primary_outer), tube(d.primary_inner), tube(d.secondary)};
    const auto add_surface = [&](const TriangleSurface& s, Vec3 offset, fem::Index section) {
      const fem::Index base = m.node_count();
      for (const Vec3& v : s.vertices) {
        const Vec3 p = place(v + offset);
        m.nodes.emplace_back(p.x, p.y, p.z);
      }
      std::vector<fem::Index> elements;
      for (const auto& t : s.triangles) {
        elements.push_back(static_cast<fem::Index>(m.shells.size()));
        m.shells.push_back({{base + t[0], base + t[1], base + t[2]}, section});
      }
      return elements;
    };
    const TriangleSurface box = box_surface(d.cabin_width, d.cabin_height, d.cabin_bottom_height,
                                            res.cabin_divisions, res.cabin_height_divisions);
    st.cabin_shells = add_surface(box, {}, 1).size();
    for (std::size_t k = 0; k < 4; ++k) {
      st.footpad_shell_elements[k] = add_surface(dish, legs[k].ankle, 0);
      st.footpad_shells += st.footpad_shell_elements[k].size();
    }
    for (std::size_t k = 0; k < 4; ++k) {
      const LegGeometry& g = legs[k];
      const std::size_t before_primary = m.beams.size();
      const auto chain_beams = [&m](std::size_t first) {
        std::vector<fem::Index> out;
        for (std::size_t b = first; b < m.beams.size(); ++b) out.push_back(static_cast<fem::Index>(b));
        return out;
      };
      const auto upper = add_beam_chain(m, place(g.hinge), place(g.upper_end),
                                        res.beam_elements_per_strut, 0,
                                        {d.secondary_attachment / d.upper_fraction});
      st.upper_strut_beams[k] = chain_beams(before_primary);
      const std::size_t before_lower = m.beams.size();
      add_beam_chain(m, place(g.lower_start), place(g.ankle), res.beam_elements_per_strut, 1);
      st.lower_strut_beams[k] = chain_beams(before_lower);
      st.primary_beams += m.beams.size() - before_primary;
      // The secondary struts end at the upper cylinder's attachment node.
      const Vec3 attachment = place(g.attachment);
      fem::Index attach_node = -1;
      for (fem::Index n : upper) {
        const Eigen::Vector3d& x = m.nodes[static_cast<std::size_t>(n)];
        if ((x - to_eigen(attachment)).norm() < 1e-9) attach_node = n;
      }
      const std::size_t before_secondary = m.beams.size();
      for (int s = 0; s < 2; ++s) {
        const std::size_t before_chain = m.beams.size();
        const auto chain = add_beam_chain(m, place(g.corners[s]), attachment, 8, 2);
        st.secondary_strut_beams[k][static_cast<std::size_t>(s)] = chain_beams(before_chain);
        // The chain's last node duplicates the attachment node (it is the newest node: removing
        // it renumbers nothing else).
        m.beams.back().nodes[1] = attach_node;
        m.nodes.erase(m.nodes.begin() + chain.back());
      }
      st.secondary_beams += m.beams.size() - before_secondary;
    }
    st.beam_elements = m.beams.size();
    st.shell_elements = m.shells.size();
    m.validate();
  }
  return model;
}

std::vector<TriangleMesh> footpad_scene_meshes(const LanderModel& model, int material) {
  std::vector<TriangleMesh> out;
  for (const BodyMesh& mesh : model.meshes) {
    const mbd::RigidBody& body = model.multibody.bodies[static_cast<std::size_t>(mesh.body)];
    const Eigen::Matrix3d r = rotation_matrix(body.orientation);
    TriangleMesh t;
    t.name = mesh.name;
    t.material = material;
    t.triangles = mesh.triangles;
    for (const Vec3& v : mesh.body_vertices) {
      t.vertices.push_back(from_eigen(r * to_eigen(v)) + body.position);
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace touchdown::lander

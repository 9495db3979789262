// The capsule (strut) parts of the coupled loop (coupled_simulation.hpp, CouplingOptions::capsules;
// docs/theory/coupling.md section 2, "Struts"): where the chains are, the soil's loads on the
// bodies and the beam nodes, and the capsules' power on the particles for the energy balance.
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "touchdown/coupling/capsule_loads.hpp"
#include "touchdown/coupling/coupled_simulation.hpp"
#include "touchdown/errors.hpp"
#include "hermite_path.hpp"

namespace touchdown::coupling {
namespace {

Vec3 rotate(const mbd::Quaternion& q, Vec3 v) {
  const Eigen::Quaterniond e = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
  const Eigen::Vector3d r = e * Eigen::Vector3d(v.x, v.y, v.z);
  return {r.x(), r.y(), r.z()};
}

CapsuleNodeStates rigid_states(const BodyCapsuleChain& chain, const mbd::BodyState& s) {
  CapsuleNodeStates out;
  for (const Vec3& x : chain.body_nodes) {
    const Vec3 arm = rotate(s.orientation, x);
    out.positions.push_back(s.position + arm);
    out.velocities.push_back(s.velocity + cross(s.angular_velocity, arm));
    out.angular_velocities.push_back(s.angular_velocity);
  }
  return out;
}

}  // namespace

void CoupledSimulation::validate_capsules(const Scene& soil_scene) const {
  for (std::size_t k = 0; k < capsules_.size(); ++k) {
    const BodyCapsuleChain& c = capsules_[k];
    const std::string key = fmt::format("coupling.capsules[{}] (\"{}\")", k, c.name);
    if (c.body < 0 || static_cast<std::size_t>(c.body) >= bodies_.body_count()) {
      throw InvalidSceneError(fmt::format("{}.body = {} names no body (there are {})", key, c.body,
                                          bodies_.body_count()));
    }
    if (c.material < 0 || static_cast<std::size_t>(c.material) >= soil_scene.materials.size()) {
      throw InvalidSceneError(fmt::format("{}.material = {} names no material of the soil scene",
                                          key, c.material));
    }
    if (c.body_nodes.size() < 2 || c.radii.size() + 1 != c.body_nodes.size()) {
      throw InvalidSceneError(fmt::format("{}: {} nodes and {} radii (need at least 2 nodes and one "
                                          "radius per segment)",
                                          key, c.body_nodes.size(), c.radii.size()));
    }
    for (std::size_t i = 0; i < c.radii.size(); ++i) {
      if (!(c.radii[i] > 0.0) || !std::isfinite(c.radii[i])) {
        throw InvalidSceneError(fmt::format("{}.radii[{}] = {} must be > 0 and finite", key, i,
                                            c.radii[i]));
      }
      if (!(norm(c.body_nodes[i + 1] - c.body_nodes[i]) > 0.0)) {
        throw InvalidSceneError(fmt::format("{}: segment {} has zero length", key, i));
      }
    }
    if (c.structure < 0) continue;
    if (static_cast<std::size_t>(c.structure) >= structures_.size()) {
      throw InvalidSceneError(fmt::format("{}.structure = {} names no structure (there are {})",
                                          key, c.structure, structures_.size()));
    }
    const FlexibleStructure& st = structures_[static_cast<std::size_t>(c.structure)];
    if (st.description().body != c.body) {
      throw InvalidSceneError(fmt::format("{}.structure = {} is on body {}, the chain on body {}",
                                          key, c.structure, st.description().body, c.body));
    }
    if (c.structure_nodes.size() != c.body_nodes.size() ||
        c.structure_beams.size() != c.radii.size()) {
      throw InvalidSceneError(fmt::format("{}: {} structure nodes and {} beams for {} nodes", key,
                                          c.structure_nodes.size(), c.structure_beams.size(),
                                          c.body_nodes.size()));
    }
    const fem::FemModel& m = st.body_frame_model();
    for (std::size_t i = 0; i < c.structure_nodes.size(); ++i) {
      const fem::Index n = c.structure_nodes[i];
      if (n < 0 || n >= m.node_count()) {
        throw InvalidSceneError(fmt::format("{}.structure_nodes[{}] = {} names no node", key, i, n));
      }
      const Eigen::Vector3d& x = m.nodes[static_cast<std::size_t>(n)];
      const Vec3& y = c.body_nodes[i];
      const double gap = std::sqrt((x.x() - y.x) * (x.x() - y.x) + (x.y() - y.y) * (x.y() - y.y) +
                                   (x.z() - y.z) * (x.z() - y.z));
      if (!(gap <= 1e-9 * (1.0 + norm(y)))) {
        throw InvalidSceneError(fmt::format("{}.structure_nodes[{}]: node {} lies {:.3g} m from the "
                                            "chain's node",
                                            key, i, n, gap));
      }
    }
    for (std::size_t i = 0; i < c.structure_beams.size(); ++i) {
      const fem::Index e = c.structure_beams[i];
      if (e < 0 || e >= static_cast<fem::Index>(m.beams.size())) {
        throw InvalidSceneError(fmt::format("{}.structure_beams[{}] = {} names no beam", key, i, e));
      }
      const auto& ends = m.beams[static_cast<std::size_t>(e)].nodes;
      const fem::Index a = c.structure_nodes[i], b = c.structure_nodes[i + 1];
      if (!((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a))) {
        throw InvalidSceneError(fmt::format("{}.structure_beams[{}] = {} does not join nodes {} "
                                            "and {}",
                                            key, i, e, a, b));
      }
    }
  }
}

CapsuleNodeStates CoupledSimulation::capsule_states_now(std::size_t k) const {
  const BodyCapsuleChain& c = capsules_[k];
  if (c.structure < 0) return rigid_states(c, bodies_.body_state(c.body));
  const FlexibleStructure& st = structures_[static_cast<std::size_t>(c.structure)];
  CapsuleNodeStates out;
  for (const fem::Index n : c.structure_nodes) {
    const auto i = static_cast<std::size_t>(n);
    out.positions.push_back(st.node_positions()[i]);
    out.velocities.push_back(st.node_velocities()[i]);
    out.angular_velocities.push_back(st.node_angular_velocities()[i]);
  }
  return out;
}

CapsuleNodeStates CoupledSimulation::capsule_states_end(std::size_t k) const {
  // As end_vertex_states(): the body's pose at t_{N+1} (after begin_step) with its predicted rigid
  // field, or the structure's trial step. The structure's node angular velocities are those of
  // the step's start (the trial step gives translations only; the rotation rates enter the
  // contact point's velocity through w x (p - q), |p - q| <= the tube radius).
  const BodyCapsuleChain& c = capsules_[k];
  if (c.structure < 0) return rigid_states(c, bodies_.body_state(c.body));
  const auto s = static_cast<std::size_t>(c.structure);
  const FlexibleStructure& st = structures_[s];
  CapsuleNodeStates out;
  for (const fem::Index n : c.structure_nodes) {
    const auto i = static_cast<std::size_t>(n);
    out.positions.push_back(predicted_nodes_[s][i]);
    out.velocities.push_back(predicted_node_velocities_[s][i]);
    out.angular_velocities.push_back(st.node_angular_velocities()[i]);
  }
  return out;
}

CapsuleNodeStates CoupledSimulation::capsule_rigid_states(std::size_t k) const {
  // The rigid points of a structure's chain nodes (the body's pose now, no elastic displacement)
  // and their rigid-field velocities, as the meshes' (end_vertex_states()).
  const BodyCapsuleChain& c = capsules_[k];
  const FlexibleStructure& st = structures_[static_cast<std::size_t>(c.structure)];
  const BodyPose p = pose(st.description().body);
  CapsuleNodeStates out;
  for (const fem::Index n : c.structure_nodes) {
    const Vec3 r = st.rigid_position(p, static_cast<std::size_t>(n));
    out.positions.push_back(r);
    out.velocities.push_back(p.velocity + cross(p.angular_velocity, r - p.position));
  }
  return out;
}

void CoupledSimulation::start_capsule_states() {
  capsule_start_.resize(capsules_.size());
  capsule_start_rigid_.resize(capsules_.size());
  for (std::size_t k = 0; k < capsules_.size(); ++k) {
    capsule_start_[k] = capsule_states_now(k);
    if (capsules_[k].structure >= 0) capsule_start_rigid_[k] = capsule_rigid_states(k);
  }
}

void CoupledSimulation::place_capsules_at(int substep) {
  if (capsules_.empty()) return;
  if (substep == 1) {  // the end states, once per long step (end_vertex_states() is done)
    capsule_end_.resize(capsules_.size());
    capsule_end_rigid_.resize(capsules_.size());
    for (std::size_t k = 0; k < capsules_.size(); ++k) {
      capsule_end_[k] = capsule_states_end(k);
      if (multi_rate_ > 1 && capsules_[k].structure >= 0) {
        capsule_end_rigid_[k] = capsule_rigid_states(k);
      }
    }
  }
  for (std::size_t k = 0; k < capsules_.size(); ++k) {
    if (substep == multi_rate_) {
      capsule_given_[k] = capsule_end_[k];
    } else if (capsules_[k].structure >= 0) {
      // A chain on a structure's beam nodes: the meshes' path (place_meshes_at, section 7), the
      // rigid part on the Hermite path of the nodes' rigid points and the elastic part linear;
      // a Hermite path of the node states swings the tube through the soil with the unresolved
      // modes' alternating velocities. Angular velocities linear (the trial gives the start's).
      const double s = static_cast<double>(substep) / multi_rate_;
      const CapsuleNodeStates& a = capsule_start_[k];
      const CapsuleNodeStates& b = capsule_end_[k];
      CapsuleNodeStates& g = capsule_given_[k];
      rigid_elastic_path(substep, capsule_start_rigid_[k].positions,
                         capsule_start_rigid_[k].velocities, capsule_end_rigid_[k].positions,
                         capsule_end_rigid_[k].velocities, a.positions, b.positions, g.positions,
                         g.velocities);
      g.angular_velocities.resize(a.angular_velocities.size());
      for (std::size_t i = 0; i < a.angular_velocities.size(); ++i) {
        g.angular_velocities[i] = (1.0 - s) * a.angular_velocities[i] + s * b.angular_velocities[i];
      }
    } else {
      // A rigid chain: the rigid meshes' cubic Hermite path (place_meshes_at) for the nodes;
      // angular velocities linear.
      const double s = static_cast<double>(substep) / multi_rate_;
      const double h = dt_ * multi_rate_;
      const HermiteWeights hw = hermite_weights(s);
      const CapsuleNodeStates& a = capsule_start_[k];
      const CapsuleNodeStates& b = capsule_end_[k];
      CapsuleNodeStates& g = capsule_given_[k];
      const std::size_t n = a.positions.size();
      g.positions.resize(n);
      g.velocities.resize(n);
      g.angular_velocities.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        g.positions[i] = hermite_position(hw, h, a.positions[i], a.velocities[i], b.positions[i],
                                          b.velocities[i]);
        g.velocities[i] = hermite_velocity(hw, h, a.positions[i], a.velocities[i], b.positions[i],
                                           b.velocities[i]);
        g.angular_velocities[i] = (1.0 - s) * a.angular_velocities[i] + s * b.angular_velocities[i];
      }
    }
    const CapsuleNodeStates& g = capsule_given_[k];
    soil_->set_capsule_motion(first_capsule_ + k, g.positions, g.velocities, g.angular_velocities);
  }
}

void CoupledSimulation::read_capsule_contacts() {
  if (capsules_.empty()) return;
  capsule_contacts_ = soil_->capsule_contacts();
}

void CoupledSimulation::add_capsule_body_loads(std::vector<BodyLoad>& loads,
                                               std::vector<BodyLoad>* per_chain) const {
  for (std::size_t k = 0; k < capsules_.size(); ++k) {
    const int body = capsules_[k].body;
    const Vec3 centre = bodies_.body_state(body).position;
    const BodyLoad l =
        capsule_resultant(capsule_contacts_, static_cast<std::int32_t>(first_capsule_ + k), centre);
    loads[static_cast<std::size_t>(body)].force += l.force;
    loads[static_cast<std::size_t>(body)].torque += l.torque;
    if (per_chain != nullptr) (*per_chain)[k] = l;
  }
}

void CoupledSimulation::add_capsule_node_loads(std::size_t s, std::vector<Vec3>& loads) const {
  const FlexibleStructure& st = structures_[s];
  for (std::size_t k = 0; k < capsules_.size(); ++k) {
    if (capsules_[k].structure != static_cast<int>(s)) continue;
    if (loads.size() != 2 * st.node_count()) loads.resize(2 * st.node_count(), Vec3{});
    add_capsule_beam_loads(capsule_contacts_, static_cast<std::int32_t>(first_capsule_ + k),
                           capsules_[k], st.body_frame_model(), pose(st.description().body).rotation,
                           loads);
  }
}

double CoupledSimulation::given_capsule_power() const {
  double power = 0.0;
  for (std::size_t k = 0; k < capsules_.size(); ++k) {
    power += capsule_power(capsule_contacts_, static_cast<std::int32_t>(first_capsule_ + k),
                           capsule_given_[k]);
  }
  return power;
}

std::size_t CoupledSimulation::capsule_contact_count(std::size_t k) const {
  return coupling::capsule_contact_count(capsule_contacts_,
                                         static_cast<std::int32_t>(first_capsule_ + k));
}

}  // namespace touchdown::coupling

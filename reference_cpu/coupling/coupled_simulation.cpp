#include "touchdown/coupling/coupled_simulation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <future>
#include <set>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <omp.h>
#include <fmt/format.h>

#include "touchdown/contact/hertz_mindlin.hpp"
#include "touchdown/errors.hpp"
#include "hermite_path.hpp"

namespace touchdown::coupling {
namespace {

Vec3 rotate(const mbd::Quaternion& q, Vec3 v) {
  const Eigen::Quaterniond e = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
  const Eigen::Vector3d r = e * Eigen::Vector3d(v.x, v.y, v.z);
  return {r.x(), r.y(), r.z()};
}

mbd::MultibodyDescription with_gravity(mbd::MultibodyDescription d, Vec3 gravity) {
  d.gravity = gravity;
  return d;
}

mbd::MultibodySettings with_step(mbd::MultibodySettings s, double dt) {
  if (s.time_step != 0.0 && s.time_step != dt) {
    throw InvalidSceneError(fmt::format(
        "coupling: the multibody time step {} differs from the soil's time.step {}; the coupled "
        "loop advances both at the DEM step",
        s.time_step, dt));
  }
  s.time_step = dt;
  return s;
}

}  // namespace

double CoupledEnergy::closure_error() const {
  const double planes_work = soil.work_by_moving_walls - mesh_work_on_soil;
  const double scale = std::fabs(initial_total) > 0.0 ? std::fabs(initial_total) : 1.0;
  return (total() - initial_total - planes_work - structure_frame_work) / scale;
}

Vec3 CoupledSimulation::structure_relative_momentum() const {
  Vec3 p;
  for (const FlexibleStructure& s : structures_) p += s.relative_momentum(pose(s.description().body));
  return p;
}

CoupledSimulation::CoupledSimulation(Scene soil_scene, const mbd::MultibodyDescription& bodies,
                                     std::vector<BodyMesh> meshes, BackendKind kind,
                                     const BackendOptions& options,
                                     mbd::MultibodySettings settings)
    : bodies_(with_gravity(bodies, soil_scene.gravity), with_step(settings, soil_scene.time.step)),
      meshes_(std::move(meshes)) {
  structure_of_mesh_.assign(meshes_.size(), -1);
  initialise(std::move(soil_scene), bodies, kind, options);
}

CoupledSimulation::CoupledSimulation(Scene soil_scene, const mbd::MultibodyDescription& bodies,
                                     std::vector<BodyMesh> meshes,
                                     std::vector<FlexibleStructureDescription> structures,
                                     CouplingOptions coupling, BackendKind kind,
                                     const BackendOptions& options,
                                     mbd::MultibodySettings settings)
    : bodies_(with_gravity(bodies, soil_scene.gravity),
              with_step(settings, soil_scene.time.step * std::max(coupling.multi_rate_steps, 1))),
      meshes_(std::move(meshes)) {
  if (coupling.multi_rate_steps < 1) {
    throw InvalidSceneError(fmt::format("coupling.multi_rate_steps = {} must be at least 1",
                                        coupling.multi_rate_steps));
  }
  general_loop_ = true;
  multi_rate_ = coupling.multi_rate_steps;
  capsules_ = std::move(coupling.capsules);
  implicit_exchange_ = coupling.implicit_exchange;
  const double long_step = soil_scene.time.step * multi_rate_;
  structure_of_mesh_.assign(meshes_.size(), -1);
  for (std::size_t s = 0; s < structures.size(); ++s) {
    FlexibleStructureDescription& d = structures[s];
    const std::string key = fmt::format("coupling.structures[{}] (\"{}\")", s, d.name);
    if (d.body < 0 || static_cast<std::size_t>(d.body) >= bodies_.body_count()) {
      throw InvalidSceneError(fmt::format("{}.body = {} names no body (there are {})", key, d.body,
                                          bodies_.body_count()));
    }
    if (d.mesh >= 0) {
      if (static_cast<std::size_t>(d.mesh) >= meshes_.size()) {
        throw InvalidSceneError(fmt::format("{}.mesh = {} names no mesh (there are {})", key,
                                            d.mesh, meshes_.size()));
      }
      const std::size_t m = static_cast<std::size_t>(d.mesh);
      if (structure_of_mesh_[m] >= 0) {
        throw InvalidSceneError(fmt::format("{}.mesh = {} already follows structure {}", key,
                                            d.mesh, structure_of_mesh_[m]));
      }
      if (meshes_[m].body != d.body) {
        throw InvalidSceneError(fmt::format("{}.mesh = {} is on body {}, the structure on body {}",
                                            key, d.mesh, meshes_[m].body, d.body));
      }
      if (d.vertex_nodes.size() != meshes_[m].body_vertices.size()) {
        throw InvalidSceneError(fmt::format("{}.vertex_nodes has {} entries for {} mesh vertices",
                                            key, d.vertex_nodes.size(),
                                            meshes_[m].body_vertices.size()));
      }
      // Each vertex at its node (the mesh placed at the body's initial pose), each triangle a
      // shell element of the model.
      const mbd::BodyState st = bodies_.body_state(d.body);
      for (std::size_t v = 0; v < d.vertex_nodes.size(); ++v) {
        const fem::Index node = d.vertex_nodes[v];
        if (node < 0 || node >= d.model.node_count()) {
          throw InvalidSceneError(fmt::format("{}.vertex_nodes[{}] = {} names no node", key, v, node));
        }
        const Vec3 x = st.position + rotate(st.orientation, meshes_[m].body_vertices[v]);
        const fem::Vec3& y = d.model.nodes[static_cast<std::size_t>(node)];
        const double gap = std::sqrt((x.x - y.x()) * (x.x - y.x()) + (x.y - y.y()) * (x.y - y.y()) +
                                     (x.z - y.z()) * (x.z - y.z()));
        if (!(gap <= 1e-9 * (1.0 + norm(x)))) {
          throw InvalidSceneError(fmt::format(
              "{}.vertex_nodes[{}]: vertex {} of mesh \"{}\" lies {:.3g} m from node {}", key, v, v,
              meshes_[m].name, gap, node));
        }
      }
      std::set<std::array<fem::Index, 3>> shells;
      for (const fem::ShellElement& e : d.model.shells) {
        std::array<fem::Index, 3> t = e.nodes;
        std::sort(t.begin(), t.end());
        shells.insert(t);
      }
      for (std::size_t t = 0; t < meshes_[m].triangles.size(); ++t) {
        std::array<fem::Index, 3> nodes{};
        for (int c = 0; c < 3; ++c) {
          const auto v = meshes_[m].triangles[t][static_cast<std::size_t>(c)];
          if (v < 0 || static_cast<std::size_t>(v) >= d.vertex_nodes.size()) {
            throw InvalidSceneError(fmt::format("{}: mesh \"{}\" triangle {} names vertex {}", key,
                                                meshes_[m].name, t, v));
          }
          nodes[static_cast<std::size_t>(c)] = d.vertex_nodes[static_cast<std::size_t>(v)];
        }
        std::sort(nodes.begin(), nodes.end());
        if (shells.count(nodes) == 0) {
          throw InvalidSceneError(fmt::format("{}: triangle {} of mesh \"{}\" is no shell element "
                                              "of the model",
                                              key, t, meshes_[m].name));
        }
      }
      structure_of_mesh_[m] = static_cast<int>(s);
    }
    const int body = d.body;
    // Multi-rate: a structure that meets the soil through its mesh steps at the DEM step (unless
    // a capsule chain follows its beams: the chains' paths are made for the long step).
    bool soil_step = coupling.mesh_structures_at_soil_step && multi_rate_ > 1 && d.mesh >= 0;
    bool soil_free = d.mesh < 0;
    for (const BodyCapsuleChain& c : capsules_) {
      soil_step = soil_step && c.structure != static_cast<int>(s);
      soil_free = soil_free && c.structure != static_cast<int>(s);
    }
    at_soil_step_.push_back(soil_step);
    soil_free_.push_back(soil_free);
    structures_.emplace_back(std::move(d), pose(body), soil_scene.gravity,
                             soil_step ? soil_scene.time.step : long_step);
  }
  soil_step_vertices_.resize(meshes_.size());
  for (std::size_t s = 0; s < at_soil_step_.size(); ++s) {
    if (at_soil_step_[s]) soil_step_structures_.push_back(s);
    if (soil_free_[s]) soil_free_structures_.push_back(s);
  }
  structure_loads_.assign(structures_.size(), BodyLoad{});
  predicted_nodes_.resize(structures_.size());
  predicted_node_velocities_.resize(structures_.size());
  initialise(std::move(soil_scene), bodies, kind, options);
}

void CoupledSimulation::initialise(Scene soil_scene, const mbd::MultibodyDescription& bodies,
                                   BackendKind kind, const BackendOptions& options) {
  dt_ = soil_scene.time.step;
  gravity_ = soil_scene.gravity;
  first_mesh_ = soil_scene.meshes.size();
  structure_threads_ = options.threads > 0 ? options.threads : omp_get_max_threads();
  given_velocities_.resize(meshes_.size());
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    const BodyMesh& m = meshes_[k];
    const std::string key = fmt::format("coupling.meshes[{}] (\"{}\")", k, m.name);
    if (m.body < 0 || static_cast<std::size_t>(m.body) >= bodies_.body_count()) {
      throw InvalidSceneError(fmt::format("{}.body = {} names no body (there are {})", key, m.body,
                                          bodies_.body_count()));
    }
    if (m.material < 0 || static_cast<std::size_t>(m.material) >= soil_scene.materials.size()) {
      throw InvalidSceneError(fmt::format("{}.material = {} names no material of the soil scene",
                                          key, m.material));
    }
    TriangleMesh t;
    t.name = m.name;
    t.material = m.material;
    t.triangles = m.triangles;
    const mbd::BodyState s = bodies_.body_state(m.body);
    for (const Vec3& v : m.body_vertices) {
      const Vec3 arm = rotate(s.orientation, v);
      t.vertices.push_back(s.position + arm);
      t.vertex_velocities.push_back(s.velocity + cross(s.angular_velocity, arm));
    }
    given_velocities_[k] = t.vertex_velocities;
    soil_scene.meshes.push_back(std::move(t));
  }
  // The struts' capsule chains at their bodies' (or structures') initial states.
  validate_capsules(soil_scene);
  first_capsule_ = soil_scene.capsules.size();
  capsule_given_.resize(capsules_.size());
  capsule_loads_.assign(capsules_.size(), BodyLoad{});
  for (std::size_t k = 0; k < capsules_.size(); ++k) {
    capsule_given_[k] = capsule_states_now(k);
    CapsuleChain c;
    c.name = capsules_[k].name;
    c.material = capsules_[k].material;
    c.nodes = capsule_given_[k].positions;
    c.node_velocities = capsule_given_[k].velocities;
    c.node_angular_velocities = capsule_given_[k].angular_velocities;
    c.radii = capsules_[k].radii;
    for (std::size_t i = 0; i + 1 < c.nodes.size(); ++i) {
      c.segments.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(i + 1)});
    }
    soil_scene.capsules.push_back(std::move(c));
  }
  soil_ = make_backend(kind, soil_scene, options);
  read_capsule_contacts();
  particle_radius_ = soil_scene.particles.radius;
  particle_material_ = soil_scene.particles.material;
  pair_table_ = make_pair_property_table(soil_scene);
  material_count_ = soil_scene.materials.size();

  const ParticleArrays& p = soil_scene.particles;
  particle_mass_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    particle_mass_[i] =
        soil_scene.materials[static_cast<std::size_t>(p.material[i])].density * (4.0 / 3.0) * M_PI *
        r * r * r;
    total_mass_ += particle_mass_[i];
  }
  for (const mbd::RigidBody& b : bodies.bodies) total_mass_ += b.mass;
  for (const FlexibleStructure& s : structures_) {
    structure_initial_ += s.mechanical_energy();
  }
  loads_.assign(bodies_.body_count(), BodyLoad{});
  mesh_loads_.assign(meshes_.size(), BodyLoad{});
  collect_loads();
  for (std::size_t b = 0; b < loads_.size(); ++b) {
    bodies_.set_external_load(static_cast<int>(b), loads_[b].force, loads_[b].torque);
  }
  mesh_power_ = general_loop_ ? given_mesh_power(true) : mesh_power();
  // The bodies' accelerations for the structures' inertial loads at the first step: gravity and
  // the soil's load (the joints' part is not known before a step).
  body_acceleration_.assign(bodies_.body_count(), Vec3{});
  body_angular_acceleration_.assign(bodies_.body_count(), Vec3{});
  for (std::size_t b = 0; b < loads_.size(); ++b) {
    body_acceleration_[b] = gravity_ + loads_[b].force / bodies.bodies[b].mass;
  }
  wall_force_ = other_wall_force();
  initial_total_ = energy().total();
}

void CoupledSimulation::place_meshes() {
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    const BodyMesh& m = meshes_[k];
    const mbd::BodyState s = bodies_.body_state(m.body);
    positions_.resize(m.body_vertices.size());
    velocities_.resize(m.body_vertices.size());
    for (std::size_t v = 0; v < m.body_vertices.size(); ++v) {
      const Vec3 arm = rotate(s.orientation, m.body_vertices[v]);
      positions_[v] = s.position + arm;
      velocities_[v] = s.velocity + cross(s.angular_velocity, arm);
    }
    soil_->set_mesh_motion(first_mesh_ + k, positions_, velocities_);
  }
}

void CoupledSimulation::collect_loads() {
  const std::vector<MeshContactForce> contacts = soil_->mesh_contacts();
  for (BodyLoad& l : loads_) l = BodyLoad{};
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    const int body = meshes_[k].body;
    const Vec3 centre = bodies_.body_state(body).position;
    mesh_loads_[k] = mesh_resultant(contacts, static_cast<std::int32_t>(first_mesh_ + k), centre);
    loads_[static_cast<std::size_t>(body)].force += mesh_loads_[k].force;
    loads_[static_cast<std::size_t>(body)].torque += mesh_loads_[k].torque;
  }
  add_capsule_body_loads(loads_, &capsule_loads_);
  contacts_ = contacts;
}

Vec3 CoupledSimulation::other_wall_force() const {
  // Force on the particles from the planes and from meshes that are not the bodies'.
  Vec3 f;
  for (const Vec3& p : soil_->plane_forces()) f -= p;
  for (const MeshContactForce& c : contacts_) {
    if (c.mesh < static_cast<std::int32_t>(first_mesh_)) f -= c.force;
  }
  return f;
}

double CoupledSimulation::mesh_power() const {
  // Power of the meshes on the particles: each contact's force on the particle (minus the
  // record's) times the wall velocity at its point, the rigid velocity of its body now.
  double power = 0.0;
  for (const MeshContactForce& c : contacts_) {
    if (c.mesh < static_cast<std::int32_t>(first_mesh_)) continue;
    const BodyMesh& m = meshes_[static_cast<std::size_t>(c.mesh) - first_mesh_];
    const mbd::BodyState s = bodies_.body_state(m.body);
    const Vec3 v = s.velocity + cross(s.angular_velocity, c.point - s.position);
    power -= dot(c.force, v);
  }
  return power;
}

void CoupledSimulation::advance(std::int64_t steps) {
  if (general_loop_) {
    if (steps % multi_rate_ != 0) {
      throw std::invalid_argument(fmt::format(
          "CoupledSimulation::advance: {} DEM steps is not a multiple of the multi-rate factor {}",
          steps, multi_rate_));
    }
    const Clock::time_point start = Clock::now();
    for (std::int64_t n = 0; n < steps / multi_rate_; ++n) long_step();
    phase_times_.total_seconds += std::chrono::duration<double>(Clock::now() - start).count();
    phase_times_.steps += steps;
    return;
  }
  const Clock::time_point start = Clock::now();
  for (std::int64_t n = 0; n < steps; ++n) {
    Clock::time_point mark = Clock::now();
    bodies_.begin_step();
    lap(mark, phase_times_.multibody_seconds);
    place_meshes();
    lap(mark, phase_times_.exchange_seconds);
    soil_->advance(1);
    lap(mark, phase_times_.soil_seconds);
    collect_loads();
    // Velocity Verlet kicks each mass by dt (F_n + F_{n+1}) / 2; gravity is constant.
    const Vec3 wall_force = other_wall_force();
    external_impulse_ += (0.5 * dt_) * (wall_force_ + wall_force) + (dt_ * total_mass_) * gravity_;
    wall_force_ = wall_force;
    const double power = mesh_power();  // at the predicted body velocities the soil used
    mesh_work_ += 0.5 * dt_ * (mesh_power_ + power);
    mesh_power_ = power;
    for (std::size_t b = 0; b < loads_.size(); ++b) {
      bodies_.set_external_load(static_cast<int>(b), loads_[b].force, loads_[b].torque);
    }
    lap(mark, phase_times_.exchange_seconds);
    bodies_.finish_step();
    lap(mark, phase_times_.multibody_seconds);
  }
  phase_times_.total_seconds += std::chrono::duration<double>(Clock::now() - start).count();
  phase_times_.steps += steps;
}

CoupledEnergy CoupledSimulation::energy() const {
  CoupledEnergy e;
  e.soil = soil_->energies();
  e.bodies = bodies_.energy();
  e.initial_total = initial_total_;
  e.mesh_work_on_soil = mesh_work_;
  e.contact_work_on_bodies = e.bodies.external_work;
  // The strain energies (a sparse product each) are sampled every step: one structure per
  // thread as in the solves, then summed in the structures' order (the same bits on any count).
  const std::size_t ns = structures_.size();
  std::vector<double> kinetic(ns), strain(ns);
  const int threads = std::max(1, std::min<int>(structure_threads_, static_cast<int>(ns)));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t s = 0; s < ns; ++s) {
    kinetic[s] = structures_[s].kinetic_energy();
    strain[s] = structures_[s].strain_energy();
  }
  for (std::size_t s = 0; s < ns; ++s) {
    e.structure_kinetic += kinetic[s];
    e.structure_strain += strain[s];
    e.structure_frame_work += structures_[s].frame_work();
    e.structure_damping_work += structures_[s].damping_work();
  }
  e.structure_initial_mechanical = structure_initial_;
  return e;
}

Vec3 CoupledSimulation::linear_momentum() const {
  const ParticleSnapshot s = soil_->read_particles();
  Vec3 p;
  for (std::size_t i = 0; i < particle_mass_.size(); ++i) p += particle_mass_[i] * s.particles.velocity[i];
  const mbd::MultibodyDescription& d = bodies_.description();
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    p += d.bodies[b].mass * bodies_.body_state(static_cast<int>(b)).velocity;
  }
  return p;
}

// --- The general loop: flexible structures and the multi-rate option ---------------------------

BodyPose CoupledSimulation::pose(int body) const {
  const mbd::BodyState s = bodies_.body_state(body);
  BodyPose p;
  p.position = s.position;
  p.rotation = Eigen::Quaterniond(s.orientation.w, s.orientation.x, s.orientation.y, s.orientation.z)
                   .normalized()
                   .toRotationMatrix();
  p.velocity = s.velocity;
  p.angular_velocity = s.angular_velocity;
  return p;
}

void CoupledSimulation::rigid_mesh_loads(std::vector<BodyLoad>& loads) const {
  // The soil's loads on every mesh (rigid or following a structure: the body carries the
  // structure's rigid motion), the same sums in the same order as collect_loads().
  loads.assign(bodies_.body_count(), BodyLoad{});
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    const int body = meshes_[k].body;
    const Vec3 centre = bodies_.body_state(body).position;
    const BodyLoad l = mesh_resultant(contacts_, static_cast<std::int32_t>(first_mesh_ + k), centre);
    loads[static_cast<std::size_t>(body)].force += l.force;
    loads[static_cast<std::size_t>(body)].torque += l.torque;
  }
  add_capsule_body_loads(loads, nullptr);
}

void CoupledSimulation::structure_node_forces(std::size_t s, std::vector<Vec3>& forces) const {
  const FlexibleStructure& st = structures_[s];
  forces.assign(st.node_count(), Vec3{});
  add_capsule_node_loads(s, forces);  // the struts' beam loads (forces, then moments), if any
  const int mesh = st.description().mesh;
  if (mesh < 0) return;
  add_mesh_contact_node_forces(contacts_, static_cast<std::int32_t>(first_mesh_ + static_cast<std::size_t>(mesh)),
                               meshes_[static_cast<std::size_t>(mesh)].triangles,
                               st.description().vertex_nodes, forces);
}

void CoupledSimulation::end_vertex_states() {
  end_positions_.resize(meshes_.size());
  end_velocities_.resize(meshes_.size());
  end_rigid_positions_.resize(meshes_.size());
  end_rigid_velocities_.resize(meshes_.size());
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    const BodyMesh& m = meshes_[k];
    std::vector<Vec3>& x = end_positions_[k];
    std::vector<Vec3>& v = end_velocities_[k];
    x.resize(m.body_vertices.size());
    v.resize(m.body_vertices.size());
    const int s = structure_of_mesh_[k];
    if (s >= 0 && at_soil_step_[static_cast<std::size_t>(s)]) continue;  // placed per DEM step
    if (s >= 0) {
      const FlexibleStructure& st = structures_[static_cast<std::size_t>(s)];
      const std::vector<fem::Index>& nodes = st.description().vertex_nodes;
      const BodyPose p = pose(st.description().body);
      end_rigid_positions_[k].resize(nodes.size());
      end_rigid_velocities_[k].resize(nodes.size());
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        x[i] = predicted_nodes_[static_cast<std::size_t>(s)][static_cast<std::size_t>(nodes[i])];
        v[i] = predicted_node_velocities_[static_cast<std::size_t>(s)][static_cast<std::size_t>(nodes[i])];
        if (multi_rate_ == 1) continue;  // the rigid points are for the multi-rate paths only
        const Vec3 r = st.rigid_position(p, static_cast<std::size_t>(nodes[i]));
        end_rigid_positions_[k][i] = r;
        end_rigid_velocities_[k][i] = p.velocity + cross(p.angular_velocity, r - p.position);
      }
      continue;
    }
    // As place_meshes(): the body's pose at t_{n+1} with its predicted rigid velocity field.
    const mbd::BodyState st = bodies_.body_state(m.body);
    for (std::size_t i = 0; i < m.body_vertices.size(); ++i) {
      const Vec3 arm = rotate(st.orientation, m.body_vertices[i]);
      x[i] = st.position + arm;
      v[i] = st.velocity + cross(st.angular_velocity, arm);
    }
  }
}

void CoupledSimulation::place_meshes_at(int substep) {
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    const int structure = structure_of_mesh_[k];
    if (structure >= 0 && at_soil_step_[static_cast<std::size_t>(structure)]) continue;  // long_step()
    if (multi_rate_ > 1 && structure >= 0) {
      // A structure's mesh (docs/theory/coupling.md, section 7): the rigid part along the
      // Hermite path of the vertices' rigid points, the elastic part linear between the start
      // and the trial end (the elastic velocity the chord's, (e_1 - e_0)/h, for which the soil's
      // work over the long step is the structure's own, F_mean . (e_1 - e_0)); at the last DEM
      // step the trial's velocity, so that the soil's force there, the next step's start load,
      // is taken at the structure's own velocity (as at k = 1, and as the implicit exchange's
      // 2/h gamma_n and the restart assume). A Hermite path of the elastic part, with the
      // trapezoidal rule's velocities of the unresolved modes (they alternate in sign from step
      // to step), swings the mesh through the soil inside the step, and the soil dissipates
      // energy that the structure, which feels only the mean force, never gives.
      const std::vector<Vec3>& x1 = end_positions_[k];
      rigid_elastic_path(substep, start_rigid_positions_[k], start_rigid_velocities_[k],
                         end_rigid_positions_[k], end_rigid_velocities_[k], start_positions_[k], x1,
                         positions_, velocities_);
      if (substep == multi_rate_) {
        positions_ = x1;
        velocities_ = end_velocities_[k];
      }
      soil_->set_mesh_motion(first_mesh_ + k, positions_, velocities_);
      given_velocities_[k] = velocities_;
      continue;
    }
    if (substep == multi_rate_) {
      soil_->set_mesh_motion(first_mesh_ + k, end_positions_[k], end_velocities_[k]);
      given_velocities_[k] = end_velocities_[k];
      continue;
    }
    // Cubic Hermite path between the states at the ends of the long step.
    const HermiteWeights w = hermite_weights(static_cast<double>(substep) / multi_rate_);
    const double h = dt_ * multi_rate_;
    const std::vector<Vec3>& x0 = start_positions_[k];
    const std::vector<Vec3>& v0 = start_velocities_[k];
    const std::vector<Vec3>& x1 = end_positions_[k];
    const std::vector<Vec3>& v1 = end_velocities_[k];
    positions_.resize(x0.size());
    velocities_.resize(x0.size());
    for (std::size_t i = 0; i < x0.size(); ++i) {
      positions_[i] = hermite_position(w, h, x0[i], v0[i], x1[i], v1[i]);
      velocities_[i] = hermite_velocity(w, h, x0[i], v0[i], x1[i], v1[i]);
    }
    soil_->set_mesh_motion(first_mesh_ + k, positions_, velocities_);
    given_velocities_[k] = velocities_;
  }
  place_capsules_at(substep);
}

void CoupledSimulation::rigid_elastic_path(int substep, const std::vector<Vec3>& r0,
                                           const std::vector<Vec3>& w0, const std::vector<Vec3>& r1,
                                           const std::vector<Vec3>& w1, const std::vector<Vec3>& x0,
                                           const std::vector<Vec3>& x1,
                                           std::vector<Vec3>& positions,
                                           std::vector<Vec3>& velocities) const {
  const double s = static_cast<double>(substep) / multi_rate_;
  const double h = dt_ * multi_rate_;
  const HermiteWeights hw = hermite_weights(s);
  positions.resize(x0.size());
  velocities.resize(x0.size());
  for (std::size_t i = 0; i < x0.size(); ++i) {
    const Vec3 e0 = x0[i] - r0[i], e1 = x1[i] - r1[i];
    positions[i] = hermite_position(hw, h, r0[i], w0[i], r1[i], w1[i]) + (1.0 - s) * e0 + s * e1;
    velocities[i] = hermite_velocity(hw, h, r0[i], w0[i], r1[i], w1[i]) + (1.0 / h) * (e1 - e0);
  }
}

double CoupledSimulation::given_mesh_power(bool rigid_field) const {
  // Power of the meshes on the particles at the wall velocities the soil was given: the rigid
  // field of the body at the contact point for a rigid mesh at the end of a long step (as
  // mesh_power()), else the area-coordinate interpolation of the given vertex velocities.
  double power = 0.0;
  for (const MeshContactForce& c : contacts_) {
    if (c.mesh < static_cast<std::int32_t>(first_mesh_)) continue;
    const std::size_t k = static_cast<std::size_t>(c.mesh) - first_mesh_;
    const BodyMesh& m = meshes_[k];
    Vec3 v;
    if (rigid_field && structure_of_mesh_[k] < 0) {
      const mbd::BodyState s = bodies_.body_state(m.body);
      v = s.velocity + cross(s.angular_velocity, c.point - s.position);
    } else {
      const auto& t = m.triangles[static_cast<std::size_t>(c.triangle)];
      for (int j = 0; j < 3; ++j) {
        v += c.area_coordinates[j] * given_velocities_[k][static_cast<std::size_t>(t[static_cast<std::size_t>(j)])];
      }
    }
    power -= dot(c.force, v);
  }
  return power + given_capsule_power();
}

void CoupledSimulation::linearise_structure_contacts(std::size_t s) {
  linearise_structure_contacts(s, pose(structures_[s].description().body));
}

void CoupledSimulation::linearise_structure_contacts(std::size_t s, const BodyPose& body_pose) {
  // The soil's contacts on structure s's mesh at the last DEM step (the mesh at the trial step's
  // vertices, end_positions_), linearised along the face normal of their triangle: Hertz tangent
  // S_n = 2 E* sqrt(R* delta) and damping gamma_n = 2 sqrt(5/6) |beta| sqrt(S_n m*) with R* and
  // m* the particle's (a wall), so the step's stiffness is S_n + 2/h gamma_n (trapezoidal).
  FlexibleStructure& st = structures_[s];
  const int mesh = st.description().mesh;
  std::vector<ContactLinearisation> linearisation;
  if (mesh >= 0) {
    const auto m = static_cast<std::size_t>(mesh);
    const auto scene_mesh = static_cast<std::int32_t>(first_mesh_ + m);
    // The vertices where the soil met them and the structure's own step.
    const std::vector<Vec3>& x = at_soil_step_[s] ? soil_step_vertices_[m] : end_positions_[m];
    const std::size_t mesh_material = static_cast<std::size_t>(meshes_[m].material);
    const double h = at_soil_step_[s] ? dt_ : dt_ * multi_rate_;
    for (const MeshContactForce& c : contacts_) {
      if (c.mesh != scene_mesh || !(c.overlap > 0.0)) continue;
      if (c.force.x == 0.0 && c.force.y == 0.0 && c.force.z == 0.0) continue;  // clipped: no slope
      const auto& t = meshes_[m].triangles[static_cast<std::size_t>(c.triangle)];
      const auto p = static_cast<std::size_t>(c.particle);
      const PairProperties& pair =
          pair_table_[static_cast<std::size_t>(particle_material_[p]) * material_count_ + mesh_material];
      const double stiffness = 2.0 * pair.effective_youngs_modulus * std::sqrt(particle_radius_[p] * c.overlap);
      const double damping =
          kHertzDampingFactor * std::fabs(pair.damping_ratio_beta) * std::sqrt(stiffness * particle_mass_[p]);
      ContactLinearisation l;
      for (std::size_t j = 0; j < 3; ++j) {
        l.nodes[j] = st.description().vertex_nodes[static_cast<std::size_t>(t[j])];
        l.weights[j] = c.area_coordinates[j];
      }
      const Vec3 a = x[static_cast<std::size_t>(t[0])], b = x[static_cast<std::size_t>(t[1])],
                 d = x[static_cast<std::size_t>(t[2])];
      l.normal = cross(b - a, d - a);
      l.stiffness = stiffness + (2.0 / h) * damping;
      linearisation.push_back(l);
    }
  }
  st.set_contact_linearisation(body_pose, linearisation);
}

BodyPose CoupledSimulation::substep_pose(const mbd::BodyState& start, int body, int substep) const {
  if (substep == multi_rate_) return pose(body);
  const mbd::BodyState end = bodies_.body_state(body);
  const double s = static_cast<double>(substep) / multi_rate_;
  const double h = dt_ * multi_rate_;
  const HermiteWeights hw = hermite_weights(s);
  BodyPose p;
  p.position = hermite_position(hw, h, start.position, start.velocity, end.position, end.velocity);
  p.velocity = hermite_velocity(hw, h, start.position, start.velocity, end.position, end.velocity);
  const Eigen::Quaterniond q0 =
      Eigen::Quaterniond(start.orientation.w, start.orientation.x, start.orientation.y, start.orientation.z).normalized();
  const Eigen::Quaterniond q1 =
      Eigen::Quaterniond(end.orientation.w, end.orientation.x, end.orientation.y, end.orientation.z).normalized();
  p.rotation = q0.slerp(s, q1).toRotationMatrix();
  p.angular_velocity = (1.0 - s) * start.angular_velocity + s * end.angular_velocity;
  return p;
}

void CoupledSimulation::long_step() {
  const int k = multi_rate_;
  const std::size_t nb = bodies_.body_count();
  const std::size_t ns = structures_.size();
  // Loads at the start (t_N): the soil's forces of the last DEM step, and the structures'
  // reactions with their accelerations re-evaluated under them.
  Clock::time_point mark = Clock::now();
  std::vector<BodyLoad> rigid_start, rigid_end, rigid_sum;
  rigid_mesh_loads(rigid_start);
  std::vector<std::vector<Vec3>> start_forces(ns), end_forces(ns), sum_forces(ns);
  for (std::size_t s = 0; s < ns; ++s) structure_node_forces(s, start_forces[s]);
  lap(mark, phase_times_.exchange_seconds);
  // Each phase's structures are independent (own state, read-only bodies and contacts): one
  // structure per thread, largest first by the dynamic schedule's order of the list.
  const int threads = std::max(1, std::min<int>(structure_threads_, static_cast<int>(ns)));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t s = 0; s < ns; ++s) {
    const auto body = static_cast<std::size_t>(structures_[s].description().body);
    structures_[s].restart(pose(static_cast<int>(body)), body_acceleration_[body],
                           body_angular_acceleration_[body], start_forces[s]);
  }
  lap(mark, phase_times_.structure_seconds);
  std::vector<mbd::BodyState> start_states(nb);
  for (std::size_t b = 0; b < nb; ++b) start_states[b] = bodies_.body_state(static_cast<int>(b));
  for (std::size_t b = 0; b < nb; ++b) {
    bodies_.set_external_load(static_cast<int>(b), rigid_start[b].force, rigid_start[b].torque);
  }
  if (k > 1) {
    // The vertices' states at t_N, start of the Hermite paths.
    start_positions_.resize(meshes_.size());
    start_velocities_.resize(meshes_.size());
    start_rigid_positions_.resize(meshes_.size());
    start_rigid_velocities_.resize(meshes_.size());
    for (std::size_t m = 0; m < meshes_.size(); ++m) {
      std::vector<Vec3>& x = start_positions_[m];
      std::vector<Vec3>& v = start_velocities_[m];
      x.resize(meshes_[m].body_vertices.size());
      v.resize(meshes_[m].body_vertices.size());
      const int s = structure_of_mesh_[m];
      if (s >= 0) {
        const FlexibleStructure& st = structures_[static_cast<std::size_t>(s)];
        const BodyPose p = pose(st.description().body);
        start_rigid_positions_[m].resize(x.size());
        start_rigid_velocities_[m].resize(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
          const auto node = static_cast<std::size_t>(st.description().vertex_nodes[i]);
          x[i] = st.node_positions()[node];
          v[i] = st.node_velocities()[node];
          const Vec3 r = st.rigid_position(p, node);
          start_rigid_positions_[m][i] = r;
          start_rigid_velocities_[m][i] = p.velocity + cross(p.angular_velocity, r - p.position);
        }
        continue;
      }
      const mbd::BodyState b = bodies_.body_state(meshes_[m].body);
      for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec3 arm = rotate(b.orientation, meshes_[m].body_vertices[i]);
        x[i] = b.position + arm;
        v[i] = b.velocity + cross(b.angular_velocity, arm);
      }
    }
    start_capsule_states();
    rigid_sum.assign(nb, BodyLoad{});
    for (std::size_t b = 0; b < nb; ++b) {
      rigid_sum[b].force = 0.5 * rigid_start[b].force;
      rigid_sum[b].torque = 0.5 * rigid_start[b].torque;
    }
    for (std::size_t s = 0; s < ns; ++s) {
      sum_forces[s].resize(start_forces[s].size());
      for (std::size_t i = 0; i < start_forces[s].size(); ++i) sum_forces[s][i] = 0.5 * start_forces[s][i];
    }
  }
  lap(mark, phase_times_.exchange_seconds);
  bodies_.begin_step();
  lap(mark, phase_times_.multibody_seconds);
  // The bodies' accelerations for the structures' end loads: those of the first kick,
  // (v_predicted - v_N) / h (the last known: the exchange lags, see flexible_structure.hpp).
  const double h = dt_ * k;
  std::vector<Vec3> end_acceleration(nb), end_angular_acceleration(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const mbd::BodyState now = bodies_.body_state(static_cast<int>(b));
    end_acceleration[b] = (now.velocity - start_states[b].velocity) / h;
    end_angular_acceleration[b] = (now.angular_velocity - start_states[b].angular_velocity) / h;
  }
  // The structures the soil never touches (the cabin skin) need nothing of the DEM steps: their
  // soil forces are zero at every DEM step, so their trial and final steps, with the body's pose
  // and the accelerations known now, run on a thread of their own beside the DEM steps below (the
  // same operations on the same values as in the loops that skip them, so the same bits). On one
  // thread (options.threads = 1) they run in place at the join instead.
  std::vector<BodyPose> soil_free_poses;
  for (const std::size_t s : soil_free_structures_) soil_free_poses.push_back(pose(structures_[s].description().body));
  const auto run_soil_free = [&, k] {
    for (std::size_t n = 0; n < soil_free_structures_.size(); ++n) {
      const std::size_t s = soil_free_structures_[n];
      FlexibleStructure& st = structures_[s];
      const auto body = static_cast<std::size_t>(st.description().body);
      const std::vector<Vec3> zero(st.node_count(), Vec3{});
      st.predict(soil_free_poses[n], end_acceleration[body], end_angular_acceleration[body], zero,
                 predicted_nodes_[s], predicted_node_velocities_[s]);
      if (implicit_exchange_) st.set_contact_linearisation(soil_free_poses[n], {});
      structure_loads_[s] = st.step(soil_free_poses[n], end_acceleration[body],
                                    end_angular_acceleration[body], zero, k > 1);
    }
  };
  std::future<void> soil_free_steps =
      std::async(structure_threads_ > 1 && !soil_free_structures_.empty() ? std::launch::async
                                                                          : std::launch::deferred,
                 run_soil_free);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t s = 0; s < ns; ++s) {
    if (at_soil_step_[s] || soil_free_[s]) continue;  // inside the DEM loop below / beside it
    const auto body = static_cast<std::size_t>(structures_[s].description().body);
    structures_[s].predict(pose(static_cast<int>(body)), end_acceleration[body],
                           end_angular_acceleration[body], start_forces[s], predicted_nodes_[s],
                           predicted_node_velocities_[s]);
  }
  lap(mark, phase_times_.structure_seconds);
  end_vertex_states();
  std::vector<BodyPose> substep_poses(nb), last_poses(nb);
  for (int j = 1; j <= k; ++j) {
    if (k > 1) {
      step_structures_at_soil_step_begin(j, start_states, end_acceleration, end_angular_acceleration,
                                         start_forces, substep_poses, last_poses);
      lap(mark, phase_times_.structure_seconds);
    }
    place_meshes_at(j);
    lap(mark, phase_times_.exchange_seconds);
    soil_->advance(1);
    lap(mark, phase_times_.soil_seconds);
    contacts_ = soil_->mesh_contacts();
    read_capsule_contacts();
    if (k > 1) {
      lap(mark, phase_times_.exchange_seconds);
      // The structures at the soil's step finish their DEM step with the soil's forces now
      // (the k = 1 exchange: implicit in the contacts linearised at this DEM step, h = dt).
      const std::vector<std::size_t>& list = soil_step_structures_;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
      for (std::size_t n = 0; n < list.size(); ++n) {
        const std::size_t s = list[n];
        const auto body = static_cast<std::size_t>(structures_[s].description().body);
        std::vector<Vec3> f;
        structure_node_forces(s, f);
        if (implicit_exchange_) linearise_structure_contacts(s, substep_poses[body]);
        structure_loads_[s] = structures_[s].step(substep_poses[body], end_acceleration[body],
                                                  end_angular_acceleration[body], f);
      }
      last_poses = substep_poses;
      lap(mark, phase_times_.structure_seconds);
    }
    const Vec3 wall_force = other_wall_force();
    external_impulse_ += (0.5 * dt_) * (wall_force_ + wall_force) + (dt_ * total_mass_) * gravity_;
    wall_force_ = wall_force;
    const double power = given_mesh_power(j == k);
    mesh_work_ += 0.5 * dt_ * (mesh_power_ + power);
    mesh_power_ = power;
    if (k > 1) {
      // Trapezoidal sums of the soil's forces over the k DEM steps (the soil's own impulse).
      const double w = j < k ? 1.0 : 0.5;
      std::vector<BodyLoad> now;
      rigid_mesh_loads(now);
      for (std::size_t b = 0; b < nb; ++b) {
        rigid_sum[b].force += w * now[b].force;
        rigid_sum[b].torque += w * now[b].torque;
      }
      std::vector<Vec3> f;
      for (std::size_t s = 0; s < ns; ++s) {
        if (soil_free_[s]) continue;  // zero, and its structure is stepping beside this loop
        structure_node_forces(s, f);
        for (std::size_t i = 0; i < f.size(); ++i) sum_forces[s][i] += w * f[i];
      }
    }
    lap(mark, phase_times_.exchange_seconds);
  }
  // Loads at the end (t_{N+1}): for k = 1 the soil's forces now; for k > 1 those that, with the
  // start's, give the soil's impulse over the long step: h/2 (F_start + F_end) = dt * sum.
  collect_loads();
  if (k == 1) {
    rigid_mesh_loads(rigid_end);
    for (std::size_t s = 0; s < ns; ++s) {
      if (!soil_free_[s]) structure_node_forces(s, end_forces[s]);
    }
  } else {
    const double two_over_k = 2.0 / k;
    rigid_end.assign(nb, BodyLoad{});
    for (std::size_t b = 0; b < nb; ++b) {
      rigid_end[b].force = two_over_k * rigid_sum[b].force - rigid_start[b].force;
      rigid_end[b].torque = two_over_k * rigid_sum[b].torque - rigid_start[b].torque;
    }
    for (std::size_t s = 0; s < ns; ++s) {
      if (soil_free_[s]) continue;
      end_forces[s].resize(sum_forces[s].size());
      for (std::size_t i = 0; i < sum_forces[s].size(); ++i) {
        end_forces[s][i] = two_over_k * sum_forces[s][i] - start_forces[s][i];
      }
    }
  }
  lap(mark, phase_times_.exchange_seconds);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t s = 0; s < ns; ++s) {
    if (at_soil_step_[s] || soil_free_[s]) continue;  // stepped at every DEM step / beside them
    if (implicit_exchange_) linearise_structure_contacts(s);
    const auto body = static_cast<std::size_t>(structures_[s].description().body);
    structure_loads_[s] = structures_[s].step(pose(static_cast<int>(body)), end_acceleration[body],
                                              end_angular_acceleration[body], end_forces[s],
                                              k > 1);
  }
  soil_free_steps.get();  // rethrows what the soil-free structures' steps threw
  for (std::size_t b = 0; b < nb; ++b) {
    bodies_.set_external_load(static_cast<int>(b), rigid_end[b].force, rigid_end[b].torque);
  }
  lap(mark, phase_times_.structure_seconds);
  bodies_.finish_step();
  lap(mark, phase_times_.multibody_seconds);
  for (std::size_t b = 0; b < nb; ++b) {
    const mbd::BodyState now = bodies_.body_state(static_cast<int>(b));
    body_acceleration_[b] = (now.velocity - start_states[b].velocity) / h;
    body_angular_acceleration_[b] = (now.angular_velocity - start_states[b].angular_velocity) / h;
  }
}

void CoupledSimulation::step_structures_at_soil_step_begin(
    int substep, const std::vector<mbd::BodyState>& start_states,
    const std::vector<Vec3>& acceleration, const std::vector<Vec3>& angular_acceleration,
    const std::vector<std::vector<Vec3>>& start_forces, std::vector<BodyPose>& poses,
    const std::vector<BodyPose>& last_poses) {
  // The first half of a DEM step of the structures at the soil's step (as k = 1's long_step):
  // restart with the soil's forces of the last DEM step (at the first DEM step the long step's
  // restart has done it), the trial step to the body's pose at this DEM step, and their meshes
  // there with the trial's velocities. The body's acceleration is the long step's first kick's.
  for (std::size_t b = 0; b < bodies_.body_count(); ++b) {
    poses[b] = substep_pose(start_states[b], static_cast<int>(b), substep);
  }
  // One structure per thread, as the long step's phases (independent states, read-only contacts);
  // the meshes are handed to the soil afterwards, in order.
  const std::vector<std::size_t>& list = soil_step_structures_;
  const int threads = std::max(1, std::min<int>(structure_threads_, static_cast<int>(list.size())));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t n = 0; n < list.size(); ++n) {
    const std::size_t s = list[n];
    FlexibleStructure& st = structures_[s];
    const auto body = static_cast<std::size_t>(st.description().body);
    std::vector<Vec3> f;
    if (substep > 1) {
      structure_node_forces(s, f);
      st.restart(last_poses[body], acceleration[body], angular_acceleration[body], f);
    } else {
      f = start_forces[s];
    }
    st.predict(poses[body], acceleration[body], angular_acceleration[body], f, predicted_nodes_[s],
               predicted_node_velocities_[s]);
    const auto m = static_cast<std::size_t>(st.description().mesh);
    const std::vector<fem::Index>& nodes = st.description().vertex_nodes;
    std::vector<Vec3>& x = soil_step_vertices_[m];
    std::vector<Vec3>& v = given_velocities_[m];
    x.resize(nodes.size());
    v.resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      x[i] = predicted_nodes_[s][static_cast<std::size_t>(nodes[i])];
      v[i] = predicted_node_velocities_[s][static_cast<std::size_t>(nodes[i])];
    }
  }
  for (const std::size_t s : list) {
    const auto m = static_cast<std::size_t>(structures_[s].description().mesh);
    soil_->set_mesh_motion(first_mesh_ + m, soil_step_vertices_[m], given_velocities_[m]);
  }
}

}  // namespace touchdown::coupling

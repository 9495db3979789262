#include "touchdown/coupling/lander_landing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "touchdown/lander/leg_loads.hpp"

namespace touchdown::coupling {
namespace {

std::vector<BodyMesh> footpads(const lander::LanderModel& lander, int material) {
  std::vector<BodyMesh> meshes = lander.meshes;
  for (BodyMesh& m : meshes) m.material = material;
  return meshes;
}

/// Rotation of v by the unit quaternion q (body -> world).
Vec3 rotate(const mbd::Quaternion& q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

/// Work of the soil's moving planes: all walls' work on the particles minus the body meshes'.
double plane_work(const CoupledEnergy& e) {
  return e.soil.work_by_moving_walls - e.mesh_work_on_soil;
}

/// The coupled loop of the lander's level: the first constructor for the rigid levels, the second
/// (flexible structures, single rate) for the flexible one.
CoupledSimulation make_simulation(const Scene& soil, const lander::LanderModel& lander, int material,
                                  BackendKind kind, const BackendOptions& options,
                                  std::vector<LanderPart>& parts, std::vector<int>& legs,
                                  std::vector<int>& capsule_legs) {
  // The struts' capsules (lander.strut_contacts): rigid on their bodies below the flexible level.
  const bool struts = lander.description.strut_contacts;
  if (lander.description.fidelity != lander::LanderFidelity::flexible &&
      lander.description.multi_rate_steps == 1 && !struts) {
    return CoupledSimulation(soil, lander.multibody, footpads(lander, material), kind, options);
  }
  CouplingOptions coupling;
  coupling.multi_rate_steps = lander.description.multi_rate_steps;
  if (lander.description.fidelity != lander::LanderFidelity::flexible) {
    if (struts) {
      coupling.capsules = lander.capsules;
      for (BodyCapsuleChain& c : coupling.capsules) c.material = material;
      capsule_legs = lander.capsule_legs;
    }
    return CoupledSimulation(soil, lander.multibody, footpads(lander, material), {}, coupling,
                             kind, options);
  }
  LanderStructures all = lander_structures(lander);
  if (struts) coupling.capsules = lander_structure_capsules(lander, all, material, capsule_legs);
  std::vector<FlexibleStructureDescription> in_loop;
  for (std::size_t s = 0; s < all.structures.size(); ++s) {
    in_loop.push_back(std::move(all.structures[s]));
    parts.push_back(all.parts[s]);
    legs.push_back(all.legs[s]);
  }
  coupling.implicit_exchange = lander.description.structure_implicit_exchange;
  // Multi-rate: from k = 3 the footpad dishes, which meet the soil, step at the DEM step inside
  // the long step (at the long step their exchange with the bed's heavy spheres rings up from
  // k = 3: docs/theory/coupling.md section 7); the cabin skin and the struts keep the long step.
  // At k = 2 the dishes keep the long step too: stable there, and on the paper scene their
  // DEM-step solves cost more than the long step saves (H100, 2026-12-13: 71 s against 56 s at
  // k = 1; docs/landing.md).
  coupling.mesh_structures_at_soil_step = lander.description.multi_rate_steps > 2;
  return CoupledSimulation(soil, lander.multibody, footpads(lander, material), std::move(in_loop),
                           coupling, kind, options);
}

}  // namespace

const char* to_string(LedgerInstant instant) {
  switch (instant) {
    case LedgerInstant::max_strain_energy:
      return "max_strain_energy";
    case LedgerInstant::max_total_force:
      return "max_total_force";
  }
  return "?";
}

LanderLanding::LanderLanding(const Scene& soil, const lander::LanderModel& lander,
                             int footpad_material, BackendKind kind, const BackendOptions& options)
    : lander_(lander),
      simulation_(make_simulation(soil, lander, footpad_material, kind, options, structure_parts_,
                                  structure_legs_, capsule_legs_)) {
  const double g = norm(soil.gravity);
  up_ = g > 0.0 ? (-1.0 / g) * soil.gravity : Vec3{0.0, 0.0, 1.0};
  soil_surface_ = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < soil.particles.size(); ++i) {
    soil_surface_ =
        std::max(soil_surface_, soil.particles.position[i].z + soil.particles.radius[i]);
  }
  // The strut springs are the structure's strain energy at the buffered level; the rigid lander
  // has none (docs/landing.md, "Energy ledger").
  summary_.ledger_instant = lander.description.fidelity == lander::LanderFidelity::rigid
                                ? LedgerInstant::max_total_force
                                : LedgerInstant::max_strain_energy;
  summary_.ledger.time = -1.0;
  initial_energy_ = simulation_.energy();
  initial_plane_work_ = plane_work(initial_energy_);
  sample();
}

double LanderLanding::centre_of_mass_height() const {
  const mbd::MultibodyDescription& d = simulation_.bodies().description();
  double moment = 0.0, mass = 0.0;
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    moment += d.bodies[b].mass *
              dot(up_, simulation_.bodies().body_state(static_cast<int>(b)).position);
    mass += d.bodies[b].mass;
  }
  return moment / mass;
}

LandingEnergies LanderLanding::ledger(const CoupledEnergy& e, double time) const {
  const mbd::MultibodyEnergy& b = e.bodies;
  const mbd::MultibodyEnergy& b0 = initial_energy_.bodies;
  LandingEnergies l;
  l.time = time;
  // E0: kinetic and stored elastic energy at t = 0 (potential datum: the initial height).
  l.initial = b0.kinetic() + b0.spring_elastic + b0.limit_elastic + b0.buffer_elastic +
              initial_energy_.structure_mechanical();
  l.lander_kinetic = b.kinetic();
  l.lander_potential = b.gravitational_potential - b0.gravitational_potential;
  l.structure_strain = e.structure_strain;
  l.structure_kinetic = e.structure_kinetic;
  l.structure_damping = e.structure_damping_work - initial_energy_.structure_damping_work;
  l.structure_frame_work = e.structure_frame_work - initial_energy_.structure_frame_work;
  l.strain = b.spring_elastic + l.structure_strain;
  l.lander_mechanical = l.lander_kinetic + l.lander_potential + b.limit_elastic + l.structure_kinetic;
  l.buffer_crush_work = b.buffer_crush_work;
  l.buffer_absorbed = b.buffer_crush_work + b.buffer_elastic + b.damping_work + l.structure_damping;
  // The frame's work on the elastic motion is an input the bodies do not pay (one-way inertia).
  l.soil_share = l.initial + l.structure_frame_work - l.strain - l.lander_mechanical - l.buffer_absorbed;
  l.soil_mechanical_change = e.soil.mechanical() - initial_energy_.soil.mechanical();
  l.soil_dissipated = e.soil.dissipated() - initial_energy_.soil.dissipated();
  l.soil_plane_work = plane_work(e) - initial_plane_work_;
  l.soil_measured = l.soil_mechanical_change + l.soil_dissipated - l.soil_plane_work;
  return l;
}

void LanderLanding::sample() {
  LandingSample s;
  s.time = simulation_.time();
  const mbd::MultibodySystem& bodies = simulation_.bodies();
  for (std::size_t k = 0; k < 4; ++k) {
    const int mesh = lander_.legs[k].footpad_mesh;
    s.leg_force[k] = simulation_.mesh_load(static_cast<std::size_t>(mesh)).force;
    s.total_force += s.leg_force[k];
    const int buffer = lander_.legs[k].buffer;
    if (buffer >= 0) {
      const mbd::BufferOutput b = bodies.buffer_output(buffer);
      s.buffer_stroke[k] = b.stroke;
      s.buffer_absorbed[k] = b.absorbed_energy;
    }
    const BodyMesh& pad = lander_.meshes[static_cast<std::size_t>(mesh)];
    const mbd::BodyState& state = bodies.body_state(pad.body);
    double lowest = std::numeric_limits<double>::infinity();
    if (simulation_.structure_count() > 0) {
      // The deformed dish (structure k is leg k's dish).
      for (const Vec3& x : simulation_.structure(k).node_positions()) lowest = std::min(lowest, x.z);
    } else {
      for (const Vec3& v : pad.body_vertices) {
        lowest = std::min(lowest, state.position.z + rotate(state.orientation, v).z);
      }
    }
    s.footpad_penetration[k] = std::max(0.0, soil_surface_ - lowest);
  }
  for (std::size_t c = 0; c < simulation_.capsule_count(); ++c) {
    const auto leg = static_cast<std::size_t>(capsule_legs_[c]);
    s.strut_force[leg] += simulation_.capsule_load(c).force;
    s.total_strut_force += simulation_.capsule_load(c).force;
    s.strut_contacts += simulation_.capsule_contact_count(c);
  }
  // The legs' own readings (lander/leg_loads.hpp); the rigid lander has no legs: NaN, as the
  // validation driver writes them (docs/landing.md, "Output").
  const bool legs_jointed = lander::has_leg_joints(lander_);
  const double not_applicable = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < 4; ++k) {
    const int leg = static_cast<int>(k);
    s.buffer_force[k] =
        legs_jointed ? lander::primary_strut_axial_force(bodies, lander_, leg) : not_applicable;
    s.cabin_force[k] = legs_jointed ? lander::leg_force_on_cabin(bodies, lander_, leg)
                                    : Vec3{not_applicable, not_applicable, not_applicable};
  }
  s.cabin_velocity = bodies.body_state(0).velocity;
  s.centre_of_mass_height = centre_of_mass_height();
  if (summary_.first_contact_time < 0.0 && norm(s.total_force) > 0.0) {
    summary_.first_contact_time = s.time;
    height_at_contact_ = s.centre_of_mass_height;
  }
  if (summary_.first_contact_time >= 0.0) {
    s.impact_depth = height_at_contact_ - s.centre_of_mass_height;
  }
  const CoupledEnergy energy = simulation_.energy();
  s.closure_error = energy.closure_error();
  s.energies = ledger(energy, s.time);
  for (std::size_t k = 0; k < 4; ++k) {
    const double f = norm(s.leg_force[k]);
    if (f > summary_.peak_leg_force[k]) {
      summary_.peak_leg_force[k] = f;
      summary_.peak_leg_force_time[k] = s.time;
    }
    summary_.max_buffer_stroke[k] = std::max(summary_.max_buffer_stroke[k], s.buffer_stroke[k]);
    if (legs_jointed) {
      if (s.buffer_force[k] > summary_.peak_buffer_force[k]) {
        summary_.peak_buffer_force[k] = s.buffer_force[k];
        summary_.peak_buffer_force_time[k] = s.time;
      }
      if (norm(s.cabin_force[k]) > summary_.peak_cabin_force[k]) {
        summary_.peak_cabin_force[k] = norm(s.cabin_force[k]);
        summary_.peak_cabin_force_time[k] = s.time;
      }
    } else {
      summary_.peak_buffer_force[k] = summary_.peak_buffer_force_time[k] = not_applicable;
      summary_.peak_cabin_force[k] = summary_.peak_cabin_force_time[k] = not_applicable;
    }
    summary_.max_footpad_penetration[k] =
        std::max(summary_.max_footpad_penetration[k], s.footpad_penetration[k]);
  }
  const double total = norm(s.total_force);
  if (total > summary_.peak_total_force) {
    summary_.peak_total_force = total;
    summary_.peak_total_force_time = s.time;
    if (summary_.ledger_instant == LedgerInstant::max_total_force) summary_.ledger = s.energies;
  }
  // The strain-energy instant counts only once the soil pushes (before, the struts are at rest).
  if (summary_.ledger_instant == LedgerInstant::max_strain_energy &&
      summary_.first_contact_time >= 0.0 && s.energies.strain > peak_strain_) {
    peak_strain_ = s.energies.strain;
    summary_.ledger = s.energies;
  }
  summary_.max_impact_depth = std::max(summary_.max_impact_depth, s.impact_depth);
  summary_.peak_total_strut_force = std::max(summary_.peak_total_strut_force, norm(s.total_strut_force));
  summary_.max_strut_contacts = std::max(summary_.max_strut_contacts, s.strut_contacts);
  summary_.max_closure_error = std::max(summary_.max_closure_error, std::fabs(s.closure_error));
  last_ = s;
}

const std::string& LanderLanding::structure_name(std::size_t s) const {
  return simulation_.structure(s).description().name;
}

std::vector<std::array<std::int64_t, 3>> LanderLanding::structure_triangles(std::size_t s) const {
  std::vector<std::array<std::int64_t, 3>> out;
  for (const fem::ShellElement& e : simulation_.structure(s).description().model.shells) {
    out.push_back({e.nodes[0], e.nodes[1], e.nodes[2]});
  }
  return out;
}

std::vector<std::array<std::int64_t, 2>> LanderLanding::structure_segments(std::size_t s) const {
  std::vector<std::array<std::int64_t, 2>> out;
  for (const fem::BeamElement& e : simulation_.structure(s).description().model.beams) {
    out.push_back({e.nodes[0], e.nodes[1]});
  }
  return out;
}

const LandingSample& LanderLanding::advance(std::int64_t steps) {
  const int k = simulation_.multi_rate_steps();
  if (steps % k != 0) {
    throw std::invalid_argument(fmt::format(
        "LanderLanding::advance: {} DEM steps is not a multiple of multi_rate_steps = {}", steps, k));
  }
  for (std::int64_t n = 0; n < steps; n += k) {
    simulation_.advance(k);
    sample();
  }
  return last_;
}

}  // namespace touchdown::coupling

// The multibody solver: RATTLE in absolute coordinates with exact free-rotation sub-flows, a
// rank-revealing constraint solve, explicit force elements, an energy ledger and blow-up
// detection. Theory: docs/theory/multibody.md.

#include "touchdown/mbd/multibody_system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "constraint_solver.hpp"
#include "force_elements.hpp"
#include "joint_model.hpp"
#include "rigid_body_state.hpp"

namespace touchdown::mbd {

using detail::ConstraintRow;
using detail::ElementEvaluation;
using detail::JacobianRow;
using detail::Matrix3;
using detail::RigidBodyState;
using detail::to_eigen;
using detail::to_vec3;
using detail::Vector3;
using detail::Vector6;

namespace {

struct ElementHistory {
  double coordinate = 0.0;
  double damping_force = 0.0;
};

// An element's coordinate row with the stiffness and damping it presents, for stable-step checks.
struct ElementEntry {
  ElementKind kind = ElementKind::none;
  int index = -1;
  JacobianRow row;
  double stiffness = 0.0;
  double damping = 0.0;
};

// 2/omega (sqrt(1 + zeta^2) - zeta): the central-difference limit of a damped oscillator with
// effective inverse mass w; infinite when the element has no stiffness and no damping.
double element_time_step(double w, double stiffness, double damping) {
  if (!(w > 0.0)) return std::numeric_limits<double>::infinity();
  if (stiffness > 0.0) {
    const double omega = std::sqrt(stiffness * w);
    const double zeta = damping * w / (2.0 * omega);
    return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
  }
  if (damping > 0.0) return 2.0 / (damping * w);
  return std::numeric_limits<double>::infinity();
}

bool all_finite(const Vector3& v) { return v.allFinite(); }

}  // namespace

struct MultibodySystem::Impl {
  MultibodyDescription description;
  MultibodySettings settings;
  std::vector<RigidBodyState> bodies;
  std::vector<detail::JointModel> joints;
  std::vector<detail::SpringModel> springs;
  std::vector<detail::RotationalSpringModel> rotational_springs;
  std::vector<detail::LimitModel> limits;
  std::vector<detail::BufferModel> buffers;
  std::vector<ElementHistory> spring_history, rotational_history, limit_history;
  std::vector<ElementEntry> engaged;  // elements presenting stiffness or damping now

  std::vector<ConstraintRow> rows;        // at the current state (end of the last step)
  std::vector<ConstraintRow> trial_rows;  // at the trial state of the projection
  detail::ConstraintSolver solver;        // factorised at the current state
  Eigen::VectorXd projection_impulse;     // warm start of the position projection
  // The last step's constraint impulses (joint_reaction()): the position stage's mu_p along the
  // rows at its start (G_n, kept in step_start_rows) and the velocity stage's -nu along the rows
  // at its end (G_n+1, rows); both N s per row. has_reaction: a step has been taken.
  std::vector<ConstraintRow> step_start_rows;
  Eigen::VectorXd step_position_impulse, step_velocity_impulse;
  bool has_reaction = false;
  // Spring-dampers as evaluated at the last force evaluation and at the one before (the step's
  // start and end: the two half kicks apply these).
  std::vector<ElementEvaluation> spring_evaluations, previous_spring_evaluations;
  int last_iterations = 0;

  // Loads at the current time: forces of elements and gravity, and the external loads as set.
  std::vector<Vector3> internal_force, internal_torque;
  std::vector<Vector3> external_force, external_torque;
  std::vector<Vector3> step_external_force, step_external_torque;  // at the start of the step

  // State saved between begin_step and finish_step.
  bool in_step = false;
  std::vector<Vector3> start_position, start_velocity, start_momentum;
  std::vector<Eigen::Quaterniond> start_orientation;
  std::vector<Vector3> half_velocity, half_momentum;
  std::vector<Vector6> predicted_velocity;

  // Ledger.
  double crush_work = 0.0;
  double damping_work = 0.0;
  double external_work = 0.0;
  double initial_mechanical = 0.0;
  double spring_elastic = 0.0, limit_elastic = 0.0, buffer_elastic = 0.0;
  double initial_energy_in_play = 0.0;  // kinetic + stored at the start
  double work_in_play = 0.0;            // sum of |work| of gravity and external loads
  double energy_floor = 0.0;

  double time = 0.0;
  std::int64_t steps = 0;

  Impl(const MultibodyDescription& d, const MultibodySettings& s);

  int body_count() const { return static_cast<int>(bodies.size()); }
  std::vector<Vector6> current_velocities() const;
  void evaluate_rows(std::vector<ConstraintRow>& out) const;
  void apply_impulse(const std::vector<ConstraintRow>& r, const Eigen::VectorXd& impulse,
                     std::vector<Vector3>& velocity, std::vector<Vector3>& momentum) const;
  Eigen::VectorXd project_velocities();
  void evaluate_forces(const std::vector<Vector6>& velocities, bool advance_history);
  void update_revolute_angles();
  double mechanical_energy() const;
  MultibodyEnergy energy() const;
  void check_state();
  StableTimeStepEstimate stable_estimate() const;
  std::vector<ElementEntry> stiffest_elements() const;
  const std::string& element_name(ElementKind kind, int index) const;
  ElementDiagnosis diagnose(const ElementEntry& e, double stable_time_step) const;
  double constrained_inverse_mass(const JacobianRow& row) const;
  void check_engaged_elements();
  [[noreturn]] void blow_up(const std::string& what, ElementDiagnosis blame) const;
  double inverse_mass_product(const JacobianRow& x, const JacobianRow& y) const;
  void begin_step();
  void finish_step();
};

MultibodySystem::Impl::Impl(const MultibodyDescription& d, const MultibodySettings& s)
    : description(d), settings(s) {
  validate_multibody_description(d);
  if (!(std::isfinite(s.time_step) && s.time_step > 0.0)) {
    throw InvalidSceneError(
        fmt::format("multibody settings: time_step must be finite and > 0, got {}", s.time_step));
  }
  if (!(s.constraint_tolerance > 0.0) || s.max_projection_iterations < 1 ||
      !(s.redundancy_tolerance > 0.0 && s.redundancy_tolerance < 1.0) ||
      !(s.blow_up_energy_factor > 0.0)) {
    throw InvalidSceneError(
        "multibody settings: constraint_tolerance > 0, max_projection_iterations >= 1, "
        "0 < redundancy_tolerance < 1 and blow_up_energy_factor > 0 are required");
  }
  for (const RigidBody& b : d.bodies) bodies.push_back(detail::make_rigid_body_state(b));
  int row = 0;
  for (const Joint& j : d.joints) {
    detail::JointModel m = detail::make_joint_model(j, bodies);
    m.first_row = row;
    row += m.row_count();
    joints.push_back(m);
  }
  rows.resize(static_cast<std::size_t>(row));
  trial_rows.resize(static_cast<std::size_t>(row));
  projection_impulse = Eigen::VectorXd::Zero(row);
  step_start_rows.resize(static_cast<std::size_t>(row));
  step_position_impulse = Eigen::VectorXd::Zero(row);
  step_velocity_impulse = Eigen::VectorXd::Zero(row);
  for (const SpringDamper& sp : d.springs) springs.push_back(detail::make_spring_model(sp, bodies));
  for (const RotationalSpringDamper& r : d.rotational_springs) {
    rotational_springs.push_back({r.joint, r.stiffness, r.damping, r.free_angle});
  }
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    if (d.joints[j].limit.enabled) limits.push_back({static_cast<int>(j), d.joints[j].limit});
  }
  for (const HoneycombBuffer& b : d.buffers) {
    detail::BufferModel m;
    m.joint = b.joint;
    m.parameters = b;
    m.state = make_honeycomb_buffer_state(b);
    m.sign = b.compresses_when_slide_decreases ? 1.0 : -1.0;
    buffers.push_back(m);
  }
  const std::size_t n = bodies.size();
  internal_force.assign(n, Vector3::Zero());
  internal_torque.assign(n, Vector3::Zero());
  external_force.assign(n, Vector3::Zero());
  external_torque.assign(n, Vector3::Zero());
  step_external_force = external_force;
  step_external_torque = external_torque;

  evaluate_rows(rows);
  solver.factorize(rows, bodies, settings.redundancy_tolerance);
  project_velocities();
  spring_history.resize(springs.size());
  rotational_history.resize(rotational_springs.size());
  limit_history.resize(limits.size());
  evaluate_forces(current_velocities(), true);
  previous_spring_evaluations = spring_evaluations;
  initial_mechanical = mechanical_energy();
  double kinetic = 0.0;
  double potential_scale = 0.0;
  const Vector3 g = to_eigen(d.gravity);
  for (const RigidBodyState& b : bodies) {
    kinetic += b.translational_kinetic_energy() + b.rotational_kinetic_energy();
    potential_scale += std::abs(b.mass * g.dot(b.position));
  }
  initial_energy_in_play = kinetic + spring_elastic + limit_elastic + buffer_elastic;
  // Round-off of the ledger grows with the magnitude of the potential energy (its datum).
  energy_floor = 1e-9 + 1e-12 * potential_scale;
}

std::vector<Vector6> MultibodySystem::Impl::current_velocities() const {
  std::vector<Vector6> u(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    u[i] << bodies[i].velocity, bodies[i].angular_velocity_world();
  }
  return u;
}

void MultibodySystem::Impl::evaluate_rows(std::vector<ConstraintRow>& out) const {
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const detail::JointPose pose = detail::joint_pose(joints[j], bodies);
    detail::write_constraint_rows(joints[j], pose, static_cast<int>(j), out);
  }
}

void MultibodySystem::Impl::apply_impulse(const std::vector<ConstraintRow>& r,
                                          const Eigen::VectorXd& impulse,
                                          std::vector<Vector3>& velocity,
                                          std::vector<Vector3>& momentum) const {
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double mu = impulse[static_cast<Eigen::Index>(i)];
    if (mu == 0.0) continue;
    if (r[i].body_a != ground_body) {
      const auto a = static_cast<std::size_t>(r[i].body_a);
      velocity[a] += r[i].ja.head<3>() * (mu / bodies[a].mass);
      momentum[a] += r[i].ja.tail<3>() * mu;
    }
    if (r[i].body_b != ground_body) {
      const auto b = static_cast<std::size_t>(r[i].body_b);
      velocity[b] += r[i].jb.head<3>() * (mu / bodies[b].mass);
      momentum[b] += r[i].jb.tail<3>() * mu;
    }
  }
}

// Removes the velocity components that violate the constraints (least kinetic-energy change) and
// returns the impulse multipliers nu (the applied impulse is -G^T nu).
Eigen::VectorXd MultibodySystem::Impl::project_velocities() {
  if (rows.empty()) return Eigen::VectorXd();
  const std::vector<Vector6> u = current_velocities();
  Eigen::VectorXd gu(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    gu[static_cast<Eigen::Index>(i)] = detail::row_rate(rows[i], u);
  const Eigen::VectorXd nu = solver.solve(gu);
  std::vector<Vector3> velocity(bodies.size()), momentum(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    velocity[b] = bodies[b].velocity;
    momentum[b] = bodies[b].angular_momentum_world();
  }
  apply_impulse(rows, -nu, velocity, momentum);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    bodies[b].velocity = velocity[b];
    bodies[b].set_angular_momentum_world(momentum[b]);
  }
  return nu;
}

void MultibodySystem::Impl::update_revolute_angles() {
  for (detail::JointModel& j : joints) {
    if (j.type != JointType::revolute) continue;
    const double raw = detail::revolute_principal_angle(detail::joint_pose(j, bodies));
    j.angle += std::remainder(raw - j.angle, 2.0 * M_PI);
  }
}

void MultibodySystem::Impl::evaluate_forces(const std::vector<Vector6>& velocities,
                                            bool advance_history) {
  const Vector3 g = to_eigen(description.gravity);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    internal_force[b] = bodies[b].mass * g;
    internal_torque[b].setZero();
  }
  auto apply = [&](const ElementEvaluation& e) {
    if (e.row.body_a != ground_body) {
      const auto a = static_cast<std::size_t>(e.row.body_a);
      internal_force[a] += e.row.ja.head<3>() * e.force;
      internal_torque[a] += e.row.ja.tail<3>() * e.force;
    }
    if (e.row.body_b != ground_body) {
      const auto b = static_cast<std::size_t>(e.row.body_b);
      internal_force[b] += e.row.jb.head<3>() * e.force;
      internal_torque[b] += e.row.jb.tail<3>() * e.force;
    }
  };
  // Dissipated work by the trapezoidal rule on the element's coordinate, consistent with the
  // trapezoidal work of velocity Verlet.
  auto account = [&](const ElementEvaluation& e, ElementHistory& h) {
    if (advance_history) {
      damping_work -= 0.5 * (h.damping_force + e.damping_force) * (e.coordinate - h.coordinate);
    }
    h.coordinate = e.coordinate;
    h.damping_force = e.damping_force;
  };
  spring_elastic = limit_elastic = buffer_elastic = 0.0;
  engaged.clear();
  spring_evaluations.resize(springs.size());
  auto engage = [&](ElementKind kind, std::size_t index, const JacobianRow& row, double stiffness,
                    double damping) {
    if (stiffness > 0.0 || damping > 0.0) {
      engaged.push_back({kind, static_cast<int>(index), row, stiffness, damping});
    }
  };
  for (std::size_t i = 0; i < springs.size(); ++i) {
    const ElementEvaluation e = detail::evaluate_spring(springs[i], bodies, velocities);
    if (!(e.coordinate > 0.0) || !std::isfinite(e.force)) {
      blow_up(fmt::format("spring-damper {} collapsed to zero length or has a non-finite force", i),
              {ElementKind::spring, static_cast<int>(i), description.springs[i].name, 0.0});
    }
    apply(e);
    spring_evaluations[i] = e;
    account(e, spring_history[i]);
    spring_elastic += e.energy;
    engage(ElementKind::spring, i, e.row, springs[i].stiffness, springs[i].damping);
  }
  for (std::size_t i = 0; i < rotational_springs.size(); ++i) {
    const detail::JointModel& j = joints[static_cast<std::size_t>(rotational_springs[i].joint)];
    const ElementEvaluation e = detail::evaluate_rotational_spring(
        rotational_springs[i], j, detail::joint_pose(j, bodies), velocities);
    apply(e);
    account(e, rotational_history[i]);
    spring_elastic += e.energy;
    engage(ElementKind::rotational_spring, i, e.row, rotational_springs[i].stiffness,
           rotational_springs[i].damping);
  }
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const detail::JointModel& j = joints[static_cast<std::size_t>(limits[i].joint)];
    const ElementEvaluation e =
        detail::evaluate_limit(limits[i], j, detail::joint_pose(j, bodies), velocities);
    apply(e);
    account(e, limit_history[i]);
    limit_elastic += e.energy;
    const JointLimit& l = limits[i].limit;
    if (e.coordinate > l.upper || e.coordinate < l.lower) {
      engage(ElementKind::joint_limit, i, e.row, l.stiffness, l.damping);
    }
  }
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const detail::JointModel& j = joints[static_cast<std::size_t>(buffers[i].joint)];
    double crushed = 0.0;
    const ElementEvaluation e =
        detail::evaluate_buffer(buffers[i], j, detail::joint_pose(j, bodies), velocities, crushed);
    apply(e);
    crush_work += crushed;
    buffer_elastic += e.energy;
    // Tangent stiffness now: elastic while loaded and not crushing, plus the hard stop.
    const HoneycombBufferResponse& r = buffers[i].last;
    const double tangent =
        (r.elastic_compression > 0.0 && r.crushing_stage < 0
             ? buffers[i].parameters.elastic_stiffness
             : 0.0) +
        (r.hard_stop_force > 0.0 ? buffers[i].parameters.hard_stop_stiffness : 0.0);
    engage(ElementKind::buffer, i, e.row, tangent, 0.0);
  }
}

double MultibodySystem::Impl::mechanical_energy() const { return energy().mechanical(); }

MultibodyEnergy MultibodySystem::Impl::energy() const {
  MultibodyEnergy e;
  const Vector3 g = to_eigen(description.gravity);
  for (const RigidBodyState& b : bodies) {
    e.translational_kinetic += b.translational_kinetic_energy();
    e.rotational_kinetic += b.rotational_kinetic_energy();
    e.gravitational_potential -= b.mass * g.dot(b.position);
  }
  e.spring_elastic = spring_elastic;
  e.limit_elastic = limit_elastic;
  e.buffer_elastic = buffer_elastic;
  e.buffer_crush_work = crush_work;
  e.damping_work = damping_work;
  e.external_work = external_work;
  e.initial_mechanical = initial_mechanical;
  return e;
}

double MultibodySystem::Impl::inverse_mass_product(const JacobianRow& x,
                                                   const JacobianRow& y) const {
  double sum = 0.0;
  auto part = [&](int bx, const Vector6& jx, int by, const Vector6& jy) {
    if (bx == ground_body || bx != by) return;
    const RigidBodyState& body = bodies[static_cast<std::size_t>(bx)];
    sum += jx.head<3>().dot(jy.head<3>()) / body.mass +
           jx.tail<3>().dot(body.inverse_inertia_world() * jy.tail<3>());
  };
  part(x.body_a, x.ja, y.body_a, y.ja);
  part(x.body_a, x.ja, y.body_b, y.jb);
  part(x.body_b, x.jb, y.body_a, y.ja);
  part(x.body_b, x.jb, y.body_b, y.jb);
  return sum;
}

const std::string& MultibodySystem::Impl::element_name(ElementKind kind, int index) const {
  static const std::string none;
  const auto i = static_cast<std::size_t>(index);
  switch (kind) {
    case ElementKind::spring:
      return description.springs[i].name;
    case ElementKind::rotational_spring:
      return description.rotational_springs[i].name;
    case ElementKind::joint_limit:
      return description.joints[static_cast<std::size_t>(limits[i].joint)].name;
    case ElementKind::buffer:
      return description.buffers[i].name;
    case ElementKind::joint:
      return description.joints[i].name;
    case ElementKind::body:
      return description.bodies[i].name;
    case ElementKind::none:
      break;
  }
  return none;
}

// Diagnoses name a joint limit by its joint's index.
ElementDiagnosis MultibodySystem::Impl::diagnose(const ElementEntry& e,
                                                 double stable_time_step) const {
  const int index = e.kind == ElementKind::joint_limit
                        ? limits[static_cast<std::size_t>(e.index)].joint
                        : e.index;
  return {e.kind, index, element_name(e.kind, e.index), stable_time_step};
}

double MultibodySystem::Impl::constrained_inverse_mass(const JacobianRow& row) const {
  // w = j M^-1 j^T - (G M^-1 j^T)^T A^+ (G M^-1 j^T): the inverse mass the element's coordinate
  // feels with the joints in place (the joints make it heavier, never lighter).
  const double free = inverse_mass_product(row, row);
  if (rows.empty()) return free;
  Eigen::VectorXd coupling(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    coupling[static_cast<Eigen::Index>(r)] = inverse_mass_product(rows[r], row);
  }
  const double constrained = free - coupling.dot(solver.solve(coupling));
  if (!std::isfinite(constrained)) return free;
  return constrained > 1e-12 * free ? constrained : 0.0;  // 0: the joints lock this coordinate
}

std::vector<ElementEntry> MultibodySystem::Impl::stiffest_elements() const {
  std::vector<ElementEntry> out;
  const std::vector<Vector6> u = current_velocities();
  for (std::size_t i = 0; i < springs.size(); ++i) {
    out.push_back({ElementKind::spring, static_cast<int>(i),
                   detail::evaluate_spring(springs[i], bodies, u).row, springs[i].stiffness,
                   springs[i].damping});
  }
  for (std::size_t i = 0; i < rotational_springs.size(); ++i) {
    const detail::JointModel& j = joints[static_cast<std::size_t>(rotational_springs[i].joint)];
    out.push_back({ElementKind::rotational_spring, static_cast<int>(i),
                   detail::angle_row(j, detail::joint_pose(j, bodies)),
                   rotational_springs[i].stiffness, rotational_springs[i].damping});
  }
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const detail::JointModel& j = joints[static_cast<std::size_t>(limits[i].joint)];
    const detail::JointPose pose = detail::joint_pose(j, bodies);
    out.push_back(
        {ElementKind::joint_limit, static_cast<int>(i),
         j.type == JointType::revolute ? detail::angle_row(j, pose) : detail::slide_row(j, pose),
         limits[i].limit.stiffness, limits[i].limit.damping});
  }
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const detail::JointModel& j = joints[static_cast<std::size_t>(buffers[i].joint)];
    // The stiffest state: fully crushed, solid honeycomb and hard stop in parallel.
    out.push_back(
        {ElementKind::buffer, static_cast<int>(i),
         detail::slide_row(j, detail::joint_pose(j, bodies)),
         buffers[i].parameters.elastic_stiffness + buffers[i].parameters.hard_stop_stiffness, 0.0});
  }
  return out;
}

StableTimeStepEstimate MultibodySystem::Impl::stable_estimate() const {
  StableTimeStepEstimate out;
  out.time_step = std::numeric_limits<double>::infinity();
  out.coupled_time_step = std::numeric_limits<double>::infinity();
  const std::vector<ElementEntry> elements = stiffest_elements();
  for (const ElementEntry& e : elements) {
    const double h = element_time_step(constrained_inverse_mass(e.row), e.stiffness, e.damping);
    const ElementDiagnosis d = diagnose(e, h);
    out.elements.push_back(d);
    if (h < out.time_step) {
      out.time_step = h;
      out.limiting = d;
    }
  }
  // Coupled estimate: omega_max^2 = largest eigenvalue of K^1/2 W K^1/2 with W the elements'
  // constrained inverse-mass matrix, W_ij = j_i M^-1 j_j - b_i^T A^+ b_j.
  std::vector<std::size_t> stiff;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (elements[i].stiffness > 0.0) stiff.push_back(i);
  }
  if (!stiff.empty()) {
    const auto n = static_cast<Eigen::Index>(stiff.size());
    const auto m = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd coupling(m, n);
    for (Eigen::Index c = 0; c < n; ++c) {
      for (Eigen::Index r = 0; r < m; ++r) {
        coupling(r, c) = inverse_mass_product(rows[static_cast<std::size_t>(r)],
                                              elements[stiff[static_cast<std::size_t>(c)]].row);
      }
    }
    Eigen::MatrixXd w(n, n);
    for (Eigen::Index a = 0; a < n; ++a) {
      const Eigen::VectorXd projected = m > 0 ? solver.solve(coupling.col(a)) : Eigen::VectorXd();
      for (Eigen::Index b = 0; b < n; ++b) {
        w(a, b) = inverse_mass_product(elements[stiff[static_cast<std::size_t>(a)]].row,
                                       elements[stiff[static_cast<std::size_t>(b)]].row);
        if (m > 0) w(a, b) -= coupling.col(b).dot(projected);
      }
    }
    w = 0.5 * (w + w.transpose());
    Eigen::VectorXd root_k(n);
    for (Eigen::Index a = 0; a < n; ++a) {
      root_k[a] = std::sqrt(elements[stiff[static_cast<std::size_t>(a)]].stiffness);
    }
    const Eigen::MatrixXd system_matrix = root_k.asDiagonal() * w * root_k.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(system_matrix);
    if (eigen.info() == Eigen::Success && eigen.eigenvalues()[n - 1] > 0.0) {
      out.coupled_time_step = 2.0 / std::sqrt(eigen.eigenvalues()[n - 1]);
      if (out.coupled_time_step < out.time_step) {
        Eigen::Index share = 0;
        eigen.eigenvectors().col(n - 1).cwiseAbs().maxCoeff(&share);
        const ElementEntry& e = elements[stiff[static_cast<std::size_t>(share)]];
        out.time_step = out.coupled_time_step;
        out.limiting = diagnose(e, out.coupled_time_step);
      }
    }
  }
  return out;
}

void MultibodySystem::Impl::check_engaged_elements() {
  const double h = settings.time_step;
  for (const ElementEntry& e : engaged) {
    // Cheap test first: the free inverse mass is the larger one, so its step is the smaller.
    if (h <= element_time_step(inverse_mass_product(e.row, e.row), e.stiffness, e.damping))
      continue;
    const double stable =
        element_time_step(constrained_inverse_mass(e.row), e.stiffness, e.damping);
    if (h > stable) {
      const ElementDiagnosis d = diagnose(e, stable);
      blow_up(
          fmt::format("the time step exceeds the stable step {:.4g} s of engaged {} {} "
                      "'{}' (stiffness {:.4g}, damping {:.4g})",
                      stable, element_kind_name(d.kind), d.index, d.name, e.stiffness, e.damping),
          d);
    }
  }
}

void MultibodySystem::Impl::blow_up(const std::string& what, ElementDiagnosis blame) const {
  const double h = settings.time_step;
  StableTimeStepEstimate estimate;
  try {
    estimate = stable_estimate();
  } catch (const std::exception&) {
    estimate.time_step = std::numeric_limits<double>::quiet_NaN();
  }
  if (blame.kind == ElementKind::none && estimate.limiting.kind != ElementKind::none &&
      estimate.time_step < h) {
    blame = estimate.limiting;
  }
  // The body with the largest kinetic energy, as a pointer for the user.
  int fastest = -1;
  double largest = -1.0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double k =
        bodies[b].translational_kinetic_energy() + bodies[b].rotational_kinetic_energy();
    if (!(k <= largest)) {
      largest = k;
      fastest = static_cast<int>(b);
    }
  }
  std::string culprit;
  if (blame.kind != ElementKind::none) {
    culprit = fmt::format("; blamed on {} {} '{}'", element_kind_name(blame.kind), blame.index,
                          blame.name);
    if (blame.stable_time_step > 0.0) {
      culprit += fmt::format(" (its stable step estimate {:.4g} s)", blame.stable_time_step);
    }
  } else {
    culprit = "; no element's stable step estimate is below the step: check the external loads";
  }
  const std::string body_note =
      fastest >= 0 ? fmt::format("; most energetic body {} '{}'", fastest,
                                 description.bodies[static_cast<std::size_t>(fastest)].name)
                   : std::string();
  const std::string message = fmt::format(
      "multibody blow-up at step {} (t = {:.6g} s, dt = {:.4g} s): {}{}{}; stable time step "
      "estimate {:.4g} s",
      steps, time, h, what, culprit, body_note, estimate.time_step);
  BlowUpDiagnosis diagnosis;
  diagnosis.what = what;
  diagnosis.particle = -1;  // no particle: the body and element are named in the message
  diagnosis.step = steps;
  diagnosis.time = time;
  diagnosis.time_step = h;
  diagnosis.stable_time_step = estimate.time_step;
  diagnosis.contact_time_step = blame.stable_time_step;
  throw MultibodyBlowUpError(message, diagnosis, blame);
}

void MultibodySystem::Impl::begin_step() {
  if (in_step)
    throw std::logic_error("MultibodySystem::begin_step called twice without finish_step");
  const double h = settings.time_step;
  const std::size_t n = bodies.size();
  start_position.resize(n);
  start_velocity.resize(n);
  start_momentum.resize(n);
  start_orientation.resize(n);
  half_velocity.resize(n);
  half_momentum.resize(n);
  step_external_force = external_force;
  step_external_torque = external_torque;
  for (std::size_t b = 0; b < n; ++b) {
    RigidBodyState& body = bodies[b];
    start_position[b] = body.position;
    start_velocity[b] = body.velocity;
    start_momentum[b] = body.angular_momentum_world();
    start_orientation[b] = body.orientation;
  }
  // Half kick with the forces at t_n.
  std::vector<Vector3> kicked_velocity(n), kicked_momentum(n);
  for (std::size_t b = 0; b < n; ++b) {
    kicked_velocity[b] =
        start_velocity[b] + (0.5 * h / bodies[b].mass) * (internal_force[b] + external_force[b]);
    kicked_momentum[b] = start_momentum[b] + 0.5 * h * (internal_torque[b] + external_torque[b]);
  }
  // Position projection (SHAKE): constraint impulses along G_n such that the drifted state
  // satisfies every constraint. Newton-like iteration with the fixed matrix h A_n.
  Eigen::VectorXd& impulse = projection_impulse;
  const auto m = static_cast<Eigen::Index>(rows.size());
  if (impulse.size() != m) impulse = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd residual(m);
  bool converged = false;
  int iteration = 0;
  for (;; ++iteration) {
    half_velocity = kicked_velocity;
    half_momentum = kicked_momentum;
    apply_impulse(rows, impulse, half_velocity, half_momentum);
    for (std::size_t b = 0; b < n; ++b) {
      RigidBodyState& body = bodies[b];
      body.position = start_position[b] + h * half_velocity[b];
      body.orientation = start_orientation[b];
      body.rotation = start_orientation[b].toRotationMatrix();
      body.set_angular_momentum_world(half_momentum[b]);
      detail::free_rotation(body.orientation, body.angular_momentum_body,
                            body.inverse_principal_inertia, h);
      body.orientation.normalize();
      body.refresh_rotation();
    }
    if (m == 0) {
      converged = true;
      break;
    }
    evaluate_rows(trial_rows);
    double worst = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      residual[i] = trial_rows[static_cast<std::size_t>(i)].residual;
      worst = std::max(worst, std::abs(residual[i]));
    }
    if (!std::isfinite(worst)) break;
    if (worst <= settings.constraint_tolerance) {
      converged = true;
      break;
    }
    if (iteration >= settings.max_projection_iterations) break;
    impulse -= solver.solve(residual) / h;
  }
  last_iterations = iteration;
  if (!converged) {
    Eigen::Index worst_row = 0;
    if (m > 0) residual.cwiseAbs().maxCoeff(&worst_row);
    const int joint = m > 0 ? trial_rows[static_cast<std::size_t>(worst_row)].joint : -1;
    ElementDiagnosis blame{
        ElementKind::joint, joint,
        joint >= 0 ? description.joints[static_cast<std::size_t>(joint)].name : "", 0.0};
    blow_up(fmt::format("position projection did not converge in {} iterations (largest "
                        "residual {:.3g} in joint {})",
                        settings.max_projection_iterations,
                        m > 0 ? std::abs(residual[worst_row]) : 0.0, joint),
            blame);
  }
  update_revolute_angles();
  // Velocities for velocity-dependent forces and for callers during the step: linear
  // extrapolation from the start and the half step (second order).
  predicted_velocity.resize(n);
  for (std::size_t b = 0; b < n; ++b) {
    RigidBodyState& body = bodies[b];
    body.velocity = 2.0 * half_velocity[b] - start_velocity[b];
    body.set_angular_momentum_world(2.0 * half_momentum[b] - start_momentum[b]);
    predicted_velocity[b] << body.velocity, body.angular_velocity_world();
  }
  in_step = true;
}

void MultibodySystem::Impl::finish_step() {
  if (!in_step) throw std::logic_error("MultibodySystem::finish_step called without begin_step");
  const double h = settings.time_step;
  const std::size_t n = bodies.size();
  previous_spring_evaluations = spring_evaluations;
  evaluate_forces(predicted_velocity, true);
  for (std::size_t b = 0; b < n; ++b) {
    RigidBodyState& body = bodies[b];
    body.velocity =
        half_velocity[b] + (0.5 * h / body.mass) * (internal_force[b] + external_force[b]);
    body.set_angular_momentum_world(half_momentum[b] +
                                    0.5 * h * (internal_torque[b] + external_torque[b]));
  }
  // The rows at the new configuration; those of the step's start kept for joint_reaction().
  std::swap(step_start_rows, rows);
  std::swap(rows, trial_rows);
  if (!rows.empty()) {
    solver.factorize(rows, bodies, settings.redundancy_tolerance);
    step_position_impulse = projection_impulse;
    step_velocity_impulse = -project_velocities();  // the velocity stage applies -G^T nu
  }
  has_reaction = true;
  // Work of external loads (trapezoidal on the step's displacement and rotation) and the absolute
  // work of gravity and external loads, for the blow-up criterion.
  const Vector3 g = to_eigen(description.gravity);
  for (std::size_t b = 0; b < n; ++b) {
    const Vector3 dx = bodies[b].position - start_position[b];
    const Eigen::AngleAxisd turn(bodies[b].orientation * start_orientation[b].conjugate());
    const Vector3 dtheta = turn.angle() * turn.axis();
    const double w = 0.5 * (step_external_force[b] + external_force[b]).dot(dx) +
                     0.5 * (step_external_torque[b] + external_torque[b]).dot(dtheta);
    external_work += w;
    work_in_play += std::abs(w) + std::abs(bodies[b].mass * g.dot(dx));
  }
  in_step = false;
  time += h;
  ++steps;
  check_state();
  if (settings.check_element_time_steps) check_engaged_elements();
}

void MultibodySystem::Impl::check_state() {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const RigidBodyState& body = bodies[b];
    if (!all_finite(body.position) || !all_finite(body.velocity) ||
        !all_finite(body.angular_momentum_body) || !body.orientation.coeffs().allFinite()) {
      blow_up(fmt::format("non-finite state of body {} '{}'", b, description.bodies[b].name),
              {ElementKind::none, -1, "", 0.0});
    }
  }
  const MultibodyEnergy e = energy();
  const double error = std::abs(e.balance_error());
  const double in_play = initial_energy_in_play + work_in_play + energy_floor;
  if (!std::isfinite(error) || error > settings.blow_up_energy_factor * in_play) {
    blow_up(fmt::format("energy balance error {:.3g} J exceeds {:g} times the energy in play "
                        "({:.3g} J)",
                        error, settings.blow_up_energy_factor, in_play),
            {ElementKind::none, -1, "", 0.0});
  }
}

// ---------------------------------------------------------------------------------------------

MultibodySystem::MultibodySystem(const MultibodyDescription& description,
                                 const MultibodySettings& settings)
    : impl_(std::make_unique<Impl>(description, settings)) {}
MultibodySystem::~MultibodySystem() = default;
MultibodySystem::MultibodySystem(MultibodySystem&&) noexcept = default;
MultibodySystem& MultibodySystem::operator=(MultibodySystem&&) noexcept = default;

void MultibodySystem::step() {
  impl_->begin_step();
  impl_->finish_step();
}

void MultibodySystem::advance(std::int64_t steps) {
  for (std::int64_t i = 0; i < steps; ++i) step();
}

void MultibodySystem::begin_step() { impl_->begin_step(); }
void MultibodySystem::finish_step() { impl_->finish_step(); }
bool MultibodySystem::in_step() const { return impl_->in_step; }

namespace {
std::size_t checked_body(int body, std::size_t count) {
  if (body < 0 || static_cast<std::size_t>(body) >= count) {
    throw std::out_of_range(fmt::format("multibody: body index {} out of range (0..{})", body,
                                        static_cast<long long>(count) - 1));
  }
  return static_cast<std::size_t>(body);
}
}  // namespace

void MultibodySystem::clear_external_loads() {
  for (auto& f : impl_->external_force) f.setZero();
  for (auto& t : impl_->external_torque) t.setZero();
}

void MultibodySystem::set_external_load(int body, Vec3 force, Vec3 torque) {
  const std::size_t b = checked_body(body, impl_->bodies.size());
  impl_->external_force[b] = to_eigen(force);
  impl_->external_torque[b] = to_eigen(torque);
}

void MultibodySystem::add_external_force(int body, Vec3 force, Vec3 world_point) {
  const std::size_t b = checked_body(body, impl_->bodies.size());
  const Vector3 f = to_eigen(force);
  impl_->external_force[b] += f;
  impl_->external_torque[b] += (to_eigen(world_point) - impl_->bodies[b].position).cross(f);
}

void MultibodySystem::add_external_torque(int body, Vec3 torque) {
  const std::size_t b = checked_body(body, impl_->bodies.size());
  impl_->external_torque[b] += to_eigen(torque);
}

double MultibodySystem::time() const { return impl_->time; }
std::int64_t MultibodySystem::step_count() const { return impl_->steps; }
double MultibodySystem::time_step() const { return impl_->settings.time_step; }
std::size_t MultibodySystem::body_count() const { return impl_->bodies.size(); }

BodyState MultibodySystem::body_state(int body) const {
  const RigidBodyState& s = impl_->bodies[checked_body(body, impl_->bodies.size())];
  BodyState out;
  out.position = to_vec3(s.position);
  const Eigen::Quaterniond q = (s.orientation * s.body_from_principal.conjugate()).normalized();
  out.orientation = {q.w(), q.x(), q.y(), q.z()};
  out.velocity = to_vec3(s.velocity);
  out.angular_velocity = to_vec3(s.angular_velocity_world());
  out.velocity_is_predicted = impl_->in_step;
  return out;
}

Vec3 MultibodySystem::world_point(int body, Vec3 body_point) const {
  const RigidBodyState& s = impl_->bodies[checked_body(body, impl_->bodies.size())];
  const Matrix3 world_from_body = s.rotation * s.body_from_principal.conjugate().toRotationMatrix();
  return to_vec3(s.position + world_from_body * to_eigen(body_point));
}

Vec3 MultibodySystem::point_velocity(int body, Vec3 world_point) const {
  const RigidBodyState& s = impl_->bodies[checked_body(body, impl_->bodies.size())];
  return to_vec3(s.velocity + s.angular_velocity_world().cross(to_eigen(world_point) - s.position));
}

double MultibodySystem::joint_coordinate(int joint) const {
  if (joint < 0 || static_cast<std::size_t>(joint) >= impl_->joints.size()) {
    throw std::out_of_range(fmt::format("multibody: joint index {} out of range", joint));
  }
  const detail::JointModel& j = impl_->joints[static_cast<std::size_t>(joint)];
  const detail::JointPose pose = detail::joint_pose(j, impl_->bodies);
  switch (j.type) {
    case JointType::revolute:
      return j.angle;
    case JointType::prismatic:
      return detail::prismatic_slide(pose);
    case JointType::distance:
      return (pose.point_b - pose.point_a).norm();
    default:
      return 0.0;
  }
}

BufferOutput MultibodySystem::buffer_output(int buffer) const {
  if (buffer < 0 || static_cast<std::size_t>(buffer) >= impl_->buffers.size()) {
    throw std::out_of_range(fmt::format("multibody: buffer index {} out of range", buffer));
  }
  const detail::BufferModel& b = impl_->buffers[static_cast<std::size_t>(buffer)];
  BufferOutput out;
  out.stroke = b.last_stroke;
  out.stroke_rate = b.last_stroke_rate;
  out.force = b.last.force;
  out.honeycomb_force = b.last.honeycomb_force;
  out.hard_stop_force = b.last.hard_stop_force;
  out.elastic_compression = b.last.elastic_compression;
  out.crushed = b.state.crushed;
  out.absorbed_energy = b.state.crush_work;
  out.elastic_energy = b.last.elastic_energy;
  return out;
}

JointReaction MultibodySystem::joint_reaction(int joint) const {
  if (joint < 0 || static_cast<std::size_t>(joint) >= impl_->joints.size()) {
    throw std::out_of_range(fmt::format("multibody: joint index {} out of range", joint));
  }
  if (impl_->in_step) {
    throw std::logic_error("MultibodySystem::joint_reaction called between begin_step and finish_step");
  }
  const Impl& m = *impl_;
  const detail::JointModel& j = m.joints[static_cast<std::size_t>(joint)];
  const detail::JointPose end = detail::joint_pose(j, m.bodies);
  JointReaction out;
  out.point_a = to_vec3(end.point_a);
  out.point_b = to_vec3(end.point_b);
  if (!m.has_reaction) return out;
  // Each stage's generalized force on the two bodies, J^T impulse per row.
  struct Stage {
    Vector3 fa = Vector3::Zero(), ta = Vector3::Zero(), fb = Vector3::Zero(), tb = Vector3::Zero();
  };
  auto stage = [&](const std::vector<ConstraintRow>& rows, const Eigen::VectorXd& impulse) {
    Stage st;
    for (int r = j.first_row; r < j.first_row + j.row_count(); ++r) {
      const ConstraintRow& row = rows[static_cast<std::size_t>(r)];
      const double mu = impulse[r];
      st.fa += row.ja.head<3>() * mu;
      st.ta += row.ja.tail<3>() * mu;
      st.fb += row.jb.head<3>() * mu;
      st.tb += row.jb.tail<3>() * mu;
    }
    return st;
  };
  const Stage start = stage(m.step_start_rows, m.step_position_impulse);
  const Stage finish = stage(m.rows, m.step_velocity_impulse);
  // The joint's arms at the step's start (the bodies' poses saved by begin_step).
  auto start_arm = [&](int body, const Vector3& local) -> Vector3 {
    if (body == ground_body) return local;
    return m.start_orientation[static_cast<std::size_t>(body)].toRotationMatrix() * local;
  };
  const Vector3 arm_a0 = start_arm(j.body_a, j.local_point_a);
  const Vector3 arm_b0 = start_arm(j.body_b, j.local_point_b);
  const double inv_h = 1.0 / m.settings.time_step;
  out.force_on_a = to_vec3((start.fa + finish.fa) * inv_h);
  out.torque_on_a = to_vec3((start.ta + finish.ta) * inv_h);
  out.force_on_b = to_vec3((start.fb + finish.fb) * inv_h);
  out.torque_on_b = to_vec3((start.tb + finish.tb) * inv_h);
  // Moment about the joint point P of a force f with torque T about the centre C:
  // T + (C - P) x f = T - arm x f (arm = P - C; for ground arm = P and T about the origin), each
  // stage about the point where it acted.
  out.moment_on_a = to_vec3((start.ta - arm_a0.cross(start.fa) + finish.ta - end.arm_a.cross(finish.fa)) * inv_h);
  out.moment_on_b = to_vec3((start.tb - arm_b0.cross(start.fb) + finish.tb - end.arm_b.cross(finish.fb)) * inv_h);
  return out;
}

SpringOutput MultibodySystem::spring_output(int spring) const {
  if (spring < 0 || static_cast<std::size_t>(spring) >= impl_->springs.size()) {
    throw std::out_of_range(fmt::format("multibody: spring index {} out of range", spring));
  }
  const std::size_t i = static_cast<std::size_t>(spring);
  const ElementEvaluation& e = impl_->spring_evaluations[i];
  const detail::SpringModel& m = impl_->springs[i];
  const detail::BodyPose a = detail::body_pose(impl_->bodies, m.body_a);
  const detail::BodyPose b = detail::body_pose(impl_->bodies, m.body_b);
  SpringOutput out;
  out.length = e.coordinate;
  out.rate = e.rate;
  out.tension = -e.force;  // the generalized force conjugate to the length is minus the tension
  out.force_on_a = to_vec3(e.row.ja.head<3>() * e.force);
  out.force_on_b = to_vec3(e.row.jb.head<3>() * e.force);
  const ElementEvaluation& p = impl_->previous_spring_evaluations[i];
  out.mean_force_on_a = to_vec3(0.5 * (p.row.ja.head<3>() * p.force + e.row.ja.head<3>() * e.force));
  out.mean_force_on_b = to_vec3(0.5 * (p.row.jb.head<3>() * p.force + e.row.jb.head<3>() * e.force));
  out.point_a = to_vec3(a.position + a.rotation * m.local_a);
  out.point_b = to_vec3(b.position + b.rotation * m.local_b);
  return out;
}

MultibodyEnergy MultibodySystem::energy() const { return impl_->energy(); }

double MultibodySystem::position_violation() const {
  std::vector<ConstraintRow> r(impl_->rows.size());
  impl_->evaluate_rows(r);
  double worst = 0.0;
  for (const ConstraintRow& row : r) worst = std::max(worst, std::abs(row.residual));
  return worst;
}

double MultibodySystem::velocity_violation() const {
  std::vector<ConstraintRow> r(impl_->rows.size());
  impl_->evaluate_rows(r);
  const std::vector<Vector6> u = impl_->current_velocities();
  double worst = 0.0;
  for (const ConstraintRow& row : r) worst = std::max(worst, std::abs(detail::row_rate(row, u)));
  return worst;
}

int MultibodySystem::constraint_count() const { return static_cast<int>(impl_->rows.size()); }
int MultibodySystem::constraint_rank() const { return impl_->solver.rank(); }
int MultibodySystem::last_projection_iterations() const { return impl_->last_iterations; }
StableTimeStepEstimate MultibodySystem::stable_time_step_estimate() const {
  return impl_->stable_estimate();
}
const MultibodyDescription& MultibodySystem::description() const { return impl_->description; }

}  // namespace touchdown::mbd

#include "touchdown/coupling/flexible_structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "touchdown/errors.hpp"
#include "touchdown/fem/constraints.hpp"
#include "touchdown/fem/static_solver.hpp"
#include "touchdown/fem/stress_recovery.hpp"

namespace touchdown::coupling {
namespace {

Eigen::Vector3d to_eigen(Vec3 v) { return {v.x, v.y, v.z}; }
Vec3 from_eigen(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::size_t idx(fem::Index i) { return static_cast<std::size_t>(i); }

}  // namespace

FlexibleStructure::FlexibleStructure(FlexibleStructureDescription description, const BodyPose& pose,
                                     Vec3 gravity, double time_step)
    : description_(std::move(description)), dt_(time_step), gravity_(gravity) {
  const std::string key = fmt::format("coupling.structures (\"{}\")", description_.name);
  if (!(time_step > 0.0) || !std::isfinite(time_step)) {
    throw InvalidSceneError(fmt::format("{}: time step {} must be positive", key, time_step));
  }
  const fem::FemModel& world = description_.model;
  try {
    world.validate();
  } catch (const InvalidSceneError& e) {
    throw InvalidSceneError(fmt::format("{}.model: {}", key, e.what()));
  }
  const std::size_t n = world.nodes.size();
  if (n == 0) throw InvalidSceneError(fmt::format("{}.model has no nodes", key));
  if (description_.attached_nodes.empty()) {
    throw InvalidSceneError(fmt::format(
        "{}.attached_nodes is empty: a structure carried by a body must be held to it somewhere",
        key));
  }
  attached_.assign(n, false);
  for (std::size_t k = 0; k < description_.attached_nodes.size(); ++k) {
    const fem::Index a = description_.attached_nodes[k];
    if (a < 0 || idx(a) >= n) {
      throw InvalidSceneError(fmt::format("{}.attached_nodes[{}] = {} names no node (there are {})",
                                          key, k, a, n));
    }
    attached_[idx(a)] = true;
  }

  // The model in the body frame: X_i = R^T (x_i - x_b).
  body_model_ = world;
  const Eigen::Vector3d xb = to_eigen(pose.position);
  for (std::size_t i = 0; i < n; ++i) body_model_.nodes[i] = pose.rotation.transpose() * (world.nodes[i] - xb);
  stiffness_ = fem::assemble_stiffness(body_model_);
  mass_ = Eigen::VectorXd(fem::assemble_mass(body_model_, fem::MassKind::lumped).diagonal());

  fem::Constraints constraints(body_model_.dof_count());
  for (fem::Index a : description_.attached_nodes) constraints.clamp(a);
  const fem::DofPartition partition = fem::DofPartition::build(constraints);
  free_dofs_ = partition.free_dofs;
  free_index_ = partition.global_to_free;
  for (std::size_t i = 0; i < n; ++i) {
    const fem::Index node = static_cast<fem::Index>(i);
    const double m = mass_(fem::dof_index(node, 0));
    if (attached_[i]) {
      attached_mass_ += m;
      continue;
    }
    // Lumped translational mass must be isotropic (R^T M R = M); every free DOF needs inertia.
    for (int c = 0; c < 6; ++c) {
      const double mc = mass_(fem::dof_index(node, c));
      if (!(mc > 0.0)) {
        throw InvalidSceneError(fmt::format(
            "{}: node {} (free) has no lumped mass in DOF {} (a node of no element, or of "
            "zero density)",
            key, i, c));
      }
    }
    // Isotropic to round-off: a rotated beam's lumped mass T^T (m I) T differs from m I by a few
    // ulps; 1e-12 relative lets that through and refuses any genuinely anisotropic lumping.
    const double anisotropy_tolerance = 1e-12 * m;
    if (std::abs(mass_(fem::dof_index(node, 1)) - m) > anisotropy_tolerance ||
        std::abs(mass_(fem::dof_index(node, 2)) - m) > anisotropy_tolerance) {
      throw InvalidSceneError(fmt::format("{}: node {} has an anisotropic lumped mass", key, i));
    }
    free_mass_ += m;
  }

  // Rayleigh damping C = alpha M + beta K on the free DOFs, and the effective matrix of the
  // trapezoidal rule K_ff + 2/dt C_ff + 4/dt^2 M_ff.
  const double alpha = description_.mass_damping, beta = description_.stiffness_damping;
  if (!(alpha >= 0.0) || !(beta >= 0.0) || !std::isfinite(alpha) || !std::isfinite(beta)) {
    throw InvalidSceneError(fmt::format("{}: mass_damping {} and stiffness_damping {} must be "
                                        ">= 0",
                                        key, alpha, beta));
  }
  free_stiffness_ = fem::restrict_matrix(stiffness_, partition);
  free_mass_vector_.resize(partition.free_count());
  for (fem::Index f = 0; f < partition.free_count(); ++f) free_mass_vector_(f) = mass_(free_dofs_[idx(f)]);
  has_damping_ = alpha > 0.0 || beta > 0.0;
  damping_ = beta * free_stiffness_;
  for (fem::Index f = 0; f < partition.free_count(); ++f) damping_.coeffRef(f, f) += alpha * free_mass_vector_(f);
  fem::SparseMatrix effective = free_stiffness_;
  if (has_damping_) effective += (2.0 / dt_) * damping_;
  const double c = 4.0 / (dt_ * dt_);
  for (fem::Index f = 0; f < partition.free_count(); ++f) {
    effective.coeffRef(f, f) += c * free_mass_vector_(f);
  }
  solver_ = std::make_unique<Eigen::SimplicialLDLT<fem::SparseMatrix>>(effective);
  if (solver_->info() != Eigen::Success) {
    throw InvalidSceneError(fmt::format("{}: the effective matrix K + 4/dt^2 M could not be "
                                        "factorised",
                                        key));
  }

  const auto nf = static_cast<Eigen::Index>(free_dofs_.size());
  u_ = Eigen::VectorXd::Zero(nf);
  v_ = u_;
  a_ = u_;
  elastic_ = Eigen::VectorXd::Zero(body_model_.dof_count());
  zero_forces_.assign(n, Vec3{});
  start_inertial_load_ = u_;
  pose_ = pose;
  update_nodes(pose);
}

Vec3 FlexibleStructure::rigid_position(const BodyPose& pose, std::size_t node) const {
  return pose.position + from_eigen(pose.rotation * body_model_.nodes[node]);
}

namespace {
// The 3 components (translation: first = 0, rotation: first = 3) of a node's free DOFs.
Eigen::Vector3d part(const Eigen::VectorXd& free, const std::vector<fem::Index>& free_index,
                     std::size_t node, int first) {
  Eigen::Vector3d r;
  for (int c = 0; c < 3; ++c) {
    r(c) = free(free_index[6 * node + static_cast<std::size_t>(first + c)]);
  }
  return r;
}
}  // namespace

void FlexibleStructure::update_nodes(const BodyPose& pose) {
  const std::size_t n = body_model_.nodes.size();
  position_.resize(n);
  velocity_.resize(n);
  angular_velocity_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d local = body_model_.nodes[i];
    Eigen::Vector3d rate = Eigen::Vector3d::Zero();
    Eigen::Vector3d spin = Eigen::Vector3d::Zero();
    const auto e = static_cast<Eigen::Index>(6 * i);
    if (attached_[i]) {
      elastic_.segment<6>(e).setZero();
    } else {
      const Eigen::Vector3d d = part(u_, free_index_, i, 0);
      elastic_.segment<3>(e) = d;
      elastic_.segment<3>(e + 3) = part(u_, free_index_, i, 3);
      local += d;
      rate = part(v_, free_index_, i, 0);
      spin = part(v_, free_index_, i, 3);
    }
    const Vec3 arm = from_eigen(pose.rotation * local);
    position_[i] = pose.position + arm;
    velocity_[i] = pose.velocity + cross(pose.angular_velocity, arm) + from_eigen(pose.rotation * rate);
    angular_velocity_[i] = pose.angular_velocity + from_eigen(pose.rotation * spin);
  }
}

Eigen::VectorXd FlexibleStructure::load(const BodyPose& pose, Vec3 acceleration,
                                        Vec3 angular_acceleration,
                                        const std::vector<Vec3>& f) const {
  // Body frame: R^T f_i + m (R^T (g - a_b)) - m (alpha x X + omega x (omega x X)) on the
  // translations, -m_r alpha (+ R^T M_i, the nodal moments if given) on the rotations.
  const Eigen::Matrix3d rt = pose.rotation.transpose();
  const std::size_t n = attached_.size();
  const bool moments = f.size() == 2 * n;
  const Eigen::Vector3d relative_gravity = rt * to_eigen(gravity_ - acceleration);
  const Eigen::Vector3d omega = rt * to_eigen(pose.angular_velocity);
  const Eigen::Vector3d alpha = rt * to_eigen(angular_acceleration);
  Eigen::VectorXd q(static_cast<Eigen::Index>(free_dofs_.size()));
  for (std::size_t i = 0; i < attached_.size(); ++i) {
    if (attached_[i]) continue;
    const Eigen::Vector3d& x = body_model_.nodes[i];
    const double m = mass_(static_cast<Eigen::Index>(6 * i));
    const Eigen::Vector3d t = rt * to_eigen(f[i]) + m * relative_gravity -
                              m * (alpha.cross(x) + omega.cross(omega.cross(x)));
    const Eigen::Vector3d moment = moments ? Eigen::Vector3d(rt * to_eigen(f[n + i]))
                                           : Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c) {
      q(free_index_[6 * i + static_cast<std::size_t>(c)]) = t(c);
      q(free_index_[6 * i + static_cast<std::size_t>(3 + c)]) =
          -mass_(static_cast<Eigen::Index>(6 * i) + 3 + c) * alpha(c) + moment(c);
    }
  }
  return q;
}

Eigen::VectorXd FlexibleStructure::history() const {
  // M (4/dt^2 (u_n + dt v_n) + a_n) + C (2/dt u_n + v_n): the known part of the trapezoidal
  // step's right-hand side.
  const double c = 4.0 / (dt_ * dt_);
  Eigen::VectorXd h = free_mass_vector_.cwiseProduct(c * (u_ + dt_ * v_) + a_);
  if (has_damping_) h += damping_ * ((2.0 / dt_) * u_ + v_);
  return h;
}

BodyLoad FlexibleStructure::momentum_pair(const BodyPose& pose, const Eigen::VectorXd& rate) const {
  // (sum m R r_i, sum m (R X_i) x (R r_i) + R sum m_r r_rot): momentum (or its rate) of the
  // relative motion and its moment about the body's centre.
  BodyLoad out;
  Eigen::Vector3d rotary = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < attached_.size(); ++i) {
    if (attached_[i]) continue;
    const double m = mass_(static_cast<Eigen::Index>(6 * i));
    const Vec3 p = from_eigen(pose.rotation * (m * part(rate, free_index_, i, 0)));
    out.force += p;
    out.torque += cross(from_eigen(pose.rotation * body_model_.nodes[i]), p);
    const Eigen::Vector3d r = part(rate, free_index_, i, 3);
    for (int c = 0; c < 3; ++c) rotary(c) += mass_(static_cast<Eigen::Index>(6 * i) + 3 + c) * r(c);
  }
  out.torque += from_eigen(pose.rotation * rotary);
  return out;
}

BodyLoad FlexibleStructure::restart(const BodyPose& pose, Vec3 acceleration,
                                    Vec3 angular_acceleration, const std::vector<Vec3>& f) {
  Eigen::VectorXd q = load(pose, acceleration, angular_acceleration, f);
  // The implicit exchange's estimate of the soil's force at this state (the last step's load).
  if (has_correction_) q += contact_correction_;
  Eigen::VectorXd internal = free_stiffness_ * u_;
  if (has_damping_) internal += damping_ * v_;
  a_ = (q - internal).cwiseQuotient(free_mass_vector_);
  const BodyLoad rate = momentum_pair(pose, a_);
  start_reaction_ = {-1.0 * rate.force, -1.0 * rate.torque};
  start_inertial_load_ = load(pose, acceleration, angular_acceleration, zero_forces_);
  pose_ = pose;
  update_nodes(pose);
  return start_reaction_;
}

void FlexibleStructure::predict(const BodyPose& end_pose, Vec3 acceleration,
                                Vec3 angular_acceleration, const std::vector<Vec3>& node_forces,
                                std::vector<Vec3>& positions, std::vector<Vec3>& velocities) {
  // A trial trapezoidal step with the given (start) loads: bounded for every mode, however far
  // beyond the step's resolution (the Taylor predictor u + dt v + dt^2/2 a would amplify a mode
  // of frequency omega by (omega dt)^2 / 2, and the plate's highest modes have omega dt ~ 1e3).
  const double c = 4.0 / (dt_ * dt_);
  Eigen::VectorXd rhs = load(end_pose, acceleration, angular_acceleration, node_forces) + history();
  if (has_correction_) rhs += contact_correction_;
  // Implicit exchange: f(d) ~ f_n - K_c (d - d_n - dt v_n) (normal spring and damper of the
  // contacts, the trapezoidal velocity v_{n+1} - v_n = 2/dt (d - d_n - dt v_n)).
  if (!low_rank_.empty()) rhs += apply_contact_matrix(u_ + dt_ * v_);
  const Eigen::VectorXd u = solve(rhs);
  trial_u_ = u;
  const Eigen::VectorXd v = v_ + (0.5 * dt_) * (a_ + c * (u - u_ - dt_ * v_) - a_);
  const std::size_t n = body_model_.nodes.size();
  positions.resize(n);
  velocities.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d local = body_model_.nodes[i];
    Eigen::Vector3d rate = Eigen::Vector3d::Zero();
    if (!attached_[i]) {
      local += part(u, free_index_, i, 0);
      rate = part(v, free_index_, i, 0);
    }
    const Vec3 arm = from_eigen(end_pose.rotation * local);
    positions[i] = end_pose.position + arm;
    velocities[i] = end_pose.velocity + cross(end_pose.angular_velocity, arm) +
                    from_eigen(end_pose.rotation * rate);
  }
}

BodyLoad FlexibleStructure::step(const BodyPose& pose, Vec3 acceleration, Vec3 angular_acceleration,
                                 const std::vector<Vec3>& f, bool long_step_loads) {
  const double c = 4.0 / (dt_ * dt_);
  const Vec3 start_momentum = momentum_pair(pose_, v_).force;
  const Vec3 start_moment = momentum_pair(pose_, v_).torque;
  Eigen::VectorXd rhs = load(pose, acceleration, angular_acceleration, f) + history();
  // Implicit exchange: the soil's force was computed at the trial step; about it,
  // f(d) ~ f - K_c (d - d_trial), and what the linearisation adds is carried to the next restart.
  // Multi-rate: the end load 2/k sum - F_start was made against the soil's start force; the
  // start load here also held the carried correction (restart()), so take it off the end load:
  // the trapezoidal rule then sees F_start + F_end = 2 F_mean, the soil's impulse. Left in, the
  // correction acts with weight h/2 although the soil's trapezoids give the start point dt/2:
  // k times over, a loop that grew without bound at k = 4 on the lander's dishes (section 7).
  if (long_step_loads && has_correction_) rhs -= contact_correction_;
  const bool implicit = !low_rank_.empty() && trial_u_.size() == u_.size();
  if (implicit) rhs += apply_contact_matrix(trial_u_);
  const Eigen::VectorXd u = solve(rhs);
  has_correction_ = implicit;
  if (implicit) contact_correction_ = -apply_contact_matrix(u - trial_u_);
  trial_u_.resize(0);  // a reference for one step only
  if (has_damping_) {
    // Dissipated by C over the step: dt v_avg^T C v_avg with v_avg = (u - u_n)/dt (exact for the
    // trapezoidal rule's energy balance).
    const Eigen::VectorXd du = u - u_;
    damping_work_ += du.dot(damping_ * du) / dt_;
  }
  const Eigen::VectorXd a = c * (u - u_ - dt_ * v_) - a_;
  // Work of the frame's inertial loads (and gravity) on the relative motion: the trapezoidal
  // rule's exact energy increment for that part of the load.
  frame_work_ += 0.5 * (u - u_).dot(start_inertial_load_ +
                                    load(pose, acceleration, angular_acceleration, zero_forces_));
  v_ += (0.5 * dt_) * (a_ + a);
  a_ = a;
  u_ = u;
  pose_ = pose;
  update_nodes(pose);
  const BodyLoad end = momentum_pair(pose, v_);
  BodyLoad out;
  out.force = (-1.0 / dt_) * (end.force - start_momentum);
  out.torque = (-1.0 / dt_) * (end.torque - start_moment);
  return out;
}

const Eigen::Matrix<double, Eigen::Dynamic, 3>& FlexibleStructure::compliance_columns(std::size_t node) {
  // Columns of K_eff^-1 for the node's three translations (K_eff is constant: computed once).
  Eigen::Matrix<double, Eigen::Dynamic, 3>& z = compliance_cache_[node];
  if (z.rows() == 0) {
    const auto nf = static_cast<Eigen::Index>(free_dofs_.size());
    z.resize(nf, 3);
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(nf);
      e(free_index_[6 * node + static_cast<std::size_t>(c)]) = 1.0;
      z.col(c) = solver_->solve(e);
    }
    ++cached_nodes_;
  }
  return z;
}

void FlexibleStructure::set_contact_linearisation(const BodyPose& pose,
                                                  const std::vector<ContactLinearisation>& contacts) {
  const std::string key = fmt::format("coupling.structures (\"{}\")", description_.name);
  low_rank_.clear();
  if (compliance_cache_.size() != attached_.size()) compliance_cache_.resize(attached_.size());
  const Eigen::Matrix3d rt = pose.rotation.transpose();
  std::vector<std::vector<std::pair<std::size_t, Eigen::Vector3d>>> node_parts;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const ContactLinearisation& c = contacts[k];
    if (!(c.stiffness >= 0.0) || !std::isfinite(c.stiffness)) {
      throw InvalidSceneError(fmt::format("{}: contact linearisation {} has stiffness {} (must be "
                                          "finite and >= 0)",
                                          key, k, c.stiffness));
    }
    for (std::size_t j = 0; j < 3; ++j) {
      if (c.nodes[j] < 0 || idx(c.nodes[j]) >= attached_.size()) {
        throw InvalidSceneError(fmt::format("{}: contact linearisation {} names node {} (there "
                                            "are {})",
                                            key, k, c.nodes[j], attached_.size()));
      }
    }
    const Eigen::Vector3d n = rt * to_eigen(c.normal);
    const double length = n.norm();
    if (c.stiffness == 0.0 || !(length > 0.0)) continue;
    const double scale = std::sqrt(c.stiffness) / length;
    std::vector<std::pair<std::size_t, Eigen::Vector3d>> parts;
    LowRankColumn column;
    for (std::size_t j = 0; j < 3; ++j) {
      const std::size_t node = idx(c.nodes[j]);
      if (attached_[node] || c.weights[j] == 0.0) continue;  // a held node does not move
      const Eigen::Vector3d w = (scale * c.weights[j]) * n;
      parts.emplace_back(node, w);
      for (std::size_t d = 0; d < 3; ++d) {
        column.entries.emplace_back(free_index_[6 * node + d], w(static_cast<Eigen::Index>(d)));
      }
    }
    if (column.entries.empty()) continue;
    low_rank_.push_back(std::move(column));
    node_parts.push_back(std::move(parts));
  }
  const auto r = static_cast<Eigen::Index>(low_rank_.size());
  if (r == 0) return;
  // Z = K_eff^-1 W from the cached columns, and the capacitance I + W^T Z (SPD).
  const auto nf = static_cast<Eigen::Index>(free_dofs_.size());
  low_rank_solution_.setZero(nf, r);
  for (Eigen::Index a = 0; a < r; ++a) {
    for (const auto& [node, w] : node_parts[static_cast<std::size_t>(a)]) {
      low_rank_solution_.col(a) += compliance_columns(node) * w;
    }
  }
  Eigen::MatrixXd capacitance = Eigen::MatrixXd::Identity(r, r);
  for (Eigen::Index a = 0; a < r; ++a) {
    for (const auto& [i, w] : low_rank_[static_cast<std::size_t>(a)].entries) {
      capacitance.row(a) += w * low_rank_solution_.row(i);
    }
  }
  capacitance_.compute(capacitance);
}

Eigen::VectorXd FlexibleStructure::apply_contact_matrix(const Eigen::VectorXd& x) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(x.size());
  for (const LowRankColumn& c : low_rank_) {
    double y = 0.0;
    for (const auto& [i, w] : c.entries) y += w * x(i);
    for (const auto& [i, w] : c.entries) out(i) += w * y;
  }
  return out;
}

Eigen::VectorXd FlexibleStructure::solve(const Eigen::VectorXd& rhs) const {
  // Woodbury: (A + W W^T)^-1 b = x - Z (I + W^T Z)^-1 W^T x with x = A^-1 b, Z = A^-1 W.
  Eigen::VectorXd x = solver_->solve(rhs);
  if (low_rank_.empty()) return x;
  Eigen::VectorXd y(static_cast<Eigen::Index>(low_rank_.size()));
  for (std::size_t a = 0; a < low_rank_.size(); ++a) {
    double s = 0.0;
    for (const auto& [i, w] : low_rank_[a].entries) s += w * x(i);
    y(static_cast<Eigen::Index>(a)) = s;
  }
  x -= low_rank_solution_ * capacitance_.solve(y);
  return x;
}

Vec3 FlexibleStructure::relative_momentum(const BodyPose& pose) const {
  return momentum_pair(pose, v_).force;
}

double FlexibleStructure::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t k = 0; k < free_dofs_.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    e += 0.5 * mass_(static_cast<Eigen::Index>(free_dofs_[k])) * v_(kk) * v_(kk);
  }
  return e;
}

double FlexibleStructure::strain_energy() const { return 0.5 * elastic_.dot(stiffness_ * elastic_); }

std::vector<double> FlexibleStructure::element_von_mises() const {
  std::vector<double> out;
  out.reserve(body_model_.shells.size() + body_model_.beams.size());
  for (std::size_t e = 0; e < body_model_.shells.size(); ++e) {
    const fem::ShellElementStress s = fem::shell_element_stress(body_model_, static_cast<fem::Index>(e), elastic_);
    out.push_back(std::max(s.von_mises_top, s.von_mises_bottom));
  }
  for (std::size_t e = 0; e < body_model_.beams.size(); ++e) {
    const fem::BeamElementStress s = fem::beam_element_stress(body_model_, static_cast<fem::Index>(e), elastic_);
    out.push_back(std::max(s.von_mises[0], s.von_mises[1]));
  }
  return out;
}

StructureStableStep FlexibleStructure::explicit_time_step() const {
  // Central differences with lumped mass are stable for dt < 2 / omega_max, and omega_max of the
  // assembly is bounded by the largest element's (Irons' element eigenvalue bound).
  StructureStableStep out;
  out.time_step = std::numeric_limits<double>::infinity();
  const auto consider = [&](double lambda, fem::Index e, bool shell) {
    if (!(lambda > 0.0)) return;
    const double dt = 2.0 / std::sqrt(lambda);
    if (dt < out.time_step) out = {dt, e, shell};
  };
  for (std::size_t e = 0; e < body_model_.shells.size(); ++e) {
    const fem::ShellElement& el = body_model_.shells[e];
    const auto nodes = body_model_.shell_nodes(el);
    const fem::ShellSection& section = body_model_.shell_sections[idx(el.section)];
    const fem::Matrix18 k = fem::shell_global_stiffness(nodes, section);
    const fem::Matrix18 m = fem::shell_global_mass(nodes, section, fem::MassKind::lumped);
    Eigen::GeneralizedSelfAdjointEigenSolver<fem::Matrix18> eig(k, m, Eigen::EigenvaluesOnly);
    consider(eig.eigenvalues().maxCoeff(), static_cast<fem::Index>(e), true);
  }
  for (std::size_t e = 0; e < body_model_.beams.size(); ++e) {
    const fem::BeamElement& el = body_model_.beams[e];
    const fem::Matrix12 k = fem::beam_global_stiffness(body_model_, el);
    const fem::Matrix12 m = fem::beam_global_mass(body_model_, el, fem::MassKind::lumped);
    Eigen::GeneralizedSelfAdjointEigenSolver<fem::Matrix12> eig(k, m, Eigen::EigenvaluesOnly);
    consider(eig.eigenvalues().maxCoeff(), static_cast<fem::Index>(e), false);
  }
  return out;
}

StructureMassProperties structure_mass_properties(const FlexibleStructureDescription& description,
                                                  Vec3 centre) {
  StructureMassProperties p;
  const fem::FemModel& model = description.model;
  const Eigen::VectorXd mass = fem::assemble_mass(model, fem::MassKind::lumped).diagonal();
  std::vector<bool> attached(model.nodes.size(), false);
  for (fem::Index a : description.attached_nodes) {
    if (a >= 0 && idx(a) < attached.size()) attached[idx(a)] = true;
  }
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const double m = mass(fem::dof_index(static_cast<fem::Index>(i), 0));
    if (attached[i]) {
      p.attached_mass += m;
      continue;
    }
    p.free_mass += m;
    const Eigen::Vector3d r = model.nodes[i] - to_eigen(centre);
    first += m * model.nodes[i];
    inertia += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  if (p.free_mass > 0.0) p.free_centre = from_eigen(first / p.free_mass);
  p.free_inertia_about_centre = {inertia(0, 0), inertia(1, 1), inertia(2, 2),
                                 inertia(0, 1), inertia(0, 2), inertia(1, 2)};
  return p;
}

}  // namespace touchdown::coupling

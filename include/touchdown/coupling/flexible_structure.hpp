#pragma once
/// \file
/// A finite-element structure carried by a rigid body of the multibody system (a footpad dish on
/// its footpad body), advanced with the body in the coupled loop (docs/theory/coupling.md,
/// "Flexible structures").
///
/// Formulation (floating frame of reference, the body's frame; docs/theory/coupling.md section 6):
/// - the carrying body's mass and inertia include the whole structure as if it were rigid (as the
///   lander builder sets them) and the body receives the soil's forces on the structure's mesh as
///   on a rigid mesh; the structure adds small elastic displacements d (3 translations and 3
///   rotations per node) in the body frame, zero at the attached nodes (held to the body in all six
///   DOFs); a node is at x_b + R (X_i + d_i);
/// - in the body frame, per free node: m_i d''_i + (K d)_i = R^T f_i - m_i R^T (a_b - g)
///   - m_i (alpha x X_i + omega x (omega x X_i)) (the soil's force, and the inertial loads of the
///   body's translation, angular acceleration and spin; Coriolis 2 omega x d' neglected), K the
///   model's stiffness in body axes;
/// - one-way in inertia: the relative motion's momentum S = sum m_i R d'_i does not load the body
///   back (the inertia coupling of the floating frame is neglected). An explicit exchange of it
///   (-dS/dt on the body) was tried and is unstable: the trapezoidal rule leaves the unresolved
///   plate modes' accelerations undamped at the Nyquist frequency, and the body, the soil and the
///   plate close a loop around them (docs/theory/coupling.md). So the linear momentum of soil and
///   bodies balances to round-off with S outside it (reported: relative_momentum()), and the
///   energy ledger books the work the frame's inertial loads do on the relative motion
///   (frame_work()), the energy that the neglected coupling would have taken from the body;
/// - lumped mass and the trapezoidal rule (Newmark 1/4, 1/2, the paper's Eq. 8): the effective
///   matrix K + 4/dt^2 M is the same at every step, factorised once. Implicit: unconditionally
///   stable, so the structure's own explicit step (explicit_time_step(), reported) does not limit
///   the DEM step. The acceleration at the start of each step is re-evaluated from the equations
///   with the loads at that instant ("restart"), so a step may use different loads at its start
///   and end (the multi-rate option); the energy identity of the rule holds step by step;
/// - the body's acceleration in the inertial loads is the last one known (the step's first kick);
/// - implicit exchange (optional, set_contact_linearisation(); on by default in the coupled loop):
///   the soil's contacts on the mesh enter the step's matrix as their linearised normal law,
///   f(d) ~ f_ref - K_c (d - d_ref), K_c = sum_c k_c (L (x) n)(L (x) n)^T with
///   k_c = S_n + 2/dt gamma_n (Hertz tangent and damping coefficient; area coordinates L of the
///   contact point, normal n): the final step about the trial step the soil saw, the trial step
///   about d_n + dt v_n. K_eff stays factorised once; K_c (rank = contacts) is added by the
///   Woodbury identity on cached columns of K_eff^-1 (docs/theory/coupling.md, section 6,
///   "Implicit exchange").

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "touchdown/core/vec3.hpp"
#include "touchdown/coupling/contact_loads.hpp"
#include "touchdown/fem/fem_model.hpp"
#include "touchdown/mbd/multibody_description.hpp"

namespace touchdown::coupling {

struct FlexibleStructureDescription {
  std::string name;
  int body = 0;  ///< index into the multibody description's bodies
  /// Nodes at their world positions in the initial configuration (the body's initial pose),
  /// shells and beams with their sections. Undeformed there.
  fem::FemModel model;
  /// Nodes held to the body in all six DOFs (at least one). The body's mass and inertia must
  /// include the whole structure's (the floating frame carries the rigid motion).
  std::vector<fem::Index> attached_nodes;
  /// Index into the coupled simulation's BodyMesh list of the contact mesh whose vertices follow
  /// this structure (-1: none). The mesh must be on the same body.
  int mesh = -1;
  /// Node of each vertex of that mesh (same size as its vertices). The mesh's triangles must be
  /// shell elements of the model (the soil's forces reach their nodes by Eqs. 19-20).
  std::vector<fem::Index> vertex_nodes;
  /// Rayleigh damping of the elastic motion, C = mass_damping M + stiffness_damping K (1/s and s;
  /// zeta(omega) = mass_damping / (2 omega) + stiffness_damping omega / 2). Default: none.
  double mass_damping = 0.0;
  double stiffness_damping = 0.0;
};

/// Pose of the carrying body (centre of mass, world; orientation body -> world).
struct BodyPose {
  Vec3 position;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 velocity;
  Vec3 angular_velocity;
};

/// One soil contact on the structure's mesh, linearised along its normal for the implicit exchange:
/// the force on the wall changes by -stiffness n n^T times the displacement of the contact point
/// sum_j weights_j d(node_j).
struct ContactLinearisation {
  std::array<fem::Index, 3> nodes{};  ///< structure nodes of the contact's triangle
  std::array<double, 3> weights{};    ///< area coordinates of the contact point (sum 1)
  Vec3 normal;                        ///< unit, world (sign irrelevant)
  double stiffness = 0.0;             ///< N/m, S_n + 2/dt gamma_n (>= 0)
};

/// The element that limits the explicit (central-difference) step of the structure.
struct StructureStableStep {
  double time_step = 0.0;  ///< s, 2 / omega_max over the elements (lumped element mass)
  fem::Index element = -1;
  bool is_shell = true;
};

class FlexibleStructure {
 public:
  /// `pose`: the body's initial pose; `time_step`: the structure's step. Throws
  /// InvalidSceneError naming the structure and the node or element for bad input.
  FlexibleStructure(FlexibleStructureDescription description, const BodyPose& pose,
                    Vec3 gravity, double time_step);

  const FlexibleStructureDescription& description() const { return description_; }
  double time_step() const { return dt_; }
  double free_mass() const { return free_mass_; }
  double attached_mass() const { return attached_mass_; }

  /// Nodal loads `node_forces` here and in predict() and step(): world forces, N, one per node
  /// (attached nodes' entries ignored), optionally followed by one world moment per node, N m
  /// (2 x node_count() entries: the beams' end moments of a strut's soil contacts, capsule_loads.hpp).
  ///
  /// Re-evaluates the accelerations at the current state from the equations of motion with the
  /// nodal forces `node_forces` (world, N, one per node; attached nodes' entries ignored), the
  /// body at `pose` with accelerations `acceleration` and `angular_acceleration` (world); returns
  /// the inertia reaction -sum m R d'' (torque about the body's centre) that the one-way coupling
  /// does not apply to the body (a diagnostic).
  BodyLoad restart(const BodyPose& pose, Vec3 acceleration, Vec3 angular_acceleration,
                   const std::vector<Vec3>& node_forces);
  /// Where the nodes will be at the end of the step: a trial trapezoidal step (state unchanged)
  /// with the body at `end_pose` and the loads held at `node_forces` (the start's); positions and
  /// velocities of every node (world). Bounded for every mode, unlike a Taylor predictor; the
  /// final step differs by K_eff^-1 times the change of the loads.
  /// With a contact linearisation set, the trial step is implicit in it (about d_n + dt v_n) and
  /// its displacements are kept as the reference of the next step().
  void predict(const BodyPose& end_pose, Vec3 acceleration, Vec3 angular_acceleration,
               const std::vector<Vec3>& node_forces, std::vector<Vec3>& positions,
               std::vector<Vec3>& velocities);
  /// The implicit exchange: the soil's contacts on the mesh, linearised (normals rotated to the
  /// body frame with `pose`), for the following step() (about the last trial step) and the next
  /// predict() (about d_n + dt v_n). An empty list turns it off until set again. The step's load
  /// then is f - K_c (d - d_ref), and what it adds to the soil's force is carried into the next
  /// restart() (the structure's estimate of the force at its own state). Throws
  /// InvalidSceneError for a node out of range or a negative or non-finite stiffness.
  void set_contact_linearisation(const BodyPose& pose,
                                 const std::vector<ContactLinearisation>& contacts);
  std::size_t linearised_contact_count() const { return low_rank_.size(); }
  /// Nodes whose columns of K_eff^-1 are cached (computed once when first touched).
  std::size_t cached_compliance_nodes() const { return cached_nodes_; }
  /// One trapezoidal step to the body's pose `end_pose` with the nodal forces `node_forces` and
  /// the body's accelerations at the end; returns the step's mean inertia reaction
  /// -(S_{n+1} - S_n)/dt (not applied to the body; a diagnostic).
  ///
  /// `long_step_loads` (multi-rate, docs/theory/coupling.md section 7): the loads are the long
  /// step's reconstructed end loads 2/k sum - F_start; the restart's carried contact correction
  /// (part of this step's start load) is then taken off the end load too, so that the step's
  /// impulse h/2 (start + end) is the soil's own (dt times the trapezoids) and the correction
  /// is not applied k times over (the k = 4 landing's instability). false: the single-rate step.
  BodyLoad step(const BodyPose& end_pose, Vec3 acceleration, Vec3 angular_acceleration,
                const std::vector<Vec3>& node_forces, bool long_step_loads = false);

  /// World positions and velocities of every node at the last restart or step, with the body's
  /// pose then (attached nodes: the body's rigid field).
  const std::vector<Vec3>& node_positions() const { return position_; }
  const std::vector<Vec3>& node_velocities() const { return velocity_; }
  /// World angular velocity of every node: the body's plus the rotated elastic rotation rate.
  const std::vector<Vec3>& node_angular_velocities() const { return angular_velocity_; }
  /// Elastic displacements in the body frame, 6 per node (full DOF vector; attached nodes 0).
  const Eigen::VectorXd& elastic_displacement() const { return elastic_; }
  /// Relative linear momentum S = sum m_i R d'_i of the free nodes with the body at `pose`, kg m/s
  /// (outside the coupled momentum balance: the one-way inertia coupling's defect).
  Vec3 relative_momentum(const BodyPose& pose) const;
  /// Kinetic energy of the relative motion, 1/2 d'^T M d' (translations and rotary), J.
  double kinetic_energy() const;
  double strain_energy() const;  ///< J, 1/2 d^T K d
  double mechanical_energy() const { return kinetic_energy() + strain_energy(); }
  /// Energy dissipated by the Rayleigh damping so far, J (>= 0).
  double damping_work() const { return damping_work_; }
  /// Work done on the relative motion by the frame's inertial loads and gravity,
  /// -m R^T (a_b - g) - m (alpha x X + omega x (omega x X)) (trapezoidal, exact for the rule), J.
  double frame_work() const { return frame_work_; }
  /// Von Mises stress per element (shells: the larger of the two surfaces at the centroid; beams:
  /// the larger end fibre value), in element order of the model (shells then beams), Pa.
  std::vector<double> element_von_mises() const;
  /// The explicit step this structure would need (not used: it is integrated implicitly).
  StructureStableStep explicit_time_step() const;
  /// The model with its nodes in the body frame (X_i), for stress recovery or static solutions.
  const fem::FemModel& body_frame_model() const { return body_model_; }
  const fem::SparseMatrix& stiffness() const { return stiffness_; }
  const std::vector<fem::Index>& free_dofs() const { return free_dofs_; }
  /// Lumped mass per DOF (full vector).
  const Eigen::VectorXd& lumped_mass() const { return mass_; }
  std::size_t node_count() const { return position_.size(); }
  bool is_attached(std::size_t node) const { return attached_[node]; }
  /// World position of node `node` if the structure were rigid at `pose`.
  Vec3 rigid_position(const BodyPose& pose, std::size_t node) const;

 private:
  Eigen::VectorXd load(const BodyPose& pose, Vec3 acceleration, Vec3 angular_acceleration,
                       const std::vector<Vec3>& node_forces) const;
  BodyLoad momentum_pair(const BodyPose& pose, const Eigen::VectorXd& rate) const;
  void update_nodes(const BodyPose& pose);

  FlexibleStructureDescription description_;
  fem::FemModel body_model_;
  fem::SparseMatrix stiffness_;
  Eigen::VectorXd mass_;  // lumped, per DOF
  std::vector<bool> attached_;
  std::vector<fem::Index> free_dofs_;
  std::vector<fem::Index> free_index_;  // global DOF -> free number or -1
  std::unique_ptr<Eigen::SimplicialLDLT<fem::SparseMatrix>> solver_;  // not movable itself
  double dt_ = 0.0;
  Vec3 gravity_;
  double free_mass_ = 0.0, attached_mass_ = 0.0;
  // State on the free DOFs (body frame): displacement, velocity, acceleration.
  Eigen::VectorXd u_, v_, a_;
  Eigen::VectorXd elastic_;  // full-size displacement (attached DOFs 0)
  BodyLoad start_reaction_;  // of the last restart
  BodyPose pose_;            // of the body at the state
  Eigen::VectorXd start_inertial_load_;
  std::vector<Vec3> zero_forces_;
  double frame_work_ = 0.0;
  double damping_work_ = 0.0;
  bool has_damping_ = false;
  fem::SparseMatrix free_stiffness_, damping_;  // free-free
  Eigen::VectorXd free_mass_vector_;
  Eigen::VectorXd history() const;
  std::vector<Vec3> position_, velocity_, angular_velocity_;
  // Implicit exchange: K_c = W W^T with W's columns sqrt(k_c) (L (x) n) on the free translation
  // DOFs (at most 9 entries each); Z = K_eff^-1 W; capacitance I + W^T Z (Cholesky).
  struct LowRankColumn {
    std::vector<std::pair<Eigen::Index, double>> entries;
  };
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;  // (K_eff + K_c)^-1 rhs
  Eigen::VectorXd apply_contact_matrix(const Eigen::VectorXd& x) const;  // K_c x
  const Eigen::Matrix<double, Eigen::Dynamic, 3>& compliance_columns(std::size_t node);
  std::vector<LowRankColumn> low_rank_;
  Eigen::MatrixXd low_rank_solution_;  // Z
  Eigen::LLT<Eigen::MatrixXd> capacitance_;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>> compliance_cache_;  // per node
  std::size_t cached_nodes_ = 0;
  Eigen::VectorXd trial_u_;             // the last trial step's displacements
  Eigen::VectorXd contact_correction_;  // -K_c (d - d_trial) of the last step, body frame
  bool has_correction_ = false;
};

/// The structure's lumped mass (kg): free and attached nodes, and the free nodes' centre and
/// inertia about `centre` (world axes at the initial configuration), for checking that the
/// carrying body's mass includes the structure.
struct StructureMassProperties {
  double free_mass = 0.0;
  double attached_mass = 0.0;
  Vec3 free_centre;  ///< centre of mass of the free nodes, m
  mbd::InertiaTensor free_inertia_about_centre;
};
StructureMassProperties structure_mass_properties(const FlexibleStructureDescription& description,
                                                  Vec3 centre);

}  // namespace touchdown::coupling

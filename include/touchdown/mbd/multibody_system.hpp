#pragma once
/// \file
/// The multibody solver of the double-precision reference (implemented in reference_cpu/mbd/,
/// library touchdown_mbd).
///
/// Formulation (docs/theory/multibody.md): absolute coordinates (centre of mass, unit quaternion,
/// angular momentum per body), joints as holonomic constraints, advanced by RATTLE: a half kick,
/// a drift that integrates each body's free rotation exactly in three principal-axis rotations
/// (symmetric splitting), a nonlinear position projection (SHAKE) with constraint impulses, a half
/// kick with the new forces and a velocity projection. Closed loops and redundant constraints are
/// handled by a rank-revealing (pivoted) LDLT of the constraint matrix G M^-1 G^T. Force elements
/// (spring-dampers, joint-limit stops, honeycomb buffers) and external loads are explicit, so the
/// stiffest element sets the stable step (stable_time_step_estimate()); a run whose energy balance
/// blows up stops with a MultibodyBlowUpError naming the element.
///
/// Coupling: begin_step() moves the bodies to t + dt; the caller then reads poses and (predicted)
/// velocities, computes contact loads at the new configuration, sets them with set_external_load()
/// or add_external_force(), and calls finish_step(). External loads are held until changed.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "touchdown/core/vec3.hpp"
#include "touchdown/mbd/multibody_description.hpp"
#include "touchdown/mbd/multibody_errors.hpp"

namespace touchdown::mbd {

struct MultibodySettings {
  double time_step = 0.0;  ///< s, > 0
  /// Position projection stops when every constraint residual is below this: m for point
  /// constraints, dimensionless (about rad) for orientation constraints.
  double constraint_tolerance = 1.0e-11;
  int max_projection_iterations = 50;
  /// A constraint whose pivot in the Jacobi-scaled constraint matrix is below this fraction of the
  /// largest is treated as redundant (closed loops with more equations than freedoms).
  double redundancy_tolerance = 1.0e-9;
  /// The run stops when the energy-balance error exceeds this multiple of all the energy that has
  /// been in play (initial kinetic and stored energy plus the absolute work of gravity and external
  /// loads). A stable run near the stability limit has errors of order 1 / (1 - (omega dt / 2)^2);
  /// 1e3 trips only above omega dt = 1.999 (docs/theory/multibody.md).
  double blow_up_energy_factor = 1.0e3;
  /// Every step, each element that presents stiffness now (a spring; a limit stop or hard stop in
  /// contact; a buffer loading or unloading elastically) is checked against its own stable step
  /// 2/omega (with the joints' effect on its effective mass); a step above it stops the run at
  /// once, naming the element. Off only to demonstrate the instability itself.
  bool check_element_time_steps = true;
};

/// Pose and velocity of a body. Between begin_step() and finish_step() the velocities are the
/// second-order prediction used for velocity-dependent forces (velocity_is_predicted = true).
struct BodyState {
  Vec3 position;           ///< centre of mass, world, m
  Quaternion orientation;  ///< body -> world (the body frame of the description)
  Vec3 velocity;           ///< m/s
  Vec3 angular_velocity;   ///< world frame, rad/s
  bool velocity_is_predicted = false;
};

/// Energies (J) now and cumulative works since the start (J).
struct MultibodyEnergy {
  double translational_kinetic = 0.0;
  double rotational_kinetic = 0.0;
  double gravitational_potential = 0.0;  ///< -sum m g . x
  double spring_elastic = 0.0;           ///< spring-dampers and rotational spring-dampers
  double limit_elastic = 0.0;            ///< joint-limit stops
  double buffer_elastic = 0.0;           ///< honeycomb elastic compression and hard stops
  double buffer_crush_work = 0.0;        ///< plastic work absorbed by the honeycomb (>= 0)
  double damping_work = 0.0;             ///< dissipated by dampers and limit-stop damping
  double external_work = 0.0;            ///< done ON the system by external loads
  double initial_mechanical = 0.0;       ///< mechanical() at the start

  double kinetic() const { return translational_kinetic + rotational_kinetic; }
  double mechanical() const {
    return kinetic() + gravitational_potential + spring_elastic + limit_elastic + buffer_elastic;
  }
  /// mechanical + absorbed - external - initial: zero up to the integrator's error.
  double balance_error() const {
    return mechanical() + buffer_crush_work + damping_work - external_work - initial_mechanical;
  }
};

/// The outputs of one honeycomb buffer.
struct BufferOutput {
  double stroke = 0.0;               ///< m, compression (negative: slack)
  double stroke_rate = 0.0;          ///< m/s, compression rate used for the last force
  double force = 0.0;                ///< N, honeycomb + hard stop
  double honeycomb_force = 0.0;      ///< N
  double hard_stop_force = 0.0;      ///< N
  double elastic_compression = 0.0;  ///< m
  std::vector<double> crushed;       ///< m, per stage
  double absorbed_energy = 0.0;      ///< J, cumulative crush (plastic) work
  double elastic_energy = 0.0;       ///< J, stored now
};

/// What a load cell in a joint reads: the constraint reaction (the Lagrange multipliers' force)
/// on each of the joint's two bodies, world frame, as the mean over the last step (see
/// MultibodySystem::joint_reaction for which multipliers and why). It is the constraint part
/// only: a force element acting on the joint's coordinate (a honeycomb buffer in a prismatic
/// joint, a joint-limit stop, a rotational spring-damper) is reported by its own output
/// (buffer_output(); the rotational ones are pure torques about the axis). Newton's third law
/// holds for the forces: force_on_a = -force_on_b (each constraint row's linear parts are
/// opposite); the torques about the bodies' own centres differ by the arm.
struct JointReaction {
  Vec3 force_on_a;   ///< N, on body_a (ground: on the ground frame)
  Vec3 torque_on_a;  ///< N m, about body_a's centre of mass (ground: about the world origin)
  Vec3 force_on_b;   ///< N
  Vec3 torque_on_b;  ///< N m, about body_b's centre of mass (ground: about the world origin)
  Vec3 point_a;      ///< world, m: the joint's point on body_a now
  Vec3 point_b;      ///< world, m: the joint's point on body_b now (= point_a up to the
                     ///< position tolerance except for distance joints)
  Vec3 moment_on_a;  ///< N m, the reaction's moment on body_a about point_a
  Vec3 moment_on_b;  ///< N m, the reaction's moment on body_b about point_b
};

/// What a translational spring-damper does: now (the forces applied at the last force evaluation:
/// the end of the last step, or construction; the damping part with the second-order predicted
/// velocities the integrator used), and as the mean over the last step (the mean of its forces at
/// the step's start and end, which the step's two half kicks apply: the same footing as
/// JointReaction, so that the two add up in a body's momentum balance).
struct SpringOutput {
  double length = 0.0;   ///< m
  double rate = 0.0;     ///< m/s, d(length)/dt
  double tension = 0.0;  ///< N, stiffness (length - free_length) + damping rate (negative: push)
  Vec3 force_on_a;       ///< N, world, acting at point_a: tension along a -> b
  Vec3 force_on_b;       ///< N, world, acting at point_b: -force_on_a
  Vec3 mean_force_on_a;  ///< N, over the last step (now, before the first step)
  Vec3 mean_force_on_b;  ///< N
  Vec3 point_a, point_b;  ///< world attachment points now, m
};

/// Stable-step estimates for the stiffest state of every element (buffers at the hard stop, limit
/// stops in contact). Per element: 2/omega_e (sqrt(1 + zeta^2) - zeta) with omega_e^2 = k_e w_e,
/// w_e the element's effective inverse mass with the joints in place. Coupled: 2/omega_max of all
/// the elements' stiffnesses together (largest eigenvalue of K^1/2 W K^1/2), which also covers
/// elements acting in parallel.
struct StableTimeStepEstimate {
  double time_step = 0.0;                  ///< s, min(coupled, per element); inf if no element
  double coupled_time_step = 0.0;          ///< s, 2 / omega_max of the undamped element system
  ElementDiagnosis limiting;               ///< the element that sets it (largest mode share)
  std::vector<ElementDiagnosis> elements;  ///< every stiffness- or damping-bearing element
};

class MultibodySystem {
 public:
  /// Validates the description (InvalidSceneError naming the element) and sets up the state.
  /// Initial velocities are projected onto the velocity constraints (least kinetic-energy change).
  MultibodySystem(const MultibodyDescription& description, const MultibodySettings& settings);
  ~MultibodySystem();
  MultibodySystem(MultibodySystem&&) noexcept;
  MultibodySystem& operator=(MultibodySystem&&) noexcept;
  MultibodySystem(const MultibodySystem&) = delete;
  MultibodySystem& operator=(const MultibodySystem&) = delete;

  /// One whole step with the external loads held.
  void step();
  void advance(std::int64_t steps);
  /// First half of a step: bodies at t + dt, velocities predicted. Throws MultibodyBlowUpError if
  /// the position projection does not converge.
  void begin_step();
  /// Second half: forces at t + dt (with the external loads as set now), velocities at t + dt.
  /// Throws MultibodyBlowUpError when the state or the energy balance blows up.
  void finish_step();
  bool in_step() const;

  /// External loads in the world frame, held until changed. `torque` is about the centre of mass.
  void clear_external_loads();
  void set_external_load(int body, Vec3 force, Vec3 torque);
  /// Adds a force acting at a world point (adds the torque about the centre of mass).
  void add_external_force(int body, Vec3 force, Vec3 world_point);
  void add_external_torque(int body, Vec3 torque);

  double time() const;
  std::int64_t step_count() const;
  double time_step() const;
  std::size_t body_count() const;
  BodyState body_state(int body) const;
  /// World position of a point given in the body frame of the description.
  Vec3 world_point(int body, Vec3 body_point) const;
  /// Velocity of the body's material point at a world position.
  Vec3 point_velocity(int body, Vec3 world_point) const;
  /// Revolute: angle (rad, unwrapped); prismatic: slide (m); distance: length (m); spherical and
  /// fixed: 0. Zero at the initial configuration except for distance joints.
  double joint_coordinate(int joint) const;
  BufferOutput buffer_output(int buffer) const;
  /// The constraint reaction of a joint over the last step [t_n, t_n+1]: its constraint impulse
  /// divided by h, from BOTH stages' multipliers, the position stage's (the impulse G_n^T mu_p that
  /// starts the step, on the rows at t_n) and the velocity stage's (G_n+1^T (-nu) that ends it, on
  /// the rows at t_n+1). Why both: each stage's multiplier alone is only a first-order estimate of
  /// the reaction at its end of the step (the velocity stage's lambda_v = -2 nu / h differs from
  /// lambda(t_n+1) by h times the rate of the constraint's curvature term,
  /// docs/theory/multibody.md section 3a; measured: the error halves, not quarters, with h), while
  /// their mean is the impulse the integrator applied: every body's momentum change over the
  /// step is h (mean applied loads + mean reactions) to round-off, and it is a second-order
  /// estimate of the reaction at mid-step t_n + h/2. Zero before the first step. The moments are
  /// each stage's about the joint point where it acted, averaged. In a statically indeterminate
  /// closed loop (constraint_rank() < constraint_count()) the split between the joints of the
  /// loop is the solver's (the leading independent rows carry it), not physical; the sum of the
  /// reactions on a body is. Throws std::out_of_range for a bad index; std::logic_error between
  /// begin_step() and finish_step().
  JointReaction joint_reaction(int joint) const;
  /// Throws std::out_of_range for a bad index.
  SpringOutput spring_output(int spring) const;
  MultibodyEnergy energy() const;
  /// Largest |residual| of the position / velocity constraints now (m or dimensionless; m/s or
  /// rad/s).
  double position_violation() const;
  double velocity_violation() const;
  int constraint_count() const;
  /// Rank of the constraint matrix at the last factorisation (< count for redundant loops).
  int constraint_rank() const;
  /// Projection iterations of the last step.
  int last_projection_iterations() const;
  StableTimeStepEstimate stable_time_step_estimate() const;
  const MultibodyDescription& description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Throws InvalidSceneError naming the first bad element ("multibody.joints[2] 'hinge': ...").
void validate_multibody_description(const MultibodyDescription& description);

}  // namespace touchdown::mbd

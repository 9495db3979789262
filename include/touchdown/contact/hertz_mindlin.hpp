#pragma once
/// \file
/// The Hertz-Mindlin contact law with tangential history, written once for host and device.
///
/// Conventions (docs/theory/dem.md restates them with the derivations):
/// - `normal` points from the centre of particle i towards its partner j (or into the wall).
/// - `relative_velocity` is the velocity of i's material point at the contact minus that of j's.
/// - The returned force acts on i; j receives its negative. Torques from the force lever arms are
///   the caller's (they depend on the geometry); the rolling-resistance torque is returned here.
/// - The approach rate is delta_dot = relative_velocity . normal (positive while approaching).
///
/// Normal:     f_n = (4/3) E* sqrt(R*) delta^(3/2) + gamma_n delta_dot, S_n = 2 E* sqrt(R* delta),
///             gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*); clipped at 0 unless tension is allowed.
/// Tangential: xi is rotated into the current tangent plane (magnitude kept), incremented by
///             v_t dt; F_t = -S_t xi - gamma_t v_t with S_t = 8 G* sqrt(R* delta) and
///             gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*); if |F_t| > mu max(f_n, 0) the force is
///             scaled onto the Coulomb limit and xi is reset to the elongation whose spring force
///             alone equals it, xi = -F_t / S_t. (LAMMPS resets xi = -(F_t + gamma_t v_t) / S_t
///             instead; with S_t and gamma_t growing with the overlap between steps that stored
///             damping part over-compensates the next step's damping and the friction force can
///             point along the slip. Resetting to -F_t / S_t keeps it opposed to the slip while
///             sliding: spring, increment and damping then all point the same way.)
/// Rolling:    optional, by pair.rolling_elastic_plastic (RollingModel):
///             constant_torque: the directional torque -mu_r R* max(f_n,0) w_roll/|w_roll|;
///             elastic_plastic (Ai et al. 2011 type C, LIGGGHTS epsd2 without viscous part): the
///             stored torque M_r (rotated into the tangent plane, magnitude kept) is incremented
///             by -k_r w_roll dt, k_r = 2.25 S_n mu_r^2 R*^2, and capped at mu_r R* f_n; it needs
///             the caller's rolling history (a null history gives no rolling torque).

#include "touchdown/contact/contact_inline.hpp"
#include "touchdown/contact/contact_real.hpp"
#include "touchdown/contact/pair_properties.hpp"
#include "touchdown/core/host_device.hpp"
#include "touchdown/core/vec3.hpp"

namespace touchdown {

/// The kinematics of one contact in the law's scalar type (contact_real.hpp).
template <class Real>
struct ContactKinematicsT {
  RealVec3<Real> normal;                     ///< unit vector from i towards j
  Real overlap = 0;                          ///< delta > 0, m
  Real effective_radius = 0;                 ///< R*, m
  Real effective_mass = 0;                   ///< m*, kg
  RealVec3<Real> relative_velocity;          ///< contact-point velocity of i minus that of j, m/s
  RealVec3<Real> relative_angular_velocity;  ///< w_i - w_j, rad/s (rolling resistance only)
};

template <class Real>
struct ContactResponseT {
  RealVec3<Real> force;             ///< total contact force on i, N
  RealVec3<Real> rolling_torque;    ///< rolling-resistance torque on i (j gets the negative), N m
  Real normal_force = 0;            ///< signed magnitude along -normal on i; > 0 repulsive
  Real normal_spring_force = 0;     ///< the Hertz part (4/3) E* sqrt(R*) delta^(3/2), N
  Real normal_stiffness = 0;        ///< tangent stiffness S_n = 2 E* sqrt(R* delta), N/m
  RealVec3<Real> tangential_force;  ///< tangential part of `force` (after the Coulomb cap), N
  Real normal_elastic_energy = 0;   ///< (8/15) E* sqrt(R*) delta^(5/2), J
  Real tangential_elastic_energy = 0;  ///< S_t |xi|^2 / 2 after the update, J
  Real rolling_elastic_energy = 0;     ///< |M_r|^2 / (2 k_r) after the update (elastic_plastic), J
  /// Work dissipated during this step (dt times the rate at the velocities passed in), J.
  Real normal_damping_work = 0;      ///< (f_n - f_spring) delta_dot dt
  Real tangential_damping_work = 0;  ///< gamma_t |v_t|^2 dt while sticking, else 0
  Real tangential_work = 0;          ///< -F_t . v_t dt: all work the tangential force removes
  Real rolling_work = 0;             ///< -M_r . w_roll dt
  bool sliding = false;
  bool rolling_at_limit = false;     ///< elastic_plastic: |M_r| was capped at mu_r R* f_n
};

using ContactKinematics = ContactKinematicsT<double>;
using ContactResponse = ContactResponseT<double>;

/// sqrt(5/6) * 2, the factor of the EDEM/LIGGGHTS damping coefficient.
constexpr double kHertzDampingFactor = 1.8257418583505538;

/// Removes the normal component of the stored tangential displacement and restores its length,
/// so a contact that rotates as a whole keeps its elastic tangential state.
template <class Real>
TD_HOST_DEVICE TD_CONTACT_INLINE RealVec3<Real> rotate_into_tangent_plane_t(RealVec3<Real> xi,
                                                                            RealVec3<Real> normal) {
  const Real length_before_sq = squared_norm(xi);
  if (length_before_sq == Real(0)) return xi;
  RealVec3<Real> projected = xi - dot(xi, normal) * normal;
  const Real length_after_sq = squared_norm(projected);
  if (length_after_sq == Real(0)) return RealVec3<Real>{};
  return projected * contact_sqrt(length_before_sq / length_after_sq);
}
TD_HOST_DEVICE TD_CONTACT_INLINE Vec3 rotate_into_tangent_plane(Vec3 xi, Vec3 normal) {
  return rotate_into_tangent_plane_t<double>(xi, normal);
}
TD_HOST_DEVICE TD_CONTACT_INLINE Vec3f rotate_into_tangent_plane(Vec3f xi, Vec3f normal) {
  return rotate_into_tangent_plane_t<float>(xi, normal);
}

/// Evaluates one contact for a step of length dt and updates its tangential history in place;
/// `rolling_history` (the stored rolling torque on i, N m) is read and updated by the
/// elastic-plastic rolling law and ignored by the constant-torque law (it may be null then).
/// `Real` (double or float) is deduced from the pair and kinematics; the step is rounded to it.
template <class Real>
TD_HOST_DEVICE TD_CONTACT_INLINE ContactResponseT<Real> hertz_mindlin(
    const PairPropertiesT<Real>& pair, const ContactKinematicsT<Real>& k,
    RealVec3<Real>& tangential_displacement, double time_step, RealVec3<Real>* rolling_history) {
  const Real dt = static_cast<Real>(time_step);  // the identity for double
  using V = RealVec3<Real>;
  ContactResponseT<Real> out;
  const V n = k.normal;
  const Real delta = k.overlap;
  const Real sqrt_r_delta = contact_sqrt(k.effective_radius * delta);
  const Real normal_stiffness = Real(2.0) * pair.effective_youngs_modulus * sqrt_r_delta;
  const Real tangential_stiffness = Real(8.0) * pair.effective_shear_modulus * sqrt_r_delta;

  const Real approach_rate = dot(k.relative_velocity, n);
  const V tangential_velocity = k.relative_velocity - approach_rate * n;

  // Normal force.
  const Real spring_force = Real(2.0 / 3.0) * normal_stiffness * delta;
  const Real gamma_n = -Real(kHertzDampingFactor) * pair.damping_ratio_beta *
                       contact_sqrt(normal_stiffness * k.effective_mass);
  Real normal_force = spring_force + gamma_n * approach_rate;
  if (!pair.tension_allowed && normal_force < Real(0)) normal_force = Real(0);
  out.normal_force = normal_force;
  out.normal_spring_force = spring_force;
  out.normal_stiffness = normal_stiffness;
  out.normal_elastic_energy = Real(0.4) * spring_force * delta;
  out.normal_damping_work = (normal_force - spring_force) * approach_rate * dt;

  // Tangential force with history.
  V xi = rotate_into_tangent_plane_t<Real>(tangential_displacement, n) + tangential_velocity * dt;
  const Real gamma_t = -Real(kHertzDampingFactor) * pair.damping_ratio_beta *
                       contact_sqrt(tangential_stiffness * k.effective_mass);
  V tangential_force = -tangential_stiffness * xi - gamma_t * tangential_velocity;
  const Real coulomb_limit = pair.friction * (normal_force > Real(0) ? normal_force : Real(0));
  const Real trial_magnitude_sq = squared_norm(tangential_force);
  if (trial_magnitude_sq > coulomb_limit * coulomb_limit) {
    out.sliding = true;
    const Real scale = coulomb_limit / contact_sqrt(trial_magnitude_sq);
    tangential_force *= scale;
    xi = -tangential_force / tangential_stiffness;
  } else {
    out.tangential_damping_work = gamma_t * squared_norm(tangential_velocity) * dt;
  }
  tangential_displacement = xi;
  out.tangential_elastic_energy = Real(0.5) * tangential_stiffness * squared_norm(xi);
  out.tangential_work = -dot(tangential_force, tangential_velocity) * dt;

  out.tangential_force = tangential_force;
  out.force = -normal_force * n + tangential_force;

  // Optional rolling resistance.
  if (pair.rolling_elastic_plastic) {
    // Elastic-plastic spring: stored torque, rotated with the contact like xi, incremented by
    // the rolling rotation, capped at the plastic limit (the cap is where it dissipates).
    if (rolling_history == nullptr) return out;
    if (pair.rolling_friction > Real(0) && normal_force > Real(0)) {
      const V w = k.relative_angular_velocity;
      const V rolling = w - dot(w, n) * n;
      const Real arm = pair.rolling_friction * k.effective_radius;
      const Real rolling_stiffness = Real(2.25) * normal_stiffness * arm * arm;
      V torque = rotate_into_tangent_plane_t<Real>(*rolling_history, n) -
                 (rolling_stiffness * dt) * rolling;
      const Real limit = arm * normal_force;
      const Real magnitude_sq = squared_norm(torque);
      if (magnitude_sq > limit * limit) {
        out.rolling_at_limit = true;
        torque *= limit / contact_sqrt(magnitude_sq);
      }
      *rolling_history = torque;
      out.rolling_torque = torque;
      out.rolling_elastic_energy = Real(0.5) * squared_norm(torque) / rolling_stiffness;
      out.rolling_work = -dot(torque, rolling) * dt;
    } else {
      *rolling_history = V{};
    }
  } else if (pair.rolling_friction > Real(0) && normal_force > Real(0)) {
    const V w = k.relative_angular_velocity;
    const V rolling = w - dot(w, n) * n;
    const Real rolling_rate = contact_sqrt(dot(rolling, rolling));
    if (rolling_rate > Real(0)) {
      out.rolling_torque =
          (-pair.rolling_friction * k.effective_radius * normal_force / rolling_rate) * rolling;
      out.rolling_work = -dot(out.rolling_torque, rolling) * dt;
    }
  }
  return out;
}

/// The law without a rolling history (constant-torque rolling; elastic-plastic pairs get no
/// rolling torque: callers without a history slot refuse such pairs in scene validation).
template <class Real>
TD_HOST_DEVICE TD_CONTACT_INLINE ContactResponseT<Real> hertz_mindlin(
    const PairPropertiesT<Real>& pair, const ContactKinematicsT<Real>& k,
    RealVec3<Real>& tangential_displacement, double time_step) {
  return hertz_mindlin<Real>(pair, k, tangential_displacement, time_step, nullptr);
}

}  // namespace touchdown

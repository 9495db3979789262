#pragma once
// Rigid multi-sphere clumps on the CUDA backend (docs/theory/cuda.md, "Clumps"): the work of one
// clump in a step, written once for the device kernel (step_kernels.cuh) and the host emulation
// (host_executor.cpp). One thread owns one clump: it sums its members' loads in member order
// (gravity first), kicks the clump, rotates it by NO_SQUISH and places its members, with the CPU
// reference's operations in its order (reference_cpu/dem/clump_motion.cpp and
// include/touchdown/clump_pose.hpp), so that double precision reproduces the reference bitwise
// wherever sin and cos are those of the reference's C library (the host emulation).

#include <cmath>
#include <cstdint>

#include "layout.hpp"
#include "step_body.hpp"

namespace touchdown::cuda_dem {

/// A unit quaternion (w, x, y, z), the reference's mbd::Quaternion on the device.
struct ClumpQuaternion {
  double w, x, y, z;
};

/// Row-major 3x3 matrix (the reference's Matrix33).
struct ClumpMatrix {
  double m[3][3];

  TD_HOST_DEVICE TD_INLINE Vec3 times(const Vec3& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  TD_HOST_DEVICE TD_INLINE Vec3 transpose_times(const Vec3& v) const {
    return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
            m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
            m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
  }
};

TD_HOST_DEVICE TD_INLINE ClumpQuaternion quaternion_of(const DeviceClumpBody& b) {
  return {b.orientation[0], b.orientation[1], b.orientation[2], b.orientation[3]};
}

/// The Hamilton product a b (clump_pose.hpp's operator*).
TD_HOST_DEVICE TD_INLINE ClumpQuaternion hamilton(const ClumpQuaternion& a,
                                                  const ClumpQuaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

TD_HOST_DEVICE TD_INLINE ClumpQuaternion normalised_quaternion(const ClumpQuaternion& q) {
  const double n = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

/// clump_pose.hpp's rotation_matrix, term for term.
TD_HOST_DEVICE TD_INLINE ClumpMatrix clump_rotation(const ClumpQuaternion& q) {
  ClumpMatrix r;
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  r.m[0][0] = 1.0 - 2.0 * (y * y + z * z);
  r.m[0][1] = 2.0 * (x * y - w * z);
  r.m[0][2] = 2.0 * (x * z + w * y);
  r.m[1][0] = 2.0 * (x * y + w * z);
  r.m[1][1] = 1.0 - 2.0 * (x * x + z * z);
  r.m[1][2] = 2.0 * (y * z - w * x);
  r.m[2][0] = 2.0 * (x * z - w * y);
  r.m[2][1] = 2.0 * (y * z + w * x);
  r.m[2][2] = 1.0 - 2.0 * (x * x + y * y);
  return r;
}

/// omega = R diag(1/I) R^T L (clump_motion.cpp's angular_velocity_of).
TD_HOST_DEVICE TD_INLINE Vec3 clump_angular_velocity(const ClumpMatrix& r,
                                                     const Vec3& inverse_moments, const Vec3& l) {
  const Vec3 body = r.transpose_times(l);
  return r.times(Vec3{body.x * inverse_moments.x, body.y * inverse_moments.y,
                      body.z * inverse_moments.z});
}

TD_HOST_DEVICE TD_INLINE double clump_component(const Vec3& v, int k) {
  return k == 0 ? v.x : (k == 1 ? v.y : v.z);
}

/// The free rotation at fixed space angular momentum over dt (NO_SQUISH: axes 3, 2, 1, 2, 3 with
/// dt/2, dt/2, dt, dt/2, dt/2; clump_motion.cpp's free_rotation). The rotation about body axis k
/// by `angle` is clump_pose.hpp's axis_angle with the unit axis, products by its zeros included.
TD_HOST_DEVICE TD_INLINE ClumpQuaternion clump_free_rotation(ClumpQuaternion q, const Vec3& l,
                                                             const Vec3& inverse_moments,
                                                             double dt) {
  const auto rotate = [&](int k, double tau) {
    const Vec3 body = clump_rotation(q).transpose_times(l);
    const double rate = clump_component(body, k) * clump_component(inverse_moments, k);
    const double angle = rate * tau;
    const double s = sin(0.5 * angle);
    const double ax = k == 0 ? 1.0 : 0.0;
    const double ay = k == 1 ? 1.0 : 0.0;
    const double az = k == 2 ? 1.0 : 0.0;
    q = hamilton(q, ClumpQuaternion{cos(0.5 * angle), s * ax, s * ay, s * az});
  };
  const double h = 0.5 * dt;
  rotate(2, h);
  rotate(1, h);
  rotate(0, dt);
  rotate(1, h);
  rotate(2, h);
  return normalised_quaternion(q);
}

/// Clump `index`'s share of a step in the given mode (after the step kernel of the same mode has
/// written its members' loads): reads state[parity], writes its members into state[1 - parity].
///  - drift: the first kick with the stored force and torque, the drift, the rotation, the
///    members placed (the reference's kick_and_drift_clumps);
///  - final_kick and initial (half step 0): the loads summed, the kick, the members' rigid
///    velocities and the power terms (kick_clumps), the clump's energies recorded;
///  - fused: both, kick then kick-and-drift, as the reference's step.
template <typename Real, StepMode kMode>
TD_HOST_DEVICE TD_INLINE void step_clump(const KernelArguments<Real>& a, std::uint32_t parity,
                                         std::uint32_t list_parity, std::int64_t step,
                                         std::uint32_t index, ThreadTerms& t) {
  const RunConstants& c = a.constants;
  const DeviceClumps& clumps = c.clumps;
  DeviceClumpBody body = clumps.bodies[index];
  const ParticleBuffer<Real>& s = a.state[parity];
  const ParticleBuffer<Real>& out = a.state[1u - parity];
  const OrderedBuffer<Real>& list = a.list[list_parity];
  if constexpr (kMode != StepMode::drift) {
    constexpr bool kInitial = kMode == StepMode::initial;
    const double half_step = kInitial ? 0.0 : c.half_time_step;
    // Gravity at the centre of mass; the members' forces and torques (about their own centres)
    // in member order.
    Vec3 f = body.mass * c.gravity;
    Vec3 torque;
    for (std::int32_t m = 0; m < body.count; ++m) {
      const auto i = static_cast<std::uint32_t>(body.first + m);
      const DeviceMemberLoads& loads = clumps.loads[i];
      f += loads.force;
      torque += loads.torque + cross(clumps.arm[i], loads.force);
    }
    body.force = f;
    body.torque = torque;
    body.velocity += (half_step * body.inverse_mass) * f;
    body.angular_momentum += half_step * torque;
    const ClumpMatrix r = clump_rotation(quaternion_of(body));
    const Vec3 w = clump_angular_velocity(r, body.inverse_moments, body.angular_momentum);
    // The power terms at the full step with the members' rigid velocities (the reference's
    // kick_clumps; the members' wall terms are in the step kernel's sums).
    double normal_damping_rate = 0.0;
    double tangential_rate = 0.0;
    double rolling_rate = 0.0;
    // Absorbing planes (at rest): the members' dashpot power is dissipated, their static
    // reactions' is work by the walls, as for a free sphere (step_particle) and as the
    // reference's kick_clumps books them. Without absorbing planes both stay 0 (one test per
    // clump, outside the members' loop).
    const bool absorbing = c.absorbing.entry_count != 0u;
    double boundary_damping_rate = 0.0;
    double boundary_wall_power = 0.0;
    for (std::int32_t m = 0; m < body.count; ++m) {
      const auto i = static_cast<std::uint32_t>(body.first + m);
      const Vec3 v = body.velocity + cross(w, clumps.arm[i]);
      const DeviceMemberLoads& loads = clumps.loads[i];
      normal_damping_rate -= dot(loads.damping_force, v);
      tangential_rate -= dot(loads.tangential_force, v) + dot(loads.tangential_torque, w);
      rolling_rate -= dot(loads.rolling_torque, w);
      if (absorbing) {
        boundary_damping_rate -= dot(loads.boundary_dashpot, v);
        boundary_wall_power += dot(loads.boundary_reaction, v);
      }
      if constexpr (kMode != StepMode::fused) {
        const std::uint32_t k = list.sorted_of_identity[i];
        out.velocity[k] = to_real4<Real>(v);
        out.angular_velocity[k] = to_real4<Real>(w);
      }
    }
    if (!is_finite(f) || !is_finite(torque) || !is_finite(body.velocity) ||
        !is_finite(body.angular_momentum)) {
      t.flag(step, kBlowUpNonFiniteForce, body.first);
    }
    if constexpr (!kInitial) {
      t.accumulated[kNormalDampingRateSum] = normal_damping_rate;
      t.accumulated[kTangentialRateSum] = tangential_rate;
      t.accumulated[kRollingRateSum] = rolling_rate;
      t.accumulated[kWallPowerSum] = boundary_wall_power;
      t.accumulated[kBoundaryDampingRateSum] = boundary_damping_rate;
    }
    if constexpr (kMode != StepMode::fused) {
      // The reference's energies(): rotational energy with the full tensor, sum_k L_k^2 / (2 I_k)
      // in the principal frame.
      const Vec3 l = r.transpose_times(body.angular_momentum);
      t.instant[kTranslationalKinetic] = 0.5 * body.mass * squared_norm(body.velocity);
      t.instant[kRotationalKinetic] =
          0.5 * (l.x * l.x * body.inverse_moments.x + l.y * l.y * body.inverse_moments.y +
                 l.z * l.z * body.inverse_moments.z);
      t.instant[kGravitationalPotential] = -(body.mass * dot(c.gravity, body.position));
      t.instant[kNormalDampingRate] = normal_damping_rate;
      t.instant[kTangentialRate] = tangential_rate;
      t.instant[kRollingRate] = rolling_rate;
      t.instant[kWallPower] = boundary_wall_power;
      t.instant[kBoundaryDampingRate] = boundary_damping_rate;
    }
  }
  if constexpr (kMode == StepMode::drift || kMode == StepMode::fused) {
    // The reference's kick_and_drift_clumps, then place_members.
    const double h = 0.5 * c.time_step;
    body.velocity += (h * body.inverse_mass) * body.force;
    body.angular_momentum += h * body.torque;
    body.position += c.time_step * body.velocity;
    const ClumpQuaternion q = clump_free_rotation(quaternion_of(body), body.angular_momentum,
                                                  body.inverse_moments, c.time_step);
    body.orientation[0] = q.w;
    body.orientation[1] = q.x;
    body.orientation[2] = q.y;
    body.orientation[3] = q.z;
    const ClumpMatrix r = clump_rotation(q);
    const Vec3 w = clump_angular_velocity(r, body.inverse_moments, body.angular_momentum);
    bool rebuild = false;
    for (std::int32_t m = 0; m < body.count; ++m) {
      const auto i = static_cast<std::uint32_t>(body.first + m);
      const std::uint32_t k = list.sorted_of_identity[i];
      const Vec3 arm = r.times(clumps.body_offset[i]);
      clumps.arm[i] = arm;
      const Vec3 x = body.position + arm;
      out.position_radius[k] = {x.x, x.y, x.z, s.position_radius[k].w};
      out.velocity[k] = to_real4<Real>(body.velocity + cross(w, arm));
      out.angular_velocity[k] = to_real4<Real>(w);
      rebuild = rebuild ||
                squared_norm(x - position_of(a.reference_position[k])) > c.half_skin_squared;
    }
    t.rebuild = rebuild;
    if (!is_finite(body.position) || !is_finite(body.velocity) ||
        !is_finite(body.angular_momentum) ||
        !is_finite(q.w + q.x + q.y + q.z)) {
      t.flag(step + 1, kBlowUpNonFiniteAfterDrift, body.first);
    }
  }
  clumps.bodies[index] = body;
}

}  // namespace touchdown::cuda_dem

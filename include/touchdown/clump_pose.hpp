#pragma once
/// \file
/// Rotations by unit quaternions and the placement of a clump's members (Scene::clumps,
/// docs/theory/dem.md "Clumps"). Host code; plain arithmetic so that every user (the CPU
/// reference, the bed generator, tests) places members with the same rounding.

#include <cmath>
#include <cstdint>

#include "touchdown/core/vec3.hpp"
#include "touchdown/scene.hpp"

namespace touchdown {

/// Row-major 3x3 matrix.
struct Matrix33 {
  double m[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};

  Vec3 operator*(const Vec3& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  /// The transpose times v.
  Vec3 transpose_times(const Vec3& v) const {
    return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
            m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
            m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
  }
  Matrix33 operator*(const Matrix33& b) const {
    Matrix33 c;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        c.m[i][j] = m[i][0] * b.m[0][j] + m[i][1] * b.m[1][j] + m[i][2] * b.m[2][j];
      }
    }
    return c;
  }
  Vec3 column(int j) const { return {m[0][j], m[1][j], m[2][j]}; }
};

inline double quaternion_norm(const mbd::Quaternion& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

inline mbd::Quaternion normalised(const mbd::Quaternion& q) {
  const double n = quaternion_norm(q);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

namespace mbd {
/// Hamilton product a b (rotate by b, then by a). In mbd's namespace, beside the type, so that
/// argument-dependent lookup finds it from any namespace.
inline Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
}  // namespace mbd

inline mbd::Quaternion conjugate(const mbd::Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

/// The rotation matrix of a unit quaternion.
inline Matrix33 rotation_matrix(const mbd::Quaternion& q) {
  Matrix33 r;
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

/// The unit quaternion of a proper rotation matrix (Shepperd's method: the largest of the four
/// candidates' squares is the divisor, which keeps it accurate for every rotation).
inline mbd::Quaternion quaternion_from_matrix(const Matrix33& r) {
  const double t = r.m[0][0] + r.m[1][1] + r.m[2][2];
  mbd::Quaternion q;
  if (t >= r.m[0][0] && t >= r.m[1][1] && t >= r.m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + t);
    q = {0.25 * s, (r.m[2][1] - r.m[1][2]) / s, (r.m[0][2] - r.m[2][0]) / s,
         (r.m[1][0] - r.m[0][1]) / s};
  } else if (r.m[0][0] >= r.m[1][1] && r.m[0][0] >= r.m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + r.m[0][0] - r.m[1][1] - r.m[2][2]);
    q = {(r.m[2][1] - r.m[1][2]) / s, 0.25 * s, (r.m[0][1] + r.m[1][0]) / s,
         (r.m[0][2] + r.m[2][0]) / s};
  } else if (r.m[1][1] >= r.m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + r.m[1][1] - r.m[0][0] - r.m[2][2]);
    q = {(r.m[0][2] - r.m[2][0]) / s, (r.m[0][1] + r.m[1][0]) / s, 0.25 * s,
         (r.m[1][2] + r.m[2][1]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + r.m[2][2] - r.m[0][0] - r.m[1][1]);
    q = {(r.m[1][0] - r.m[0][1]) / s, (r.m[0][2] + r.m[2][0]) / s, (r.m[1][2] + r.m[2][1]) / s,
         0.25 * s};
  }
  return normalised(q);
}

/// Rotation by `angle` (rad) about the unit axis `axis`.
inline mbd::Quaternion axis_angle(const Vec3& axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z};
}

/// A uniformly distributed random rotation from three uniform numbers in [0, 1) (Shoemake 1992,
/// "Uniform random rotations", Graphics Gems III).
inline mbd::Quaternion uniform_rotation(double u1, double u2, double u3) {
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t1 = 2.0 * M_PI * u2, t2 = 2.0 * M_PI * u3;
  return {b * std::cos(t2), a * std::sin(t1), a * std::cos(t1), b * std::sin(t2)};
}

/// The space position of member k of `clump` (template `shape`).
inline Vec3 clump_member_position(const ClumpTemplate& shape, const Clump& clump, std::size_t k) {
  return clump.position +
         rotation_matrix(normalised(clump.orientation)) * (clump.scale * shape.member_offsets[k]);
}

/// Appends `clump` (its first_particle is set here) and its members, with positions, velocities
/// and spins of the rigid motion, to `scene`; the template must already be in
/// scene.clumps.templates. Returns the clump's index.
inline std::size_t append_clump(Scene& scene, Clump clump, std::int32_t material) {
  const ClumpTemplate& shape = scene.clumps.templates.at(static_cast<std::size_t>(clump.template_index));
  clump.first_particle = static_cast<std::int64_t>(scene.particles.size());
  const Matrix33 r = rotation_matrix(normalised(clump.orientation));
  for (std::size_t k = 0; k < shape.member_offsets.size(); ++k) {
    const Vec3 arm = r * (clump.scale * shape.member_offsets[k]);
    scene.particles.add(clump.position + arm, clump.scale * shape.member_radii[k], material,
                        clump.velocity + cross(clump.angular_velocity, arm), clump.angular_velocity);
  }
  scene.clumps.bodies.push_back(clump);
  return scene.clumps.bodies.size() - 1;
}

}  // namespace touchdown

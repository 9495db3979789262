#pragma once
// Builders of the small mechanisms used by the verification tests: slender links and pins.

#include <cmath>
#include <string>

#include "touchdown/mbd/multibody_description.hpp"

namespace touchdown::mbd::test {

/// Unit quaternion of a rotation by `angle` about world z.
inline Quaternion about_z(double angle) {
  return {std::cos(0.5 * angle), 0.0, 0.0, std::sin(0.5 * angle)};
}

/// A slender solid cylinder from p to q in the x-y plane (body x along the link), radius r.
inline RigidBody slender_link(const std::string& name, Vec3 p, Vec3 q, double mass,
                              double radius = 0.02) {
  RigidBody b;
  b.name = name;
  b.mass = mass;
  const Vec3 d = q - p;
  const double length = norm(d);
  const double axial = 0.5 * mass * radius * radius;
  const double transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
  b.inertia = {axial, transverse, transverse, 0.0, 0.0, 0.0};
  b.position = 0.5 * (p + q);
  b.orientation = about_z(std::atan2(d.y, d.x));
  return b;
}

/// Transverse moment of inertia of slender_link about its centre.
inline double slender_link_transverse_inertia(double mass, double length, double radius = 0.02) {
  return mass * (3.0 * radius * radius + length * length) / 12.0;
}

inline Joint pin(const std::string& name, int a, int b, Vec3 point, Vec3 axis = {0.0, 0.0, 1.0}) {
  Joint j;
  j.name = name;
  j.type = JointType::revolute;
  j.body_a = a;
  j.body_b = b;
  j.point = point;
  j.axis = axis;
  return j;
}

// Crank-rocker four-bar (Grashof: 0.5 + 2.0 <= 2.0 + 1.5): ground pivots O2 = 0 and O4 = (2, 0),
// crank 0.5 m, coupler 2.0 m, rocker 1.5 m, all pins along z. 4 x 5 = 20 equations on 3 x 6 = 18
// coordinates with one freedom: rank 17, three equations redundant.
// Gravity along -y.
inline MultibodyDescription four_bar(double crank_angle, double crank_rate, double gravity) {
  const double a = 0.5, b = 2.0, c = 1.5;
  const Vec3 o2{0, 0, 0}, o4{2.0, 0, 0};
  const Vec3 pa{a * std::cos(crank_angle), a * std::sin(crank_angle), 0};
  // B: intersection of |B - A| = b and |B - O4| = c, upper branch.
  const Vec3 d = o4 - pa;
  const double dist = norm(d);
  const double along = (b * b - c * c + dist * dist) / (2 * dist);
  const double off = std::sqrt(b * b - along * along);
  const Vec3 e = d / dist;
  const Vec3 pb = pa + along * e + off * Vec3{-e.y, e.x, 0};
  MultibodyDescription m;
  m.gravity = {0.0, -gravity, 0.0};
  m.bodies.push_back(test::slender_link("crank", o2, pa, 1.0));
  m.bodies.push_back(test::slender_link("coupler", pa, pb, 2.0));
  m.bodies.push_back(test::slender_link("rocker", o4, pb, 1.5));
  m.bodies[0].angular_velocity = {0, 0, crank_rate};
  m.bodies[0].velocity = cross(Vec3{0, 0, crank_rate}, m.bodies[0].position);
  m.joints.push_back(test::pin("O2", ground_body, 0, o2));
  m.joints.push_back(test::pin("A", 0, 1, pa));
  m.joints.push_back(test::pin("B", 1, 2, pb));
  m.joints.push_back(test::pin("O4", ground_body, 2, o4));
  return m;
}

}  // namespace touchdown::mbd::test

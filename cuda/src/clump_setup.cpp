#include "clump_setup.hpp"

#include <fmt/core.h>

#include "touchdown/clump_pose.hpp"
#include "touchdown/dem_setup/clump_body_state.hpp"
#include "touchdown/dem_setup/clump_mass_shares.hpp"
#include "touchdown/reference_cpu/clump_mass_properties.hpp"

namespace touchdown::cuda_dem {

HostClumps make_host_clumps(const Scene& scene) {
  HostClumps out;
  const ClumpSet& set = scene.clumps;
  if (set.bodies.empty()) return out;
  // The union mass properties of the CPU reference (the same function, so the same numbers).
  std::vector<ClumpMassProperties> shapes;
  shapes.reserve(set.templates.size());
  for (std::size_t t = 0; t < set.templates.size(); ++t) {
    shapes.push_back(clump_mass_properties(set.templates[t], set.integration_columns,
                                           fmt::format("clumps.templates[{}]", t)));
  }
  const std::size_t n = scene.particles.size();
  out.clump_of.assign(n, -1);
  out.body_offset.assign(n, Vec3{});
  out.arm.assign(n, Vec3{});
  out.bodies.resize(set.bodies.size());
  out.template_in_body.resize(set.bodies.size());
  out.centre_in_template.resize(set.bodies.size());
  // The reference's set_up_clumps, operation for operation.
  for (std::size_t c = 0; c < set.bodies.size(); ++c) {
    const Clump& in = set.bodies[c];
    const ClumpTemplate& shape = set.templates[static_cast<std::size_t>(in.template_index)];
    const ClumpMassProperties& mp = shapes[static_cast<std::size_t>(in.template_index)];
    const double density =
        scene.materials[static_cast<std::size_t>(
                            scene.particles.material[static_cast<std::size_t>(in.first_particle)])]
            .density;
    const double s = in.scale;
    DeviceClumpBody& body = out.bodies[c];
    body.first = static_cast<std::int32_t>(in.first_particle);
    body.count = static_cast<std::int32_t>(shape.member_radii.size());
    body.mass = density * mp.volume * s * s * s;
    body.inverse_mass = 1.0 / body.mass;
    const double moment_scale = density * s * s * s * s * s;
    const Vec3 principal_moments = moment_scale * mp.principal_moments;
    body.inverse_moments = {1.0 / principal_moments.x, 1.0 / principal_moments.y,
                            1.0 / principal_moments.z};
    const Matrix33 template_to_space = rotation_matrix(in.orientation);
    const mbd::Quaternion principal = quaternion_from_matrix(mp.principal_axes);
    const mbd::Quaternion orientation = normalised(in.orientation * principal);
    body.orientation[0] = orientation.w;
    body.orientation[1] = orientation.x;
    body.orientation[2] = orientation.y;
    body.orientation[3] = orientation.z;
    const mbd::Quaternion template_in_body = conjugate(principal);
    out.template_in_body[c] = {template_in_body.w, template_in_body.x, template_in_body.y,
                               template_in_body.z};
    out.centre_in_template[c] = s * mp.centre;
    const Vec3 centre_arm = template_to_space * out.centre_in_template[c];
    body.position = in.position + centre_arm;
    body.velocity = in.velocity + cross(in.angular_velocity, centre_arm);
    const Matrix33 r = rotation_matrix(orientation);
    const Vec3 w_body = r.transpose_times(in.angular_velocity);
    body.angular_momentum = r * Vec3{principal_moments.x * w_body.x, principal_moments.y * w_body.y,
                                     principal_moments.z * w_body.z};
    if (in.body_state) {
      // A restart: the integrator's own state, checked against the record (the reference's rule).
      const ClumpBodyState exact = dem_setup::take_clump_body_state(
          {body.position, orientation, body.velocity, body.angular_momentum}, in,
          s * mp.bounding_radius, principal_moments.z, fmt::format("clumps.bodies[{}]", c));
      body.position = exact.centre_of_mass;
      body.orientation[0] = exact.body_orientation.w;
      body.orientation[1] = exact.body_orientation.x;
      body.orientation[2] = exact.body_orientation.y;
      body.orientation[3] = exact.body_orientation.z;
      body.velocity = exact.centre_velocity;
      body.angular_momentum = exact.angular_momentum;
    }
    for (std::int32_t k = 0; k < body.count; ++k) {
      const auto i = static_cast<std::size_t>(body.first + k);
      out.clump_of[i] = static_cast<std::int32_t>(c);
      out.body_offset[i] = mp.principal_axes.transpose_times(
          s * shape.member_offsets[static_cast<std::size_t>(k)] - out.centre_in_template[c]);
      out.arm[i] = place_member(body, out.body_offset[i]).arm;
    }
  }
  out.scene_bodies = set.bodies;
  return out;
}

std::vector<double> clump_mass_shares(const HostClumps& clumps, const std::vector<double>& masses,
                                      const std::vector<double>& radius) {
  return dem_setup::clump_mass_shares(masses, radius, clumps.bodies);
}

PlacedMember place_member(const DeviceClumpBody& body, const Vec3& body_offset) {
  const ClumpMatrix r = clump_rotation(quaternion_of(body));
  const Vec3 w = clump_angular_velocity(r, body.inverse_moments, body.angular_momentum);
  PlacedMember m;
  m.arm = r.times(body_offset);
  m.position = body.position + m.arm;
  m.velocity = body.velocity + cross(w, m.arm);
  m.angular_velocity = w;
  return m;
}

std::vector<ClumpBodyState> clump_body_states(const std::vector<DeviceClumpBody>& now) {
  std::vector<ClumpBodyState> out;
  out.reserve(now.size());
  for (const DeviceClumpBody& body : now) {
    out.push_back(
        {body.position,
         {body.orientation[0], body.orientation[1], body.orientation[2], body.orientation[3]},
         body.velocity,
         body.angular_momentum});
  }
  return out;
}

std::vector<Clump> clumps_as_scene(const HostClumps& clumps,
                                   const std::vector<DeviceClumpBody>& now) {
  // The reference's clump_states and read_clumps.
  std::vector<Clump> out = clumps.scene_bodies;
  for (std::size_t c = 0; c < out.size(); ++c) {
    const DeviceClumpBody& body = now[c];
    const mbd::Quaternion body_orientation{body.orientation[0], body.orientation[1],
                                           body.orientation[2], body.orientation[3]};
    const ClumpQuaternion& tb = clumps.template_in_body[c];
    const Matrix33 r = rotation_matrix(body_orientation);
    const Vec3 l_body = r.transpose_times(body.angular_momentum);
    const Vec3 w = r * Vec3{l_body.x * body.inverse_moments.x, l_body.y * body.inverse_moments.y,
                            l_body.z * body.inverse_moments.z};
    const mbd::Quaternion orientation =
        normalised(body_orientation * mbd::Quaternion{tb.w, tb.x, tb.y, tb.z});
    const Vec3 centre_arm = rotation_matrix(orientation) * clumps.centre_in_template[c];
    out[c].position = body.position - centre_arm;
    out[c].orientation = orientation;
    out[c].velocity = body.velocity - cross(w, centre_arm);
    out[c].angular_velocity = w;
  }
  return out;
}

}  // namespace touchdown::cuda_dem

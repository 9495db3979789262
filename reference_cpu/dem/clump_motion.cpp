// Rigid multi-sphere clumps in the CPU reference (docs/theory/dem.md, "Clumps"): set-up, the
// NO_SQUISH rotation, the clumps' kicks and the rigid placement of their members.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "cpu_dem_simulation.hpp"
#include "touchdown/dem_setup/clump_body_state.hpp"
#include "touchdown/dem_setup/clump_mass_shares.hpp"
#include "touchdown/reference_cpu/clump_mass_properties.hpp"

namespace touchdown {
namespace reference_cpu {
namespace {

/// Clumps per block of the deterministic reductions (the blocks, not the threads, fix the order
/// of the sums).
constexpr std::size_t kClumpBlockSize = 128;

inline bool all_finite(double sum) { return sum - sum == 0.0; }
inline double component_sum(Vec3 v) { return v.x + v.y + v.z; }

inline double component(const Vec3& v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); }

/// omega = R diag(1/I) R^T L: the space angular velocity of angular momentum L.
inline Vec3 angular_velocity_of(const Matrix33& r, const Vec3& inverse_moments, const Vec3& l) {
  const Vec3 body = r.transpose_times(l);
  return r * Vec3{body.x * inverse_moments.x, body.y * inverse_moments.y, body.z * inverse_moments.z};
}

/// The free rotation of a rigid body over `dt` at fixed space angular momentum `l`, by the
/// symmetric splitting of the kinetic energy L_1^2/2I_1 + L_2^2/2I_2 + L_3^2/2I_3 into its
/// principal parts, each flow exact (a rotation about one body axis): axes 3, 2, 1, 2, 3 with
/// dt/2, dt/2, dt, dt/2, dt/2 (NO_SQUISH: Miller et al. 2002, J. Chem. Phys. 116:8649; Dullweber,
/// Leimkuhler & McLachlan 1997, J. Chem. Phys. 107:5840). Second order, time-reversible and
/// symplectic; L in space is untouched by construction.
mbd::Quaternion free_rotation(mbd::Quaternion q, const Vec3& l, const Vec3& inverse_moments, double dt) {
  static const Vec3 axes[3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  const auto rotate = [&](int k, double tau) {
    const Vec3 body = rotation_matrix(q).transpose_times(l);
    const double rate = component(body, k) * component(inverse_moments, k);
    q = q * axis_angle(axes[k], rate * tau);
  };
  const double h = 0.5 * dt;
  rotate(2, h);
  rotate(1, h);
  rotate(0, dt);
  rotate(1, h);
  rotate(2, h);
  return normalised(q);  // the products of unit quaternions drift from unit length by rounding
}

template <class Body>
void for_each_clump_block(std::size_t blocks, int threads, Body&& body) {
  const auto count = static_cast<std::int64_t>(blocks);
  if (threads <= 1 || blocks <= 1) {
    for (std::int64_t b = 0; b < count; ++b) body(b);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t b = 0; b < count; ++b) body(b);
}

}  // namespace

void CpuDemSimulation::set_up_clumps(const Scene& scene) {
  const ClumpSet& set = scene.clumps;
  if (set.bodies.empty()) return;
  std::vector<ClumpMassProperties> shapes;
  shapes.reserve(set.templates.size());
  for (std::size_t t = 0; t < set.templates.size(); ++t) {
    shapes.push_back(clump_mass_properties(set.templates[t], set.integration_columns,
                                           fmt::format("clumps.templates[{}]", t)));
  }
  const std::size_t n = position_.size();
  clump_of_.assign(n, -1);
  member_body_offset_.assign(n, Vec3{});
  member_arm_.assign(n, Vec3{});
  member_loads_.assign(n, MemberLoads{});
  clump_bodies_.resize(set.bodies.size());
  for (std::size_t c = 0; c < set.bodies.size(); ++c) {
    const Clump& in = set.bodies[c];
    const ClumpTemplate& shape = set.templates[static_cast<std::size_t>(in.template_index)];
    const ClumpMassProperties& mp = shapes[static_cast<std::size_t>(in.template_index)];
    const double density =
        scene.materials[static_cast<std::size_t>(material_[static_cast<std::size_t>(in.first_particle)])].density;
    const double s = in.scale;
    ClumpBody& body = clump_bodies_[c];
    body.first = static_cast<std::int32_t>(in.first_particle);
    body.count = static_cast<std::int32_t>(shape.member_radii.size());
    body.mass = density * mp.volume * s * s * s;
    body.inverse_mass = 1.0 / body.mass;
    const double moment_scale = density * s * s * s * s * s;
    body.principal_moments = moment_scale * mp.principal_moments;
    body.inverse_moments = {1.0 / body.principal_moments.x, 1.0 / body.principal_moments.y,
                            1.0 / body.principal_moments.z};
    const Matrix33 template_to_space = rotation_matrix(in.orientation);
    const mbd::Quaternion principal = quaternion_from_matrix(mp.principal_axes);
    body.orientation = normalised(in.orientation * principal);
    body.template_in_body = conjugate(principal);
    body.centre_in_template = s * mp.centre;
    const Vec3 centre_arm = template_to_space * body.centre_in_template;
    body.position = in.position + centre_arm;
    body.velocity = in.velocity + cross(in.angular_velocity, centre_arm);
    // L = R diag(I) R^T W with R the body frame.
    const Matrix33 r = rotation_matrix(body.orientation);
    const Vec3 w_body = r.transpose_times(in.angular_velocity);
    body.angular_momentum =
        r * Vec3{body.principal_moments.x * w_body.x, body.principal_moments.y * w_body.y,
                 body.principal_moments.z * w_body.z};
    if (in.body_state) {
      // A restart: the state the integrator had, not its rounding through the template frame
      // (checked to agree with the record; dem_setup/clump_body_state.hpp).
      const ClumpBodyState exact = dem_setup::take_clump_body_state(
          {body.position, body.orientation, body.velocity, body.angular_momentum}, in,
          s * mp.bounding_radius, body.principal_moments.z, fmt::format("clumps.bodies[{}]", c));
      body.position = exact.centre_of_mass;
      body.orientation = exact.body_orientation;
      body.velocity = exact.centre_velocity;
      body.angular_momentum = exact.angular_momentum;
    }
    for (std::int32_t k = 0; k < body.count; ++k) {
      const auto i = static_cast<std::size_t>(body.first + k);
      clump_of_[i] = static_cast<std::int32_t>(c);
      // Body-frame centre: P^T (s offset - s centre).
      member_body_offset_[i] = mp.principal_axes.transpose_times(
          s * shape.member_offsets[static_cast<std::size_t>(k)] - body.centre_in_template);
      // Contacts see the clump's mass (the effective mass of the damping and of the stable-step
      // estimate); the members' own arrays are not used by the integrator.
      mass_[i] = body.mass;
      inverse_mass_[i] = body.inverse_mass;
      inverse_inertia_[i] = body.inverse_moments.x;
    }
    place_members(body);
  }
  scene_clumps_ = set.bodies;
  clump_blocks_.resize((clump_bodies_.size() + kClumpBlockSize - 1) / kClumpBlockSize);
  clump_kick_blocks_.resize(clump_blocks_.size());
}

std::vector<double> CpuDemSimulation::mass_shares() const {
  return dem_setup::clump_mass_shares(mass_, radius_, clump_bodies_);
}

void CpuDemSimulation::place_members(const ClumpBody& body) {
  const Matrix33 r = rotation_matrix(body.orientation);
  const Vec3 w = angular_velocity_of(r, body.inverse_moments, body.angular_momentum);
  for (std::int32_t k = 0; k < body.count; ++k) {
    const auto i = static_cast<std::size_t>(body.first + k);
    const Vec3 arm = r * member_body_offset_[i];
    member_arm_[i] = arm;
    position_[i] = body.position + arm;
    velocity_[i] = body.velocity + cross(w, arm);
    angular_velocity_[i] = w;
  }
}

double CpuDemSimulation::kick_and_drift_clumps(std::int64_t& first_non_finite) {
  const double h = 0.5 * dt_;
  const std::size_t count = clump_bodies_.size();
  for_each_clump_block(clump_blocks_.size(), parallel() ? threads_ : 1, [&](std::int64_t b) {
    KickBlockTotals totals;
    const std::size_t begin = static_cast<std::size_t>(b) * kClumpBlockSize;
    const std::size_t end = std::min(count, begin + kClumpBlockSize);
    for (std::size_t c = begin; c < end; ++c) {
      ClumpBody& body = clump_bodies_[c];
      body.velocity += (h * body.inverse_mass) * body.force;
      body.angular_momentum += h * body.torque;
      body.position += dt_ * body.velocity;
      body.orientation =
          free_rotation(body.orientation, body.angular_momentum, body.inverse_moments, dt_);
      place_members(body);
      for (std::int32_t k = 0; k < body.count; ++k) {
        const auto i = static_cast<std::size_t>(body.first + k);
        totals.max_displacement_squared =
            std::max(totals.max_displacement_squared, squared_norm(position_[i] - position_at_build_[i]));
      }
      if (totals.first_non_finite < 0 &&
          !all_finite(component_sum(body.position) + component_sum(body.velocity) +
                      component_sum(body.angular_momentum) + body.orientation.w + body.orientation.x +
                      body.orientation.y + body.orientation.z)) {
        totals.first_non_finite = body.first;
      }
    }
    clump_kick_blocks_[static_cast<std::size_t>(b)] = totals;
  });
  double max_squared = 0.0;
  for (const KickBlockTotals& totals : clump_kick_blocks_) {
    max_squared = std::max(max_squared, totals.max_displacement_squared);
    if (first_non_finite < 0) first_non_finite = totals.first_non_finite;
  }
  return max_squared;
}

void CpuDemSimulation::kick_clumps(double half_step) {
  const std::size_t count = clump_bodies_.size();
  for_each_clump_block(clump_blocks_.size(), parallel() ? threads_ : 1, [&](std::int64_t b) {
    GatherBlockTotals totals;
    const std::size_t begin = static_cast<std::size_t>(b) * kClumpBlockSize;
    const std::size_t end = std::min(count, begin + kClumpBlockSize);
    for (std::size_t c = begin; c < end; ++c) {
      ClumpBody& body = clump_bodies_[c];
      // Gravity acts at the centre of mass; the members' contact forces and torques (about
      // their own centres) sum to the body, in member order.
      Vec3 f = body.mass * gravity_;
      Vec3 t;
      for (std::int32_t k = 0; k < body.count; ++k) {
        const auto i = static_cast<std::size_t>(body.first + k);
        const MemberLoads& m = member_loads_[i];
        f += m.force;
        t += m.torque + cross(member_arm_[i], m.force);
      }
      body.force = f;
      body.torque = t;
      body.velocity += (half_step * body.inverse_mass) * f;
      body.angular_momentum += half_step * t;
      const Matrix33 r = rotation_matrix(body.orientation);
      const Vec3 w = angular_velocity_of(r, body.inverse_moments, body.angular_momentum);
      for (std::int32_t k = 0; k < body.count; ++k) {
        const auto i = static_cast<std::size_t>(body.first + k);
        const Vec3 v = body.velocity + cross(w, member_arm_[i]);
        velocity_[i] = v;
        angular_velocity_[i] = w;
        // The power terms at t_{n+1} with the members' rigid velocities (section 9): the same
        // identity sum_contacts N . v_rel = sum_particles (N . v + T^N . w) as for free spheres.
        const MemberLoads& m = member_loads_[i];
        totals.normal_damping_rate -= dot(m.damping_force, v);
        totals.tangential_rate -= dot(m.tangential_force, v) + dot(m.tangential_torque, w);
        totals.rolling_rate -= dot(m.rolling_torque, w);
        // Absorbing planes (at rest): the dashpots' power is dissipated, the static reactions'
        // is work by the walls, as for a free sphere (gather_rows).
        totals.boundary_damping_rate -= dot(m.boundary_dashpot, v);
        totals.wall_power += dot(m.boundary_reaction, v);
      }
      if (totals.first_non_finite < 0 &&
          !all_finite(component_sum(f) + component_sum(t) + component_sum(body.velocity) +
                      component_sum(body.angular_momentum))) {
        totals.first_non_finite = body.first;
      }
    }
    clump_blocks_[static_cast<std::size_t>(b)] = totals;
  });
}

std::string CpuDemSimulation::clump_note(std::int64_t particle) const {
  if (particle < 0 || clump_of_.empty()) return {};
  const std::int32_t c = clump_of_[static_cast<std::size_t>(particle)];
  if (c < 0) return {};
  return fmt::format(" (particle {} is member {} of clumps.bodies[{}])", particle,
                     particle - clump_bodies_[static_cast<std::size_t>(c)].first, c);
}

std::vector<ClumpState> CpuDemSimulation::clump_states() const {
  std::vector<ClumpState> out;
  out.reserve(clump_bodies_.size());
  for (const ClumpBody& body : clump_bodies_) {
    ClumpState s;
    s.mass = body.mass;
    s.principal_moments = body.principal_moments;
    s.centre_of_mass = body.position;
    s.body_orientation = body.orientation;
    s.velocity = body.velocity;
    const Matrix33 r = rotation_matrix(body.orientation);
    s.angular_velocity = angular_velocity_of(r, body.inverse_moments, body.angular_momentum);
    s.angular_momentum = body.angular_momentum;
    s.force = body.force;
    s.torque = body.torque;
    s.orientation = normalised(body.orientation * body.template_in_body);
    const Vec3 centre_arm = rotation_matrix(s.orientation) * body.centre_in_template;
    s.position = body.position - centre_arm;
    s.origin_velocity = body.velocity - cross(s.angular_velocity, centre_arm);
    out.push_back(s);
  }
  return out;
}

std::vector<ClumpBodyState> CpuDemSimulation::read_clump_body_states() const {
  std::vector<ClumpBodyState> out;
  out.reserve(clump_bodies_.size());
  for (const ClumpBody& body : clump_bodies_) {
    out.push_back({body.position, body.orientation, body.velocity, body.angular_momentum});
  }
  return out;
}

std::vector<Clump> CpuDemSimulation::read_clumps() const {
  std::vector<Clump> out = scene_clumps_;
  const std::vector<ClumpState> now = clump_states();
  for (std::size_t c = 0; c < out.size(); ++c) {
    out[c].position = now[c].position;
    out[c].orientation = now[c].orientation;
    out[c].velocity = now[c].origin_velocity;
    out[c].angular_velocity = now[c].angular_velocity;
  }
  return out;
}

}  // namespace reference_cpu

std::vector<ClumpState> cpu_dem_clump_states(const Backend& backend) {
  const auto* simulation = dynamic_cast<const reference_cpu::CpuDemSimulation*>(&backend);
  if (simulation == nullptr) {
    throw std::invalid_argument("cpu_dem_clump_states: the backend is not the CPU reference DEM");
  }
  return simulation->clump_states();
}

}  // namespace touchdown

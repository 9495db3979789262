#pragma once
// The per-bond work of a force evaluation (host and device): one thread per parallel bond
// updates the bond with the shared law (contact/parallel_bond.hpp) at the positions and
// half-step velocities of the current state, and leaves its contribution (force on i, torques on
// i and j) for the particles' gather (add_bonds_to_particle in step_body.hpp), which sums them per particle in the CPU
// reference's order. Runs before every force evaluation (the reference updates all bonds before
// its pair loop, so a bond that breaks frees its pair for the Hertz law in the same step). No
// atomics: each bond writes only its own entries.

#include <cstdint>

#include "layout.hpp"
#include "step_body.hpp"
#include "touchdown/contact/parallel_bond.hpp"

namespace touchdown::cuda_dem {

/// The flag in bending_intact.w: 0 once broken, kBondIntact while intact; kBondIntactRestored for
/// an intact bond whose state was restored from an earlier run and not updated yet (the
/// reference's restored flag, which only the set-up evaluation reads: that evaluation leaves
/// such a state as stored, so a restart continues bitwise; the first update writes kBondIntact).
constexpr double kBondIntact = 1.0;
constexpr double kBondIntactRestored = 2.0;

/// What one bond thread contributes to its block's partial sums.
struct BondThreadTerms {
  double elastic = 0.0;
  double released = 0.0;
  double broke = 0.0;
  double max_frequency_squared = 0.0;
  double break_contact = 0.0;  ///< J: the contact energy that appears at this step's break
};

TD_HOST_DEVICE TD_INLINE ParallelBondState load_bond_state(const DeviceBonds& b, std::uint32_t k) {
  const Double4 n = b.normal_force[k];
  const Double4 s = b.shear_twist[k];
  const Double4 m = b.bending_intact[k];
  ParallelBondState state;
  state.normal = {n.x, n.y, n.z};
  state.normal_force = n.w;
  state.shear_force = {s.x, s.y, s.z};
  state.twisting_moment = s.w;
  state.bending_moment = {m.x, m.y, m.z};
  state.intact = m.w != 0.0;
  return state;
}

TD_HOST_DEVICE TD_INLINE void store_bond_state(const DeviceBonds& b, std::uint32_t k,
                                               const ParallelBondState& s) {
  b.normal_force[k] = {s.normal.x, s.normal.y, s.normal.z, s.normal_force};
  b.shear_twist[k] = {s.shear_force.x, s.shear_force.y, s.shear_force.z, s.twisting_moment};
  b.bending_intact[k] = {s.bending_moment.x, s.bending_moment.y, s.bending_moment.z,
                         s.intact ? kBondIntact : 0.0};
}

/// Updates bond k for a step of length dt (0: the set-up evaluation, which leaves a restored
/// state untouched), as the reference's BondSet::update does for one bond.
template <typename Real>
TD_HOST_DEVICE TD_INLINE void update_bond(const KernelArguments<Real>& a, std::uint32_t parity,
                                          std::uint32_t list_parity, double dt, std::uint32_t k,
                                          BondThreadTerms& t) {
  const RunConstants& c = a.constants;
  const DeviceBonds& b = c.bonds;
  ParallelBondState state = load_bond_state(b, k);
  if (!state.intact) return;  // its contribution was zeroed when it broke
  const ParticleBuffer<Real>& s = a.state[parity];
  const OrderedBuffer<Real>& o = a.list[list_parity];
  const std::uint32_t ki = o.sorted_of_identity[b.particle_i[k]];
  const std::uint32_t kj = o.sorted_of_identity[b.particle_j[k]];
  const Double4 pi = s.position_radius[ki];
  const Double4 pj = s.position_radius[kj];
  BondKinematics kin;
  double lever_i = 0.0;
  double lever_j = 0.0;
  const Double4 zero{0.0, 0.0, 0.0, 0.0};
  const Vec3 offset = separation(position_of(pi), position_of(pj), c);
  if (!bond_kinematics(offset, pi.w, pj.w,
                       to_vec3(s.velocity[ki]), to_vec3(s.velocity[kj]),
                       to_vec3(s.angular_velocity[ki]), to_vec3(s.angular_velocity[kj]), kin,
                       lever_i, lever_j)) {
    // Coincident centres: no bond frame. The overlap check of the step reports the pair.
    b.force[k] = zero;
    b.torque_i[k] = zero;
    b.torque_j[k] = zero;
    return;
  }
  BondResponse r;
  if (dt == 0.0 && b.bending_intact[k].w == kBondIntactRestored) {
    // The set-up evaluation of a restored bond: the stored state's forces, the state untouched
    // (as the reference's BondSet::update).
    r = restored_bond_response(b.properties[k], kin, state);
  } else {
    r = update_parallel_bond(b.properties[k], kin, state, dt);
    store_bond_state(b, k, state);
  }
  if (r.broke) {
    b.force[k] = zero;
    b.torque_i[k] = zero;
    b.torque_j[k] = zero;
    t.released = r.released_energy;
    t.broke = 1.0;
    if (b.contact_in_parallel == 0u) {
      // The pair goes back to the Hertz law at this overlap in this step: its normal elastic
      // energy appears with no work done for it (docs/theory/bonds.md, "Energy"). The
      // reference books the pair loop's own double; this is the same expression
      // (sphere_sphere_contact's overlap and R*, then hertz_mindlin.hpp's spring force and
      // 0.4 F delta), in double in both modes. The tangential and rolling springs restart from
      // zero history (cleared while bonded), so they bring nothing.
      SphereContact contact;
      const Vec3 still{};
      if (sphere_sphere_contact(offset, pi.w, pj.w, 1.0, 1.0, still, still, still, still,
                                contact)) {
        const PairProperties& pair =
            c.pair_table[static_cast<std::size_t>(o.material_id[ki].x) *
                             static_cast<std::size_t>(c.material_count) +
                         static_cast<std::size_t>(o.material_id[kj].x)];
        const double delta = contact.kinematics.overlap;
        const double normal_stiffness =
            2.0 * pair.effective_youngs_modulus *
            contact_sqrt(contact.kinematics.effective_radius * delta);
        const double spring_force = (2.0 / 3.0) * normal_stiffness * delta;
        t.break_contact = 0.4 * spring_force * delta;
      }
    }
    return;
  }
  const Vec3 arm = cross(kin.normal, r.shear_force);
  const Vec3 ti = lever_i * arm + r.moment;
  const Vec3 tj = lever_j * arm - r.moment;
  b.force[k] = {r.force.x, r.force.y, r.force.z, 0.0};
  b.torque_i[k] = {ti.x, ti.y, ti.z, 0.0};
  b.torque_j[k] = {tj.x, tj.y, tj.z, 0.0};
  t.elastic = r.elastic_energy;
  t.max_frequency_squared = b.frequency_squared[k];
}

}  // namespace touchdown::cuda_dem

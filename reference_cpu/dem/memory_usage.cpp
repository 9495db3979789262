#include <stdexcept>

#include "cpu_dem_simulation.hpp"

namespace touchdown {
namespace reference_cpu {
namespace {

template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

MemoryUsage CpuDemSimulation::memory_usage() const {
  MemoryUsage m;
  const auto add = [&m](const char* name, std::size_t bytes) { m.arrays.push_back({name, bytes}); };
  add("particles: position, velocity, angular velocity, force, torque",
      bytes_of(position_) + bytes_of(velocity_) + bytes_of(angular_velocity_) + bytes_of(force_) +
          bytes_of(torque_));
  add("particles: radius, mass, inverse mass, inverse inertia, material",
      bytes_of(radius_) + bytes_of(mass_) + bytes_of(inverse_mass_) + bytes_of(inverse_inertia_) +
          bytes_of(material_));
  add("particles: position at the last neighbour build", bytes_of(position_at_build_));
  add("pairs: rows, partners, images, transpose",
      pairs_.memory_bytes() - bytes_of(pairs_.history) - bytes_of(pairs_.rolling_history));
  add("pairs: tangential history", bytes_of(pairs_.history));
  if (!pairs_.rolling_history.empty()) {
    add("pairs: rolling history", bytes_of(pairs_.rolling_history));
  }
  add("pairs: force contributions for the gather", bytes_of(contributions_));
  add("pairs: row starts before a rebuild", bytes_of(previous_row_start_));
  add("pairs: rolling torques", bytes_of(rolling_torques_));
  add("walls: candidates and history", walls_.memory_bytes());
  add("cell list", finder_.memory_bytes());
  add("bonds: list, properties, state, contributions, rows", bonds_.memory_bytes());
  add("absorbing boundary particles", absorbing_.memory_bytes());
  add("capsule walls: chains, histories, contributions, contact records",
      capsules_.memory_bytes());
  if (!clump_bodies_.empty()) {
    add("clumps: bodies, members' clump, body offset, arm and loads",
        bytes_of(clump_bodies_) + bytes_of(clump_of_) + bytes_of(member_body_offset_) +
            bytes_of(member_arm_) + bytes_of(member_loads_) + bytes_of(clump_blocks_) +
            bytes_of(clump_kick_blocks_));
  }
  add("block partial sums",
      bytes_of(pair_blocks_) + bytes_of(gather_blocks_) + bytes_of(plane_force_blocks_));
  return m;
}

}  // namespace reference_cpu

MemoryUsage cpu_dem_memory_usage(const Backend& backend) {
  const auto* simulation = dynamic_cast<const reference_cpu::CpuDemSimulation*>(&backend);
  if (simulation == nullptr) {
    throw std::invalid_argument("cpu_dem_memory_usage: the backend is not the CPU reference DEM");
  }
  return simulation->memory_usage();
}

}  // namespace touchdown

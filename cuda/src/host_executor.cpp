// The host emulation of the CUDA DEM kernels: the same per-particle bodies (step_body.hpp,
// neighbour_body.hpp) run in plain loops over "blocks" of kBlockSize particles, with std::sort
// standing in for the CUB radix sort (both stable by key, so the order is the same).

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "bond_body.hpp"
#include "capsule_body.hpp"
#include "clump_body.hpp"
#include "executor.hpp"
#include "mesh_body.hpp"
#include "neighbour_body.hpp"
#include "step_body.hpp"

namespace touchdown::cuda_dem {
namespace {

template <typename Real>
class HostExecutor final : public Executor<Real> {
 public:
  std::string description() const override { return "host emulation of the CUDA kernels"; }
  bool on_device() const override { return false; }

  void* allocate(std::size_t bytes) override {
    const std::size_t rounded = (std::max<std::size_t>(bytes, 1) + 63) / 64 * 64;
    void* p = std::aligned_alloc(64, rounded);
    if (p == nullptr) throw std::bad_alloc();
    std::memset(p, 0, rounded);
    return p;
  }
  void release(void* pointer) noexcept override { std::free(pointer); }
  void upload(void* d, const void* s, std::size_t bytes) override {
    if (bytes > 0) std::memcpy(d, s, bytes);
  }
  void download(void* d, const void* s, std::size_t bytes) override {
    if (bytes > 0) std::memcpy(d, s, bytes);
  }
  void fill_bytes(void* d, int value, std::size_t bytes) override {
    if (bytes > 0) std::memset(d, value, bytes);
  }
  void copy(void* d, const void* s, std::size_t bytes) override {
    if (bytes > 0) std::memmove(d, s, bytes);
  }
  std::size_t bytes_allocated() const override { return 0; }
  void* allocate_host(std::size_t bytes) override { return allocate(bytes); }
  void release_host(void* pointer) noexcept override { std::free(pointer); }
  void upload_queued(void* d, const void* s, std::size_t bytes) override { upload(d, s, bytes); }
  void download_queued(void* d, const void* s, std::size_t bytes) override {
    download(d, s, bytes);
  }

  void bind(const KernelArguments<Real>& arguments) override { a_ = arguments; }

  void rebuild() override {
    DeviceControl& control = *a_.control;
    if (control.halt_reason != kHaltNone) return;
    const RunConstants& c = a_.constants;
    const std::uint32_t n = c.particle_count;
    const std::uint32_t parity = control.state_parity;
    const std::uint32_t list_parity = control.list_parity;
    Vec3 lower{1e300, 1e300, 1e300};
    Vec3 upper{-1e300, -1e300, -1e300};
    for (std::uint32_t k = 0; k < n; ++k) {
      Vec3 x = position_of(a_.state[parity].position_radius[k]);
      wrap_into_box(x, c);
      lower = {std::min(lower.x, x.x), std::min(lower.y, x.y), std::min(lower.z, x.z)};
      upper = {std::max(upper.x, x.x), std::max(upper.y, x.y), std::max(upper.z, x.z)};
    }
    if (n == 0) lower = upper = Vec3{};
    control.grid = compute_grid(c, lower, upper);
    for (std::uint32_t k = 0; k < n; ++k) compute_cell_key(a_, parity, k);
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) {
      return a_.cell_key[p] < a_.cell_key[q];
    });
    for (std::uint32_t k = 0; k < n; ++k) {
      a_.order_sorted[k] = order[k];
      a_.cell_key_sorted[k] = a_.cell_key[order[k]];
    }
    std::fill(a_.pending_offset, a_.pending_offset + c.block_count, 0.0);
    for (std::uint32_t k = 0; k < n; ++k) {
      a_.pending_offset[k / kBlockSize] += permute_particle(a_, parity, list_parity, k);
    }
    std::fill(a_.cell_start, a_.cell_start + c.cell_capacity, ~0u);
    for (std::uint32_t k = 0; k < n; ++k) mark_cell_range(a_, k);
    std::uint32_t max_found = 0;
    for (std::uint32_t k = 0; k < n; ++k) {
      max_found = std::max(max_found, build_row(a_, parity, list_parity, control.step, k));
    }
    control.max_count = max_found;
    if (max_found > c.capacity) {
      control.halt_reason = kHaltListOverflow;
      return;
    }
    for (std::uint32_t b = 0; b < c.block_count; ++b) {
      a_.accumulated[b * kAccumulatedTermCount + kPotentialOffset] += a_.pending_offset[b];
    }
    finish_rebuild(control);
  }

  void initial_evaluation() override {
    evaluate<StepMode::initial>();
    evaluate_clumps<StepMode::initial>();
    finish_evaluation(*a_.control);
  }

  void steps(std::int64_t fused_steps, bool with_drift, bool with_final) override {
    if (with_drift) {
      evaluate<StepMode::drift>();
      evaluate_clumps<StepMode::drift>();
      after_position_update();
    }
    for (std::int64_t s = 0; s < fused_steps; ++s) {
      evaluate<StepMode::fused>();
      evaluate_clumps<StepMode::fused>();
      after_position_update();
    }
    if (with_final) {
      evaluate<StepMode::final_kick>();
      evaluate_clumps<StepMode::final_kick>();
      finish_evaluation(*a_.control);
    }
  }

  void reduce(double* out) override {
    const RunConstants& c = a_.constants;
    const std::size_t total = reduced_size(c.plane_count);
    std::fill(out, out + total, 0.0);
    for (std::uint32_t b = 0; b < summed_block_count(c); ++b) {  // particles', then clumps'
      for (int t = 0; t < kAccumulatedTermCount; ++t) {
        const double v = a_.accumulated[b * kAccumulatedTermCount + t];
        out[t] = is_max_term_accumulated(t) ? std::max(out[t], v) : out[t] + v;
      }
      for (int t = 0; t < kInstantTermCount; ++t) {
        const double v = a_.instant[b * kInstantTermCount + t];
        double& o = out[kAccumulatedTermCount + t];
        o = is_max_term_instant(t) ? std::max(o, v) : o + v;
      }
      for (int p = 0; p < 3 * c.plane_count && b < c.block_count; ++p) {
        out[kAccumulatedTermCount + kInstantTermCount + p] +=
            a_.plane_force[b * 3 * static_cast<std::uint32_t>(c.plane_count) + p];
      }
    }
  }

  void reduce_queued(double* out) override { reduce(out); }

  void synchronize() override {}

 private:
  void after_position_update() {
    if (decide_after_position_update(*a_.control, a_.constants)) rebuild();
  }

  template <StepMode kMode>
  void evaluate() {
    DeviceControl& control = *a_.control;
    if (control.halt_reason != kHaltNone) return;
    const RunConstants& c = a_.constants;
    const std::uint32_t n = c.particle_count;
    const std::uint32_t parity = control.state_parity;
    const std::uint32_t list_parity = control.list_parity;
    const std::int64_t step = control.step;
    const std::uint32_t planes = static_cast<std::uint32_t>(c.plane_count);
    const bool extras = has_extras(c);  // as the device chooses its kernel instantiation
    if constexpr (kMode != StepMode::drift) {
      const double dt = kMode == StepMode::initial ? 0.0 : c.time_step;
      if (c.meshes.count != 0) {
        evaluate_meshes(parity, list_parity, step, dt);
        if (control.halt_reason != kHaltNone) return;
      }
      if (c.capsules.count != 0) {  // after the meshes, as in the reference
        evaluate_capsules(parity, list_parity, step, dt);
        if (control.halt_reason != kHaltNone) return;
      }
      update_bonds(parity, list_parity, dt);
    }
    for (std::uint32_t b = 0; b < c.block_count; ++b) {
      double accumulated[kAccumulatedTermCount] = {};
      double instant[kInstantTermCount] = {};
      std::vector<Vec3> plane_force(planes);
      const std::uint32_t first = b * static_cast<std::uint32_t>(kBlockSize);
      const std::uint32_t last = std::min(n, first + static_cast<std::uint32_t>(kBlockSize));
      for (std::uint32_t k = first; k < last; ++k) {
        ThreadTerms t;
        if (extras) {
          step_particle<Real, kMode, true>(a_, parity, list_parity, step, k, t);
        } else {
          step_particle<Real, kMode, false>(a_, parity, list_parity, step, k, t);
        }
        if (t.rebuild) control.rebuild_requested = 1u;
        if (t.blow_up != ~0ull) {
          control.blow_up_key = std::min(control.blow_up_key, t.blow_up);
          control.halt_reason = kHaltBlowUp;
        }
        if (t.wall_overflow && control.halt_reason == kHaltNone) {
          control.halt_reason = kHaltWallOverflow;
        }
        for (int q = 0; q < kAccumulatedTermCount; ++q) {
          accumulated[q] = is_max_term_accumulated(q) ? std::max(accumulated[q], t.accumulated[q])
                                                      : accumulated[q] + t.accumulated[q];
        }
        for (int q = 0; q < kInstantTermCount; ++q) {
          instant[q] = is_max_term_instant(q) ? std::max(instant[q], t.instant[q])
                                              : instant[q] + t.instant[q];
        }
        for (std::uint32_t p = 0; p < planes; ++p) {
          plane_force[p] += wall_force_on(t, static_cast<std::int32_t>(p));
        }
      }
      if constexpr (kMode != StepMode::drift) {
        for (int q = 0; q < kAccumulatedTermCount; ++q) {
          double& o = a_.accumulated[b * kAccumulatedTermCount + q];
          o = is_max_term_accumulated(q) ? std::max(o, accumulated[q]) : o + accumulated[q];
        }
        if constexpr (kMode != StepMode::fused) {
          for (int q = 0; q < kInstantTermCount; ++q) {
            a_.instant[b * kInstantTermCount + q] = instant[q];
          }
          for (std::uint32_t p = 0; p < planes; ++p) {
            double* o = a_.plane_force + (b * planes + p) * 3;
            o[0] = plane_force[p].x;
            o[1] = plane_force[p].y;
            o[2] = plane_force[p].z;
          }
        }
      }
    }
  }

  /// The clump kernel (clump_body.hpp): every clump once, after the step kernel of the same
  /// mode; its partial sums in the blocks after the particles'.
  template <StepMode kMode>
  void evaluate_clumps() {
    DeviceControl& control = *a_.control;
    const RunConstants& c = a_.constants;
    if (c.clumps.count == 0u || control.halt_reason != kHaltNone) return;
    const std::uint32_t parity = control.state_parity;
    const std::uint32_t list_parity = control.list_parity;
    const std::int64_t step = control.step;
    for (std::uint32_t b = 0; b < c.clumps.block_count; ++b) {
      double accumulated[kAccumulatedTermCount] = {};
      double instant[kInstantTermCount] = {};
      const std::uint32_t first = b * static_cast<std::uint32_t>(kBlockSize);
      const std::uint32_t last =
          std::min(c.clumps.count, first + static_cast<std::uint32_t>(kBlockSize));
      for (std::uint32_t q = first; q < last; ++q) {
        ThreadTerms t;
        step_clump<Real, kMode>(a_, parity, list_parity, step, q, t);
        if (t.rebuild) control.rebuild_requested = 1u;
        if (t.blow_up != ~0ull) {
          control.blow_up_key = std::min(control.blow_up_key, t.blow_up);
          control.halt_reason = kHaltBlowUp;
        }
        for (int term = 0; term < kAccumulatedTermCount; ++term) {
          accumulated[term] += t.accumulated[term];
        }
        for (int term = 0; term < kInstantTermCount; ++term) instant[term] += t.instant[term];
      }
      const std::size_t block = c.block_count + b;
      if constexpr (kMode != StepMode::drift) {
        for (int term = 0; term < kAccumulatedTermCount; ++term) {
          double& o = a_.accumulated[block * kAccumulatedTermCount + term];
          o = is_max_term_accumulated(term) ? std::max(o, accumulated[term]) : o + accumulated[term];
        }
        if constexpr (kMode != StepMode::fused) {
          for (int term = 0; term < kInstantTermCount; ++term) {
            a_.instant[block * kInstantTermCount + term] = instant[term];
          }
        }
      }
    }
  }

  /// The mesh kernel: every particle once, in sorted order (the pool places differ from the
  /// device's, the results do not).
  void evaluate_meshes(std::uint32_t parity, std::uint32_t list_parity, std::int64_t step,
                       double dt) {
    DeviceControl& control = *a_.control;
    const std::uint32_t mesh_parity = control.mesh_parity;
    const auto take = [&](int which, std::uint32_t amount) {
      std::uint32_t& counter =
          which == 0 ? control.mesh_used[1u - mesh_parity] : control.mesh_contributions;
      const std::uint32_t first = counter;
      counter += amount;
      return first;
    };
    bool overflow = false;
    // The scan kernel's triangle boxes and clear of every new slot, before any particle's
    // contacts (as on the device).
    for (std::uint32_t t = 0; t < a_.constants.meshes.triangle_total; ++t) {
      mesh_triangle_box(a_.constants.meshes, t);
    }
    for (std::uint32_t k = 0; k < a_.constants.particle_count; ++k) {
      clear_wall_slots(a_.constants.meshes.slot[1u - mesh_parity], a_.constants.meshes.count,
                       a_.constants.particle_count, k);
    }
    for (std::uint32_t k = 0; k < a_.constants.particle_count; ++k) {
      MeshThreadTerms t;
      evaluate_mesh_particle(a_, parity, list_parity, mesh_parity, dt, k, t, take);
      if (t.candidates_overflow && control.halt_reason == kHaltNone) {
        control.halt_reason = kHaltMeshCandidates;
      }
      if (t.pool_overflow) {
        overflow = true;
        control.mesh_needed = std::max(control.mesh_needed, t.needed);
      }
      if (t.alarm != ~0ull) {
        control.mesh_alarm = std::min(control.mesh_alarm, t.alarm);
        const auto identity = static_cast<std::int32_t>((t.alarm >> 16) & 0x7fffffffull);
        control.blow_up_key =
            std::min(control.blow_up_key, blow_up_key(step, kBlowUpMesh, identity));
        if (control.halt_reason == kHaltNone) control.halt_reason = kHaltBlowUp;
      }
    }
    if (overflow) control.halt_reason = kHaltMeshPoolOverflow;
    finish_mesh_evaluation(control, a_.constants.capsules.count != 0);
  }

  /// The capsule kernel: every particle once, in sorted order (as evaluate_meshes).
  void evaluate_capsules(std::uint32_t parity, std::uint32_t list_parity, std::int64_t step,
                         double dt) {
    DeviceControl& control = *a_.control;
    const std::uint32_t capsule_parity = control.capsule_parity;
    const auto take = [&](int which, std::uint32_t amount) {
      std::uint32_t& counter =
          which == 0 ? control.capsule_used[1u - capsule_parity] : control.capsule_contributions;
      const std::uint32_t first = counter;
      counter += amount;
      return first;
    };
    bool overflow = false;
    for (std::uint32_t k = 0; k < a_.constants.particle_count; ++k) {  // as evaluate_meshes
      clear_wall_slots(a_.constants.capsules.slot[1u - capsule_parity],
                       a_.constants.capsules.count, a_.constants.particle_count, k);
    }
    for (std::uint32_t k = 0; k < a_.constants.particle_count; ++k) {
      CapsuleThreadTerms t;
      evaluate_capsule_particle(a_, parity, list_parity, capsule_parity, dt, k, t, take);
      if (t.candidates_overflow && control.halt_reason == kHaltNone) {
        control.halt_reason = kHaltCapsuleCandidates;
      }
      if (t.pool_overflow) {
        overflow = true;
        control.capsule_needed = std::max(control.capsule_needed, t.needed);
      }
      if (t.alarm != ~0ull) {
        control.capsule_alarm = std::min(control.capsule_alarm, t.alarm);
        const auto identity = static_cast<std::int32_t>((t.alarm >> 16) & 0x7fffffffull);
        control.blow_up_key =
            std::min(control.blow_up_key, blow_up_key(step, kBlowUpMesh, identity));
        if (control.halt_reason == kHaltNone) control.halt_reason = kHaltBlowUp;
      }
    }
    if (overflow) control.halt_reason = kHaltCapsulePoolOverflow;
    finish_capsule_evaluation(control, a_.constants.meshes.count != 0);
  }

  /// The per-bond kernel: every bond once, block partial sums as on the device.
  void update_bonds(std::uint32_t parity, std::uint32_t list_parity, double dt) {
    const DeviceBonds& bonds = a_.constants.bonds;
    for (std::uint32_t b = 0; b < bonds.block_count; ++b) {
      BondThreadTerms sum;
      const std::uint32_t first = b * static_cast<std::uint32_t>(kBlockSize);
      const std::uint32_t last = std::min(bonds.count, first + static_cast<std::uint32_t>(kBlockSize));
      for (std::uint32_t k = first; k < last; ++k) {
        BondThreadTerms t;
        update_bond(a_, parity, list_parity, dt, k, t);
        sum.elastic += t.elastic;
        sum.released += t.released;
        sum.broke += t.broke;
        sum.max_frequency_squared = std::max(sum.max_frequency_squared, t.max_frequency_squared);
        sum.break_contact += t.break_contact;
      }
      double* o = bonds.partial + static_cast<std::size_t>(b) * kBondTermCount;
      o[kBondElastic] = sum.elastic;
      o[kBondReleased] += sum.released;
      o[kBondBroken] += sum.broke;
      o[kBondMaxFrequency] = std::max(o[kBondMaxFrequency], sum.max_frequency_squared);
      o[kBondBreakContact] += sum.break_contact;
    }
  }

  KernelArguments<Real> a_{};
};

}  // namespace

template <typename Real>
std::unique_ptr<Executor<Real>> make_host_executor() {
  return std::make_unique<HostExecutor<Real>>();
}

template std::unique_ptr<Executor<double>> make_host_executor<double>();
template std::unique_ptr<Executor<float>> make_host_executor<float>();

}  // namespace touchdown::cuda_dem

#pragma once
// The step kernels: one thread per particle runs step_particle (step_body.hpp), then the block
// publishes its flags and partial sums, and the last block takes the step's decision. Included by
// step_kernels_double.cu (compiled without FMA contraction, like the CPU reference, so that double
// precision reproduces it bitwise) and step_kernels_float.cu (the mixed-precision mode: the float
// contact law, FMA allowed).

#include "bond_body.hpp"
#include "capsule_body.hpp"
#include "clump_body.hpp"
#include "device_common.cuh"
#include "device_launch.hpp"
#include "mesh_body.hpp"
#include "neighbour_body.hpp"
#include "step_body.hpp"

namespace touchdown::cuda_dem {

/// Blocks per multiprocessor the step kernel is compiled for (a register cap; build option
/// TOUCHDOWN_CUDA_STEP_MIN_BLOCKS, default 3: 168 registers at 128 threads per block).
#if defined(TOUCHDOWN_CUDA_STEP_MIN_BLOCKS)
constexpr int kStepMinBlocks = TOUCHDOWN_CUDA_STEP_MIN_BLOCKS;
#else
constexpr int kStepMinBlocks = 3;
#endif
/// The same for the mixed-precision step kernel (float contact law). Its fused step needs 146
/// registers uncapped, which still gives 3 blocks of 128; capped at 4 blocks (128 registers) it
/// compiles without spills (ptxas, sm_90): 16 resident warps per multiprocessor instead of 12
/// (docs/performance-cuda.md, run 5). Build option TOUCHDOWN_CUDA_STEP_MIN_BLOCKS_MIXED; by
/// default 4 for the default block of 128 and 3 blocks, else the double kernel's cap (the tuning
/// variants of other block sizes keep one cap for both).
#if defined(TOUCHDOWN_CUDA_STEP_MIN_BLOCKS_MIXED)
constexpr int kStepMinBlocksMixed = TOUCHDOWN_CUDA_STEP_MIN_BLOCKS_MIXED;
#else
constexpr int kStepMinBlocksMixed = kBlockSize == 128 && kStepMinBlocks == 3 ? 4 : kStepMinBlocks;
#endif
/// The cap of one instantiation: the mixed cap for the mixed fused and drift steps (the bulk of
/// an advance); the final and initial evaluations keep the double kernel's cap, under which
/// their extra bookkeeping (energies, plane forces) spills 20 B instead of about 600 B at 128
/// registers (they run once per advance, but a coupled landing advances one step at a time).
template <typename Real, StepMode kMode>
constexpr int step_min_blocks() {
  return sizeof(Real) == sizeof(float) && (kMode == StepMode::fused || kMode == StepMode::drift)
             ? kStepMinBlocksMixed
             : kStepMinBlocks;
}

/// One step mode over all particles. The last block to finish takes the step's single-thread
/// decision: after a position update, flip the buffers, count the step and set the graph's IF
/// condition for the rebuild (`use_handle`); after a final or initial evaluation, flip the
/// buffers.
template <typename Real, StepMode kMode, bool kExtras>
__global__ void __launch_bounds__(kBlockSize, step_min_blocks<Real, kMode>())
    step_kernel(const KernelArguments<Real> a, cudaGraphConditionalHandle handle, int use_handle) {
  DeviceControl* control = a.control;
  if (!block_halted(control)) {
    const std::uint32_t parity = control->state_parity;
    const std::uint32_t list_parity = control->list_parity;
    const std::int64_t step = control->step;
    const std::uint32_t k = blockIdx.x * kBlockSize + threadIdx.x;
    ThreadTerms t;
    if (k < a.constants.particle_count) {
      step_particle<Real, kMode, kExtras>(a, parity, list_parity, step, k, t);
    }
    if (__syncthreads_or(t.rebuild ? 1 : 0) != 0 && threadIdx.x == 0) {
      control->rebuild_requested = 1u;
    }
    if (t.blow_up != ~0ull) {
      atomicMin(&control->blow_up_key, t.blow_up);
      atomicExch(&control->halt_reason, static_cast<std::uint32_t>(kHaltBlowUp));
    }
    if (t.wall_overflow) raise_halt(control, kHaltWallOverflow);
    if constexpr (kMode != StepMode::drift) {
      const std::size_t b = blockIdx.x;
      block_reduce<kAccumulatedTermCount, kMaxFrequencySquared>(t.accumulated);
      if (threadIdx.x == 0) {
        double* o = a.accumulated + b * kAccumulatedTermCount;
#pragma unroll
        for (int q = 0; q < kAccumulatedTermCount; ++q) {
          o[q] =
              is_max_term_accumulated(q) ? fmax(o[q], t.accumulated[q]) : o[q] + t.accumulated[q];
        }
      }
      if constexpr (kMode != StepMode::fused) {
        block_reduce<kInstantTermCount, kMaxOverlapFraction>(t.instant);
        if (threadIdx.x == 0) {
          double* o = a.instant + b * kInstantTermCount;
#pragma unroll
          for (int q = 0; q < kInstantTermCount; ++q) o[q] = t.instant[q];
        }
        const std::int32_t planes = a.constants.plane_count;
        for (std::int32_t p = 0; p < planes; ++p) {
          const Vec3 f = wall_force_on(t, p);
          double v[3] = {f.x, f.y, f.z};
          block_reduce<3, -1>(v);
          if (threadIdx.x == 0) {
            double* o = a.plane_force + (b * static_cast<std::size_t>(planes) + p) * 3;
            o[0] = v[0];
            o[1] = v[1];
            o[2] = v[2];
          }
        }
      }
    }
  }
  // With clumps the clump kernel, which runs next, takes the decision (clump_kernel).
  if (last_block_done(control) && threadIdx.x == 0 && a.constants.clumps.count == 0u) {
    if constexpr (kMode == StepMode::drift || kMode == StepMode::fused) {
      const bool rebuild = decide_after_position_update(*control, a.constants);
      if (use_handle != 0) cudaGraphSetConditional(handle, rebuild ? 1u : 0u);
    } else {
      finish_evaluation(*control);
    }
  }
}

/// One thread per rigid clump (clump_body.hpp), after the step kernel of the same mode: the
/// member loads summed, the kicks, the rotation and the members placed; the block's partial sums
/// in the blocks after the particles' (summed_block_count). The last block takes the step's
/// decision in the step kernel's place.
template <typename Real, StepMode kMode>
__global__ void __launch_bounds__(kBlockSize)
    clump_kernel(const KernelArguments<Real> a, cudaGraphConditionalHandle handle, int use_handle) {
  DeviceControl* control = a.control;
  if (!block_halted(control)) {
    const std::uint32_t parity = control->state_parity;
    const std::uint32_t list_parity = control->list_parity;
    const std::int64_t step = control->step;
    const std::uint32_t q = blockIdx.x * kBlockSize + threadIdx.x;
    ThreadTerms t;
    if (q < a.constants.clumps.count) step_clump<Real, kMode>(a, parity, list_parity, step, q, t);
    if (__syncthreads_or(t.rebuild ? 1 : 0) != 0 && threadIdx.x == 0) {
      control->rebuild_requested = 1u;
    }
    if (t.blow_up != ~0ull) {
      atomicMin(&control->blow_up_key, t.blow_up);
      atomicExch(&control->halt_reason, static_cast<std::uint32_t>(kHaltBlowUp));
    }
    if constexpr (kMode != StepMode::drift) {
      const std::size_t b = a.constants.block_count + blockIdx.x;
      block_reduce<kAccumulatedTermCount, kMaxFrequencySquared>(t.accumulated);
      if (threadIdx.x == 0) {
        double* o = a.accumulated + b * kAccumulatedTermCount;
#pragma unroll
        for (int r = 0; r < kAccumulatedTermCount; ++r) {
          o[r] =
              is_max_term_accumulated(r) ? fmax(o[r], t.accumulated[r]) : o[r] + t.accumulated[r];
        }
      }
      if constexpr (kMode != StepMode::fused) {
        block_reduce<kInstantTermCount, kMaxOverlapFraction>(t.instant);
        if (threadIdx.x == 0) {
          double* o = a.instant + b * kInstantTermCount;
#pragma unroll
          for (int r = 0; r < kInstantTermCount; ++r) o[r] = t.instant[r];
        }
      }
    }
  }
  if (last_block_done(control) && threadIdx.x == 0) {
    if constexpr (kMode == StepMode::drift || kMode == StepMode::fused) {
      const bool rebuild = decide_after_position_update(*control, a.constants);
      if (use_handle != 0) cudaGraphSetConditional(handle, rebuild ? 1u : 0u);
    } else {
      finish_evaluation(*control);
    }
  }
}

template <typename Real>
const void* clump_kernel_function_impl(StepMode mode) {
  switch (mode) {
    case StepMode::drift:
      return reinterpret_cast<const void*>(&clump_kernel<Real, StepMode::drift>);
    case StepMode::fused:
      return reinterpret_cast<const void*>(&clump_kernel<Real, StepMode::fused>);
    case StepMode::final_kick:
      return reinterpret_cast<const void*>(&clump_kernel<Real, StepMode::final_kick>);
    case StepMode::initial:
      return reinterpret_cast<const void*>(&clump_kernel<Real, StepMode::initial>);
  }
  return nullptr;
}

template <typename Real>
void launch_clumps_impl(StepMode mode, const KernelArguments<Real>& a, cudaStream_t stream) {
  if (a.constants.clumps.count == 0u) return;
  const dim3 grid(a.constants.clumps.block_count);
  const dim3 block(kBlockSize);
  const cudaGraphConditionalHandle none{};
  switch (mode) {
    case StepMode::drift:
      clump_kernel<Real, StepMode::drift><<<grid, block, 0, stream>>>(a, none, 0);
      break;
    case StepMode::fused:
      clump_kernel<Real, StepMode::fused><<<grid, block, 0, stream>>>(a, none, 0);
      break;
    case StepMode::final_kick:
      clump_kernel<Real, StepMode::final_kick><<<grid, block, 0, stream>>>(a, none, 0);
      break;
    case StepMode::initial:
      clump_kernel<Real, StepMode::initial><<<grid, block, 0, stream>>>(a, none, 0);
      break;
  }
  TD_CUDA(cudaGetLastError());
}

/// One thread per parallel bond (bond_body.hpp); the block's partial sums in a fixed order.
/// Runs before every force evaluation; dt = 0 at the set-up evaluation.
template <typename Real>
__global__ void __launch_bounds__(kBlockSize) bond_kernel(const KernelArguments<Real> a, double dt) {
  if (block_halted(a.control)) return;
  const DeviceBonds& bonds = a.constants.bonds;
  const std::uint32_t k = blockIdx.x * kBlockSize + threadIdx.x;
  BondThreadTerms t;
  if (k < bonds.count) {
    update_bond(a, a.control->state_parity, a.control->list_parity, dt, k, t);
  }
  double v[kBondTermCount] = {t.elastic, t.released, t.broke, t.max_frequency_squared,
                              t.break_contact};
  block_reduce<kBondTermCount, kBondMaxFrequency>(v);
  if (threadIdx.x == 0) {
    double* o = bonds.partial + static_cast<std::size_t>(blockIdx.x) * kBondTermCount;
    o[kBondElastic] = v[kBondElastic];
    o[kBondReleased] += v[kBondReleased];
    o[kBondBroken] += v[kBondBroken];
    o[kBondMaxFrequency] = fmax(o[kBondMaxFrequency], v[kBondMaxFrequency]);
    o[kBondBreakContact] += v[kBondBreakContact];
  }
}

/// The lanes of one warp as the team of evaluate_mesh_particle_team (mesh_body.hpp).
struct WarpMeshTeam {
  static constexpr int size = 32;
  int lane = 0;
  __device__ __forceinline__ void sync() const { __syncwarp(); }
  __device__ __forceinline__ std::uint32_t ballot(bool predicate) const {
    return __ballot_sync(0xffffffffu, predicate ? 1 : 0);
  }
  __device__ __forceinline__ int rank(std::uint32_t mask) const {
    return __popc(mask & ((1u << lane) - 1u));
  }
  __device__ __forceinline__ int count(std::uint32_t mask) const { return __popc(mask); }
};

/// Warps per block of the mesh contact kernel (one listed particle per warp; each warp's scratch
/// in shared memory, 2 x sizeof(MeshScratch) below the 48 KB of static shared memory), and the
/// most blocks it is launched with (the warps loop over the list when it is longer).
constexpr int kMeshWarpsPerBlock = 2;
constexpr int kMeshContactBlockSize = 32 * kMeshWarpsPerBlock;
constexpr std::uint32_t kMeshContactMaxBlocks = 512;
static_assert(kMeshWarpsPerBlock * sizeof(MeshScratch) <= 48 * 1024,
              "mesh contact kernel: scratch above the static shared memory");

/// Pass 1 of the triangle-mesh walls (mesh_body.hpp), one thread per particle: the triangle boxes
/// (grid-stride, mesh_triangle_box), its share of the new slots (clear_wall_slots, by flat index)
/// and the particle's contribution cleared; lists the particle when its centre lies in a grown
/// mesh box (one atomic per warp; the list's order depends on timing, the results do not).
template <typename Real>
__global__ void __launch_bounds__(kBlockSize) mesh_scan_kernel(const KernelArguments<Real> a) {
  DeviceControl* control = a.control;
  if (block_halted(control)) return;
  const std::uint32_t k = blockIdx.x * kBlockSize + threadIdx.x;
  for (std::uint32_t t = k; t < a.constants.meshes.triangle_total; t += gridDim.x * kBlockSize) {
    mesh_triangle_box(a.constants.meshes, t);
  }
  bool near = false;
  if (k < a.constants.particle_count) {
    clear_wall_slots(a.constants.meshes.slot[1u - control->mesh_parity], a.constants.meshes.count,
                     a.constants.particle_count, k);
    near = scan_mesh_particle(a, control->state_parity, control->list_parity,
                              control->mesh_parity, k);
  }
  const std::uint32_t mask = __ballot_sync(0xffffffffu, near ? 1 : 0);
  if (mask == 0u) return;
  const std::uint32_t lane = threadIdx.x & 31u;
  std::uint32_t* list = a.constants.meshes.near;
  std::uint32_t first = 0;
  if (lane == 0u) first = atomicAdd(list, static_cast<std::uint32_t>(__popc(mask)));
  first = __shfl_sync(0xffffffffu, first, 0);
  if (near) list[1u + first + static_cast<std::uint32_t>(__popc(mask & ((1u << lane) - 1u)))] = k;
}

/// Pass 2, one warp per listed particle: its triangle-mesh contacts (mesh_body.hpp). Runs after
/// the scan kernel and before the bond kernel of every force evaluation; dt = 0 at the set-up
/// evaluation. The last block flips the pools and empties the list.
template <typename Real>
__global__ void __launch_bounds__(kMeshContactBlockSize)
    mesh_kernel(const KernelArguments<Real> a, double dt) {
  __shared__ alignas(16) unsigned char scratch[kMeshWarpsPerBlock][sizeof(MeshScratch)];
  DeviceControl* control = a.control;
  const bool halted = block_halted(control);
  if (!halted) {
    const std::uint32_t warp = threadIdx.x >> 5;
    WarpMeshTeam team;
    team.lane = static_cast<int>(threadIdx.x & 31u);
    MeshScratch& s = *reinterpret_cast<MeshScratch*>(scratch[warp]);
    const std::uint32_t* near = a.constants.meshes.near;
    const std::uint32_t listed = near[0];
    const std::uint32_t parity = control->state_parity;
    const std::uint32_t list_parity = control->list_parity;
    const std::uint32_t mesh_parity = control->mesh_parity;
    const std::uint32_t warps = gridDim.x * kMeshWarpsPerBlock;
    const auto take = [control, mesh_parity](int which, std::uint32_t amount) {
      return atomicAdd(which == 0 ? &control->mesh_used[1u - mesh_parity]
                                  : &control->mesh_contributions,
                       amount);
    };
    for (std::uint32_t item = blockIdx.x * kMeshWarpsPerBlock + warp; item < listed;
         item += warps) {
      MeshThreadTerms t;
      evaluate_mesh_particle_team(a, parity, list_parity, mesh_parity, dt, near[1u + item], t,
                                  take, team, s);
      if (t.candidates_overflow) raise_halt(control, kHaltMeshCandidates);
      if (t.alarm != ~0ull) {
        atomicMin(&control->mesh_alarm, t.alarm);
        const auto identity = static_cast<std::int32_t>((t.alarm >> 16) & 0x7fffffffull);
        atomicMin(&control->blow_up_key, blow_up_key(control->step, kBlowUpMesh, identity));
        raise_halt(control, kHaltBlowUp);
      }
      if (t.pool_overflow) {  // wins over the other halts: the evaluation is redone after growing
        atomicMax(&control->mesh_needed, t.needed);
        atomicExch(&control->halt_reason, static_cast<std::uint32_t>(kHaltMeshPoolOverflow));
      }
    }
  }
  if (last_block_done(control) && threadIdx.x == 0) {
    finish_mesh_evaluation(*control, a.constants.capsules.count != 0);
    a.constants.meshes.near[0] = 0u;
  }
}

/// Blocks of the mesh contact kernel: enough warps for a list of every particle up to the cap.
inline std::uint32_t mesh_contact_blocks(const RunConstants& c) {
  const std::uint32_t warps_needed = c.particle_count;
  const std::uint32_t blocks =
      (warps_needed + kMeshWarpsPerBlock - 1u) / static_cast<std::uint32_t>(kMeshWarpsPerBlock);
  return blocks < 1u ? 1u : (blocks > kMeshContactMaxBlocks ? kMeshContactMaxBlocks : blocks);
}

template <typename Real>
void launch_meshes_impl(const KernelArguments<Real>& a, double dt, cudaStream_t stream) {
  mesh_scan_kernel<Real><<<a.constants.block_count, kBlockSize, 0, stream>>>(a);
  TD_CUDA(cudaGetLastError());
  mesh_kernel<Real><<<mesh_contact_blocks(a.constants), kMeshContactBlockSize, 0, stream>>>(a, dt);
  TD_CUDA(cudaGetLastError());
}

/// Warps per block of the capsule contact kernel (one listed particle per warp, each warp's
/// scratch in shared memory below the 48 KB of static shared memory), and its most blocks.
constexpr int kCapsuleWarpsPerBlock = 2;
constexpr int kCapsuleContactBlockSize = 32 * kCapsuleWarpsPerBlock;
constexpr std::uint32_t kCapsuleContactMaxBlocks = 512;
static_assert(kCapsuleWarpsPerBlock * sizeof(CapsuleScratch) <= 48 * 1024,
              "capsule contact kernel: scratch above the static shared memory");

/// Pass 1 of the capsule chain walls (capsule_body.hpp), one thread per particle: clears its
/// share of the new slots (clear_wall_slots) and lists the particle when its centre lies in a
/// grown chain box.
template <typename Real>
__global__ void __launch_bounds__(kBlockSize) capsule_scan_kernel(const KernelArguments<Real> a) {
  DeviceControl* control = a.control;
  if (block_halted(control)) return;
  const std::uint32_t k = blockIdx.x * kBlockSize + threadIdx.x;
  bool near = false;
  if (k < a.constants.particle_count) {
    clear_wall_slots(a.constants.capsules.slot[1u - control->capsule_parity],
                     a.constants.capsules.count, a.constants.particle_count, k);
    near = scan_capsule_particle(a, control->state_parity, control->list_parity,
                                 control->capsule_parity, k);
  }
  const std::uint32_t mask = __ballot_sync(0xffffffffu, near ? 1 : 0);
  if (mask == 0u) return;
  const std::uint32_t lane = threadIdx.x & 31u;
  std::uint32_t* list = a.constants.capsules.near;
  std::uint32_t first = 0;
  if (lane == 0u) first = atomicAdd(list, static_cast<std::uint32_t>(__popc(mask)));
  first = __shfl_sync(0xffffffffu, first, 0);
  if (near) list[1u + first + static_cast<std::uint32_t>(__popc(mask & ((1u << lane) - 1u)))] = k;
}

/// Pass 2, one warp per listed particle: its capsule contacts (capsule_body.hpp). Runs after the
/// mesh kernels and before the bond kernel of every force evaluation; dt = 0 at the set-up
/// evaluation. The last block flips the pools (the capsule pools, and the mesh pools whose flip
/// the mesh kernel deferred) and empties the list.
template <typename Real>
__global__ void __launch_bounds__(kCapsuleContactBlockSize)
    capsule_kernel(const KernelArguments<Real> a, double dt) {
  __shared__ alignas(16) unsigned char scratch[kCapsuleWarpsPerBlock][sizeof(CapsuleScratch)];
  DeviceControl* control = a.control;
  const bool halted = block_halted(control);
  if (!halted) {
    const std::uint32_t warp = threadIdx.x >> 5;
    WarpMeshTeam team;
    team.lane = static_cast<int>(threadIdx.x & 31u);
    CapsuleScratch& s = *reinterpret_cast<CapsuleScratch*>(scratch[warp]);
    const std::uint32_t* near = a.constants.capsules.near;
    const std::uint32_t listed = near[0];
    const std::uint32_t parity = control->state_parity;
    const std::uint32_t list_parity = control->list_parity;
    const std::uint32_t capsule_parity = control->capsule_parity;
    const std::uint32_t warps = gridDim.x * kCapsuleWarpsPerBlock;
    const auto take = [control, capsule_parity](int which, std::uint32_t amount) {
      return atomicAdd(which == 0 ? &control->capsule_used[1u - capsule_parity]
                                  : &control->capsule_contributions,
                       amount);
    };
    for (std::uint32_t item = blockIdx.x * kCapsuleWarpsPerBlock + warp; item < listed;
         item += warps) {
      CapsuleThreadTerms t;
      evaluate_capsule_particle_team(a, parity, list_parity, capsule_parity, dt, near[1u + item],
                                     t, take, team, s);
      if (t.candidates_overflow) raise_halt(control, kHaltCapsuleCandidates);
      if (t.alarm != ~0ull) {
        atomicMin(&control->capsule_alarm, t.alarm);
        const auto identity = static_cast<std::int32_t>((t.alarm >> 16) & 0x7fffffffull);
        atomicMin(&control->blow_up_key, blow_up_key(control->step, kBlowUpMesh, identity));
        raise_halt(control, kHaltBlowUp);
      }
      if (t.pool_overflow) {  // wins over the other halts: the evaluation is redone after growing
        atomicMax(&control->capsule_needed, t.needed);
        atomicExch(&control->halt_reason, static_cast<std::uint32_t>(kHaltCapsulePoolOverflow));
      }
    }
  }
  if (last_block_done(control) && threadIdx.x == 0) {
    finish_capsule_evaluation(*control, a.constants.meshes.count != 0);
    a.constants.capsules.near[0] = 0u;
  }
}

/// Blocks of the capsule contact kernel: enough warps for a list of every particle up to the cap.
inline std::uint32_t capsule_contact_blocks(const RunConstants& c) {
  const std::uint32_t blocks = (c.particle_count + kCapsuleWarpsPerBlock - 1u) /
                               static_cast<std::uint32_t>(kCapsuleWarpsPerBlock);
  return blocks < 1u ? 1u : (blocks > kCapsuleContactMaxBlocks ? kCapsuleContactMaxBlocks : blocks);
}

template <typename Real>
void launch_capsules_impl(const KernelArguments<Real>& a, double dt, cudaStream_t stream) {
  capsule_scan_kernel<Real><<<a.constants.block_count, kBlockSize, 0, stream>>>(a);
  TD_CUDA(cudaGetLastError());
  capsule_kernel<Real>
      <<<capsule_contact_blocks(a.constants), kCapsuleContactBlockSize, 0, stream>>>(a, dt);
  TD_CUDA(cudaGetLastError());
}

template <typename Real>
void launch_bonds_impl(const KernelArguments<Real>& a, double dt, cudaStream_t stream) {
  bond_kernel<Real><<<a.constants.bonds.block_count, kBlockSize, 0, stream>>>(a, dt);
  TD_CUDA(cudaGetLastError());
}

template <typename Real, bool kExtras>
const void* step_kernel_function_for(StepMode mode) {
  switch (mode) {
    case StepMode::drift:
      return reinterpret_cast<const void*>(&step_kernel<Real, StepMode::drift, kExtras>);
    case StepMode::fused:
      return reinterpret_cast<const void*>(&step_kernel<Real, StepMode::fused, kExtras>);
    case StepMode::final_kick:
      return reinterpret_cast<const void*>(&step_kernel<Real, StepMode::final_kick, kExtras>);
    case StepMode::initial:
      return reinterpret_cast<const void*>(&step_kernel<Real, StepMode::initial, kExtras>);
  }
  return nullptr;
}

/// The step kernel of a mode; scenes without bonds, absorbing planes and meshes get the
/// instantiation with their terms compiled out.
template <typename Real>
const void* step_kernel_function_impl(StepMode mode, const RunConstants& c) {
  return has_extras(c) ? step_kernel_function_for<Real, true>(mode)
                       : step_kernel_function_for<Real, false>(mode);
}

template <typename Real, bool kExtras>
void launch_step_for(StepMode mode, const KernelArguments<Real>& a, cudaStream_t stream) {
  const dim3 grid(a.constants.block_count);
  const dim3 block(kBlockSize);
  const cudaGraphConditionalHandle none{};
  switch (mode) {
    case StepMode::drift:
      step_kernel<Real, StepMode::drift, kExtras><<<grid, block, 0, stream>>>(a, none, 0);
      break;
    case StepMode::fused:
      step_kernel<Real, StepMode::fused, kExtras><<<grid, block, 0, stream>>>(a, none, 0);
      break;
    case StepMode::final_kick:
      step_kernel<Real, StepMode::final_kick, kExtras><<<grid, block, 0, stream>>>(a, none, 0);
      break;
    case StepMode::initial:
      step_kernel<Real, StepMode::initial, kExtras><<<grid, block, 0, stream>>>(a, none, 0);
      break;
  }
  TD_CUDA(cudaGetLastError());
}

template <typename Real>
void launch_step_impl(StepMode mode, const KernelArguments<Real>& a, cudaStream_t stream) {
  if (has_extras(a.constants)) {
    launch_step_for<Real, true>(mode, a, stream);
  } else {
    launch_step_for<Real, false>(mode, a, stream);
  }
}

}  // namespace touchdown::cuda_dem

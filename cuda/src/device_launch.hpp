#pragma once
// Host entry points of the device kernels (defined in the .cu files, one family per file).

#include <cuda_runtime.h>

#include <cstddef>

#include "layout.hpp"
#include "step_body.hpp"

namespace touchdown::cuda_dem {

/// The __global__ function of a step mode (for graph kernel nodes) and a plain launch of it.
template <typename Real>
const void* step_kernel_function(StepMode mode, const RunConstants& c);
template <typename Real>
void launch_step(StepMode mode, const KernelArguments<Real>& a, cudaStream_t stream);

/// The clump kernel of a step mode (clump_body.hpp; one thread per clump, after the step kernel,
/// taking the step's decision), for graph nodes, and a plain launch (nothing without clumps).
template <typename Real>
const void* clump_kernel_function(StepMode mode);
template <typename Real>
void launch_clumps(StepMode mode, const KernelArguments<Real>& a, cudaStream_t stream);

/// The per-bond kernel (bond_body.hpp; one thread per bond), for graph nodes, and a plain launch.
template <typename Real>
const void* bond_kernel_function();
template <typename Real>
void launch_bonds(const KernelArguments<Real>& a, double dt, cudaStream_t stream);

/// The per-particle mesh kernel (mesh_body.hpp), for graph nodes, and a plain launch.
template <typename Real>
const void* mesh_kernel_function();
template <typename Real>
void launch_meshes(const KernelArguments<Real>& a, double dt, cudaStream_t stream);

/// The capsule chain kernels (capsule_body.hpp): the contact kernel's function (for its stack
/// size) and a plain launch of the scan and contact kernels.
template <typename Real>
const void* capsule_kernel_function();
template <typename Real>
void launch_capsules(const KernelArguments<Real>& a, double dt, cudaStream_t stream);

/// Bytes of CUB scratch the rebuild needs for n particles.
template <typename Real>
std::size_t rebuild_scratch_bytes(std::uint32_t n, int sort_bits);
/// Queues the whole rebuild (bounds, grid, keys, sort, permute, cells, rows, finish).
template <typename Real>
void launch_rebuild(const KernelArguments<Real>& a, void* scratch, std::size_t scratch_bytes,
                    int sort_bits, cudaStream_t stream);

/// Sums the block partials into `out` (device, reduced_size values) in a fixed order.
void launch_reduce(const RunConstants& constants, const double* accumulated, const double* instant,
                   const double* plane_force, double* out, cudaStream_t stream);

}  // namespace touchdown::cuda_dem

// Step kernels in double precision. Compiled with -fmad=false (cuda/CMakeLists.txt): the CPU
// reference is compiled with -ffp-contract=off, and the same IEEE operations in the same order
// give bitwise the same state.
#include "step_kernels.cuh"

namespace touchdown::cuda_dem {

template <>
const void* step_kernel_function<double>(StepMode mode, const RunConstants& c) {
  return step_kernel_function_impl<double>(mode, c);
}

template <>
void launch_step<double>(StepMode mode, const KernelArguments<double>& a, cudaStream_t stream) {
  launch_step_impl<double>(mode, a, stream);
}

template <>
const void* clump_kernel_function<double>(StepMode mode) {
  return clump_kernel_function_impl<double>(mode);
}

template <>
void launch_clumps<double>(StepMode mode, const KernelArguments<double>& a, cudaStream_t stream) {
  launch_clumps_impl<double>(mode, a, stream);
}

template <>
const void* bond_kernel_function<double>() {
  return reinterpret_cast<const void*>(&bond_kernel<double>);
}

template <>
void launch_bonds<double>(const KernelArguments<double>& a, double dt, cudaStream_t stream) {
  launch_bonds_impl<double>(a, dt, stream);
}

template <>
const void* mesh_kernel_function<double>() {
  return reinterpret_cast<const void*>(&mesh_kernel<double>);
}

template <>
void launch_meshes<double>(const KernelArguments<double>& a, double dt, cudaStream_t stream) {
  launch_meshes_impl<double>(a, dt, stream);
}

template <>
const void* capsule_kernel_function<double>() {
  return reinterpret_cast<const void*>(&capsule_kernel<double>);
}

template <>
void launch_capsules<double>(const KernelArguments<double>& a, double dt, cudaStream_t stream) {
  launch_capsules_impl<double>(a, dt, stream);
}

}  // namespace touchdown::cuda_dem

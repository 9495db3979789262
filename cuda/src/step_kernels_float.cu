// Step kernels of the mixed-precision mode: float velocities, angular velocities and tangential
// history in memory; the sphere and plane contacts evaluated with the float contact law (the
// overlap formed in double, step_body.hpp); double positions, totals and integration; bonds and
// meshes in double (FMA contraction allowed).
#include "step_kernels.cuh"

namespace touchdown::cuda_dem {

template <>
const void* step_kernel_function<float>(StepMode mode, const RunConstants& c) {
  return step_kernel_function_impl<float>(mode, c);
}

template <>
void launch_step<float>(StepMode mode, const KernelArguments<float>& a, cudaStream_t stream) {
  launch_step_impl<float>(mode, a, stream);
}

template <>
const void* clump_kernel_function<float>(StepMode mode) {
  return clump_kernel_function_impl<float>(mode);
}

template <>
void launch_clumps<float>(StepMode mode, const KernelArguments<float>& a, cudaStream_t stream) {
  launch_clumps_impl<float>(mode, a, stream);
}

template <>
const void* bond_kernel_function<float>() {
  return reinterpret_cast<const void*>(&bond_kernel<float>);
}

template <>
void launch_bonds<float>(const KernelArguments<float>& a, double dt, cudaStream_t stream) {
  launch_bonds_impl<float>(a, dt, stream);
}

template <>
const void* mesh_kernel_function<float>() {
  return reinterpret_cast<const void*>(&mesh_kernel<float>);
}

template <>
void launch_meshes<float>(const KernelArguments<float>& a, double dt, cudaStream_t stream) {
  launch_meshes_impl<float>(a, dt, stream);
}

template <>
const void* capsule_kernel_function<float>() {
  return reinterpret_cast<const void*>(&capsule_kernel<float>);
}

template <>
void launch_capsules<float>(const KernelArguments<float>& a, double dt, cudaStream_t stream) {
  launch_capsules_impl<float>(a, dt, stream);
}

}  // namespace touchdown::cuda_dem

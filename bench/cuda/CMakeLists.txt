# The CUDA backend's benchmarks (docs/performance.md, "CUDA backend"; docs/performance-cuda.md).
if(NOT TARGET touchdown_dense_bed_scene)
  return()
endif()
# The coupled step's exchange: on the device, or with --emulated on the host emulation of the
# kernels (any build: it checks the driver and prints the hash of what it read).
add_executable(touchdown_cuda_mesh_exchange_bench cuda_mesh_exchange_bench.cpp)
target_link_libraries(touchdown_cuda_mesh_exchange_bench PRIVATE
  touchdown_dense_bed_scene touchdown_cuda CLI11::CLI11 fmt::fmt touchdown_warnings)
if(NOT TOUCHDOWN_HAVE_CUDA)
  return()
endif()
add_executable(touchdown_cuda_bench cuda_bench.cpp)
target_link_libraries(touchdown_cuda_bench PRIVATE
  touchdown_dense_bed_scene touchdown_cuda CUDA::cudart CLI11::CLI11 fmt::fmt touchdown_warnings)

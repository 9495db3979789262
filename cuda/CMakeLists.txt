# The CUDA backend (docs/theory/cuda.md).
#
# touchdown_cuda_core (always built, plain C++): the backend's host side and the host emulation of
# its kernels, so that CI checks the backend's logic without a GPU.
# touchdown_cuda: with a CUDA compiler, the device kernels and the factory; without one, a stub
# whose factory throws BackendUnavailableError("built without CUDA").

set(TOUCHDOWN_CUDA_BLOCK_SIZE 128 CACHE STRING "Threads per block of the CUDA DEM kernels")
set(TOUCHDOWN_CUDA_STEP_MIN_BLOCKS 3 CACHE STRING
    "Blocks per multiprocessor the CUDA DEM step kernel is compiled for (register cap)")

add_library(touchdown_cuda_core STATIC
  src/bond_setup.cpp
  src/clump_setup.cpp
  src/engine.cpp
  src/host_executor.cpp
  src/scene_checks.cpp)
target_include_directories(touchdown_cuda_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# touchdown_cpu_dem: the union mass properties of clump templates (clump_mass_properties.hpp, a
# public header of the reference), so that both backends integrate the same bodies.
target_link_libraries(touchdown_cuda_core
  PUBLIC touchdown_interface
  PRIVATE touchdown_warnings touchdown_dem_setup touchdown_cpu_dem fmt::fmt)
# PUBLIC: the host side and the kernels must agree on the block size.
target_compile_definitions(touchdown_cuda_core PUBLIC
  TOUCHDOWN_CUDA_BLOCK_SIZE=${TOUCHDOWN_CUDA_BLOCK_SIZE})
# The emulated double-precision kernels reproduce the CPU reference bitwise only with the same
# arithmetic: no fused multiply-add contraction (the reference uses the same flags).
target_compile_options(touchdown_cuda_core PRIVATE -ffp-contract=off -fno-fast-math)
set_target_properties(touchdown_cuda_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(TOUCHDOWN_HAVE_CUDA)
  add_library(touchdown_cuda
    src/cuda_entry.cpp
    src/device_executor.cu
    src/neighbour_kernels.cu
    src/step_kernels_double.cu
    src/step_kernels_float.cu)
  target_include_directories(touchdown_cuda PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(touchdown_cuda
    PUBLIC touchdown_interface touchdown_cuda_core
    PRIVATE touchdown_warnings fmt::fmt CUDA::cudart)
  set_target_properties(touchdown_cuda PROPERTIES
    CUDA_SEPARABLE_COMPILATION OFF POSITION_INDEPENDENT_CODE ON)
  # CMake before 3.26 has no flag for C++20 with nvcc (the top level asks for it); the kernels
  # need only C++17.
  if(NOT DEFINED CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
    set_target_properties(touchdown_cuda PROPERTIES CUDA_STANDARD 17)
  endif()
  target_compile_options(touchdown_cuda PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo>)
  target_compile_definitions(touchdown_cuda PRIVATE
    TOUCHDOWN_CUDA_STEP_MIN_BLOCKS=${TOUCHDOWN_CUDA_STEP_MIN_BLOCKS})
  # Double precision matches the reference's arithmetic bitwise: no FMA contraction in the double
  # step kernels and in the rebuild (the periodic wrap). The mixed-precision kernels keep FMA.
  set_source_files_properties(src/step_kernels_double.cu src/neighbour_kernels.cu
    src/device_executor.cu PROPERTIES COMPILE_OPTIONS "-fmad=false")
else()
  add_library(touchdown_cuda cuda_stub.cpp)
  target_link_libraries(touchdown_cuda
    PUBLIC touchdown_interface touchdown_cuda_core
    PRIVATE touchdown_warnings)
endif()

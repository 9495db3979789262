# Cross-backend tests of the CUDA backend against the CPU reference (docs/verification/cuda.md).
# One test source per check, built once per backend: against the host emulation of the CUDA
# kernels (label cpu, CI) and against the device (label gpu; skips itself without a GPU).
if(NOT TARGET touchdown_cpu_dem)
  return()
endif()

add_library(touchdown_backend_test_support STATIC backend_targets.cpp backend_compare.cpp)
target_include_directories(touchdown_backend_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(touchdown_backend_test_support
  PUBLIC touchdown_interface touchdown_cuda touchdown_cpu_dem GTest::gtest
  PRIVATE touchdown_warnings)

add_library(touchdown_backend_test_support_device STATIC backend_targets.cpp backend_compare.cpp)
target_include_directories(touchdown_backend_test_support_device PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(touchdown_backend_test_support_device PUBLIC
  TOUCHDOWN_BACKEND_TESTS_ON_DEVICE)
target_link_libraries(touchdown_backend_test_support_device
  PUBLIC touchdown_interface touchdown_cuda touchdown_cpu_dem GTest::gtest
  PRIVATE touchdown_warnings)

foreach(check backend_equivalence backend_special_cases backend_impact backend_regolith backend_mesh
              backend_capsule backend_rolling backend_third_law)
  touchdown_add_test(NAME ${check}_emulated_test SOURCES ${check}_test.cpp
                     LIBS touchdown_backend_test_support LABELS cpu)
  if(TOUCHDOWN_HAVE_CUDA)
    touchdown_add_test(NAME ${check}_gpu_test SOURCES ${check}_test.cpp
                       LIBS touchdown_backend_test_support_device LABELS gpu)
  endif()
endforeach()

# Bonded restarts (restored bond state) against the reference, and a restart against the
# uninterrupted run (the bonded blocks scene of verification/bonds, read through touchdown_io).
if(TARGET touchdown_io)
  touchdown_add_test(NAME backend_bond_restart_emulated_test SOURCES backend_bond_restart_test.cpp
                     LIBS touchdown_backend_test_support touchdown_io fmt::fmt LABELS cpu)
  if(TOUCHDOWN_HAVE_CUDA)
    touchdown_add_test(NAME backend_bond_restart_gpu_test SOURCES backend_bond_restart_test.cpp
                       LIBS touchdown_backend_test_support_device touchdown_io fmt::fmt LABELS gpu)
  endif()
endif()

# The coupled solver with its soil on the device (BackendKind::cuda): device only.
if(TOUCHDOWN_HAVE_CUDA AND TARGET touchdown_coupling)
  touchdown_add_test(NAME backend_coupled_gpu_test SOURCES backend_coupled_test.cpp
                     LIBS touchdown_backend_test_support_device touchdown_coupling LABELS gpu)
  touchdown_add_test(NAME backend_coupled_capsule_gpu_test SOURCES backend_coupled_capsule_test.cpp
                     LIBS touchdown_backend_test_support_device touchdown_coupling LABELS gpu)
endif()

# The mixed-precision mode's aggregates over seeds and its energy closure on a long run (prints
# tables for docs/verification/cuda.md; not a test). Emulated; with a CUDA build also on the device.
add_executable(backend_mixed_precision_study mixed_precision_study.cpp)
target_link_libraries(backend_mixed_precision_study PRIVATE touchdown_backend_test_support
                      touchdown_warnings)
if(TOUCHDOWN_HAVE_CUDA)
  add_executable(backend_mixed_precision_study_gpu mixed_precision_study.cpp)
  target_link_libraries(backend_mixed_precision_study_gpu PRIVATE
                        touchdown_backend_test_support_device touchdown_warnings)
endif()

# Rigid clumps against the reference (double bitwise on the emulation), and what is refused.
touchdown_add_test(NAME backend_clump_emulated_test SOURCES backend_clump_test.cpp
                   LIBS touchdown_backend_test_support LABELS cpu)
if(TOUCHDOWN_HAVE_CUDA)
  touchdown_add_test(NAME backend_clump_gpu_test SOURCES backend_clump_test.cpp
                     LIBS touchdown_backend_test_support_device LABELS gpu)
endif()

# The 2.0-dimer deposition's peak overlap on the reference and the backend under test (prints a
# table for docs/verification/cuda.md "Clumps"; not a test).
if(TARGET touchdown_regolith)
  add_executable(backend_clump_deposition_study clump_deposition_study.cpp)
  target_link_libraries(backend_clump_deposition_study PRIVATE touchdown_backend_test_support
                        touchdown_regolith touchdown_warnings)
  if(TOUCHDOWN_HAVE_CUDA)
    add_executable(backend_clump_deposition_study_gpu clump_deposition_study.cpp)
    target_link_libraries(backend_clump_deposition_study_gpu PRIVATE
                          touchdown_backend_test_support_device touchdown_regolith touchdown_warnings)
  endif()
endif()

# Contact history in run frames on the backend: its own frame restarts bitwise, frames cross
# between the backend and the reference, bad histories refused (the scenes of
# verification/io/contact_history_restart_test.cpp, through touchdown_io's run loop).
if(TARGET touchdown_io AND TARGET touchdown_backends)
  touchdown_add_test(NAME backend_contact_history_emulated_test
                     SOURCES backend_contact_history_test.cpp
                     LIBS touchdown_backend_test_support touchdown_io touchdown_backends fmt::fmt
                     LABELS cpu)
  if(TOUCHDOWN_HAVE_CUDA)
    touchdown_add_test(NAME backend_contact_history_gpu_test SOURCES backend_contact_history_test.cpp
                       LIBS touchdown_backend_test_support_device touchdown_io touchdown_backends
                            fmt::fmt LABELS gpu)
  endif()
endif()

# Tests of scene files, run files, the run loop and the command line (docs/verification/io.md).
touchdown_add_test(NAME io_scene_tests
  SOURCES scene_loader_test.cpp scene_errors_test.cpp
  LIBS touchdown_io fmt::fmt)
touchdown_add_test(NAME io_output_tests
  SOURCES run_file_test.cpp run_driver_test.cpp
  LIBS touchdown_io fmt::fmt)
touchdown_add_test(NAME io_frame_meshes_test
  SOURCES frame_meshes_test.cpp
  LIBS touchdown_io fmt::fmt)

# End-to-end tests of the `touchdown` program need a backend.
if(NOT TARGET touchdown_backends OR NOT TARGET touchdown OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cpp)
  return()
endif()
touchdown_add_test(NAME io_cli_tests
  SOURCES cli_test.cpp
  LIBS touchdown_io touchdown_cuda fmt::fmt)
add_dependencies(io_cli_tests touchdown)
target_compile_definitions(io_cli_tests PRIVATE TOUCHDOWN_EXECUTABLE="$<TARGET_FILE:touchdown>")

# The `lander` section (docs/scene-format.md#lander).
if(TARGET touchdown_lander)
  touchdown_add_test(NAME io_lander_section_test SOURCES lander_section_test.cpp
    LIBS touchdown_io fmt::fmt)
endif()
if(TARGET touchdown_lander AND TARGET touchdown)
  touchdown_add_test(NAME io_landing_cli_test SOURCES landing_cli_test.cpp
    LIBS touchdown_io touchdown_backends fmt::fmt)
  add_dependencies(io_landing_cli_test touchdown)
  target_compile_definitions(io_landing_cli_test PRIVATE TOUCHDOWN_EXECUTABLE="$<TARGET_FILE:touchdown>")
endif()

# The lander's meshes in the run file's frames (io/lander_meshes.hpp; docs/verification/io.md).
if(TARGET touchdown_io_meshes AND TARGET touchdown_regolith)
  touchdown_add_test(NAME io_lander_meshes_test SOURCES lander_meshes_test.cpp
    LIBS touchdown_io_meshes touchdown_regolith fmt::fmt)
endif()

# The `clumps` section (rigid multi-sphere clumps), run on the CPU reference.
if(TARGET touchdown_cpu_dem)
  touchdown_add_test(NAME io_clump_section_test SOURCES clump_section_test.cpp
                     LIBS touchdown_io touchdown_cpu_dem fmt::fmt)
endif()

# Clumps in run files: restart bitwise from a frame, clump beds back as clumps, refusals.
if(TARGET touchdown_regolith)
  touchdown_add_test(NAME io_clump_restart_test SOURCES clump_restart_test.cpp
                     LIBS touchdown_io touchdown_backends touchdown_regolith fmt::fmt)
endif()

# Contact history in run files: frictional and rolling-law beds restart bitwise (CPU reference).
if(TARGET touchdown_backends)
  touchdown_add_test(NAME io_contact_history_restart_test SOURCES contact_history_restart_test.cpp
                     LIBS touchdown_io touchdown_backends fmt::fmt)
endif()

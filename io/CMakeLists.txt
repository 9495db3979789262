# touchdown_io: scene files (YAML) into touchdown::Scene, run files (HDF5 + XDMF + CSV), and the
# run loop shared by the command line and the tests. Depends only on the backend interface.
add_library(touchdown_io
  src/yaml_value.cpp
  src/scene_loader.cpp
  src/scene_sections.cpp
  src/section_materials.cpp
  src/section_walls.cpp
  src/section_periodic_box.cpp
  src/section_gravity.cpp
  src/section_neighbours.cpp
  src/section_safety.cpp
  src/section_particles.cpp
  src/section_time.cpp
  src/section_output.cpp
  src/section_bonds.cpp
  src/section_clumps.cpp
  src/section_boundaries.cpp
  src/section_multibody.cpp
  src/section_structure.cpp
  src/section_lander.cpp
  src/landing_writer.cpp
  src/structure_run.cpp
  src/particle_list.cpp
  src/particle_lattice.cpp
  src/particle_random_packing.cpp
  src/particle_from_run.cpp
  src/run_writer.cpp
  src/run_reader.cpp
  src/xdmf_writer.cpp
  src/run_driver.cpp)
target_include_directories(touchdown_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(touchdown_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(touchdown_io
  PUBLIC touchdown_interface
  PRIVATE touchdown_warnings yaml-cpp fmt::fmt ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
# The multibody section validates with the multibody solver (and checks its stable step).
target_link_libraries(touchdown_io PRIVATE touchdown_mbd)
# The structure section builds, and run_structure() solves, touchdown_fem models.
target_link_libraries(touchdown_io PUBLIC touchdown_fem)
# The lander section builds the lander (reference_cpu/lander) to validate it.
target_link_libraries(touchdown_io PUBLIC touchdown_lander)
target_compile_definitions(touchdown_io PRIVATE ${HDF5_DEFINITIONS})

# The coupled simulation's meshes (a landing's lander) as frame meshes of the run file; needs the
# coupling library (reference_cpu/coupling, configured before this folder).
if(TARGET touchdown_coupling)
  add_library(touchdown_io_meshes src/lander_meshes.cpp)
  target_link_libraries(touchdown_io_meshes
    PUBLIC touchdown_io touchdown_coupling
    PRIVATE touchdown_warnings fmt::fmt)
endif()

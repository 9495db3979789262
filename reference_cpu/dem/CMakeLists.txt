# touchdown_cpu_dem: the double-precision CPU reference DEM (docs/theory/dem.md).
add_library(touchdown_cpu_dem
  cpu_dem_backend.cpp
  scene_validation.cpp
  neighbour_list.cpp
  blow_up_report.cpp
  memory_usage.cpp
  bond_set.cpp
  absorbing_boundary_set.cpp
  mesh_wall_set.cpp
  capsule_wall_set.cpp
  clump_mass_properties.cpp
  clump_motion.cpp
  contact_history_state.cpp)
target_include_directories(touchdown_cpu_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(touchdown_cpu_dem
  PUBLIC touchdown_interface
  PRIVATE touchdown_warnings touchdown_dem_setup OpenMP::OpenMP_CXX fmt::fmt Eigen3::Eigen)
# Bitwise determinism across thread counts: no fused multiply-add contraction, so that a value
# is computed the same way whether it lands in a vectorised loop body or a scalar remainder.
target_compile_options(touchdown_cpu_dem PRIVATE -ffp-contract=off -fno-fast-math -finline-limit=2000)

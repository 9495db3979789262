# touchdown_coupling: soil (a DEM backend) and multibody structure in one loop at the DEM step
# (docs/theory/coupling.md), and the soil's loads on rigid bodies and FEM shells.
if(NOT TARGET touchdown_mbd OR NOT TARGET touchdown_fem OR NOT TARGET touchdown_cpu_dem OR
   NOT TARGET touchdown_lander)
  return()
endif()
add_library(touchdown_coupling
  capsule_loads.cpp
  contact_loads.cpp
  coupled_capsules.cpp
  coupled_simulation.cpp
  flexible_structure.cpp
  lander_structures.cpp
  lander_landing.cpp)
target_link_libraries(touchdown_coupling
  PUBLIC touchdown_interface touchdown_mbd touchdown_fem touchdown_lander Eigen3::Eigen
  PRIVATE fmt::fmt touchdown_warnings OpenMP::OpenMP_CXX)
# make_backend() lives in touchdown_backends (core/, present whenever touchdown_cpu_dem is),
# added after this folder.
target_link_libraries(touchdown_coupling PUBLIC touchdown_backends)


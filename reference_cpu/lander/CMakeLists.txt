# touchdown_lander: the parametric four-leg lander (docs/theory/lander.md): bodies, joints and
# buffers for the multibody solver, footpad meshes for the soil contact, the FEM structure.
if(NOT TARGET touchdown_mbd OR NOT TARGET touchdown_fem)
  return()
endif()
add_library(touchdown_lander
  lander_geometry.cpp
  lander_model.cpp
  leg_loads.cpp)
target_include_directories(touchdown_lander
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(touchdown_lander
  PUBLIC touchdown_interface touchdown_fem touchdown_mbd Eigen3::Eigen
  PRIVATE fmt::fmt touchdown_warnings)

# touchdown_mbd: rigid bodies, joints, spring-dampers and honeycomb buffers (double precision).
add_library(touchdown_mbd
  validate_multibody.cpp
  rigid_body_state.cpp
  joint_model.cpp
  constraint_solver.cpp
  force_elements.cpp
  multibody_system.cpp)
target_include_directories(touchdown_mbd PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(touchdown_mbd
  PUBLIC touchdown_interface
  PRIVATE Eigen3::Eigen fmt::fmt touchdown_warnings)

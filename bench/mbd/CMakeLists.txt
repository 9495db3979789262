# Cost of one multibody step (Google Benchmark; prints a table, docs/verification/mbd.md).
if(NOT TARGET touchdown_mbd OR NOT TARGET touchdown_lander OR NOT TOUCHDOWN_BUILD_BENCHMARKS
   OR NOT TARGET benchmark::benchmark)
  return()
endif()
add_executable(mbd_step_cost mbd_step_cost.cpp)
# The lander-ground and mechanism builders are the verification's own (header-only) helpers; the
# lander itself is lander::build_lander_model's.
target_include_directories(mbd_step_cost PRIVATE ${PROJECT_SOURCE_DIR}/verification/mbd)
target_link_libraries(mbd_step_cost PRIVATE touchdown_mbd touchdown_lander benchmark::benchmark touchdown_warnings)

# Verification of the soil-structure coupling and the lander model (docs/verification/coupling.md).
if(NOT TARGET touchdown_dem_test_support)
  return()
endif()

touchdown_add_test(NAME coupling_sphere_triangle_test SOURCES sphere_triangle_test.cpp
                   LIBS touchdown_interface touchdown_dem_test_support)
touchdown_add_test(NAME coupling_sphere_capsule_test SOURCES sphere_capsule_test.cpp
                   LIBS touchdown_interface touchdown_dem_test_support)
target_include_directories(coupling_sphere_triangle_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(coupling_sphere_capsule_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
touchdown_add_test(NAME coupling_mesh_wall_test SOURCES mesh_wall_test.cpp
                   LIBS touchdown_dem_test_support)
target_include_directories(coupling_mesh_wall_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET touchdown_lander AND TARGET touchdown_mbd)
  touchdown_add_test(NAME coupling_lander_model_test SOURCES lander_model_test.cpp
                     LIBS touchdown_lander touchdown_mbd)
endif()
if(TARGET touchdown_coupling AND TARGET touchdown_regolith)
  touchdown_add_test(NAME coupling_coupled_loop_test SOURCES coupled_loop_test.cpp
                     LIBS touchdown_coupling touchdown_regolith)
  target_include_directories(coupling_coupled_loop_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
if(TARGET touchdown_coupling AND TARGET touchdown_regolith)
  touchdown_add_test(NAME coupling_lander_landing_test SOURCES lander_landing_test.cpp
                     LIBS touchdown_coupling touchdown_regolith)
  target_include_directories(coupling_lander_landing_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
# Flexible structures in the coupled loop and the multi-rate option (docs/verification/coupling.md).
if(TARGET touchdown_coupling AND TARGET touchdown_regolith)
  touchdown_add_test(NAME coupling_flexible_structure_test SOURCES flexible_structure_test.cpp
                     LIBS touchdown_coupling touchdown_regolith)
  target_include_directories(coupling_flexible_structure_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  touchdown_add_test(NAME coupling_multi_rate_test SOURCES multi_rate_test.cpp
                     LIBS touchdown_coupling touchdown_regolith)
  target_include_directories(coupling_multi_rate_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Not a test: the error and speed-up table of the multi-rate option (writes the CSV charted in
  # docs/verification/coupling_multi_rate.png by plot_multi_rate.py).
  add_executable(coupling_multi_rate_study multi_rate_study.cpp)
  target_link_libraries(coupling_multi_rate_study PRIVATE touchdown_coupling touchdown_regolith
                        fmt::fmt touchdown_warnings)
  target_include_directories(coupling_multi_rate_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
if(TARGET touchdown_coupling)
  touchdown_add_test(NAME coupling_landing_ledger_test SOURCES landing_ledger_test.cpp
                     LIBS touchdown_coupling)
  target_include_directories(coupling_landing_ledger_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
if(TARGET touchdown_coupling AND TARGET touchdown_regolith)
  touchdown_add_test(NAME coupling_lander_flexible_test SOURCES lander_flexible_test.cpp
                     LIBS touchdown_coupling touchdown_regolith)
  target_include_directories(coupling_lander_flexible_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
if(TARGET touchdown_coupling AND TARGET touchdown_regolith)
  touchdown_add_test(NAME coupling_pinched_sphere_test SOURCES pinched_sphere_test.cpp
                     LIBS touchdown_coupling touchdown_regolith)
  target_include_directories(coupling_pinched_sphere_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Not a test: the pinched-sphere case at any step, either exchange (docs/verification/coupling.md).
  add_executable(coupling_pinched_sphere_study pinched_sphere_study.cpp)
  target_link_libraries(coupling_pinched_sphere_study PRIVATE touchdown_coupling touchdown_regolith
                        touchdown_warnings)
  target_include_directories(coupling_pinched_sphere_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Not a test: the cost per step of the implicit exchange on the default dish over a bed.
  if(TARGET touchdown_lander)
    add_executable(coupling_implicit_exchange_cost_study implicit_exchange_cost_study.cpp)
    target_link_libraries(coupling_implicit_exchange_cost_study PRIVATE touchdown_coupling
                          touchdown_regolith touchdown_lander touchdown_warnings)
    target_include_directories(coupling_implicit_exchange_cost_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    # Not a test: each lander structure's restart / trial / step time (docs/landing.md).
    add_executable(coupling_structure_step_cost_study structure_step_cost_study.cpp)
    target_link_libraries(coupling_structure_step_cost_study PRIVATE touchdown_coupling
                          touchdown_lander touchdown_warnings)
  endif()
endif()
if(TARGET touchdown_coupling AND TARGET touchdown_regolith)
  # The flexible level in the landing loop (docs/landing.md, docs/theory/lander.md).
  touchdown_add_test(NAME coupling_lander_flexible_landing_test
                     SOURCES lander_flexible_landing_test.cpp
                     LIBS touchdown_coupling touchdown_regolith)
  target_include_directories(coupling_lander_flexible_landing_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Not a test: the flexible landing at multi-rate k (closure, force error, speed-up; CSV).
  add_executable(coupling_multi_rate_landing_study multi_rate_landing_study.cpp)
  target_link_libraries(coupling_multi_rate_landing_study PRIVATE touchdown_coupling
                        touchdown_regolith touchdown_warnings)
  target_include_directories(coupling_multi_rate_landing_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
if(TARGET touchdown_coupling AND TARGET touchdown_regolith)
  # Struts touching the soil: capsule chains on bodies and on beams (docs/verification/coupling.md).
  touchdown_add_test(NAME coupling_strut_contact_test SOURCES strut_contact_test.cpp
                     LIBS touchdown_coupling touchdown_regolith)
  target_include_directories(coupling_strut_contact_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

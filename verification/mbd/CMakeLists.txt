# Verification of the multibody solver (closed-form and published cases).
if(NOT TARGET touchdown_mbd)
  return()
endif()
touchdown_add_test(NAME mbd_pendulum_tests SOURCES pendulum_test.cpp LIBS touchdown_mbd)
touchdown_add_test(NAME mbd_iftomm_a01_tests SOURCES iftomm_a01_test.cpp LIBS touchdown_mbd)
touchdown_add_test(NAME mbd_mechanism_tests SOURCES mechanisms_test.cpp LIBS touchdown_mbd)
touchdown_add_test(NAME mbd_buffer_law_tests SOURCES buffer_law_test.cpp LIBS touchdown_mbd)
touchdown_add_test(NAME mbd_buffer_drop_tests SOURCES buffer_drop_test.cpp LIBS touchdown_mbd)
touchdown_add_test(NAME mbd_stability_tests SOURCES stability_test.cpp LIBS touchdown_mbd)
touchdown_add_test(NAME mbd_rigid_body_tests SOURCES rigid_body_test.cpp LIBS touchdown_mbd Eigen3::Eigen)
touchdown_add_test(NAME mbd_force_element_tests SOURCES force_element_test.cpp LIBS touchdown_mbd)
touchdown_add_test(NAME mbd_validation_tests SOURCES validation_test.cpp LIBS touchdown_mbd)
touchdown_add_test(NAME mbd_reaction_tests SOURCES reaction_test.cpp LIBS touchdown_mbd)
# The lander's multibody system comes from the lander library (tests may link both; the mbd
# library itself does not depend on it).
if(TARGET touchdown_lander)
  touchdown_add_test(NAME mbd_lander_tests SOURCES lander_test.cpp LIBS touchdown_mbd touchdown_lander)
endif()

# The step-cost table (a benchmark, not a test) is bench/mbd/mbd_step_cost.

# The scene-file section (needs the scene-file loader).
if(TARGET touchdown_io)
  touchdown_add_test(NAME mbd_scene_section_tests SOURCES scene_section_test.cpp
                     LIBS touchdown_mbd touchdown_io)
endif()

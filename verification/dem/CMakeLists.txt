# The shared rules of a restart's contact history (both backends call them): each refusal and
# its message, with a stand-in for the backend's lists.
touchdown_add_test(NAME dem_contact_history_rules_test SOURCES contact_history_rules_test.cpp
                   LIBS touchdown_dem_setup)
# Verification of the CPU reference DEM against closed-form and published answers
# (docs/verification/dem.md).
if(NOT TARGET touchdown_cpu_dem)
  return()
endif()

add_library(touchdown_dem_test_support STATIC dem_test_support.cpp)
target_include_directories(touchdown_dem_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(touchdown_dem_test_support
  PUBLIC touchdown_interface touchdown_cpu_dem PRIVATE touchdown_warnings)

touchdown_add_test(NAME dem_hertz_impact_test SOURCES hertz_impact_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_restitution_test SOURCES restitution_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_chung_ooi_test SOURCES chung_ooi_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_energy_balance_test SOURCES energy_balance_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_frame_invariance_test SOURCES frame_invariance_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_determinism_test SOURCES determinism_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_contact_history_test SOURCES contact_history_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_stability_test SOURCES stability_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_periodic_test SOURCES periodic_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_scene_validation_test SOURCES scene_validation_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_contact_law_test SOURCES contact_law_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_contact_float_test SOURCES contact_float_test.cpp
                   LIBS touchdown_dem_test_support)
touchdown_add_test(NAME dem_rolling_elastic_plastic_test SOURCES rolling_elastic_plastic_test.cpp
                   LIBS touchdown_dem_test_support)
# Capsule (beam) walls: the shared per-particle routine and the backend (docs/verification/coupling.md);
# they share the soil-structure helpers of verification/coupling.
touchdown_add_test(NAME dem_sphere_capsule_chain_test SOURCES sphere_capsule_chain_test.cpp
                   LIBS touchdown_interface)
touchdown_add_test(NAME dem_capsule_wall_test SOURCES capsule_wall_test.cpp
                   LIBS touchdown_dem_test_support)
target_include_directories(dem_sphere_capsule_chain_test PRIVATE ${PROJECT_SOURCE_DIR}/verification/coupling)
target_include_directories(dem_capsule_wall_test PRIVATE ${PROJECT_SOURCE_DIR}/verification/coupling)
touchdown_add_test(NAME dem_backend_api_test SOURCES backend_api_test.cpp
                   LIBS touchdown_dem_test_support)
# The factory (core/) is another part; test through it when it is there.
if(TARGET touchdown_backends)
  target_link_libraries(dem_backend_api_test PRIVATE touchdown_backends)
  target_compile_definitions(dem_backend_api_test PRIVATE TOUCHDOWN_TEST_FACTORY=1)
else()
  target_compile_definitions(dem_backend_api_test PRIVATE TOUCHDOWN_TEST_FACTORY=0)
endif()
# Backend::set_plane_velocity on the CPU reference: continuity, the energy ledger, errors.
touchdown_add_test(NAME dem_plane_velocity_test SOURCES plane_velocity_test.cpp
                   LIBS touchdown_dem_test_support)
# Rigid multi-sphere clumps: mass properties, free rotor, drop, sphere equivalences, exclusions.
touchdown_add_test(NAME dem_clump_test SOURCES clump_test.cpp
                   LIBS touchdown_dem_test_support)
# Clumps against an absorbing plane, a moving triangle dish and a moving capsule chain.
touchdown_add_test(NAME dem_clump_boundary_test SOURCES clump_boundary_test.cpp
                   LIBS touchdown_dem_test_support)
# Clump beds from the bed generator (reference_cpu/regolith).
if(TARGET touchdown_regolith)
  touchdown_add_test(NAME dem_clump_bed_test SOURCES clump_bed_test.cpp LIBS touchdown_regolith)
  # Bed statistics by grains: union volumes, contacts between clumps (known answers).
  touchdown_add_test(NAME dem_clump_bed_statistics_test SOURCES clump_bed_statistics_test.cpp
                     LIBS touchdown_regolith)
endif()
# Absorbing planes of an unbonded bed: the Voigt estimate from the contacts (closed forms, clumps,
# periodic seam, bonded beds unchanged, loose cloud refused) and a pulse through a Hertz column.
if(TARGET touchdown_backends)
  touchdown_add_test(NAME dem_absorbing_contact_estimate_test
                     SOURCES absorbing_contact_estimate_test.cpp
                     LIBS touchdown_backends touchdown_dem_setup)
endif()

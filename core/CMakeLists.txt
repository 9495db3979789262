# touchdown_dem_setup: the host set-up shared by every DEM backend (bond list and state, absorbing
# planes, periodic images, a restart's contact-history rules; include/touchdown/dem_setup/), so
# that the CPU reference and the CUDA backend accept the same scenes with the same messages and
# start from bitwise the same values.
add_library(touchdown_dem_setup STATIC dem_setup/bond_setup.cpp dem_setup/absorbing_setup.cpp
                                       dem_setup/scene_rules.cpp dem_setup/clump_body_state.cpp
                                       dem_setup/contact_history_rules.cpp)
target_link_libraries(touchdown_dem_setup
  PUBLIC touchdown_interface PRIVATE touchdown_warnings fmt::fmt)
# The same arithmetic as the backends' own set-up code had: no fused multiply-add contraction.
target_compile_options(touchdown_dem_setup PRIVATE -ffp-contract=off -fno-fast-math)
set_target_properties(touchdown_dem_setup PROPERTIES POSITION_INDEPENDENT_CODE ON)

# touchdown_backends: the backend factory, linking every backend behind include/touchdown/backend.hpp.
if(TARGET touchdown_cpu_dem)
  add_library(touchdown_backends backend_factory.cpp)
  target_link_libraries(touchdown_backends
    PUBLIC touchdown_interface
    PRIVATE touchdown_warnings touchdown_cpu_dem touchdown_cuda)
endif()

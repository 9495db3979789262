# touchdown validation drivers (docs/validation.md): the paper's Table 2 Earth drop, and the
# lunar 4-0 landing as a trend check, on bonded regolith beds with absorbing sides and bottom,
# through the CPU reference (regolith bed tools + the coupled lander landing).
if(NOT TARGET touchdown_coupling OR NOT TARGET touchdown_regolith)
  return()
endif()
add_executable(touchdown_earth_drop earth_drop.cpp)
target_link_libraries(touchdown_earth_drop PRIVATE touchdown_coupling touchdown_regolith
                      touchdown_cpu_dem CLI11::CLI11 fmt::fmt touchdown_warnings)  # cpu_dem: clump volumes
# The candidate readings of the paper's bond stiffness on one small bed (confined compression).
add_executable(touchdown_bond_readings bond_readings.cpp)
target_link_libraries(touchdown_bond_readings PRIVATE touchdown_regolith CLI11::CLI11 fmt::fmt
                      touchdown_warnings)

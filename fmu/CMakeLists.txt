# fmu/: the FMI 2.0 and 3.0 co-simulation layers. One generic C ABI per version
# (fmi2_entry_points.cpp, fmi3_entry_points.cpp, linked into every FMU binary by flexarm_add_fmu)
# over one Slave per FMU.

add_library(flexarm_fmu_core STATIC
  call_state.cpp
  instance_logger.cpp
  state_archive.cpp
  units.cpp
  fmu_definition.cpp
  instance.cpp)
target_include_directories(flexarm_fmu_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_fmu_core PUBLIC flexarm_md_core flexarm_fmi2_headers PRIVATE flexarm_warnings)

# The FMI 3.0 layer over the same Instance and Slave (fmi3_instance.hpp), and its entry points,
# compiled once and linked into every FMI 3.0 binary (cmake/flexarm_fmu.cmake).
add_library(flexarm_fmu3_core STATIC
  fmi3_call_state.cpp
  fmi3_definition.cpp
  fmi3_log_bridge.cpp
  fmi3_instance.cpp
  fmi3_instance_clocks.cpp
  fmi3_instance_state.cpp
  fmi3_instance_derivatives.cpp)
target_link_libraries(flexarm_fmu3_core PUBLIC flexarm_fmu_core flexarm_fmi3_headers PRIVATE flexarm_warnings)
add_library(flexarm_fmi3_entry_points OBJECT fmi3_entry_points.cpp)
target_link_libraries(flexarm_fmi3_entry_points PUBLIC flexarm_fmu3_core PRIVATE flexarm_warnings)

# Only md_gen writes the documentation page (not in a cross build, which makes no md_gen).
if(NOT FLEXARM_BINARIES_ONLY)
  add_library(flexarm_fmu_documentation STATIC documentation.cpp fmi3_documentation.cpp)
  target_link_libraries(flexarm_fmu_documentation PUBLIC flexarm_fmu3_core PRIVATE flexarm_warnings)
endif()

foreach(dir plant two_link_plant rig_adapter lqr computed_torque two_link_computed_torque two_link_lqr bang_bang)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

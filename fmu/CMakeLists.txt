# fmu/: the FMI 2.0 co-simulation layer. One generic C ABI (fmi2_entry_points.cpp, compiled into
# every FMU binary by flexarm_add_fmu) over one Slave per FMU.

add_library(flexarm_fmu_core STATIC
  call_state.cpp
  instance_logger.cpp
  state_archive.cpp
  units.cpp
  fmu_definition.cpp
  instance.cpp)
target_include_directories(flexarm_fmu_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_fmu_core PUBLIC flexarm_md_core flexarm_fmi2_headers PRIVATE flexarm_warnings)

# Only md_gen writes the documentation page (not in a cross build, which makes no md_gen).
if(NOT FLEXARM_BINARIES_ONLY)
  add_library(flexarm_fmu_documentation STATIC documentation.cpp)
  target_link_libraries(flexarm_fmu_documentation PUBLIC flexarm_fmu_core PRIVATE flexarm_warnings)
endif()

foreach(dir plant two_link_plant rig_adapter lqr computed_torque two_link_computed_torque two_link_lqr bang_bang)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

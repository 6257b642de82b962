# The suite mirrors the source folders; each subfolder owns its CMakeLists.txt.
# FLEXARM_TEST_FOLDERS builds a subset (the sanitizer configuration of CI builds only some).
set(FLEXARM_TEST_FOLDERS "model;controllers;modelDescription;fmu;tools;metrics;master;sweep;report;packaging;bench;robustness;fuzz;check;cross;install" CACHE STRING "Test folders to build")
foreach(dir ${FLEXARM_TEST_FOLDERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

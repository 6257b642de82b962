# tools/: the command-line programs (the model CLI, the master) and their libraries.
# A cross build (FLEXARM_BINARIES_ONLY) makes the master alone: the scenarios are packed and the
# cross-check sets written by the host's programs.
set(tool_folders importer ssp metrics master sweep check)
if(FLEXARM_WITH_REPORT)
  list(APPEND tool_folders report)
endif()
if(NOT FLEXARM_BINARIES_ONLY)
  list(APPEND tool_folders scenarios crosscheck)
endif()
foreach(dir ${tool_folders})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(NOT FLEXARM_BINARIES_ONLY)
  add_executable(flexarm-model flexarm_model.cpp)
  target_link_libraries(flexarm-model PRIVATE flexarm_model flexarm_two_link_control flexarm_warnings)
endif()

# The master: `flexarm run`, `sweep`, `report`, `info` and `check` (tools/master/cli.hpp).
add_executable(flexarm flexarm.cpp)
target_link_libraries(flexarm PRIVATE flexarm_master flexarm_sweep flexarm_check flexarm_build_version flexarm_warnings)
if(FLEXARM_WITH_REPORT)
  target_link_libraries(flexarm PRIVATE flexarm_report)
  target_compile_definitions(flexarm PRIVATE FLEXARM_WITH_REPORT)
endif()
if(WIN32)
  # One .exe that needs nothing but Windows' own DLLs: libstdc++, libgcc and winpthread inside.
  target_link_options(flexarm PRIVATE -static)
endif()

# tools/: the command-line programs (the model CLI, the master) and their libraries.
foreach(dir importer ssp metrics master sweep report scenarios check crosscheck)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

add_executable(flexarm-model flexarm_model.cpp)
target_link_libraries(flexarm-model PRIVATE flexarm_model flexarm_warnings)

# The master: `flexarm run`, `sweep`, `report`, `info` and `check` (tools/master/cli.hpp).
add_executable(flexarm flexarm.cpp)
target_compile_definitions(flexarm PRIVATE FLEXARM_VERSION="${PROJECT_VERSION}")
target_link_libraries(flexarm PRIVATE flexarm_master flexarm_sweep flexarm_report flexarm_check flexarm_warnings)

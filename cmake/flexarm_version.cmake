# flexarm_build_version: a library with flexarm::buildVersion() (common/build_version.hpp), the
# project's version and the commit of the source tree. Its one source file is rewritten at every
# build by cmake/flexarm_build_version.cmake, and only when the text changed (a new commit, or
# tracked files changed or restored), so that a build at the same commit recompiles nothing.
# Linked by the master (flexarm --version) and by each FMU's md_gen (the description's
# generationTool); the FMU binaries do not carry it, and the GUID does not hash generationTool
# (modelDescription/guid.cpp), so neither changes with the commit.
set(flexarm_version_source ${PROJECT_BINARY_DIR}/generated/build_version.cpp)
set(flexarm_version_command ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
    -DOUTPUT=${flexarm_version_source} -P ${PROJECT_SOURCE_DIR}/cmake/flexarm_build_version.cmake)
execute_process(COMMAND ${flexarm_version_command})  # the file exists from the configuration on
add_custom_target(flexarm_build_version_stamp
  COMMAND ${flexarm_version_command}
  BYPRODUCTS ${flexarm_version_source}
  COMMENT "Stamping the build's version and commit"
  VERBATIM)
# Built only where linked (a cross build of the FMUs alone has no use for it).
add_library(flexarm_build_version STATIC EXCLUDE_FROM_ALL ${flexarm_version_source})
target_include_directories(flexarm_build_version PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(flexarm_build_version flexarm_build_version_stamp)

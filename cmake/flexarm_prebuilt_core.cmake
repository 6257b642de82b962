# FLEXARM_PREBUILT_CORE_DIR: take the numerical core (flexarm_model, flexarm_control and the
# two-link arm's flexarm_two_link, flexarm_two_link_control) from an ordinary build instead of
# compiling it here.
#
# Why: CI's sanitizer stage (tools/setup.sh --sanitize --core-from build) instruments the code that
# meets outside data (every FMI entry point, the instances and slaves, FMU-state deserialisation,
# the modelDescription and .ssd parsers) with ASan, UBSan and libFuzzer coverage. Compiling the
# Eigen-heavy core a second time under the sanitizers costs about 270 s of clang time, which CI's
# budget on 2 cores does not hold; linked uninstrumented it still runs under ASan's allocator
# (double frees, bad frees and leaks anywhere are caught), only its own loads and stores are not
# checked. tools/setup.sh --sanitize without --core-from instruments everything.
#
# The archives are the GCC build's; clang links them (same libstdc++ ABI, same Eigen headers and
# default SSE2 code, so the same object layouts and alignment).

# flexarm_import_core_library(<target> <folder> LINKS <interface libraries...>)
function(flexarm_import_core_library target folder)
  cmake_parse_arguments(ARG "" "" "LINKS" ${ARGN})
  set(archive ${FLEXARM_PREBUILT_CORE_DIR}/${folder}/lib${target}.a)
  if(NOT EXISTS ${archive})
    message(FATAL_ERROR "FLEXARM_PREBUILT_CORE_DIR=${FLEXARM_PREBUILT_CORE_DIR}: ${archive} does not exist; "
                        "build the ordinary configuration there first (cmake --build <dir> --target ${target})")
  endif()
  add_library(${target} STATIC IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES
    IMPORTED_LOCATION ${archive}
    INTERFACE_INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
    INTERFACE_LINK_LIBRARIES "${ARG_LINKS}")
endfunction()

if(FLEXARM_PREBUILT_CORE_DIR)
  # The core must come from this source tree, or the headers compiled here would not match it.
  set(cache ${FLEXARM_PREBUILT_CORE_DIR}/CMakeCache.txt)
  if(NOT EXISTS ${cache})
    message(FATAL_ERROR "FLEXARM_PREBUILT_CORE_DIR=${FLEXARM_PREBUILT_CORE_DIR} is not a CMake build folder (no CMakeCache.txt)")
  endif()
  file(STRINGS ${cache} core_source REGEX "^flexarm_SOURCE_DIR:STATIC=")
  string(REPLACE "flexarm_SOURCE_DIR:STATIC=" "" core_source "${core_source}")
  if(NOT core_source STREQUAL PROJECT_SOURCE_DIR)
    message(FATAL_ERROR "FLEXARM_PREBUILT_CORE_DIR=${FLEXARM_PREBUILT_CORE_DIR} was built from '${core_source}', "
                        "not from this source tree (${PROJECT_SOURCE_DIR})")
  endif()
  message(STATUS "flexarm: numerical core (model/, controllers/) taken uninstrumented from ${FLEXARM_PREBUILT_CORE_DIR}")
endif()

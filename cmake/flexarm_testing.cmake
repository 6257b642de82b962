# Test code is compiled at -O1 in the optimised configurations: it is set-up and assertions, while
# the code under test (the libraries and the packaged FMUs) keeps the build's own -O2. -O1 takes
# a quarter less compile time over the hundred test sources, and changes no result (no fast-math:
# GCC keeps IEEE semantics at every level, and Eigen's vector kernels are the same at -O1 and -O2).
# GCC 12's -Wmaybe-uninitialized is wrong at -O1 inside Eigen's DenseStorage (the inlining that
# proves the storage set is an -O2 pass); the library code keeps the warning at -O2.
set(FLEXARM_TEST_OPTIMISATION $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>
    $<$<AND:$<CONFIG:Release,RelWithDebInfo,MinSizeRel>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)

# One precompiled header for every test executable (GoogleTest, Eigen's dense solvers, the common
# standard headers), built once by flexarm_test_pch and reused: parsing them took a third of the
# compile time of each of the hundred test sources. GCC only; a header the PCH cannot serve is
# parsed as usual, so the PCH changes compile time, never the meaning of a test.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT TARGET flexarm_test_pch)
  add_executable(flexarm_test_pch ${PROJECT_SOURCE_DIR}/tests/test_pch_anchor.cpp)
  target_link_libraries(flexarm_test_pch PRIVATE Eigen3::Eigen GTest::gtest GTest::gtest_main flexarm_warnings)
  target_include_directories(flexarm_test_pch PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(flexarm_test_pch PRIVATE ${FLEXARM_TEST_OPTIMISATION})
  target_precompile_headers(flexarm_test_pch PRIVATE
    <gtest/gtest.h> <Eigen/Dense> <Eigen/Eigenvalues>
    <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <map> <memory> <optional>
    <random> <set> <sstream> <string> <vector>)
endif()

# flexarm_add_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <label>] [TIMEOUT <s>])
# One GoogleTest executable per source file under test; every TEST becomes its own ctest entry.
function(flexarm_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main flexarm_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FLEXARM_TEST_OPTIMISATION})
  if(TARGET flexarm_test_pch)
    target_precompile_headers(${name} REUSE_FROM flexarm_test_pch)
    # The PCH is C++; a C source in a test (the C-compatibility checks) compiles without it.
    foreach(source ${ARG_SOURCES})
      if(source MATCHES "\\.c$")
        set_source_files_properties(${source} TARGET_DIRECTORY ${name} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
      endif()
    endforeach()
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # The build's folders reach the tests as compile definitions. (gtest_discover_tests writes its
  # PROPERTIES into a script without keeping list separators, so a list-valued ENVIRONMENT or
  # LABELS would be mis-paired: only the schema folder, a single entry, goes by environment, so
  # that a user can point it elsewhere at run time; and each test has a single label.)
  target_compile_definitions(${name} PRIVATE
    FLEXARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLEXARM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FLEXARM_FMU_OUTPUT_DIR="${FLEXARM_FMU_OUTPUT_DIR}" FLEXARM_DEFAULT_FMI2_SCHEMA_DIR="${FLEXARM_FMI2_SCHEMA_DIR}")
  list(LENGTH ARG_LABELS label_count)
  if(label_count GREATER 1)
    message(FATAL_ERROR "flexarm_add_test(${name}): one label per test")
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}"
               ENVIRONMENT "FLEXARM_FMI2_SCHEMA_DIR=${FLEXARM_FMI2_SCHEMA_DIR}")
endfunction()

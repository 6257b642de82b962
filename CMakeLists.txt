cmake_minimum_required(VERSION 3.25)
project(flexarm VERSION 0.1.0 LANGUAGES C CXX)

# flexarm: a flexible robot-arm rig as FMI 2.0 co-simulation FMUs plus a co-simulation master.
# Layers (docs/architecture.md): model -> controllers -> modelDescription -> fmu -> tools.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # every static library ends up inside an FMU (.so)
# Hidden by default: an FMU exports only its fmi2* functions (see fmu/exports.map).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FLEXARM_WERROR "Treat compiler warnings as errors" OFF)
option(FLEXARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLEXARM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; tools/setup.sh --fuzz)" OFF)
option(FLEXARM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLEXARM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FLEXARM_WITH_MPI "flexarm sweep spreads a study over MPI ranks under mpirun (Open MPI)" OFF)
option(FLEXARM_CROSS "Also build every FMU for win64 and aarch64-linux and the master for aarch64-linux, and test them under Wine and qemu-user (docs/platforms.md)" OFF)
# Set by cmake/flexarm_cross.cmake in its sub-builds (with a cross toolchain file): only the FMU
# binaries and, with FLEXARM_BUILD_MASTER, the master; nothing that must run at build time.
option(FLEXARM_BINARIES_ONLY "Build only the FMU binaries (and the master) for the toolchain's target" OFF)
option(FLEXARM_BUILD_MASTER "With FLEXARM_BINARIES_ONLY: build the master as well" ON)
# `flexarm report` runs the model library's studies beside the seeds' figures and draws them with
# python3-matplotlib; the cross-built masters leave it out (it is a Linux tool, and it would
# compile the report and its studies twice more in every CI run).
option(FLEXARM_WITH_REPORT "The master's `flexarm report` command" ON)
set(FLEXARM_PREBUILT_CORE_DIR "" CACHE PATH
    "An ordinary build folder whose flexarm_model and flexarm_control this build links instead of compiling them (cmake/flexarm_prebuilt_core.cmake)")
set(FLEXARM_FMI2_SCHEMA_DIR "${CMAKE_SOURCE_DIR}/../shared/fmi2-schema" CACHE PATH
    "Folder with the official FMI 2.0 XSD files (used by the schema checks when it exists)")
set(FLEXARM_FMI3_STANDARD_DIR "${CMAKE_SOURCE_DIR}/../shared/fmi3-standard" CACHE PATH
    "Folder with the FMI 3.0.2 standard's headers, schemas and text (tests compare against it when it exists)")

if(FLEXARM_BINARIES_ONLY)
  set(FLEXARM_BUILD_TESTS OFF)
  set(FLEXARM_BUILD_BENCHMARKS OFF)
  set(flexarm_with_tools ${FLEXARM_BUILD_MASTER})
else()
  set(flexarm_with_tools ON)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED CONFIG)
find_package(Threads REQUIRED)
# libxml2 and libzip are for the description writer, the master and the checker: never inside an
# FMU binary (modelDescription/CMakeLists.txt), so a cross build of the FMUs alone needs neither.
set(FLEXARM_STATIC_LIBRARIES_DIR "" CACHE PATH
    "A prefix with static libxml2 and libzip for the master (the win64 cross build, cmake/cross/win64_master_libraries.cmake)")
if(flexarm_with_tools AND FLEXARM_STATIC_LIBRARIES_DIR)
  # The same target names as the Debian packages give, so that nothing else changes.
  set(static_dir ${FLEXARM_STATIC_LIBRARIES_DIR})
  add_library(LibXml2::LibXml2 STATIC IMPORTED)
  set_target_properties(LibXml2::LibXml2 PROPERTIES IMPORTED_LOCATION ${static_dir}/lib/libxml2.a
    INTERFACE_INCLUDE_DIRECTORIES ${static_dir}/include/libxml2 INTERFACE_COMPILE_DEFINITIONS LIBXML_STATIC
    INTERFACE_LINK_LIBRARIES "$<$<BOOL:${WIN32}>:ws2_32>")
  add_library(PkgConfig::LIBZIP STATIC IMPORTED)
  set_target_properties(PkgConfig::LIBZIP PROPERTIES IMPORTED_LOCATION ${static_dir}/lib/libzip.a
    INTERFACE_INCLUDE_DIRECTORIES ${static_dir}/include INTERFACE_COMPILE_DEFINITIONS ZIP_STATIC
    INTERFACE_LINK_LIBRARIES "${ZLIB_LIBRARY}")
elseif(flexarm_with_tools)
  find_package(LibXml2 REQUIRED)
  # Debian's libzip CMake package insists on the zipcmp/zipmerge/ziptool programs being installed;
  # pkg-config finds the library without them.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
endif()

# Every function and datum in a section of its own, so that an FMU links only what it calls
# (--gc-sections in cmake/flexarm_fmu.cmake): the FMUs share the model and controller libraries
# but each uses a small part of them.
add_compile_options(-ffunction-sections -fdata-sections)

add_library(flexarm_warnings INTERFACE)
target_compile_options(flexarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${FLEXARM_WERROR}>:-Werror>
                       # mingw-w64's GCC 12 libstdc++ sees overlapping memcpy in plain string
                       # concatenation at -O2 (GCC bug 105329, a false positive)
                       $<$<AND:$<BOOL:${WIN32}>,$<CXX_COMPILER_ID:GNU>>:-Wno-restrict>)
if(FLEXARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FLEXARM_FUZZ)
  # libFuzzer's coverage in everything a fuzz target links (the targets add -fsanitize=fuzzer);
  # always together with the sanitizers, which turn a silent corruption into a crash it can see.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLEXARM_FUZZ needs clang (CC=clang CXX=clang++): libFuzzer is part of clang")
  endif()
  if(NOT FLEXARM_SANITIZE)
    message(FATAL_ERROR "FLEXARM_FUZZ needs FLEXARM_SANITIZE=ON (libFuzzer finds memory errors through ASan)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/flexarm_version.cmake)
include(cmake/flexarm_fmu.cmake)
include(cmake/flexarm_prebuilt_core.cmake)
if(FLEXARM_CROSS AND NOT FLEXARM_BINARIES_ONLY)
  include(cmake/flexarm_cross.cmake)
endif()

add_subdirectory(fmi2)
add_subdirectory(fmi3)
add_subdirectory(model)
add_subdirectory(controllers)
add_subdirectory(modelDescription)
add_subdirectory(fmu)
if(FLEXARM_BINARIES_ONLY)
  get_property(flexarm_fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
  # fmu_drive runs one binary on its platform without the master (tests/cross/fmu_binaries_test).
  add_subdirectory(tests/cross/drive)
  add_custom_target(flexarm_fmu_binaries DEPENDS ${flexarm_fmu_ids} flexarm_fmu_drive)
  if(FLEXARM_BUILD_MASTER)
    add_subdirectory(tools)
  endif()
  return()
endif()
add_subdirectory(tools)

# What a user runs: every packaged FMU, the programs, the cross-check sets and the scenarios as
# .ssp packages (tools/setup.sh builds this; the test command builds everything on top of the same
# tree, with the same flags, so nothing of it is compiled twice).
get_property(flexarm_fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
set(flexarm_product_targets flexarm flexarm-model)
foreach(id ${flexarm_fmu_ids})
  list(APPEND flexarm_product_targets ${id}_fmu)
endforeach()
if(TARGET flexarm_crosscheck_files)
  list(APPEND flexarm_product_targets flexarm_crosscheck_files)
endif()
if(TARGET flexarm_scenario_packages)
  list(APPEND flexarm_product_targets flexarm_scenario_packages)
endif()
add_custom_target(flexarm_product)
add_dependencies(flexarm_product ${flexarm_product_targets})
# cmake --install and cpack -G DEB: the product, laid out as in this build folder.
include(cmake/flexarm_install.cmake)

if(FLEXARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(cmake/flexarm_testing.cmake)
  add_subdirectory(tests)
endif()

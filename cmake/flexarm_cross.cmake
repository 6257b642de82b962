# FLEXARM_CROSS: every FMU also for win64 (mingw-w64) and 64-bit ARM Linux (aarch64), and the
# master for both, as sub-builds of this same source tree (docs/platforms.md).
#
#   sundials_source       Debian's source package of the host's SUNDIALS (cross/fetch_debian_source.sh)
#   sundials_<platform>   its CVODE (with the serial vector, dense matrix and linear solver it
#                         carries), static, into build/cross/<platform>/sundials-install
#   flexarm_cross_<platform>  this tree with FLEXARM_BINARIES_ONLY and the platform's toolchain
#                         file: the FMU binaries of both FMI versions (and the master where it
#                         builds), nothing that runs at build time. The host build writes the
#                         descriptions and packs every platform's binary into the .fmu of its
#                         version (cmake/flexarm_fmu.cmake).
#
# Fused multiply-add is kept out of the cross builds where flags can reach it: aarch64 has it, and a
# fused a*b+c rounds once where x86-64's baseline (no FMA: linux64 and win64) rounds twice.
#   - GCC contracts a*b+c by default in C++ (-ffp-contract=fast): -ffp-contract=off;
#   - Eigen's NEON packet pmadd calls vfmaq_f64 when __ARM_FEATURE_FMA is defined
#     (Eigen/src/Core/arch/NEON/PacketMath.h): -U__ARM_FEATURE_FMA.
# What remains on ARM is Eigen's NEON kernels themselves: they order a product's operations
# differently from the SSE2 ones (with vectorisation off on both, the two platforms' products,
# factorisations and eigensolvers are bit-identical), so the ARM results differ from linux64's in
# the last bits (docs/platforms.md).
include(ExternalProject)

set(FLEXARM_CROSS_FP_CONTRACT off CACHE STRING "-ffp-contract= of the cross builds (off: the same rounding as linux64)")
set(flexarm_cross_dir ${PROJECT_BINARY_DIR}/cross)
set(flexarm_sundials_source ${flexarm_cross_dir}/sundials-src)

ExternalProject_Add(sundials_source
  PREFIX ${flexarm_cross_dir}/sundials-source
  SOURCE_DIR ${flexarm_sundials_source}
  DOWNLOAD_COMMAND ${PROJECT_SOURCE_DIR}/cmake/cross/fetch_debian_source.sh libsundials-dev sundials ${flexarm_sundials_source} "6.4.*"
  CONFIGURE_COMMAND "" BUILD_COMMAND "" INSTALL_COMMAND "")

# The sub-builds share the caller's make job server ($(MAKE)), so -j2 stays two jobs in all.
if(CMAKE_GENERATOR MATCHES "Makefiles")
  set(flexarm_cross_make $(MAKE))
else()
  set(flexarm_cross_make ${CMAKE_COMMAND} --build . --)
endif()

# flexarm_add_cross_platform(<name> TOOLCHAIN <file> FOLDER <binaries/ folder> FMI3_FOLDER <tuple>
#                            SUFFIX <.dll|.so> [EXECUTABLE_SUFFIX .exe] MASTER <ON|OFF> [EXTRA_FLAGS <flags>])
function(flexarm_add_cross_platform name)
  cmake_parse_arguments(ARG "" "TOOLCHAIN;FOLDER;FMI3_FOLDER;SUFFIX;EXECUTABLE_SUFFIX;MASTER;EXTRA_FLAGS" "" ${ARGN})
  set(toolchain ${PROJECT_SOURCE_DIR}/cmake/toolchains/${ARG_TOOLCHAIN})
  set(prefix ${flexarm_cross_dir}/${name})
  set(sundials ${prefix}/sundials-install)
  set(flags "-ffp-contract=${FLEXARM_CROSS_FP_CONTRACT} ${ARG_EXTRA_FLAGS}")
  ExternalProject_Add(sundials_${name}
    PREFIX ${prefix}/sundials
    SOURCE_DIR ${flexarm_sundials_source}
    DOWNLOAD_COMMAND ""
    INSTALL_DIR ${sundials}
    DEPENDS sundials_source
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${toolchain}
    CMAKE_CACHE_ARGS
      -DCMAKE_INSTALL_PREFIX:PATH=${sundials} -DCMAKE_INSTALL_LIBDIR:STRING=lib
      -DCMAKE_BUILD_TYPE:STRING=Release "-DCMAKE_C_FLAGS_RELEASE:STRING=-O2 -DNDEBUG"
      -DCMAKE_C_FLAGS:STRING=${flags} -DCMAKE_POSITION_INDEPENDENT_CODE:BOOL=ON
      -DBUILD_SHARED_LIBS:BOOL=OFF -DBUILD_STATIC_LIBS:BOOL=ON
      -DBUILD_ARKODE:BOOL=OFF -DBUILD_CVODE:BOOL=ON -DBUILD_CVODES:BOOL=OFF -DBUILD_IDA:BOOL=OFF
      -DBUILD_IDAS:BOOL=OFF -DBUILD_KINSOL:BOOL=OFF -DBUILD_FORTRAN_MODULE_INTERFACE:BOOL=OFF
      -DEXAMPLES_ENABLE_C:BOOL=OFF -DEXAMPLES_ENABLE_CXX:BOOL=OFF -DEXAMPLES_INSTALL:BOOL=OFF
      -DBUILD_TESTING:BOOL=OFF -DSUNDIALS_INDEX_SIZE:STRING=64 -DSUNDIALS_PRECISION:STRING=double
    BUILD_COMMAND ${flexarm_cross_make}
    BUILD_BYPRODUCTS ${sundials}/lib/libsundials_cvode.a)

  set(binaries ${prefix}/flexarm/fmu_binaries)
  set(targets flexarm_fmu_binaries)
  set(byproducts ${prefix}/flexarm/tests/cross/drive/flexarm_fmu_drive${ARG_EXECUTABLE_SUFFIX})
  foreach(id ${flexarm_cross_fmu_ids})
    list(APPEND byproducts ${binaries}/${id}/${id}${ARG_SUFFIX} ${binaries}/fmi3/${id}/${id}${ARG_SUFFIX})
  endforeach()
  list(APPEND byproducts ${prefix}/flexarm/tests/cross/drive/flexarm_fmu3_drive${ARG_EXECUTABLE_SUFFIX})
  if(ARG_MASTER)
    list(APPEND targets flexarm)
    list(APPEND byproducts ${prefix}/flexarm/tools/flexarm${ARG_EXECUTABLE_SUFFIX})
  endif()
  set(depends sundials_${name})
  set(library_args)
  if(ARG_MASTER AND name STREQUAL "win64")
    list(APPEND depends flexarm_win64_libraries)
    set(library_args ${flexarm_win64_library_args})
  endif()
  ExternalProject_Add(flexarm_cross_${name}
    PREFIX ${prefix}/flexarm-stamp
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${prefix}/flexarm
    DOWNLOAD_COMMAND ""
    DEPENDS ${depends}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${toolchain}
    CMAKE_CACHE_ARGS
      -DFLEXARM_BINARIES_ONLY:BOOL=ON -DFLEXARM_BUILD_MASTER:BOOL=${ARG_MASTER}
      -DFLEXARM_WERROR:BOOL=${FLEXARM_WERROR} -DFLEXARM_BUILD_TESTS:BOOL=OFF
      -DFLEXARM_BUILD_BENCHMARKS:BOOL=OFF -DFLEXARM_WITH_MPI:BOOL=OFF -DFLEXARM_WITH_REPORT:BOOL=OFF
      # One translation unit per target (its sources concatenated): the sub-builds compile what the
      # host already did, so they are CI's cost only; unity cut the win64 one's CPU time from 8.9
      # to 5.6 min. The results do not change (cross_results_test, fmu_binaries_test), and code in
      # a cross-built target must not repeat a name at namespace scope across its files.
      -DCMAKE_UNITY_BUILD:BOOL=ON
      -DCMAKE_BUILD_TYPE:STRING=${CMAKE_BUILD_TYPE}
      "-DCMAKE_CXX_FLAGS_RELEASE:STRING=${CMAKE_CXX_FLAGS_RELEASE}"
      "-DCMAKE_C_FLAGS_RELEASE:STRING=${CMAKE_C_FLAGS_RELEASE}"
      -DCMAKE_CXX_FLAGS:STRING=${flags} -DCMAKE_C_FLAGS:STRING=${flags}
      -DSUNDIALS_DIR:PATH=${sundials}/lib/cmake/sundials
      -DEigen3_DIR:PATH=${Eigen3_DIR}
      -DFLEXARM_FMI2_SCHEMA_DIR:PATH=${FLEXARM_FMI2_SCHEMA_DIR}
      ${library_args}
    BUILD_COMMAND ${flexarm_cross_make} ${targets}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${byproducts})

  set_property(GLOBAL APPEND PROPERTY FLEXARM_CROSS_PLATFORMS ${name})
  set_property(GLOBAL PROPERTY FLEXARM_CROSS_${name}_FOLDER ${ARG_FOLDER})
  set_property(GLOBAL PROPERTY FLEXARM_CROSS_${name}_FMI3_FOLDER ${ARG_FMI3_FOLDER})
  set_property(GLOBAL PROPERTY FLEXARM_CROSS_${name}_SUFFIX ${ARG_SUFFIX})
  set_property(GLOBAL PROPERTY FLEXARM_CROSS_${name}_BINARIES ${binaries})
  set_property(GLOBAL PROPERTY FLEXARM_CROSS_${name}_MASTER $<$<BOOL:${ARG_MASTER}>:${prefix}/flexarm/tools/flexarm>)
endfunction()

# Every FMU is cross-built (the sub-build's flexarm_fmu_binaries); their names are read from the
# fmu/ folders here only to declare the files as by-products of the sub-build.
set(flexarm_cross_fmu_ids)
file(GLOB fmu_lists ${PROJECT_SOURCE_DIR}/fmu/*/CMakeLists.txt)
foreach(list_file ${fmu_lists})
  file(STRINGS ${list_file} calls REGEX "^flexarm_add_fmu\\([A-Za-z0-9_]+")
  foreach(call ${calls})
    string(REGEX REPLACE "^flexarm_add_fmu\\(([A-Za-z0-9_]+).*" "\\1" id "${call}")
    list(APPEND flexarm_cross_fmu_ids ${id})
  endforeach()
endforeach()
set_property(GLOBAL PROPERTY FLEXARM_CROSS_FMU_IDS ${flexarm_cross_fmu_ids})
include(${CMAKE_CURRENT_LIST_DIR}/cross/win64_master_libraries.cmake)
flexarm_add_cross_platform(win64 TOOLCHAIN x86_64-w64-mingw32.cmake FOLDER win64 FMI3_FOLDER x86_64-windows SUFFIX .dll
                           EXECUTABLE_SUFFIX .exe MASTER ON)
flexarm_add_cross_platform(aarch64 TOOLCHAIN aarch64-linux-gnu.cmake FOLDER aarch64-linux FMI3_FOLDER aarch64-linux
                           SUFFIX .so MASTER ON
                           EXTRA_FLAGS -U__ARM_FEATURE_FMA)

# flexarm_add_fmu(<modelIdentifier> DEFINITION <function> LIBS <slave libraries...>)
#
# Builds one FMI 2.0 co-simulation FMU:
#   1. the shared library <modelIdentifier>.so: the generic entry points plus the slave, hidden
#      visibility, a version script that exports only fmi2*, libstdc++/libgcc and SUNDIALS linked
#      statically and every archive's symbols kept local (--exclude-libs,ALL), unused sections
#      dropped and the static symbol table stripped;
#   2. <modelIdentifier>_md_gen, a host program that writes modelDescription.xml and
#      documentation/index.html from the same variable table, after the FMI rule checks and (when
#      the schema folder exists) XSD validation;
#   3. the zip <modelIdentifier>.fmu in FLEXARM_FMU_OUTPUT_DIR with the standard layout, holding
#      binaries/linux64 and, with FLEXARM_CROSS, binaries/win64 and binaries/aarch64-linux built by
#      cmake/flexarm_cross.cmake (docs/platforms.md).
set(FLEXARM_FMU_OUTPUT_DIR "${PROJECT_BINARY_DIR}/fmus" CACHE INTERNAL "Folder where every packaged .fmu lands")
set(FLEXARM_FMU_STAGING_DIR "${PROJECT_BINARY_DIR}/fmu_staging" CACHE INTERNAL "Unzipped FMU trees")

function(flexarm_add_fmu id)
  cmake_parse_arguments(ARG "" "DEFINITION" "LIBS" ${ARGN})
  if(NOT ARG_DEFINITION)
    message(FATAL_ERROR "flexarm_add_fmu(${id}): DEFINITION <function> is required")
  endif()
  set(fmu_dir ${PROJECT_SOURCE_DIR}/fmu)

  add_library(${id} SHARED ${fmu_dir}/fmi2_entry_points.cpp ${fmu_dir}/this_fmu.cpp ${fmu_dir}/runtime_unload.cpp)
  target_compile_definitions(${id} PRIVATE FLEXARM_FMU_DEFINITION=${ARG_DEFINITION}
                             $<$<NOT:$<BOOL:${FLEXARM_SANITIZE}>>:FLEXARM_STATIC_LIBSTDCXX>)
  target_link_libraries(${id} PRIVATE ${ARG_LIBS} flexarm_fmu_core flexarm_warnings)
  # A DLL is a RUNTIME output on Windows, a .so a LIBRARY output elsewhere: both land in one folder.
  set_target_properties(${id} PROPERTIES
    PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fmu_binaries/${id}
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fmu_binaries/${id}
    ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fmu_binaries/${id}/import)
  if(WIN32)
    # PE: the fmi2* functions are the only __declspec(dllexport) symbols (fmi2/fmi2Functions.h),
    # which turns ld's export-everything default off; -static takes libstdc++, libgcc and
    # winpthread into the DLL, so it needs only KERNEL32 and msvcrt (tests/cross checks both).
    target_link_options(${id} PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined -Wl,--gc-sections
                        -Wl,--strip-all -static -static-libstdc++ -static-libgcc)
  else()
    set_target_properties(${id} PROPERTIES LINK_DEPENDS ${fmu_dir}/exports.map)
    target_link_options(${id} PRIVATE
      -Wl,--version-script=${fmu_dir}/exports.map
      -Wl,--exclude-libs,ALL
      # Sanitizer runtimes live in the executable under clang, so a sanitized FMU leaves them undefined.
      $<$<NOT:$<BOOL:${FLEXARM_SANITIZE}>>:-Wl,--no-undefined>
      -Wl,--gc-sections
      # Only the dynamic symbols (the fmi2* functions) are needed; the sanitizer builds keep the
      # symbol table for their reports.
      $<$<BOOL:${FLEXARM_SANITIZE}>:-Wl,--strip-debug>
      $<$<NOT:$<BOOL:${FLEXARM_SANITIZE}>>:-Wl,--strip-all>
      $<$<NOT:$<BOOL:${FLEXARM_SANITIZE}>>:-static-libstdc++>
      $<$<NOT:$<BOOL:${FLEXARM_SANITIZE}>>:-static-libgcc>)
  endif()
  set_property(GLOBAL APPEND PROPERTY FLEXARM_FMUS ${id})
  if(FLEXARM_BINARIES_ONLY)
    # A cross build (cmake/flexarm_cross.cmake) makes the binary only; the host build describes
    # and packages it.
    return()
  endif()

  # md_gen's main() is the same for every FMU: compiled once, linked with each FMU's this_fmu.cpp.
  if(NOT TARGET flexarm_md_gen_main)
    add_library(flexarm_md_gen_main OBJECT ${fmu_dir}/md_gen_main.cpp)
    target_link_libraries(flexarm_md_gen_main PUBLIC flexarm_fmu_documentation flexarm_md_xml flexarm_build_version
                          PRIVATE flexarm_warnings)
  endif()
  add_executable(${id}_md_gen ${fmu_dir}/this_fmu.cpp)
  target_compile_definitions(${id}_md_gen PRIVATE FLEXARM_FMU_DEFINITION=${ARG_DEFINITION})
  target_link_libraries(${id}_md_gen PRIVATE flexarm_md_gen_main ${ARG_LIBS} flexarm_fmu_documentation flexarm_md_xml
                        flexarm_warnings)

  set(stage ${FLEXARM_FMU_STAGING_DIR}/${id})
  # The cross-built binaries of the same FMU (FLEXARM_CROSS, cmake/flexarm_cross.cmake), each into
  # its platform folder of the one archive: the project's FMUs (fmu/), not the test suite's.
  set(cross_copies)
  set(cross_files)
  set(cross_targets)
  get_property(platforms GLOBAL PROPERTY FLEXARM_CROSS_PLATFORMS)
  get_property(cross_ids GLOBAL PROPERTY FLEXARM_CROSS_FMU_IDS)
  if(NOT id IN_LIST cross_ids)
    set(platforms)
  endif()
  foreach(platform ${platforms})
    get_property(folder GLOBAL PROPERTY FLEXARM_CROSS_${platform}_FOLDER)
    get_property(suffix GLOBAL PROPERTY FLEXARM_CROSS_${platform}_SUFFIX)
    get_property(binaries GLOBAL PROPERTY FLEXARM_CROSS_${platform}_BINARIES)
    set(binary ${binaries}/${id}/${id}${suffix})
    list(APPEND cross_copies COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/${folder}
                             COMMAND ${CMAKE_COMMAND} -E copy ${binary} ${stage}/binaries/${folder}/${id}${suffix})
    list(APPEND cross_files ${binary})
    list(APPEND cross_targets flexarm_cross_${platform})
  endforeach()
  set(fmu ${FLEXARM_FMU_OUTPUT_DIR}/${id}.fmu)
  add_custom_command(OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
    COMMAND $<TARGET_FILE:${id}_md_gen> --out ${stage} --schema ${FLEXARM_FMI2_SCHEMA_DIR}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/linux64 ${FLEXARM_FMU_OUTPUT_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${id}> ${stage}/binaries/linux64/${id}.so
    ${cross_copies}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage}
            ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip modelDescription.xml binaries documentation
    DEPENDS ${id} ${id}_md_gen ${cross_files}
    COMMENT "Packaging ${id}.fmu"
    VERBATIM)
  add_custom_target(${id}_fmu ALL DEPENDS ${fmu})
  if(cross_targets)
    add_dependencies(${id}_fmu ${cross_targets})
  endif()
endfunction()

# tests/check/: `flexarm check` (tools/check) and the cross-check sets (tools/crosscheck), with the
# project's FMUs, the third-party-style Dahlquist FMUs of tests/data, the rogue variants built
# here (rogue/rogue_dahlquist.c: one broken runtime rule each) and the Decay FMUs of
# tests/check_fmus (the checker's own limits: long runs, hangs, Model Exchange, near restores).
if(NOT TARGET flexarm_test_fmus)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_BINARY_DIR}/tests/data)
endif()
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/check_fmus ${CMAKE_BINARY_DIR}/tests/check_fmus)

set(flexarm_rogue_fmu_dir ${CMAKE_CURRENT_BINARY_DIR}/rogue_fmus)
add_custom_target(flexarm_rogue_fmus)

# flexarm_add_rogue_fmu(<name> [DEFINES <ROGUE_...>]): ${flexarm_rogue_fmu_dir}/<name>.fmu, packaged
# like the Dahlquist FMUs (the same description, the binary built from rogue_dahlquist.c).
function(flexarm_add_rogue_fmu name)
  cmake_parse_arguments(ARG "" "" "DEFINES" ${ARGN})
  set(DAHLQUIST_MD_GUID ${FLEXARM_TEST_DAHLQUIST_GUID})
  set(DAHLQUIST_FMI_VERSION 2.0)
  set(DAHLQUIST_INTERFACE CoSimulation)
  set(DAHLQUIST_INTERFACE_ATTRIBUTES
      "canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\"")
  set(staging ${CMAKE_CURRENT_BINARY_DIR}/rogue_staging/${name})
  configure_file(${FLEXARM_TEST_DATA_SOURCE_DIR}/dahlquist/modelDescription.xml.in
                 ${staging}/modelDescription.xml @ONLY)
  add_library(${name}_binary SHARED ${CMAKE_CURRENT_SOURCE_DIR}/rogue/rogue_dahlquist.c)
  set_target_properties(${name}_binary PROPERTIES
    PREFIX "" OUTPUT_NAME dahlquist
    LIBRARY_OUTPUT_DIRECTORY ${staging}/binaries/linux64
    C_VISIBILITY_PRESET hidden)
  target_include_directories(${name}_binary PRIVATE ${FLEXARM_TEST_DATA_SOURCE_DIR}/dahlquist)
  target_compile_definitions(${name}_binary PRIVATE
    "DAHLQUIST_GUID=\"${FLEXARM_TEST_DAHLQUIST_GUID}\"" ${ARG_DEFINES})
  target_link_libraries(${name}_binary PRIVATE flexarm_fmi2_headers flexarm_warnings m)
  set(fmu ${flexarm_rogue_fmu_dir}/${name}.fmu)
  add_custom_command(OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${flexarm_rogue_fmu_dir}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
    COMMAND ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip modelDescription.xml binaries
    WORKING_DIRECTORY ${staging}
    DEPENDS ${staging}/modelDescription.xml ${name}_binary
    COMMENT "Packaging test FMU ${name}.fmu"
    VERBATIM)
  add_custom_target(${name}_fmu DEPENDS ${fmu})
  add_dependencies(flexarm_rogue_fmus ${name}_fmu)
endfunction()

flexarm_add_rogue_fmu(rogue_strict_getters)
flexarm_add_rogue_fmu(rogue_keeps_name_pointer DEFINES ROGUE_KEEPS_NAME_POINTER)
flexarm_add_rogue_fmu(rogue_null_category DEFINES ROGUE_NULL_CATEGORY)
flexarm_add_rogue_fmu(rogue_accepts_any_guid DEFINES ROGUE_ACCEPTS_ANY_GUID)
flexarm_add_rogue_fmu(rogue_forgets_state DEFINES ROGUE_FORGETS_STATE)
flexarm_add_rogue_fmu(rogue_crashes_on_early_step DEFINES ROGUE_CRASHES_ON_EARLY_STEP)
flexarm_add_rogue_fmu(rogue_hangs_on_early_exit DEFINES ROGUE_HANGS_ON_EARLY_EXIT)
flexarm_add_rogue_fmu(rogue_discards_after_one_second DEFINES ROGUE_DISCARDS_AFTER_ONE_SECOND)
flexarm_add_rogue_fmu(rogue_computes_on_read DEFINES ROGUE_COMPUTES_ON_READ)
flexarm_add_rogue_fmu(rogue_logs_under_model_identifier DEFINES ROGUE_LOGS_UNDER_MODEL_IDENTIFIER)

# The Modelica Association's Reference FMUs, read where they are (never copied into the project);
# the tests that use them skip with a message when the folder is absent.
set(FLEXARM_REFERENCE_FMU_DIR ${PROJECT_SOURCE_DIR}/../shared/reference-fmus/2.0)

set(flexarm_check_test_definitions
  "FLEXARM_REFERENCE_FMU_DIR=\"${FLEXARM_REFERENCE_FMU_DIR}\""
  "FLEXARM_TEST_FMU_DIR=\"${FLEXARM_TEST_FMU_DIR}\""
  "FLEXARM_ROGUE_FMU_DIR=\"${flexarm_rogue_fmu_dir}\""
  "FLEXARM_CHECK_FMU_DIR=\"${FLEXARM_CHECK_FMU_DIR}\""
  "FLEXARM_FMU_STAGING_DIR=\"${FLEXARM_FMU_STAGING_DIR}\""
  "FLEXARM_CROSSCHECK_DIR=\"${FLEXARM_CROSSCHECK_DIR}\""
  "FLEXARM_TEST_DAHLQUIST_GUID=\"${FLEXARM_TEST_DAHLQUIST_GUID}\""
  "FLEXARM_EXECUTABLE=\"$<TARGET_FILE:flexarm>\"")

# flexarm_add_check_test(<name> [SOURCES <extra>] [LIBS <targets>] [FMUS] [EXECUTABLE]): one test
# executable per source file (<name>.cpp); FMUS builds every FMU and cross-check set it opens.
function(flexarm_add_check_test name)
  cmake_parse_arguments(ARG "FMUS;EXECUTABLE" "" "SOURCES;LIBS" ${ARGN})
  flexarm_add_test(${name} SOURCES ${name}.cpp ${ARG_SOURCES} LIBS flexarm_check ${ARG_LIBS} LABELS check)
  target_compile_definitions(${name} PRIVATE ${flexarm_check_test_definitions})
  if(ARG_FMUS)
    add_dependencies(${name} flexarm_test_fmus flexarm_rogue_fmus flexarm_check_fmus flexarm_crosscheck_files)
    get_property(project_fmus GLOBAL PROPERTY FLEXARM_FMUS)
    foreach(id ${project_fmus})
      add_dependencies(${name} ${id}_fmu)
    endforeach()
  endif()
  if(ARG_EXECUTABLE)
    add_dependencies(${name} flexarm)
  endif()
endfunction()

flexarm_add_check_test(finding_test)
flexarm_add_check_test(cross_check_files_test)
flexarm_add_check_test(input_signals_test)
flexarm_add_check_test(result_comparison_test)
flexarm_add_check_test(experiment_test)
flexarm_add_check_test(archive_rules_test)
flexarm_add_check_test(isolation_test)
flexarm_add_check_test(schema_location_test)
flexarm_add_check_test(platform_binaries_test FMUS SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
if(FLEXARM_CROSS)
  target_compile_definitions(platform_binaries_test PRIVATE FLEXARM_CROSS_PLATFORMS)
endif()
flexarm_add_check_test(check_fmu_test FMUS SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
flexarm_add_check_test(cross_check_sets_test FMUS LIBS flexarm_crosscheck_sets)
flexarm_add_check_test(check_executable_test FMUS EXECUTABLE)
flexarm_add_check_test(reference_fmus_check_test EXECUTABLE)
flexarm_add_check_test(broken_reference_fmus_test SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
# FMI 3.0: the Reference FMUs 3.0, the project's FMI 3.0 FMUs, broken copies, and the binaries of
# rogue/rogue_dahlquist3.c (one broken runtime rule each), which the test packs with the
# Reference FMU Dahlquist 3.0's description: ${rogue3_dir}/<name>/Dahlquist.so.
set(rogue3_dir ${CMAKE_CURRENT_BINARY_DIR}/rogue3)
flexarm_add_check_test(fmi3_check_test FMUS SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
foreach(rogue strict ACCEPTS_ANY_TOKEN STEPS_PAST_STOP FORGETS_STATE COMPUTES_ON_READ ALLOWS_ANY_CALL)
  string(TOLOWER ${rogue} name)
  add_library(rogue3_${name} SHARED ${CMAKE_CURRENT_SOURCE_DIR}/rogue/rogue_dahlquist3.c)
  set_target_properties(rogue3_${name} PROPERTIES PREFIX "" OUTPUT_NAME Dahlquist
    LIBRARY_OUTPUT_DIRECTORY ${rogue3_dir}/${name} C_VISIBILITY_PRESET hidden)
  if(NOT rogue STREQUAL "strict")
    target_compile_definitions(rogue3_${name} PRIVATE ROGUE3_${rogue})
  endif()
  target_link_libraries(rogue3_${name} PRIVATE flexarm_fmi3_headers m)
  add_dependencies(fmi3_check_test rogue3_${name})
endforeach()
target_compile_definitions(fmi3_check_test PRIVATE
  "FLEXARM_ROGUE3_DIR=\"${rogue3_dir}\""
  "FLEXARM_REFERENCE_FMU3_DIR=\"${PROJECT_SOURCE_DIR}/../shared/reference-fmus/3.0\""
  "FLEXARM_FMI3_STANDARD_DIR=\"${FLEXARM_FMI3_STANDARD_DIR}\"")
get_property(flexarm_project_fmus GLOBAL PROPERTY FLEXARM_FMUS)
foreach(id ${flexarm_project_fmus})
  add_dependencies(fmi3_check_test ${id}_fmi3_fmu)
endforeach()
if(FLEXARM_CROSS)
  target_compile_definitions(fmi3_check_test PRIVATE FLEXARM_CROSS_PLATFORMS)
endif()
# tests/master/subprocess.hpp brings the master's test paths along.
target_compile_definitions(check_executable_test PRIVATE
  "FLEXARM_MASTER_TEST_FMU_DIR=\"${FLEXARM_MASTER_TEST_FMU_DIR}\"" "FLEXARM_SCENARIO_DIR=\"${FLEXARM_SCENARIO_DIR}\"")
flexarm_add_check_test(runtime_stages_test FMUS)
flexarm_add_check_test(model_exchange_drive_test FMUS)
flexarm_add_check_test(row_difference_test)

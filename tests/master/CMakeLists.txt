# tests/master/: the co-simulation master (tools/master, tools/flexarm.cpp) with the test FMUs of
# tests/master_fmus, the project's FMUs and the third-party-style FMUs of tests/data.
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/master_fmus ${CMAKE_BINARY_DIR}/tests/master_fmus)
if(NOT TARGET flexarm_test_fmus)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_BINARY_DIR}/tests/data)
endif()

set(flexarm_master_test_definitions
  "FLEXARM_MASTER_TEST_FMU_DIR=\"${FLEXARM_MASTER_TEST_FMU_DIR}\""
  "FLEXARM_FMU_OUTPUT_DIR=\"${FLEXARM_FMU_OUTPUT_DIR}\""
  "FLEXARM_TEST_FMU_DIR=\"${FLEXARM_TEST_FMU_DIR}\""
  "FLEXARM_SCENARIO_DIR=\"${FLEXARM_SCENARIO_DIR}\""
  "FLEXARM_EXECUTABLE=\"$<TARGET_FILE:flexarm>\"")

# flexarm_add_master_test(<name> [SOURCES <extra files>] [LIBS <targets>] [FMUS] [EXECUTABLE])
# One test executable per source file under test (<name>.cpp); FMUS builds every FMU the tests
# open first, EXECUTABLE the flexarm program.
function(flexarm_add_master_test name)
  cmake_parse_arguments(ARG "FMUS;EXECUTABLE" "" "SOURCES;LIBS" ${ARGN})
  flexarm_add_test(${name} SOURCES ${name}.cpp ${ARG_SOURCES}
                   LIBS flexarm_master ${ARG_LIBS} LABELS master)
  target_compile_definitions(${name} PRIVATE ${flexarm_master_test_definitions})
  if(ARG_FMUS)
    add_dependencies(${name} flexarm_master_test_fmus flexarm_test_fmus FlexibleArm_fmu
                     BangBangTorque_fmu)
  endif()
  if(ARG_EXECUTABLE)
    add_dependencies(${name} flexarm)
  endif()
endfunction()

flexarm_add_master_test(value_test FMUS)
flexarm_add_master_test(algorithm_test)
flexarm_add_master_test(digraph_test)
flexarm_add_master_test(dependencies_test)
flexarm_add_master_test(flexarm_annotations_test)
flexarm_add_master_test(system_package_test SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
flexarm_add_master_test(loaded_system_test FMUS SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
flexarm_add_master_test(assignment_test FMUS)
flexarm_add_master_test(port_graph_test FMUS)
flexarm_add_master_test(component_order_test FMUS)
flexarm_add_master_test(propagation_test FMUS)
flexarm_add_master_test(master_test FMUS)
flexarm_add_master_test(recorder_test FMUS)
flexarm_add_master_test(csv_writer_test)
flexarm_add_master_test(run_test FMUS LIBS flexarm_model)
flexarm_add_master_test(run_summary_test)
flexarm_add_master_test(progress_bar_test)
flexarm_add_master_test(interrupt_test)
flexarm_add_master_test(fmu_info_test FMUS)
flexarm_add_master_test(zip_writer_test)
flexarm_add_master_test(package_annotations_test)
target_compile_definitions(package_annotations_test PRIVATE "FLEXARM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
flexarm_add_master_test(pack_test FMUS)
target_compile_definitions(pack_test PRIVATE "FLEXARM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
add_dependencies(pack_test flexarm_scenario_packages)  # the scenarios' FMUs, next to the copies
flexarm_add_master_test(cli_test)
flexarm_add_master_test(flexarm_executable_test FMUS EXECUTABLE LIBS flexarm_model
  SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
add_dependencies(flexarm_executable_test flexarm_scenario_packages)  # runs the shipped .ssp

# SSP 1.0 constructs other tools write (nested systems, mappings, units, transformations,
# dictionaries), from the hand-written systems of tests/data/ssp; the Feedthrough Reference FMU
# where ../shared has it.
flexarm_add_master_test(ssp_constructs_test FMUS SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
target_compile_definitions(ssp_constructs_test PRIVATE
  "FLEXARM_TEST_DATA_SOURCE_DIR=\"${FLEXARM_TEST_DATA_SOURCE_DIR}\""
  "FLEXARM_REFERENCE_FMU_DIR=\"${PROJECT_SOURCE_DIR}/../shared/reference-fmus/2.0\"")

# A packed scenario run by OpenModelica's OMSimulator, where it is installed (FLEXARM_OMSIMULATOR
# or PATH; skipped otherwise).
flexarm_add_master_test(omsimulator_test FMUS EXECUTABLE)
add_dependencies(omsimulator_test flexarm_scenario_packages)

# The Modelica Association's Reference FMUs, run where they are (../shared/reference-fmus/2.0; the
# tests skip with a message when the folder is absent).
flexarm_add_master_test(reference_fmus_test)
target_compile_definitions(reference_fmus_test PRIVATE
  "FLEXARM_REFERENCE_FMU_DIR=\"${PROJECT_SOURCE_DIR}/../shared/reference-fmus/2.0\"")

# The closed-loop scenarios need every project FMU.
flexarm_add_master_test(closed_loop_scenarios_test FMUS)
get_property(project_fmus GLOBAL PROPERTY FLEXARM_FMUS)
foreach(id ${project_fmus})
  add_dependencies(closed_loop_scenarios_test ${id}_fmu)
endforeach()

# The two-link scenarios against the two-link libraries run directly.
flexarm_add_master_test(two_link_scenarios_test FMUS LIBS flexarm_two_link_control)
add_dependencies(two_link_scenarios_test TwoLinkArm_fmu TwoLinkComputedTorque_fmu TwoLinkLqr_fmu)

# The Reference FMUs 3.0 (../shared/reference-fmus/3.0), beside the 2.0 ones in mixed systems.
flexarm_add_master_test(reference_fmus3_test EXECUTABLE SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
target_compile_definitions(reference_fmus3_test PRIVATE
  "FLEXARM_REFERENCE_FMU3_DIR=\"${PROJECT_SOURCE_DIR}/../shared/reference-fmus/3.0\""
  "FLEXARM_REFERENCE_FMU_DIR=\"${PROJECT_SOURCE_DIR}/../shared/reference-fmus/2.0\"")

# tests/tools/: the importer (tools/importer) and the system and parameter-set readers (tools/ssp).
if(NOT TARGET flexarm_test_fmus)
  # tests/CMakeLists.txt does not list tests/data; its binary folder is the natural one.
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_BINARY_DIR}/tests/data)
endif()

# Where the tests find their inputs: compiled in, so a test runs the same from any folder.
set(flexarm_tools_test_definitions
  "FLEXARM_TEST_FMU_DIR=\"${FLEXARM_TEST_FMU_DIR}\""
  "FLEXARM_TEST_STAGING_DIR=\"${FLEXARM_TEST_STAGING_DIR}\""
  "FLEXARM_TEST_DATA_SOURCE_DIR=\"${FLEXARM_TEST_DATA_SOURCE_DIR}\""
  "FLEXARM_TEST_DAHLQUIST_GUID=\"${FLEXARM_TEST_DAHLQUIST_GUID}\"")

# flexarm_add_tools_test(<name> SOURCES <files> LIBS <targets> [NEEDS_FMUS])
function(flexarm_add_tools_test name)
  cmake_parse_arguments(ARG "NEEDS_FMUS" "" "SOURCES;LIBS" ${ARGN})
  flexarm_add_test(${name} SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS} LABELS tools)
  target_compile_definitions(${name} PRIVATE ${flexarm_tools_test_definitions})
  if(ARG_NEEDS_FMUS)
    add_dependencies(${name} flexarm_test_fmus)
  endif()
endfunction()

# ---- fmi2 headers ----
flexarm_add_tools_test(fmi2_headers_test
  SOURCES fmi2_headers_test.cpp fmi2_prefixed_functions.c LIBS flexarm_fmi2_headers)

# ---- fmi3 headers ----
# The comparison with the standard's own headers is compiled where ../shared/fmi3-standard is
# present; elsewhere one test says it was skipped.
flexarm_add_tools_test(fmi3_headers_test
  SOURCES fmi3_headers_test.cpp fmi3_prefixed_functions.c fmi3_override_prefix_functions.c
  LIBS flexarm_fmi3_headers)
if(EXISTS ${FLEXARM_FMI3_STANDARD_DIR}/headers/fmi3FunctionTypes.h)
  target_sources(fmi3_headers_test PRIVATE fmi3_standard_headers_test.cpp
                 fmi3_functions_over_standard_types.cpp fmi3_standard_functions_over_own_types.cpp)
  target_include_directories(fmi3_headers_test PRIVATE ${FLEXARM_FMI3_STANDARD_DIR})
  target_compile_definitions(fmi3_headers_test PRIVATE FLEXARM_FMI3_STANDARD_HEADERS)
endif()

# ---- tools/importer ----
flexarm_add_tools_test(temporary_folder_test SOURCES temporary_folder_test.cpp LIBS flexarm_importer)
flexarm_add_tools_test(program_path_test SOURCES program_path_test.cpp LIBS flexarm_importer)
flexarm_add_tools_test(archive_entry_name_test
  SOURCES archive_entry_name_test.cpp LIBS flexarm_importer)
flexarm_add_tools_test(archive_test SOURCES archive_test.cpp zip_builder.cpp LIBS flexarm_importer)
flexarm_add_tools_test(shared_library_test
  SOURCES shared_library_test.cpp LIBS flexarm_importer NEEDS_FMUS)
flexarm_add_tools_test(fmi2_functions_test
  SOURCES fmi2_functions_test.cpp LIBS flexarm_importer NEEDS_FMUS)
flexarm_add_tools_test(fmi2_binary_test SOURCES fmi2_binary_test.cpp LIBS flexarm_importer NEEDS_FMUS)
flexarm_add_tools_test(fmi2_status_test SOURCES fmi2_status_test.cpp LIBS flexarm_importer)
flexarm_add_tools_test(fmi2_logger_test SOURCES fmi2_logger_test.cpp LIBS flexarm_importer)
flexarm_add_tools_test(resource_uri_test SOURCES resource_uri_test.cpp LIBS flexarm_importer)
flexarm_add_tools_test(fmi2_instance_test
  SOURCES fmi2_instance_test.cpp LIBS flexarm_importer Threads::Threads NEEDS_FMUS)
flexarm_add_tools_test(fmi3_scalar_view_test SOURCES fmi3_scalar_view_test.cpp LIBS flexarm_importer)
flexarm_add_tools_test(fmu_package_test
  SOURCES fmu_package_test.cpp zip_builder.cpp LIBS flexarm_importer NEEDS_FMUS)

# ---- tools/ssp ----
flexarm_add_tools_test(hardened_xml_test SOURCES hardened_xml_test.cpp LIBS flexarm_ssp)
flexarm_add_tools_test(system_structure_test SOURCES system_structure_test.cpp LIBS flexarm_ssp)
flexarm_add_tools_test(element_reader_test SOURCES element_reader_test.cpp LIBS flexarm_ssp)
flexarm_add_tools_test(ssv_reader_test SOURCES ssv_reader_test.cpp LIBS flexarm_ssp flexarm_importer)
flexarm_add_tools_test(ssd_reader_test SOURCES ssd_reader_test.cpp LIBS flexarm_ssp flexarm_importer)
flexarm_add_tools_test(source_rewrite_test SOURCES source_rewrite_test.cpp LIBS flexarm_ssp flexarm_importer)
flexarm_add_tools_test(ssd_validation_test SOURCES ssd_validation_test.cpp LIBS flexarm_ssp)
flexarm_add_tools_test(flatten_test SOURCES flatten_test.cpp LIBS flexarm_ssp)
flexarm_add_tools_test(common_content_reader_test SOURCES common_content_reader_test.cpp LIBS flexarm_ssp)
flexarm_add_tools_test(ssm_reader_test SOURCES ssm_reader_test.cpp LIBS flexarm_ssp flexarm_importer)
flexarm_add_tools_test(ssb_reader_test SOURCES ssb_reader_test.cpp LIBS flexarm_ssp flexarm_importer)
flexarm_add_tools_test(parameter_mapping_test SOURCES parameter_mapping_test.cpp LIBS flexarm_ssp flexarm_importer)
flexarm_add_tools_test(value_conversion_test SOURCES value_conversion_test.cpp LIBS flexarm_ssp)
flexarm_add_tools_test(value_resolution_test SOURCES value_resolution_test.cpp LIBS flexarm_ssp)
flexarm_add_tools_test(ssp_schema_test SOURCES ssp_schema_test.cpp LIBS LibXml2::LibXml2)
target_compile_definitions(ssp_schema_test PRIVATE "FLEXARM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
flexarm_add_tools_test(interface_check_test SOURCES interface_check_test.cpp LIBS flexarm_ssp)

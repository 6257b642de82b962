# Tests of modelDescription/: one executable per source file under test.
set(md_core_tests
  model_description_test
  causality_table_test
  initial_unknowns_test
  lexical_test
  names_test
  sha1_test
  guid_test
  describe_test
  rules_test
  fmi3_export_test)
foreach(t ${md_core_tests})
  flexarm_add_test(md_${t} SOURCES ${t}.cpp LIBS flexarm_md_core LABELS modelDescription)
endforeach()

set(md_xml_tests
  writer_test
  parser_test
  fmi3_parser_test
  xsd_check_test
  fmi3_writer_test)
foreach(t ${md_xml_tests})
  flexarm_add_test(md_${t} SOURCES ${t}.cpp LIBS flexarm_md_xml LABELS modelDescription)
endforeach()
target_compile_definitions(md_fmi3_writer_test PRIVATE "FLEXARM_FMI3_SCHEMA_DIR=\"${FLEXARM_FMI3_STANDARD_DIR}/schema\"")

# The FMI 3.0 rules, also on the Reference FMUs 3.0 (read in place) and on the staged FMI 3.0
# description of every project FMU.
get_property(md_fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
string(REPLACE ";" "," md_fmu_list "${md_fmu_ids}")
flexarm_add_test(md_fmi3_rules_test SOURCES fmi3_rules_test.cpp LIBS flexarm_md_xml PkgConfig::LIBZIP LABELS modelDescription)
target_compile_definitions(md_fmi3_rules_test PRIVATE
  "FLEXARM_REFERENCE_FMU3_DIR=\"${PROJECT_SOURCE_DIR}/../shared/reference-fmus/3.0\""
  "FLEXARM_FMU_IDS=\"${md_fmu_list}\"" "FLEXARM_FMU_STAGING_DIR=\"${FLEXARM_FMU_STAGING_DIR}\"")
foreach(id ${md_fmu_ids})
  add_dependencies(md_fmi3_rules_test ${id}_fmi3_fmu)
endforeach()

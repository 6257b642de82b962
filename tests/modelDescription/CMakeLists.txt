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

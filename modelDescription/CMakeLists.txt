# modelDescription/: variable tables -> FMI 2.0 description data model -> XML, GUID, rule checks.
#
# Two libraries, because the FMU binaries link the description code (to compute their own GUID in
# fmi2Instantiate) but must not depend on libxml2 (their ldd may show only libc, libm and the loader):
#   flexarm_md_core  data model, describe(), GUID (own SHA-1), FMI 2.0 rule checks; no libxml2
#   flexarm_md_xml   writer, parser and XSD validation with libxml2, for md_gen and the master
add_library(flexarm_md_core STATIC
  model_description.cpp
  fmi3_export.cpp
  causality_table.cpp
  initial_unknowns.cpp
  lexical.cpp
  names.cpp
  sha1.cpp
  guid.cpp
  describe.cpp
  rules.cpp
  fmi3_rules.cpp
  fmi3_model_description.cpp)
target_include_directories(flexarm_md_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_md_core PRIVATE flexarm_warnings)

if(NOT flexarm_with_tools)  # a cross build of the FMU binaries alone (cmake/flexarm_cross.cmake)
  return()
endif()
add_library(flexarm_md_xml STATIC
  xml_support.cpp
  xml_text_writer.cpp
  fmi3_writer.cpp
  writer.cpp
  unit_definitions_writer.cpp
  parser.cpp
  fmi3_parser.cpp
  xsd_check.cpp)
target_link_libraries(flexarm_md_xml PUBLIC flexarm_md_core PRIVATE LibXml2::LibXml2 flexarm_warnings)

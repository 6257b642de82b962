# tools/ssp/: the SSP 1.0 system description (.ssd) of a co-simulation, its parameter sets
# (.ssv), parameter mappings (.ssm) and signal dictionaries (.ssb): data model, hardened libxml2
# readers, the flattening of a system hierarchy, structural validation, the resolution of units
# and transformations, and the seam for checks against the FMUs' descriptions.
add_library(flexarm_ssp STATIC
  common_content.cpp
  system_structure.cpp
  hardened_xml.cpp
  element_reader.cpp
  common_content_reader.cpp
  ssv_reader.cpp
  ssm_reader.cpp
  ssb_reader.cpp
  ssd_reader.cpp
  flatten.cpp
  parameter_mapping.cpp
  value_conversion.cpp
  value_resolution.cpp
  ssd_validation.cpp
  source_rewrite.cpp
  interface_check.cpp)
target_include_directories(flexarm_ssp PUBLIC ${PROJECT_SOURCE_DIR})
# flexarm_importer for resource_uri (file: URIs and percent-decoding of component sources).
target_link_libraries(flexarm_ssp
  PUBLIC LibXml2::LibXml2 flexarm_md_core
  PRIVATE flexarm_importer flexarm_warnings)

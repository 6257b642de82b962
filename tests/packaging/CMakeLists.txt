# Checks on the packaged .fmu files themselves: archive layout, exported symbols, shared-library
# dependencies, and the FMI rules and XSD on every generated description.
get_property(fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
string(REPLACE ";" "," fmu_list "${fmu_ids}")
flexarm_add_test(packaging_test SOURCES packaging_test.cpp LIBS flexarm_md_xml PkgConfig::LIBZIP LABELS packaging)
target_compile_definitions(packaging_test PRIVATE FLEXARM_FMU_IDS="${fmu_list}"
                           FLEXARM_FMU_STAGING_DIR="${FLEXARM_FMU_STAGING_DIR}")
foreach(id ${fmu_ids})
  add_dependencies(packaging_test ${id}_fmu)
endforeach()
if(FLEXARM_CROSS)
  target_compile_definitions(packaging_test PRIVATE FLEXARM_CROSS_PLATFORMS)
endif()

# The FMI 3.0 archives (fmi3/<id>.fmu): layout, exports, dependencies, schema, and their
# descriptions against the FMI 2.0 versions'.
flexarm_add_test(fmi3_packaging_test SOURCES fmi3_packaging_test.cpp
  LIBS flexarm_md_xml flexarm_importer flexarm_fmi3_headers LibXml2::LibXml2 PkgConfig::LIBZIP LABELS packaging)
target_compile_definitions(fmi3_packaging_test PRIVATE FLEXARM_FMU_IDS="${fmu_list}"
  FLEXARM_FMU_STAGING_DIR="${FLEXARM_FMU_STAGING_DIR}" FLEXARM_FMI3_STANDARD_DIR="${FLEXARM_FMI3_STANDARD_DIR}"
  FLEXARM_FMI3_SCHEMA_DIR="${FLEXARM_FMI3_STANDARD_DIR}/schema"
  FLEXARM_FMI3_FUNCTION_LIST="${PROJECT_SOURCE_DIR}/tests/cross/fmi3_functions.txt")
foreach(id ${fmu_ids})
  add_dependencies(fmi3_packaging_test ${id}_fmu ${id}_fmi3_fmu)
endforeach()
if(FLEXARM_CROSS)
  target_compile_definitions(fmi3_packaging_test PRIVATE FLEXARM_CROSS_PLATFORMS)
endif()

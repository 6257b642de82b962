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

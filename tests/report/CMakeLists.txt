# tests/report/: `flexarm report` (tools/report): the spectral estimates against closed forms, the
# hub-angle zeros against the cantilever, and the program end to end on its small grids.
flexarm_add_test(spectrum_test SOURCES spectrum_test.cpp LIBS flexarm_report LABELS report)
flexarm_add_test(report_model_test SOURCES report_model_test.cpp LIBS flexarm_report LABELS report)
flexarm_add_test(report_executable_test SOURCES report_executable_test.cpp LIBS flexarm_report flexarm_model LibXml2::LibXml2
                 LABELS report TIMEOUT 900)
target_compile_definitions(report_executable_test PRIVATE
  "FLEXARM_EXECUTABLE=\"$<TARGET_FILE:flexarm>\"" "FLEXARM_SCENARIO_DIR=\"${FLEXARM_SCENARIO_DIR}\"")
add_dependencies(report_executable_test flexarm flexarm_scenario_packages)
get_property(fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
foreach(id ${fmu_ids})
  add_dependencies(report_executable_test ${id}_fmu)
endforeach()

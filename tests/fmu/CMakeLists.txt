# The FMI layer: unit tests of its pieces, and the packaged FMUs through the importer.
flexarm_add_test(call_state_test SOURCES call_state_test.cpp LIBS flexarm_fmu_core LABELS fmu)
flexarm_add_test(state_archive_test SOURCES state_archive_test.cpp LIBS flexarm_fmu_core LABELS fmu)
flexarm_add_test(fmi3_call_state_test SOURCES fmi3_call_state_test.cpp LIBS flexarm_fmu3_core LABELS fmu)

get_property(fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
# forged_fmu_state_test frames its forged states with the FMU layer's own archive code.
set(libs_forged_fmu_state_test flexarm_fmu_core)
set(libs_two_link_plant_fmu_test flexarm_two_link)
set(libs_two_link_controller_fmus_test flexarm_two_link_control)
foreach(t plant_fmu_test two_link_plant_fmu_test two_link_controller_fmus_test fmi2_calling_sequence_test controller_fmus_test forged_fmu_state_test)
  flexarm_add_test(${t} SOURCES ${t}.cpp LIBS flexarm_importer flexarm_model ${libs_${t}} Threads::Threads LABELS fmu)
  foreach(id ${fmu_ids})
    add_dependencies(${t} ${id}_fmu)
  endforeach()
endforeach()

# Every packaged FMU driven with its own cross-check set's inputs, read before steps or only after.
flexarm_add_test(read_independence_test SOURCES read_independence_test.cpp
  LIBS flexarm_importer flexarm_check LABELS fmu)
target_compile_definitions(read_independence_test PRIVATE "FLEXARM_CROSSCHECK_DIR=\"${FLEXARM_CROSSCHECK_DIR}\"")
add_dependencies(read_independence_test flexarm_crosscheck_files)
foreach(id ${fmu_ids})
  add_dependencies(read_independence_test ${id}_fmu)
endforeach()

# The FMI 3.0 versions (build/fmus/fmi3/), driven through their own C ABI beside the FMI 2.0 ones.
foreach(t fmi3_results_test fmi3_calling_sequence_test fmi3_fmu_state_test fmi3_clocks_test fmi3_derivatives_test)
  flexarm_add_test(${t} SOURCES ${t}.cpp LIBS flexarm_importer flexarm_check flexarm_fmi3_headers LibXml2::LibXml2
                   Threads::Threads LABELS fmu)
  target_compile_definitions(${t} PRIVATE "FLEXARM_CROSSCHECK_DIR=\"${FLEXARM_CROSSCHECK_DIR}\""
                             "FLEXARM_FMI3_SCHEMA_DIR=\"${FLEXARM_FMI3_STANDARD_DIR}/schema\"")
  add_dependencies(${t} flexarm_crosscheck_files)
  foreach(id ${fmu_ids})
    add_dependencies(${t} ${id}_fmu ${id}_fmi3_fmu)
  endforeach()
endforeach()

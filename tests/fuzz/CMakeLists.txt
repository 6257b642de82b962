# tests/fuzz/: coverage-guided fuzzing with libFuzzer of the three readers
# of outside data: the modelDescription.xml parser, the .ssd reader and FMU-state deserialisation.
#
#   corpus/<target>/       seed inputs: the generated descriptions, the shipped .ssd files, real
#                          serialized states (write_fmu_state_seeds regenerates those)
#   regressions/<target>/  every input that ever crashed a target or violated its properties
#
# Normal builds (any compiler): fuzz_<target>_replay feeds files to the same LLVMFuzzerTestOneInput
# without libFuzzer, and ctest runs every regression input and every seed through it.
# -DFLEXARM_FUZZ=ON with clang (tools/setup.sh --fuzz): fuzz_<target> are libFuzzer programs,
# with everything they link built with -fsanitize=fuzzer-no-link,address,undefined.
set(fuzz_targets model_description ssd_reader fmu_state)
set(fuzz_libs_model_description flexarm_md_xml)
set(fuzz_libs_ssd_reader flexarm_ssp)
set(fuzz_libs_fmu_state flexarm_fmu_core flexarm_plant_slave flexarm_bang_bang_slave flexarm_rig_adapter_slave
    flexarm_lqr_slave flexarm_computed_torque_slave flexarm_two_link_plant_slave
    flexarm_two_link_computed_torque_slave flexarm_two_link_lqr_slave)

foreach(target ${fuzz_targets})
  if(FLEXARM_FUZZ)
    add_executable(fuzz_${target} ${target}_fuzzer.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(program fuzz_${target})
  else()
    add_executable(fuzz_${target}_replay ${target}_fuzzer.cpp replay_main.cpp)
    set(program fuzz_${target}_replay)
    add_test(NAME fuzz_${target}_regressions
             COMMAND ${program} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    add_test(NAME fuzz_${target}_seed_corpus
             COMMAND ${program} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_${target}_regressions fuzz_${target}_seed_corpus PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${program} PRIVATE ${fuzz_libs_${target}} flexarm_warnings)
endforeach()

# Writes the seed corpus of fmu_state: the payload of every project FMU's state at each
# preparation of the target (run by hand when the state format changes; the output is committed).
add_executable(write_fmu_state_seeds write_fmu_state_seeds.cpp)
target_include_directories(write_fmu_state_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(write_fmu_state_seeds PRIVATE ${fuzz_libs_fmu_state} flexarm_warnings)

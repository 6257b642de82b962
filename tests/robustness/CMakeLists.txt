# tests/robustness/: the project under bad input and load: API fuzzing of
# every packaged FMU through the C ABI, resident memory over many instance cycles, leaks under
# valgrind, threads, and the `flexarm` program under hostile files. The sanitizer build of CI
# (tools/setup.sh --sanitize) runs the API fuzzing of this folder under ASan and UBSan.
get_property(robustness_fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
find_package(ZLIB REQUIRED)  # the hand-made zip bomb of hostile_files_test

# flexarm_add_robustness_test(<name> [RUNS_FLEXARM] [LIBS <targets>] [SOURCES <more files>] [TIMEOUT s])
# Every test here opens the packaged project FMUs; those marked RUNS_FLEXARM also run the flexarm
# program (only they depend on it, so that the sanitizer build of the API fuzzing does not compile
# the master and the checker).
function(flexarm_add_robustness_test name)
  cmake_parse_arguments(ARG "RUNS_FLEXARM" "TIMEOUT" "LIBS;SOURCES" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  flexarm_add_test(${name} SOURCES ${name}.cpp ${ARG_SOURCES} LIBS flexarm_importer ${ARG_LIBS} Threads::Threads
                   LABELS robustness TIMEOUT ${ARG_TIMEOUT})
  if(ARG_RUNS_FLEXARM)
    target_compile_definitions(${name} PRIVATE
      "FLEXARM_EXECUTABLE=\"$<TARGET_FILE:flexarm>\"" "FLEXARM_SCENARIO_DIR=\"${FLEXARM_SCENARIO_DIR}\"")
    add_dependencies(${name} flexarm)
  endif()
  foreach(id ${robustness_fmu_ids})
    add_dependencies(${name} ${id}_fmu)
  endforeach()
endfunction()

flexarm_add_robustness_test(fmu_api_fuzz_test LIBS flexarm_fmu_core TIMEOUT 900)
# The same for the FMI 3.0 versions (fmi3/<id>.fmu).
flexarm_add_robustness_test(fmi3_api_fuzz_test LIBS flexarm_fmi3_headers LibXml2::LibXml2 TIMEOUT 900)
foreach(id ${robustness_fmu_ids})
  add_dependencies(fmi3_api_fuzz_test ${id}_fmi3_fmu)
endforeach()
# The sanitizer build of CI (tools/setup.sh --sanitize) runs the API fuzzing only. Resident memory
# and threads are measured in the ordinary build: ASan's shadow memory and quarantine make resident
# memory meaningless, and TSan, not ASan, is the tool for races.
if(NOT FLEXARM_SANITIZE)
  flexarm_add_robustness_test(hostile_files_test RUNS_FLEXARM LIBS ZLIB::ZLIB
    SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/zip_builder.cpp)
  flexarm_add_robustness_test(instance_cycles_memory_test TIMEOUT 600)
  flexarm_add_robustness_test(concurrent_systems_test RUNS_FLEXARM LIBS flexarm_master TIMEOUT 900)
endif()

# Leaks under valgrind memcheck (not in sanitizer builds: ASan and valgrind exclude each other).
find_program(FLEXARM_VALGRIND valgrind)
if(FLEXARM_VALGRIND AND NOT FLEXARM_SANITIZE AND NOT FLEXARM_FUZZ)
  add_test(NAME valgrind_closed_loop_lqr_has_no_errors_and_no_definite_leaks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_closed_loop.sh $<TARGET_FILE:flexarm> ${FLEXARM_SCENARIO_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/valgrind)
  set_tests_properties(valgrind_closed_loop_lqr_has_no_errors_and_no_definite_leaks PROPERTIES
                       LABELS robustness TIMEOUT 900)
elseif(NOT FLEXARM_SANITIZE AND NOT FLEXARM_FUZZ)
  message(WARNING "tests/robustness: valgrind not found; the memcheck test of the closed loop is left out")
endif()

# Google Benchmark programs: timings live here, never in pass/fail tests. Not part of the default
# build nor of ctest: cmake --build build --target benchmarks, then build/tests/bench/<name>.
if(NOT FLEXARM_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
add_custom_target(benchmarks)
foreach(b stepper_bench controller_design_bench)
  add_executable(${b} EXCLUDE_FROM_ALL ${b}.cpp)
  add_dependencies(benchmarks ${b})
  target_link_libraries(${b} PRIVATE flexarm_control flexarm_model benchmark::benchmark benchmark::benchmark_main flexarm_warnings)
endforeach()
add_executable(fmu_step_bench EXCLUDE_FROM_ALL fmu_step_bench.cpp)
add_dependencies(benchmarks fmu_step_bench)
target_link_libraries(fmu_step_bench PRIVATE flexarm_importer flexarm_master benchmark::benchmark benchmark::benchmark_main flexarm_warnings)
target_include_directories(fmu_step_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fmu_step_bench PRIVATE FLEXARM_FMU_OUTPUT_DIR="${FLEXARM_FMU_OUTPUT_DIR}"
                           FLEXARM_SCENARIO_DIR="${PROJECT_BINARY_DIR}/scenarios")
get_property(fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
foreach(id ${fmu_ids})
  add_dependencies(fmu_step_bench ${id}_fmu)
endforeach()

# The figures of docs/performance.md (each a ratio or a rate measured in one run).
add_executable(performance_bench EXCLUDE_FROM_ALL performance_bench.cpp)
add_dependencies(benchmarks performance_bench)
target_link_libraries(performance_bench PRIVATE flexarm_model flexarm_importer flexarm_master flexarm_sweep benchmark::benchmark
                      benchmark::benchmark_main flexarm_warnings)
target_include_directories(performance_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(performance_bench PRIVATE FLEXARM_FMU_OUTPUT_DIR="${FLEXARM_FMU_OUTPUT_DIR}"
                           FLEXARM_SCENARIO_DIR="${PROJECT_BINARY_DIR}/scenarios")
foreach(id ${fmu_ids})
  add_dependencies(performance_bench ${id}_fmu)
endforeach()

# The two-link arm's figures (docs/performance.md, docs/two_link.md): its scenarios, integrators and
# a payload sweep; FLEXARM_TWO_LINK_PARAMETERS=FILE.ssv gives the arm (data/two_link_*_arm.ssv).
add_executable(two_link_bench EXCLUDE_FROM_ALL two_link_bench.cpp)
add_dependencies(benchmarks two_link_bench)
target_link_libraries(two_link_bench PRIVATE flexarm_two_link flexarm_importer flexarm_master flexarm_sweep
                      SUNDIALS::arkode_static benchmark::benchmark benchmark::benchmark_main flexarm_warnings)
target_include_directories(two_link_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(two_link_bench PRIVATE FLEXARM_SCENARIO_DIR="${PROJECT_BINARY_DIR}/scenarios")
foreach(id ${fmu_ids})
  add_dependencies(two_link_bench ${id}_fmu)
endforeach()

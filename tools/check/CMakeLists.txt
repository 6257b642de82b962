# tools/check/: `flexarm check FMU`, the FMI 2.0 compliance check of any FMU, co-simulation or
# Model Exchange (archive, description, binary, runtime, call-sequence probes, cross-check result
# comparison). Like the master it knows an FMU only through the packaged .fmu and its C ABI; every
# call into the FMU's binary happens in a child process (isolation.hpp). The Model Exchange drive
# integrates with CVODE (SUNDIALS, as the model library does; only its handle types are shared).
add_library(flexarm_check STATIC
  finding.cpp
  cross_check_files.cpp
  input_signals.cpp
  result_comparison.cpp
  experiment.cpp
  archive_rules.cpp
  platform_binaries.cpp
  description_checks.cpp
  termination_guard.cpp
  isolation.cpp
  fmi2_callbacks.cpp
  fmi2_interfaces.cpp
  fmu_session.cpp
  row_difference.cpp
  schema_location.cpp
  binary_checks.cpp
  runtime_checks.cpp
  read_independence.cpp
  state_round_trip.cpp
  call_sequence_probes.cpp
  model_exchange_integration.cpp
  model_exchange_drive.cpp
  runtime_stages.cpp
  fmi3_session.cpp
  fmi3_binary_checks.cpp
  fmi3_runtime.cpp
  fmi3_model_exchange_drive.cpp
  fmi3_check.cpp
  check_fmu.cpp)
target_include_directories(flexarm_check PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(flexarm_check PRIVATE
  FLEXARM_CHECK_DEFAULT_SCHEMA_DIR="${FLEXARM_FMI2_SCHEMA_DIR}"
  FLEXARM_CHECK_DEFAULT_FMI3_SCHEMA_DIR="${FLEXARM_FMI3_STANDARD_DIR}/schema")
target_link_libraries(flexarm_check
  PUBLIC flexarm_importer flexarm_md_xml
  PRIVATE flexarm_ssp SUNDIALS::cvode_static flexarm_warnings)

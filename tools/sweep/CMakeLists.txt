# tools/sweep/: parameter studies on the master: `flexarm sweep` (cases, metrics, worker threads or
# processes, MPI ranks, shards, the study's CSV).
add_library(flexarm_sweep STATIC
  csv_fields.cpp
  case_plan.cpp
  metric.cpp
  study_file.cpp
  case_runner.cpp
  case_worker.cpp
  study.cpp
  $<IF:$<BOOL:${WIN32}>,isolated_workers_windows.cpp,isolated_workers.cpp>
  mpi_study.cpp
  sweep_command.cpp)
target_include_directories(flexarm_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_sweep PUBLIC flexarm_master PRIVATE flexarm_md_core Threads::Threads flexarm_warnings)
if(FLEXARM_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(flexarm_sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(flexarm_sweep PRIVATE FLEXARM_WITH_MPI)
endif()

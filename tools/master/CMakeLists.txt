# tools/master/: the co-simulation master behind `flexarm run`, `flexarm info` and `flexarm pack`.
# It knows FMUs only through tools/importer (the packaged .fmu and its C ABI), never the project's
# slave classes.
add_library(flexarm_master STATIC
  value.cpp
  algorithm.cpp
  digraph.cpp
  dependencies.cpp
  flexarm_annotations.cpp
  system_package.cpp
  loaded_system.cpp
  assignment.cpp
  port_graph.cpp
  component_order.cpp
  propagation.cpp
  master.cpp
  recorder.cpp
  csv_writer.cpp
  run.cpp
  run_summary.cpp
  progress_bar.cpp
  interrupt.cpp
  fmu_info.cpp
  zip_writer.cpp
  package_annotations.cpp
  pack.cpp
  cli.cpp)
target_include_directories(flexarm_master PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_master
  PUBLIC flexarm_importer flexarm_ssp flexarm_metrics
  PRIVATE flexarm_warnings)

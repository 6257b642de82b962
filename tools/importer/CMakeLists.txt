# tools/importer/: the master's FMI 2.0 and FMI 3.0 importer. It knows an FMU only through the packaged .fmu
# and the C ABI, never by linking the slaves, so it runs any FMU: unzip, parse the description, dlopen, call.
add_library(flexarm_importer STATIC
  temporary_folder.cpp
  program_path.cpp
  archive_entry_name.cpp
  archive.cpp
  shared_library.cpp
  fmi2_functions.cpp
  fmi2_binary.cpp
  fmi2_status.cpp
  fmi2_logger.cpp
  resource_uri.cpp
  fmi2_instance.cpp
  fmi3_functions.cpp
  fmi3_binary.cpp
  fmi3_instance.cpp
  fmi3_scalar_view.cpp
  fmi3_cosimulation.cpp
  fmu_instance.cpp
  fmu_package.cpp)
target_include_directories(flexarm_importer PUBLIC ${PROJECT_SOURCE_DIR})
# flexarm_md_xml: fmu_package parses modelDescription.xml into the project's description model.
target_link_libraries(flexarm_importer
  PUBLIC flexarm_fmi2_headers flexarm_fmi3_headers flexarm_md_xml PkgConfig::LIBZIP ${CMAKE_DL_LIBS}
  PRIVATE flexarm_warnings)

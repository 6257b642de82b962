# fmi3/: the FMI 3.0 C headers, written from the standard (3.0.2). Header-only, shared by the
# exporter (fmi3Functions.h) and the importer (tools/importer/: fmi3FunctionTypes.h), owned by
# neither; the FMI 2.0 ones sit beside them in fmi2/.
add_library(flexarm_fmi3_headers INTERFACE)
target_include_directories(flexarm_fmi3_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

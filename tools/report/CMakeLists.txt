# tools/report/: `flexarm report`, the model beside the seeds' figures. The C++ side runs the
# studies and writes data, the page and a manifest; plot_report.py (matplotlib) draws the figures.
add_library(flexarm_report STATIC
  csv_table.cpp
  spectrum.cpp
  rig_spectra.cpp
  closed_loop_radius.cpp
  report_page.cpp
  report_runs.cpp
  section_support.cpp
  frequency_section.cpp
  zeros_section.cpp
  bang_bang_section.cpp
  rig_spectra_section.cpp
  rig_gap_section.cpp
  move_section.cpp
  robustness_section.cpp
  two_link_section.cpp
  report_command.cpp)
target_include_directories(flexarm_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_report PUBLIC flexarm_sweep flexarm_control flexarm_two_link_control flexarm_model PRIVATE flexarm_warnings)

# The script sits in tools/ of the data folder, where `flexarm report` looks for it: beside the
# program in the build tree, and in <prefix>/share/flexarm/tools when installed (the install rules
# in cmake/flexarm_install.cmake mirror this layout).
configure_file(plot_report.py ${PROJECT_BINARY_DIR}/tools/plot_report.py COPYONLY)

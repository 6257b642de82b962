# What `cmake --install build --prefix DIR` installs, and the Debian package `cpack -G DEB` makes
# of the same tree (run both from the build folder, after the build):
#
#   DIR/bin/flexarm, DIR/bin/flexarm-model
#   DIR/share/flexarm/fmus/          every .fmu the build packaged into its FMU folder
#                                    (FLEXARM_FMU_OUTPUT_DIR, its subfolders such as fmi3/ included)
#   DIR/share/flexarm/scenarios/     the shipped systems: .ssd files naming ../fmus/<id>.fmu, which
#                                    resolves in the installed tree as in the build's, and the .ssp packages
#   DIR/share/flexarm/crosscheck/    the FMI cross-check sets of the project's FMUs
#   DIR/share/flexarm/tools/plot_report.py   the report's plotting script
#   DIR/share/doc/flexarm/           README.md and docs/ (the README's links stay relative), the licence
#
# Below share/flexarm the layout is the build folder's, so the installed program finds its files
# by the same rule as the built one (tools/importer/program_path.hpp) and never through the source
# tree. tests/install/ installs into a temporary prefix and runs every command from there.
set(flexarm_data_destination share/flexarm)
# Installing builds nothing: `cpack` would otherwise build every target first, the whole test
# suite included. What is installed is the product (tools/setup.sh builds it: flexarm_product).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

install(TARGETS flexarm flexarm-model RUNTIME DESTINATION bin)
# The folder, not a list of names: an FMU any part of the build packages into it is installed
# (the FMI 2.0 ones beside their FMI 3.0 builds), and the test FMUs, which are packaged elsewhere
# (tests/master_fmus, tests/data), never are.
install(DIRECTORY ${FLEXARM_FMU_OUTPUT_DIR}/ DESTINATION ${flexarm_data_destination}/fmus
        FILES_MATCHING PATTERN "*.fmu")
# The SSP file types only: a run started in the build's scenario folder leaves its CSV there.
install(DIRECTORY ${FLEXARM_SCENARIO_DIR}/ DESTINATION ${flexarm_data_destination}/scenarios
        FILES_MATCHING PATTERN "*.ssd" PATTERN "*.ssp" PATTERN "*.ssv" PATTERN "*.ssm" PATTERN "*.ssb")
if(DEFINED FLEXARM_CROSSCHECK_DIR)
  install(DIRECTORY ${FLEXARM_CROSSCHECK_DIR}/ DESTINATION ${flexarm_data_destination}/crosscheck)
endif()
if(FLEXARM_WITH_REPORT)
  install(FILES ${PROJECT_BINARY_DIR}/tools/plot_report.py DESTINATION ${flexarm_data_destination}/tools)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/flexarm)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION share/doc/flexarm/docs)
# The project has no licence file yet; when one is added it is installed with the documents.
foreach(licence LICENSE LICENSE.md LICENSE.txt COPYING)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${licence})
    install(FILES ${PROJECT_SOURCE_DIR}/${licence} DESTINATION share/doc/flexarm)
  endif()
endforeach()

# The Debian package: /usr/bin and /usr/share, its library dependencies read off the programs by
# dpkg-shlibdeps (libxml2, libzip, libstdc++ and, in a build with FLEXARM_WITH_MPI, Open MPI; the
# FMUs' binaries need only the C library and sit inside the .fmu archives), and what
# `flexarm report` draws with as a recommendation.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME flexarm)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "flexarm maintainers")
set(CPACK_PACKAGE_CONTACT "flexarm maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "flexible robot-arm FMI 2.0 co-simulation FMUs and a co-simulation master")
set(CPACK_PACKAGE_DESCRIPTION
    "The FMUs of a flexible-link rig (plants, rig adapter, LQR, computed-torque and bang-bang controllers), the shipped scenarios, and flexarm: run, sweep, report, pack, info and check.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # flexarm_<version>_<architecture>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-matplotlib")
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)

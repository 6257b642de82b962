# tests/install/: the install tree, the Debian package and the build's version stamp
# (cmake/flexarm_install.cmake, cmake/flexarm_version.cmake). The first two run what the suite's
# build made, so they need the product (flexarm_product) built; together about 15 s of CPU.
foreach(program strace unzip dpkg-deb)
  find_program(FLEXARM_${program}_PROGRAM ${program})
  if(NOT FLEXARM_${program}_PROGRAM)
    message(WARNING "tests/install: ${program} not found (tools/setup.sh --test installs it); the install tests will fail")
  endif()
endforeach()
set(with_report 0)
if(FLEXARM_WITH_REPORT)
  set(with_report 1)
endif()
set(with_mpi 0)
if(FLEXARM_WITH_MPI)
  set(with_mpi 1)
endif()
add_test(NAME install_tree_runs_every_command_from_its_own_prefix
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_tree_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${PROJECT_VERSION} ${with_report})
add_test(NAME debian_package_declares_its_dependencies_and_holds_the_install_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/debian_package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION} ${with_mpi})
add_test(NAME build_version_names_the_commit_or_says_it_was_built_outside_git
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_version_test.sh ${PROJECT_SOURCE_DIR}/cmake/flexarm_build_version.cmake)
set_tests_properties(install_tree_runs_every_command_from_its_own_prefix
                     debian_package_declares_its_dependencies_and_holds_the_install_tree
                     build_version_names_the_commit_or_says_it_was_built_outside_git
                     PROPERTIES LABELS install TIMEOUT 300)

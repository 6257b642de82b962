# tests/cross/: the cross-built binaries (FLEXARM_CROSS, cmake/flexarm_cross.cmake, docs/platforms.md):
#   cross_exports_<platform>_<id>  each binary exports the FMI 2.0 co-simulation functions only and
#                                  needs no shared library but the system's (check_exports.sh)
#   cross_results_test             the cross-built masters, win64 under Wine and ARM under
#                                  qemu-user, reproduce the linux64 results of the shipped
#                                  scenarios with their own platform's binaries
#   fmu_binaries_test              every win64 (Wine) and ARM (qemu-user) binary, driven alone by
#                                  drive/fmu_drive.c, gives the linux64 binary's outputs to 1e-12
#   cross_exports_fmi3_<platform>_<id>, fmi3_binaries_test  the same for the FMI 3.0 binaries
#                                  (x86_64-windows, aarch64-linux), with drive/fmu3_drive.c
if(NOT FLEXARM_CROSS)
  return()
endif()
add_subdirectory(drive)
get_property(platforms GLOBAL PROPERTY FLEXARM_CROSS_PLATFORMS)
get_property(fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
foreach(platform ${platforms})
  get_property(folder GLOBAL PROPERTY FLEXARM_CROSS_${platform}_FOLDER)
  get_property(suffix GLOBAL PROPERTY FLEXARM_CROSS_${platform}_SUFFIX)
  foreach(id ${fmu_ids})
    add_test(NAME cross_exports_${platform}_${id}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh ${folder}
                     ${FLEXARM_FMU_STAGING_DIR}/${id}/binaries/${folder}/${id}${suffix}
                     ${CMAKE_CURRENT_SOURCE_DIR}/fmi2_co_simulation_functions.txt)
    set_tests_properties(cross_exports_${platform}_${id} PROPERTIES LABELS cross TIMEOUT 60)
    # The FMI 3.0 binary of the same FMU, in its platform-tuple folder: every fmi3* function.
    get_property(folder3 GLOBAL PROPERTY FLEXARM_CROSS_${platform}_FMI3_FOLDER)
    add_test(NAME cross_exports_fmi3_${platform}_${id}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh ${folder3}
                     ${FLEXARM_FMU_STAGING_DIR}/fmi3/${id}/binaries/${folder3}/${id}${suffix}
                     ${CMAKE_CURRENT_SOURCE_DIR}/fmi3_functions.txt)
    set_tests_properties(cross_exports_fmi3_${platform}_${id} PROPERTIES LABELS cross TIMEOUT 60)
  endforeach()
endforeach()

find_program(FLEXARM_QEMU_AARCH64 qemu-aarch64 REQUIRED)
find_program(FLEXARM_WINE64 wine64 PATHS /usr/lib/wine REQUIRED)
set(cross_dir ${PROJECT_BINARY_DIR}/cross)
flexarm_add_test(cross_results_test SOURCES cross_results_test.cpp LABELS cross TIMEOUT 600)
target_compile_definitions(cross_results_test PRIVATE
  "FLEXARM_HOST_MASTER=\"$<TARGET_FILE:flexarm>\""
  "FLEXARM_SCENARIO_DIR=\"${FLEXARM_SCENARIO_DIR}\""
  "FLEXARM_CROSS_TEST_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/runs\""
  "FLEXARM_QEMU_AARCH64=\"${FLEXARM_QEMU_AARCH64}\""
  "FLEXARM_CROSS_AARCH64_MASTER=\"${cross_dir}/aarch64/flexarm/tools/flexarm\""
  "FLEXARM_WINE64=\"${FLEXARM_WINE64}\""
  "FLEXARM_CROSS_WIN64_MASTER=\"${cross_dir}/win64/flexarm/tools/flexarm.exe\"")
add_dependencies(cross_results_test flexarm flexarm_cross_aarch64 flexarm_cross_win64 flexarm_scenario_packages)
foreach(id ${fmu_ids})
  add_dependencies(cross_results_test ${id}_fmu)
endforeach()

flexarm_add_test(fmu_binaries_test SOURCES fmu_binaries_test.cpp LIBS flexarm_md_xml LABELS cross TIMEOUT 600)
target_compile_definitions(fmu_binaries_test PRIVATE
  "FLEXARM_HOST_DRIVE=\"$<TARGET_FILE:flexarm_fmu_drive>\""
  "FLEXARM_FMU_STAGING_DIR=\"${FLEXARM_FMU_STAGING_DIR}\""
  "FLEXARM_CROSS_TEST_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/drives\""
  "FLEXARM_FMU_IDS=\"$<JOIN:${fmu_ids},$<COMMA>>\""
  "FLEXARM_QEMU_AARCH64=\"${FLEXARM_QEMU_AARCH64}\"" "FLEXARM_WINE64=\"${FLEXARM_WINE64}\""
  "FLEXARM_AARCH64_DRIVE=\"${cross_dir}/aarch64/flexarm/tests/cross/drive/flexarm_fmu_drive\""
  "FLEXARM_WIN64_DRIVE=\"${cross_dir}/win64/flexarm/tests/cross/drive/flexarm_fmu_drive.exe\"")
add_dependencies(fmu_binaries_test flexarm_fmu_drive flexarm_cross_aarch64 flexarm_cross_win64)
foreach(id ${fmu_ids})
  add_dependencies(fmu_binaries_test ${id}_fmu)
endforeach()

# The FMI 3.0 binaries of every platform, driven alone by drive/fmu3_drive.c.
flexarm_add_test(fmi3_binaries_test SOURCES fmi3_binaries_test.cpp
  LIBS flexarm_md_xml flexarm_importer flexarm_fmi3_headers LibXml2::LibXml2 LABELS cross TIMEOUT 600)
target_compile_definitions(fmi3_binaries_test PRIVATE
  "FLEXARM_HOST_DRIVE=\"$<TARGET_FILE:flexarm_fmu_drive>\""
  "FLEXARM_HOST_DRIVE3=\"$<TARGET_FILE:flexarm_fmu3_drive>\""
  "FLEXARM_FMU_STAGING_DIR=\"${FLEXARM_FMU_STAGING_DIR}\""
  "FLEXARM_CROSS_TEST_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/drives3\""
  "FLEXARM_FMU_IDS=\"$<JOIN:${fmu_ids},$<COMMA>>\""
  "FLEXARM_QEMU_AARCH64=\"${FLEXARM_QEMU_AARCH64}\"" "FLEXARM_WINE64=\"${FLEXARM_WINE64}\""
  "FLEXARM_AARCH64_DRIVE3=\"${cross_dir}/aarch64/flexarm/tests/cross/drive/flexarm_fmu3_drive\""
  "FLEXARM_WIN64_DRIVE3=\"${cross_dir}/win64/flexarm/tests/cross/drive/flexarm_fmu3_drive.exe\"")
add_dependencies(fmi3_binaries_test flexarm_fmu_drive flexarm_fmu3_drive flexarm_cross_aarch64 flexarm_cross_win64)
foreach(id ${fmu_ids})
  add_dependencies(fmi3_binaries_test ${id}_fmu ${id}_fmi3_fmu)
endforeach()

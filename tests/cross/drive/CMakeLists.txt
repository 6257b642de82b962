# fmu_drive (fmu_drive.c): built by the host for linux64 and by each cross sub-build for its
# platform, to run one FMU binary without the master (tests/cross/fmu_binaries_test.cpp).
add_executable(flexarm_fmu_drive fmu_drive.c)
target_link_libraries(flexarm_fmu_drive PRIVATE flexarm_fmi2_headers flexarm_warnings ${CMAKE_DL_LIBS})
if(WIN32)
  target_link_options(flexarm_fmu_drive PRIVATE -static)
endif()

# fmu3_drive (fmu3_drive.c): the FMI 3.0 twin, for the FMI 3.0 binaries (tests/cross/fmi3_binaries_test.cpp).
add_executable(flexarm_fmu3_drive fmu3_drive.c)
target_link_libraries(flexarm_fmu3_drive PRIVATE flexarm_fmi3_headers flexarm_warnings ${CMAKE_DL_LIBS})
if(WIN32)
  target_link_options(flexarm_fmu3_drive PRIVATE -static)
endif()

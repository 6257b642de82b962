# model/: the physics core (Eigen, SUNDIALS CVODE). Knows nothing of FMI.
add_subdirectory(two_link)  # the arm of seed 002, on top of flexarm_model (built or imported)
if(FLEXARM_PREBUILT_CORE_DIR)  # linked from an ordinary build (cmake/flexarm_prebuilt_core.cmake)
  flexarm_import_core_library(flexarm_model model LINKS Eigen3::Eigen SUNDIALS::cvode_static)
  return()
endif()
add_library(flexarm_model STATIC
  arm_parameters.cpp
  beam_element.cpp
  structural_matrices.cpp
  modal_analysis.cpp
  damping.cpp
  flexible_arm.cpp
  $<$<NOT:$<BOOL:${FLEXARM_BINARIES_ONLY}>>:frequency_response.cpp>
  bang_bang_torque.cpp
  stepper.cpp
  zoh_stepper.cpp
  modal_zoh_stepper.cpp
  arm_integrator.cpp
  cvode_stepper.cpp
  sundials_handles.cpp
  sundials_vector_operations.cpp
  simulation.cpp
  gaussian_noise.cpp
  rig_devices.cpp
  rig_adapter.cpp
  compliant_drive.cpp
  root_offset.cpp
  $<$<NOT:$<BOOL:${FLEXARM_BINARIES_ONLY}>>:rig_gap_study.cpp>)
# The frequency responses and the rig-gap study serve the report and flexarm-model only, which the
# cross builds (FLEXARM_BINARIES_ONLY) do not make.
# One translation unit per group (CMake unity build): every source here instantiates the same Eigen
# products and decompositions (GEMM kernels, LU, the symmetric eigensolver), and compiling them once
# per group instead of once per file cut this library's compile time by a third. Two groups keep
# both cores busy; a source that does not need the others' Eigen set is its own group.
set_target_properties(flexarm_model PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(arm_parameters.cpp beam_element.cpp structural_matrices.cpp modal_analysis.cpp
  damping.cpp flexible_arm.cpp compliant_drive.cpp root_offset.cpp PROPERTIES UNITY_GROUP matrices)
set_source_files_properties(rig_gap_study.cpp PROPERTIES UNITY_GROUP rig_gap)
set_source_files_properties(sundials_vector_operations.cpp PROPERTIES UNITY_GROUP vector_operations)
set_source_files_properties(stepper.cpp zoh_stepper.cpp modal_zoh_stepper.cpp arm_integrator.cpp cvode_stepper.cpp sundials_handles.cpp simulation.cpp
  bang_bang_torque.cpp gaussian_noise.cpp rig_devices.cpp rig_adapter.cpp PROPERTIES UNITY_GROUP stepping)
target_include_directories(flexarm_model PUBLIC ${PROJECT_SOURCE_DIR})
# SUNDIALS is linked statically so that an FMU does not need libsundials_*.so on the importer's
# machine; the static CVODE archive carries the serial vector, dense matrix and solvers.
target_link_libraries(flexarm_model PUBLIC Eigen3::Eigen SUNDIALS::cvode_static PRIVATE flexarm_warnings)

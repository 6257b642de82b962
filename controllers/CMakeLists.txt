# controllers/: control laws on top of model/ (Eigen only, no FMI).
# The two-link arm's controllers (seed 002 on its own system), on top of flexarm_control's Riccati
# solvers and the two-link model (built or imported).
if(FLEXARM_PREBUILT_CORE_DIR)  # linked from an ordinary build (cmake/flexarm_prebuilt_core.cmake)
  flexarm_import_core_library(flexarm_control controllers LINKS Eigen3::Eigen flexarm_model)
  flexarm_import_core_library(flexarm_two_link_control controllers LINKS flexarm_control flexarm_two_link)
  return()
endif()
add_library(flexarm_two_link_control STATIC two_link_subsystem.cpp two_link_lqr.cpp two_link_computed_torque.cpp
  two_link_seed_loop.cpp two_link_seed_comparison.cpp two_link_seed_figures.cpp two_link_joint_servo.cpp)
target_include_directories(flexarm_two_link_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_two_link_control PUBLIC flexarm_control flexarm_two_link PRIVATE flexarm_warnings)
add_library(flexarm_control STATIC
  riccati.cpp
  riccati_input_checks.cpp
  symplectic_balancing.cpp
  pbh_tests.cpp
  ordered_schur.cpp
  riccati_solution_checks.cpp
  lyapunov.cpp
  reduced_model.cpp
  sampled_design.cpp
  lqr.cpp
  kalman.cpp
  lqg_controller.cpp
  closed_loop.cpp
  computed_torque.cpp)
# Unity build by group, as in model/: the design sources share one set of Eigen instantiations.
# The Riccati files (riccati_sources) stay out of it, each on its own so that they compile side by
# side, and at -O1: they run once per design (an LQR FMU's initialisation), never per step, and -O1
# halves their compile time (about 150 s -> 74 s under GCC 12 when they were one file) for 8 to 10 %
# more time per design (controller_design_bench). No fast-math at any level: the same bits.
set_target_properties(flexarm_control PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(reduced_model.cpp sampled_design.cpp lqr.cpp kalman.cpp lqg_controller.cpp
  closed_loop.cpp computed_torque.cpp PROPERTIES UNITY_GROUP design)
set(riccati_sources riccati.cpp riccati_input_checks.cpp symplectic_balancing.cpp pbh_tests.cpp ordered_schur.cpp
  riccati_solution_checks.cpp lyapunov.cpp)
set_source_files_properties(${riccati_sources} PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
target_include_directories(flexarm_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_control PUBLIC Eigen3::Eigen flexarm_model PRIVATE flexarm_warnings)

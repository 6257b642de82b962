# controllers/: control laws on top of model/ (Eigen only, no FMI). See ../../shared/DESIGN.md.
add_library(flexarm_control STATIC
  riccati.cpp
  reduced_model.cpp
  sampled_design.cpp
  lqr.cpp
  kalman.cpp
  lqg_controller.cpp
  closed_loop.cpp
  computed_torque.cpp)
# Unity build by group, as in model/: the design sources share one set of Eigen instantiations.
# riccati.cpp, the largest, stays on its own so that it compiles beside the rest.
set_target_properties(flexarm_control PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(reduced_model.cpp sampled_design.cpp lqr.cpp kalman.cpp lqg_controller.cpp
  closed_loop.cpp computed_torque.cpp PROPERTIES UNITY_GROUP design)
target_include_directories(flexarm_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_control PUBLIC Eigen3::Eigen flexarm_model PRIVATE flexarm_warnings)

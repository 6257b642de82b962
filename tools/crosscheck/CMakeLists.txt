# tools/crosscheck/: the FMI cross-check sets of the project's FMUs (<model>_ref.csv, _in.csv,
# _ref.opt, README.md), computed at build time by independent runs of the model and controller
# libraries (never through an FMU) and written to ${FLEXARM_CROSSCHECK_DIR}/<model>/.
set(FLEXARM_CROSSCHECK_DIR "${PROJECT_BINARY_DIR}/crosscheck" CACHE INTERNAL "Folder of the cross-check sets")

add_library(flexarm_crosscheck_sets STATIC
  cross_check_set.cpp
  start_values.cpp
  bang_bang_reference.cpp
  flexible_arm_reference.cpp
  two_link_arm_reference.cpp
  rig_adapter_reference.cpp
  lqr_reference.cpp
  computed_torque_reference.cpp
  two_link_computed_torque_reference.cpp
  two_link_lqr_reference.cpp)
target_include_directories(flexarm_crosscheck_sets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_crosscheck_sets
  PUBLIC flexarm_check flexarm_model flexarm_two_link flexarm_control flexarm_two_link_control
  PRIVATE flexarm_warnings)

add_executable(flexarm-crosscheck crosscheck_main.cpp)
target_link_libraries(flexarm-crosscheck PRIVATE flexarm_crosscheck_sets flexarm_warnings)

set(crosscheck_outputs)
foreach(model BangBangTorque FlexibleArm TwoLinkArm RigAdapter LqrController ComputedTorqueController
                TwoLinkComputedTorque TwoLinkLqr)
  list(APPEND crosscheck_outputs ${FLEXARM_CROSSCHECK_DIR}/${model}/${model}_ref.csv
                                 ${FLEXARM_CROSSCHECK_DIR}/${model}/${model}_ref.opt)
  if(NOT model STREQUAL "BangBangTorque")
    list(APPEND crosscheck_outputs ${FLEXARM_CROSSCHECK_DIR}/${model}/${model}_in.csv)
  endif()
endforeach()
add_custom_command(OUTPUT ${crosscheck_outputs}
  COMMAND $<TARGET_FILE:flexarm-crosscheck> ${FLEXARM_CROSSCHECK_DIR}
  DEPENDS flexarm-crosscheck
  COMMENT "Writing the FMI cross-check sets of the project's FMUs"
  VERBATIM)
add_custom_target(flexarm_crosscheck_files ALL DEPENDS ${crosscheck_outputs})

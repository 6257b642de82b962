set(model_tests
  arm_parameters_test
  beam_element_test
  structural_matrices_test
  modal_analysis_test
  damping_test
  flexible_arm_test
  frequency_response_test
  bang_bang_torque_test
  zoh_stepper_test
  modal_zoh_stepper_test
  cvode_stepper_test
  simulation_test
  gaussian_noise_test
  rig_devices_test
  rig_adapter_test
  sample_clock_test
  compliant_drive_test
  root_offset_test
  rig_gap_study_test)
foreach(t ${model_tests})
  flexarm_add_test(${t} SOURCES ${t}.cpp LIBS flexarm_model LABELS model)
endforeach()

# The two-link arm of seed 002 (model/two_link/).
foreach(t two_link_parameters_test two_link_link_modes_test two_link_static_deflection_test
    two_link_rigid_dynamics_test two_link_arm_test two_link_formulations_test two_link_phi_functions_test
    two_link_coupled_dynamics_test two_link_exponential_stepper_test)
  flexarm_add_test(${t} SOURCES ${t}.cpp LIBS flexarm_two_link LABELS model)
endforeach()
# The assumed modes against Hermite elements on the fitted arm (it designs the seed's move).
flexarm_add_test(two_link_finite_element_test SOURCES two_link_finite_element_test.cpp LIBS flexarm_two_link_control
  LABELS model)

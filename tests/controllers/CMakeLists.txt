# Tests of controllers/: one executable per source file under test; the arm-model checks of the
# Riccati solvers link the model library for realistic plants.
flexarm_add_test(riccati_test SOURCES riccati_test.cpp LIBS flexarm_control LABELS controllers)
flexarm_add_test(riccati_arm_test SOURCES riccati_arm_test.cpp LIBS flexarm_control flexarm_model LABELS controllers)
foreach(t reduced_model_test sampled_design_test lqr_test closed_loop_test computed_torque_test)
  flexarm_add_test(${t} SOURCES ${t}.cpp LIBS flexarm_control flexarm_model LABELS controllers)
endforeach()
# The two-link arm's controllers (seed 002 on its own system).
foreach(t two_link_lqr_test two_link_lqr_servo_test two_link_eq62_test two_link_seed_lqr_numbers_test two_link_computed_torque_test two_link_seed_fit_test)
  flexarm_add_test(${t} SOURCES ${t}.cpp LIBS flexarm_two_link_control LABELS controllers)
endforeach()

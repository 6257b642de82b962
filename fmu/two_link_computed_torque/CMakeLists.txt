add_library(flexarm_two_link_computed_torque_slave STATIC two_link_computed_torque_slave.cpp)
target_link_libraries(flexarm_two_link_computed_torque_slave PUBLIC flexarm_fmu_core flexarm_two_link_control
                      PRIVATE flexarm_warnings)
flexarm_add_fmu(TwoLinkComputedTorque DEFINITION twoLinkComputedTorqueFmu LIBS flexarm_two_link_computed_torque_slave)

# model/two_link/: the two-flexible-link arm of seed 002 (Morris & Madani 1995) in the vertical
# plane. Physics only (Eigen, SUNDIALS CVODE); knows nothing of FMI. Links flexarm_model for the
# SUNDIALS RAII handles and CvodeOptions.
add_library(flexarm_two_link STATIC
  parameters.cpp
  gauss_legendre.cpp
  link_modes.cpp
  static_deflection.cpp
  rigid_dynamics.cpp
  arm.cpp
  cvode_stepper.cpp
  manoeuvre.cpp
  seed_pole_fit.cpp
  finite_element_arm.cpp)
target_include_directories(flexarm_two_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_two_link PUBLIC flexarm_model Eigen3::Eigen SUNDIALS::cvode_static PRIVATE flexarm_warnings)

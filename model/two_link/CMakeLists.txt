# model/two_link/: the two-flexible-link arm of seed 002 (Morris & Madani 1995) in the vertical
# plane. Physics only (Eigen, SUNDIALS CVODE); knows nothing of FMI. Links flexarm_model for the
# SUNDIALS RAII handles and CvodeOptions.
if(FLEXARM_PREBUILT_CORE_DIR)  # linked from an ordinary build (cmake/flexarm_prebuilt_core.cmake)
  flexarm_import_core_library(flexarm_two_link model/two_link LINKS flexarm_model Eigen3::Eigen SUNDIALS::cvode_static)
  return()
endif()
add_library(flexarm_two_link STATIC
  parameters.cpp
  gauss_legendre.cpp
  link_modes.cpp
  static_deflection.cpp
  rigid_dynamics.cpp
  coupled_dynamics.cpp
  arm.cpp
  cvode_stepper.cpp
  phi_functions.cpp
  exponential_stepper.cpp
  stepper.cpp
  manoeuvre.cpp
  seed_pole_fit.cpp
  finite_element_arm.cpp)
target_include_directories(flexarm_two_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexarm_two_link PUBLIC flexarm_model Eigen3::Eigen SUNDIALS::cvode_static PRIVATE flexarm_warnings)

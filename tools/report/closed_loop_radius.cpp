#include "tools/report/closed_loop_radius.hpp"

#include <Eigen/Eigenvalues>

#include "controllers/closed_loop.hpp"
#include "controllers/lqg_controller.hpp"
#include "model/flexible_arm.hpp"
#include "model/zoh_stepper.hpp"

namespace flexarm::report {

double lqrSpectralRadius(const model::ArmParameters& plant) {
  const control::LqgController controller = control::designLqgController(model::FlexibleArm(control::lqrStartDesignArm()));
  return control::analyseClosedLoop(model::FlexibleArm(plant), controller).spectralRadius;
}

double pdSpectralRadius(const model::ArmParameters& plant, double kp, double kd, double samplePeriod) {
  const model::FlexibleArm arm(plant);
  model::ZohStepper stepper(arm);
  const auto& d = stepper.discretisation(samplePeriod);
  const Eigen::RowVectorXd gain =
      kp * arm.outputRow(model::ArmOutput::HubAngle) + kd * arm.outputRow(model::ArmOutput::HubVelocity);
  const Eigen::MatrixXd loop = d.transition - d.input * gain;
  return loop.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace flexarm::report

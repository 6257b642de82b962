#include "tools/report/closed_loop_radius.hpp"

#include <Eigen/Eigenvalues>

#include "controllers/closed_loop.hpp"
#include "controllers/lqg_controller.hpp"
#include "model/flexible_arm.hpp"
#include "model/zoh_stepper.hpp"

namespace flexarm::report {

double lqrSpectralRadius(const model::ArmParameters& plant) {
  model::ArmParameters design;
  design.payloadMass = 0.02;
  design.hubInertia = 5.8598e-4;
  design.elementCount = 8;
  design.damping = model::DampingModel::Modal;
  design.modalDampingRatio = 0.01;
  control::ReducedArmModel reduced = control::reduceArm(model::FlexibleArm(design), 2);
  const control::LqrWeights weights{4000.0, 2e5, 50.0, 20.0, 100.0};
  control::LqrDesign lqr = control::designLqr(reduced, weights, 1e-3, false);
  const control::NoiseLevels noise{0.01, 2.2e-4, 5e-3, 0.1};
  control::ObserverDesign observer = control::designObserver(reduced, lqr.plant, noise);
  const control::LqgController controller(std::move(reduced), std::move(lqr), std::move(observer), 0.3);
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

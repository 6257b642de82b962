#include "controllers/two_link_seed_loop.hpp"

#include <cmath>

#include "common/error.hpp"
#include "controllers/sampled_design.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/stepper.hpp"

namespace flexarm::control {

namespace tl = model::two_link;

const char* toString(TwoLinkSeedController controller) {
  switch (controller) {
    case TwoLinkSeedController::OpenLoop:
      return "open loop";
    case TwoLinkSeedController::ComputedTorque:
      return "computed torque";
    case TwoLinkSeedController::Lqr:
      return "LQR";
  }
  return "?";
}

TwoLinkSeedTrace runTwoLinkSeedLoop(const tl::TwoLinkParameters& plant, const tl::TwoLinkParameters& design,
                                    const TwoLinkSeedLoopOptions& options) {
  if (!(options.step > 0.0) || !(options.endTime >= options.step) || !std::isfinite(options.endTime))
    throw Error(ErrorCode::InvalidArgument, "runTwoLinkSeedLoop: need 0 < step <= endTime, both finite");
  if (options.lqrOnPlantModes && (plant.formulation != tl::Formulation::Decoupled || plant.modeCount != design.modeCount))
    throw Error(ErrorCode::InvalidArgument,
                "runTwoLinkSeedLoop: lqrOnPlantModes needs a decoupled plant with the design's modeCount");
  const tl::TwoLinkArm arm(plant), designArm(design);
  TwoLinkComputedTorqueSpecification spec = options.move;
  spec.boundBraking = options.controller != TwoLinkSeedController::OpenLoop;
  TwoLinkSeedTrace out;
  out.design = designTwoLinkComputedTorque(designArm, spec);
  out.lqr = {designLinkLqr(designArm, 1, options.weights), designLinkLqr(designArm, 2, options.weights)};
  const bool lqr = options.controller == TwoLinkSeedController::Lqr;

  // The LQR FMU's observer, qhat' = (A - B K - L C) qhat + B (ff - ff_0) + L (y
  // - y_0), discretised exactly over a step with its inputs held (fmu/two_link_lqr/).
  std::array<SampledPlant, 2> observer;
  std::array<Eigen::VectorXd, 2> estimate;
  for (std::size_t i = 0; i < 2; ++i) {
    const FlexibleSubsystem& s = out.lqr[i].subsystem;
    Eigen::MatrixXd g(s.A.rows(), 2);
    g << s.B, out.lqr[i].observerGain;
    observer[i] = discretisePlant(s.A - s.B * out.lqr[i].gain - out.lqr[i].observerGain * s.C, g, options.step);
    estimate[i] = Eigen::VectorXd::Zero(s.A.rows());
  }

  const auto stepper = tl::makeTwoLinkStepper(options.solver, arm, options.cvode);
  Eigen::VectorXd x = arm.equilibriumState(spec.start);
  const Eigen::Index n = arm.coordinateCount();
  const auto steps = static_cast<long>(std::llround(options.endTime / options.step));
  Eigen::Vector2d startTorque = Eigen::Vector2d::Zero(), startTip = Eigen::Vector2d::Zero();
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * options.step;
    const Eigen::Vector2d theta = x.head<2>(), velocity = x.segment<2>(n);
    const tl::Observation seen = arm.observe(x);
    const Eigen::Vector2d feedforward = out.design.torque(design, t) +
                                        options.proportionalGain.cwiseProduct(out.design.desiredAngle(t) - theta) +
                                        options.derivativeGain.cwiseProduct(out.design.desiredVelocity(t) - velocity);
    Eigen::Vector2d torque = feedforward;
    if (lqr) {
      if (k == 0) {
        startTorque = feedforward;
        startTip = seen.tipDeflection;
      }
      for (std::size_t i = 0; i < 2; ++i) {
        const auto j = static_cast<Eigen::Index>(i);
        if (options.lqrOnPlantModes) {
          const Eigen::Index m = arm.modeCount(), offset = 2 + j * m;
          for (Eigen::Index r = 0; r < m; ++r) {
            estimate[i](2 * r) = x(offset + r);
            estimate[i](2 * r + 1) = x(n + offset + r);
          }
        }
        torque(j) -= (out.lqr[i].gain * estimate[i])(0);  // eq 88
        estimate[i] =
            observer[i].A * estimate[i] +
            observer[i].B * Eigen::Vector2d(feedforward(j) - startTorque(j), seen.tipDeflection(j) - startTip(j));
      }
    }
    out.time.push_back(t);
    out.theta.push_back(theta);
    out.tipDeflection.push_back(seen.tipDeflection);
    out.tipSlope.push_back(seen.tipSlope);
    out.torque.push_back(torque);
    out.feedforward.push_back(feedforward);
    if (k == steps) break;
    stepper->advance(x, torque, options.step);
  }
  return out;
}

}  // namespace flexarm::control

// TwoLinkLqr: the feed-forward torques hold the library's coupled two-link arm at rest at
// theta = (0, 0) and add two pulses that swing both links; the arm is driven by the controller's
// own output (feed-forward minus K qhat), its tip deflections are the measurements. The reference
// is the library's per-link LQR and observer design at the FMU's start values, the observer
// discretised exactly over the 1 ms step with its inputs of t_k held.
#include "controllers/sampled_design.hpp"
#include "controllers/two_link_lqr.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/exponential_stepper.hpp"
#include "tools/crosscheck/cross_check_set.hpp"
#include "tools/crosscheck/start_values.hpp"

namespace flexarm::crosscheck {

CrossCheckSet twoLinkLqrCrossCheck() {
  namespace tl = model::two_link;
  CrossCheckSet set;
  set.model = "TwoLinkLqr";
  set.options = {0.0, 2.0, 1e-3, 1e-6, std::nullopt, std::nullopt};
  const check::ExperimentPlan plan = planOf(set.options);

  // The design arm: the TwoLinkArm start values (0.1 kg payload, three modes per link); mu = 2,
  // eta = sqrt 2, process noise 1 (N m)^2, measurement noise 1e-8 m^2.
  const tl::TwoLinkArm designArm(twoLinkArmStartValues());
  control::TwoLinkLqrWeights weights;
  weights.tipDeflection = 2.0;
  weights.torque = 1.4142135623730951;
  weights.processNoise = 1.0;
  weights.measurementNoise = 1e-8;
  std::array<control::LinkLqrDesign, 2> design{control::designLinkLqr(designArm, 1, weights),
                                               control::designLinkLqr(designArm, 2, weights)};
  std::array<control::SampledPlant, 2> observer;
  for (std::size_t i = 0; i < 2; ++i) {
    const control::FlexibleSubsystem& s = design[i].subsystem;
    Eigen::MatrixXd inputs(s.A.rows(), 2);
    inputs << s.B, design[i].observerGain;
    observer[i] = control::discretisePlant(s.A - s.B * design[i].gain - design[i].observerGain * s.C, inputs, 1e-3);
  }

  const tl::TwoLinkArm plant(twoLinkArmStartValues());
  tl::TwoLinkExponentialStepper stepper(plant);  // the FMU default: solver = exponential at rtol 1e-8
  Eigen::VectorXd x = plant.equilibriumState(Eigen::Vector2d::Zero());
  const Eigen::Vector2d holding = plant.holdingTorque(Eigen::Vector2d::Zero());
  std::array<Eigen::VectorXd, 2> estimate{Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)};
  const Eigen::Vector2d startDeflection = plant.observe(x).tipDeflection;
  Eigen::Vector2d startTorque = holding;
  check::TimeSeries inputs = emptySeries(
      {"feedforwardTorque[1]", "feedforwardTorque[2]", "measuredTipDeflection[1]", "measuredTipDeflection[2]"});
  set.reference = emptySeries({"torque[1]", "torque[2]", "estimatedTipDeflection[1]", "estimatedTipDeflection[2]"});
  for (long k = 0; k <= plan.steps; ++k) {
    const double t = plan.time(k), pulse = t < 0.2 ? 1.0 : (t < 0.4 ? -1.0 : 0.0);
    const Eigen::Vector2d ff = holding + Eigen::Vector2d(0.8 * pulse, -0.15 * pulse);
    const Eigen::Vector2d y = plant.observe(x).tipDeflection;
    Eigen::Vector2d torque, estimated;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      torque(j) = ff(j) - (design[i].gain * estimate[i])(0);  // eq 88
      estimated(j) = (design[i].subsystem.C * estimate[i])(0);
    }
    if (k == 0) startTorque = ff;  // the FMU takes tau_ff(t0) when initialisation ends (pulse on)
    appendRow(inputs, t, {ff(0), ff(1), y(0), y(1)});
    appendRow(set.reference, t, {torque(0), torque(1), estimated(0), estimated(1)});
    if (k == plan.steps) break;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      const Eigen::Vector2d u(ff(j) - startTorque(j), y(j) - startDeflection(j));
      estimate[i] = observer[i].A * estimate[i] + observer[i].B * u;
    }
    stepper.advance(x, torque, plan.stepFrom(k));
  }
  set.inputs = std::move(inputs);
  set.readme =
      "# TwoLinkLqr cross-check set\n\n"
      "Inputs: feed-forward torques that hold `model::two_link::TwoLinkArm` (the TwoLinkArm FMU's start values, "
      "coupled) at rest at theta = (0, 0), plus (+0.8, -0.15) N m from 0 to 0.2 s and (-0.8, +0.15) N m from 0.2 to "
      "0.4 s; the measured tip deflections of that arm driven by the controller's own torques held over each 1 ms "
      "step. 0 to 2 s.\n\n"
      "Reference: `control::designLinkLqr` for both links at the FMU's start values (mu = 2, eta = sqrt 2, process "
      "noise 1, measurement noise 1e-8), the observer with the feedback, A - B K - L C, driven by [tau_ff - tau_ff(t0), "
      "y - y(t0)], discretised exactly over 1 ms; torque = feed-forward - K qhat, estimate = C qhat at each t_k.\n";
  return set;
}

}  // namespace flexarm::crosscheck

// TwoLinkArm: from rest at its start values, held by the joint torques that hold it there plus two
// pulses that swing both links; the reference is the library's coupled arm advanced by the
// two-link exponential stepper, the torques of t_k held over each step (what the FMU does).
#include <cmath>
#include <numbers>

#include "model/two_link/arm.hpp"
#include "model/two_link/exponential_stepper.hpp"
#include "tools/check/input_signals.hpp"
#include "tools/crosscheck/cross_check_set.hpp"
#include "tools/crosscheck/start_values.hpp"

namespace flexarm::crosscheck {

CrossCheckSet twoLinkArmCrossCheck() {
  namespace tl = model::two_link;
  CrossCheckSet set;
  set.model = "TwoLinkArm";
  set.options = {0.0, 2.0, 1e-3, 1e-8, std::nullopt, std::nullopt};
  const check::ExperimentPlan plan = planOf(set.options);

  const tl::TwoLinkArm arm(twoLinkArmStartValues());
  const Eigen::Vector2d holding = arm.holdingTorque(Eigen::Vector2d::Zero());
  check::TimeSeries inputs = emptySeries({"torque[1]", "torque[2]"});
  for (long k = 0; k <= plan.steps; ++k) {
    const double t = plan.time(k), pulse = t < 0.2 ? 1.0 : (t < 0.4 ? -1.0 : 0.0);
    appendRow(inputs, t, {holding(0) + 0.8 * pulse, holding(1) - 0.15 * pulse});
  }
  const check::InputSignals signals(inputs.time,
                                    {{"torque[1]", false, inputs.columns[0]}, {"torque[2]", false, inputs.columns[1]}});

  tl::TwoLinkExponentialStepper stepper(arm);  // the FMU default: solver = exponential at rtol 1e-8
  Eigen::VectorXd x = arm.equilibriumState(Eigen::Vector2d::Zero());
  const Eigen::Index size = arm.coordinateCount();
  set.reference = emptySeries({"jointAngle[1]", "jointAngle[2]", "jointVelocity[1]", "tipDeflection[1]",
                               "tipDeflection[2]", "tipSlope[1]", "endEffectorX", "endEffectorY", "elasticEnergy",
                               "link1Frequency[1]"});
  const double f1 = arm.modes(1).frequency(0) / (2.0 * std::numbers::pi);
  for (long k = 0; k <= plan.steps; ++k) {
    const double t = plan.time(k);
    const Eigen::Vector2d u(signals.value(0, t), signals.value(1, t));
    const tl::Observation o = arm.observe(x);
    appendRow(set.reference, t,
              {x(0), x(1), x(size), o.tipDeflection(0), o.tipDeflection(1), o.tipSlope(0), o.endEffector(0),
               o.endEffector(1), o.elasticEnergy, f1});
    if (k < plan.steps) stepper.advance(x, u, plan.stepFrom(k));
  }
  set.inputs = std::move(inputs);
  set.readme =
      "# TwoLinkArm cross-check set\n\n"
      "Input: the torques that hold the arm at rest at theta = (0, 0), plus (+0.8, -0.15) N m from 0 to 0.2 s and "
      "(-0.8, +0.15) N m from 0.2 to 0.4 s, at every communication point, 0 to 2 s, h = 1 ms.\n\n"
      "Reference: `model::two_link::TwoLinkArm` with the FMU's start values (coupled formulation, three modes per "
      "link, docs/two_link.md), from its static equilibrium at rest, advanced by `TwoLinkExponentialStepper` (the FMU's "
      "default solver) with the torques of t_k held over each step; outputs at t_k from `TwoLinkArm::observe`.\n";
  return set;
}

}  // namespace flexarm::crosscheck

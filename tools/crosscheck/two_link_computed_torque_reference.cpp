// TwoLinkComputedTorque: the measurements are the library's decoupled two-link arm (the seed's
// formulation, whose rigid part eq 60 inverts exactly) driven by the controller's own open-loop
// command, starting at rest at theta = (0.1, 0) rad so that the start angles the controller takes at
// initialisation show; the reference is the library's design evaluated at every t_k.
#include "controllers/two_link_computed_torque.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/exponential_stepper.hpp"
#include "tools/check/input_signals.hpp"
#include "tools/crosscheck/cross_check_set.hpp"
#include "tools/crosscheck/start_values.hpp"

namespace flexarm::crosscheck {

CrossCheckSet twoLinkComputedTorqueCrossCheck() {
  namespace tl = model::two_link;
  CrossCheckSet set;
  set.model = "TwoLinkComputedTorque";
  set.options = {0.0, 2.0, 1e-3, 1e-6, std::nullopt, std::nullopt};
  const check::ExperimentPlan plan = planOf(set.options);
  const Eigen::Vector2d start(0.1, 0.0);

  // The design the FMU makes from its start values: the TwoLinkArm start values as design arm, the
  // seed's manoeuvre (+30 deg, -30 deg from 0.1 s, T = 1.18 s), bounds 24 mm and 8 mm.
  const tl::TwoLinkParameters designParameters = twoLinkArmStartValues();
  const tl::TwoLinkArm designArm(designParameters);
  control::TwoLinkComputedTorqueSpecification spec;
  spec.start = start;
  spec.move = Eigen::Vector2d(0.5235987755982988, -0.5235987755982988);
  spec.moveStart = 0.1;
  spec.uncontrolledDuration = 1.18;
  spec.vibrationBound = Eigen::Vector2d(24e-3, 8e-3);
  spec.boundBraking = true;
  const control::TwoLinkComputedTorqueDesign design = control::designTwoLinkComputedTorque(designArm, spec);

  tl::TwoLinkParameters plantParameters = twoLinkArmStartValues();
  plantParameters.formulation = tl::Formulation::Decoupled;
  const tl::TwoLinkArm plant(plantParameters);
  tl::TwoLinkExponentialStepper stepper(plant);  // the FMU default: solver = exponential at rtol 1e-8
  Eigen::VectorXd x = plant.equilibriumState(start);
  const Eigen::Index size = plant.coordinateCount();
  check::TimeSeries inputs = emptySeries(
      {"measuredJointAngle[1]", "measuredJointAngle[2]", "measuredJointVelocity[1]", "measuredJointVelocity[2]"});
  set.reference = emptySeries({"torque[1]", "torque[2]", "desiredJointAngle[1]", "desiredJointAngle[2]",
                               "rotationDuration[1]", "rotationDuration[2]", "predictedResidualAmplitude[1]"});
  for (long k = 0; k <= plan.steps; ++k) {
    const double t = plan.time(k);
    const Eigen::Vector2d torque = design.torque(designParameters, t);  // eq 60, zero PD gains
    const Eigen::Vector2d desired = design.desiredAngle(t);
    appendRow(inputs, t, {x(0), x(1), x(size), x(size + 1)});
    appendRow(set.reference, t,
              {torque(0), torque(1), desired(0), desired(1), design.moves[0].duration(), design.moves[1].duration(),
               design.residualAmplitude(0)});
    if (k < plan.steps) stepper.advance(x, torque, plan.stepFrom(k));
  }
  set.inputs = std::move(inputs);
  set.readme =
      "# TwoLinkComputedTorque cross-check set\n\n"
      "Inputs: the joint angles and velocities of `model::two_link::TwoLinkArm` at the TwoLinkArm FMU's start values "
      "in the decoupled formulation, from rest at theta = (0.1, 0) rad, driven by the controller's own command held "
      "over each 1 ms step (the start values have zero PD gains: the open-loop eq 60). 0 to 2 s, h = 1 ms.\n\n"
      "Reference: `control::designTwoLinkComputedTorque` on the TwoLinkArm start values as design arm, the seed's "
      "manoeuvre (+30 deg and -30 deg from 0.1 s, T = 1.18 s, bounds 24 mm and 8 mm) from the measured angles of t0; "
      "at every t_k the torques of eq 60 and the desired angles at t_k; the design figures are the design's.\n";
  return set;
}

}  // namespace flexarm::crosscheck

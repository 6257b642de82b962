// LqrController: the measurements come from a closed loop of the library's arm and the library's
// controller (ideal sensors, a 30 deg reference from t = 0); the reference replays the input file
// through a second, identically designed library controller as the FMU's calling sequence does.
#include "controllers/closed_loop.hpp"
#include "controllers/lqg_controller.hpp"
#include "model/flexible_arm.hpp"
#include "model/zoh_stepper.hpp"
#include "tools/check/input_signals.hpp"
#include "tools/crosscheck/cross_check_set.hpp"
#include "tools/crosscheck/start_values.hpp"

namespace flexarm::crosscheck {
namespace {

constexpr double kReferenceAngle = 0.5235987755982988;  // 30 deg
constexpr double kSamplePeriod = 1e-3;

// The design the LqrController FMU makes from its start values: the seed's rig with a 20 g payload
// on 8 elements and 1 % modal damping, reduced to the rigid-body mode and 2 flexible modes, the
// weights 4000, 2e5, 50, 20, 100, the observer noise 0.01 N m, 2.2e-4 rad, 5e-3 rad/s, 0.1 m/s2,
// no one-sample delay, torque limit 0.3 N m.
struct Design {
  model::ArmParameters parameters;
  control::LqgController controller;
};

Design designAtStartValues() {
  const model::ArmParameters p = control::lqrStartDesignArm();
  return {p, control::designLqgController(model::FlexibleArm(p))};
}

}  // namespace

CrossCheckSet lqrControllerCrossCheck() {
  CrossCheckSet set;
  set.model = "LqrController";
  set.options = {0.0, 1.0, kSamplePeriod, 1e-6, std::nullopt, std::nullopt};
  const check::ExperimentPlan plan = planOf(set.options);

  // The closed loop that produces the measurements: y_k from the arm state at t_k, the tip
  // acceleration feeling the torque that acted before t_k (the controller's measurement model).
  Design loop = designAtStartValues();
  loop.controller.initialise(0.0);
  const model::FlexibleArm plant(flexibleArmStartValues());
  model::ZohStepper stepper(plant);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(plant.stateSize());
  double acting = 0.0;
  check::TimeSeries inputs =
      emptySeries({"referenceAngle", "measuredHubAngle", "measuredHubVelocity", "measuredTipAcceleration"});
  for (long k = 0; k <= plan.steps; ++k) {
    const model::ArmOutputs y = plant.outputs(x, acting);
    const control::Measurement measured{y.hubAngle, y.hubVelocity, y.tipAcceleration};
    appendRow(inputs, plan.time(k), {kReferenceAngle, measured.hubAngle, measured.hubVelocity, measured.tipAcceleration});
    if (k == plan.steps) break;
    const double u = loop.controller.command(measured, kReferenceAngle);
    loop.controller.advance(measured, kReferenceAngle);
    stepper.advance(x, u, plan.stepFrom(k));
    acting = u;
  }
  std::vector<check::InputColumn> columns;
  for (std::size_t c = 0; c < inputs.names.size(); ++c) columns.push_back({inputs.names[c], false, inputs.columns[c]});
  const check::InputSignals signals(inputs.time, columns);

  // The replay, as the FMU runs: designed and initialised at the measured angle of t0 when
  // initialisation ends; at every sampling instant (every t_k, h = T) the command and the estimate
  // follow the measurement just set, and fmi2DoStep commits the sample.
  Design replay = designAtStartValues();
  control::LqgController& c = replay.controller;
  const double spectralRadius = control::analyseClosedLoop(model::FlexibleArm(replay.parameters), c).spectralRadius;
  c.initialise(signals.value(1, plan.startTime));
  set.reference = emptySeries({"torqueCommand", "estimatedTipDeflection", "closedLoopSpectralRadius",
                               "feedbackGain[1]", "feedbackGain[2]", "feedbackGain[3]", "feedbackGain[4]",
                               "feedbackGain[5]", "feedbackGain[6]"});
  const Eigen::RowVectorXd& gain = c.lqr().gain;
  for (long k = 0; k <= plan.steps; ++k) {
    const double t = plan.time(k);
    const control::Measurement y{signals.value(1, t), signals.value(2, t), signals.value(3, t)};
    const double reference = signals.value(0, t);
    appendRow(set.reference, t,
              {c.command(y, reference), c.estimatedTipDeflection(y), spectralRadius, gain(0), gain(1), gain(2),
               gain(3), gain(4), gain(5)});
    if (k < plan.steps) c.advance(y, reference);
  }
  set.inputs = std::move(inputs);
  set.readme =
      "# LqrController cross-check set\n\n"
      "Inputs: `referenceAngle` 30 deg from t = 0; `measuredHubAngle`, `measuredHubVelocity`, "
      "`measuredTipAcceleration` from a closed loop of `model::FlexibleArm` (the FlexibleArm FMU's start values, "
      "exact zero-order hold at 1 ms) and a `control::LqgController` designed like the FMU (ideal sensors; the tip "
      "acceleration at t_k feels the torque that acted before t_k). 0 to 1 s, h = the sample period, 1 ms.\n\n"
      "Reference: a second `control::LqgController` designed from the FMU's start values (`reduceArm` to 2 flexible "
      "modes of the 20 g, 8-element, 1 %-damped arm; `designLqr` with the weights 4000, 2e5, 50, 20, 100 at 1 ms; "
      "`designObserver` with the noise levels 0.01 N m, 2.2e-4 rad, 5e-3 rad/s, 0.1 m/s2; limit 0.3 N m), "
      "initialised at the measured angle of t0 and replaying the input file: the command and the estimated tip "
      "deflection at every t_k, then `advance`. The spectral radius is `analyseClosedLoop` with the design arm; the "
      "gains are the LQR gain over the modal state.\n";
  return set;
}

}  // namespace flexarm::crosscheck

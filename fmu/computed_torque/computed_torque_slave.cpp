#include "fmu/computed_torque/computed_torque_slave.hpp"

#include <algorithm>
#include <sstream>

namespace flexarm::fmu {
namespace {

using V = ComputedTorqueVariables;

namespace vr {
constexpr std::uint32_t kDesignPayload = 1, kDesignHubInertia = 2, kMoveAngle = 3, kMoveStart = 4,
                        kAccelerationTorque = 5, kVibrationBound = 6, kSamplePeriod = 7, kKp = 8, kKd = 9,
                        kTorqueLimit = 10;
constexpr std::uint32_t kMeasuredHubAngle = 20, kMeasuredHubVelocity = 21;
constexpr std::uint32_t kTorqueCommand = 30, kDesiredHubAngle = 31;
constexpr std::uint32_t kBrakingTorque = 40, kAccelerationDuration = 41, kBrakingDuration = 42, kPredicted = 43,
                        kUnbounded = 44;
constexpr std::uint32_t kDesignElements = 1, kDesignModes = 2;
}  // namespace vr

const std::vector<std::string> kDesignInputs = {"designPayloadMass", "designHubInertia", "designElementCount",
                                                "designModes",       "moveAngle",        "moveStart",
                                                "accelerationTorque", "vibrationBound", "samplePeriod"};

const VariableTable<V>& ctTable() {
  static const VariableTable<V> table({
      variable("designPayloadMass", vr::kDesignPayload, &V::designPayloadMass).parameter().unit("kg", "g")
          .range(0, 1e3).describe("Payload of the design model: J = I_H + rho A L^3/3 + M_p L^2"),
      variable("designHubInertia", vr::kDesignHubInertia, &V::designHubInertia).parameter().unit("kg.m2")
          .range(0, 1e3).describe("Hub inertia of the design model"),
      variable("designElementCount", vr::kDesignElements, &V::designElementCount).parameter().range(1, 200)
          .describe("Finite elements of the design model (its modes predict the residual vibration)"),
      variable("designModes", vr::kDesignModes, &V::designModes).parameter().range(1, 20)
          .describe("Flexible modes in the residual-vibration prediction"),
      variable("moveAngle", vr::kMoveAngle, &V::moveAngle).parameter().unit("rad", "deg").range(-100, 100)
          .describe("Point-to-point move of the hub, from the angle measured at initialisation"),
      variable("moveStart", vr::kMoveStart, &V::moveStart).parameter().unit("s").range(0, 1e9)
          .describe("Start of the move"),
      variable("accelerationTorque", vr::kAccelerationTorque, &V::accelerationTorque).parameter().unit("N.m")
          .range(1e-9, 1e4).describe("tau_a of the acceleration phase, left as it is (seed 002 section 4.2.2)"),
      variable("vibrationBound", vr::kVibrationBound, &V::vibrationBound).parameter().unit("m", "mm")
          .range(1e-12, 10).describe("Bound u_max on the residual end-point vibration amplitude (seed 002 eq 62)"),
      variable("samplePeriod", vr::kSamplePeriod, &V::samplePeriod).parameter().unit("s", "ms").range(1e-6, 1)
          .describe("The controller updates its command at this period; the move's phases are whole samples"),
      variable("proportionalGain", vr::kKp, &V::proportionalGain).tunableParameter().unit("N.m/rad").range(0, 1e6)
          .describe("Optional PD feedback on the hub angle (0: the seed's open-loop form)"),
      variable("derivativeGain", vr::kKd, &V::derivativeGain).tunableParameter().unit("N.m.s/rad").range(0, 1e6)
          .describe("Optional PD feedback on the hub velocity"),
      variable("torqueLimit", vr::kTorqueLimit, &V::torqueLimit).tunableParameter().unit("N.m").range(1e-9, 1e4)
          .describe("The command is limited to +-torqueLimit"),
      variable("measuredHubAngle", vr::kMeasuredHubAngle, &V::measuredHubAngle).input().unit("rad", "deg")
          .range(-1e6, 1e6).describe("Encoder angle, from the rig"),
      variable("measuredHubVelocity", vr::kMeasuredHubVelocity, &V::measuredHubVelocity).input().unit("rad/s", "deg/s")
          .range(-1e6, 1e6).describe("Tachometer velocity, from the rig"),
      variable("torqueCommand", vr::kTorqueCommand, &V::torqueCommand).output().discrete().unit("N.m")
          .dependsOn({"measuredHubAngle", "measuredHubVelocity"})
          .describe("J thetaDDot_d + kp (theta_d - theta) + kd (thetaDot_d - thetaDot), limited"),
      variable("desiredHubAngle", vr::kDesiredHubAngle, &V::desiredHubAngle).output().discrete().unit("rad", "deg")
          .dependsOn({"measuredHubAngle"}).describe("theta_d of the planned move"),
      variable("brakingTorque", vr::kBrakingTorque, &V::brakingTorque).calculatedParameter().unit("N.m")
          .dependsOn(kDesignInputs).describe("tau_b: the largest braking torque that meets vibrationBound"),
      variable("accelerationDuration", vr::kAccelerationDuration, &V::accelerationDuration).calculatedParameter()
          .unit("s").dependsOn(kDesignInputs).describe("T_a"),
      variable("brakingDuration", vr::kBrakingDuration, &V::brakingDuration).calculatedParameter().unit("s")
          .dependsOn(kDesignInputs).describe("T_b = tau_a T_a / tau_b"),
      variable("predictedResidualVibration", vr::kPredicted, &V::predictedResidualVibration).calculatedParameter()
          .unit("m", "mm").dependsOn(kDesignInputs).describe("Predicted residual end-point amplitude of the move"),
      variable("unboundedResidualVibration", vr::kUnbounded, &V::unboundedResidualVibration).calculatedParameter()
          .unit("m", "mm").dependsOn(kDesignInputs)
          .describe("Predicted residual amplitude without the braking bound (tau_b = tau_a)"),
  });
  return table;
}

const char* kDocumentation = R"(<h2>Model</h2>
<p>Computed-torque control of Morris &amp; Madani (1995), seed 002 section 4.2, for one flexible link. The torque
is the rigid inverse dynamics of a desired point-to-point move, <code>tau = J thetaDDot_d</code> (eq 60 with
D = J and no Coriolis or gravity terms for a horizontal single link): +tau_a for T_a, then -tau_b for T_b, with
tau_a T_a = tau_b T_b so that the hub stops after <code>moveAngle</code>. The acceleration phase is left as it is;
the braking torque is bounded so that the end-point vibration the move leaves stays under
<code>vibrationBound</code> (eq 62).</p>
<p>The bound comes from the design model: each flexible mode i (frequency w_i, torque gain b_i, end-point gain c_i)
keeps after the move the amplitude <code>A_i = |b_i c_i| / w_i^2 |sum_j dTau_j exp(-i w_i t_j)| =
|b_i c_i| / w_i |tau^(w_i)|</code>, the seed's <code>|tau(i w)| &lt;= L{u_max} / |G(i w)|</code> at the resonances;
the design takes the largest tau_b &lt;= tau_a with <code>sum_i A_i &lt;= vibrationBound</code>, then rounds both
phases to whole sample periods (adjusting the torques so the angle stays exact). Optional PD feedback
<code>kp (theta_d - theta) + kd (thetaDot_d - thetaDot)</code> corrects for model error (zero gains: open loop).</p>)";

}  // namespace

const FmuDefinition& computedTorqueControllerFmu() {
  static const FmuDefinition definition(
      [] {
        md::ModelInfo info = projectModelInfo(
            "ComputedTorqueController", "flexarm.ComputedTorqueController",
            "Computed-torque point-to-point move with a bounded braking torque (Morris & Madani 1995)",
            ctTable().declarations());
        info.defaultExperiment.startTime = 0.0;
        info.defaultExperiment.stopTime = 2.0;
        info.defaultExperiment.stepSize = 1e-3;
        return info;
      }(),
      ctTable().declarations(), [](const SlaveContext& c) { return std::make_unique<ComputedTorqueSlave>(c); },
      kDocumentation,
      // FMI 3.0: the control computer's sampling instants as a time-based periodic clock.
      md::Fmi3ExportOptions{{{"sampleClock", "samplePeriod",
                              "The control computer's sampling instants t_start + k samplePeriod: the command is "
                              "computed from the measurements"}}});
  return definition;
}

ComputedTorqueSlave::ComputedTorqueSlave(const SlaveContext& context) : SlaveWithVariables(ctTable()), context_(context) {}

const control::ComputedTorqueDesign& ComputedTorqueSlave::design() {
  const std::vector<double> key = {vars_.designPayloadMass, vars_.designHubInertia,
                                   static_cast<double>(vars_.designElementCount), static_cast<double>(vars_.designModes),
                                   vars_.moveAngle, vars_.moveStart, vars_.accelerationTorque, vars_.vibrationBound,
                                   vars_.samplePeriod, time_.start};
  if (design_ && key == designedFrom_) return *design_;
  model::ArmParameters p;
  p.payloadMass = vars_.designPayloadMass;
  p.hubInertia = vars_.designHubInertia;
  p.elementCount = vars_.designElementCount;
  const model::FlexibleArm arm(p);
  control::ComputedTorqueSpecification spec;
  spec.moveAngle = vars_.moveAngle;
  spec.moveStart = vars_.moveStart;
  spec.accelerationTorque = vars_.accelerationTorque;
  spec.vibrationBound = vars_.vibrationBound;
  spec.designModes = vars_.designModes;
  control::ComputedTorqueDesign d = control::designComputedTorque(arm, spec);
  d = control::alignToSamples(arm, spec, d, time_.start, vars_.samplePeriod);
  design_ = d;
  designedFrom_ = key;
  vars_.brakingTorque = std::abs(d.move.brakingTorque);
  vars_.accelerationDuration = d.move.accelerationDuration;
  vars_.brakingDuration = d.move.brakingDuration;
  vars_.predictedResidualVibration = d.predictedResidual;
  vars_.unboundedResidualVibration = d.symmetricResidual;
  return *design_;
}

void ComputedTorqueSlave::publishCommand(double t) {
  const control::BangBangMove& m = design_->move;
  const double desired = startAngle_ + m.desiredAngle(t);
  const double torque = m.feedforwardTorque(t) + vars_.proportionalGain * (desired - vars_.measuredHubAngle) +
                        vars_.derivativeGain * (m.desiredVelocity(t) - vars_.measuredHubVelocity);
  vars_.torqueCommand = std::clamp(torque, -vars_.torqueLimit, vars_.torqueLimit);
  vars_.desiredHubAngle = desired;
}

void ComputedTorqueSlave::updateOutputs() {
  design();
  if (!time_.initialized) {
    clock_ = model::SampleClock(time_.start, vars_.samplePeriod);
    startAngle_ = vars_.measuredHubAngle;
  }
  if (clock_.due(time_.now)) publishCommand(time_.now);
}

void ComputedTorqueSlave::exitInitialization() {
  updateOutputs();
  time_.initialized = true;
  if (context_.logModel) {
    std::ostringstream s;
    s << "computed torque: tau_a " << vars_.accelerationTorque << " N m for " << vars_.accelerationDuration
      << " s, tau_b " << vars_.brakingTorque << " N m for " << vars_.brakingDuration
      << " s; predicted residual " << vars_.predictedResidualVibration << " m (without the bound "
      << vars_.unboundedResidualVibration << " m)";
    context_.logModel(s.str());
  }
}

void ComputedTorqueSlave::doStep(double currentTime, double stepSize) {
  if (const auto index = clock_.due(currentTime)) clock_.commit(*index);
  time_.now = currentTime + stepSize;
}

void ComputedTorqueSlave::reset() {
  vars_ = ComputedTorqueVariables{};
  design_.reset();
  designedFrom_.clear();
  time_ = SlaveTime{};
  startAngle_ = 0.0;
}

void ComputedTorqueSlave::saveState(StateWriter& w) const {
  time_.save(w);
  w.f64(startAngle_);
  w.u64(static_cast<std::uint64_t>(clock_.nextIndex()));
}

void ComputedTorqueSlave::restoreState(StateReader& r) {
  const SlaveTime restored = SlaveTime::read(r);
  const double angle = r.f64();
  const auto next = static_cast<std::int64_t>(r.u64());
  const SlaveTime previous = time_;
  time_.start = restored.start;  // the design aligns the move to this start
  try {
    if (restored.initialized) design();  // the restored parameters' design (may refuse them)
  } catch (...) {
    time_ = previous;
    throw;
  }
  time_ = restored;
  startAngle_ = angle;
  clock_ = model::SampleClock(restored.start, vars_.samplePeriod);
  clock_.restore(next);
}

}  // namespace flexarm::fmu

// GCC 12 at -O2: the same false -Wmaybe-uninitialized in VariableTable's std::visit as in
// fmu/two_link_plant/two_link_plant_slave.cpp, silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "fmu/two_link_computed_torque/two_link_computed_torque_slave.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "model/two_link/arm.hpp"

namespace flexarm::fmu {
namespace {

using V = TwoLinkComputedTorqueVariables;
using Entry = VariableEntry<V>;

// Value references are explicit constants, never registration order.
namespace vr {
constexpr std::uint32_t kDesignPayload = 1, kMoveAngle1 = 2, kMoveAngle2 = 3, kMoveStart = 4, kDuration = 5,
                        kBound1 = 6, kBound2 = 7, kKp1 = 8, kKp2 = 9, kKd1 = 10, kKd2 = 11;
constexpr std::uint32_t kMeasuredAngle1 = 20, kMeasuredAngle2 = 21, kMeasuredVelocity1 = 22,
                        kMeasuredVelocity2 = 23;
constexpr std::uint32_t kTorque1 = 30, kTorque2 = 31, kDesired1 = 32, kDesired2 = 33;
constexpr std::uint32_t kRotation1 = 40, kRotation2 = 41, kBraking1 = 42, kBraking2 = 43, kResidual1 = 44,
                        kResidual2 = 45;
constexpr std::uint32_t kDesignModes = 1;     // Integer
constexpr std::uint32_t kBoundBraking = 1;    // Boolean
}  // namespace vr

const std::vector<std::string> kDesignInputs = {"designPayloadMass", "designModeCount", "moveAngle[1]",
                                                "moveAngle[2]", "moveStart", "uncontrolledDuration",
                                                "vibrationBound[1]", "vibrationBound[2]", "boundBraking"};

const VariableTable<V>& ctTable() {
  static const VariableTable<V> table([] {
    std::vector<Entry> t;
    t.push_back(variable("designPayloadMass", vr::kDesignPayload, &V::designPayloadMass).parameter()
                    .unit("kg", "g").range(0, 1e3)
                    .describe("Payload of the design arm (the TwoLinkArm start values otherwise)"));
    t.push_back(variable("designModeCount", vr::kDesignModes, &V::designModeCount).parameter().range(1, 4)
                    .describe("Modes per link in the residual-vibration prediction"));
    t.push_back(variable("moveAngle[1]", vr::kMoveAngle1, &V::moveAngle1).parameter().unit("rad", "deg")
                    .range(-10, 10).describe("Move of joint 1 from the angle measured at initialisation"));
    t.push_back(variable("moveAngle[2]", vr::kMoveAngle2, &V::moveAngle2).parameter().unit("rad", "deg")
                    .range(-10, 10).describe("Move of joint 2 from the angle measured at initialisation"));
    t.push_back(variable("moveStart", vr::kMoveStart, &V::moveStart).parameter().unit("s").range(0, 999)
                    .describe("Start of both moves"));
    t.push_back(variable("uncontrolledDuration", vr::kDuration, &V::uncontrolledDuration).parameter().unit("s")
                    .range(1e-3, 999)
                    .describe("Duration T of the symmetric move, a = 4 |angle| / T^2 (the seed's 1.18 s)"));
    t.push_back(variable("vibrationBound[1]", vr::kBound1, &V::vibrationBound1).parameter().unit("m", "mm")
                    .range(1e-12, 10).describe("u_1max(l): bound on link 1's residual tip amplitude (seed 002 eq 62)"));
    t.push_back(variable("vibrationBound[2]", vr::kBound2, &V::vibrationBound2).parameter().unit("m", "mm")
                    .range(1e-12, 10).describe("u_2max(l): bound on link 2's residual tip amplitude (seed 002 eq 62)"));
    t.push_back(variable("boundBraking", vr::kBoundBraking, &V::boundBraking).parameter()
                    .describe("Bound the braking (false: the uncontrolled symmetric move)"));
    t.push_back(variable("proportionalGain[1]", vr::kKp1, &V::proportionalGain1).tunableParameter()
                    .unit("N.m/rad").range(0, 1e6).describe("Optional PD feedback on joint 1 (0: open loop)"));
    t.push_back(variable("proportionalGain[2]", vr::kKp2, &V::proportionalGain2).tunableParameter()
                    .unit("N.m/rad").range(0, 1e6).describe("Optional PD feedback on joint 2 (0: open loop)"));
    t.push_back(variable("derivativeGain[1]", vr::kKd1, &V::derivativeGain1).tunableParameter()
                    .unit("N.m.s/rad").range(0, 1e6).describe("Optional PD feedback on joint 1's velocity"));
    t.push_back(variable("derivativeGain[2]", vr::kKd2, &V::derivativeGain2).tunableParameter()
                    .unit("N.m.s/rad").range(0, 1e6).describe("Optional PD feedback on joint 2's velocity"));
    auto input = [&](const char* name, std::uint32_t ref, double V::*m, const char* unit, const char* display,
                     const char* text) {
      t.push_back(variable(name, ref, m).input().unit(unit, display).range(-1e6, 1e6).describe(text));
    };
    input("measuredJointAngle[1]", vr::kMeasuredAngle1, &V::measuredJointAngle1, "rad", "deg", "theta1, from the arm");
    input("measuredJointAngle[2]", vr::kMeasuredAngle2, &V::measuredJointAngle2, "rad", "deg", "theta2, from the arm");
    input("measuredJointVelocity[1]", vr::kMeasuredVelocity1, &V::measuredJointVelocity1, "rad/s", "deg/s",
          "dtheta1/dt, from the arm");
    input("measuredJointVelocity[2]", vr::kMeasuredVelocity2, &V::measuredJointVelocity2, "rad/s", "deg/s",
          "dtheta2/dt, from the arm");
    const std::vector<std::string> feedback = {"measuredJointAngle[1]", "measuredJointAngle[2]",
                                               "measuredJointVelocity[1]", "measuredJointVelocity[2]"};
    t.push_back(variable("torque[1]", vr::kTorque1, &V::torque1).output().unit("N.m").dependsOn(feedback)
                    .describe("tau1 = [D thetaDDot_d + h + c]_1 (seed 002 eq 60) + kp1 e1 + kd1 e1'"));
    t.push_back(variable("torque[2]", vr::kTorque2, &V::torque2).output().unit("N.m").dependsOn(feedback)
                    .describe("tau2 = [D thetaDDot_d + h + c]_2 (seed 002 eq 60) + kp2 e2 + kd2 e2'"));
    t.push_back(variable("desiredJointAngle[1]", vr::kDesired1, &V::desiredJointAngle1).output().unit("rad", "deg")
                    .dependsOn({"measuredJointAngle[1]"}).describe("theta1_d of the planned move"));
    t.push_back(variable("desiredJointAngle[2]", vr::kDesired2, &V::desiredJointAngle2).output().unit("rad", "deg")
                    .dependsOn({"measuredJointAngle[2]"}).describe("theta2_d of the planned move"));
    auto calculated = [&](const char* name, std::uint32_t ref, double V::*m, const char* unit, const char* display,
                          const char* text) {
      t.push_back(variable(name, ref, m).calculatedParameter().unit(unit, display).dependsOn(kDesignInputs)
                      .describe(text));
    };
    calculated("rotationDuration[1]", vr::kRotation1, &V::rotationDuration1, "s", "", "T_a + T_b of joint 1");
    calculated("rotationDuration[2]", vr::kRotation2, &V::rotationDuration2, "s", "", "T_a + T_b of joint 2");
    calculated("brakingAcceleration[1]", vr::kBraking1, &V::brakingAcceleration1, "rad/s2", "",
               "b of joint 1: the largest braking that meets vibrationBound[1]");
    calculated("brakingAcceleration[2]", vr::kBraking2, &V::brakingAcceleration2, "rad/s2", "",
               "b of joint 2: the largest braking that meets vibrationBound[2]");
    calculated("predictedResidualAmplitude[1]", vr::kResidual1, &V::predictedResidualAmplitude1, "m", "mm",
               "Predicted residual tip amplitude of link 1 (undamped design model)");
    calculated("predictedResidualAmplitude[2]", vr::kResidual2, &V::predictedResidualAmplitude2, "m", "mm",
               "Predicted residual tip amplitude of link 2 (undamped design model)");
    return t;
  }());
  return table;
}

const char* kDocumentation = R"(<h2>Model</h2>
<p>Computed-torque control of the two-link arm, seed 002 section 4.2 (eqs 60-62). Each joint follows a
bang-bang acceleration from the angle measured at initialisation: +a for T_a, then -b for T_b, with
<code>a = 4 |moveAngle| / uncontrolledDuration^2</code> left as it is and the braking b &lt;= a the largest that
keeps the residual tip amplitude of its link under <code>vibrationBound</code> (eq 62 at the resonances of the
design arm's flexible subsystems); <code>boundBraking = false</code> gives the uncontrolled symmetric move. The
torques are the rigid inverse dynamics of eq 60, <code>tau = D(theta_d) thetaDDot_d + h + c(theta_d)</code>, gravity
included, evaluated at each communication point and held over the step, plus optional joint PD feedback.
The design arm is the TwoLinkArm FMU's start values with <code>designPayloadMass</code>; docs/two_link.md.</p>)";

}  // namespace

model::two_link::TwoLinkParameters twoLinkDesignParameters(double payloadMass, int modeCount) {
  model::two_link::TwoLinkParameters p;
  p.payloadMass = payloadMass;
  p.modeCount = modeCount;
  return p;
}

const FmuDefinition& twoLinkComputedTorqueFmu() {
  static const FmuDefinition definition(
      [] {
        md::ModelInfo info = projectModelInfo(
            "TwoLinkComputedTorque", "flexarm.TwoLinkComputedTorque",
            "Computed-torque move of the two-link arm with a bounded braking per joint (Morris & Madani 1995)",
            ctTable().declarations());
        info.defaultExperiment.startTime = 0.0;
        info.defaultExperiment.stopTime = 3.0;
        info.defaultExperiment.stepSize = 1e-3;
        return info;
      }(),
      ctTable().declarations(),
      [](const SlaveContext& c) { return std::make_unique<TwoLinkComputedTorqueSlave>(c); }, kDocumentation);
  return definition;
}

TwoLinkComputedTorqueSlave::TwoLinkComputedTorqueSlave(const SlaveContext& context)
    : SlaveWithVariables(ctTable()), context_(context) {}

const control::TwoLinkComputedTorqueDesign& TwoLinkComputedTorqueSlave::design() {
  const std::array<double, 11> key = {vars_.designPayloadMass, static_cast<double>(vars_.designModeCount),
                                      vars_.moveAngle1, vars_.moveAngle2, vars_.moveStart, vars_.uncontrolledDuration,
                                      vars_.vibrationBound1, vars_.vibrationBound2, vars_.boundBraking ? 1.0 : 0.0,
                                      startAngle_(0), startAngle_(1)};
  if (design_ && key == designedFrom_) return *design_;
  const model::two_link::TwoLinkParameters p = twoLinkDesignParameters(vars_.designPayloadMass, vars_.designModeCount);
  const model::two_link::TwoLinkArm arm(p);
  control::TwoLinkComputedTorqueSpecification spec;
  spec.start = startAngle_;
  spec.move << vars_.moveAngle1, vars_.moveAngle2;
  spec.moveStart = vars_.moveStart;
  spec.uncontrolledDuration = vars_.uncontrolledDuration;
  spec.vibrationBound << vars_.vibrationBound1, vars_.vibrationBound2;
  spec.boundBraking = vars_.boundBraking;
  design_ = control::designTwoLinkComputedTorque(arm, spec);
  designParameters_ = p;
  designedFrom_ = key;
  vars_.rotationDuration1 = design_->moves[0].duration();
  vars_.rotationDuration2 = design_->moves[1].duration();
  vars_.brakingAcceleration1 = design_->moves[0].brakingMagnitude;
  vars_.brakingAcceleration2 = design_->moves[1].brakingMagnitude;
  vars_.predictedResidualAmplitude1 = design_->residualAmplitude(0);
  vars_.predictedResidualAmplitude2 = design_->residualAmplitude(1);
  return *design_;
}

void TwoLinkComputedTorqueSlave::publishCommand(double t) {
  const control::TwoLinkComputedTorqueDesign& d = *design_;
  const Eigen::Vector2d desired = d.desiredAngle(t), desiredVelocity = d.desiredVelocity(t);
  const Eigen::Vector2d measured(vars_.measuredJointAngle1, vars_.measuredJointAngle2);
  const Eigen::Vector2d velocity(vars_.measuredJointVelocity1, vars_.measuredJointVelocity2);
  const Eigen::Vector2d kp(vars_.proportionalGain1, vars_.proportionalGain2);
  const Eigen::Vector2d kd(vars_.derivativeGain1, vars_.derivativeGain2);
  const Eigen::Vector2d torque = d.torque(designParameters_, t) + kp.cwiseProduct(desired - measured) +
                                 kd.cwiseProduct(desiredVelocity - velocity);  // eq 60 + PD
  vars_.torque1 = torque(0);
  vars_.torque2 = torque(1);
  vars_.desiredJointAngle1 = desired(0);
  vars_.desiredJointAngle2 = desired(1);
}

void TwoLinkComputedTorqueSlave::updateOutputs() {
  if (!time_.initialized) startAngle_ << vars_.measuredJointAngle1, vars_.measuredJointAngle2;
  design();
  publishCommand(time_.now);
}

void TwoLinkComputedTorqueSlave::exitInitialization() {
  updateOutputs();
  time_.initialized = true;
  if (context_.logModel) {
    std::ostringstream s;
    s << "two-link computed torque: rotations " << vars_.rotationDuration1 << " s and " << vars_.rotationDuration2
      << " s, predicted residual tip amplitudes " << vars_.predictedResidualAmplitude1 << " m and "
      << vars_.predictedResidualAmplitude2 << " m";
    context_.logModel(s.str());
  }
}

void TwoLinkComputedTorqueSlave::doStep(double currentTime, double stepSize) { time_.now = currentTime + stepSize; }

void TwoLinkComputedTorqueSlave::reset() {
  vars_ = TwoLinkComputedTorqueVariables{};
  design_.reset();
  designedFrom_ = {};
  time_ = SlaveTime{};
  startAngle_.setZero();
}

void TwoLinkComputedTorqueSlave::saveState(StateWriter& w) const {
  time_.save(w);
  w.f64(startAngle_(0));
  w.f64(startAngle_(1));
}

void TwoLinkComputedTorqueSlave::restoreState(StateReader& r) {
  const SlaveTime restored = SlaveTime::read(r);
  const double angle1 = r.f64();  // one read per statement: argument order is unspecified
  const double angle2 = r.f64();
  const Eigen::Vector2d angle(angle1, angle2);
  if (!std::isfinite(restored.start) || !std::isfinite(restored.now) || !angle.allFinite())
    throw Error(ErrorCode::Parse, "FMU state: the two-link computed-torque controller's state is not finite");
  const Eigen::Vector2d previous = startAngle_;
  startAngle_ = angle;
  try {
    if (restored.initialized) design();  // the restored parameters' design (may refuse them)
  } catch (...) {
    startAngle_ = previous;
    throw;
  }
  time_ = restored;
  if (time_.initialized) publishCommand(time_.now);
}

}  // namespace flexarm::fmu

#include "fmu/lqr/lqr_slave.hpp"

#include <cmath>
#include <complex>
#include <sstream>

#include "controllers/closed_loop.hpp"

namespace flexarm::fmu {
namespace {

using V = LqrVariables;

namespace vr {
constexpr std::uint32_t kDesignPayload = 1, kDesignHubInertia = 2, kDesignDamping = 3, kSamplePeriod = 4,
                        kHubAngleWeight = 5, kTipDeflectionWeight = 6, kHubVelocityWeight = 7, kTipVelocityWeight = 8,
                        kTorqueWeight = 9, kTorqueLimit = 10, kTorqueNoise = 11, kHubAngleNoise = 12,
                        kHubVelocityNoise = 13, kTipAccelerationNoise = 14;
constexpr std::uint32_t kReference = 20, kMeasuredHubAngle = 21, kMeasuredHubVelocity = 22, kMeasuredTipAcceleration = 23;
constexpr std::uint32_t kTorqueCommand = 30, kEstimatedTipDeflection = 31;
constexpr std::uint32_t kResidual = 40, kObserverResidual = 41, kSpectralRadius = 42, kGain1 = 43;
constexpr std::uint32_t kDesignElements = 1, kFlexibleModes = 2;  // Integer
constexpr std::uint32_t kOneSampleDelay = 1;                     // Boolean
}  // namespace vr

const std::vector<std::string> kDesignInputs = {
    "designPayloadMass", "designHubInertia", "designDampingRatio", "designElementCount", "flexibleModes",
    "samplePeriod", "hubAngleWeight", "tipDeflectionWeight", "hubVelocityWeight", "tipVelocityWeight",
    "torqueWeight", "oneSampleDelay", "torqueDisturbanceNoise", "hubAngleNoise", "hubVelocityNoise",
    "tipAccelerationNoise"};

std::vector<VariableEntry<V>> entries() {
  std::vector<VariableEntry<V>> e = {
      variable("designPayloadMass", vr::kDesignPayload, &V::designPayloadMass).parameter().unit("kg", "g")
          .range(0, 1e3).describe("Payload of the design model (the plant's may differ)"),
      variable("designHubInertia", vr::kDesignHubInertia, &V::designHubInertia).parameter().unit("kg.m2")
          .range(0, 1e3).describe("Hub inertia of the design model"),
      variable("designDampingRatio", vr::kDesignDamping, &V::designDampingRatio).parameter().range(0, 1)
          .describe("Modal damping of the design model's flexible modes"),
      variable("designElementCount", vr::kDesignElements, &V::designElementCount).parameter().range(1, 200)
          .describe("Finite elements of the design model"),
      variable("flexibleModes", vr::kFlexibleModes, &V::flexibleModes).parameter().range(1, 3)
          .describe("Flexible modes kept with the rigid-body mode in the reduced design model"),
      variable("samplePeriod", vr::kSamplePeriod, &V::samplePeriod).parameter().unit("s", "ms").range(1e-6, 1)
          .describe("Sample period of the discrete design and of the controller's updates"),
      variable("hubAngleWeight", vr::kHubAngleWeight, &V::hubAngleWeight).parameter().unit("1/rad2").range(1e-12, 1e15)
          .describe("Weight on the hub-angle error"),
      variable("tipDeflectionWeight", vr::kTipDeflectionWeight, &V::tipDeflectionWeight).parameter().unit("1/m2")
          .range(0, 1e15).describe("Weight mu on the end-point deflection (seed 002 eq 90)"),
      variable("hubVelocityWeight", vr::kHubVelocityWeight, &V::hubVelocityWeight).parameter().unit("s2/rad2")
          .range(0, 1e15).describe("Weight on the hub velocity"),
      variable("tipVelocityWeight", vr::kTipVelocityWeight, &V::tipVelocityWeight).parameter().unit("s2/m2")
          .range(0, 1e15).describe("Weight on the end-point velocity"),
      variable("torqueWeight", vr::kTorqueWeight, &V::torqueWeight).parameter().unit("1/(N.m)2").range(1e-12, 1e15)
          .describe("Weight eta on the torque (seed 002 eq 91)"),
      variable("torqueLimit", vr::kTorqueLimit, &V::torqueLimit).tunableParameter().unit("N.m").range(1e-9, 1e4)
          .describe("The command is limited to +-torqueLimit"),
      variable("oneSampleDelay", vr::kOneSampleDelay, &V::oneSampleDelay).parameter()
          .describe("Design for a one-sample computation delay (set it like the rig adapter's)"),
      variable("torqueDisturbanceNoise", vr::kTorqueNoise, &V::torqueDisturbanceNoise).parameter().unit("N.m")
          .range(1e-12, 1e6).describe("Observer: rms torque disturbance"),
      variable("hubAngleNoise", vr::kHubAngleNoise, &V::hubAngleNoise).parameter().unit("rad").range(1e-12, 1e6)
          .describe("Observer: rms hub-angle measurement noise (encoder quantisation)"),
      variable("hubVelocityNoise", vr::kHubVelocityNoise, &V::hubVelocityNoise).parameter().unit("rad/s")
          .range(1e-12, 1e6).describe("Observer: rms hub-velocity measurement noise"),
      variable("tipAccelerationNoise", vr::kTipAccelerationNoise, &V::tipAccelerationNoise).parameter().unit("m/s2")
          .range(1e-12, 1e6).describe("Observer: rms end-point acceleration measurement noise"),
      variable("referenceAngle", vr::kReference, &V::referenceAngle).input().unit("rad", "deg").range(-1e3, 1e3)
          .describe("Hub angle to move to and hold"),
      variable("measuredHubAngle", vr::kMeasuredHubAngle, &V::measuredHubAngle).input().unit("rad", "deg")
          .range(-1e6, 1e6).describe("Encoder angle, from the rig"),
      variable("measuredHubVelocity", vr::kMeasuredHubVelocity, &V::measuredHubVelocity).input().unit("rad/s", "deg/s")
          .range(-1e6, 1e6).describe("Tachometer velocity, from the rig"),
      variable("measuredTipAcceleration", vr::kMeasuredTipAcceleration, &V::measuredTipAcceleration).input()
          .unit("m/s2").range(-1e9, 1e9).describe("Accelerometer reading, from the rig"),
      variable("torqueCommand", vr::kTorqueCommand, &V::torqueCommand).output().discrete().unit("N.m")
          .dependsOn({"referenceAngle", "measuredHubAngle", "measuredHubVelocity", "measuredTipAcceleration"})
          .describe("u_k = sat(-K (zHat_k|k - z_ref)) at each sampling instant, held in between"),
      variable("estimatedTipDeflection", vr::kEstimatedTipDeflection, &V::estimatedTipDeflection).output().discrete()
          .unit("m", "mm").dependsOn({"measuredHubAngle", "measuredHubVelocity", "measuredTipAcceleration"})
          .describe("The observer's end-point deflection"),
      variable("riccatiResidual", vr::kResidual, &V::riccatiResidual).calculatedParameter().dependsOn(kDesignInputs)
          .describe("Relative residual of the control Riccati equation"),
      variable("observerRiccatiResidual", vr::kObserverResidual, &V::observerRiccatiResidual).calculatedParameter()
          .dependsOn(kDesignInputs).describe("Relative residual of the observer Riccati equation"),
      variable("closedLoopSpectralRadius", vr::kSpectralRadius, &V::closedLoopSpectralRadius).calculatedParameter()
          .dependsOn(kDesignInputs)
          .describe("Largest |eigenvalue| of the sampled loop with the full design arm (< 1: stable)"),
  };
  double V::*gains[8] = {&V::feedbackGain1, &V::feedbackGain2, &V::feedbackGain3, &V::feedbackGain4,
                         &V::feedbackGain5, &V::feedbackGain6, &V::feedbackGain7, &V::feedbackGain8};
  for (std::uint32_t i = 0; i < 8; ++i) {
    e.push_back(variable("feedbackGain[" + std::to_string(i + 1) + "]", vr::kGain1 + i, gains[i])
                    .calculatedParameter()
                    .dependsOn(kDesignInputs)
                    .describe("Entry " + std::to_string(i + 1) +
                              " of K over the modal state [eta_0..eta_m, etaDot_0..etaDot_m] (0 beyond 2(m+1))"));
  }
  return e;
}

const VariableTable<V>& lqrTable() {
  static const VariableTable<V> table(entries());
  return table;
}

const char* kDocumentation = R"(<h2>Model</h2>
<p>Quadratic optimal control of Morris &amp; Madani (1995), seed 002 section 4.3, on the single flexible link of
Mohamed &amp; Tokhi (2001). At initialisation the FMU builds its own arm model (the seed's rig with
<code>designPayloadMass</code>, <code>designHubInertia</code>, <code>designElementCount</code> elements and
<code>designDampingRatio</code>), reduces it to the rigid-body mode and the first <code>flexibleModes</code> modes
(M-normalised modal state z), and minimises</p>
<pre>J = integral (q_theta (theta - theta_ref)^2 + mu w_tip^2 + q_v thetaDot^2 + q_t wDot_tip^2 + eta tau^2) dt</pre>
<p>(eqs 67, 90, 91) for a computer that samples every <code>samplePeriod</code> and holds its torque: the cost is
discretised exactly (Van Loan) and the discrete Riccati equation (the sampled form of eq 89) is solved by an ordered
QZ method; K = (R_d + B_d' X B_d)^-1 (B_d' X A_d + N_d') (the sampled eq 87). A steady-state Kalman observer
(current estimator, from the dual Riccati equation) estimates z from the measured hub angle, hub velocity and
end-point acceleration. At each sampling instant: <code>u = sat(-K (zHat - z_ref))</code>, z_ref being the arm at
rest at the reference angle.</p>
<p>The Riccati residuals and the spectral radius of the sampled loop with the full design arm are calculated
parameters and are logged (category logModel) with the gains and the closed-loop poles.</p>)";

}  // namespace

const FmuDefinition& lqrControllerFmu() {
  static const FmuDefinition definition(
      [] {
        md::ModelInfo info = projectModelInfo("LqrController", "flexarm.LqrController",
                                              "Discrete LQR with a steady-state Kalman observer for the flexible arm "
                                              "(Morris & Madani 1995), designed on its own reduced arm model",
                                              lqrTable().declarations());
        info.defaultExperiment.startTime = 0.0;
        info.defaultExperiment.stopTime = 1.0;
        info.defaultExperiment.stepSize = 1e-3;
        return info;
      }(),
      lqrTable().declarations(), [](const SlaveContext& c) { return std::make_unique<LqrSlave>(c); }, kDocumentation,
      // FMI 3.0: the control computer's sampling instants as a time-based periodic clock.
      md::Fmi3ExportOptions{{{"sampleClock", "samplePeriod",
                              "The control computer's sampling instants t_start + k samplePeriod: the observer "
                              "updates and the command is computed"}}});
  return definition;
}

LqrSlave::LqrSlave(const SlaveContext& context) : SlaveWithVariables(lqrTable()), context_(context) {}

control::Measurement LqrSlave::measurement() const {
  return {vars_.measuredHubAngle, vars_.measuredHubVelocity, vars_.measuredTipAcceleration};
}

control::LqgController& LqrSlave::controller() {
  const std::vector<double> key = {vars_.designPayloadMass, vars_.designHubInertia, vars_.designDampingRatio,
                                   static_cast<double>(vars_.designElementCount), static_cast<double>(vars_.flexibleModes),
                                   vars_.samplePeriod, vars_.hubAngleWeight, vars_.tipDeflectionWeight,
                                   vars_.hubVelocityWeight, vars_.tipVelocityWeight, vars_.torqueWeight,
                                   vars_.oneSampleDelay ? 1.0 : 0.0, vars_.torqueDisturbanceNoise, vars_.hubAngleNoise,
                                   vars_.hubVelocityNoise, vars_.tipAccelerationNoise, vars_.torqueLimit};
  if (controller_ && key == designedFrom_) return *controller_;
  model::ArmParameters p;
  p.payloadMass = vars_.designPayloadMass;
  p.hubInertia = vars_.designHubInertia;
  p.elementCount = vars_.designElementCount;
  if (vars_.designDampingRatio > 0) {
    p.damping = model::DampingModel::Modal;
    p.modalDampingRatio = vars_.designDampingRatio;
  }
  const model::FlexibleArm arm(p);
  control::LqgSettings settings;
  settings.flexibleModes = vars_.flexibleModes;
  settings.weights = {vars_.hubAngleWeight, vars_.tipDeflectionWeight, vars_.hubVelocityWeight,
                      vars_.tipVelocityWeight, vars_.torqueWeight};
  settings.samplePeriod = vars_.samplePeriod;
  settings.oneSampleDelay = vars_.oneSampleDelay;
  settings.noise = {vars_.torqueDisturbanceNoise, vars_.hubAngleNoise, vars_.hubVelocityNoise,
                    vars_.tipAccelerationNoise};
  settings.torqueLimit = vars_.torqueLimit;
  control::LqgController designed = control::designLqgController(arm, settings);
  spectralRadius_ = control::analyseClosedLoop(arm, designed).spectralRadius;
  controller_.emplace(std::move(designed));
  designedFrom_ = key;
  publishDesign();
  return *controller_;
}

void LqrSlave::publishDesign() {
  const auto& lqr = controller_->lqr();
  vars_.riccatiResidual = lqr.riccatiResidual;
  vars_.observerRiccatiResidual = controller_->observer().riccatiResidual;
  vars_.closedLoopSpectralRadius = spectralRadius_;
  double V::*gains[8] = {&V::feedbackGain1, &V::feedbackGain2, &V::feedbackGain3, &V::feedbackGain4,
                         &V::feedbackGain5, &V::feedbackGain6, &V::feedbackGain7, &V::feedbackGain8};
  const auto n = controller_->model().stateSize();
  for (int i = 0; i < 8; ++i) vars_.*gains[i] = i < n ? lqr.gain(i) : 0.0;
}

void LqrSlave::publishCommand() {
  control::LqgController& c = *controller_;
  vars_.torqueCommand = c.command(measurement(), vars_.referenceAngle);
  vars_.estimatedTipDeflection = c.estimatedTipDeflection(measurement());
}

void LqrSlave::updateOutputs() {
  if (!time_.initialized) {
    controller();
    publishDesign();  // a design kept across fmi2Reset is published again
    clock_ = model::SampleClock(time_.start, vars_.samplePeriod);
    controller_->initialise(vars_.measuredHubAngle);
  } else if (vars_.torqueLimit != designedFrom_.back()) {
    controller();  // the tunable torque limit changed: rebuild with it (the design is unchanged)
  }
  if (clock_.due(time_.now)) publishCommand();  // between sampling instants the command holds
}

void LqrSlave::exitInitialization() {
  updateOutputs();
  time_.initialized = true;
  if (!context_.logModel) return;
  const auto& lqr = controller_->lqr();
  std::ostringstream s;
  s << "LQR on " << controller_->model().flexibleModes << " flexible modes at " << vars_.samplePeriod
    << " s: K =";
  for (Eigen::Index i = 0; i < lqr.gain.size(); ++i) s << " " << lqr.gain(i);
  s << "; Riccati residual " << lqr.riccatiResidual << ", observer " << vars_.observerRiccatiResidual
    << "; closed-loop poles (z):";
  for (Eigen::Index i = 0; i < lqr.closedLoopPoles.size(); ++i) s << " " << lqr.closedLoopPoles(i);
  s << "; spectral radius with the full design arm " << vars_.closedLoopSpectralRadius;
  context_.logModel(s.str());
}

void LqrSlave::doStep(double currentTime, double stepSize) {
  if (const auto index = clock_.due(currentTime)) {
    controller_->advance(measurement(), vars_.referenceAngle);
    clock_.commit(*index);
  }
  time_.now = currentTime + stepSize;
}

// The design is a function of the parameters alone, so it is kept: a study that resets the
// instance between cases with the same design parameters does not solve the Riccati equations
// again. What the instance shows and computes is that of a fresh one (initialise() clears the
// controller's state; the design figures are published at initialisation).
void LqrSlave::reset() {
  vars_ = LqrVariables{};
  time_ = SlaveTime{};
}

void LqrSlave::saveState(StateWriter& w) const {
  time_.save(w);
  if (!time_.initialized) return;
  w.u64(static_cast<std::uint64_t>(clock_.nextIndex()));
  const auto& s = controller_->state();
  w.doubles(s.prediction.data(), static_cast<std::size_t>(s.prediction.size()));
  w.f64(s.actingTorque);
  w.f64(s.lastCommand);
}

void LqrSlave::restoreState(StateReader& r) {
  const SlaveTime restored = SlaveTime::read(r);
  if (!restored.initialized) {
    time_ = restored;
    return;
  }
  const auto next = static_cast<std::int64_t>(r.u64());
  control::LqgController& c = controller();  // the design of the restored parameters
  control::LqgController::State s;
  const std::vector<double> prediction = r.doubles(static_cast<std::size_t>(c.model().stateSize()));
  s.prediction = Eigen::Map<const Eigen::VectorXd>(prediction.data(), static_cast<Eigen::Index>(prediction.size()));
  s.actingTorque = r.f64();
  s.lastCommand = r.f64();
  c.restore(s);
  time_ = restored;
  clock_ = model::SampleClock(restored.start, vars_.samplePeriod);
  clock_.restore(next);
}

}  // namespace flexarm::fmu

// GCC 12 at -O2: the same false -Wmaybe-uninitialized in VariableTable's std::visit as in
// fmu/two_link_plant/two_link_plant_slave.cpp, silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "fmu/two_link_lqr/two_link_lqr_slave.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "controllers/sampled_design.hpp"
#include "fmu/two_link_computed_torque/two_link_computed_torque_slave.hpp"
#include "model/two_link/arm.hpp"

namespace flexarm::fmu {
namespace {

using V = TwoLinkLqrVariables;
using Entry = VariableEntry<V>;

namespace vr {
constexpr std::uint32_t kDesignPayload = 1, kMu = 2, kEta = 3, kProcessNoise = 4, kMeasurementNoise = 5;
constexpr std::uint32_t kFeedforward1 = 20, kFeedforward2 = 21, kMeasured1 = 22, kMeasured2 = 23;
constexpr std::uint32_t kTorque1 = 30, kTorque2 = 31, kEstimated1 = 32, kEstimated2 = 33;
constexpr std::uint32_t kDesignModes = 1;  // Integer
}  // namespace vr

const VariableTable<V>& lqrTable() {
  static const VariableTable<V> table([] {
    std::vector<Entry> t;
    t.push_back(variable("designPayloadMass", vr::kDesignPayload, &V::designPayloadMass).parameter()
                    .unit("kg", "g").range(0, 1e3)
                    .describe("Payload of the design arm (the TwoLinkArm start values otherwise)"));
    t.push_back(variable("designModeCount", vr::kDesignModes, &V::designModeCount).parameter().range(1, 4)
                    .describe("Modes per link in each flexible subsystem (seed 002 eqs 52-57)"));
    t.push_back(variable("tipDeflectionWeight", vr::kMu, &V::tipDeflectionWeight).parameter().unit("1/m2")
                    .range(1e-12, 1e14).describe("mu: weight on u_j(l)^2 (seed 002 eq 90; the seed's 2)"));
    t.push_back(variable("torqueWeight", vr::kEta, &V::torqueWeight).parameter().unit("1/(N.m)2")
                    .range(1e-12, 1e14).describe("eta: weight on tau_j^2 (seed 002 eq 91; the seed's sqrt 2)"));
    t.push_back(variable("processNoise", vr::kProcessNoise, &V::processNoise).parameter()
                    .range(1e-12, 1e14).describe("Observer: covariance of a torque-like disturbance, (N m)^2"));
    t.push_back(variable("measurementNoise", vr::kMeasurementNoise, &V::measurementNoise).parameter()
                    .range(1e-20, 1e6).describe("Observer: variance of the tip deflection measurement, m^2"));
    t.push_back(variable("feedforwardTorque[1]", vr::kFeedforward1, &V::feedforwardTorque1).input().unit("N.m")
                    .range(-1e4, 1e4).describe("Joint 1 torque of the rigid motion (the computed-torque FMU's)"));
    t.push_back(variable("feedforwardTorque[2]", vr::kFeedforward2, &V::feedforwardTorque2).input().unit("N.m")
                    .range(-1e4, 1e4).describe("Joint 2 torque of the rigid motion"));
    t.push_back(variable("measuredTipDeflection[1]", vr::kMeasured1, &V::measuredTipDeflection1).input()
                    .unit("m", "mm").range(-100, 100).describe("u_1(l_1), from the arm"));
    t.push_back(variable("measuredTipDeflection[2]", vr::kMeasured2, &V::measuredTipDeflection2).input()
                    .unit("m", "mm").range(-100, 100).describe("u_2(l_2), from the arm"));
    t.push_back(variable("torque[1]", vr::kTorque1, &V::torque1).output().unit("N.m")
                    .dependsOn({"feedforwardTorque[1]"})
                    .describe("feedforwardTorque[1] - K_1 qhat_1 (seed 002 eq 88)"));
    t.push_back(variable("torque[2]", vr::kTorque2, &V::torque2).output().unit("N.m")
                    .dependsOn({"feedforwardTorque[2]"})
                    .describe("feedforwardTorque[2] - K_2 qhat_2 (seed 002 eq 88)"));
    t.push_back(variable("estimatedTipDeflection[1]", vr::kEstimated1, &V::estimatedTipDeflection1).output()
                    .unit("m", "mm").dependsOn({}).describe("C_1 qhat_1: link 1's vibration about its sag at t0"));
    t.push_back(variable("estimatedTipDeflection[2]", vr::kEstimated2, &V::estimatedTipDeflection2).output()
                    .unit("m", "mm").dependsOn({}).describe("C_2 qhat_2: link 2's vibration about its sag at t0"));
    return t;
  }());
  return table;
}

const char* kDocumentation = R"(<h2>Model</h2>
<p>Quadratic optimal control of each link's flexible subsystem of the two-link arm, seed 002 eqs 63-93:
<code>q' = A_j q + B_j tau_j</code>, <code>u_j(l) = C_j q</code> (eqs 52-57), the CARE of eq 93 with the weights
<code>mu</code> on the tip deflection and <code>eta</code> on the torque (the seed's 2 and sqrt 2, in SI),
<code>K_j = B_j' P_j / eta</code> (eq 87). The modal states are not measured: a steady-state Kalman observer from the
tip deflection estimates them, <code>qhat' = A qhat + B (tau - tau_0) + L (y - y_0 - C qhat)</code>, with
<code>tau_0</code> and <code>y_0</code> the torque and deflection when initialisation ends (the arm at rest, held, its
static sag), integrated exactly over each step with its inputs held. The output is
<code>tau_j = feedforwardTorque_j - K_j qhat_j</code> (eq 88) on top of the rigid motion's torque.</p>)";

}  // namespace

LinkObserverStep discretiseLinkObserver(const control::LinkLqrDesign& d, double step) {
  const control::FlexibleSubsystem& s = d.subsystem;
  const Eigen::MatrixXd closed = s.A - s.B * d.gain - d.observerGain * s.C;
  Eigen::MatrixXd inputs(s.A.rows(), 2);
  inputs.col(0) = s.B;
  inputs.col(1) = d.observerGain;
  const control::SampledPlant z = control::discretisePlant(closed, inputs, step);
  return {step, z.A, z.B};
}

const FmuDefinition& twoLinkLqrFmu() {
  static const FmuDefinition definition(
      [] {
        md::ModelInfo info = projectModelInfo(
            "TwoLinkLqr", "flexarm.TwoLinkLqr",
            "Per-link quadratic optimal control of the two-link arm's vibration with an observer (Morris & Madani 1995)",
            lqrTable().declarations());
        info.defaultExperiment.startTime = 0.0;
        info.defaultExperiment.stopTime = 3.0;
        info.defaultExperiment.stepSize = 1e-3;
        return info;
      }(),
      lqrTable().declarations(), [](const SlaveContext& c) { return std::make_unique<TwoLinkLqrSlave>(c); },
      kDocumentation);
  return definition;
}

TwoLinkLqrSlave::TwoLinkLqrSlave(const SlaveContext& context) : SlaveWithVariables(lqrTable()), context_(context) {
  clearEstimates();
}

void TwoLinkLqrSlave::clearEstimates() {
  for (auto& e : estimate_) e = Eigen::VectorXd::Zero(2 * vars_.designModeCount);
}

TwoLinkLqrSlave::DesignKey TwoLinkLqrSlave::designKey() const {
  return {vars_.designPayloadMass, static_cast<double>(vars_.designModeCount), vars_.tipDeflectionWeight,
          vars_.torqueWeight,      vars_.processNoise,                         vars_.measurementNoise};
}

const std::array<control::LinkLqrDesign, 2>& TwoLinkLqrSlave::design() {
  const DesignKey key = designKey();
  if (design_ && key == designedFrom_) return *design_;
  const model::two_link::TwoLinkArm arm(twoLinkDesignParameters(vars_.designPayloadMass, vars_.designModeCount));
  control::TwoLinkLqrWeights w;
  w.tipDeflection = vars_.tipDeflectionWeight;
  w.torque = vars_.torqueWeight;
  w.processNoise = vars_.processNoise;
  w.measurementNoise = vars_.measurementNoise;
  design_ = std::array<control::LinkLqrDesign, 2>{control::designLinkLqr(arm, 1, w), control::designLinkLqr(arm, 2, w)};
  designedFrom_ = key;
  discrete_ = {};
  if (estimate_[0].size() != 2 * vars_.designModeCount) clearEstimates();
  return *design_;
}

void TwoLinkLqrSlave::updateOutputs() {
  const auto& d = design();
  const Eigen::Vector2d ff(vars_.feedforwardTorque1, vars_.feedforwardTorque2);
  Eigen::Vector2d torque, estimated;
  for (int j = 0; j < 2; ++j) {
    const auto i = static_cast<std::size_t>(j);
    // K and C are single rows: their products with qhat are dot products (Eigen evaluates a 1 x n
    // times n x 1 product as this dot, so the values are those of the matrix product, bit for bit).
    torque(j) = ff(j) - d[i].gain.row(0).dot(estimate_[i]);  // eq 88
    estimated(j) = d[i].subsystem.C.row(0).dot(estimate_[i]);
  }
  vars_.torque1 = torque(0);
  vars_.torque2 = torque(1);
  vars_.estimatedTipDeflection1 = estimated(0);
  vars_.estimatedTipDeflection2 = estimated(1);
}

void TwoLinkLqrSlave::exitInitialization() {
  design();
  clearEstimates();
  startTorque_ << vars_.feedforwardTorque1, vars_.feedforwardTorque2;
  startDeflection_ << vars_.measuredTipDeflection1, vars_.measuredTipDeflection2;
  time_.initialized = true;
  updateOutputs();
  if (context_.logModel) {
    std::ostringstream s;
    s << "two-link LQR: first closed-loop poles " << (*design_)[0].closedLoopPoles(0) << " (link 1) and "
      << (*design_)[1].closedLoopPoles(0) << " (link 2) 1/s";
    context_.logModel(s.str());
  }
}

void TwoLinkLqrSlave::doStep(double currentTime, double stepSize) {
  const auto& d = design();
  const Eigen::Vector2d ff(vars_.feedforwardTorque1, vars_.feedforwardTorque2);
  const Eigen::Vector2d y(vars_.measuredTipDeflection1, vars_.measuredTipDeflection2);
  for (std::size_t i = 0; i < 2; ++i) {
    if (!discrete_[i] || discrete_[i]->step != stepSize) discrete_[i] = discretiseLinkObserver(d[i], stepSize);
    const Eigen::Vector2d u(ff(static_cast<Eigen::Index>(i)) - startTorque_(static_cast<Eigen::Index>(i)),
                            y(static_cast<Eigen::Index>(i)) - startDeflection_(static_cast<Eigen::Index>(i)));
    // F qhat, then G u added onto it: the order Eigen gives F qhat + G u, into a vector kept
    // between steps (no allocation once it has its size).
    Eigen::VectorXd& next = next_[i];
    next.resize(estimate_[i].size());
    next.noalias() = discrete_[i]->F * estimate_[i];
    next.noalias() += discrete_[i]->G * u;
    if (!next.allFinite()) throw StepDiscarded("two-link LQR: the observer's estimate is not finite");
  }
  std::swap(estimate_, next_);
  time_.now = currentTime + stepSize;
}

void TwoLinkLqrSlave::reset() {
  vars_ = TwoLinkLqrVariables{};
  design_.reset();
  designedFrom_ = {};
  discrete_ = {};
  time_ = SlaveTime{};
  clearEstimates();
  startTorque_.setZero();
  startDeflection_.setZero();
}

void TwoLinkLqrSlave::saveState(StateWriter& w) const {
  time_.save(w);
  w.u64(static_cast<std::uint64_t>(estimate_[0].size()));
  for (const auto& e : estimate_) w.doubles(e.data(), static_cast<std::size_t>(e.size()));
  for (int j = 0; j < 2; ++j) w.f64(startTorque_(j));
  for (int j = 0; j < 2; ++j) w.f64(startDeflection_(j));
}

void TwoLinkLqrSlave::restoreState(StateReader& r) {
  const SlaveTime restored = SlaveTime::read(r);
  const std::uint64_t size = r.u64();
  // In 64 bits: a forged state may carry any designModeCount, and 2 * INT32_MAX overflows an int.
  const std::int64_t expected = 2 * static_cast<std::int64_t>(vars_.designModeCount);
  if (expected < 0 || size != static_cast<std::uint64_t>(expected))
    throw Error(ErrorCode::Parse, "FMU state: the two-link LQR's estimate does not match designModeCount");
  std::array<Eigen::VectorXd, 2> estimate;
  for (auto& e : estimate) {
    const std::vector<double> v = r.doubles(static_cast<std::size_t>(size));
    e = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  Eigen::Vector2d torque, deflection;
  for (int j = 0; j < 2; ++j) torque(j) = r.f64();
  for (int j = 0; j < 2; ++j) deflection(j) = r.f64();
  if (!std::isfinite(restored.start) || !std::isfinite(restored.now) || !estimate[0].allFinite() ||
      !estimate[1].allFinite() || !torque.allFinite() || !deflection.allFinite())
    throw Error(ErrorCode::Parse, "FMU state: the two-link LQR's state is not finite");
  if (restored.initialized) design();  // the restored parameters' design (may refuse them)
  time_ = restored;
  estimate_ = std::move(estimate);
  startTorque_ = torque;
  startDeflection_ = deflection;
  updateOutputs();
}

}  // namespace flexarm::fmu

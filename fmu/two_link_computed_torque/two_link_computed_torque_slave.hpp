#pragma once
// The computed-torque controller FMU "TwoLinkComputedTorque" for the two-link arm (seed 002
// section 4.2, eqs 60-62): controllers/two_link_computed_torque.* behind the FMI layer.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "controllers/two_link_computed_torque.hpp"
#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"
#include "fmu/slave_time.hpp"
#include "model/two_link/parameters.hpp"

namespace flexarm::fmu {

// Start values: the seed's manoeuvre on the TwoLinkArm FMU's start values (docs/two_link.md).
struct TwoLinkComputedTorqueVariables {
  double designPayloadMass = 0.1;
  std::int32_t designModeCount = 3;
  double moveAngle1 = 0.5235987755982988, moveAngle2 = -0.5235987755982988;  // +30, -30 deg
  double moveStart = 0.1;
  double uncontrolledDuration = 1.18;
  double vibrationBound1 = 24e-3, vibrationBound2 = 8e-3;
  bool boundBraking = true;
  double proportionalGain1 = 0.0, proportionalGain2 = 0.0;  // zero: the seed's open-loop form
  double derivativeGain1 = 0.0, derivativeGain2 = 0.0;
  // Inputs.
  double measuredJointAngle1 = 0.0, measuredJointAngle2 = 0.0;
  double measuredJointVelocity1 = 0.0, measuredJointVelocity2 = 0.0;
  // Outputs.
  double torque1 = 0.0, torque2 = 0.0;
  double desiredJointAngle1 = 0.0, desiredJointAngle2 = 0.0;
  // Calculated parameters.
  double rotationDuration1 = 0.0, rotationDuration2 = 0.0;
  double brakingAcceleration1 = 0.0, brakingAcceleration2 = 0.0;
  double predictedResidualAmplitude1 = 0.0, predictedResidualAmplitude2 = 0.0;
};

// The design arm: model::two_link::TwoLinkParameters' defaults with the design payload and modes.
model::two_link::TwoLinkParameters twoLinkDesignParameters(double payloadMass, int modeCount);

class TwoLinkComputedTorqueSlave final : public SlaveWithVariables<TwoLinkComputedTorqueVariables> {
 public:
  explicit TwoLinkComputedTorqueSlave(const SlaveContext& context);
  void setupExperiment(const ExperimentSetup& setup) override { time_.setup(setup.startTime); }
  void exitInitialization() override;
  void doStep(double currentTime, double stepSize) override;
  void updateOutputs() override;
  void reset() override;
  void saveState(StateWriter& writer) const override;
  void restoreState(StateReader& reader) override;
  bool initialized() const override { return time_.initialized; }

 private:
  const control::TwoLinkComputedTorqueDesign& design();
  void publishCommand(double t);

  SlaveContext context_;
  std::optional<control::TwoLinkComputedTorqueDesign> design_;
  model::two_link::TwoLinkParameters designParameters_;
  // The parameters and start angles the design is made from, compared at every step: a fixed
  // array, so that nothing is allocated per step.
  std::array<double, 11> designedFrom_{};
  SlaveTime time_;
  Eigen::Vector2d startAngle_ = Eigen::Vector2d::Zero();
};

const FmuDefinition& twoLinkComputedTorqueFmu();

}  // namespace flexarm::fmu

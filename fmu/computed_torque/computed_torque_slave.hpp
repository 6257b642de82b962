#pragma once
// The computed-torque controller FMU "ComputedTorqueController" (seed 002 section 4.2, eqs 60-62).
#include <optional>

#include "controllers/computed_torque.hpp"
#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"
#include "fmu/slave_time.hpp"
#include "model/sample_clock.hpp"

namespace flexarm::fmu {

struct ComputedTorqueVariables {
  double designPayloadMass = 0.02;
  double designHubInertia = 5.8598e-4;
  std::int32_t designElementCount = 8;
  std::int32_t designModes = 3;
  double moveAngle = 0.5235987755982988;  // 30 deg
  double moveStart = 0.1;
  double accelerationTorque = 0.3;
  double vibrationBound = 3e-3;
  double samplePeriod = 1e-3;
  double proportionalGain = 0.0;  // zero gains: the seed's open-loop form
  double derivativeGain = 0.0;
  double torqueLimit = 0.3;
  // Inputs.
  double measuredHubAngle = 0.0;
  double measuredHubVelocity = 0.0;
  // Outputs.
  double torqueCommand = 0.0;
  double desiredHubAngle = 0.0;
  // Calculated parameters.
  double brakingTorque = 0.0;
  double accelerationDuration = 0.0;
  double brakingDuration = 0.0;
  double predictedResidualVibration = 0.0;
  double unboundedResidualVibration = 0.0;
};

class ComputedTorqueSlave final : public SlaveWithVariables<ComputedTorqueVariables> {
 public:
  explicit ComputedTorqueSlave(const SlaveContext& context);
  void setupExperiment(const ExperimentSetup& setup) override { time_.setup(setup.startTime); }
  void exitInitialization() override;
  void doStep(double currentTime, double stepSize) override;
  void updateOutputs() override;
  void reset() override;
  void saveState(StateWriter& writer) const override;
  void restoreState(StateReader& reader) override;
  bool initialized() const override { return time_.initialized; }

 private:
  const control::ComputedTorqueDesign& design();
  void publishCommand(double t);

  SlaveContext context_;
  std::optional<control::ComputedTorqueDesign> design_;
  std::vector<double> designedFrom_;
  model::SampleClock clock_;
  SlaveTime time_;
  double startAngle_ = 0.0;
};

const FmuDefinition& computedTorqueControllerFmu();

}  // namespace flexarm::fmu

#pragma once
// The rig adapter FMU "RigAdapter": the Sheffield rig's converters, amplifier, motor and sensors
// (seed 000 section 5.1) between a controller FMU and the arm FMU.
#include <optional>

#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"
#include "fmu/slave_time.hpp"
#include "model/rig_adapter.hpp"

namespace flexarm::fmu {

struct RigAdapterVariables {
  // Parameters (defaults and their reasons: model/rig_devices.hpp, model/rig_adapter.hpp).
  double samplePeriod = 1e-3;
  double computationTime = 1e-4;
  bool oneSampleDelay = false;
  std::int32_t dacBits = 12;
  double dacRange = 10.0;
  double amplifierGain = 1.0;
  double currentLimit = 10.0;
  double torqueConstant = 0.0341;
  std::int32_t encoderPulses = 2048;
  std::int32_t encoderQuadrature = 4;
  double tachometerSensitivity = 1.0;
  double tachometerNoise = 0.005;
  double accelerometerSensitivity = 0.10197;
  double accelerometerNoise = 0.01;
  std::int32_t adcBits = 12;
  double adcRange = 10.0;
  std::int32_t noiseSeed = 1;
  // Inputs.
  double torqueCommand = 0.0;
  double hubAngle = 0.0;
  double hubVelocity = 0.0;
  double tipAcceleration = 0.0;
  // Outputs.
  double torque = 0.0;
  double motorCurrent = 0.0;
  double measuredHubAngle = 0.0;
  double measuredHubVelocity = 0.0;
  double measuredTipAcceleration = 0.0;
  std::int32_t encoderCount = 0;
  bool saturated = false;
  // Calculated parameters.
  double encoderResolution = 0.0;
  double torqueResolution = 0.0;
  double maximumTorque = 0.0;
};

class RigAdapterSlave final : public SlaveWithVariables<RigAdapterVariables> {
 public:
  explicit RigAdapterSlave(const SlaveContext& context);
  void setupExperiment(const ExperimentSetup& setup) override { time_.setup(setup.startTime); }
  void exitInitialization() override;
  void doStep(double currentTime, double stepSize) override;
  void updateOutputs() override;
  void reset() override;
  void saveState(StateWriter& writer) const override;
  void restoreState(StateReader& reader) override;
  bool initialized() const override { return time_.initialized; }

 private:
  model::RigConfiguration configuration() const;
  model::RigInputs inputs() const;
  model::RigAdapter& adapter();  // built from the current parameters while initialising
  void publish();

  SlaveContext context_;
  std::optional<model::RigAdapter> adapter_;
  model::RigConfiguration builtFrom_;
  SlaveTime time_;
};

const FmuDefinition& rigAdapterFmu();

}  // namespace flexarm::fmu

#pragma once
// The plant FMU "FlexibleArm": the n-element flexible arm of seed 000 behind the FMI layer.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"
#include "model/arm_integrator.hpp"
#include "model/flexible_arm.hpp"

namespace flexarm::fmu {

// Every FMI variable of the plant; the default member values are the start values.
struct PlantVariables {
  // Parameters (fixed): the rig of seed 000 section 4 with a 20 g payload.
  double payloadMass = 0.02;
  double hubInertia = 5.8598e-4;
  double payloadRotaryInertia = 0.0;
  double hubRadius = 0.0;  // off: the seed's root on the motor axis (docs/rig_gap.md)
  double length = 0.9;
  double width = 19.008e-3;
  double thickness = 3.2004e-3;
  double youngsModulus = 71e9;
  double density = 2710.0;
  std::int32_t elementCount = 8;
  std::int32_t dampingModel = 1;  // 1 none, 2 rayleigh, 3 modal
  double rayleighMassCoefficient = 0.0;
  double rayleighStiffnessCoefficient = 0.0;
  double modalDampingRatio = 0.0;
  double hubViscousFriction = 0.0;
  double hubCoulombFriction = 0.0;
  double coulombVelocityScale = 1e-3;
  std::int32_t stepper = 1;  // 1 exact, 2 cvode
  double relativeTolerance = 1e-8;
  double absoluteTolerance = 1e-10;
  std::int32_t maxSolverSteps = 500000;
  double initialHubAngle = 0.0;
  // Input.
  double torque = 0.0;
  // Outputs.
  double hubAngle = 0.0;
  double hubVelocity = 0.0;
  double tipDisplacement = 0.0;
  double tipDeflection = 0.0;
  double tipVelocity = 0.0;
  double tipAcceleration = 0.0;
  double kineticEnergy = 0.0;
  double potentialEnergy = 0.0;
  // Calculated parameters.
  double totalHubAxisInertia = 0.0;
  double flexibleFrequency1 = 0.0;
  double flexibleFrequency2 = 0.0;
  double flexibleFrequency3 = 0.0;
};

class PlantSlave final : public SlaveWithVariables<PlantVariables> {
 public:
  explicit PlantSlave(const SlaveContext& context);

  void setupExperiment(const ExperimentSetup& setup) override;
  void exitInitialization() override;
  void doStep(double currentTime, double stepSize) override;
  void updateOutputs() override;
  void reset() override;
  void saveState(StateWriter& writer) const override;
  void restoreState(StateReader& reader) override;
  bool initialized() const override { return initialized_; }
  // The energies are computed when read (they cost O(n^2) with the CVODE stepper).
  double getReal(std::size_t index) const override;
  double partialDerivative(std::size_t unknownIndex, std::size_t knownIndex) const override;
  double outputDerivative(std::size_t outputIndex, int order) const override;

 private:
  struct Model {
    model::ArmParameters parameters;
    std::unique_ptr<model::FlexibleArm> arm;     // on the heap: the integrator refers to it
    std::unique_ptr<model::ArmIntegrator> integrator;  // built at the end of initialisation
  };
  model::ArmParameters armParameters() const;
  model::CvodeOptions cvodeOptions() const;
  // The model for the current parameters, rebuilt only when they changed.
  Model& modelForCurrentParameters(bool withIntegrator);
  Eigen::VectorXd initialState(const model::FlexibleArm& arm) const;
  void publishOutputs();
  void publishCalculatedParameters();

  SlaveContext context_;
  std::optional<double> setupTolerance_;
  std::optional<Model> model_;
  bool initialized_ = false;
  std::size_t kineticEnergyIndex_ = 0, potentialEnergyIndex_ = 0;
  mutable std::optional<std::pair<double, double>> energies_;  // kinetic, potential; reset by a step
};

const FmuDefinition& flexibleArmFmu();

}  // namespace flexarm::fmu

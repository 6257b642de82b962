#pragma once
// The plant FMU "TwoLinkArm": the two-flexible-link arm of seed 002 in the vertical plane
// (model/two_link/) behind the FMI layer.
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/stepper.hpp"

namespace flexarm::fmu {

// Every FMI variable of the two-link plant; the default member values are the start values
// (those of model::two_link::TwoLinkParameters, docs/two_link.md).
struct TwoLinkPlantVariables {
  // Parameters (fixed).
  double link1Length = 0.5, link1Width = 40e-3, link1Thickness = 4e-3, link1YoungsModulus = model::two_link::kSeedLink1YoungsModulus,
         link1Density = 2700.0, link1ShearModulus = 26e9, link1Damping = model::two_link::kSeedLink1Damping;
  double link2Length = 0.5, link2Width = 40e-3, link2Thickness = 4e-3, link2YoungsModulus = model::two_link::kSeedLink2YoungsModulus,
         link2Density = 2700.0, link2ShearModulus = 26e9, link2Damping = model::two_link::kSeedLink2Damping;
  double hub1Inertia = 0.02, actuatorMass = 0.4, actuatorInertia = 2.5e-4, hub2Inertia = 5e-3;
  double payloadMass = 0.1, payloadInertia = 0.0, gravity = 9.81;
  std::int32_t modeCount = 3;
  std::int32_t formulation = 2;  // 1 decoupled (seed eqs 52-59), 2 coupled
  std::int32_t tipLoad = 2;      // 1 point mass (seed eq 42), 2 rigid body (TwoLinkParameters::tipLoad)
  bool shearCorrection = false;
  double relativeTolerance = 1e-8, absoluteTolerance = 1e-10;
  std::int32_t maxSolverSteps = 500000;
  std::int32_t solver = 1;  // 1 exponential (exprb43 about the nearest grid pose), 2 CVODE
  double initialJointAngle1 = 0.0, initialJointAngle2 = 0.0;
  // Inputs.
  double torque1 = 0.0, torque2 = 0.0;
  // Outputs.
  double jointAngle1 = 0.0, jointAngle2 = 0.0, jointVelocity1 = 0.0, jointVelocity2 = 0.0;
  double tipDeflection1 = 0.0, tipDeflection2 = 0.0, tipSlope1 = 0.0, tipSlope2 = 0.0;
  double endEffectorX = 0.0, endEffectorY = 0.0;
  double kineticEnergy = 0.0, gravityEnergy = 0.0, elasticEnergy = 0.0;
  // Calculated parameters.
  double link1Frequency1 = 0.0, link1Frequency2 = 0.0, link1Frequency3 = 0.0;
  double link2Frequency1 = 0.0, link2Frequency2 = 0.0, link2Frequency3 = 0.0;
  double link1StaticTipDeflection = 0.0, link2StaticTipDeflection = 0.0;
  double holdingTorque1 = 0.0, holdingTorque2 = 0.0;
};

class TwoLinkPlantSlave final : public SlaveWithVariables<TwoLinkPlantVariables> {
 public:
  explicit TwoLinkPlantSlave(const SlaveContext& context);

  void setupExperiment(const ExperimentSetup& setup) override;
  void exitInitialization() override;
  void doStep(double currentTime, double stepSize) override;
  void updateOutputs() override;
  void reset() override;
  double getReal(std::size_t index) const override;
  void saveState(StateWriter& writer) const override;
  void restoreState(StateReader& reader) override;
  bool initialized() const override { return initialized_; }

 private:
  struct Model {
    model::two_link::TwoLinkParameters parameters;
    model::CvodeOptions options;
    std::int32_t solver = 0;
    std::unique_ptr<model::two_link::TwoLinkArm> arm;  // on the heap: the stepper refers to it
    std::unique_ptr<model::two_link::TwoLinkStepper> stepper;
  };
  model::two_link::TwoLinkParameters armParameters() const;
  model::CvodeOptions cvodeOptions() const;
  Model& modelForCurrentParameters();  // rebuilt only when the parameters changed
  void publishOutputs();
  void publishCalculatedParameters();

  SlaveContext context_;
  std::optional<double> setupTolerance_;
  std::optional<Model> model_;
  Eigen::VectorXd state_;  // the arm's state (model/two_link/arm.hpp), once initialised
  bool initialized_ = false;
  // The kinetic and gravity energies are computed when read (in the coupled formulation as dear as
  // a right-hand side): a pure function of the state, so when they are computed changes nothing.
  std::size_t kineticEnergyIndex_ = 0, gravityEnergyIndex_ = 0;
  mutable std::optional<std::pair<double, double>> energies_;  // reset when the outputs are published
  const Eigen::VectorXd& observedState(Eigen::VectorXd& rest) const;
};

const FmuDefinition& twoLinkArmFmu();

}  // namespace flexarm::fmu

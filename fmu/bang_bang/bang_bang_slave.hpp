#pragma once
// The torque source FMU "BangBangTorque": u(t) = r u_s(t-a) - 2 r u_s(t-b) + r u_s(t-c), seed 000 eq 17.
#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"
#include "model/bang_bang_torque.hpp"

namespace flexarm::fmu {

struct BangBangVariables {
  double amplitude = 0.3;          // r
  double accelerationStart = 0.2;  // a
  double switchTime = 0.5;         // b
  double stopTime = 0.8;           // c
  double torque = 0.0;             // output
};

class BangBangSlave final : public SlaveWithVariables<BangBangVariables> {
 public:
  explicit BangBangSlave(const SlaveContext&);
  void setupExperiment(const ExperimentSetup& setup) override { time_ = setup.startTime; }
  void exitInitialization() override;
  void doStep(double currentTime, double stepSize) override;
  void updateOutputs() override;
  void reset() override;
  void saveState(StateWriter& writer) const override { writer.f64(time_); }
  void restoreState(StateReader& reader) override { time_ = reader.f64(); }
  // The torque is a function of time and the parameters: there is nothing to build.
  bool initialized() const override { return true; }

 private:
  model::BangBangTorque profile() const;
  double time_ = 0.0;
};

const FmuDefinition& bangBangTorqueFmu();

}  // namespace flexarm::fmu

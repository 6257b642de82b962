#pragma once
// The seam between one FMU's model code and the generic FMI layer. A Slave knows
// nothing of the C ABI: it offers set-up, initialisation, doStep(t, h), reset, its state as bytes,
// and its variables by table index. Model errors are thrown as flexarm::Error; a step that cannot
// be completed but may be retried with a smaller step throws StepDiscarded.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fmu/state_archive.hpp"
#include "fmu/variable_table.hpp"
#include "common/error.hpp"

namespace flexarm::fmu {

class StepDiscarded : public Error {
 public:
  explicit StepDiscarded(const std::string& message) : Error(ErrorCode::SolverFailure, message) {}
};

// What a slave may use of its instance: a log sink for model information (category logModel).
struct SlaveContext {
  std::function<void(const std::string&)> logModel;
  std::string instanceName;
  std::string resourceLocation;
};

struct ExperimentSetup {
  double startTime = 0.0;
  std::optional<double> stopTime;
  std::optional<double> tolerance;
};

class Slave {
 public:
  virtual ~Slave() = default;

  // Variables by table index (the generic layer maps value references to indices).
  virtual double getReal(std::size_t index) const = 0;
  virtual std::int32_t getInteger(std::size_t index) const = 0;
  virtual bool getBoolean(std::size_t index) const = 0;
  virtual const std::string& getString(std::size_t index) const = 0;
  virtual void setReal(std::size_t index, double value) = 0;
  virtual void setInteger(std::size_t index, std::int32_t value) = 0;
  virtual void setBoolean(std::size_t index, bool value) = 0;
  virtual void setString(std::size_t index, const std::string& value) = 0;

  virtual void setupExperiment(const ExperimentSetup&) {}
  // Builds the model from the parameters; throws naming the parameter when they are invalid.
  virtual void exitInitialization() = 0;
  // Advances from t to t + h. Inputs hold their values over the step. The instance has called
  // updateOutputs() for t with these inputs just before; it calls it again for t + h before
  // anything is read, so doStep need not compute outputs.
  virtual void doStep(double currentTime, double stepSize) = 0;
  // Computes the outputs and calculated parameters of the current time from the state, the inputs
  // and the parameters. The instance calls it before any value is read and before every step,
  // whenever something changed since the last call: a step then sees the same outputs whether or
  // not the importer read them first. It must depend on nothing else (calling it once or several
  // times with the same values gives the same outputs and the same state).
  virtual void updateOutputs() = 0;
  // Back to the freshly instantiated state: start values, no model.
  virtual void reset() = 0;
  // The slave's internal state beyond the variable values (model state vector, random generator).
  virtual void saveState(StateWriter& writer) const = 0;
  // Restores what saveState wrote, atomically: on a throw the slave is unchanged.
  virtual void restoreState(StateReader& reader) = 0;
  // Whether the slave holds what exitInitialization builds (its model, design or converters), so
  // that doStep can run. The instance refuses a restored FMU state whose calling state is after
  // initialisation while the slave's part is from before it (forged or corrupted bytes).
  virtual bool initialized() const = 0;
  // d(unknown)/d(known) at the current point, by table index; throws Unsupported when the slave
  // cannot give it (and its FMU then declares providesDirectionalDerivative = false).
  virtual double partialDerivative(std::size_t unknownIndex, std::size_t knownIndex) const {
    (void)unknownIndex;
    (void)knownIndex;
    throw Error(ErrorCode::Unsupported, "directional derivatives are not provided by this FMU");
  }
  // d^order(output)/dt^order at the current communication point with the inputs held over the
  // step, by table index (fmi3GetOutputDerivatives); throws Unsupported when the slave cannot give
  // it (and its FMU then declares maxOutputDerivativeOrder = 0). Called after updateOutputs().
  virtual double outputDerivative(std::size_t outputIndex, int order) const {
    (void)outputIndex;
    (void)order;
    throw Error(ErrorCode::Unsupported, "output derivatives are not provided by this FMU");
  }
};

// The variable access of a Slave, written once over a plain variables struct and its table.
template <class Vars>
class SlaveWithVariables : public Slave {
 public:
  explicit SlaveWithVariables(const VariableTable<Vars>& table) : table_(table) {}

  double getReal(std::size_t i) const override { return vars_.*std::get<double Vars::*>(table_.member(i)); }
  std::int32_t getInteger(std::size_t i) const override {
    return vars_.*std::get<std::int32_t Vars::*>(table_.member(i));
  }
  bool getBoolean(std::size_t i) const override { return vars_.*std::get<bool Vars::*>(table_.member(i)); }
  const std::string& getString(std::size_t i) const override {
    return vars_.*std::get<std::string Vars::*>(table_.member(i));
  }
  void setReal(std::size_t i, double v) override { vars_.*std::get<double Vars::*>(table_.member(i)) = v; }
  void setInteger(std::size_t i, std::int32_t v) override {
    vars_.*std::get<std::int32_t Vars::*>(table_.member(i)) = v;
  }
  void setBoolean(std::size_t i, bool v) override { vars_.*std::get<bool Vars::*>(table_.member(i)) = v; }
  void setString(std::size_t i, const std::string& v) override {
    vars_.*std::get<std::string Vars::*>(table_.member(i)) = v;
  }

 protected:
  Vars vars_{};
  const VariableTable<Vars>& table_;
};

}  // namespace flexarm::fmu

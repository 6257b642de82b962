#pragma once
// The one co-simulation instance the master's algorithms use, whatever the FMU's FMI version:
// an Fmi2Instance, or an Fmi3CoSimulation over the FMU's scalar view. Values are read and written
// by the valueReferences of FmuPackage::description() (for FMI 3.0, the view's handles), the
// calls follow the FMI 2.0 shape (setupExperiment, enterInitializationMode, ...), and each
// version's differences stay behind it: FMI 2.0 calls pass through unchanged, so an FMI 2.0 run
// makes exactly the calls it made before.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "tools/importer/fmi2_instance.hpp"
#include "tools/importer/fmi3_cosimulation.hpp"

namespace flexarm::importer {

class FmuInstance {
 public:
  explicit FmuInstance(Fmi2Instance instance) : impl_(std::move(instance)) {}
  explicit FmuInstance(Fmi3CoSimulation instance) : impl_(std::move(instance)) {}

  int fmiVersion() const noexcept { return impl_.index() == 0 ? 2 : 3; }
  const std::string& name() const;
  std::string lastLogLine() const;
  // "fmi2Discard" or "fmi3Discard": a status named in this FMU's version.
  std::string statusName(fmi2Status status) const;

  void setupExperiment(std::optional<double> tolerance, double startTime, std::optional<double> stopTime);
  void enterInitializationMode();
  void exitInitializationMode();
  StepResult doStep(double currentCommunicationPoint, double communicationStepSize);
  // After a Discarded step: whether the FMU asked to end the simulation there (FMI 2.0:
  // fmi2GetBooleanStatus(fmi2Terminated); an FMI 3.0 discard never does).
  bool terminatedAfterDiscard();
  // After a completed step: whether the FMU asked to end the simulation after it (FMI 3.0
  // terminateSimulation; never for FMI 2.0, whose FMUs ask by discarding).
  bool endsSimulation() const;
  void terminate();
  void reset();

  // The master's per-step batches: inline, so that an FMI 2.0 call costs one branch more than a
  // direct Fmi2Instance call.
  void getReal(std::span<const std::uint32_t> references, std::span<double> values) {
    if (Fmi2Instance* i = fmi2()) {
      i->getReal(references, values);
    } else {
      std::get<Fmi3CoSimulation>(impl_).getReal(references, values);
    }
  }
  void getInteger(std::span<const std::uint32_t> references, std::span<int> values);
  std::vector<bool> getBoolean(std::span<const std::uint32_t> references);
  std::vector<std::string> getString(std::span<const std::uint32_t> references);
  double getReal(std::uint32_t reference);
  int getInteger(std::uint32_t reference);
  bool getBoolean(std::uint32_t reference);
  std::string getString(std::uint32_t reference);

  void setReal(std::span<const std::uint32_t> references, std::span<const double> values) {
    if (Fmi2Instance* i = fmi2()) {
      i->setReal(references, values);
    } else {
      std::get<Fmi3CoSimulation>(impl_).setReal(references, values);
    }
  }
  void setInteger(std::span<const std::uint32_t> references, std::span<const int> values);
  void setBoolean(std::span<const std::uint32_t> references, std::span<const bool> values);
  void setString(std::span<const std::uint32_t> references, std::span<const std::string> values);
  void setReal(std::uint32_t reference, double value);
  void setInteger(std::uint32_t reference, int value);
  void setBoolean(std::uint32_t reference, bool value);
  void setString(std::uint32_t reference, const std::string& value);

  // The FMI 2.0 instance itself, or nullptr for an FMI 3.0 FMU (for tests of FMI 2.0 specifics).
  Fmi2Instance* fmi2() noexcept { return std::get_if<Fmi2Instance>(&impl_); }

 private:
  std::variant<Fmi2Instance, Fmi3CoSimulation> impl_;
};

}  // namespace flexarm::importer

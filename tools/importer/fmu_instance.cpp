#include "tools/importer/fmu_instance.hpp"

#include "tools/importer/fmi2_status.hpp"

namespace flexarm::importer {

const std::string& FmuInstance::name() const {
  return std::visit([](const auto& i) -> const std::string& { return i.name(); }, impl_);
}

std::string FmuInstance::lastLogLine() const {
  return std::visit([](const auto& i) { return i.lastLogLine(); }, impl_);
}

std::string FmuInstance::statusName(fmi2Status status) const {
  return fmiVersion() == 2 ? importer::statusName(status) : importer::statusName(static_cast<fmi3Status>(status));
}

void FmuInstance::setupExperiment(std::optional<double> tolerance, double startTime, std::optional<double> stopTime) {
  std::visit([&](auto& i) { i.setupExperiment(tolerance, startTime, stopTime); }, impl_);
}

void FmuInstance::enterInitializationMode() {
  std::visit([](auto& i) { i.enterInitializationMode(); }, impl_);
}

void FmuInstance::exitInitializationMode() {
  std::visit([](auto& i) { i.exitInitializationMode(); }, impl_);
}

StepResult FmuInstance::doStep(double currentCommunicationPoint, double communicationStepSize) {
  return std::visit([&](auto& i) { return i.doStep(currentCommunicationPoint, communicationStepSize); }, impl_);
}

bool FmuInstance::terminatedAfterDiscard() {
  if (Fmi2Instance* i = fmi2()) return i->getBooleanStatus(fmi2Terminated).value_or(false);
  return false;
}

bool FmuInstance::endsSimulation() const {
  if (const auto* i = std::get_if<Fmi3CoSimulation>(&impl_)) return i->endsSimulation();
  return false;
}

void FmuInstance::terminate() {
  std::visit([](auto& i) { i.terminate(); }, impl_);
}

void FmuInstance::reset() {
  std::visit([](auto& i) { i.reset(); }, impl_);
}

void FmuInstance::getInteger(std::span<const std::uint32_t> references, std::span<int> values) {
  std::visit([&](auto& i) { i.getInteger(references, values); }, impl_);
}

std::vector<bool> FmuInstance::getBoolean(std::span<const std::uint32_t> references) {
  return std::visit([&](auto& i) { return i.getBoolean(references); }, impl_);
}

std::vector<std::string> FmuInstance::getString(std::span<const std::uint32_t> references) {
  return std::visit([&](auto& i) { return i.getString(references); }, impl_);
}

double FmuInstance::getReal(std::uint32_t reference) {
  double value = 0.0;
  getReal(std::span(&reference, 1), std::span(&value, 1));
  return value;
}

int FmuInstance::getInteger(std::uint32_t reference) {
  int value = 0;
  getInteger(std::span(&reference, 1), std::span(&value, 1));
  return value;
}

bool FmuInstance::getBoolean(std::uint32_t reference) { return getBoolean(std::span(&reference, 1)).front(); }

std::string FmuInstance::getString(std::uint32_t reference) { return getString(std::span(&reference, 1)).front(); }

void FmuInstance::setInteger(std::span<const std::uint32_t> references, std::span<const int> values) {
  std::visit([&](auto& i) { i.setInteger(references, values); }, impl_);
}

void FmuInstance::setBoolean(std::span<const std::uint32_t> references, std::span<const bool> values) {
  std::visit([&](auto& i) { i.setBoolean(references, values); }, impl_);
}

void FmuInstance::setString(std::span<const std::uint32_t> references, std::span<const std::string> values) {
  std::visit([&](auto& i) { i.setString(references, values); }, impl_);
}

void FmuInstance::setReal(std::uint32_t reference, double value) { setReal(std::span(&reference, 1), std::span(&value, 1)); }
void FmuInstance::setInteger(std::uint32_t reference, int value) {
  setInteger(std::span(&reference, 1), std::span(&value, 1));
}
void FmuInstance::setBoolean(std::uint32_t reference, bool value) {
  setBoolean(std::span(&reference, 1), std::span(&value, 1));
}
void FmuInstance::setString(std::uint32_t reference, const std::string& value) {
  setString(std::span(&reference, 1), std::span(&value, 1));
}

}  // namespace flexarm::importer

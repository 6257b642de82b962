#pragma once
// Shared pieces of the robustness tests: the project's FMUs, a checking logger for raw C-ABI
// calls, a reference run of an FMU through its raw function table (to compare a fresh instance
// after a stress sequence with a clean run, bit for bit) and the process's resident memory.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "modelDescription/model_description.hpp"
#include "tools/importer/fmu_package.hpp"

namespace flexarm::robustness {

// Every FMU of the project (fmu/). TwoLinkArm's steps are the dearest (a cold CVODE start per
// step, model/two_link/cvode_stepper.cpp), so the memory test gives it fewer cycles and a measure
// exact enough for them (instance_cycles_memory_test.cpp).
inline const std::vector<std::string>& projectFmuIds() {
  static const std::vector<std::string> ids{"FlexibleArm", "TwoLinkArm", "BangBangTorque", "RigAdapter", "LqrController",
                                            "ComputedTorqueController", "TwoLinkComputedTorque", "TwoLinkLqr"};
  return ids;
}

// A count of a robustness test: the environment's `variable` when set (the soak, tools/setup.sh
// --soak, runs the tests longer this way), otherwise `fallback`. A value that is not a whole number
// from `least` to `most` throws, naming the variable and the range.
inline long countFromEnvironment(const char* variable, long fallback, long least, long most) {
  const char* text = std::getenv(variable);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || errno != 0 || value < least || value > most)
    throw std::invalid_argument(std::string(variable) + "='" + text + "': a whole number from " + std::to_string(least) +
                                " to " + std::to_string(most) + " is allowed");
  return value;
}

// For INSTANTIATE_TEST_SUITE_P over projectFmuIds(): the test is named after the FMU.
inline std::string fmuTestName(const ::testing::TestParamInfo<std::string>& parameter) { return parameter.param; }

inline std::filesystem::path projectFmuFile(const std::string& modelIdentifier) {
  return std::filesystem::path(FLEXARM_FMU_OUTPUT_DIR) / (modelIdentifier + ".fmu");
}

// The componentEnvironment of one raw instance: the logger checks every message against the
// rules of FMI 2.0 section 2.1.5 and counts what it saw.
struct CheckingLog {
  static constexpr std::uint64_t kMagic = 0x524f42555354454eull;  // guards "componentEnvironment passed back"
  std::uint64_t magic = kMagic;
  std::set<std::string> declaredCategories;
  std::string instanceName;
  std::size_t messages = 0;
  std::size_t nullCategories = 0;
  std::size_t undeclaredCategories = 0;
  std::size_t invalidStatuses = 0;
  std::size_t wrongInstanceNames = 0;
  std::size_t nullMessages = 0;
  std::string firstProblem;
  std::string lastMessage;

  void problem(const std::string& what) {
    if (firstProblem.empty()) firstProblem = what;
  }
};

// Messages whose componentEnvironment is not one of ours (NULL or anything else): counted here,
// since there is no log to count them in.
inline std::size_t& foreignEnvironmentMessages() {
  static std::size_t count = 0;
  return count;
}

inline void checkingLogger(fmi2ComponentEnvironment environment, fmi2String instanceName, fmi2Status status,
                           fmi2String category, fmi2String message, ...) {
  auto* log = static_cast<CheckingLog*>(environment);
  if (log == nullptr || log->magic != CheckingLog::kMagic) {
    ++foreignEnvironmentMessages();
    return;
  }
  ++log->messages;
  if (category == nullptr) {
    ++log->nullCategories;
    log->problem("NULL category");
  } else if (log->declaredCategories.count(category) == 0) {
    ++log->undeclaredCategories;
    log->problem(std::string("undeclared category '") + category + "'");
  }
  if (static_cast<int>(status) < fmi2OK || static_cast<int>(status) > fmi2Pending) {
    ++log->invalidStatuses;
    log->problem("invalid status " + std::to_string(static_cast<int>(status)));
  }
  if (instanceName == nullptr || log->instanceName != instanceName) {
    ++log->wrongInstanceNames;
    log->problem("instance name not passed back");
  }
  if (message == nullptr) {
    ++log->nullMessages;
    log->problem("NULL message");
    return;
  }
  char buffer[1024];
  va_list arguments;
  va_start(arguments, message);
  std::vsnprintf(buffer, sizeof buffer, message, arguments);
  va_end(arguments);
  log->lastMessage = buffer;
}

inline std::set<std::string> declaredCategories(const md::ModelDescription& description) {
  std::set<std::string> names;
  for (const auto& c : description.logCategories) names.insert(c.name);
  return names;
}

inline bool isValidStatus(fmi2Status status) {
  return static_cast<int>(status) >= fmi2OK && static_cast<int>(status) <= fmi2Pending;
}

// A deterministic input for every Real input of an FMU at step k: inside the declared range, small
// enough for every model, different per input and per step.
inline double referenceInput(const md::ScalarVariable& v, long k) {
  double value = 0.01 * static_cast<double>((v.valueReference % 7) + 1) * (1.0 + 0.5 * static_cast<double>(k % 5));
  if (v.min) value = std::max(value, *v.min);
  if (v.max) value = std::min(value, *v.max);
  return value;
}

// The reference case: a fresh instance with its start values, setup at 0 (stop 10 s), every Real
// input driven by referenceInput, `steps` steps of 1 ms, every Real output and calculated
// parameter read after each step. Throws when any call fails, so that a wrong status cannot pass
// as a result.
inline std::vector<double> runReferenceCase(const importer::FmuPackage& package, const std::string& instanceName,
                                            long steps = 200) {
  const importer::Fmi2Functions& f = package.binary()->functions();
  const md::ModelDescription& d = package.description();
  CheckingLog log;
  log.declaredCategories = declaredCategories(d);
  log.instanceName = instanceName;
  fmi2CallbackFunctions callbacks{};
  callbacks.logger = checkingLogger;
  callbacks.componentEnvironment = &log;
  fmi2Component c = f.instantiate(instanceName.c_str(), fmi2CoSimulation, d.guid.c_str(),
                                  package.resourceUri().c_str(), &callbacks, fmi2False, fmi2False);
  if (c == nullptr) throw std::runtime_error("reference case: fmi2Instantiate returned NULL");
  std::vector<fmi2ValueReference> inputs, outputs;
  std::vector<const md::ScalarVariable*> inputVariables;
  for (const auto& v : d.modelVariables) {
    if (v.type != md::VariableType::Real) continue;
    if (v.causality == md::Causality::Input) {
      inputs.push_back(v.valueReference);
      inputVariables.push_back(&v);
    }
    if (v.causality == md::Causality::Output || v.causality == md::Causality::CalculatedParameter)
      outputs.push_back(v.valueReference);
  }
  auto require = [&](fmi2Status s, const char* what) {
    if (s != fmi2OK) {
      f.freeInstance(c);
      throw std::runtime_error(std::string("reference case: ") + what + " returned " +
                               std::to_string(static_cast<int>(s)) + ": " + log.lastMessage);
    }
  };
  auto setInputs = [&](long k) {
    std::vector<double> u;
    for (const auto* v : inputVariables) u.push_back(referenceInput(*v, k));
    require(f.setReal(c, inputs.data(), inputs.size(), u.data()), "fmi2SetReal");
  };
  std::vector<double> result;
  require(f.setupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 10.0), "fmi2SetupExperiment");
  require(f.enterInitializationMode(c), "fmi2EnterInitializationMode");
  setInputs(0);
  require(f.exitInitializationMode(c), "fmi2ExitInitializationMode");
  std::vector<double> y(outputs.size());
  for (long k = 0; k < steps; ++k) {
    setInputs(k);
    require(f.doStep(c, static_cast<double>(k) * 1e-3, 1e-3, fmi2True), "fmi2DoStep");
    require(f.getReal(c, outputs.data(), outputs.size(), y.data()), "fmi2GetReal");
    result.insert(result.end(), y.begin(), y.end());
  }
  require(f.terminate(c), "fmi2Terminate");
  f.freeInstance(c);
  if (log.nullCategories + log.undeclaredCategories + log.invalidStatuses + log.wrongInstanceNames > 0)
    throw std::runtime_error("reference case: bad log message: " + log.firstProblem);
  return result;
}

// Bitwise equality of two runs (NaN == NaN when the bits agree; -0 != +0).
inline bool bitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// VmRSS of this process in kB (Linux /proc/self/status).
inline long residentKilobytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  throw std::runtime_error("no VmRSS in /proc/self/status");
}

}  // namespace flexarm::robustness

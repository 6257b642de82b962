#include "tools/check/fmi3_binary_checks.hpp"

#include <cstring>
#include <optional>

#include "common/error.hpp"
#include "fmi3/fmi3FunctionTypes.h"
#include "tools/check/binary_checks.hpp"
#include "tools/check/finding.hpp"
#include "tools/importer/fmi3_binary.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {

const std::vector<std::string>& fmi3ApiFunctionNames() {
  static const std::vector<std::string> names{
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
  };
  return names;
}

void checkFmi3Binary(const std::filesystem::path& binary, const std::string& shownPath, ChildChannel& channel) {
  const std::optional<importer::SharedLibrary> library =
      loadBinaryInChild(binary, shownPath, "2.5.1.4", "3.0", channel);
  if (!library) return;
  std::string missing;
  std::size_t count = 0;
  for (const std::string& name : fmi3ApiFunctionNames()) {
    if (library->findSymbol(name.c_str()) != nullptr) continue;
    missing += (missing.empty() ? "" : ", ") + name;
    ++count;
  }
  if (count > 0)
    channel.finding(inFmi3(errorFinding("required-functions", "2.5", shownPath,
                                        "does not export " + std::to_string(count) + " of the " +
                                            std::to_string(fmi3ApiFunctionNames().size()) +
                                            " functions of fmi3Functions.h (" + missing +
                                            "); an FMU must implement all of them, also those of interface types "
                                            "and capabilities it does not offer")));
  if (void* symbol = library->findSymbol("fmi3GetVersion")) {
    channel.progress("fmi3GetVersion");
    const char* version = reinterpret_cast<fmi3GetVersionTYPE*>(symbol)();
    if (version == nullptr || std::strcmp(version, importer::kExpectedFmi3Version) != 0)
      channel.finding(inFmi3(errorFinding("version-function", "2.2.5", "fmi3GetVersion",
                                          "returned \"" + (version == nullptr ? std::string("(NULL)") : std::string(version, strnlen(version, 64))) +
                                              "\"; a binary compiled with the FMI 3.0 headers returns \"3.0\"")));
  }
}

}  // namespace flexarm::check

#include "tools/check/fmi2_interfaces.hpp"

#include <type_traits>

#include "common/error.hpp"

namespace flexarm::check {
namespace {

// Section 2.1: the common functions, in the order of tools/importer/fmi2_functions.cpp.
template <typename Visitor>
void forEachCommon(importer::Fmi2Functions& f, Visitor&& visit) {
  visit("fmi2GetTypesPlatform", f.getTypesPlatform);
  visit("fmi2GetVersion", f.getVersion);
  visit("fmi2SetDebugLogging", f.setDebugLogging);
  visit("fmi2Instantiate", f.instantiate);
  visit("fmi2FreeInstance", f.freeInstance);
  visit("fmi2SetupExperiment", f.setupExperiment);
  visit("fmi2EnterInitializationMode", f.enterInitializationMode);
  visit("fmi2ExitInitializationMode", f.exitInitializationMode);
  visit("fmi2Terminate", f.terminate);
  visit("fmi2Reset", f.reset);
  visit("fmi2GetReal", f.getReal);
  visit("fmi2GetInteger", f.getInteger);
  visit("fmi2GetBoolean", f.getBoolean);
  visit("fmi2GetString", f.getString);
  visit("fmi2SetReal", f.setReal);
  visit("fmi2SetInteger", f.setInteger);
  visit("fmi2SetBoolean", f.setBoolean);
  visit("fmi2SetString", f.setString);
  visit("fmi2GetFMUstate", f.getFMUstate);
  visit("fmi2SetFMUstate", f.setFMUstate);
  visit("fmi2FreeFMUstate", f.freeFMUstate);
  visit("fmi2SerializedFMUstateSize", f.serializedFMUstateSize);
  visit("fmi2SerializeFMUstate", f.serializeFMUstate);
  visit("fmi2DeSerializeFMUstate", f.deSerializeFMUstate);
  visit("fmi2GetDirectionalDerivative", f.getDirectionalDerivative);
}

// Section 3.2.
template <typename Visitor>
void forEachModelExchange(Fmi2ModelExchangeFunctions& f, Visitor&& visit) {
  visit("fmi2EnterEventMode", f.enterEventMode);
  visit("fmi2NewDiscreteStates", f.newDiscreteStates);
  visit("fmi2EnterContinuousTimeMode", f.enterContinuousTimeMode);
  visit("fmi2CompletedIntegratorStep", f.completedIntegratorStep);
  visit("fmi2SetTime", f.setTime);
  visit("fmi2SetContinuousStates", f.setContinuousStates);
  visit("fmi2GetDerivatives", f.getDerivatives);
  visit("fmi2GetEventIndicators", f.getEventIndicators);
  visit("fmi2GetContinuousStates", f.getContinuousStates);
  visit("fmi2GetNominalsOfContinuousStates", f.getNominalsOfContinuousStates);
}

// Fills each slot the library defines and names those it does not.
auto resolver(const importer::SharedLibrary& library, std::vector<std::string>& missing) {
  return [&library, &missing](const char* name, auto& slot) {
    void* symbol = library.findSymbol(name);
    if (symbol == nullptr) {
      missing.emplace_back(name);
      return;
    }
    // POSIX guarantees that a dlsym result for a function converts back to a function pointer.
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(symbol);
  };
}

void throwIfMissing(const importer::SharedLibrary& library, const std::vector<std::string>& missing) {
  if (missing.empty()) return;
  std::string names;
  for (const std::string& name : missing) names += (names.empty() ? "" : ", ") + name;
  throw Error(ErrorCode::Unsupported, "'" + library.path().string() + "' does not export " + names);
}

}  // namespace

const char* toString(Fmi2Interface interface) {
  return interface == Fmi2Interface::CoSimulation ? "co-simulation" : "Model Exchange";
}

fmi2Type fmuTypeOf(Fmi2Interface interface) {
  return interface == Fmi2Interface::CoSimulation ? fmi2CoSimulation : fmi2ModelExchange;
}

std::vector<std::string> missingFunctions(const importer::SharedLibrary& library, Fmi2Interface interface) {
  if (interface == Fmi2Interface::CoSimulation) return importer::missingFmi2Functions(library);
  std::vector<std::string> missing;
  importer::Fmi2Functions common;
  forEachCommon(common, resolver(library, missing));
  Fmi2ModelExchangeFunctions me;
  forEachModelExchange(me, resolver(library, missing));
  return missing;
}

importer::Fmi2Functions resolveCommonFunctions(const importer::SharedLibrary& library) {
  importer::Fmi2Functions functions;
  std::vector<std::string> missing;
  forEachCommon(functions, resolver(library, missing));
  throwIfMissing(library, missing);
  return functions;
}

Fmi2ModelExchangeFunctions resolveModelExchangeFunctions(const importer::SharedLibrary& library) {
  Fmi2ModelExchangeFunctions functions;
  std::vector<std::string> missing;
  forEachModelExchange(functions, resolver(library, missing));
  throwIfMissing(library, missing);
  return functions;
}

std::vector<DeclaredInterface> declaredInterfaces(const md::ModelDescription& d) {
  std::vector<DeclaredInterface> interfaces;
  if (d.coSimulation) interfaces.push_back({Fmi2Interface::CoSimulation, d.coSimulation->modelIdentifier});
  if (d.modelExchange) interfaces.push_back({Fmi2Interface::ModelExchange, d.modelExchange->modelIdentifier});
  return interfaces;
}

}  // namespace flexarm::check

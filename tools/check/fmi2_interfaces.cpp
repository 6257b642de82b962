#include "tools/check/fmi2_interfaces.hpp"

#include "common/error.hpp"
#include "tools/importer/fmi2_function_list.hpp"

namespace flexarm::check {
namespace {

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
    if (!importer::resolveSymbol(library, name, slot)) missing.emplace_back(name);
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
  importer::forEachCommonFmi2Function(common, resolver(library, missing));
  Fmi2ModelExchangeFunctions me;
  forEachModelExchange(me, resolver(library, missing));
  return missing;
}

importer::Fmi2Functions resolveCommonFunctions(const importer::SharedLibrary& library) {
  importer::Fmi2Functions functions;
  std::vector<std::string> missing;
  importer::forEachCommonFmi2Function(functions, resolver(library, missing));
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

#include "fmu/fmu_definition.hpp"

#include <algorithm>

#include "fmu/instance_logger.hpp"
#include "fmu/units.hpp"

namespace flexarm::fmu {
namespace {

// FMI 2.0 section 4.2.4, conditions on fmi2SetXXX: in Instantiated, variables with
// variability != constant and initial exact or approx (and inputs); in InitializationMode,
// variability != constant with initial exact, or inputs; after initialisation, inputs and tunable
// parameters only.
std::uint16_t settableStates(const md::VariableDeclaration& d) {
  const md::Initial initial = md::effectiveInitial(d);
  const bool isInput = d.causality == md::Causality::Input;
  const bool notConstant = d.variability != md::Variability::Constant;
  std::uint16_t states = 0;
  if (notConstant && (initial == md::Initial::Exact || initial == md::Initial::Approx || isInput))
    states |= static_cast<std::uint16_t>(CallState::Instantiated);
  if (notConstant && (initial == md::Initial::Exact || isInput))
    states |= static_cast<std::uint16_t>(CallState::InitializationMode);
  if (isInput || (d.causality == md::Causality::Parameter && d.variability == md::Variability::Tunable))
    states |= static_cast<std::uint16_t>(CallState::StepComplete);
  return states;
}

}  // namespace

FmuDefinition::FmuDefinition(md::ModelInfo info, std::vector<md::VariableDeclaration> declarations,
                             SlaveFactory factory, std::string documentationHtml, md::Fmi3ExportOptions fmi3)
    : declarations_(std::move(declarations)),
      description_(md::describe(info, declarations_)),
      factory_(std::move(factory)),
      documentationHtml_(std::move(documentationHtml)),
      fmi3Options_(std::move(fmi3)) {
  for (const auto& c : info.logCategories) logCategoryNames_.push_back(c.name);
  for (std::size_t i = 0; i < declarations_.size(); ++i) {
    // The project's value references are small constants (a rule of the variable tables keeps
    // them unique per type), so the dense table stays a few hundred entries.
    auto& table = indexByReference_[referenceSpace(declarations_[i].type)];
    const std::uint32_t vr = declarations_[i].valueReference;
    if (vr >= table.size()) table.resize(static_cast<std::size_t>(vr) + 1, 0);
    table[vr] = static_cast<std::uint32_t>(i + 1);
    settableStates_.push_back(settableStates(declarations_[i]));
  }
}

md::ModelInfo projectModelInfo(const std::string& modelIdentifier, const std::string& modelName,
                               const std::string& description, const std::vector<md::VariableDeclaration>& variables) {
  md::ModelInfo info;
  info.modelName = modelName;
  info.modelIdentifier = modelIdentifier;
  info.description = description;
  info.author = "flexarm maintainers";
  info.version = "0.1.0";
  info.license = "see the project's README";
  info.generationTool = "flexarm md_gen";
  info.variableNamingConvention = md::NamingConvention::Structured;
  // The capability flags say exactly what fmu/instance.cpp implements.
  auto& c = info.capabilities;
  c.canHandleVariableCommunicationStepSize = true;
  c.canInterpolateInputs = false;
  c.maxOutputDerivativeOrder = 0;
  c.canRunAsynchronuously = false;
  c.canBeInstantiatedOnlyOncePerProcess = false;
  c.canNotUseMemoryManagementFunctions = true;  // C++ allocation; the callbacks are not used
  c.canGetAndSetFMUstate = true;
  c.canSerializeFMUstate = true;
  c.providesDirectionalDerivative = false;  // an FMU whose slave gives partials switches it on
  info.logCategories = {
      {kLogStatusWarning, "Warnings: a value was adjusted or a request could only partly be met"},
      {kLogStatusDiscard, "A step was discarded: the solver could not reach the communication point"},
      {kLogStatusError, "Errors: a call was refused or failed, with the variable or state named"},
      {kLogStatusFatal, "Fatal errors (never expected)"},
      {kLogCalls, "Every FMI call with its arguments"},
      {kLogModel, "Model set-up: natural frequencies, controller gains, closed-loop poles"},
      {kLogAll, "All of the above"},
  };
  for (const auto& v : variables) {
    if (v.unit.empty()) continue;
    const bool known = std::any_of(info.units.begin(), info.units.end(), [&](const md::Unit& u) { return u.name == v.unit; });
    if (!known) info.units.push_back(unitDefinition(v.unit));
  }
  return info;
}

}  // namespace flexarm::fmu

#include "tools/importer/fmi3_scalar_view.hpp"

#include <charconv>
#include <map>
#include <string>

#include "common/error.hpp"

namespace flexarm::importer {
namespace {

bool isCarried(const md::Fmi3Variable& v) {
  return v.type != md::Fmi3Type::Binary && v.type != md::Fmi3Type::Clock && v.clocks.empty();
}

md::Causality viewCausality(md::Fmi3Causality causality) {
  switch (causality) {
    case md::Fmi3Causality::Parameter:
    case md::Fmi3Causality::StructuralParameter:
      return md::Causality::Parameter;
    case md::Fmi3Causality::CalculatedParameter:
      return md::Causality::CalculatedParameter;
    case md::Fmi3Causality::Input:
      return md::Causality::Input;
    case md::Fmi3Causality::Output:
      return md::Causality::Output;
    case md::Fmi3Causality::Local:
      return md::Causality::Local;
    case md::Fmi3Causality::Independent:
      return md::Causality::Independent;
  }
  return md::Causality::Local;
}

std::uint64_t extentOf(const md::Fmi3ModelDescription& d, const md::Fmi3Variable& v, const md::Fmi3Dimension& dim) {
  if (dim.start) return *dim.start;
  const md::Fmi3Variable* size = d.findVariable(*dim.valueReference);
  const std::string what = "array '" + v.name + "': its Dimension names value reference " +
                           std::to_string(*dim.valueReference);
  if (size == nullptr) throw Error(ErrorCode::Parse, what + ", which no variable has");
  if (size->causality != md::Fmi3Causality::StructuralParameter && size->variability != md::Variability::Constant)
    throw Error(ErrorCode::Parse, what + " ('" + size->name +
                                      "'), which is neither a structural parameter nor a constant (FMI 3.0 section 2.4.7.4.1)");
  std::uint64_t extent = 0;
  const std::string text = size->start.empty() ? std::string() : size->start.front();
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), extent);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw Error(ErrorCode::Unsupported, what + " ('" + size->name + "'), whose start '" + text +
                                            "' is not a whole number: the master needs the array sizes from the start values");
  return extent;
}

// "[i,j]" for the row-major element at `position` of the extents.
std::string indexSuffix(const std::vector<std::uint64_t>& extents, std::size_t position) {
  std::vector<std::uint64_t> index(extents.size());
  for (std::size_t k = extents.size(); k-- > 0;) {
    index[k] = position % extents[k] + 1;
    position /= extents[k];
  }
  std::string suffix = "[";
  for (std::size_t k = 0; k < index.size(); ++k) suffix += (k ? "," : "") + std::to_string(index[k]);
  return suffix + "]";
}

}  // namespace

md::VariableType viewTypeOf(md::Fmi3Type type) {
  switch (type) {
    case md::Fmi3Type::Float32:
    case md::Fmi3Type::Float64:
      return md::VariableType::Real;
    case md::Fmi3Type::Boolean:
      return md::VariableType::Boolean;
    case md::Fmi3Type::String:
    case md::Fmi3Type::Binary:
      return md::VariableType::String;
    case md::Fmi3Type::Enumeration:
      return md::VariableType::Enumeration;
    default:
      return md::VariableType::Integer;
  }
}

Fmi3ScalarView makeScalarView(const md::Fmi3ModelDescription& d) {
  Fmi3ScalarView view;
  md::ModelDescription& out = view.description;
  out.fmiVersion = d.fmiVersion;
  out.modelName = d.modelName;
  out.guid = d.instantiationToken;
  out.description = d.description;
  out.author = d.author;
  out.version = d.version;
  out.copyright = d.copyright;
  out.license = d.license;
  out.generationTool = d.generationTool;
  out.generationDateAndTime = d.generationDateAndTime;
  out.variableNamingConvention = d.variableNamingConvention;
  out.modelExchange = d.modelExchange;
  if (d.coSimulation) {
    const md::Fmi3CoSimulation& cs = *d.coSimulation;
    md::CoSimulationCapabilities c;
    c.modelIdentifier = cs.modelIdentifier;
    c.needsExecutionTool = cs.needsExecutionTool;
    c.canHandleVariableCommunicationStepSize = cs.canHandleVariableCommunicationStepSize;
    c.maxOutputDerivativeOrder = cs.maxOutputDerivativeOrder;
    c.canBeInstantiatedOnlyOncePerProcess = cs.canBeInstantiatedOnlyOncePerProcess;
    c.canGetAndSetFMUstate = cs.canGetAndSetFMUState;
    c.canSerializeFMUstate = cs.canSerializeFMUState;
    c.providesDirectionalDerivative = cs.providesDirectionalDerivatives;
    out.coSimulation = c;
  }
  out.units = d.units;
  out.logCategories = d.logCategories;
  out.defaultExperiment = d.defaultExperiment;

  // Per FMI 3.0 variable: the 1-based view index of its first element (0 when left out).
  std::map<std::uint32_t, std::size_t> variableByReference;
  std::vector<std::uint32_t> firstIndex(d.modelVariables.size(), 0);
  view.elementCounts.assign(d.modelVariables.size(), 0);
  view.structural.assign(d.modelVariables.size(), false);
  for (std::size_t i = 0; i < d.modelVariables.size(); ++i) {
    const md::Fmi3Variable& v = d.modelVariables[i];
    variableByReference.emplace(v.valueReference, i);
    view.structural[i] = v.causality == md::Fmi3Causality::StructuralParameter;
    if (!isCarried(v)) continue;
    std::vector<std::uint64_t> extents;
    std::uint64_t count = 1;
    for (const md::Fmi3Dimension& dim : v.dimensions) {
      extents.push_back(extentOf(d, v, dim));
      count *= extents.back();
    }
    if (!v.start.empty() && v.start.size() != count && v.start.size() != 1)
      throw Error(ErrorCode::Parse, "array '" + v.name + "' has " + std::to_string(count) + " elements but " +
                                        std::to_string(v.start.size()) + " start values");
    view.elementCounts[i] = count;
    firstIndex[i] = static_cast<std::uint32_t>(out.modelVariables.size() + 1);
    for (std::size_t e = 0; e < count; ++e) {
      md::ScalarVariable s;
      s.name = v.isArray() ? v.name + indexSuffix(extents, e) : v.name;
      s.valueReference = static_cast<std::uint32_t>(view.elements.size());
      s.description = v.description;
      s.type = viewTypeOf(v.type);
      s.causality = viewCausality(v.causality);
      s.variability = v.variability;
      s.initial = v.initial;
      s.declaredType = v.declaredType;
      s.quantity = v.quantity;
      s.unit = v.unit;
      s.displayUnit = v.displayUnit;
      s.min = v.min;
      s.max = v.max;
      s.nominal = v.nominal;
      s.reinit = v.reinit;
      if (!v.start.empty()) s.start = v.start.size() == 1 ? v.start.front() : v.start[e];
      out.modelVariables.push_back(std::move(s));
      view.elements.push_back({i, e});
    }
  }
  // Derivatives, element by element.
  for (std::size_t i = 0; i < d.modelVariables.size(); ++i) {
    const md::Fmi3Variable& v = d.modelVariables[i];
    if (!v.derivative || firstIndex[i] == 0) continue;
    const auto state = variableByReference.find(*v.derivative);
    if (state == variableByReference.end() || firstIndex[state->second] == 0 ||
        view.elementCounts[state->second] != view.elementCounts[i])
      continue;
    for (std::size_t e = 0; e < view.elementCounts[i]; ++e)
      out.modelVariables[firstIndex[i] - 1 + e].derivative = static_cast<std::uint32_t>(firstIndex[state->second] + e);
  }
  // Every Unknown of a variable becomes one per element, its dependencies all elements of theirs.
  const auto unknowns = [&](const std::vector<md::Fmi3Unknown>& list) {
    std::vector<md::Unknown> result;
    for (const md::Fmi3Unknown& u : list) {
      const auto found = variableByReference.find(u.valueReference);
      if (found == variableByReference.end() || firstIndex[found->second] == 0) continue;
      md::Unknown scalar;
      if (u.dependencies) {
        scalar.dependencies.emplace();
        if (u.dependenciesKind) scalar.dependenciesKind.emplace();
        for (std::size_t k = 0; k < u.dependencies->size(); ++k) {
          const auto dependency = variableByReference.find((*u.dependencies)[k]);
          if (dependency == variableByReference.end() || firstIndex[dependency->second] == 0) continue;
          for (std::size_t e = 0; e < view.elementCounts[dependency->second]; ++e) {
            scalar.dependencies->push_back(static_cast<std::uint32_t>(firstIndex[dependency->second] + e));
            if (u.dependenciesKind && k < u.dependenciesKind->size())
              scalar.dependenciesKind->push_back((*u.dependenciesKind)[k]);
          }
        }
        if (scalar.dependenciesKind && scalar.dependenciesKind->size() != scalar.dependencies->size())
          scalar.dependenciesKind.reset();
      }
      for (std::size_t e = 0; e < view.elementCounts[found->second]; ++e) {
        scalar.index = static_cast<std::uint32_t>(firstIndex[found->second] + e);
        result.push_back(scalar);
      }
    }
    return result;
  };
  out.modelStructure.outputs = unknowns(d.modelStructure.outputs);
  out.modelStructure.derivatives = unknowns(d.modelStructure.continuousStateDerivatives);
  out.modelStructure.initialUnknowns = unknowns(d.modelStructure.initialUnknowns);
  return view;
}

}  // namespace flexarm::importer

#include "modelDescription/fmi3_export.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>

#include "common/error.hpp"
#include "modelDescription/canonical_text.hpp"
#include "modelDescription/causality_table.hpp"
#include "modelDescription/guid.hpp"
#include "modelDescription/lexical.hpp"

namespace flexarm::md {

namespace {

[[noreturn]] void rejectFmi3Variable(const std::string& variableName, const std::string& problem) {
  throw Error(ErrorCode::InvalidArgument, "FMI 3.0 description: variable '" + variableName + "': " + problem);
}

// "x[3]" -> {"x", 3}; nullopt for a name that is not one element of a family.
struct ElementName {
  std::string base;
  std::uint64_t index = 0;
};
std::optional<ElementName> elementName(const std::string& name) {
  if (name.size() < 4 || name.back() != ']') return std::nullopt;
  const std::size_t open = name.rfind('[');
  if (open == std::string::npos || open == 0 || name.find('[') != open) return std::nullopt;
  ElementName e;
  e.base = name.substr(0, open);
  const char* first = name.data() + open + 1;
  const char* last = name.data() + name.size() - 1;
  const auto [end, rc] = std::from_chars(first, last, e.index);
  if (rc != std::errc() || end != last || e.index == 0 || *first == '0') return std::nullopt;
  return e;
}

Fmi3ExportType exportType(VariableType type) {
  switch (type) {
    case VariableType::Real: return Fmi3ExportType::Float64;
    case VariableType::Integer: return Fmi3ExportType::Int32;
    case VariableType::Enumeration: return Fmi3ExportType::Enumeration;
    case VariableType::Boolean: return Fmi3ExportType::Boolean;
    case VariableType::String: return Fmi3ExportType::String;
  }
  return Fmi3ExportType::Float64;
}

std::uint32_t exportReference(const ScalarVariable& v) {
  std::uint32_t block = 0;
  switch (valueReferenceSpace(v.type)) {
    case VariableType::Real: block = 0; break;
    case VariableType::Integer: block = kFmi3IntegerBlock; break;
    case VariableType::Boolean: block = kFmi3BooleanBlock; break;
    default: block = kFmi3StringBlock; break;
  }
  if (v.valueReference >= kFmi3IntegerBlock)
    rejectFmi3Variable(v.name, "its value reference " + std::to_string(v.valueReference) +
                       " does not fit the FMI 3.0 blocks of 1000 (fmi3_export.hpp)");
  if (block == 0 && v.valueReference == kFmi3TimeReference)
    rejectFmi3Variable(v.name, "Real value reference 0 is the FMI 3.0 independent variable 'time'");
  return block + v.valueReference;
}

// Whether two elements can share one FMI 3.0 declaration: everything but name, value reference,
// description and start value.
bool sameDeclaration(const ScalarVariable& a, const ScalarVariable& b) {
  return a.type == b.type && a.causality == b.causality && a.variability == b.variability && a.initial == b.initial &&
         a.declaredType == b.declaredType && a.quantity == b.quantity && a.unit == b.unit &&
         a.displayUnit == b.displayUnit && a.relativeQuantity == b.relativeQuantity && a.min == b.min &&
         a.max == b.max && a.nominal == b.nominal && a.unbounded == b.unbounded && a.integerMin == b.integerMin &&
         a.integerMax == b.integerMax && a.start.has_value() == b.start.has_value() && a.derivative == b.derivative &&
         a.reinit == b.reinit;
}

// One description for an array: the elements' when they agree, otherwise each with its index.
std::string arrayDescription(const ModelDescription& fmi2, const std::vector<std::size_t>& elements) {
  const std::string& first = fmi2.modelVariables[elements.front()].description;
  const bool same = std::all_of(elements.begin(), elements.end(),
                                [&](std::size_t e) { return fmi2.modelVariables[e].description == first; });
  if (same) return first;
  std::string text;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const std::string& d = fmi2.modelVariables[elements[k]].description;
    if (d.empty()) continue;
    text += (text.empty() ? "" : "; ") + std::string("[") + std::to_string(k + 1) + "] " + d;
  }
  return text;
}

Fmi3ExportVariable fromElements(const ModelDescription& fmi2, std::string name, std::vector<std::size_t> elements,
                                bool isArray) {
  const ScalarVariable& v = fmi2.modelVariables[elements.front()];
  Fmi3ExportVariable x;
  x.name = std::move(name);
  x.valueReference = exportReference(v);
  x.description = isArray ? arrayDescription(fmi2, elements) : v.description;
  x.type = exportType(v.type);
  x.causality = v.causality;
  x.variability = v.variability;
  x.initial = v.initial;
  x.declaredType = v.declaredType;
  x.unit = v.unit;
  x.displayUnit = v.displayUnit;
  x.min = v.min;
  x.max = v.max;
  if (v.integerMin) x.integerMin = *v.integerMin;
  if (v.integerMax) x.integerMax = *v.integerMax;
  for (const std::size_t e : elements)
    if (fmi2.modelVariables[e].start) x.start.push_back(*fmi2.modelVariables[e].start);
  if (isArray) x.extent = elements.size();
  x.elements = std::move(elements);
  return x;
}

// The families x[1..n]: base name -> element positions ordered by index.
std::map<std::string, std::vector<std::size_t>> families(const ModelDescription& fmi2) {
  std::map<std::string, std::map<std::uint64_t, std::size_t>> found;
  std::set<std::string> scalars;
  for (std::size_t i = 0; i < fmi2.modelVariables.size(); ++i) {
    const ScalarVariable& v = fmi2.modelVariables[i];
    if (const auto e = elementName(v.name))
      found[e->base][e->index] = i;
    else
      scalars.insert(v.name);
  }
  std::map<std::string, std::vector<std::size_t>> result;
  for (const auto& [base, byIndex] : found) {
    if (scalars.count(base) != 0) rejectFmi3Variable(base, "is both a scalar and the name of the family " + base + "[k]");
    std::vector<std::size_t> elements;
    std::uint64_t expected = 1;
    for (const auto& [index, position] : byIndex) {
      if (index != expected)
        rejectFmi3Variable(base + "[" + std::to_string(expected) + "]", "is missing: the family " + base + "[k] must run from 1");
      const ScalarVariable& first = fmi2.modelVariables[byIndex.begin()->second];
      if (!sameDeclaration(first, fmi2.modelVariables[position]))
        rejectFmi3Variable(fmi2.modelVariables[position].name,
               "cannot share one array declaration with " + first.name +
                   " (type, causality, variability, initial, unit, display unit, declared type and range must agree)");
      elements.push_back(position);
      ++expected;
    }
    result[base] = std::move(elements);
  }
  return result;
}

Fmi3ExportVariable timeVariable() {
  Fmi3ExportVariable t;
  t.name = "time";
  t.valueReference = kFmi3TimeReference;
  t.description = "Simulation time";
  t.type = Fmi3ExportType::Float64;
  t.causality = Causality::Independent;
  t.variability = Variability::Continuous;
  return t;
}

Fmi3ExportVariable clockVariable(const ModelDescription& fmi2, const Fmi3ClockDeclaration& c, std::uint32_t k) {
  const std::optional<std::uint32_t> index = fmi2.indexOf(c.intervalVariable);
  if (!index) rejectFmi3Variable(c.name, "its interval variable '" + c.intervalVariable + "' is not declared");
  const ScalarVariable& interval = fmi2.variableAt(*index);
  if (interval.type != VariableType::Real || interval.causality != Causality::Parameter ||
      interval.variability != Variability::Fixed || !interval.start)
    rejectFmi3Variable(c.name, "its interval variable '" + c.intervalVariable + "' must be a fixed Real parameter with a start value");
  const std::optional<double> start = parseDouble(*interval.start);
  if (!start || !(*start > 0.0)) rejectFmi3Variable(c.name, "the start value of '" + c.intervalVariable + "' must be > 0");
  Fmi3ExportVariable x;
  x.name = c.name;
  x.valueReference = kFmi3ClockBlock + k;
  x.description = c.description;
  x.type = Fmi3ExportType::Clock;
  x.causality = Causality::Input;
  x.variability = Variability::Discrete;
  x.intervalElement = *index - 1;
  x.intervalDecimal = *start;
  return x;
}

bool isFmi3InitialUnknown(const ScalarVariable& v) {
  if (v.causality == Causality::CalculatedParameter) return true;
  const Initial initial = effectiveInitial(v);
  return v.causality == Causality::Output && (initial == Initial::Approx || initial == Initial::Calculated);
}

}  // namespace

std::string_view toString(Fmi3ExportType type) {
  switch (type) {
    case Fmi3ExportType::Float64: return "Float64";
    case Fmi3ExportType::Int32: return "Int32";
    case Fmi3ExportType::Enumeration: return "Enumeration";
    case Fmi3ExportType::Boolean: return "Boolean";
    case Fmi3ExportType::String: return "String";
    case Fmi3ExportType::Clock: return "Clock";
  }
  return "Float64";
}

const Fmi3ExportVariable* Fmi3Export::find(std::uint32_t valueReference) const {
  for (const Fmi3ExportVariable& v : variables)
    if (v.valueReference == valueReference) return &v;
  return nullptr;
}

const Fmi3ExportVariable* Fmi3Export::findByName(std::string_view name) const {
  for (const Fmi3ExportVariable& v : variables)
    if (v.name == name) return &v;
  return nullptr;
}

Fmi3Export exportFmi3(const ModelDescription& fmi2, const std::vector<VariableDeclaration>& declarations,
                      const Fmi3ExportOptions& options) {
  if (declarations.size() != fmi2.modelVariables.size() || !fmi2.coSimulation)
    throw Error(ErrorCode::InvalidArgument,
                "FMI 3.0 description: the FMI 2.0 description is not the co-simulation description of these declarations");
  Fmi3Export d;
  d.modelName = fmi2.modelName;
  d.description = fmi2.description;
  d.author = fmi2.author;
  d.version = fmi2.version;
  d.copyright = fmi2.copyright;
  d.license = fmi2.license;
  d.generationTool = fmi2.generationTool;
  d.variableNamingConvention = NamingConvention::Structured;
  const CoSimulationCapabilities& cs = *fmi2.coSimulation;
  d.coSimulation.modelIdentifier = cs.modelIdentifier;
  d.coSimulation.needsExecutionTool = cs.needsExecutionTool;
  d.coSimulation.canBeInstantiatedOnlyOncePerProcess = cs.canBeInstantiatedOnlyOncePerProcess;
  d.coSimulation.canHandleVariableCommunicationStepSize = cs.canHandleVariableCommunicationStepSize;
  d.coSimulation.canGetAndSetFMUState = cs.canGetAndSetFMUstate;
  d.coSimulation.canSerializeFMUState = cs.canSerializeFMUstate;
  // The adjoint products come from the same partial derivatives as the directional ones.
  d.coSimulation.providesDirectionalDerivatives = cs.providesDirectionalDerivative;
  d.coSimulation.providesAdjointDerivatives = cs.providesDirectionalDerivative;
  d.coSimulation.maxOutputDerivativeOrder = options.maxOutputDerivativeOrder;
  // Every FMU supports Event Mode (section 4.4, hasEventMode): there an importer sets inputs and
  // reads the outputs that follow them at a communication point, the direct feedthrough that Step
  // Mode has not (section 4), and an FMU with clocks needs it. A step returns early at a tick.
  d.coSimulation.hasEventMode = true;
  d.coSimulation.mightReturnEarlyFromDoStep = !options.clocks.empty();
  d.units = fmi2.units;
  d.typeDefinitions = fmi2.typeDefinitions;
  d.logCategories = fmi2.logCategories;
  d.defaultExperiment = fmi2.defaultExperiment;

  d.variables.push_back(timeVariable());
  for (std::size_t k = 0; k < options.clocks.size(); ++k)
    d.variables.push_back(clockVariable(fmi2, options.clocks[k], static_cast<std::uint32_t>(k)));

  const auto arrays = families(fmi2);
  std::map<std::size_t, std::string> arrayOfElement;  // FMI 2.0 position -> family base name
  for (const auto& [base, elements] : arrays)
    for (const std::size_t e : elements) arrayOfElement[e] = base;
  std::vector<std::uint32_t> owner(fmi2.modelVariables.size(), 0);  // FMI 2.0 position -> FMI 3.0 reference
  for (std::size_t i = 0; i < fmi2.modelVariables.size(); ++i) {
    const auto member = arrayOfElement.find(i);
    if (member == arrayOfElement.end()) {
      d.variables.push_back(fromElements(fmi2, fmi2.modelVariables[i].name, {i}, false));
    } else {
      const std::vector<std::size_t>& elements = arrays.at(member->second);
      if (elements.front() != i) continue;  // the array stands at the place of its first element
      d.variables.push_back(fromElements(fmi2, member->second, elements, true));
    }
    for (const std::size_t e : d.variables.back().elements) owner[e] = d.variables.back().valueReference;
  }

  for (const Fmi3ExportVariable& v : d.variables) {
    if (v.elements.empty()) continue;
    const ScalarVariable& first = fmi2.modelVariables[v.elements.front()];
    const bool output = v.causality == Causality::Output;
    if (!output && !isFmi3InitialUnknown(first)) continue;
    std::set<std::uint32_t> dependencies;
    for (const std::size_t e : v.elements)
      for (const std::string& name : declarations[e].dependsOn) {
        const std::optional<std::uint32_t> index = fmi2.indexOf(name);
        if (!index) rejectFmi3Variable(declarations[e].name, "dependsOn names '" + name + "', which is not declared");
        dependencies.insert(owner[*index - 1]);
      }
    Fmi3ExportUnknown unknown{v.valueReference, std::vector<std::uint32_t>(dependencies.begin(), dependencies.end())};
    if (output) d.outputs.push_back(unknown);
    if (isFmi3InitialUnknown(first)) d.initialUnknowns.push_back(unknown);
  }
  d.instantiationToken = guidOfText(fmi3CanonicalText(fmi2, d));
  return d;
}

std::string fmi3CanonicalText(const ModelDescription& fmi2, const Fmi3Export& d) {
  CanonicalText c;
  c.text("flexarm-fmi3-token", "1");  // the version of this canonical form
  c.text("fmi2", canonicalInterfaceText(fmi2));
  c.text("modelName", d.modelName);
  c.text("variableNamingConvention", toString(d.variableNamingConvention));
  const Fmi3ExportCoSimulation& cs = d.coSimulation;
  c.text("CoSimulation.modelIdentifier", cs.modelIdentifier);
  c.flag("needsExecutionTool", cs.needsExecutionTool);
  c.flag("canBeInstantiatedOnlyOncePerProcess", cs.canBeInstantiatedOnlyOncePerProcess);
  c.flag("canHandleVariableCommunicationStepSize", cs.canHandleVariableCommunicationStepSize);
  c.flag("canGetAndSetFMUState", cs.canGetAndSetFMUState);
  c.flag("canSerializeFMUState", cs.canSerializeFMUState);
  c.flag("providesDirectionalDerivatives", cs.providesDirectionalDerivatives);
  c.flag("providesAdjointDerivatives", cs.providesAdjointDerivatives);
  c.integer("maxOutputDerivativeOrder", cs.maxOutputDerivativeOrder);
  c.flag("hasEventMode", cs.hasEventMode);
  c.flag("mightReturnEarlyFromDoStep", cs.mightReturnEarlyFromDoStep);
  c.count("ModelVariables", d.variables.size());
  for (const Fmi3ExportVariable& v : d.variables) {
    c.text("name", v.name);
    c.integer("valueReference", v.valueReference);
    c.text("description", v.description);
    c.text("type", toString(v.type));
    c.text("causality", toString(v.causality));
    c.text("variability", toString(v.variability));
    c.text("initial", toString(v.initial));
    c.text("declaredType", v.declaredType);
    c.text("unit", v.unit);
    c.text("displayUnit", v.displayUnit);
    c.optionalNumber("min", v.min);
    c.optionalNumber("max", v.max);
    c.optionalInteger("integerMin", v.integerMin);
    c.optionalInteger("integerMax", v.integerMax);
    c.count("start", v.start.size());
    for (const std::string& s : v.start) c.text("start", s);
    c.optionalInteger("extent", v.extent);
    c.count("elements", v.elements.size());
    for (const std::size_t e : v.elements) c.integer("element", static_cast<std::int64_t>(e));
    c.optionalInteger("intervalElement", v.intervalElement);
    c.optionalNumber("intervalDecimal", v.intervalDecimal);
  }
  for (const auto* list : {&d.outputs, &d.initialUnknowns}) {
    c.count(list == &d.outputs ? "Outputs" : "InitialUnknowns", list->size());
    for (const Fmi3ExportUnknown& u : *list) {
      c.integer("valueReference", u.valueReference);
      c.count("dependencies", u.dependencies.size());
      for (const std::uint32_t r : u.dependencies) c.integer("dependency", r);
    }
  }
  return c.str();
}

}  // namespace flexarm::md

#include "modelDescription/rules.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <string_view>
#include <utility>

#include "modelDescription/causality_table.hpp"
#include "modelDescription/initial_unknowns.hpp"
#include "modelDescription/lexical.hpp"
#include "modelDescription/names.hpp"

namespace flexarm::md {

namespace {

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

std::string variableLocation(std::size_t zeroBasedIndex, const ScalarVariable& v) {
  return "ModelVariables/ScalarVariable[" + std::to_string(zeroBasedIndex + 1) + "] " + quoted(v.name);
}

// Collects findings; one object per checkRules call.
class Report {
 public:
  void add(std::string rule, std::string section, Severity severity, std::string location, std::string message) {
    findings_.push_back(
        Finding{std::move(rule), std::move(section), severity, std::move(location), std::move(message)});
  }
  void error(std::string rule, std::string section, std::string location, std::string message) {
    add(std::move(rule), std::move(section), Severity::Error, std::move(location), std::move(message));
  }
  std::vector<Finding> take() { return std::move(findings_); }

 private:
  std::vector<Finding> findings_;
};

// ---------------------------------------------------------------------------------------------
// fmiModelDescription and the interface elements (2.2.1, 3.3.1, 4.3.1)

void checkRoot(const ModelDescription& d, Report& r) {
  if (d.fmiVersion != "2.0")
    r.error("fmi-version", "2.2.1", "fmiModelDescription",
            "fmiVersion is " + quoted(d.fmiVersion) + "; an FMI 2.0.x description must say \"2.0\"");
  // The schema requires both attributes; the standard asks nothing of their text, so an empty
  // one is only a warning.
  if (d.modelName.empty())
    r.add("model-name", "2.2.1", Severity::Warning, "fmiModelDescription",
          "modelName is empty (a warning: the standard only names the model with it, and importers only show it)");
  if (d.guid.empty())
    r.add("guid", "2.2.1", Severity::Warning, "fmiModelDescription",
          "guid is empty, so fmi2Instantiate cannot tell this description from another (a warning: the standard "
          "calls the guid the \"fingerprint\" of the description but does not forbid an empty one)");
}

void checkInterfaces(const ModelDescription& d, Report& r) {
  // fmi2ModelDescription.xsd on ModelExchange and CoSimulation: "At least one of the elements must
  // be present". A Model Exchange FMU without CoSimulation is an FMI 2.0 FMU like any other.
  if (!d.coSimulation && !d.modelExchange) {
    r.error("interface-present", "2.2.1", "fmiModelDescription",
            "neither ModelExchange nor CoSimulation: \"At least one of the elements must be present\" "
            "(fmi2ModelDescription.xsd), for they say which functions the FMU implements");
  } else if (d.coSimulation && !isCIdentifier(d.coSimulation->modelIdentifier)) {
    r.error("model-identifier", "4.3.1", "CoSimulation",
            "modelIdentifier " + quoted(d.coSimulation->modelIdentifier) +
                " is not a C identifier ([A-Za-z_][A-Za-z0-9_]*); it names the binary and prefixes the C functions");
  }
  if (d.modelExchange && !isCIdentifier(d.modelExchange->modelIdentifier))
    r.error("model-identifier", "3.3.1", "ModelExchange",
            "modelIdentifier " + quoted(d.modelExchange->modelIdentifier) + " is not a C identifier");
}

// ---------------------------------------------------------------------------------------------
// UnitDefinitions, TypeDefinitions, LogCategories, DefaultExperiment (2.2.2 - 2.2.5)

void checkUnits(const ModelDescription& d, Report& r) {
  std::set<std::string> names;
  for (const Unit& unit : d.units) {
    const std::string location = "UnitDefinitions/Unit " + quoted(unit.name);
    if (!names.insert(unit.name).second)
      r.error("unique-unit-names", "2.2.2", location, "unit " + quoted(unit.name) + " is defined more than once");
    std::set<std::string> displayNames;
    for (const DisplayUnit& display : unit.displayUnits)
      if (!displayNames.insert(display.name).second)
        r.error("unique-display-unit-names", "2.2.2", location,
                "display unit " + quoted(display.name) + " is defined more than once for this unit");
  }
}

void checkUnitReference(const ModelDescription& d, const std::string& unit, const std::string& displayUnit,
                        const std::string& location, Report& r) {
  const Unit* declared = nullptr;
  if (!unit.empty()) {
    declared = d.findUnit(unit);
    if (!declared)
      r.error("unit-declared", "2.2.2", location, "unit " + quoted(unit) + " is not defined in UnitDefinitions");
  }
  if (displayUnit.empty()) return;
  if (unit.empty()) {
    r.error("display-unit-declared", "2.2.7", location,
            "displayUnit " + quoted(displayUnit) + " is given but unit is not");
    return;
  }
  if (!declared) return;  // already reported: the standard calls this an error too
  const bool belongs = std::any_of(declared->displayUnits.begin(), declared->displayUnits.end(),
                                   [&](const DisplayUnit& du) { return du.name == displayUnit; });
  // 2.2.7: "If the corresponding displayUnit is not defined under <UnitDefinitions><Unit>
  // <DisplayUnit>, then displayUnit is ignored" - legal, but almost certainly a mistake.
  if (!belongs)
    r.add("display-unit-declared", "2.2.7", Severity::Warning, location,
          "displayUnit " + quoted(displayUnit) + " is not a DisplayUnit of unit " + quoted(unit) +
              "; importers ignore it");
}

void checkTypes(const ModelDescription& d, Report& r) {
  std::set<std::string> names;
  for (const SimpleType& type : d.typeDefinitions) {
    const std::string location = "TypeDefinitions/SimpleType " + quoted(type.name);
    if (!names.insert(type.name).second)
      r.error("unique-type-names", "2.2.3", location, "type " + quoted(type.name) + " is defined more than once");
    if (d.findVariable(type.name))
      r.error("type-name-clash", "2.2.3", location,
              "the name of a SimpleType must differ from every ScalarVariable name");
    if (type.type == VariableType::Real) checkUnitReference(d, type.unit, type.displayUnit, location, r);
    if (type.min && type.max && *type.min > *type.max)
      r.error("bounds", "2.2.3", location, "min > max");
    if (type.integerMin && type.integerMax && *type.integerMin > *type.integerMax)
      r.error("bounds", "2.2.3", location, "min > max");
    if (type.type == VariableType::Enumeration) {
      if (type.items.empty()) r.error("enumeration-items", "2.2.3", location, "an Enumeration needs at least one Item");
      std::set<std::string> itemNames;
      std::set<std::int32_t> itemValues;
      for (const EnumerationItem& item : type.items) {
        if (!itemNames.insert(item.name).second)
          r.error("enumeration-items", "2.2.3", location, "Item name " + quoted(item.name) + " is used twice");
        if (!itemValues.insert(item.value).second)
          r.error("enumeration-items", "2.2.3", location,
                  "Item value " + std::to_string(item.value) + " is used twice; name and value must map one to one");
      }
    }
  }
}

void checkLogCategories(const ModelDescription& d, Report& r) {
  std::set<std::string> names;
  for (const LogCategory& category : d.logCategories)
    if (!names.insert(category.name).second)
      r.error("unique-log-categories", "2.2.4", "LogCategories/Category " + quoted(category.name),
              "log category " + quoted(category.name) + " is defined more than once");
}

void checkDefaultExperiment(const ModelDescription& d, Report& r) {
  const DefaultExperiment& e = d.defaultExperiment;
  if (e.startTime && e.stopTime && *e.stopTime < *e.startTime)
    r.add("default-experiment", "2.2.5", Severity::Warning, "DefaultExperiment", "stopTime is before startTime");
  if (e.tolerance && !(*e.tolerance > 0))
    r.add("default-experiment", "2.2.5", Severity::Warning, "DefaultExperiment", "tolerance is not positive");
  if (e.stepSize && !(*e.stepSize > 0))
    r.add("default-experiment", "2.2.5", Severity::Warning, "DefaultExperiment", "stepSize is not positive");
}

// ---------------------------------------------------------------------------------------------
// ModelVariables (2.2.7, 2.2.9)

void checkName(const ModelDescription& d, const ScalarVariable& v, const std::string& location, Report& r) {
  if (v.name.empty()) {
    r.error("variable-name", "2.2.7", location, "name is empty");
    return;
  }
  if (d.variableNamingConvention == NamingConvention::Structured) {
    if (!isStructuredName(v.name))
      r.error("variable-name", "2.2.9", location,
              "name " + quoted(v.name) +
                  " does not follow the structured naming convention (identifiers, '.', [i,j] subscripts, 'q-names')");
  } else if (!isFlatName(v.name)) {
    r.error("variable-name", "2.2.9", location, "a flat name must not contain carriage return, line feed or tab");
  }
}

void checkCausalityVariabilityInitial(const ScalarVariable& v, const std::string& location, Report& r) {
  if (!isLegalCombination(v.causality, v.variability)) {
    r.error("causality-variability", "2.2.7", location,
            "causality " + std::string(toString(v.causality)) + " with variability " +
                std::string(toString(v.variability)) + " is not allowed: " +
                std::string(illegalCombinationReason(v.causality, v.variability)));
    return;  // the initial and start rules depend on a legal pair
  }
  if (v.initial != Initial::Unset) {
    const std::vector<Initial> allowed = allowedInitials(v.causality, v.variability);
    if (std::find(allowed.begin(), allowed.end(), v.initial) == allowed.end()) {
      std::string list;
      for (const Initial i : allowed) list += (list.empty() ? "" : ", ") + std::string(toString(i));
      r.error("initial-allowed", "2.2.7", location,
              "initial " + std::string(toString(v.initial)) + " is not allowed for causality " +
                  std::string(toString(v.causality)) + " and variability " + std::string(toString(v.variability)) +
                  (list.empty() ? std::string("; initial must not be given") : "; allowed: " + list));
      return;
    }
  }
  if (startRequired(v) && !v.start && !startForbidden(v))
    r.error("start-required", "2.2.7", location,
            "a start value is required (initial " + std::string(toString(effectiveInitial(v))) + ", causality " +
                std::string(toString(v.causality)) + ", variability " + std::string(toString(v.variability)) + ")");
  if (startForbidden(v) && v.start)
    r.error("start-forbidden", "2.2.7", location,
            v.causality == Causality::Independent ? std::string("an independent variable must not have a start value")
                                                  : std::string("a variable with initial calculated must not have a "
                                                                "start value"));
}

void checkTypeSpecific(const ModelDescription& d, const ScalarVariable& v, const std::string& location, Report& r) {
  if (v.variability == Variability::Continuous && v.type != VariableType::Real)
    r.error("continuous-non-real", "2.2.7", location,
            "only a Real variable can be continuous; this one is " + std::string(toString(v.type)));

  const SimpleType* type = nullptr;
  if (!v.declaredType.empty()) {
    type = d.findType(v.declaredType);
    if (!type)
      r.error("declared-type", "2.2.3", location,
              "declaredType " + quoted(v.declaredType) + " is not defined in TypeDefinitions");
    else if (type->type != v.type)
      r.error("declared-type", "2.2.7", location,
              "declaredType " + quoted(v.declaredType) + " is a " + std::string(toString(type->type)) +
                  " type but the variable is " + std::string(toString(v.type)));
  } else if (v.type == VariableType::Enumeration) {
    r.error("declared-type", "2.2.7", location, "an Enumeration variable requires declaredType");
  }
  if (type && type->type != v.type) type = nullptr;

  if (v.type == VariableType::Real) {
    // A variable inherits unit and displayUnit from its declared type unless it gives its own.
    const std::string& unit = !v.unit.empty() || !type ? v.unit : type->unit;
    const std::string& displayUnit = !v.displayUnit.empty() || !type ? v.displayUnit : type->displayUnit;
    checkUnitReference(d, unit, displayUnit, location, r);
  }

  // Bounds: the variable's own min/max override those of its declared type (2.2.7, declaredType).
  std::optional<double> min, max, start;
  if (v.type == VariableType::Real) {
    min = v.min ? v.min : (type ? type->min : std::nullopt);
    max = v.max ? v.max : (type ? type->max : std::nullopt);
  } else if (v.type == VariableType::Integer || v.type == VariableType::Enumeration) {
    const auto pick = [](const std::optional<std::int32_t>& own, const std::optional<std::int32_t>& inherited) {
      const std::optional<std::int32_t> value = own ? own : inherited;
      return value ? std::optional<double>(*value) : std::nullopt;
    };
    min = pick(v.integerMin, type ? type->integerMin : std::nullopt);
    max = pick(v.integerMax, type ? type->integerMax : std::nullopt);
  }

  if (v.start) {
    bool valid = true;
    switch (v.type) {
      case VariableType::Real:
        start = parseDouble(*v.start);
        valid = start.has_value();
        break;
      case VariableType::Integer:
      case VariableType::Enumeration: {
        const std::optional<std::int32_t> value = parseInt32(*v.start);
        valid = value.has_value();
        if (value) start = *value;
        break;
      }
      case VariableType::Boolean:
        valid = parseBoolean(*v.start).has_value();
        break;
      case VariableType::String:
        break;
    }
    if (!valid)
      r.error("start-lexical", "2.2.7", location,
              "start " + quoted(*v.start) + " is not a valid " + std::string(toString(v.type)) + " value");
    if (v.type == VariableType::Enumeration && start && type &&
        std::none_of(type->items.begin(), type->items.end(),
                     [&](const EnumerationItem& item) { return item.value == static_cast<std::int32_t>(*start); }))
      r.add("bounds", "2.2.3", Severity::Warning, location,
            "start " + *v.start + " is not the value of an Item of " + quoted(type->name));
  }

  if (min && max && *min > *max) r.error("bounds", "2.2.7", location, "min > max");
  if (start && min && *start < *min)
    r.error("bounds", "2.2.7", location, "start " + *v.start + " is below min " + formatDouble(*min));
  if (start && max && *start > *max)
    r.error("bounds", "2.2.7", location, "start " + *v.start + " is above max " + formatDouble(*max));
}

void checkDerivativeAndReinit(const ModelDescription& d, std::size_t i, const ScalarVariable& v,
                              const std::vector<std::uint32_t>& states, const std::string& location, Report& r) {
  if (v.derivative) {
    const std::uint32_t target = *v.derivative;
    if (v.type != VariableType::Real)
      r.error("derivative", "2.2.7", location, "only a Real variable can have the attribute derivative");
    if (target < 1 || target > d.modelVariables.size())
      r.error("derivative", "2.2.7", location,
              "derivative " + std::to_string(target) + " is not a ScalarVariable index (1.." +
                  std::to_string(d.modelVariables.size()) + ")");
    else if (target == i + 1)
      r.error("derivative", "2.2.7", location, "a variable cannot be its own derivative");
    else if (d.variableAt(target).type != VariableType::Real)
      r.error("derivative", "2.2.7", location,
              "derivative " + std::to_string(target) + " refers to a variable that is not Real");
  }
  if (v.reinit) {
    if (!d.modelExchange)
      r.error("reinit", "2.2.7", location, "reinit is only for Model Exchange and must not be present in a "
                                           "co-simulation-only FMU");
    else if (!std::binary_search(states.begin(), states.end(), static_cast<std::uint32_t>(i + 1)))
      r.error("reinit", "2.2.7", location, "reinit can only be present for a continuous-time state");
  }
  if (v.canHandleMultipleSetPerTimeInstant) {
    if (!d.modelExchange)
      r.error("multiple-set", "2.2.7", location,
              "canHandleMultipleSetPerTimeInstant is only for Model Exchange and must not be present in a "
              "co-simulation-only FMU");
    else if (v.causality != Causality::Input)
      r.error("multiple-set", "2.2.7", location, "canHandleMultipleSetPerTimeInstant is only for inputs");
  }
}

void checkVariables(const ModelDescription& d, const RuleOptions& options, Report& r) {
  std::map<std::string, std::size_t> names;
  std::map<std::pair<VariableType, std::uint32_t>, std::size_t> references;
  std::size_t independentCount = 0;
  const std::vector<std::uint32_t> states = continuousStates(d);

  for (std::size_t i = 0; i < d.modelVariables.size(); ++i) {
    const ScalarVariable& v = d.modelVariables[i];
    const std::string location = variableLocation(i, v);

    checkName(d, v, location, r);
    if (const auto [it, inserted] = names.emplace(v.name, i); !inserted)
      r.error("unique-names", "2.2.7", location,
              "name " + quoted(v.name) + " is already used by ScalarVariable[" + std::to_string(it->second + 1) + "]");

    const auto key = std::make_pair(valueReferenceSpace(v.type), v.valueReference);
    if (const auto [it, inserted] = references.emplace(key, i); !inserted)
      r.add("unique-value-references", "2.2.7",
            options.strictUniqueValueReferences ? Severity::Error : Severity::Warning, location,
            "value reference " + std::to_string(v.valueReference) + " of base type " +
                std::string(toString(key.first)) + " is also used by " +
                quoted(d.modelVariables[it->second].name) + " (an alias)");

    if (v.causality == Causality::Independent) {
      ++independentCount;
      if (independentCount == 2)
        r.error("independent", "2.2.7", location, "at most one variable can be independent");
      if (v.type != VariableType::Real)
        r.error("independent", "2.2.7", location, "the independent variable must be Real");
    }

    checkCausalityVariabilityInitial(v, location, r);
    checkTypeSpecific(d, v, location, r);
    checkDerivativeAndReinit(d, i, v, states, location, r);
  }
}

// ---------------------------------------------------------------------------------------------
// ModelStructure (2.2.8)

enum class UnknownList { Outputs, Derivatives, InitialUnknowns };

std::string_view listName(UnknownList list) {
  switch (list) {
    case UnknownList::Outputs:
      return "Outputs";
    case UnknownList::Derivatives:
      return "Derivatives";
    default:
      return "InitialUnknowns";
  }
}

// The rule that a repeated entry of this list breaks ("not allowed to have duplicates").
std::string duplicateRule(UnknownList list) {
  switch (list) {
    case UnknownList::Outputs:
      return "outputs-complete";
    case UnknownList::Derivatives:
      return "derivatives";
    default:
      return "initial-unknowns";
  }
}

// The Knowns that dependencies may name. Outputs and Derivatives: "inputs, continuous states and
// the independent variable"; InitialUnknowns: "inputs, variables with initial = exact, and the
// independent variable".
bool isAllowedKnown(const ScalarVariable& known, std::uint32_t knownIndex, UnknownList list,
                    const std::vector<std::uint32_t>& states) {
  if (known.causality == Causality::Input || known.causality == Causality::Independent) return true;
  if (list == UnknownList::InitialUnknowns) return effectiveInitial(known) == Initial::Exact;
  return std::binary_search(states.begin(), states.end(), knownIndex);
}

void checkDependencies(const ModelDescription& d, const Unknown& u, UnknownList list, const std::string& location,
                       const std::vector<std::uint32_t>& states, Report& r) {
  const std::size_t n = d.modelVariables.size();
  if (u.dependenciesKind && !u.dependencies) {
    r.error("dependencies-kind", "2.2.8", location, "dependenciesKind is given without dependencies");
    return;
  }
  if (!u.dependencies) return;
  const std::vector<std::uint32_t>& deps = *u.dependencies;
  for (std::size_t k = 0; k < deps.size(); ++k) {
    if (deps[k] < 1 || deps[k] > n) {
      r.error("dependencies-index", "2.2.8", location,
              "dependency " + std::to_string(deps[k]) + " is not a ScalarVariable index (1.." + std::to_string(n) + ")");
      continue;
    }
    if (k > 0 && deps[k] <= deps[k - 1])
      r.error("dependencies-order", "2.2.8", location,
              "dependencies must be ordered by index, smallest first, without repeats");
    const ScalarVariable& known = d.variableAt(deps[k]);
    // 2.2.8 defines the Knowns but has no "must" for a dependency that is not one; importers
    // use dependencies to order their calls, and a listed non-Known adds an edge no call
    // sequence needs (the Reference FMUs list parameters this way). So: a warning.
    if (!isAllowedKnown(known, deps[k], list, states))
      r.add("dependencies-causality", "2.2.8", Severity::Warning, location,
            "dependency " + std::to_string(deps[k]) + " " + quoted(known.name) + " (causality " +
                std::string(toString(known.causality)) + ") is not a Known of " + std::string(listName(list)) +
                (list == UnknownList::InitialUnknowns
                     ? std::string(": only inputs, variables with initial exact and the independent variable")
                     : std::string(": \"The Knowns are 'inputs', 'continuous states' and 'independent "
                                   "variable' (usually time)\"")) +
                " (a warning: section 2.2.8 defines the Knowns but does not forbid listing another variable, "
                "and an importer that orders its calls by the dependencies only gets an edge more)");
  }
  if (!u.dependenciesKind) return;
  const std::vector<DependencyKind>& kinds = *u.dependenciesKind;
  if (kinds.size() != deps.size()) {
    r.error("dependencies-kind", "2.2.8", location,
            "dependenciesKind has " + std::to_string(kinds.size()) + " entries but dependencies has " +
                std::to_string(deps.size()));
    return;
  }
  const bool unknownIsReal = u.index >= 1 && u.index <= n && d.variableAt(u.index).type == VariableType::Real;
  for (const DependencyKind kind : kinds) {
    if (kind == DependencyKind::Dependent) continue;
    // A factor (c*v, p*v, d*v) only means something for a Real unknown; no importer reads the kind
    // of another (the Reference FMUs declare "constant" on Integer and Boolean outputs): a warning.
    if (!unknownIsReal)
      r.add("dependencies-kind", "2.2.8", Severity::Warning, location,
            "dependenciesKind " + std::string(toString(kind)) + " on an unknown of type " +
                std::string(toString(d.variableAt(u.index).type)) +
                "; section 2.2.8 gives every kind but \"dependent\" \"only for Real variables\" (a warning: the "
                "factor it names has no meaning for this unknown, and no importer uses the kind of one)");
    else if (list == UnknownList::InitialUnknowns && kind != DependencyKind::Constant)
      r.error("dependencies-kind", "2.2.8", location,
              "dependenciesKind " + std::string(toString(kind)) +
                  " is not allowed in InitialUnknowns (only dependent and constant)");
  }
}

// Checks index validity, duplicates and dependencies of one list; returns the valid indices in
// list order.
std::vector<std::uint32_t> checkList(const ModelDescription& d, const std::vector<Unknown>& unknowns,
                                     UnknownList list, const std::vector<std::uint32_t>& states, Report& r) {
  std::vector<std::uint32_t> indices;
  std::set<std::uint32_t> seen;
  for (std::size_t k = 0; k < unknowns.size(); ++k) {
    const Unknown& u = unknowns[k];
    const std::string location = "ModelStructure/" + std::string(listName(list)) + "/Unknown[" +
                                 std::to_string(k + 1) + "] (index " + std::to_string(u.index) + ")";
    if (u.index < 1 || u.index > d.modelVariables.size()) {
      r.error("unknown-index", "2.2.8", location,
              "index " + std::to_string(u.index) + " is not a ScalarVariable index (1.." +
                  std::to_string(d.modelVariables.size()) + ")");
      continue;
    }
    if (!seen.insert(u.index).second)
      r.error(duplicateRule(list), "2.2.8", location, quoted(d.variableAt(u.index).name) + " is listed more than once");
    indices.push_back(u.index);
    checkDependencies(d, u, list, location, states, r);
  }
  return indices;
}

void checkModelStructure(const ModelDescription& d, Report& r) {
  const ModelStructure& s = d.modelStructure;
  const std::vector<std::uint32_t> states = continuousStates(d);

  // Outputs: exactly the variables with causality output.
  const std::vector<std::uint32_t> outputs = checkList(d, s.outputs, UnknownList::Outputs, states, r);
  for (const std::uint32_t index : outputs)
    if (d.variableAt(index).causality != Causality::Output)
      r.error("outputs-only-outputs", "2.2.8", "ModelStructure/Outputs",
              quoted(d.variableAt(index).name) + " is listed but its causality is " +
                  std::string(toString(d.variableAt(index).causality)));
  for (std::size_t i = 0; i < d.modelVariables.size(); ++i)
    if (d.modelVariables[i].causality == Causality::Output &&
        std::find(outputs.begin(), outputs.end(), static_cast<std::uint32_t>(i + 1)) == outputs.end())
      r.error("outputs-complete", "2.2.8", variableLocation(i, d.modelVariables[i]),
              "output " + quoted(d.modelVariables[i].name) + " is missing from ModelStructure/Outputs");
  // 2.2.8: "The ordering of the variables in this list is defined by the exporting tool."
  if (!std::is_sorted(outputs.begin(), outputs.end()))
    r.add("outputs-order", "2.2.8", Severity::Info, "ModelStructure/Outputs",
          "Outputs are not in ScalarVariable order (allowed; the exporting tool defines the order)");

  // Derivatives: continuous Real state derivatives that name their state.
  const std::vector<std::uint32_t> derivatives = checkList(d, s.derivatives, UnknownList::Derivatives, states, r);
  for (const std::uint32_t index : derivatives) {
    const ScalarVariable& v = d.variableAt(index);
    if (v.type != VariableType::Real || v.variability != Variability::Continuous || !v.derivative)
      r.error("derivatives", "2.2.8", "ModelStructure/Derivatives",
              quoted(v.name) + " is listed but is not a continuous Real variable with the attribute derivative");
  }

  // InitialUnknowns: exactly the required set, in ScalarVariable order.
  const std::vector<std::uint32_t> initial = checkList(d, s.initialUnknowns, UnknownList::InitialUnknowns, states, r);
  if (!std::is_sorted(initial.begin(), initial.end()))
    r.error("initial-unknowns", "2.2.8", "ModelStructure/InitialUnknowns",
            "InitialUnknowns must be ordered by ScalarVariable index");
  const std::vector<std::uint32_t> required = requiredInitialUnknowns(d);
  for (const std::uint32_t index : required)
    if (std::find(initial.begin(), initial.end(), index) == initial.end())
      r.error("initial-unknowns", "2.2.8", variableLocation(index - 1, d.variableAt(index)),
              quoted(d.variableAt(index).name) + " (causality " + std::string(toString(d.variableAt(index).causality)) +
                  ", initial " + std::string(toString(effectiveInitial(d.variableAt(index)))) +
                  ") is missing from ModelStructure/InitialUnknowns");
  for (const std::uint32_t index : initial)
    if (!std::binary_search(required.begin(), required.end(), index))
      r.error("initial-unknowns", "2.2.8", "ModelStructure/InitialUnknowns",
              quoted(d.variableAt(index).name) + " is listed but is not an initial unknown (only outputs and "
                                                 "states with initial approx or calculated, calculated parameters "
                                                 "and state derivatives)");
}

}  // namespace

std::string_view toString(Severity severity) {
  switch (severity) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    default:
      return "info";
  }
}

std::vector<Finding> checkRules(const ModelDescription& description, const RuleOptions& options) {
  Report report;
  checkRoot(description, report);
  checkInterfaces(description, report);
  checkUnits(description, report);
  checkTypes(description, report);
  checkLogCategories(description, report);
  checkDefaultExperiment(description, report);
  checkVariables(description, options, report);
  checkModelStructure(description, report);
  return report.take();
}

bool passes(const std::vector<Finding>& findings) {
  return std::none_of(findings.begin(), findings.end(), [](const Finding& f) { return f.severity == Severity::Error; });
}

std::string formatFindings(const std::vector<Finding>& findings) {
  std::string text;
  for (const Finding& f : findings)
    text += std::string(toString(f.severity)) + " [" + f.rule + ", FMI " + f.standard + " section " + f.section + "] " + f.location +
            ": " + f.message + "\n";
  return text;
}

}  // namespace flexarm::md

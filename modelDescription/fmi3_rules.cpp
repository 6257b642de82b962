#include "modelDescription/fmi3_rules.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "modelDescription/lexical.hpp"
#include "modelDescription/names.hpp"

namespace flexarm::md {
namespace {
// A namespace of its own: the unity builds compile this file in one unit with rules.cpp, whose
// FMI 2.0 helpers have the same names.
namespace fmi3_rules {

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

std::string variableLocation(std::size_t zeroBasedIndex, const Fmi3Variable& v) {
  return "ModelVariables/" + std::string(toString(v.type)) + "[" + std::to_string(zeroBasedIndex + 1) + "] " +
         quoted(v.name);
}

// Collects findings; one object per checkFmi3Rules call.
class Report {
 public:
  void add(std::string rule, std::string section, Severity severity, std::string location, std::string message) {
    findings_.push_back(
        Finding{std::move(rule), std::move(section), severity, std::move(location), std::move(message), "3.0"});
  }
  void error(std::string rule, std::string section, std::string location, std::string message) {
    add(std::move(rule), std::move(section), Severity::Error, std::move(location), std::move(message));
  }
  std::vector<Finding> take() { return std::move(findings_); }

 private:
  std::vector<Finding> findings_;
};

bool isFloatType(Fmi3Type type) { return type == Fmi3Type::Float32 || type == Fmi3Type::Float64; }

bool isParameterCausality(Fmi3Causality c) {
  return c == Fmi3Causality::Parameter || c == Fmi3Causality::CalculatedParameter ||
         c == Fmi3Causality::StructuralParameter;
}

// Types with min, max and a numeric start (2.4.4): floats, integers, Enumeration.
bool hasNumericRange(Fmi3Type type) {
  return type != Fmi3Type::Boolean && type != Fmi3Type::String && type != Fmi3Type::Binary && type != Fmi3Type::Clock;
}

// The variability as parsed: the parser applies 2.4.7.4's defaults (fixed for the parameters).
Variability variabilityOf(const Fmi3Variable& v) { return v.variability; }

// The table of 2.4.7.4: the legal causality x variability pairs.
bool isLegalPair(Fmi3Causality c, Variability v) {
  switch (c) {
    case Fmi3Causality::StructuralParameter:
    case Fmi3Causality::Parameter:
    case Fmi3Causality::CalculatedParameter:
      return v == Variability::Fixed || v == Variability::Tunable;
    case Fmi3Causality::Input:
    case Fmi3Causality::Output:
      return v == Variability::Discrete || v == Variability::Continuous ||
             (c == Fmi3Causality::Output && v == Variability::Constant);
    case Fmi3Causality::Local:
      return true;
    case Fmi3Causality::Independent:
      return v == Variability::Continuous;
  }
  return false;
}

// The reasons (a) - (e) below the table of 2.4.7.4.
std::string_view illegalPairReason(Fmi3Causality c, Variability v) {
  if (c == Fmi3Causality::Independent) return "(c) for an independent variable only continuous makes sense";
  if (v == Variability::Constant)
    return "(a) parameters and inputs are set by the importer, whereas a constant never changes";
  if (isParameterCausality(c)) return "(b) parameters do not depend on time, discrete and continuous variables do";
  if (c == Fmi3Causality::Input) return "(d) a fixed or tunable input is a fixed or tunable parameter";
  return "(e) a fixed or tunable output is a fixed or tunable calculatedParameter";
}

// The table of initial (2.4.7.5): the values allowed for a legal pair, the default first; empty
// when initial must not be given (independent).
std::vector<Initial> initialsAllowed(Fmi3Causality c, Variability v) {
  switch (c) {
    case Fmi3Causality::StructuralParameter:
    case Fmi3Causality::Parameter:
    case Fmi3Causality::Input:
      return {Initial::Exact};
    case Fmi3Causality::CalculatedParameter:
      return {Initial::Calculated, Initial::Approx};
    case Fmi3Causality::Output:
    case Fmi3Causality::Local:
      if (v == Variability::Constant) return {Initial::Exact};
      if (v == Variability::Fixed || v == Variability::Tunable) return {Initial::Calculated, Initial::Approx};
      return {Initial::Calculated, Initial::Exact, Initial::Approx};
    case Fmi3Causality::Independent:
      return {};
  }
  return {};
}

// initial as given, or the default of the table; Unset for independent and illegal pairs.
Initial initialOf(const Fmi3Variable& v) {
  if (v.initial != Initial::Unset) return v.initial;
  const Variability variability = variabilityOf(v);
  if (!isLegalPair(v.causality, variability)) return Initial::Unset;
  const std::vector<Initial> allowed = initialsAllowed(v.causality, variability);
  return allowed.empty() ? Initial::Unset : allowed.front();
}

std::optional<std::uint64_t> parseUnsigned64(std::string_view text) {
  const std::string_view t = trimXmlSpace(text);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || error != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parseSigned64(std::string_view text) {
  std::string_view t = trimXmlSpace(text);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);  // xs:long allows a leading '+'
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || error != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return value;
}

// A start value of a numeric type as a double (the type of min and max in the data model).
std::optional<double> numericStart(Fmi3Type type, const std::string& text) {
  if (isFloatType(type)) return parseDouble(text);
  if (type == Fmi3Type::UInt8 || type == Fmi3Type::UInt16 || type == Fmi3Type::UInt32 || type == Fmi3Type::UInt64) {
    const auto value = parseUnsigned64(text);
    return value ? std::optional<double>(static_cast<double>(*value)) : std::nullopt;
  }
  const auto value = parseSigned64(text);
  return value ? std::optional<double>(static_cast<double>(*value)) : std::nullopt;
}

// What the rules look up: variables by value reference, the continuous states.
struct Index {
  std::map<std::uint32_t, std::size_t> byReference;  // the first variable with each value reference
  std::set<std::uint32_t> states;                    // derivative targets of ContinuousStateDerivatives
  std::set<std::uint32_t> clockedStates;
  std::set<std::uint32_t> eventIndicators;

  const Fmi3Variable* find(const Fmi3ModelDescription& d, std::uint32_t reference) const {
    const auto it = byReference.find(reference);
    return it == byReference.end() ? nullptr : &d.modelVariables[it->second];
  }
};

Index indexOf(const Fmi3ModelDescription& d) {
  Index index;
  for (std::size_t i = 0; i < d.modelVariables.size(); ++i)
    index.byReference.emplace(d.modelVariables[i].valueReference, i);
  for (const Fmi3Unknown& u : d.modelStructure.continuousStateDerivatives)
    if (const Fmi3Variable* derivative = index.find(d, u.valueReference); derivative && derivative->derivative)
      index.states.insert(*derivative->derivative);
  for (const Fmi3Unknown& u : d.modelStructure.clockedStates) index.clockedStates.insert(u.valueReference);
  for (const Fmi3Unknown& u : d.modelStructure.eventIndicators) index.eventIndicators.insert(u.valueReference);
  return index;
}

// ---------------------------------------------------------------------------------------------
// fmiModelDescription and the interface elements (2.4.1, 2.4.2, 4.4)

void checkRoot(const Fmi3ModelDescription& d, Report& r) {
  if (d.fmiVersion != "3.0")
    r.error("fmi-version", "2.4.1", "fmiModelDescription",
            "fmiVersion is " + quoted(d.fmiVersion) + "; an FMI 3.0.x description must say \"3.0\"");
  if (d.modelName.empty())
    r.add("model-name", "2.4.1", Severity::Warning, "fmiModelDescription",
          "modelName is empty (a warning: the standard only names the model with it, and importers only show it)");
  if (d.instantiationToken.empty())
    r.add("instantiation-token", "2.4.1", Severity::Warning, "fmiModelDescription",
          "instantiationToken is empty, so the FMU cannot tell this description from another in fmi3Instantiate* "
          "(a warning: the standard says the token \"may be used by the FMU to check\" compatibility, and "
          "does not forbid an empty one)");
}

void checkModelIdentifier(const std::string& identifier, const char* element, Report& r) {
  if (!isCIdentifier(identifier))
    r.error("model-identifier", "2.4.2", element,
            "modelIdentifier " + quoted(identifier) +
                " is not a C identifier ([A-Za-z_][A-Za-z0-9_]*): it is a \"short class name according to C "
                "syntax\" that prefixes the C functions and names the binary (2.5.1)");
}

void checkInterfaces(const Fmi3ModelDescription& d, Report& r) {
  if (!d.modelExchange && !d.coSimulation && !d.scheduledExecution)
    r.error("interface-present", "2.4.1", "fmiModelDescription",
            "none of ModelExchange, CoSimulation and ScheduledExecution: \"At least one element ... must be "
            "present to identify the type of the FMU\"");
  if (d.modelExchange) checkModelIdentifier(d.modelExchange->modelIdentifier, "ModelExchange", r);
  if (d.scheduledExecution) checkModelIdentifier(d.scheduledExecution->modelIdentifier, "ScheduledExecution", r);
  if (!d.coSimulation) return;
  const Fmi3CoSimulation& cs = *d.coSimulation;
  checkModelIdentifier(cs.modelIdentifier, "CoSimulation", r);
  if (cs.canSerializeFMUState && !cs.canGetAndSetFMUState)
    r.error("serialize-needs-get-set", "2.4.2", "CoSimulation",
            "canSerializeFMUState is true but canGetAndSetFMUState is false: \"If true, the flag "
            "canGetAndSetFMUState must be true as well\"");
  if (cs.canReturnEarlyAfterIntermediateUpdate && !cs.providesIntermediateUpdate)
    r.error("early-return-needs-intermediate-update", "4.4", "CoSimulation",
            "canReturnEarlyAfterIntermediateUpdate is true but providesIntermediateUpdate is false: it \"may only "
            "be true, if providesIntermediateUpdate is true\"");
  if (d.declaresClocks() && !cs.hasEventMode)
    r.error("clocks-need-event-mode", "4.4", "CoSimulation",
            "the FMU declares Clock variables but hasEventMode is false: \"If the FMU has clocks, then "
            "hasEventMode must be true\"");
  if (cs.fixedInternalStepSize && !(*cs.fixedInternalStepSize > 0))
    r.add("fixed-internal-step-size", "4.4", Severity::Warning, "CoSimulation",
          "fixedInternalStepSize is " + formatDouble(*cs.fixedInternalStepSize) +
              "; a step size is positive (a warning: the standard states no bound, but an importer that steps "
              "by integer multiples of it cannot use it)");
}

// ---------------------------------------------------------------------------------------------
// UnitDefinitions, LogCategories, DefaultExperiment (2.4.3, 2.4.5, 2.4.6)

void checkUnits(const Fmi3ModelDescription& d, Report& r) {
  std::set<std::string> names;
  for (const Unit& unit : d.units) {
    const std::string location = "UnitDefinitions/Unit " + quoted(unit.name);
    if (!names.insert(unit.name).second)
      r.error("unique-unit-names", "2.4.3", location,
              "unit " + quoted(unit.name) + " is defined more than once; a Unit name must be unique");
    std::set<std::string> displayNames;
    for (const DisplayUnit& display : unit.displayUnits)
      if (!displayNames.insert(display.name).second)
        r.error("unique-display-unit-names", "2.4.3", location,
                "display unit " + quoted(display.name) + " is defined more than once for this unit");
  }
}

void checkLogCategories(const Fmi3ModelDescription& d, Report& r) {
  std::set<std::string> names;
  for (const LogCategory& category : d.logCategories)
    if (!names.insert(category.name).second)
      r.error("unique-log-categories", "2.4.5", "LogCategories/Category " + quoted(category.name),
              "log category " + quoted(category.name) + " is defined more than once; its name must be unique");
}

void checkDefaultExperiment(const Fmi3ModelDescription& d, Report& r) {
  // 2.4.6 states no bounds ("A tool may ignore this information"), so these are warnings.
  const DefaultExperiment& e = d.defaultExperiment;
  if (e.startTime && e.stopTime && !(*e.startTime < *e.stopTime))
    r.add("default-experiment", "2.4.6", Severity::Warning, "DefaultExperiment",
          "stopTime " + formatDouble(*e.stopTime) + " is not after startTime " + formatDouble(*e.startTime) +
              " (a warning: 2.4.6 states no bound, but such a run simulates nothing)");
  if (e.tolerance && !(*e.tolerance > 0))
    r.add("default-experiment", "2.4.6", Severity::Warning, "DefaultExperiment",
          "tolerance " + formatDouble(*e.tolerance) + " is not positive (a warning: a relative tolerance is > 0)");
  if (e.stepSize && !(*e.stepSize > 0))
    r.add("default-experiment", "2.4.6", Severity::Warning, "DefaultExperiment",
          "stepSize " + formatDouble(*e.stepSize) + " is not positive (a warning: a communication step is > 0)");
}

// ---------------------------------------------------------------------------------------------
// ModelVariables (2.4.7, 2.2.8)

void checkName(const Fmi3ModelDescription& d, const std::string& name, const std::string& what,
               const std::string& location, Report& r) {
  if (name.empty()) {
    r.error("variable-name", "2.4.7.5.1", location,
            what + " is empty; \"The names must be unique, non-empty strings\"");
    return;
  }
  if (d.variableNamingConvention == NamingConvention::Structured) {
    if (!isStructuredName(name))
      r.error("variable-name", "2.4.7.5.1", location,
              what + " " + quoted(name) +
                  " does not follow variableNamingConvention structured (identifiers, '.', [i,j] subscripts, "
                  "'q-names', der(...))");
  } else if (!isFlatName(name)) {
    r.error("variable-name", "2.4.7.5.1", location,
            what + " " + quoted(name) + ": a flat name must not contain carriage return, line feed or tab");
  }
}

// The causality x variability table (2.4.7.4) and the table of initial with the start rules
// (2.4.7.5).
void checkCausalityVariabilityInitial(const Fmi3Variable& v, const std::string& location, Report& r) {
  const Variability variability = variabilityOf(v);
  if (!isLegalPair(v.causality, variability)) {
    r.error("causality-variability", "2.4.7.4", location,
            "causality " + std::string(toString(v.causality)) + " with variability " +
                std::string(toString(variability)) +
                " is not allowed: " + std::string(illegalPairReason(v.causality, variability)));
    return;  // the initial and start rules depend on a legal pair
  }
  if (variability == Variability::Continuous && !isFloatType(v.type))
    r.error("continuous-non-float", "2.4.7.4", location,
            "variability continuous on a " + std::string(toString(v.type)) +
                " variable: \"Only variables of type Float32 or Float64 may be continuous\"");
  if (v.type == Fmi3Type::Clock) return;  // a Clock has neither initial nor start (fmi3Clock)
  if (v.initial != Initial::Unset) {
    const std::vector<Initial> allowed = initialsAllowed(v.causality, variability);
    if (std::find(allowed.begin(), allowed.end(), v.initial) == allowed.end()) {
      std::string list;
      for (const Initial i : allowed) list += (list.empty() ? "" : ", ") + std::string(toString(i));
      r.error("initial-allowed", "2.4.7.5", location,
              "initial " + std::string(toString(v.initial)) + " is not allowed for causality " +
                  std::string(toString(v.causality)) + " and variability " + std::string(toString(variability)) +
                  (list.empty() ? std::string("; initial must not be given") : "; allowed: " + list));
      return;
    }
  }
  const Initial initial = initialOf(v);
  const bool forbidden = initial == Initial::Calculated || v.causality == Fmi3Causality::Independent;
  const bool required = initial == Initial::Exact || initial == Initial::Approx ||
                        v.causality == Fmi3Causality::Parameter || v.causality == Fmi3Causality::Input ||
                        v.causality == Fmi3Causality::StructuralParameter || variability == Variability::Constant;
  if (forbidden && !v.start.empty())
    r.error("start-forbidden", "2.4.7.5", location,
            v.causality == Fmi3Causality::Independent
                ? std::string("the independent variable must not have a start value")
                : std::string("initial is calculated, so \"a start attribute must not be provided\""));
  else if (required && !forbidden && v.start.empty())
    r.error("start-required", "2.4.7.5", location,
            "a start value is required (causality " + std::string(toString(v.causality)) + ", variability " +
                std::string(toString(variability)) + ", initial " + std::string(toString(initial)) + ")");
}

// The number of elements of an array, where every extent is known: a Dimension start, or the single
// start value of the variable a Dimension valueReference names.
std::optional<std::uint64_t> elementCount(const Fmi3ModelDescription& d, const Index& index, const Fmi3Variable& v) {
  std::uint64_t count = 1;
  for (const Fmi3Dimension& dimension : v.dimensions) {
    std::optional<std::uint64_t> extent = dimension.start;
    if (!extent && dimension.valueReference) {
      const Fmi3Variable* size = index.find(d, *dimension.valueReference);
      if (size && size->start.size() == 1) extent = parseUnsigned64(size->start.front());
    }
    if (!extent) return std::nullopt;
    count *= *extent;
  }
  return count;
}

// 2.4.7.2: Dimension elements; 2.2.8.2: Clocks are scalar; 2.4.7.4: structural parameters are.
void checkDimensions(const Fmi3ModelDescription& d, const Index& index, const Fmi3Variable& v,
                     const std::string& location, Report& r) {
  if (!v.isArray()) return;
  if (v.type == Fmi3Type::Clock)
    r.error("clock-scalar", "2.2.8.2", location, "a Clock has a Dimension; Clocks \"are restricted to being scalar\"");
  if (v.causality == Fmi3Causality::StructuralParameter)
    r.error("structural-parameter", "2.4.7.4", location,
            "a structural parameter has a Dimension; it \"must not have a Dimension element\"");
  for (std::size_t k = 0; k < v.dimensions.size(); ++k) {
    const Fmi3Dimension& dimension = v.dimensions[k];
    const std::string where = location + " Dimension[" + std::to_string(k + 1) + "]";
    if (dimension.start) {
      if (*dimension.start == 0)
        r.error("dimension", "2.4.7.2", where,
                "start is 0; \"All initial dimension sizes ... must be positive integers (i.e. not zero)\"");
      continue;
    }
    if (!dimension.valueReference) continue;
    const std::uint32_t reference = *dimension.valueReference;
    const Fmi3Variable* size = index.find(d, reference);
    if (!size) {
      r.error("dimension", "2.4.7.2", where, "valueReference " + std::to_string(reference) + " names no variable");
      continue;
    }
    if (size->type != Fmi3Type::UInt64)
      r.error("dimension", "2.4.7.2", where,
              "valueReference " + std::to_string(reference) + " names " + quoted(size->name) + " of type " +
                  std::string(toString(size->type)) +
                  "; \"The referenced variable must be a variable of type UInt64\"");
    if (variabilityOf(*size) != Variability::Constant && size->causality != Fmi3Causality::StructuralParameter)
      r.error("dimension", "2.4.7.2", where,
              "valueReference " + std::to_string(reference) + " names " + quoted(size->name) + " (causality " +
                  std::string(toString(size->causality)) + ", variability " +
                  std::string(toString(variabilityOf(*size))) + "); it must be a constant or a structural parameter");
    if (size->start.size() == 1)
      if (const auto extent = parseUnsigned64(size->start.front()); extent && *extent == 0)
        r.error("dimension", "2.4.7.2", where,
                "the start of " + quoted(size->name) + " is 0; initial dimension sizes must be positive");
  }
}

// 2.4.7.5, start: "either a single value or a list of values"; a list has one per element.
void checkStartCount(const Fmi3ModelDescription& d, const Index& index, const Fmi3Variable& v,
                     const std::string& location, Report& r) {
  if (v.start.size() <= 1) return;  // absent, or one value for every element
  const std::optional<std::uint64_t> count = v.isArray() ? elementCount(d, index, v) : std::uint64_t{1};
  if (!count || *count == v.start.size()) return;
  r.error("start-count", "2.4.7.5", location,
          std::to_string(v.start.size()) + " start values for " + std::to_string(*count) +
              (v.isArray() ? " elements" : " element (a scalar)") +
              "; give one value, or one per element in row-major order (2.2.7.1)");
}

// 2.4.4: min and max bound the variable's value, so also its start.
void checkBounds(const Fmi3Variable& v, const std::string& location, Report& r) {
  if (!hasNumericRange(v.type)) return;
  if (v.min && v.max && *v.min > *v.max) {
    r.error("bounds", "2.4.4", location,
            "min " + formatDouble(*v.min) + " is above max " + formatDouble(*v.max) + "; no value can satisfy both");
    return;
  }
  for (std::size_t k = 0; k < v.start.size(); ++k) {
    const std::optional<double> start = numericStart(v.type, v.start[k]);
    if (!start) continue;  // not of the type's lexical form: the schema's finding
    const std::string which = v.start.size() > 1 ? " (element " + std::to_string(k + 1) + ")" : std::string();
    if (v.min && *start < *v.min)
      r.error("bounds", "2.4.4", location,
              "start " + v.start[k] + which + " is below min " + formatDouble(*v.min) + " (variable value >= min)");
    if (v.max && *start > *v.max)
      r.error("bounds", "2.4.4", location,
              "start " + v.start[k] + which + " is above max " + formatDouble(*v.max) + " (variable value <= max)");
  }
}

// 2.4.7.5: unit and displayUnit reference UnitDefinitions, "which must exist".
void checkUnitReference(const Fmi3ModelDescription& d, const Fmi3Variable& v, const std::string& location, Report& r) {
  const Unit* declared = nullptr;
  if (!v.unit.empty()) {
    for (const Unit& unit : d.units)
      if (unit.name == v.unit) declared = &unit;
    if (!declared)
      r.error("unit-declared", "2.4.7.5", location,
              "unit " + quoted(v.unit) + " is not defined in UnitDefinitions; it must reference a Unit that exists");
  }
  if (v.displayUnit.empty()) return;
  if (v.unit.empty()) {
    // The unit may come from the declared type, which the data model does not keep.
    if (v.declaredType.empty())
      r.error("display-unit-declared", "2.4.7.5", location,
              "displayUnit " + quoted(v.displayUnit) +
                  " is given but unit is not: \"If displayUnit is defined a "
                  "unit must also be defined\"");
    return;
  }
  if (!declared) return;  // already reported
  const bool belongs = std::any_of(declared->displayUnits.begin(), declared->displayUnits.end(),
                                   [&](const DisplayUnit& du) { return du.name == v.displayUnit; });
  if (!belongs)
    r.error("display-unit-declared", "2.4.7.5", location,
            "displayUnit " + quoted(v.displayUnit) + " is not a DisplayUnit of unit " + quoted(v.unit) +
                "; it must exist under UnitDefinitions/Unit " + quoted(v.unit));
}

// derivative (2.4.7.5), clocks, intermediateUpdate (2.4.7.4), reinit (2.4.7.5).
void checkReferences(const Fmi3ModelDescription& d, const Index& index, const Fmi3Variable& v,
                     const std::string& location, Report& r) {
  if (v.derivative) {
    const Fmi3Variable* target = index.find(d, *v.derivative);
    if (!isFloatType(v.type))
      r.error("derivative", "2.4.7.5", location,
              "a " + std::string(toString(v.type)) + " variable has the attribute derivative; only floats do");
    if (!target)
      r.error("derivative", "2.4.7.5", location, "derivative " + std::to_string(*v.derivative) + " names no variable");
    else if (target == &v)
      r.error("derivative", "2.4.7.5", location, "a variable cannot be its own derivative");
    else if (!isFloatType(target->type))
      r.error("derivative", "2.4.7.5", location,
              "derivative " + std::to_string(*v.derivative) + " names " + quoted(target->name) + " of type " +
                  std::string(toString(target->type)) + "; a derivative is of a Float32 or Float64 variable");
  }
  if (!v.clocks.empty()) {
    const Variability variability = variabilityOf(v);
    if (variability != Variability::Discrete && variability != Variability::Tunable)
      r.error("clocks-attribute", "2.4.7.4", location,
              "variability " + std::string(toString(variability)) +
                  " with the attribute clocks: \"Only variables with variability = discrete or variability = "
                  "tunable can have this attribute\"");
    for (const std::uint32_t reference : v.clocks) {
      const Fmi3Variable* clock = index.find(d, reference);
      if (!clock)
        r.error("clocks-attribute", "2.4.7.4", location,
                "clocks names value reference " + std::to_string(reference) + ", which names no variable");
      else if (clock->type != Fmi3Type::Clock)
        r.error("clocks-attribute", "2.4.7.4", location,
                "clocks names " + std::to_string(reference) + " " + quoted(clock->name) + " of type " +
                    std::string(toString(clock->type)) + "; clocks is a list of value references of Clocks");
    }
  }
  if (v.intermediateUpdate) {
    if (v.type == Fmi3Type::Clock)
      r.error("intermediate-update", "2.4.7.4", location,
              "\"Variables of type Clock must not have the intermediateUpdate attribute\"");
    else if (variabilityOf(v) != Variability::Continuous)
      r.error("intermediate-update", "2.4.7.4", location,
              "intermediateUpdate on a " + std::string(toString(variabilityOf(v))) +
                  " variable: \"Only continuous-time variables can have intermediateUpdate = true\"");
  }
  // The continuous states are known from ContinuousStateDerivative, which a Model Exchange FMU
  // must list completely (2.4.8); without Model Exchange reinit is "ignored" and the list may be
  // incomplete, so there a reinit elsewhere is only a warning.
  if (v.reinit && !index.states.count(v.valueReference)) {
    const std::string message =
        "reinit \"May only be present for a continuous-time state\" (a variable that a "
        "ContinuousStateDerivative's derivative attribute names)";
    if (d.modelExchange)
      r.error("reinit", "2.4.7.5", location, message);
    else
      r.add("reinit", "2.4.7.5", Severity::Warning, location,
            message +
                " (a warning: without ModelExchange reinit is \"ignored\", and the states need not all be "
                "listed)");
  }
  if ((index.states.count(v.valueReference) || index.eventIndicators.count(v.valueReference)) &&
      v.causality != Fmi3Causality::Local && v.causality != Fmi3Causality::Output)
    r.error("state-causality", "2.4.7.4", location,
            "causality " + std::string(toString(v.causality)) +
                ": \"A continuous-time state or an event indicator must have causality = local or output\"");
}

// 2.4.7.4 (causality, variability of Clocks), 2.2.8.2 (Clock types), 2.4.4 (shiftDecimal).
void checkClock(const Fmi3Variable& v, const std::string& location, Report& r) {
  if (v.type != Fmi3Type::Clock) return;
  if (v.causality != Fmi3Causality::Input && v.causality != Fmi3Causality::Output &&
      v.causality != Fmi3Causality::Local)
    r.error("clock-causality", "2.4.7.4", location,
            "causality " + std::string(toString(v.causality)) +
                ": \"The causality of variables of type Clock must be either input, output or local\"");
  if (v.variability != Variability::Discrete)
    r.error("clock-variability", "2.4.7.4", location,
            "variability " + std::string(toString(v.variability)) + ": \"The variability of Clocks must be discrete\"");
  const std::string& kind = v.intervalVariability;
  const bool periodic = kind == "constant" || kind == "fixed" || kind == "tunable";
  const bool timeBased = periodic || kind == "changing" || kind == "countdown";
  if (!timeBased && kind != "triggered") {
    r.error("clock-interval-variability", "2.2.8.2", location,
            "intervalVariability " + quoted(kind) +
                " is not one of constant, fixed, tunable, changing, countdown and triggered (required)");
  } else if (v.causality == Fmi3Causality::Output && kind != "triggered") {
    r.error("clock-interval-variability", "2.2.8.2", location,
            "an output Clock with intervalVariability " + kind +
                ": \"The attribute intervalVariability must be triggered for output Clocks\"");
  } else if (v.causality == Fmi3Causality::Local && kind != "triggered") {
    r.error("clock-interval-variability", "2.2.8.2", location,
            "a local Clock with intervalVariability " + kind +
                "; time-based Clocks are input Clocks, a local Clock is triggered (the table of Clock types)");
  }
  if (v.shiftDecimal) {
    if (*v.shiftDecimal < 0)
      r.error("clock-shift", "2.4.4", location,
              "shiftDecimal " + formatDouble(*v.shiftDecimal) +
                  " is negative; it \"must be equal to or greater than 0.0\"");
    if (timeBased && !periodic)
      r.error("clock-shift", "2.4.4", location,
              "shiftDecimal on a " + kind +
                  " Clock: it \"requires that intervalDecimal is present\", which is only for constant, fixed and "
                  "tunable Clocks");
    else if (kind == "triggered")
      r.error("clock-shift", "2.4.4", location,
              "shiftDecimal on a triggered Clock: it \"requires that intervalDecimal is present\", which is only "
              "for constant, fixed and tunable Clocks");
  }
}

void checkVariables(const Fmi3ModelDescription& d, const Index& index, Report& r) {
  // name -> the location that uses it first, and whether that is an Alias
  std::map<std::string, std::pair<std::string, bool>> names;
  std::map<std::uint32_t, std::size_t> references;
  std::size_t independentCount = 0;

  for (std::size_t i = 0; i < d.modelVariables.size(); ++i) {
    const Fmi3Variable& v = d.modelVariables[i];
    const std::string location = variableLocation(i, v);

    checkName(d, v.name, "name", location, r);
    if (const auto [it, inserted] = names.emplace(v.name, std::make_pair(location, false)); !inserted)
      r.error("unique-names", it->second.second ? "2.4.7.3" : "2.4.7.4", location,
              "name " + quoted(v.name) + " is already used by " + it->second.first +
                  (it->second.second ? "; an Alias name \"must be unique among all variables and variable aliases\""
                                     : std::string("; the name of a variable is unique")));
    for (const std::string& alias : v.aliases) {
      checkName(d, alias, "Alias name", location, r);
      if (const auto [it, inserted] = names.emplace(alias, std::make_pair(location + " Alias", true)); !inserted)
        r.error("unique-names", "2.4.7.3", location,
                "Alias name " + quoted(alias) + " is already used by " + it->second.first +
                    "; it \"must be unique among all variables and variable aliases\"");
    }
    if (const auto [it, inserted] = references.emplace(v.valueReference, i); !inserted)
      r.error("unique-value-references", "2.4.7.4", location,
              "valueReference " + std::to_string(v.valueReference) + " is also used by " +
                  variableLocation(it->second, d.modelVariables[it->second]) +
                  "; \"The valueReference must be unique for all variables of an FMU\" (FMI 3.0 aliases are "
                  "Alias elements)");

    if (v.causality == Fmi3Causality::Independent) {
      ++independentCount;
      if (independentCount == 2)
        r.error("independent", "2.4.7.4", location,
                "a second independent variable: \"Exactly one variable of an FMU must be defined as independent\"");
      if (!isFloatType(v.type))
        r.error("independent", "2.4.7.4", location,
                "the independent variable is a " + std::string(toString(v.type)) +
                    "; it \"must be defined as a floating point type\"");
    }

    checkCausalityVariabilityInitial(v, location, r);
    checkDimensions(d, index, v, location, r);
    checkStartCount(d, index, v, location, r);
    checkBounds(v, location, r);
    checkUnitReference(d, v, location, r);
    checkReferences(d, index, v, location, r);
    checkClock(v, location, r);
  }
  if (independentCount == 0)
    r.error("independent", "2.4.7.4", "ModelVariables",
            "no variable has causality independent: \"Exactly one variable of an FMU must be defined as "
            "independent\"");
}

// ---------------------------------------------------------------------------------------------
// ModelStructure (2.4.8)

enum class StructureList { Outputs, Derivatives, ClockedStates, InitialUnknowns, EventIndicators };

std::string_view elementName(StructureList list) {
  switch (list) {
    case StructureList::Outputs:
      return "Output";
    case StructureList::Derivatives:
      return "ContinuousStateDerivative";
    case StructureList::ClockedStates:
      return "ClockedState";
    case StructureList::InitialUnknowns:
      return "InitialUnknown";
    default:
      return "EventIndicator";
  }
}

// 2.4.8, dependencies: the Knowns of Output and ContinuousStateDerivative are inputs, continuous
// and discrete-time states, parameters and the independent variable, those of InitialUnknown
// inputs, variables with initial exact and the independent variable. Clocks count as Knowns too
// ("all dependencies must be listed, also the dependencies of clocked variables on their clocks").
// Discrete-time states are not marked in the description (previous is not kept), so a discrete
// local variable or a ClockedState is taken as one; structural parameters count as parameters.
bool isKnown(const Fmi3Variable& known, StructureList list, const Index& index) {
  if (known.causality == Fmi3Causality::Input || known.causality == Fmi3Causality::Independent ||
      known.type == Fmi3Type::Clock)
    return true;
  if (list == StructureList::InitialUnknowns) return initialOf(known) == Initial::Exact;
  return known.causality == Fmi3Causality::Parameter || known.causality == Fmi3Causality::StructuralParameter ||
         index.states.count(known.valueReference) > 0 || index.clockedStates.count(known.valueReference) > 0 ||
         (known.causality == Fmi3Causality::Local && variabilityOf(known) == Variability::Discrete);
}

void checkDependencies(const Fmi3ModelDescription& d, const Index& index, const Fmi3Unknown& u,
                       const Fmi3Variable& unknown, StructureList list, const std::string& location, Report& r) {
  if (u.dependenciesKind && !u.dependencies) {
    r.error("dependencies-kind", "2.4.8", location,
            "dependenciesKind is given without dependencies: \"If dependenciesKind is present, dependencies must be "
            "present\"");
    return;
  }
  if (!u.dependencies) return;
  for (const std::uint32_t reference : *u.dependencies) {
    const Fmi3Variable* known = index.find(d, reference);
    if (!known) {
      r.error("dependencies-reference", "2.4.8", location,
              "dependency " + std::to_string(reference) + " names no variable");
      continue;
    }
    // 2.4.8 lists the Knowns but has no "must" for a dependency on another variable; an importer
    // that orders its calls by the dependencies only gets an edge more. It defines Knowns only for
    // Output, ContinuousStateDerivative and InitialUnknown (the dependencies of an EventIndicator
    // are "for debugging purposes only").
    const bool knownsDefined =
        list == StructureList::Outputs || list == StructureList::Derivatives || list == StructureList::InitialUnknowns;
    if (knownsDefined && !isKnown(*known, list, index))
      r.add("dependencies-causality", "2.4.8", Severity::Warning, location,
            "dependency " + std::to_string(reference) + " " + quoted(known->name) + " (causality " +
                std::string(toString(known->causality)) + ") is not a Known of " + std::string(elementName(list)) +
                (list == StructureList::InitialUnknowns
                     ? std::string(" (inputs, variables with initial exact, the independent variable)")
                     : std::string(" (inputs, states, parameters, the independent variable)")) +
                " (a warning: 2.4.8 defines the Knowns but does not forbid listing another variable)");
  }
  if (!u.dependenciesKind) return;
  const std::vector<DependencyKind>& kinds = *u.dependenciesKind;
  if (kinds.size() != u.dependencies->size()) {
    r.error("dependencies-kind", "2.4.8", location,
            "dependenciesKind has " + std::to_string(kinds.size()) + " entries but dependencies has " +
                std::to_string(u.dependencies->size()) + "; they \"must have the same number of list elements\"");
    return;
  }
  for (const DependencyKind kind : kinds) {
    if (kind == DependencyKind::Dependent) continue;
    if (!isFloatType(unknown.type)) {
      // The Reference FMU Feedthrough declares "constant" on its integer, Boolean, String, Binary and
      // Enumeration unknowns; the factor has no meaning there and no importer reads it.
      r.add("dependencies-kind", "2.4.8", Severity::Warning, location,
            "dependenciesKind " + std::string(toString(kind)) + " on an unknown of type " +
                std::string(toString(unknown.type)) +
                "; 2.4.8 allows every kind but dependent \"only for floating point\" unknowns (a warning: the "
                "factor it names has no meaning for this unknown, and no importer uses the kind of one)");
      break;
    }
    if (list == StructureList::InitialUnknowns && kind != DependencyKind::Constant) {
      r.error("dependencies-kind", "2.4.8", location,
              "dependenciesKind " + std::string(toString(kind)) +
                  " in an InitialUnknown; only dependent and constant are allowed there");
      break;
    }
  }
}

// Checks that every element names a variable and its dependencies; returns the variables found,
// in list order.
std::vector<const Fmi3Variable*> checkList(const Fmi3ModelDescription& d, const Index& index,
                                           const std::vector<Fmi3Unknown>& unknowns, StructureList list, Report& r) {
  std::vector<const Fmi3Variable*> found;
  std::set<std::uint32_t> seen;
  for (std::size_t k = 0; k < unknowns.size(); ++k) {
    const Fmi3Unknown& u = unknowns[k];
    const std::string location = "ModelStructure/" + std::string(elementName(list)) + "[" + std::to_string(k + 1) +
                                 "] (valueReference " + std::to_string(u.valueReference) + ")";
    const Fmi3Variable* v = index.find(d, u.valueReference);
    if (!v) {
      r.error("unknown-reference", "2.4.8", location,
              "valueReference " + std::to_string(u.valueReference) + " names no variable");
      continue;
    }
    if (!seen.insert(u.valueReference).second) {
      if (list == StructureList::InitialUnknowns)
        r.error(
            "initial-unknowns", "2.4.8", location,
            quoted(v->name) + " is listed more than once; \"The resulting list is not allowed to have duplicates\"");
      else
        r.add("duplicate-unknown", "2.4.8", Severity::Warning, location,
              quoted(v->name) +
                  " is listed more than once (a warning: 2.4.8 forbids duplicates only in "
                  "InitialUnknown, but a value listed twice appears twice in the list's vector)");
    }
    found.push_back(v);
    checkDependencies(d, index, u, *v, list, location, r);

    const std::string what = quoted(v->name) + " (" + std::string(toString(v->type)) + ", causality " +
                             std::string(toString(v->causality)) + ", variability " +
                             std::string(toString(variabilityOf(*v))) + ")";
    const bool continuousFloat = isFloatType(v->type) && variabilityOf(*v) == Variability::Continuous;
    if (list == StructureList::Outputs && v->causality != Fmi3Causality::Output)
      r.error("outputs-only-outputs", "2.4.8", location,
              what + " is listed; \"every corresponding variable must have causality = output\"");
    if (list == StructureList::Derivatives && (!continuousFloat || !v->derivative))
      r.error("continuous-state-derivative", "2.4.8", location,
              what +
                  " is listed but is not a continuous float variable with the attribute derivative (\"All "
                  "variables listed in these elements must have attribute derivative\")");
    if (list == StructureList::ClockedStates &&
        (v->type == Fmi3Type::Clock || v->clocks.empty() || variabilityOf(*v) != Variability::Discrete))
      r.error("clocked-state", "2.4.8", location,
              what +
                  " is listed; \"All clocked states must have variability = discrete, must have the attribute "
                  "clocks, and must not be of type Clock\"");
    if (list == StructureList::EventIndicators && !continuousFloat)
      r.error("event-indicator", "2.4.8", location,
              what +
                  " is listed; \"Only continuous variables of type Float32 and Float64 can be referenced by "
                  "EventIndicator\"");
  }
  return found;
}

// 2.4.8, InitialUnknown: which variables must be listed, and which may be.
bool mustBeInitialUnknown(const Fmi3Variable& v, const Index& index, const std::set<std::uint32_t>& derivatives) {
  if (v.type == Fmi3Type::Clock) return false;  // a Clock has no initial value
  const Initial initial = initialOf(v);
  const bool unknownAtStart = initial == Initial::Approx || initial == Initial::Calculated;
  if (v.causality == Fmi3Causality::Output && v.clocks.empty() && unknownAtStart) return true;
  if (v.causality == Fmi3Causality::CalculatedParameter) return true;
  return (index.states.count(v.valueReference) || derivatives.count(v.valueReference)) && unknownAtStart;
}

void checkModelStructure(const Fmi3ModelDescription& d, const Index& index, Report& r) {
  const Fmi3ModelStructure& s = d.modelStructure;

  const std::vector<const Fmi3Variable*> outputs = checkList(d, index, s.outputs, StructureList::Outputs, r);
  for (std::size_t i = 0; i < d.modelVariables.size(); ++i) {
    const Fmi3Variable& v = d.modelVariables[i];
    if (v.causality == Fmi3Causality::Output && std::find(outputs.begin(), outputs.end(), &v) == outputs.end())
      r.error("outputs-complete", "2.4.8", variableLocation(i, v),
              "output " + quoted(v.name) +
                  " is missing from ModelStructure/Output (\"every variable with "
                  "causality = output must be listed here\")");
  }
  // 2.4.8 calls Output an "ordered list" and does not tie its order to ModelVariables.
  if (!std::is_sorted(outputs.begin(), outputs.end()))
    r.add("outputs-order", "2.4.8", Severity::Info, "ModelStructure/Output",
          "the Outputs are not in the order of ModelVariables (allowed: the list defines the order of the outputs)");

  const std::vector<const Fmi3Variable*> derivatives =
      checkList(d, index, s.continuousStateDerivatives, StructureList::Derivatives, r);
  checkList(d, index, s.clockedStates, StructureList::ClockedStates, r);
  checkList(d, index, s.eventIndicators, StructureList::EventIndicators, r);

  std::set<std::uint32_t> derivativeReferences;
  for (const Fmi3Variable* v : derivatives) derivativeReferences.insert(v->valueReference);
  const std::vector<const Fmi3Variable*> initial =
      checkList(d, index, s.initialUnknowns, StructureList::InitialUnknowns, r);
  for (const Fmi3Variable* v : initial) {
    const bool clocked = !v->clocks.empty();  // "clocked variables that the FMU wishes to initialize"
    if (!clocked && !mustBeInitialUnknown(*v, index, derivativeReferences))
      r.error("initial-unknowns", "2.4.8", "ModelStructure/InitialUnknown",
              quoted(v->name) + " (causality " + std::string(toString(v->causality)) + ", initial " +
                  std::string(toString(initialOf(*v))) +
                  ") is listed but is not an initial unknown: only outputs, continuous states and their derivatives "
                  "with initial approx or calculated, calculated parameters and clocked variables are");
  }
  for (std::size_t i = 0; i < d.modelVariables.size(); ++i) {
    const Fmi3Variable& v = d.modelVariables[i];
    if (mustBeInitialUnknown(v, index, derivativeReferences) &&
        std::find(initial.begin(), initial.end(), &v) == initial.end())
      r.error("initial-unknowns", "2.4.8", variableLocation(i, v),
              quoted(v.name) + " (causality " + std::string(toString(v.causality)) + ", initial " +
                  std::string(toString(initialOf(v))) + ") is missing from ModelStructure/InitialUnknown");
  }
}

}  // namespace fmi3_rules
}  // namespace

std::vector<Finding> checkFmi3Rules(const Fmi3ModelDescription& description) {
  // Qualified names: a using-directive would make them clash with rules.cpp's in a unity build.
  namespace r3 = fmi3_rules;
  r3::Report report;
  const r3::Index index = r3::indexOf(description);
  r3::checkRoot(description, report);
  r3::checkInterfaces(description, report);
  r3::checkUnits(description, report);
  r3::checkLogCategories(description, report);
  r3::checkDefaultExperiment(description, report);
  r3::checkVariables(description, index, report);
  r3::checkModelStructure(description, index, report);
  return report.take();
}

}  // namespace flexarm::md

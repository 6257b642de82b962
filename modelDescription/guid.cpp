#include "modelDescription/guid.hpp"

#include <cstdint>
#include <optional>
#include <string_view>

#include "modelDescription/lexical.hpp"
#include "modelDescription/sha1.hpp"

namespace flexarm::md {

namespace {

// Writes "key=<length>:<value>\n" records; an absent optional is "key!\n", so that absent and
// empty differ and no value can imitate a following record.
class CanonicalText {
 public:
  void text(std::string_view key, std::string_view value) {
    out_ += key;
    out_ += '=';
    out_ += std::to_string(value.size());
    out_ += ':';
    out_ += value;
    out_ += '\n';
  }
  void absent(std::string_view key) {
    out_ += key;
    out_ += "!\n";
  }
  void flag(std::string_view key, bool value) { text(key, value ? "true" : "false"); }
  void number(std::string_view key, double value) { text(key, formatDouble17(value)); }
  void integer(std::string_view key, std::int64_t value) { text(key, std::to_string(value)); }
  void optionalNumber(std::string_view key, const std::optional<double>& value) {
    value ? number(key, *value) : absent(key);
  }
  template <typename Int>
  void optionalInteger(std::string_view key, const std::optional<Int>& value) {
    value ? integer(key, static_cast<std::int64_t>(*value)) : absent(key);
  }
  void optionalText(std::string_view key, const std::optional<std::string>& value) {
    value ? text(key, *value) : absent(key);
  }
  // Opens a list: its length first, so that list boundaries are unambiguous.
  void count(std::string_view key, std::size_t n) { integer(key, static_cast<std::int64_t>(n)); }

  const std::string& str() const { return out_; }

 private:
  std::string out_;
};

void addCoSimulation(CanonicalText& c, const std::optional<CoSimulationCapabilities>& cs) {
  if (!cs) return c.absent("CoSimulation");
  c.text("CoSimulation.modelIdentifier", cs->modelIdentifier);
  c.flag("needsExecutionTool", cs->needsExecutionTool);
  c.flag("canHandleVariableCommunicationStepSize", cs->canHandleVariableCommunicationStepSize);
  c.flag("canInterpolateInputs", cs->canInterpolateInputs);
  c.integer("maxOutputDerivativeOrder", cs->maxOutputDerivativeOrder);
  c.flag("canRunAsynchronuously", cs->canRunAsynchronuously);
  c.flag("canBeInstantiatedOnlyOncePerProcess", cs->canBeInstantiatedOnlyOncePerProcess);
  c.flag("canNotUseMemoryManagementFunctions", cs->canNotUseMemoryManagementFunctions);
  c.flag("canGetAndSetFMUstate", cs->canGetAndSetFMUstate);
  c.flag("canSerializeFMUstate", cs->canSerializeFMUstate);
  c.flag("providesDirectionalDerivative", cs->providesDirectionalDerivative);
}

void addUnits(CanonicalText& c, const std::vector<Unit>& units) {
  c.count("UnitDefinitions", units.size());
  for (const Unit& unit : units) {
    c.text("Unit.name", unit.name);
    if (unit.baseUnit) {
      const BaseUnit& b = *unit.baseUnit;
      c.integer("kg", b.kg);
      c.integer("m", b.m);
      c.integer("s", b.s);
      c.integer("A", b.A);
      c.integer("K", b.K);
      c.integer("mol", b.mol);
      c.integer("cd", b.cd);
      c.integer("rad", b.rad);
      c.number("BaseUnit.factor", b.factor);
      c.number("BaseUnit.offset", b.offset);
    } else {
      c.absent("BaseUnit");
    }
    c.count("DisplayUnits", unit.displayUnits.size());
    for (const DisplayUnit& d : unit.displayUnits) {
      c.text("DisplayUnit.name", d.name);
      c.number("DisplayUnit.factor", d.factor);
      c.number("DisplayUnit.offset", d.offset);
    }
  }
}

void addTypes(CanonicalText& c, const std::vector<SimpleType>& types) {
  c.count("TypeDefinitions", types.size());
  for (const SimpleType& t : types) {
    c.text("SimpleType.name", t.name);
    c.text("description", t.description);
    c.text("type", toString(t.type));
    c.text("quantity", t.quantity);
    c.text("unit", t.unit);
    c.text("displayUnit", t.displayUnit);
    c.flag("relativeQuantity", t.relativeQuantity);
    c.optionalNumber("min", t.min);
    c.optionalNumber("max", t.max);
    c.optionalNumber("nominal", t.nominal);
    c.flag("unbounded", t.unbounded);
    c.optionalInteger("integerMin", t.integerMin);
    c.optionalInteger("integerMax", t.integerMax);
    c.count("Items", t.items.size());
    for (const EnumerationItem& item : t.items) {
      c.text("Item.name", item.name);
      c.integer("Item.value", item.value);
      c.text("Item.description", item.description);
    }
  }
}

void addVariable(CanonicalText& c, const ScalarVariable& v) {
  c.text("ScalarVariable.name", v.name);
  c.integer("valueReference", v.valueReference);
  c.text("description", v.description);
  c.text("type", toString(v.type));
  c.text("causality", toString(v.causality));
  c.text("variability", toString(v.variability));
  c.text("initial", toString(v.initial));
  if (v.canHandleMultipleSetPerTimeInstant)
    c.flag("canHandleMultipleSetPerTimeInstant", *v.canHandleMultipleSetPerTimeInstant);
  else
    c.absent("canHandleMultipleSetPerTimeInstant");
  c.text("declaredType", v.declaredType);
  c.text("quantity", v.quantity);
  c.text("unit", v.unit);
  c.text("displayUnit", v.displayUnit);
  c.flag("relativeQuantity", v.relativeQuantity);
  c.optionalNumber("min", v.min);
  c.optionalNumber("max", v.max);
  c.optionalNumber("nominal", v.nominal);
  c.flag("unbounded", v.unbounded);
  c.optionalInteger("integerMin", v.integerMin);
  c.optionalInteger("integerMax", v.integerMax);
  c.optionalText("start", v.start);
  c.optionalInteger("derivative", v.derivative);
  c.flag("reinit", v.reinit);
}

void addUnknowns(CanonicalText& c, std::string_view list, const std::vector<Unknown>& unknowns) {
  c.count(list, unknowns.size());
  for (const Unknown& u : unknowns) {
    c.integer("Unknown.index", u.index);
    if (u.dependencies) {
      c.count("dependencies", u.dependencies->size());
      for (const std::uint32_t d : *u.dependencies) c.integer("dependency", d);
    } else {
      c.absent("dependencies");
    }
    if (u.dependenciesKind) {
      c.count("dependenciesKind", u.dependenciesKind->size());
      for (const DependencyKind k : *u.dependenciesKind) c.text("kind", toString(k));
    } else {
      c.absent("dependenciesKind");
    }
  }
}

}  // namespace

std::string canonicalInterfaceText(const ModelDescription& d) {
  CanonicalText c;
  // The version of this canonical form. 2: generationTool left out; it names the commit the FMU
  // was built from (common/build_version.hpp), which is no part of the interface, and a GUID that
  // changed with every commit would defeat the importers' caches keyed by GUID.
  c.text("flexarm-md-guid", "2");
  c.text("fmiVersion", d.fmiVersion);
  c.text("modelName", d.modelName);
  c.text("description", d.description);
  c.text("author", d.author);
  c.text("version", d.version);
  c.text("copyright", d.copyright);
  c.text("license", d.license);
  c.text("variableNamingConvention", toString(d.variableNamingConvention));
  c.optionalInteger("numberOfEventIndicators", d.numberOfEventIndicators);
  if (d.modelExchange)
    c.text("ModelExchange.modelIdentifier", d.modelExchange->modelIdentifier);
  else
    c.absent("ModelExchange");
  addCoSimulation(c, d.coSimulation);
  addUnits(c, d.units);
  addTypes(c, d.typeDefinitions);
  c.count("LogCategories", d.logCategories.size());
  for (const LogCategory& category : d.logCategories) {
    c.text("Category.name", category.name);
    c.text("Category.description", category.description);
  }
  c.optionalNumber("startTime", d.defaultExperiment.startTime);
  c.optionalNumber("stopTime", d.defaultExperiment.stopTime);
  c.optionalNumber("tolerance", d.defaultExperiment.tolerance);
  c.optionalNumber("stepSize", d.defaultExperiment.stepSize);
  c.count("ModelVariables", d.modelVariables.size());
  for (const ScalarVariable& v : d.modelVariables) addVariable(c, v);
  addUnknowns(c, "Outputs", d.modelStructure.outputs);
  addUnknowns(c, "Derivatives", d.modelStructure.derivatives);
  addUnknowns(c, "InitialUnknowns", d.modelStructure.initialUnknowns);
  return c.str();
}

std::string computeGuid(const ModelDescription& description) {
  const std::string hex = toHex(sha1(canonicalInterfaceText(description)));
  // 8-4-4-4-12 hex digits in braces. Appended piece by piece: GCC 12 at -O3 warns falsely
  // (-Wrestrict) on the chain of operator+ that would say the same.
  std::string guid;
  guid.reserve(38);
  guid.push_back('{');
  guid.append(hex, 0, 8).push_back('-');
  guid.append(hex, 8, 4).push_back('-');
  guid.append(hex, 12, 4).push_back('-');
  guid.append(hex, 16, 4).push_back('-');
  guid.append(hex, 20, 12).push_back('}');
  return guid;
}

}  // namespace flexarm::md

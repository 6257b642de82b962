#include "modelDescription/writer.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "common/error.hpp"
#include "modelDescription/lexical.hpp"
#include "modelDescription/xml_support.hpp"
#include "modelDescription/unit_definitions_writer.hpp"
#include "modelDescription/xml_text_writer.hpp"

namespace flexarm::md {

namespace {

using Writer = xml::TextWriter;

void writeRoot(Writer& w, const ModelDescription& d) {
  w.start("fmiModelDescription");
  w.text("fmiVersion", d.fmiVersion);
  w.text("modelName", d.modelName);
  w.text("guid", d.guid);
  w.nonEmpty("description", d.description);
  w.nonEmpty("author", d.author);
  w.nonEmpty("version", d.version);
  w.nonEmpty("copyright", d.copyright);
  w.nonEmpty("license", d.license);
  w.nonEmpty("generationTool", d.generationTool);
  w.nonEmpty("generationDateAndTime", d.generationDateAndTime);
  w.text("variableNamingConvention", toString(d.variableNamingConvention));
  w.integer("numberOfEventIndicators", d.numberOfEventIndicators);
}

void writeCoSimulation(Writer& w, const CoSimulationCapabilities& cs) {
  w.start("CoSimulation");
  w.text("modelIdentifier", cs.modelIdentifier);
  w.flag("needsExecutionTool", cs.needsExecutionTool);
  w.flag("canHandleVariableCommunicationStepSize", cs.canHandleVariableCommunicationStepSize);
  w.flag("canInterpolateInputs", cs.canInterpolateInputs);
  w.integer("maxOutputDerivativeOrder", cs.maxOutputDerivativeOrder);
  w.flag("canRunAsynchronuously", cs.canRunAsynchronuously);
  w.flag("canBeInstantiatedOnlyOncePerProcess", cs.canBeInstantiatedOnlyOncePerProcess);
  w.flag("canNotUseMemoryManagementFunctions", cs.canNotUseMemoryManagementFunctions);
  w.flag("canGetAndSetFMUstate", cs.canGetAndSetFMUstate);
  w.flag("canSerializeFMUstate", cs.canSerializeFMUstate);
  w.flag("providesDirectionalDerivative", cs.providesDirectionalDerivative);
  w.end();
}

void writeTypes(Writer& w, const std::vector<SimpleType>& types) {
  if (types.empty()) return;
  w.start("TypeDefinitions");
  for (const SimpleType& t : types) {
    w.at("type '" + t.name + "'");
    w.start("SimpleType");
    w.text("name", t.name);
    w.nonEmpty("description", t.description);
    const std::string typeName(toString(t.type));
    w.start(typeName.c_str());
    switch (t.type) {
      case VariableType::Real:
        w.nonEmpty("quantity", t.quantity);
        w.nonEmpty("unit", t.unit);
        w.nonEmpty("displayUnit", t.displayUnit);
        w.trueOnly("relativeQuantity", t.relativeQuantity);
        w.number("min", t.min);
        w.number("max", t.max);
        w.number("nominal", t.nominal);
        w.trueOnly("unbounded", t.unbounded);
        break;
      case VariableType::Integer:
        w.nonEmpty("quantity", t.quantity);
        w.integer("min", t.integerMin);
        w.integer("max", t.integerMax);
        break;
      case VariableType::Enumeration:
        w.nonEmpty("quantity", t.quantity);
        for (const EnumerationItem& item : t.items) {
          w.start("Item");
          w.text("name", item.name);
          w.integer("value", item.value);
          w.nonEmpty("description", item.description);
          w.end();
        }
        break;
      default:
        break;
    }
    w.end();
    w.end();
  }
  w.end();
}

void writeLogCategories(Writer& w, const std::vector<LogCategory>& categories) {
  if (categories.empty()) return;
  w.start("LogCategories");
  for (const LogCategory& category : categories) {
    w.at("log category '" + category.name + "'");
    w.start("Category");
    w.text("name", category.name);
    w.nonEmpty("description", category.description);
    w.end();
  }
  w.end();
}

void writeDefaultExperiment(Writer& w, const DefaultExperiment& e) {
  if (e.empty()) return;
  w.at("DefaultExperiment");
  w.start("DefaultExperiment");
  w.number("startTime", e.startTime);
  w.number("stopTime", e.stopTime);
  w.number("tolerance", e.tolerance);
  w.number("stepSize", e.stepSize);
  w.end();
}

void writeVariable(Writer& w, const ScalarVariable& v) {
  w.at("variable '" + v.name + "'");
  w.start("ScalarVariable");
  w.text("name", v.name);
  w.integer("valueReference", v.valueReference);
  w.nonEmpty("description", v.description);
  w.text("causality", toString(v.causality));
  w.text("variability", toString(v.variability));
  if (v.initial != Initial::Unset) w.text("initial", toString(v.initial));
  if (v.canHandleMultipleSetPerTimeInstant)
    w.flag("canHandleMultipleSetPerTimeInstant", *v.canHandleMultipleSetPerTimeInstant);

  const std::string typeName(toString(v.type));
  w.start(typeName.c_str());
  w.nonEmpty("declaredType", v.declaredType);
  switch (v.type) {
    case VariableType::Real:
      w.nonEmpty("quantity", v.quantity);
      w.nonEmpty("unit", v.unit);
      w.nonEmpty("displayUnit", v.displayUnit);
      w.trueOnly("relativeQuantity", v.relativeQuantity);
      w.number("min", v.min);
      w.number("max", v.max);
      w.number("nominal", v.nominal);
      w.trueOnly("unbounded", v.unbounded);
      break;
    case VariableType::Integer:
    case VariableType::Enumeration:
      w.nonEmpty("quantity", v.quantity);
      w.integer("min", v.integerMin);
      w.integer("max", v.integerMax);
      break;
    default:
      break;
  }
  if (v.start) w.text("start", *v.start);
  if (v.type == VariableType::Real) {
    w.integer("derivative", v.derivative);
    w.trueOnly("reinit", v.reinit);
  }
  w.end();
  w.end();
}

std::string joined(const std::vector<std::uint32_t>& indices) {
  std::string text;
  for (const std::uint32_t i : indices) {
    if (!text.empty()) text += ' ';
    text += std::to_string(i);
  }
  return text;
}

std::string joined(const std::vector<DependencyKind>& kinds) {
  std::string text;
  for (const DependencyKind k : kinds) {
    if (!text.empty()) text += ' ';
    text += toString(k);
  }
  return text;
}

void writeUnknowns(Writer& w, const char* list, const std::vector<Unknown>& unknowns) {
  if (unknowns.empty()) return;
  w.at(std::string("ModelStructure/") + list);
  w.start(list);
  for (const Unknown& u : unknowns) {
    w.start("Unknown");
    w.integer("index", u.index);
    if (u.dependencies) w.text("dependencies", joined(*u.dependencies));
    if (u.dependenciesKind) w.text("dependenciesKind", joined(*u.dependenciesKind));
    w.end();
  }
  w.end();
}

}  // namespace

std::string writeModelDescriptionXml(const ModelDescription& d) {
  xml::initialiseLibxml2();
  Writer w;
  writeRoot(w, d);
  if (d.modelExchange) {
    w.start("ModelExchange");
    w.text("modelIdentifier", d.modelExchange->modelIdentifier);
    w.end();
  }
  if (d.coSimulation) writeCoSimulation(w, *d.coSimulation);
  xml::writeUnitDefinitions(w, d.units);
  writeTypes(w, d.typeDefinitions);
  writeLogCategories(w, d.logCategories);
  writeDefaultExperiment(w, d.defaultExperiment);
  w.start("ModelVariables");
  for (const ScalarVariable& v : d.modelVariables) writeVariable(w, v);
  w.end();
  w.start("ModelStructure");
  writeUnknowns(w, "Outputs", d.modelStructure.outputs);
  writeUnknowns(w, "Derivatives", d.modelStructure.derivatives);
  writeUnknowns(w, "InitialUnknowns", d.modelStructure.initialUnknowns);
  w.end();
  w.end();
  return w.finish();
}

}  // namespace flexarm::md

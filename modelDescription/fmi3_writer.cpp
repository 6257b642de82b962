#include "modelDescription/fmi3_writer.hpp"

#include "modelDescription/xml_support.hpp"
#include "modelDescription/unit_definitions_writer.hpp"
#include "modelDescription/xml_text_writer.hpp"

namespace flexarm::md {

namespace {

using Fmi3TextWriter = xml::TextWriter;

void writeFmi3Root(Fmi3TextWriter& w, const Fmi3Export& d) {
  w.start("fmiModelDescription");
  w.text("fmiVersion", "3.0");
  w.text("modelName", d.modelName);
  w.text("instantiationToken", d.instantiationToken);
  w.nonEmpty("description", d.description);
  w.nonEmpty("author", d.author);
  w.nonEmpty("version", d.version);
  w.nonEmpty("copyright", d.copyright);
  w.nonEmpty("license", d.license);
  w.nonEmpty("generationTool", d.generationTool);
  w.text("variableNamingConvention", toString(d.variableNamingConvention));
}

// Section 4.4 and the common attributes of 2.4.2; flags at their default (false) are left out.
void writeFmi3CoSimulation(Fmi3TextWriter& w, const Fmi3ExportCoSimulation& cs) {
  w.start("CoSimulation");
  w.text("modelIdentifier", cs.modelIdentifier);
  w.trueOnly("needsExecutionTool", cs.needsExecutionTool);
  w.trueOnly("canBeInstantiatedOnlyOncePerProcess", cs.canBeInstantiatedOnlyOncePerProcess);
  w.trueOnly("canGetAndSetFMUState", cs.canGetAndSetFMUState);
  w.trueOnly("canSerializeFMUState", cs.canSerializeFMUState);
  w.trueOnly("providesDirectionalDerivatives", cs.providesDirectionalDerivatives);
  w.trueOnly("providesAdjointDerivatives", cs.providesAdjointDerivatives);
  w.trueOnly("canHandleVariableCommunicationStepSize", cs.canHandleVariableCommunicationStepSize);
  if (cs.maxOutputDerivativeOrder > 0) w.integer("maxOutputDerivativeOrder", cs.maxOutputDerivativeOrder);
  w.trueOnly("mightReturnEarlyFromDoStep", cs.mightReturnEarlyFromDoStep);
  w.trueOnly("hasEventMode", cs.hasEventMode);
  w.end();
}

// Section 2.4.4: one element per type, named <Type>Type (Float64Type, Int32Type, EnumerationType, ...).
void writeFmi3Types(Fmi3TextWriter& w, const std::vector<SimpleType>& types) {
  if (types.empty()) return;
  w.start("TypeDefinitions");
  for (const SimpleType& t : types) {
    w.at("type '" + t.name + "'");
    const std::string element = std::string(t.type == VariableType::Real      ? "Float64"
                                             : t.type == VariableType::Integer ? "Int32"
                                                                               : toString(t.type)) +
                                "Type";
    w.start(element.c_str());
    w.text("name", t.name);
    w.nonEmpty("description", t.description);
    switch (t.type) {
      case VariableType::Real:
        w.nonEmpty("quantity", t.quantity);
        w.nonEmpty("unit", t.unit);
        w.nonEmpty("displayUnit", t.displayUnit);
        w.trueOnly("relativeQuantity", t.relativeQuantity);
        w.trueOnly("unbounded", t.unbounded);
        w.number("min", t.min);
        w.number("max", t.max);
        w.number("nominal", t.nominal);
        break;
      case VariableType::Integer:
      case VariableType::Enumeration:
        w.nonEmpty("quantity", t.quantity);
        w.integer("min", t.integerMin);
        w.integer("max", t.integerMax);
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
  }
  w.end();
}

void writeFmi3LogCategories(Fmi3TextWriter& w, const std::vector<LogCategory>& categories) {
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

void writeFmi3DefaultExperiment(Fmi3TextWriter& w, const DefaultExperiment& e) {
  if (e.empty()) return;
  w.at("DefaultExperiment");
  w.start("DefaultExperiment");
  w.number("startTime", e.startTime);
  w.number("stopTime", e.stopTime);
  w.number("tolerance", e.tolerance);
  w.number("stepSize", e.stepSize);
  w.end();
}

std::string joinedFmi3(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : " ") + item;
  return text;
}

// Section 2.4.7: attributes in the schema's order of attribute groups (any order is valid XML).
void writeFmi3Variable(Fmi3TextWriter& w, const Fmi3ExportVariable& v) {
  w.at("variable '" + v.name + "'");
  const std::string element(toString(v.type));
  w.start(element.c_str());
  w.text("name", v.name);
  w.integer("valueReference", v.valueReference);
  w.nonEmpty("description", v.description);
  w.text("causality", toString(v.causality));
  w.text("variability", toString(v.variability));
  w.nonEmpty("declaredType", v.declaredType);
  if (v.initial != Initial::Unset) w.text("initial", toString(v.initial));
  switch (v.type) {
    case Fmi3ExportType::Float64:
      w.nonEmpty("unit", v.unit);
      w.nonEmpty("displayUnit", v.displayUnit);
      w.number("min", v.min);
      w.number("max", v.max);
      break;
    case Fmi3ExportType::Int32:
    case Fmi3ExportType::Enumeration:
      w.integer("min", v.integerMin);
      w.integer("max", v.integerMax);
      break;
    case Fmi3ExportType::Clock:
      w.text("intervalVariability", "fixed");
      w.number("intervalDecimal", v.intervalDecimal);
      break;
    default:
      break;
  }
  // String start values are <Start value=".."/> children; every other type's a list attribute.
  if (!v.start.empty() && v.type != Fmi3ExportType::String) w.text("start", joinedFmi3(v.start));
  if (v.extent) {
    w.start("Dimension");
    w.integer("start", *v.extent);
    w.end();
  }
  if (v.type == Fmi3ExportType::String)
    for (const std::string& s : v.start) {
      w.start("Start");
      w.text("value", s);
      w.end();
    }
  w.end();
}

std::string joinedFmi3(const std::vector<std::uint32_t>& references) {
  std::string text;
  for (const std::uint32_t r : references) text += (text.empty() ? "" : " ") + std::to_string(r);
  return text;
}

void writeFmi3Unknowns(Fmi3TextWriter& w, const char* element, const std::vector<Fmi3ExportUnknown>& unknowns) {
  w.at(std::string("ModelStructure/") + element);
  for (const Fmi3ExportUnknown& u : unknowns) {
    w.start(element);
    w.integer("valueReference", u.valueReference);
    w.text("dependencies", joinedFmi3(u.dependencies));
    w.text("dependenciesKind", joinedFmi3(std::vector<std::string>(u.dependencies.size(), "dependent")));
    w.end();
  }
}

}  // namespace

std::string writeFmi3ModelDescriptionXml(const Fmi3Export& d) {
  xml::initialiseLibxml2();
  Fmi3TextWriter w;
  writeFmi3Root(w, d);
  writeFmi3CoSimulation(w, d.coSimulation);
  xml::writeUnitDefinitions(w, d.units);
  writeFmi3Types(w, d.typeDefinitions);
  writeFmi3LogCategories(w, d.logCategories);
  writeFmi3DefaultExperiment(w, d.defaultExperiment);
  w.start("ModelVariables");
  for (const Fmi3ExportVariable& v : d.variables) writeFmi3Variable(w, v);
  w.end();
  w.start("ModelStructure");
  writeFmi3Unknowns(w, "Output", d.outputs);
  writeFmi3Unknowns(w, "InitialUnknown", d.initialUnknowns);
  w.end();
  w.end();
  return w.finish();
}

}  // namespace flexarm::md

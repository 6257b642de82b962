#include "modelDescription/parser.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "modelDescription/lexical.hpp"
#include "modelDescription/xml_attributes.hpp"
#include "modelDescription/xml_support.hpp"

namespace flexarm::md {

namespace {

using xml::Attributes;
using xml::childElements;
using xml::fail;
using xml::isElement;
using xml::nameOf;

// Real attributes shared by ScalarVariable/Real and SimpleType/Real (fmi2RealAttributes).
template <typename Target>
void readRealAttributes(const Attributes& a, Target& t) {
  t.quantity = a.text("quantity");
  t.unit = a.text("unit");
  t.displayUnit = a.text("displayUnit");
  t.relativeQuantity = a.boolOr("relativeQuantity", false);
  t.min = a.optionalDouble("min");
  t.max = a.optionalDouble("max");
  t.nominal = a.optionalDouble("nominal");
  t.unbounded = a.boolOr("unbounded", false);
}

// Integer attributes shared by Integer and Enumeration (fmi2IntegerAttributes).
template <typename Target>
void readIntegerAttributes(const Attributes& a, Target& t) {
  t.quantity = a.text("quantity");
  t.integerMin = a.optionalInt("min");
  t.integerMax = a.optionalInt("max");
}

// The one child that gives the type: Real, Integer, Boolean, String or Enumeration.
const xmlNode* typeElement(const xmlNode* parent, VariableType& type) {
  for (const xmlNode* c : childElements(parent)) {
    for (const char* name : {"Real", "Integer", "Boolean", "String", "Enumeration"})
      if (isElement(c, name)) {
        type = fromString<VariableType>(name);
        return c;
      }
  }
  fail(parent, "<" + nameOf(parent) + "> has no Real, Integer, Boolean, String or Enumeration element");
}

CoSimulationCapabilities readCoSimulation(const xmlNode* node) {
  const Attributes a(node);
  CoSimulationCapabilities cs;
  cs.modelIdentifier = a.required("modelIdentifier");
  cs.needsExecutionTool = a.boolOr("needsExecutionTool", false);
  cs.canHandleVariableCommunicationStepSize = a.boolOr("canHandleVariableCommunicationStepSize", false);
  cs.canInterpolateInputs = a.boolOr("canInterpolateInputs", false);
  cs.maxOutputDerivativeOrder = a.optionalUnsigned("maxOutputDerivativeOrder").value_or(0);
  cs.canRunAsynchronuously = a.boolOr("canRunAsynchronuously", false);
  cs.canBeInstantiatedOnlyOncePerProcess = a.boolOr("canBeInstantiatedOnlyOncePerProcess", false);
  cs.canNotUseMemoryManagementFunctions = a.boolOr("canNotUseMemoryManagementFunctions", false);
  cs.canGetAndSetFMUstate = a.boolOr("canGetAndSetFMUstate", false);
  cs.canSerializeFMUstate = a.boolOr("canSerializeFMUstate", false);
  cs.providesDirectionalDerivative = a.boolOr("providesDirectionalDerivative", false);
  return cs;
}

Unit readUnit(const xmlNode* node) {
  const Attributes a(node);
  Unit unit;
  unit.name = a.required("name");
  for (const xmlNode* c : childElements(node)) {
    const Attributes ca(c);
    if (isElement(c, "BaseUnit")) {
      BaseUnit b;
      b.kg = ca.intOr("kg", 0);
      b.m = ca.intOr("m", 0);
      b.s = ca.intOr("s", 0);
      b.A = ca.intOr("A", 0);
      b.K = ca.intOr("K", 0);
      b.mol = ca.intOr("mol", 0);
      b.cd = ca.intOr("cd", 0);
      b.rad = ca.intOr("rad", 0);
      b.factor = ca.doubleOr("factor", 1.0);
      b.offset = ca.doubleOr("offset", 0.0);
      unit.baseUnit = b;
    } else if (isElement(c, "DisplayUnit")) {
      unit.displayUnits.push_back(
          DisplayUnit{ca.required("name"), ca.doubleOr("factor", 1.0), ca.doubleOr("offset", 0.0)});
    }
  }
  return unit;
}

SimpleType readSimpleType(const xmlNode* node) {
  const Attributes a(node);
  SimpleType t;
  t.name = a.required("name");
  t.description = a.text("description");
  const xmlNode* typeNode = typeElement(node, t.type);
  const Attributes ta(typeNode);
  if (t.type == VariableType::Real) readRealAttributes(ta, t);
  if (t.type == VariableType::Integer) readIntegerAttributes(ta, t);
  if (t.type == VariableType::Enumeration) {
    t.quantity = ta.text("quantity");
    for (const xmlNode* item : childElements(typeNode))
      if (isElement(item, "Item")) {
        const Attributes ia(item);
        const std::string itemName = ia.required("name");
        ia.required("value");
        t.items.push_back(EnumerationItem{itemName, *ia.optionalInt("value"), ia.text("description")});
      }
  }
  return t;
}

ScalarVariable readVariable(const xmlNode* node) {
  const Attributes a(node);
  ScalarVariable v;
  v.name = a.required("name");
  v.valueReference = a.requiredUnsigned("valueReference");
  v.description = a.text("description");
  v.causality = a.enumeration("causality", Causality::Local);
  v.variability = a.enumeration("variability", Variability::Continuous);
  v.initial = a.enumeration("initial", Initial::Unset);
  v.canHandleMultipleSetPerTimeInstant = a.optionalBool("canHandleMultipleSetPerTimeInstant");

  const xmlNode* typeNode = typeElement(node, v.type);
  const Attributes ta(typeNode);
  v.declaredType = ta.text("declaredType");
  v.start = ta.optional("start");
  // Only xs:string keeps its white space; the other start types collapse it.
  if (v.start && v.type != VariableType::String) v.start = std::string(trimXmlSpace(*v.start));
  switch (v.type) {
    case VariableType::Real:
      readRealAttributes(ta, v);
      v.derivative = ta.optionalUnsigned("derivative");
      v.reinit = ta.boolOr("reinit", false);
      break;
    case VariableType::Integer:
    case VariableType::Enumeration:
      readIntegerAttributes(ta, v);
      break;
    default:
      break;
  }
  return v;
}

Unknown readUnknown(const xmlNode* node) {
  const Attributes a(node);
  Unknown u;
  u.index = a.requiredUnsigned("index");
  if (const auto items = a.list("dependencies")) {
    u.dependencies.emplace();
    for (const std::string& item : *items) {
      const std::optional<std::uint32_t> index = parseUint32(item);
      if (!index) fail(node, "dependencies of <Unknown> contains '" + item + "', not a ScalarVariable index");
      u.dependencies->push_back(*index);
    }
  }
  if (const auto items = a.list("dependenciesKind")) {
    u.dependenciesKind.emplace();
    for (const std::string& item : *items) {
      try {
        u.dependenciesKind->push_back(fromString<DependencyKind>(item));
      } catch (const Error& e) {
        fail(node, std::string("<Unknown>: ") + e.what());
      }
    }
  }
  return u;
}

std::vector<Unknown> readUnknowns(const xmlNode* list) {
  std::vector<Unknown> unknowns;
  for (const xmlNode* c : childElements(list))
    if (isElement(c, "Unknown")) unknowns.push_back(readUnknown(c));
  return unknowns;
}

void readRoot(const xmlNode* root, ModelDescription& d) {
  const Attributes a(root);
  d.modelName = a.required("modelName");
  d.guid = a.required("guid");
  d.description = a.text("description");
  d.author = a.text("author");
  d.version = a.text("version");
  d.copyright = a.text("copyright");
  d.license = a.text("license");
  d.generationTool = a.text("generationTool");
  d.generationDateAndTime = a.text("generationDateAndTime");
  d.variableNamingConvention = a.enumeration("variableNamingConvention", NamingConvention::Flat);
  d.numberOfEventIndicators = a.optionalUnsigned("numberOfEventIndicators");
}

// FMI 1.0 and 3.0 files also have the root fmiModelDescription; reading fmiVersion first lets an
// importer say which version it was given.
void checkVersion(const xmlNode* root, ModelDescription& d) {
  if (!isElement(root, "fmiModelDescription"))
    fail(root, "the root element is <" + nameOf(root) + ">, not <fmiModelDescription>: not an FMI model description");
  const std::optional<std::string> version = Attributes(root).optional("fmiVersion");
  if (!version) fail(root, "<fmiModelDescription> is missing the required attribute fmiVersion");
  if (*version != "2.0") fail(root, "FMI version " + *version + " is not supported: only 2.0");
  d.fmiVersion = *version;
}

}  // namespace

ModelDescription parseModelDescription(const std::string& xmlText) {
  const xml::DocPtr doc = xml::readHardened(xmlText, "modelDescription.xml");
  const xmlNode* root = xmlDocGetRootElement(doc.get());

  ModelDescription d;
  checkVersion(root, d);
  readRoot(root, d);
  bool sawModelVariables = false;
  for (const xmlNode* c : childElements(root)) {
    if (isElement(c, "ModelExchange")) {
      d.modelExchange = ModelExchangeInterface{Attributes(c).required("modelIdentifier")};
    } else if (isElement(c, "CoSimulation")) {
      d.coSimulation = readCoSimulation(c);
    } else if (isElement(c, "UnitDefinitions")) {
      for (const xmlNode* u : childElements(c))
        if (isElement(u, "Unit")) d.units.push_back(readUnit(u));
    } else if (isElement(c, "TypeDefinitions")) {
      for (const xmlNode* t : childElements(c))
        if (isElement(t, "SimpleType")) d.typeDefinitions.push_back(readSimpleType(t));
    } else if (isElement(c, "LogCategories")) {
      for (const xmlNode* category : childElements(c))
        if (isElement(category, "Category")) {
          const Attributes ca(category);
          d.logCategories.push_back(LogCategory{ca.required("name"), ca.text("description")});
        }
    } else if (isElement(c, "DefaultExperiment")) {
      const Attributes ea(c);
      d.defaultExperiment = DefaultExperiment{ea.optionalDouble("startTime"), ea.optionalDouble("stopTime"),
                                              ea.optionalDouble("tolerance"), ea.optionalDouble("stepSize")};
    } else if (isElement(c, "ModelVariables")) {
      sawModelVariables = true;
      for (const xmlNode* v : childElements(c))
        if (isElement(v, "ScalarVariable")) d.modelVariables.push_back(readVariable(v));
    } else if (isElement(c, "ModelStructure")) {
      for (const xmlNode* list : childElements(c)) {
        if (isElement(list, "Outputs")) d.modelStructure.outputs = readUnknowns(list);
        if (isElement(list, "Derivatives")) d.modelStructure.derivatives = readUnknowns(list);
        if (isElement(list, "InitialUnknowns")) d.modelStructure.initialUnknowns = readUnknowns(list);
      }
    }
    // Anything else (VendorAnnotations, a later version's elements) is ignored, as 2.2.6 intends.
  }
  if (!sawModelVariables) fail(root, "<fmiModelDescription> has no ModelVariables element");
  return d;
}

ModelDescription parseModelDescriptionFile(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(ErrorCode::Io, path.string() + ": cannot read: " + ec.message());
  if (size > xml::kMaxDocumentBytes)
    throw Error(ErrorCode::Parse,
                path.string() + ": document is " + std::to_string(size) + " bytes, larger than the limit of 64 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) throw Error(ErrorCode::Io, path.string() + ": cannot open");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw Error(ErrorCode::Io, path.string() + ": cannot read");
  try {
    return parseModelDescription(text);
  } catch (const Error& e) {
    throw Error(e.code(), path.string() + ": " + e.what());
  }
}

}  // namespace flexarm::md

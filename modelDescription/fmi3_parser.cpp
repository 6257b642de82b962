#include "modelDescription/fmi3_parser.hpp"

#include <charconv>
#include <cstdint>
#include <optional>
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

// A namespace of its own: the unity builds (the cross builds) compile this file in one unit with
// parser.cpp, whose FMI 2.0 helpers have the same names.
namespace fmi3_reading {

const xmlNode* rootOf(const xml::DocPtr& doc) {
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!isElement(root, "fmiModelDescription"))
    fail(root, "the root element is <" + nameOf(root) + ">, not <fmiModelDescription>: not an FMI model description");
  return root;
}

std::uint32_t valueReferenceOf(const xmlNode* node, const std::string& text) {
  const std::optional<std::uint32_t> value = parseUint32(text);
  if (!value) fail(node, "<" + nameOf(node) + "> names '" + text + "', not a value reference (xs:unsignedInt)");
  return *value;
}

std::vector<std::uint32_t> valueReferenceList(const xmlNode* node, const Attributes& a, const char* name) {
  std::vector<std::uint32_t> references;
  for (const std::string& item : a.list(name).value_or(std::vector<std::string>{}))
    references.push_back(valueReferenceOf(node, item));
  return references;
}

std::uint64_t unsigned64(const xmlNode* node, const std::string& text) {
  const std::string_view view = trimXmlSpace(text);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (view.empty() || error != std::errc() || end != view.data() + view.size())
    fail(node, "<" + nameOf(node) + "> has start '" + text + "', not an xs:unsignedLong");
  return value;
}

Fmi3Causality causalityOf(const xmlNode* node, const Attributes& a) {
  const std::optional<std::string> text = a.optional("causality");
  if (!text) return Fmi3Causality::Local;
  for (const Fmi3Causality c : {Fmi3Causality::Parameter, Fmi3Causality::CalculatedParameter,
                                Fmi3Causality::StructuralParameter, Fmi3Causality::Input, Fmi3Causality::Output,
                                Fmi3Causality::Local, Fmi3Causality::Independent})
    if (trimXmlSpace(*text) == toString(c)) return c;
  fail(node, "attribute causality of <" + nameOf(node) + "> is '" + *text +
                 "'; allowed are parameter, calculatedParameter, structuralParameter, input, output, local "
                 "and independent");
}

Fmi3CoSimulation readCoSimulation(const xmlNode* node) {
  const Attributes a(node);
  Fmi3CoSimulation cs;
  cs.modelIdentifier = a.required("modelIdentifier");
  cs.needsExecutionTool = a.boolOr("needsExecutionTool", false);
  cs.canBeInstantiatedOnlyOncePerProcess = a.boolOr("canBeInstantiatedOnlyOncePerProcess", false);
  cs.canGetAndSetFMUState = a.boolOr("canGetAndSetFMUState", false);
  cs.canSerializeFMUState = a.boolOr("canSerializeFMUState", false);
  cs.providesDirectionalDerivatives = a.boolOr("providesDirectionalDerivatives", false);
  cs.providesAdjointDerivatives = a.boolOr("providesAdjointDerivatives", false);
  cs.providesPerElementDependencies = a.boolOr("providesPerElementDependencies", false);
  cs.canHandleVariableCommunicationStepSize = a.boolOr("canHandleVariableCommunicationStepSize", false);
  cs.fixedInternalStepSize = a.optionalDouble("fixedInternalStepSize");
  cs.maxOutputDerivativeOrder = a.optionalUnsigned("maxOutputDerivativeOrder").value_or(0);
  cs.recommendedIntermediateInputSmoothness =
      a.optionalUnsigned("recommendedIntermediateInputSmoothness").value_or(0);
  cs.providesIntermediateUpdate = a.boolOr("providesIntermediateUpdate", false);
  cs.mightReturnEarlyFromDoStep = a.boolOr("mightReturnEarlyFromDoStep", false);
  cs.canReturnEarlyAfterIntermediateUpdate = a.boolOr("canReturnEarlyAfterIntermediateUpdate", false);
  cs.hasEventMode = a.boolOr("hasEventMode", false);
  cs.providesEvaluateDiscreteStates = a.boolOr("providesEvaluateDiscreteStates", false);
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
      unit.displayUnits.push_back(DisplayUnit{ca.required("name"), ca.doubleOr("factor", 1.0), ca.doubleOr("offset", 0.0)});
    }
  }
  return unit;
}

bool isFloat(Fmi3Type type) { return type == Fmi3Type::Float32 || type == Fmi3Type::Float64; }

Fmi3Variable readVariable(const xmlNode* node, Fmi3Type type) {
  const Attributes a(node);
  Fmi3Variable v;
  v.type = type;
  v.name = a.required("name");
  v.valueReference = a.requiredUnsigned("valueReference");
  v.description = a.text("description");
  v.causality = causalityOf(node, a);
  // Section 2.4.7.4: the default variability is fixed for the parameters ("The default for
  // variables of causality parameter, structural parameter or calculated parameter is fixed"),
  // otherwise continuous for Float32 and Float64 and discrete for every other type.
  const bool parameter = v.causality == Fmi3Causality::Parameter || v.causality == Fmi3Causality::CalculatedParameter ||
                         v.causality == Fmi3Causality::StructuralParameter;
  v.variability = a.enumeration("variability", parameter        ? Variability::Fixed
                                               : isFloat(type) ? Variability::Continuous
                                                               : Variability::Discrete);
  v.initial = a.enumeration("initial", Initial::Unset);
  v.declaredType = a.text("declaredType");
  v.quantity = a.text("quantity");
  v.unit = a.text("unit");
  v.displayUnit = a.text("displayUnit");
  if (type != Fmi3Type::String && type != Fmi3Type::Binary && type != Fmi3Type::Clock && type != Fmi3Type::Boolean) {
    v.min = a.optionalDouble("min");
    v.max = a.optionalDouble("max");
    v.nominal = a.optionalDouble("nominal");
  }
  // Numeric and Boolean start values are an attribute list, one item per element (2.4.7.5).
  if (type != Fmi3Type::String && type != Fmi3Type::Binary)
    v.start = a.list("start").value_or(std::vector<std::string>{});
  if (const auto derivative = a.optional("derivative")) v.derivative = valueReferenceOf(node, *derivative);
  v.reinit = a.boolOr("reinit", false);
  v.intermediateUpdate = a.boolOr("intermediateUpdate", false);
  v.clocks = valueReferenceList(node, a, "clocks");
  if (type == Fmi3Type::Clock) {
    v.intervalVariability = a.text("intervalVariability");
    v.shiftDecimal = a.optionalDouble("shiftDecimal");
  }
  for (const xmlNode* c : childElements(node)) {
    const Attributes ca(c);
    if (isElement(c, "Dimension")) {
      Fmi3Dimension d;
      if (const auto start = ca.optional("start")) d.start = unsigned64(c, *start);
      if (const auto reference = ca.optional("valueReference")) d.valueReference = valueReferenceOf(c, *reference);
      if (d.start.has_value() == d.valueReference.has_value())
        fail(c, "<Dimension> of '" + v.name + "' must have exactly one of start and valueReference");
      v.dimensions.push_back(d);
    } else if (isElement(c, "Start") && (type == Fmi3Type::String || type == Fmi3Type::Binary)) {
      v.start.push_back(ca.required("value"));  // xs:string keeps its white space
    } else if (isElement(c, "Alias")) {
      v.aliases.push_back(ca.required("name"));
    }
  }
  return v;
}

Fmi3Unknown readUnknown(const xmlNode* node) {
  const Attributes a(node);
  Fmi3Unknown u;
  u.valueReference = a.requiredUnsigned("valueReference");
  if (a.optional("dependencies")) u.dependencies = valueReferenceList(node, a, "dependencies");
  if (const auto items = a.list("dependenciesKind")) {
    u.dependenciesKind.emplace();
    for (const std::string& item : *items) {
      // FMI 3.0 adds "independent" (a dependency on the independent variable) to FMI 2.0's kinds;
      // for the order of evaluation it is a dependency like any other.
      if (item == "independent") {
        u.dependenciesKind->push_back(DependencyKind::Dependent);
        continue;
      }
      try {
        u.dependenciesKind->push_back(fromString<DependencyKind>(item));
      } catch (const Error& e) {
        fail(node, "<" + nameOf(node) + ">: " + e.what());
      }
    }
  }
  return u;
}

void readRoot(const xmlNode* root, Fmi3ModelDescription& d) {
  const Attributes a(root);
  d.modelName = a.required("modelName");
  d.instantiationToken = a.required("instantiationToken");
  d.description = a.text("description");
  d.author = a.text("author");
  d.version = a.text("version");
  d.copyright = a.text("copyright");
  d.license = a.text("license");
  d.generationTool = a.text("generationTool");
  d.generationDateAndTime = a.text("generationDateAndTime");
  d.variableNamingConvention = a.enumeration("variableNamingConvention", NamingConvention::Flat);
}

}  // namespace fmi3_reading
}  // namespace

std::string readFmiVersion(const std::string& xmlText) {
  const xml::DocPtr doc = xml::readHardened(xmlText, "modelDescription.xml");
  const xmlNode* root = fmi3_reading::rootOf(doc);
  const std::optional<std::string> version = Attributes(root).optional("fmiVersion");
  if (!version) fail(root, "<fmiModelDescription> is missing the required attribute fmiVersion");
  return std::string(trimXmlSpace(*version));
}

Fmi3ModelDescription parseFmi3ModelDescription(const std::string& xmlText) {
  const xml::DocPtr doc = xml::readHardened(xmlText, "modelDescription.xml");
  const xmlNode* root = fmi3_reading::rootOf(doc);
  Fmi3ModelDescription d;
  d.fmiVersion = Attributes(root).required("fmiVersion");
  if (d.fmiVersion != "3.0") fail(root, "FMI version " + d.fmiVersion + " is not 3.0");
  fmi3_reading::readRoot(root, d);
  bool sawModelVariables = false;
  for (const xmlNode* c : childElements(root)) {
    if (isElement(c, "ModelExchange")) {
      d.modelExchange = ModelExchangeInterface{Attributes(c).required("modelIdentifier")};
    } else if (isElement(c, "CoSimulation")) {
      d.coSimulation = fmi3_reading::readCoSimulation(c);
    } else if (isElement(c, "ScheduledExecution")) {
      d.scheduledExecution = ModelExchangeInterface{Attributes(c).required("modelIdentifier")};
    } else if (isElement(c, "UnitDefinitions")) {
      for (const xmlNode* u : childElements(c))
        if (isElement(u, "Unit")) d.units.push_back(fmi3_reading::readUnit(u));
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
      for (const xmlNode* v : childElements(c)) {
        const std::optional<Fmi3Type> type = fmi3TypeFromElement(nameOf(v));
        if (!type) fail(v, "<" + nameOf(v) + "> is not a variable type of FMI 3.0 (Float64, Int32, Boolean, ...)");
        d.modelVariables.push_back(fmi3_reading::readVariable(v, *type));
      }
    } else if (isElement(c, "ModelStructure")) {
      for (const xmlNode* u : childElements(c)) {
        if (isElement(u, "Output")) d.modelStructure.outputs.push_back(fmi3_reading::readUnknown(u));
        if (isElement(u, "ContinuousStateDerivative"))
          d.modelStructure.continuousStateDerivatives.push_back(fmi3_reading::readUnknown(u));
        if (isElement(u, "ClockedState")) d.modelStructure.clockedStates.push_back(fmi3_reading::readUnknown(u));
        if (isElement(u, "InitialUnknown")) d.modelStructure.initialUnknowns.push_back(fmi3_reading::readUnknown(u));
        if (isElement(u, "EventIndicator")) d.modelStructure.eventIndicators.push_back(fmi3_reading::readUnknown(u));
      }
    }
    // TypeDefinitions, Annotations and anything else are ignored.
  }
  if (!sawModelVariables) fail(root, "<fmiModelDescription> has no ModelVariables element");
  return d;
}

}  // namespace flexarm::md

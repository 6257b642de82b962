#include "modelDescription/writer.hpp"

#include <libxml/xmlwriter.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "common/error.hpp"
#include "modelDescription/lexical.hpp"
#include "modelDescription/xml_support.hpp"

namespace flexarm::md {

namespace {

// XML 1.0 section 2.2, production Char: #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] |
// [#x10000-#x10FFFF].
bool isXmlChar(std::uint32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0x10FFFF);
}

// True when text is well-formed UTF-8 (no overlong forms, no surrogates) of XML characters only.
bool isXmlText(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    std::uint32_t c = 0;
    if (lead < 0x80) {
      length = 1;
      c = lead;
    } else if ((lead & 0xE0) == 0xC0) {
      length = 2;
      c = lead & 0x1Fu;
    } else if ((lead & 0xF0) == 0xE0) {
      length = 3;
      c = lead & 0x0Fu;
    } else if ((lead & 0xF8) == 0xF0) {
      length = 4;
      c = lead & 0x07u;
    } else {
      return false;
    }
    if (i + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return false;
      c = (c << 6) | (next & 0x3Fu);
    }
    constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (c < kSmallest[length] || (c >= 0xD800 && c <= 0xDFFF) || !isXmlChar(c)) return false;
    i += length;
  }
  return true;
}

struct WriterDeleter {
  void operator()(xmlTextWriter* w) const { xmlFreeTextWriter(w); }
};
struct BufferDeleter {
  void operator()(xmlBuffer* b) const { xmlBufferFree(b); }
};

const xmlChar* xmlText(const char* text) { return reinterpret_cast<const xmlChar*>(text); }

// A thin wrapper that turns every failed libxml2 call into an exception and checks every string.
class Writer {
 public:
  Writer() : buffer_(xmlBufferCreate()) {
    if (!buffer_) throw Error(ErrorCode::Io, "libxml2 could not allocate an output buffer");
    writer_.reset(xmlNewTextWriterMemory(buffer_.get(), 0));
    if (!writer_) throw Error(ErrorCode::Io, "libxml2 could not create an xmlTextWriter");
    check(xmlTextWriterSetIndent(writer_.get(), 1), "xmlTextWriterSetIndent");
    check(xmlTextWriterSetIndentString(writer_.get(), xmlText("  ")), "xmlTextWriterSetIndentString");
    check(xmlTextWriterStartDocument(writer_.get(), "1.0", "UTF-8", nullptr), "xmlTextWriterStartDocument");
  }

  void start(const char* element) {
    element_ = element;
    check(xmlTextWriterStartElement(writer_.get(), xmlText(element)), element);
  }
  void end() { check(xmlTextWriterEndElement(writer_.get()), "xmlTextWriterEndElement"); }

  void text(const char* name, std::string_view value) {
    if (!isXmlText(value))
      throw Error(ErrorCode::InvalidArgument, "attribute " + std::string(name) + " of <" + element_ + "> (" + where_ +
                                                  ") is not valid UTF-8 or holds a character XML 1.0 cannot represent");
    const std::string copy(value);  // NUL-terminated for libxml2
    check(xmlTextWriterWriteAttribute(writer_.get(), xmlText(name), xmlText(copy.c_str())), name);
  }
  void nonEmpty(const char* name, const std::string& value) {
    if (!value.empty()) text(name, value);
  }
  void flag(const char* name, bool value) { text(name, value ? "true" : "false"); }
  void trueOnly(const char* name, bool value) {
    if (value) flag(name, true);
  }
  void number(const char* name, double value) { text(name, formatDouble(value)); }
  void number(const char* name, const std::optional<double>& value) {
    if (value) number(name, *value);
  }
  template <typename Int>
  void integer(const char* name, Int value) {
    text(name, std::to_string(value));
  }
  template <typename Int>
  void integer(const char* name, const std::optional<Int>& value) {
    if (value) integer(name, *value);
  }

  // Where the next strings come from, for error messages ("variable 'torque'").
  void at(std::string where) { where_ = std::move(where); }

  std::string finish() {
    check(xmlTextWriterEndDocument(writer_.get()), "xmlTextWriterEndDocument");
    writer_.reset();  // flushes into the buffer
    return std::string(reinterpret_cast<const char*>(xmlBufferContent(buffer_.get())),
                       static_cast<std::size_t>(xmlBufferLength(buffer_.get())));
  }

 private:
  static void check(int rc, const char* what) {
    if (rc < 0) throw Error(ErrorCode::Io, std::string("libxml2 xmlTextWriter failed at ") + what);
  }

  std::unique_ptr<xmlBuffer, BufferDeleter> buffer_;
  std::unique_ptr<xmlTextWriter, WriterDeleter> writer_;
  std::string element_;
  std::string where_ = "fmiModelDescription";
};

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

void writeUnits(Writer& w, const std::vector<Unit>& units) {
  if (units.empty()) return;
  w.start("UnitDefinitions");
  for (const Unit& unit : units) {
    w.at("unit '" + unit.name + "'");
    w.start("Unit");
    w.text("name", unit.name);
    if (unit.baseUnit) {
      const BaseUnit& b = *unit.baseUnit;
      w.start("BaseUnit");
      // Exponents and conversion only where they differ from the schema defaults (0, factor 1, offset 0).
      const std::pair<const char*, int> exponents[] = {{"kg", b.kg}, {"m", b.m},     {"s", b.s},   {"A", b.A},
                                                       {"K", b.K},   {"mol", b.mol}, {"cd", b.cd}, {"rad", b.rad}};
      for (const auto& [name, exponent] : exponents)
        if (exponent != 0) w.integer(name, exponent);
      if (b.factor != 1.0) w.number("factor", b.factor);
      if (b.offset != 0.0) w.number("offset", b.offset);
      w.end();
    }
    for (const DisplayUnit& display : unit.displayUnits) {
      w.start("DisplayUnit");
      w.text("name", display.name);
      w.number("factor", display.factor);
      w.number("offset", display.offset);
      w.end();
    }
    w.end();
  }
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
  writeUnits(w, d.units);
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

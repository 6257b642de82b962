#pragma once
// Helpers for the tests that drive the packaged FMI 3.0 FMUs (build/fmus/fmi3/) through their C ABI
// the way a third-party importer does: unzip (the importer's archive code), dlopen, resolve the
// fmi3* functions by name, call. The description is read here with libxml2 directly, not with the
// exporter's code under test (modelDescription/fmi3_export.hpp), so that the tests check what the
// XML says.
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fmi3FunctionTypes.h"
#include "tools/importer/archive.hpp"
#include "tools/importer/shared_library.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::test {

namespace fs = std::filesystem;

inline fs::path projectFmi3Fmu(const std::string& modelIdentifier) {
  return fs::path(FLEXARM_FMU_OUTPUT_DIR) / "fmi3" / (modelIdentifier + ".fmu");
}

// Every FMI 3.0 .fmu the build packaged.
inline std::vector<std::string> packagedFmi3Models() {
  std::vector<std::string> models;
  for (const auto& entry : fs::directory_iterator(fs::path(FLEXARM_FMU_OUTPUT_DIR) / "fmi3"))
    if (entry.path().extension() == ".fmu") models.push_back(entry.path().stem().string());
  std::sort(models.begin(), models.end());
  return models;
}

struct Fmi3VariableInfo {
  std::string element;  // "Float64", "Int32", "Enumeration", "Boolean", "String", "Clock"
  std::string name;
  fmi3ValueReference valueReference = 0;
  std::string causality = "local";
  std::string variability;
  std::string unit;
  std::string declaredType;
  std::optional<std::size_t> extent;  // <Dimension start="n"/>
  std::vector<std::string> start;
  std::optional<double> min, max;
  std::optional<double> intervalDecimal;
  std::size_t count() const { return extent.value_or(1); }
  // The name of element k (0-based): "torque[2]" for an array, the name for a scalar.
  std::string elementName(std::size_t k) const {
    return extent ? name + "[" + std::to_string(k + 1) + "]" : name;
  }
};

struct Fmi3UnknownInfo {
  fmi3ValueReference valueReference = 0;
  std::optional<std::vector<fmi3ValueReference>> dependencies;
};

struct Fmi3DescriptionInfo {
  std::string fmiVersion;
  std::string instantiationToken;
  std::map<std::string, std::string> coSimulation;  // the CoSimulation element's attributes
  std::vector<Fmi3VariableInfo> variables;
  std::vector<Fmi3UnknownInfo> outputs, initialUnknowns;

  const Fmi3VariableInfo& variable(const std::string& name) const {
    for (const auto& v : variables)
      if (v.name == name) return v;
    throw std::runtime_error("no FMI 3.0 variable " + name);
  }
  bool flag(const std::string& attribute) const {
    const auto it = coSimulation.find(attribute);
    return it != coSimulation.end() && it->second == "true";
  }
};

inline std::string xmlAttribute(xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return {};
  std::string text(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return text;
}
inline bool hasAttribute(xmlNode* node, const char* name) {
  return xmlHasProp(node, reinterpret_cast<const xmlChar*>(name)) != nullptr;
}
inline std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string w; in >> w;) result.push_back(w);
  return result;
}
inline std::string nodeName(xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

inline Fmi3DescriptionInfo readFmi3Description(const std::string& xml) {
  xmlDoc* doc = xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "modelDescription.xml", nullptr, XML_PARSE_NONET);
  if (doc == nullptr) throw std::runtime_error("modelDescription.xml is not well-formed");
  Fmi3DescriptionInfo d;
  xmlNode* root = xmlDocGetRootElement(doc);
  d.fmiVersion = xmlAttribute(root, "fmiVersion");
  d.instantiationToken = xmlAttribute(root, "instantiationToken");
  auto unknowns = [](xmlNode* node) {
    Fmi3UnknownInfo u;
    u.valueReference = static_cast<fmi3ValueReference>(std::stoul(xmlAttribute(node, "valueReference")));
    if (hasAttribute(node, "dependencies")) {
      u.dependencies.emplace();
      for (const auto& w : words(xmlAttribute(node, "dependencies")))
        u.dependencies->push_back(static_cast<fmi3ValueReference>(std::stoul(w)));
    }
    return u;
  };
  for (xmlNode* section = root->children; section != nullptr; section = section->next) {
    if (section->type != XML_ELEMENT_NODE) continue;
    if (nodeName(section) == "CoSimulation")
      for (xmlAttr* a = section->properties; a != nullptr; a = a->next)
        d.coSimulation[reinterpret_cast<const char*>(a->name)] = xmlAttribute(section, reinterpret_cast<const char*>(a->name));
    if (nodeName(section) == "ModelVariables") {
      for (xmlNode* v = section->children; v != nullptr; v = v->next) {
        if (v->type != XML_ELEMENT_NODE) continue;
        Fmi3VariableInfo info;
        info.element = nodeName(v);
        info.name = xmlAttribute(v, "name");
        info.valueReference = static_cast<fmi3ValueReference>(std::stoul(xmlAttribute(v, "valueReference")));
        if (hasAttribute(v, "causality")) info.causality = xmlAttribute(v, "causality");
        info.variability = xmlAttribute(v, "variability");
        info.unit = xmlAttribute(v, "unit");
        info.declaredType = xmlAttribute(v, "declaredType");
        info.start = words(xmlAttribute(v, "start"));
        if (hasAttribute(v, "min")) info.min = std::stod(xmlAttribute(v, "min"));
        if (hasAttribute(v, "max")) info.max = std::stod(xmlAttribute(v, "max"));
        if (hasAttribute(v, "intervalDecimal")) info.intervalDecimal = std::stod(xmlAttribute(v, "intervalDecimal"));
        for (xmlNode* c = v->children; c != nullptr; c = c->next)
          if (c->type == XML_ELEMENT_NODE && nodeName(c) == "Dimension")
            info.extent = static_cast<std::size_t>(std::stoull(xmlAttribute(c, "start")));
        d.variables.push_back(info);
      }
    }
    if (nodeName(section) == "ModelStructure")
      for (xmlNode* u = section->children; u != nullptr; u = u->next) {
        if (u->type != XML_ELEMENT_NODE) continue;
        if (nodeName(u) == "Output") d.outputs.push_back(unknowns(u));
        if (nodeName(u) == "InitialUnknown") d.initialUnknowns.push_back(unknowns(u));
      }
  }
  xmlFreeDoc(doc);
  return d;
}

inline std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

#define FLEXARM_FMI3_FUNCTIONS(X)                                                                       \
  X(InstantiateCoSimulation) X(InstantiateModelExchange) X(FreeInstance) X(SetDebugLogging)             \
  X(EnterInitializationMode) X(ExitInitializationMode) X(EnterEventMode) X(Terminate) X(Reset)          \
  X(GetFloat64) X(GetInt32) X(GetInt64) X(GetBoolean) X(GetString) X(GetFloat32) X(GetUInt64)           \
  X(SetFloat64) X(SetInt32) X(SetInt64) X(SetBoolean) X(SetString) X(SetFloat32) X(SetBinary)           \
  X(GetClock) X(SetClock) X(GetIntervalDecimal) X(GetShiftDecimal) X(SetIntervalDecimal)                \
  X(SetShiftDecimal) X(GetIntervalFraction) X(UpdateDiscreteStates) X(EvaluateDiscreteStates)           \
  X(EnterStepMode) X(DoStep) X(GetOutputDerivatives) X(GetDirectionalDerivative)                        \
  X(GetAdjointDerivative) X(GetFMUState) X(SetFMUState) X(FreeFMUState) X(SerializedFMUStateSize)       \
  X(SerializeFMUState) X(DeserializeFMUState) X(EnterConfigurationMode) X(GetNumberOfVariableDependencies) \
  X(SetTime) X(GetNumberOfContinuousStates)

// The functions the tests call, resolved by name from the binary.
struct Fmi3Functions {
#define FLEXARM_FMI3_MEMBER(name) fmi3##name##TYPE* name = nullptr;
  FLEXARM_FMI3_FUNCTIONS(FLEXARM_FMI3_MEMBER)
#undef FLEXARM_FMI3_MEMBER
};

// An FMI 3.0 FMU unpacked into a temporary folder, its description read and its linux binary loaded.
class Fmi3Package {
 public:
  explicit Fmi3Package(const fs::path& fmu) : folder_("flexarm-fmi3-test-") {
    importer::extractArchive(fmu, folder_.path());
    xml_ = readText(folder_.path() / "modelDescription.xml");
    description_ = readFmi3Description(xml_);
    const std::string id = description_.coSimulation.at("modelIdentifier");
    library_.emplace(folder_.path() / "binaries" / "x86_64-linux" / (id + ".so"));
#define FLEXARM_FMI3_RESOLVE(name) \
  functions_.name = reinterpret_cast<fmi3##name##TYPE*>(library_->requireSymbol("fmi3" #name));
    FLEXARM_FMI3_FUNCTIONS(FLEXARM_FMI3_RESOLVE)
#undef FLEXARM_FMI3_RESOLVE
  }
  const Fmi3DescriptionInfo& description() const { return description_; }
  const std::string& xml() const { return xml_; }
  const Fmi3Functions& f() const { return functions_; }
  const fs::path& folder() const { return folder_.path(); }

 private:
  importer::TemporaryFolder folder_;
  std::string xml_;
  Fmi3DescriptionInfo description_;
  std::optional<importer::SharedLibrary> library_;
  Fmi3Functions functions_;
};

struct Fmi3LoggedMessage {
  fmi3Status status;
  std::string category;
  std::string message;
};

// The logMessage callback's record: the instanceEnvironment is a Fmi3MessageLog.
struct Fmi3MessageLog {
  std::vector<Fmi3LoggedMessage> messages;
  bool nullCategorySeen = false;
  bool contains(const std::string& text) const {
    for (const auto& m : messages)
      if (m.message.find(text) != std::string::npos) return true;
    return false;
  }
  std::string text() const {
    std::string all;
    for (const auto& m : messages) all += m.message + "\n";
    return all;
  }
};

inline void recordFmi3Message(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                              fmi3String message) {
  auto* log = static_cast<Fmi3MessageLog*>(environment);
  if (category == nullptr) log->nullCategorySeen = true;
  log->messages.push_back({status, category != nullptr ? category : "", message != nullptr ? message : ""});
}

struct Fmi3Options {
  bool loggingOn = false;
  bool eventModeUsed = false;
  bool earlyReturnAllowed = false;
};

// One instance through the raw function table.
class Fmi3Raw {
 public:
  Fmi3Raw(const Fmi3Package& package, const std::string& name, Fmi3Options options = {})
      : package_(package), f_(package.f()) {
    instance_ = f_.InstantiateCoSimulation(name.c_str(), package.description().instantiationToken.c_str(),
                                           (package.folder() / "resources").string().c_str(), false, options.loggingOn,
                                           options.eventModeUsed, options.earlyReturnAllowed, nullptr, 0, &log_,
                                           recordFmi3Message, nullptr);
  }
  ~Fmi3Raw() {
    if (instance_ != nullptr) f_.FreeInstance(instance_);
  }
  Fmi3Raw(const Fmi3Raw&) = delete;
  Fmi3Raw& operator=(const Fmi3Raw&) = delete;

  fmi3Instance i() const { return instance_; }
  const Fmi3Functions& f() const { return f_; }
  Fmi3MessageLog& log() { return log_; }
  fmi3ValueReference vr(const std::string& name) const { return package_.description().variable(name).valueReference; }

  fmi3Status initialise(double start = 0.0, double stop = 10.0) {
    const fmi3Status s = f_.EnterInitializationMode(instance_, false, 0.0, start, true, stop);
    return s != fmi3OK ? s : f_.ExitInitializationMode(instance_);
  }
  double real(const std::string& name) {
    const fmi3ValueReference r = vr(name);
    double v = std::nan("");
    f_.GetFloat64(instance_, &r, 1, &v, 1);
    return v;
  }
  fmi3Status setReal(const std::string& name, double v) {
    const fmi3ValueReference r = vr(name);
    return f_.SetFloat64(instance_, &r, 1, &v, 1);
  }
  fmi3Status step(double t, double h, bool* eventHandlingNeeded = nullptr, bool* earlyReturn = nullptr,
                  double* lastSuccessfulTime = nullptr) {
    bool event = false, terminate = false, early = false;
    double last = 0.0;
    const fmi3Status s = f_.DoStep(instance_, t, h, false, &event, &terminate, &early, &last);
    if (eventHandlingNeeded != nullptr) *eventHandlingNeeded = event;
    if (earlyReturn != nullptr) *earlyReturn = early;
    if (lastSuccessfulTime != nullptr) *lastSuccessfulTime = last;
    return s;
  }

 private:
  const Fmi3Package& package_;
  const Fmi3Functions& f_;
  Fmi3MessageLog log_;
  fmi3Instance instance_ = nullptr;
};

// Every element of every variable but `time` and the clocks, by element name ("torque[2]"), as
// bits: doubles' bit patterns, integers and Booleans widened. What an FMI 2.0 reading of the same
// FMU's scalars is compared with.
inline std::map<std::string, std::uint64_t> readAllFmi3(const Fmi3Functions& f, fmi3Instance c,
                                                        const Fmi3DescriptionInfo& d) {
  std::map<std::string, std::uint64_t> bits;
  for (const Fmi3VariableInfo& v : d.variables) {
    if (v.causality == "independent" || v.element == "Clock" || v.element == "String") continue;
    const fmi3ValueReference r = v.valueReference;
    const std::size_t n = v.count();
    if (v.element == "Float64") {
      std::vector<double> x(n);
      if (f.GetFloat64(c, &r, 1, x.data(), n) != fmi3OK) throw std::runtime_error("fmi3GetFloat64 " + v.name);
      for (std::size_t k = 0; k < n; ++k) bits[v.elementName(k)] = std::bit_cast<std::uint64_t>(x[k]);
    } else if (v.element == "Int32") {
      std::vector<fmi3Int32> x(n);
      if (f.GetInt32(c, &r, 1, x.data(), n) != fmi3OK) throw std::runtime_error("fmi3GetInt32 " + v.name);
      for (std::size_t k = 0; k < n; ++k) bits[v.elementName(k)] = static_cast<std::uint64_t>(static_cast<std::int64_t>(x[k]));
    } else if (v.element == "Enumeration") {
      std::vector<fmi3Int64> x(n);
      if (f.GetInt64(c, &r, 1, x.data(), n) != fmi3OK) throw std::runtime_error("fmi3GetInt64 " + v.name);
      for (std::size_t k = 0; k < n; ++k) bits[v.elementName(k)] = static_cast<std::uint64_t>(x[k]);
    } else if (v.element == "Boolean") {
      std::vector<char> x(n);
      static_assert(sizeof(fmi3Boolean) == sizeof(char));
      if (f.GetBoolean(c, &r, 1, reinterpret_cast<fmi3Boolean*>(x.data()), n) != fmi3OK)
        throw std::runtime_error("fmi3GetBoolean " + v.name);
      for (std::size_t k = 0; k < n; ++k) bits[v.elementName(k)] = x[k] != 0 ? 1u : 0u;
    }
  }
  return bits;
}

}  // namespace flexarm::test

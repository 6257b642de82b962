#pragma once
// Shared helpers of the master's tests: where the FMUs are, a writer of small SSP 1.0 system
// files, a CSV reader and a silent FMU log.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/relative_difference.hpp"
#include "tools/importer/fmi2_logger.hpp"

namespace flexarm::master::testing {

using namespace flexarm::testing;

namespace fs = std::filesystem;

// The master's own test FMUs (tests/master_fmus): "TestIntegrator", "TestGain", "TestSource".
inline fs::path masterTestFmu(const std::string& id) {
  return fs::path(FLEXARM_MASTER_TEST_FMU_DIR) / (id + ".fmu");
}
// The project's packaged FMUs: "FlexibleArm", "BangBangTorque".
inline fs::path projectFmu(const std::string& id) {
  return fs::path(FLEXARM_FMU_OUTPUT_DIR) / (id + ".fmu");
}
// The third-party-style test FMUs of tests/data: "dahlquist", "dahlquist_stale_guid", ...
inline fs::path dataFmu(const std::string& name) {
  return fs::path(FLEXARM_TEST_FMU_DIR) / (name + ".fmu");
}
inline fs::path shippedScenario(const std::string& file) {
  return fs::path(FLEXARM_SCENARIO_DIR) / file;
}

inline importer::LogSink silentLog() {
  return [](const importer::LogMessage&) {};
}

inline void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

inline std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One ssv:Parameter: type "Real", "Integer", "Boolean" or "String".
inline std::string parameterElement(const std::string& name, const std::string& type,
                                    const std::string& value) {
  return "<ssv:Parameter name=\"" + name + "\"><ssv:" + type + " value=\"" + value +
         "\"/></ssv:Parameter>";
}

inline std::string exactText(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

// A stand-alone SSP 1.0 parameter set file (.ssv).
class SsvBuilder {
 public:
  SsvBuilder& parameter(const std::string& name, const std::string& type, const std::string& value) {
    parameters_ += parameterElement(name, type, value);
    return *this;
  }
  SsvBuilder& real(const std::string& name, double value) { return parameter(name, "Real", exactText(value)); }

  std::string text() const {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\""
           " version=\"1.0\" name=\"fromFile\"><ssv:Parameters>" +
           parameters_ + "</ssv:Parameters></ssv:ParameterSet>\n";
  }
  fs::path writeTo(const fs::path& file) const {
    writeText(file, text());
    return file;
  }

 private:
  std::string parameters_;
};

// A small SSP 1.0 system, written the way a user would: components with FMU sources, the
// connectors a connection needs (declared automatically), inline parameter values or bindings
// naming .ssv files, connections and a default experiment with the flexarm annotations.
class SsdBuilder {
 public:
  explicit SsdBuilder(std::string systemName = "testSystem") : systemName_(std::move(systemName)) {}

  SsdBuilder& component(const std::string& name, const fs::path& fmu,
                        std::optional<int> stepMultiple = std::nullopt) {
    components_.push_back({name, fmu.string(), stepMultiple, {}, {}, {}});
    return *this;
  }
  // A parameter value of the last component: type "Real", "Integer", "Boolean" or "String".
  SsdBuilder& parameter(const std::string& name, const std::string& type, const std::string& value) {
    components_.back().parameters.push_back(parameterElement(name, type, value));
    return *this;
  }
  SsdBuilder& real(const std::string& name, double value) { return parameter(name, "Real", exactText(value)); }
  // A binding of the last component to the .ssv `source` (as written), after its inline values.
  SsdBuilder& parameterFile(const std::string& source, const std::string& prefix = "") {
    components_.back().bindingFiles.push_back("<ssd:ParameterBinding source=\"" + source + "\"" +
                                              (prefix.empty() ? "" : " prefix=\"" + prefix + "\"") + "/>");
    return *this;
  }
  // A connector of the named component (declared once).
  SsdBuilder& connector(const std::string& component, const std::string& name,
                        const std::string& kind) {
    for (auto& c : components_) {
      if (c.name == component) c.connectors.emplace(name, kind);
    }
    return *this;
  }
  // "a.y" -> "b.u"; declares a.y as an output and b.u as `endKind` unless declared already.
  SsdBuilder& connect(const std::string& from, const std::string& to,
                      const std::string& endKind = "input") {
    const auto split = [](const std::string& s) {
      const auto dot = s.find('.');
      return std::make_pair(s.substr(0, dot), s.substr(dot + 1));
    };
    const auto [a, y] = split(from);
    const auto [b, u] = split(to);
    for (auto& c : components_) {
      if (c.name == a) c.connectors.emplace(y, "output");
      if (c.name == b) c.connectors.emplace(u, endKind);
    }
    connections_.push_back("<ssd:Connection startElement=\"" + a + "\" startConnector=\"" + y +
                           "\" endElement=\"" + b + "\" endConnector=\"" + u + "\"/>");
    return *this;
  }
  SsdBuilder& experiment(double start, double stop, std::optional<double> step = std::nullopt,
                         std::optional<std::string> algorithm = std::nullopt) {
    std::ostringstream text;
    text.precision(17);
    text << "<ssd:DefaultExperiment startTime=\"" << start << "\" stopTime=\"" << stop << "\">";
    if (step || algorithm) {
      text << "<ssd:Annotations><ssc:Annotation type=\"org.flexarm.experiment\">"
           << "<flexarm:Settings xmlns:flexarm=\"urn:flexarm\"";
      if (step) text << " stepSize=\"" << *step << "\"";
      if (algorithm) text << " algorithm=\"" << *algorithm << "\"";
      text << "/></ssc:Annotation></ssd:Annotations>";
    }
    text << "</ssd:DefaultExperiment>";
    experiment_ = text.str();
    return *this;
  }

  std::string text() const {
    std::string s =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<ssd:SystemStructureDescription"
        " xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\""
        " xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\""
        " xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\""
        " version=\"1.0\" name=\"" + systemName_ + "Description\">\n"
        "<ssd:System name=\"" + systemName_ + "\"><ssd:Elements>\n";
    for (const auto& c : components_) {
      s += "<ssd:Component name=\"" + c.name + "\" source=\"" + c.source + "\">";
      if (!c.connectors.empty()) {  // SSP 1.0: a Connectors element holds one or more
        s += "<ssd:Connectors>";
        for (const auto& [name, kind] : c.connectors) {
          s += "<ssd:Connector name=\"" + name + "\" kind=\"" + kind + "\"/>";
        }
        s += "</ssd:Connectors>";
      }
      if (!c.parameters.empty() || !c.bindingFiles.empty()) s += "<ssd:ParameterBindings>";
      if (!c.parameters.empty()) {
        s += "<ssd:ParameterBinding><ssd:ParameterValues>"
             "<ssv:ParameterSet version=\"1.0\" name=\"values\"><ssv:Parameters>";
        for (const auto& p : c.parameters) s += p;
        s += "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>";
      }
      for (const auto& b : c.bindingFiles) s += b;
      if (!c.parameters.empty() || !c.bindingFiles.empty()) s += "</ssd:ParameterBindings>";
      if (c.stepMultiple) {
        s += "<ssd:Annotations><ssc:Annotation type=\"org.flexarm.component\">"
             "<flexarm:Settings xmlns:flexarm=\"urn:flexarm\" stepMultiple=\"" +
             std::to_string(*c.stepMultiple) + "\"/></ssc:Annotation></ssd:Annotations>";
      }
      s += "</ssd:Component>\n";
    }
    s += "</ssd:Elements>";
    if (!connections_.empty()) {
      s += "<ssd:Connections>\n";
      for (const auto& c : connections_) s += c + "\n";
      s += "</ssd:Connections>";
    }
    s += "</ssd:System>\n" + experiment_ + "\n</ssd:SystemStructureDescription>\n";
    return s;
  }

  fs::path writeTo(const fs::path& file) const {
    writeText(file, text());
    return file;
  }

 private:
  struct ComponentText {
    std::string name;
    std::string source;
    std::optional<int> stepMultiple;
    std::map<std::string, std::string> connectors;  // name -> kind
    std::vector<std::string> parameters;
    std::vector<std::string> bindingFiles;
  };
  std::string systemName_;
  std::vector<ComponentText> components_;
  std::vector<std::string> connections_;
  std::string experiment_;
};

// A CSV file as the master writes it: the header and every row as numbers.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
  std::vector<double> values(const std::string& name) const {
    const std::size_t c = column(name);
    std::vector<double> v;
    for (const auto& row : rows) v.push_back(row.at(c));
    return v;
  }
};

inline std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

inline Csv readCsv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Csv csv;
  std::string line;
  std::getline(in, line);
  csv.header = splitCsvLine(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const auto& field : splitCsvLine(line)) row.push_back(std::stod(field));
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace flexarm::master::testing

#include "tools/master/fmu_info.hpp"
#include "common/number_text.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

namespace flexarm::master {
namespace {

std::string orDash(const std::string& text) { return text.empty() ? "-" : text; }

std::string capabilities(const md::CoSimulationCapabilities& c) {
  const std::array<std::pair<const char*, bool>, 10> flags = {{
      {"needsExecutionTool", c.needsExecutionTool},
      {"canHandleVariableCommunicationStepSize", c.canHandleVariableCommunicationStepSize},
      {"canInterpolateInputs", c.canInterpolateInputs},
      {"canRunAsynchronuously", c.canRunAsynchronuously},
      {"canBeInstantiatedOnlyOncePerProcess", c.canBeInstantiatedOnlyOncePerProcess},
      {"canNotUseMemoryManagementFunctions", c.canNotUseMemoryManagementFunctions},
      {"canGetAndSetFMUstate", c.canGetAndSetFMUstate},
      {"canSerializeFMUstate", c.canSerializeFMUstate},
      {"providesDirectionalDerivative", c.providesDirectionalDerivative},
      {"maxOutputDerivativeOrder > 0", c.maxOutputDerivativeOrder > 0},
  }};
  std::string text;
  for (const auto& [name, set] : flags) {
    if (set) {
      text += (text.empty() ? "" : ", ") + std::string(name);
    }
  }
  if (c.maxOutputDerivativeOrder > 0) {
    text += " (" + std::to_string(c.maxOutputDerivativeOrder) + ")";
  }
  return text.empty() ? "none" : text;
}

std::string experiment(const md::DefaultExperiment& e) {
  if (e.empty()) {
    return "none";
  }
  std::string text;
  const auto add = [&](const char* name, const std::optional<double>& value, const char* unit) {
    if (value) {
      text += (text.empty() ? "" : ", ") + std::string(name) + " " + roundedNumber(*value) + unit;
    }
  };
  add("start", e.startTime, " s");
  add("stop", e.stopTime, " s");
  add("step", e.stepSize, " s");
  add("tolerance", e.tolerance, "");
  return text;
}

std::string table(const std::vector<std::array<std::string, 7>>& rows) {
  std::array<std::size_t, 7> width{};
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      width[i] = std::max(width[i], row[i].size());
    }
  }
  std::string text;
  for (const auto& row : rows) {
    std::string line = "  ";
    for (std::size_t i = 0; i < row.size(); ++i) {
      line += row[i];
      if (i + 1 < row.size()) {
        line += std::string(width[i] - row[i].size() + 2, ' ');
      }
    }
    while (!line.empty() && line.back() == ' ') {
      line.pop_back();
    }
    text += line + "\n";
  }
  return text;
}

}  // namespace

std::string formatFmuInfo(const md::ModelDescription& d) {
  std::string text;
  const auto line = [&](const char* key, const std::string& value) {
    char label[32];
    std::snprintf(label, sizeof label, "%-20s", key);
    text += label + value + "\n";
  };
  line("model name", d.modelName);
  line("FMI version", d.fmiVersion);
  line(d.fmiVersion == "3.0" ? "token" : "GUID", d.guid);  // FMI 3.0's instantiationToken
  line("generation tool", orDash(d.generationTool));
  if (!d.description.empty()) {
    line("description", d.description);
  }
  if (!d.author.empty()) {
    line("author", d.author);
  }
  if (!d.version.empty()) {
    line("version", d.version);
  }
  line("interfaces", std::string(d.coSimulation ? "CoSimulation" : "") +
                         (d.coSimulation && d.modelExchange ? ", " : "") +
                         (d.modelExchange ? "ModelExchange" : ""));
  if (d.coSimulation) {
    line("model identifier", d.coSimulation->modelIdentifier);
    line("capabilities", capabilities(*d.coSimulation));
  }
  line("default experiment", experiment(d.defaultExperiment));
  text += "variables (" + std::to_string(d.modelVariables.size()) + ")\n";
  std::vector<std::array<std::string, 7>> rows;
  rows.push_back({"name", "type", "causality", "variability", "start", "unit", "description"});
  for (const md::ScalarVariable& v : d.modelVariables) {
    rows.push_back({v.name, std::string(md::toString(v.type)), std::string(md::toString(v.causality)),
                    std::string(md::toString(v.variability)), v.start.value_or("-"),
                    orDash(v.unit), v.description});
  }
  text += table(rows);
  return text;
}

}  // namespace flexarm::master

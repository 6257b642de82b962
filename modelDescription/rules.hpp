#pragma once
// The semantic rules of FMI 2.0 (version 2.0.5 of the standard) that the XML schema cannot express,
// applied to a parsed or generated description. Used by the build on every generated description
// (strict value references) and by `flexarm check` on any FMU. A finding is an Error when the
// standard's words make it a "must" of the description, a Warning when the standard allows it or
// no importer acts on it (its message says why it is only a warning), an Info otherwise.
#include <string>
#include <vector>

#include "modelDescription/model_description.hpp"

namespace flexarm::md {

enum class Severity { Error, Warning, Info };

std::string_view toString(Severity severity);

struct Finding {
  std::string rule;      // a stable kebab-case id, e.g. "causality-variability"
  std::string section;   // the section of the FMI 2.0.x standard, e.g. "2.2.7"
  Severity severity = Severity::Error;
  std::string location;  // e.g. "ModelVariables/ScalarVariable[3] 'torque'"
  std::string message;
  // The standard the section belongs to: "2.0" (FMI 2.0.x) or "3.0" (FMI 3.0.x).
  std::string standard = "2.0";

  bool operator==(const Finding&) const = default;
};

struct RuleOptions {
  // FMI 2.0 allows aliases (variables sharing a value reference), so a shared value reference is a
  // Warning; our generator never makes aliases and sets this to make it an Error.
  bool strictUniqueValueReferences = false;
};

// Every finding, in a stable order (description, interfaces, units, types, variables, structure).
std::vector<Finding> checkRules(const ModelDescription& description, const RuleOptions& options = {});

// True when no finding has Severity::Error.
bool passes(const std::vector<Finding>& findings);

// "error [rule, FMI 2.0 section 2.2.7] location: message", one finding per line (the finding's
// standard: "FMI 3.0 section ..." for FMI 3.0 findings).
std::string formatFindings(const std::vector<Finding>& findings);

}  // namespace flexarm::md

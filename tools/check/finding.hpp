#pragma once
// The findings of `flexarm check`: one record for every stage, the same as the description rules
// use (md::Finding: rule, section, severity, location, message), so that archive, schema,
// semantic, binary and runtime problems read alike. A section names the FMI 2.0.x standard
// ("2.1.5"), or the FMI 3.0.x one for a finding marked by inFmi3(); the result comparison follows the FMI Cross-Check rules instead, and its section
// starts with kCrossCheckSection ("XC 9.2").
#include <cstddef>
#include <string>
#include <vector>

#include "modelDescription/rules.hpp"

namespace flexarm::check {

using md::Finding;
using md::Severity;

// The prefix of sections that cite the FMI Cross-Check rules (version 4.1, FMI-CROSS-CHECK-RULES.md
// of modelica/fmi-cross-check) rather than the standard.
inline constexpr const char* kCrossCheckSection = "XC ";

Finding errorFinding(std::string rule, std::string section, std::string location, std::string message);
Finding warningFinding(std::string rule, std::string section, std::string location, std::string message);
Finding infoFinding(std::string rule, std::string section, std::string location, std::string message);

// The same finding, its section one of the FMI 3.0.x standard.
Finding inFmi3(Finding finding);

// "error [guid-refused, FMI 2.0 section 2.1.5] fmi2Instantiate: message" (or "..., FMI Cross-Check
// rules 9.2]" for a cross-check section, "[check-budget]" for a finding of the checker's own that
// no section speaks of); the location is left out when it is empty.
std::string formatFinding(const Finding& finding);

std::size_t countFindings(const std::vector<Finding>& findings, Severity severity);

// Appends `more` to `findings`, leaving out exact repeats (every probe's child process reports a
// NULL log category again, for example).
void appendUnique(std::vector<Finding>& findings, const std::vector<Finding>& more);

}  // namespace flexarm::check

#include "tools/check/finding.hpp"

#include <algorithm>

namespace flexarm::check {

Finding errorFinding(std::string rule, std::string section, std::string location, std::string message) {
  return Finding{std::move(rule), std::move(section), Severity::Error, std::move(location), std::move(message)};
}

Finding warningFinding(std::string rule, std::string section, std::string location, std::string message) {
  return Finding{std::move(rule), std::move(section), Severity::Warning, std::move(location), std::move(message)};
}

Finding infoFinding(std::string rule, std::string section, std::string location, std::string message) {
  return Finding{std::move(rule), std::move(section), Severity::Info, std::move(location), std::move(message)};
}

Finding inFmi3(Finding finding) {
  finding.standard = "3.0";
  return finding;
}

std::string formatFinding(const Finding& finding) {
  const std::string prefix = kCrossCheckSection;
  const bool crossCheck = finding.section.rfind(prefix, 0) == 0;
  const std::string source = finding.section.empty() ? std::string()
                             : crossCheck           ? ", FMI Cross-Check rules " + finding.section.substr(prefix.size())
                                                    : ", FMI " + finding.standard + " section " + finding.section;
  std::string line = std::string(md::toString(finding.severity)) + " [" + finding.rule + source + "] ";
  if (!finding.location.empty()) line += finding.location + ": ";
  return line + finding.message;
}

std::size_t countFindings(const std::vector<Finding>& findings, Severity severity) {
  return static_cast<std::size_t>(
      std::count_if(findings.begin(), findings.end(), [&](const Finding& f) { return f.severity == severity; }));
}

void appendUnique(std::vector<Finding>& findings, const std::vector<Finding>& more) {
  for (const Finding& f : more) {
    if (std::find(findings.begin(), findings.end(), f) == findings.end()) findings.push_back(f);
  }
}

}  // namespace flexarm::check

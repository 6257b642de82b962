#include "tools/importer/fmi2_status.hpp"

#include <utility>

namespace flexarm::importer {
namespace {

std::string composeMessage(const std::string& function, const std::string& instanceName,
                           const std::string& status, const std::string& lastLogLine,
                           const std::string& detail) {
  std::string message = function + " failed for instance '" + instanceName + "' with " + status;
  if (!detail.empty()) {
    message += " (" + detail + ")";
  }
  message += lastLogLine.empty() ? "; the FMU logged no message"
                                 : "; last FMU message: " + lastLogLine;
  return message;
}

}  // namespace

std::string statusName(fmi2Status status) {
  switch (status) {
    case fmi2OK:
      return "fmi2OK";
    case fmi2Warning:
      return "fmi2Warning";
    case fmi2Discard:
      return "fmi2Discard";
    case fmi2Error:
      return "fmi2Error";
    case fmi2Fatal:
      return "fmi2Fatal";
    case fmi2Pending:
      return "fmi2Pending";
  }
  return "unknown fmi2Status " + std::to_string(static_cast<int>(status));
}

FmuCallError::FmuCallError(std::string function, std::string instanceName, fmi2Status status,
                           std::string statusName, std::string lastLogLine, const std::string& detail)
    : Error(ErrorCode::SolverFailure,
            composeMessage(function, instanceName, statusName, lastLogLine, detail)),
      function_(std::move(function)),
      instanceName_(std::move(instanceName)),
      status_(status),
      statusName_(std::move(statusName)),
      lastLogLine_(std::move(lastLogLine)) {}

Fmi2CallError::Fmi2CallError(std::string function, std::string instanceName, fmi2Status status,
                             std::string lastLogLine, const std::string& detail)
    : FmuCallError(std::move(function), std::move(instanceName), status, importer::statusName(status),
                   std::move(lastLogLine), detail) {}

}  // namespace flexarm::importer

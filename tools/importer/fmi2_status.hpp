#pragma once
// FMI 2.0 status values (section 2.1.3) in the importer: their names for messages, and the error
// raised when an FMU function fails. The error carries what a user needs to find the cause: the
// function, the instance, the status and the last message the FMU logged for that instance.
#include <string>
#include <string_view>

#include "fmi2/fmi2FunctionTypes.h"
#include "common/error.hpp"

namespace flexarm::importer {

// "fmi2OK", "fmi2Warning", ...; "unknown fmi2Status <n>" for a value outside the enumeration
// (an FMU can return anything).
std::string statusName(fmi2Status status);

// A failed call of an FMU function, whatever the FMI version: what a user needs to find the cause
// (the function, the instance, the status and the last message the FMU logged for that instance).
// status() is in FMI 2.0 numbering, which FMI 3.0 keeps for fmi3OK to fmi3Fatal (FMI 3.0 section
// 2.2.4); statusName() spells it in the FMU's own version ("fmi3Discard").
class FmuCallError : public Error {
 public:
  FmuCallError(std::string function, std::string instanceName, fmi2Status status, std::string statusName,
               std::string lastLogLine, const std::string& detail);

  const std::string& function() const noexcept { return function_; }
  const std::string& instanceName() const noexcept { return instanceName_; }
  fmi2Status status() const noexcept { return status_; }
  const std::string& statusName() const noexcept { return statusName_; }
  const std::string& lastLogLine() const noexcept { return lastLogLine_; }

 private:
  std::string function_;
  std::string instanceName_;
  fmi2Status status_;
  std::string statusName_;
  std::string lastLogLine_;
};

class Fmi2CallError : public FmuCallError {
 public:
  // `detail` adds context such as "returned NULL" or "GUID {...}"; `lastLogLine` is empty when
  // the FMU logged nothing.
  Fmi2CallError(std::string function, std::string instanceName, fmi2Status status,
                std::string lastLogLine, const std::string& detail = {});
};

}  // namespace flexarm::importer

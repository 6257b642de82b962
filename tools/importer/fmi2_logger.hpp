#pragma once
// The importer's side of FMU logging (FMI 2.0 section 2.1.5, fmi2CallbackLogger). Each instance
// owns one InstanceLog; its address is the componentEnvironment handed to fmi2Instantiate, and the
// FMU passes it back with every message, so the callback finds the right instance without any
// global table. The log keeps the instance's last message for error reports.
#include <cstdarg>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "fmi2/fmi2FunctionTypes.h"

namespace flexarm::importer {

struct LogMessage {
  std::string instanceName;
  fmi2Status status = fmi2OK;
  std::string category;
  std::string message;  // already formatted from the FMU's printf-style format and arguments
  int fmiVersion = 2;   // 3 for an FMI 3.0 FMU: the status is then named fmi3OK, ... (same values)
};

// "[instance] [status] [category] message"
std::string formatLogLine(const LogMessage& message);

using LogSink = std::function<void(const LogMessage&)>;

// Writes each formatted line to stderr in one call, so lines of concurrent instances do not mix.
LogSink standardErrorSink();

class InstanceLog {
 public:
  InstanceLog(std::string instanceName, LogSink sink);
  InstanceLog(const InstanceLog&) = delete;  // its address is the FMU's componentEnvironment
  InstanceLog& operator=(const InstanceLog&) = delete;

  // Keeps the message as the last one and hands it to the sink. Never throws: it runs inside a C
  // callback, where an exception would cross the FMU's stack frames.
  void record(LogMessage message) noexcept;

  std::optional<LogMessage> lastMessage() const;
  // The last message as formatLogLine gives it, or "" when the FMU logged nothing.
  std::string lastLine() const;
  const std::string& instanceName() const noexcept { return instanceName_; }

  fmi2ComponentEnvironment environment() noexcept { return this; }

 private:
  std::string instanceName_;
  LogSink sink_;
  mutable std::mutex mutex_;  // an FMU may log from a thread of its own
  std::optional<LogMessage> last_;
};

// Formats an FMU's printf-style message with its arguments (vsnprintf into a buffer, growing it
// when needed); a NULL format gives "". The result is only ever printed through "%s".
std::string formatFmuMessage(const char* format, va_list arguments);

// The fmi2CallbackLogger given to every FMU. componentEnvironment must be the InstanceLog* of the
// instance; a NULL environment is ignored (the FMU broke the rule of passing it back unchanged).
void logFromFmu(fmi2ComponentEnvironment componentEnvironment, fmi2String instanceName,
                fmi2Status status, fmi2String category, fmi2String message, ...);

}  // namespace flexarm::importer

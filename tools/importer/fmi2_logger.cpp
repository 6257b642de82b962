#include "tools/importer/fmi2_logger.hpp"

#include <array>
#include <cstdio>
#include <utility>

#include "tools/importer/fmi2_status.hpp"

namespace flexarm::importer {
namespace {

// A message longer than this is cut: an FMU must not be able to make the importer allocate
// without bound.
constexpr int kMaxMessageBytes = 1 << 20;

}  // namespace

std::string formatLogLine(const LogMessage& message) {
  std::string status = statusName(message.status);
  if (message.fmiVersion == 3 && status.rfind("fmi2", 0) == 0) status[3] = '3';
  return "[" + message.instanceName + "] [" + status + "] [" +
         message.category + "] " + message.message;
}

LogSink standardErrorSink() {
  return [](const LogMessage& message) {
    const std::string line = formatLogLine(message) + "\n";
    std::fputs(line.c_str(), stderr);
  };
}

InstanceLog::InstanceLog(std::string instanceName, LogSink sink)
    : instanceName_(std::move(instanceName)), sink_(std::move(sink)) {}

void InstanceLog::record(LogMessage message) noexcept {
  try {
    {
      const std::lock_guard lock(mutex_);
      last_ = message;
    }
    if (sink_) {
      sink_(message);
    }
  } catch (...) {
    // Out of memory or a throwing sink: dropping one log line is better than unwinding into C.
  }
}

std::optional<LogMessage> InstanceLog::lastMessage() const {
  const std::lock_guard lock(mutex_);
  return last_;
}

std::string InstanceLog::lastLine() const {
  const auto last = lastMessage();
  return last ? formatLogLine(*last) : std::string();
}

std::string formatFmuMessage(const char* format, va_list arguments) {
  if (format == nullptr) {
    return {};
  }
  std::array<char, 512> buffer{};
  va_list firstPass;
  va_copy(firstPass, arguments);
  const int length = std::vsnprintf(buffer.data(), buffer.size(), format, firstPass);
  va_end(firstPass);
  if (length < 0) {
    return std::string("(message could not be formatted: ") + format + ")";
  }
  if (static_cast<std::size_t>(length) < buffer.size()) {
    return std::string(buffer.data(), static_cast<std::size_t>(length));
  }
  const int kept = length < kMaxMessageBytes ? length : kMaxMessageBytes;
  std::string message(static_cast<std::size_t>(kept), '\0');
  va_list secondPass;
  va_copy(secondPass, arguments);
  std::vsnprintf(message.data(), message.size() + 1, format, secondPass);
  va_end(secondPass);
  return message;
}

void logFromFmu(fmi2ComponentEnvironment componentEnvironment, fmi2String instanceName,
                fmi2Status status, fmi2String category, fmi2String message, ...) {
  auto* log = static_cast<InstanceLog*>(componentEnvironment);
  if (log == nullptr) {
    return;
  }
  // va_end must run on every path, so the formatting (which may throw bad_alloc) is caught
  // between va_start and va_end.
  std::string text;
  va_list arguments;
  va_start(arguments, message);
  try {
    text = formatFmuMessage(message, arguments);
  } catch (...) {
    text.clear();
  }
  va_end(arguments);
  try {
    LogMessage entry;
    // The importer's own name for the instance is authoritative; the FMU's copy is shown as well
    // when it differs, so that a confused FMU is visible in the log.
    entry.instanceName = log->instanceName();
    if (instanceName != nullptr && log->instanceName() != instanceName) {
      entry.instanceName += " (FMU says '" + std::string(instanceName) + "')";
    }
    entry.status = status;
    entry.category = category != nullptr ? category : "";
    entry.message = std::move(text);
    log->record(std::move(entry));
  } catch (...) {
    // See InstanceLog::record: nothing may unwind into the FMU.
  }
}

}  // namespace flexarm::importer

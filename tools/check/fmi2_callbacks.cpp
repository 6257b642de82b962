#include "tools/check/fmi2_callbacks.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdlib>

#include "tools/importer/fmi2_logger.hpp"
#include "tools/importer/fmi2_status.hpp"

namespace flexarm::check {
namespace {

CallbackLog* activeLog = nullptr;  // the child process's one log
constexpr std::size_t kRecentLines = 8;
constexpr std::size_t kMaxShownName = 120;

// A name the FMU passed, made printable (a dangling pointer may point at anything).
std::string printable(const char* text) {
  std::string out;
  for (std::size_t i = 0; text[i] != '\0' && i < kMaxShownName; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  return out;
}

void checkerLogger(fmi2ComponentEnvironment environment, fmi2String instanceName, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
  CallbackLog* log = activeLog;
  if (log == nullptr) return;
  try {
    va_list arguments;
    va_start(arguments, message);
    const std::string text = importer::formatFmuMessage(message, arguments);
    va_end(arguments);
    ++log->messages;
    if (environment != static_cast<fmi2ComponentEnvironment>(log)) log->environmentChanged = true;
    const std::string name = instanceName != nullptr ? printable(instanceName) : std::string("(NULL)");
    const auto& names = log->expectedInstanceNames;
    if (!log->unexpectedInstanceName && std::find(names.begin(), names.end(), name) == names.end())
      log->unexpectedInstanceName = name;
    if (category == nullptr && !log->nullCategoryMessage) log->nullCategoryMessage = text;
    log->recent.push_back("[" + name + "] [" + importer::statusName(status) + "] [" +
                          (category != nullptr ? std::string(category) : std::string("NULL")) + "] " + text);
    if (log->recent.size() > kRecentLines) log->recent.pop_front();
  } catch (...) {
    // Never unwind into the FMU's C frames.
  }
}

void* allocateMemory(std::size_t count, std::size_t size) { return std::calloc(count, size); }
void freeMemory(void* pointer) { std::free(pointer); }

}  // namespace

CheckerCallbacks::CheckerCallbacks(std::string expectedInstanceName) {
  log_.expectedInstanceNames.push_back(std::move(expectedInstanceName));
  functions_.logger = checkerLogger;
  functions_.allocateMemory = allocateMemory;
  functions_.freeMemory = freeMemory;
  functions_.stepFinished = nullptr;  // fmi2DoStep is called synchronously
  functions_.componentEnvironment = &log_;
  activeLog = &log_;
}

void CheckerCallbacks::expectInstanceName(const std::string& name) {
  auto& names = log_.expectedInstanceNames;
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

CheckerCallbacks::~CheckerCallbacks() {
  if (activeLog == &log_) activeLog = nullptr;
}

std::string lastMessageSuffix(const CallbackLog& log) {
  const std::string last = log.lastLine();
  return last.empty() ? std::string(" (the FMU logged nothing)") : " (the FMU's last message: " + last + ")";
}

}  // namespace flexarm::check

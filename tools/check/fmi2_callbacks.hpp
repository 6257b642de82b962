#pragma once
// The callbacks `flexarm check` hands to fmi2Instantiate (FMI 2.0 section 2.1.5), and what they
// observe about the FMU's logging: whether the category is ever NULL, whether the FMU passes
// componentEnvironment back unchanged, and under which instance name it logs (the checker
// overwrites its copy of the name right after fmi2Instantiate, InstanceNameBuffer in
// fmu_session.hpp, so an FMU that kept the pointer logs the overwritten bytes). allocateMemory is
// calloc and freeMemory free, as the standard asks.
//
// Used only inside a child process (isolation.hpp), one CheckerCallbacks at a time: the logger
// finds its log through a process-wide pointer, so it never has to trust the environment pointer
// an FMU passes back.
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "fmi2/fmi2FunctionTypes.h"

namespace flexarm::check {

struct CallbackLog {
  std::vector<std::string> expectedInstanceNames;  // of every instance made in this child
  std::size_t messages = 0;
  std::optional<std::string> nullCategoryMessage;    // the first message logged with a NULL category
  std::optional<std::string> unexpectedInstanceName;  // the first name that was not the expected one
  bool environmentChanged = false;                    // componentEnvironment not passed back unchanged
  std::deque<std::string> recent;                     // the last few lines, for error messages

  // "[name] [fmi2Error] [category] text" of the last message, or "" when there was none.
  std::string lastLine() const { return recent.empty() ? std::string() : recent.back(); }
};

class CheckerCallbacks {
 public:
  explicit CheckerCallbacks(std::string expectedInstanceName);
  ~CheckerCallbacks();
  CheckerCallbacks(const CheckerCallbacks&) = delete;
  CheckerCallbacks& operator=(const CheckerCallbacks&) = delete;

  const fmi2CallbackFunctions* functions() const { return &functions_; }
  CallbackLog& log() { return log_; }
  // One more name the FMU may log under, for another instance in the same child.
  void expectInstanceName(const std::string& name);

 private:
  CallbackLog log_;
  fmi2CallbackFunctions functions_{};
};

// " (the FMU's last message: ...)" or "" when it logged nothing.
std::string lastMessageSuffix(const CallbackLog& log);

}  // namespace flexarm::check

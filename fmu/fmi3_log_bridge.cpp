#include "fmu/fmi3_log_bridge.hpp"

#include <cstdarg>
#include <cstring>
#include <string>

#include "fmu/instance_logger.hpp"

namespace flexarm::fmu {

void Fmi3LogBridge::log(fmi2ComponentEnvironment bridge, fmi2String, fmi2Status status, fmi2String category,
                        fmi2String message, ...) {
  // InstanceLogger passes every message through "%s" (instance_logger.cpp).
  const char* text = message;
  if (message != nullptr && std::strcmp(message, "%s") == 0) {
    va_list arguments;
    va_start(arguments, message);
    text = va_arg(arguments, const char*);
    va_end(arguments);
  }
  static_cast<Fmi3LogBridge*>(bridge)->forward(status, category, text != nullptr ? text : "");
}

void Fmi3LogBridge::forward(fmi2Status status, const char* category, const char* message) noexcept {
  if (callback_ == nullptr) return;
  if (muted_ && category != nullptr && std::strcmp(category, kLogCalls) == 0) return;
  try {
    std::string text;
    const char* rest = message;
    // The instance's call name: "fmi2" and the identifier after it, up to ':' or '('.
    if (serving_ != nullptr && std::strncmp(message, "fmi2", 4) == 0) {
      const char* end = message + 4;
      while ((*end >= 'A' && *end <= 'Z') || (*end >= 'a' && *end <= 'z') || (*end >= '0' && *end <= '9')) ++end;
      if (*end == ':' || *end == '(') {
        text = serving_;
        rest = end;
      }
    }
    for (const char* c = rest; *c != '\0'; ++c) {
      text += *c;
      if (*c == '#') text += '#';
    }
    callback_(environment_, static_cast<fmi3Status>(status), category, text.c_str());
  } catch (...) {
    // Out of memory while formatting: the message is lost, never the importer.
  }
}

}  // namespace flexarm::fmu

#include "tools/check/binary_checks.hpp"

#include <cstring>
#include <optional>

#include "fmi2/fmi2FunctionTypes.h"
#include "common/error.hpp"
#include "tools/importer/fmi2_binary.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {
namespace {

// The first bytes of a returned string, or "(NULL)".
std::string shownString(const char* text) {
  if (text == nullptr) return "(NULL)";
  return std::string(text, strnlen(text, 64));
}

}  // namespace

std::optional<importer::SharedLibrary> loadBinaryInChild(const std::filesystem::path& binary,
                                                         const std::string& shownPath, const char* section,
                                                         const char* standard, ChildChannel& channel) {
  channel.progress("dlopen " + shownPath);
  std::optional<importer::SharedLibrary> library;
  try {
    library.emplace(binary);
  } catch (const Error& e) {
    std::string message = e.what();
    const std::string full = binary.string();
    if (const auto at = message.find(full); at != std::string::npos) message.replace(at, full.size(), shownPath);
    Finding finding = errorFinding("binary-loadable", section, shownPath, message);
    finding.standard = standard;
    channel.finding(finding);
  }
  return library;
}

void checkBinary(const std::filesystem::path& binary, const std::string& shownPath, Fmi2Interface interface,
                 ChildChannel& channel) {
  const std::optional<importer::SharedLibrary> library = loadBinaryInChild(binary, shownPath, "2.3", "2.0", channel);
  if (!library) return;
  const std::vector<std::string> missing = missingFunctions(*library, interface);
  if (!missing.empty()) {
    std::string names;
    for (const std::string& name : missing) names += (names.empty() ? "" : ", ") + name;
    channel.finding(errorFinding("required-functions", "2.3", shownPath,
                                 "does not export " + names + "; " +
                                     (interface == Fmi2Interface::CoSimulation
                                          ? "a co-simulation FMU must export every function of sections 2.1 and 4.2"
                                          : "a Model Exchange FMU must export every function of sections 2.1 and 3.2") +
                                     ", also those of capabilities it does not offer"));
  }
  if (void* symbol = library->findSymbol("fmi2GetTypesPlatform")) {
    channel.progress("fmi2GetTypesPlatform");
    const char* platform = reinterpret_cast<fmi2GetTypesPlatformTYPE*>(symbol)();
    if (platform == nullptr || std::strcmp(platform, importer::kExpectedFmi2TypesPlatform) != 0)
      channel.finding(errorFinding("types-platform", "2.1.4", "fmi2GetTypesPlatform",
                                   "returned \"" + shownString(platform) + "\"; the FMI 2.0 headers define \"" +
                                       importer::kExpectedFmi2TypesPlatform + "\""));
  }
  if (void* symbol = library->findSymbol("fmi2GetVersion")) {
    channel.progress("fmi2GetVersion");
    const char* version = reinterpret_cast<fmi2GetVersionTYPE*>(symbol)();
    if (version == nullptr || std::strcmp(version, importer::kExpectedFmi2Version) != 0)
      channel.finding(errorFinding("version-function", "2.1.4", "fmi2GetVersion",
                                   "returned \"" + shownString(version) + "\"; an FMI 2.0 binary returns \"" +
                                       importer::kExpectedFmi2Version + "\""));
  }
}

}  // namespace flexarm::check

#include "tools/importer/fmi3_binary.hpp"

#include <cstring>
#include <string>

#include "common/error.hpp"

namespace flexarm::importer {

Fmi3Binary::Fmi3Binary(const std::filesystem::path& sharedLibrary)
    : library_(sharedLibrary), functions_(resolveFmi3Functions(library_)) {
  const char* reported = functions_.getVersion();
  if (reported == nullptr || std::strcmp(reported, kExpectedFmi3Version) != 0) {
    throw Error(ErrorCode::Unsupported,
                "FMU binary '" + path().string() + "': fmi3GetVersion() returned " +
                    (reported == nullptr ? std::string("NULL") : "\"" + std::string(reported) + "\"") +
                    "; only \"3.0\" is supported (FMI 3.0 section 2.2.5)");
  }
}

}  // namespace flexarm::importer

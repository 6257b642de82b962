#include "tools/importer/fmu_package.hpp"

#include <system_error>
#include <utility>

#include "common/error.hpp"
#include "modelDescription/parser.hpp"
#include "tools/importer/resource_uri.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::importer {
namespace {

std::string fmuLabel(const std::filesystem::path& fmu) { return "FMU '" + fmu.string() + "'"; }

// Runs `step` and prefixes any flexarm::Error with the FMU's name, keeping its code. The inner
// messages name files in the temporary folder, which mean nothing to a user: they are shown
// relative to the archive instead ("binaries/linux64/x.so").
template <typename Step>
auto withFmuContext(const std::filesystem::path& fmu, const std::filesystem::path& folder,
                    Step&& step) {
  try {
    return step();
  } catch (const Error& error) {
    throw Error(error.code(), fmuLabel(fmu) + ": " + withoutFolderPrefix(error.what(), folder));
  }
}

// The modelIdentifier becomes a file name (section 2.4: binaries/<platform>/<id>.so), so it must
// not be able to point anywhere else.
void requireUsableModelIdentifier(const std::filesystem::path& fmu, const std::string& identifier) {
  if (identifier.empty() || identifier.find('/') != std::string::npos ||
      identifier.find('\\') != std::string::npos || identifier.front() == '.') {
    throw Error(ErrorCode::Parse, fmuLabel(fmu) + ": modelIdentifier '" + identifier +
                                      "' cannot name a binary; it must be a plain file name");
  }
}

md::ModelDescription readDescription(const std::filesystem::path& fmu,
                                     const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / "modelDescription.xml";
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(file, ignored)) {
    throw Error(ErrorCode::Parse, fmuLabel(fmu) +
                                      ": the archive has no modelDescription.xml at its top "
                                      "level (FMI 2.0 section 2.4)");
  }
  md::ModelDescription description =
      withFmuContext(fmu, folder, [&] { return md::parseModelDescriptionFile(file); });
  if (description.fmiVersion != "2.0") {
    throw Error(ErrorCode::Unsupported, fmuLabel(fmu) + " is FMI version " +
                                            description.fmiVersion + "; only 2.0 is supported");
  }
  if (!description.coSimulation) {
    throw Error(ErrorCode::Unsupported,
                fmuLabel(fmu) +
                    " does not support co-simulation: its modelDescription.xml has no "
                    "CoSimulation element (FMI 2.0 section 4.3.1), and the master runs "
                    "co-simulation FMUs only");
  }
  requireUsableModelIdentifier(fmu, description.coSimulation->modelIdentifier);
  return description;
}

std::filesystem::path locateBinary(const std::filesystem::path& fmu,
                                   const std::filesystem::path& folder,
                                   const md::ModelDescription& description) {
  const std::filesystem::path relative = hostBinaryEntryName(description.coSimulation->modelIdentifier);
  const std::filesystem::path binary = folder / relative;
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(binary, ignored)) {
    throw Error(ErrorCode::Unsupported, fmuLabel(fmu) + " has no binary for this platform: " +
                                            relative.string() + " is missing from the archive");
  }
  return binary;
}

}  // namespace

// Member order matters: the library is closed before the folder holding it is removed.
struct FmuPackage::Unpacked {
  Unpacked(const std::filesystem::path& fmu, const PackageOptions& options)
      : folder(options.temporaryPrefix),
        description(extractAndRead(fmu, folder.path(), options)),
        binaryPath(locateBinary(fmu, folder.path(), description)),
        binary(withFmuContext(fmu, folder.path(),
                              [&] { return std::make_shared<const Fmi2Binary>(binaryPath); })),
        resourceUri(fileUriFromPath(folder.path() / "resources") + "/") {}

  static md::ModelDescription extractAndRead(const std::filesystem::path& fmu,
                                             const std::filesystem::path& into,
                                             const PackageOptions& options) {
    // The archive's own messages already name the .fmu file.
    extractArchive(fmu, into, options.limits);
    return readDescription(fmu, into);
  }

  TemporaryFolder folder;
  md::ModelDescription description;
  std::filesystem::path binaryPath;
  std::shared_ptr<const Fmi2Binary> binary;
  std::string resourceUri;
};

FmuPackage::FmuPackage(const std::filesystem::path& fmuFile, const PackageOptions& options)
    : fmuFile_(fmuFile), unpacked_(std::make_shared<const Unpacked>(fmuFile, options)) {}

const md::ModelDescription& FmuPackage::description() const noexcept {
  return unpacked_->description;
}

const md::CoSimulationCapabilities& FmuPackage::coSimulation() const noexcept {
  return *unpacked_->description.coSimulation;
}

const std::filesystem::path& FmuPackage::unpackedFolder() const noexcept {
  return unpacked_->folder.path();
}

std::filesystem::path FmuPackage::binaryPath() const { return unpacked_->binaryPath; }

std::string FmuPackage::resourceUri() const { return unpacked_->resourceUri; }

std::shared_ptr<const Fmi2Binary> FmuPackage::binary() const {
  // Aliasing: the pointer is the binary, the ownership is the whole unpacked FMU, folder included.
  return {unpacked_, unpacked_->binary.get()};
}

Fmi2Instance FmuPackage::instantiate(const std::string& instanceName, bool loggingOn,
                                     LogSink sink) const {
  InstanceSettings settings;
  settings.instanceName = instanceName;
  settings.loggingOn = loggingOn;
  settings.sink = std::move(sink);
  return instantiate(std::move(settings));
}

Fmi2Instance FmuPackage::instantiate(InstanceSettings settings) const {
  if (settings.guid.empty()) {
    settings.guid = unpacked_->description.guid;
  }
  if (settings.resourceUri.empty()) {
    settings.resourceUri = unpacked_->resourceUri;
  }
  return Fmi2Instance(binary(), std::move(settings));
}

}  // namespace flexarm::importer

#include "tools/importer/fmu_package.hpp"

#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>

#include "common/error.hpp"
#include "modelDescription/fmi3_parser.hpp"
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

std::filesystem::path descriptionFile(const std::filesystem::path& fmu, const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / "modelDescription.xml";
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(file, ignored)) {
    throw Error(ErrorCode::Parse, fmuLabel(fmu) +
                                      ": the archive has no modelDescription.xml at its top "
                                      "level (FMI 2.0 section 2.4, FMI 3.0 section 2.5.1)");
  }
  return file;
}

md::ModelDescription readDescription(const std::filesystem::path& fmu,
                                     const std::filesystem::path& folder) {
  const std::filesystem::path file = descriptionFile(fmu, folder);
  md::ModelDescription description =
      withFmuContext(fmu, folder, [&] { return md::parseModelDescriptionFile(file); });
  if (description.fmiVersion != "2.0") {
    throw Error(ErrorCode::Unsupported, fmuLabel(fmu) + " is FMI version " +
                                            description.fmiVersion + "; only 2.0 and 3.0 are supported");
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

// The file's fmiVersion, read before choosing a parser; "" when the XML does not say (the FMI 2.0
// parser then reports what is wrong).
std::string fmiVersionOf(const std::filesystem::path& fmu, const std::filesystem::path& folder) {
  const std::filesystem::path file = descriptionFile(fmu, folder);
  return withFmuContext(fmu, folder, [&] {
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      return md::readFmiVersion(text);
    } catch (const Error&) {
      return std::string();
    }
  });
}

// FMI 3.0: the description, refused unless the master can run it as co-simulation.
md::Fmi3ModelDescription readFmi3Description(const std::filesystem::path& fmu, const std::filesystem::path& folder) {
  const std::filesystem::path file = descriptionFile(fmu, folder);
  md::Fmi3ModelDescription description = withFmuContext(fmu, folder, [&] {
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      return md::parseFmi3ModelDescription(text);
    } catch (const Error& e) {
      throw Error(e.code(), "modelDescription.xml: " + std::string(e.what()));
    }
  });
  if (!description.coSimulation) {
    const std::string offered = description.scheduledExecution && description.modelExchange
                                    ? "Model Exchange and Scheduled Execution"
                                : description.scheduledExecution ? "Scheduled Execution"
                                                                 : "Model Exchange";
    throw Error(ErrorCode::Unsupported,
                fmuLabel(fmu) + " is an FMI 3.0 FMU of " + offered +
                    " only (no CoSimulation element, FMI 3.0 section 4.4); the master runs co-simulation FMUs only" +
                    (description.scheduledExecution ? " and does not run Scheduled Execution (docs/master.md)" : ""));
  }
  for (const md::Fmi3Variable& v : description.modelVariables) {
    if (v.type == md::Fmi3Type::Clock && !md::isPeriodicInputClock(v)) {
      throw Error(ErrorCode::Unsupported,
                  fmuLabel(fmu) + " declares clock '" + v.name + "' (causality " + std::string(md::toString(v.causality)) +
                      ", intervalVariability " + (v.intervalVariability.empty() ? "absent" : v.intervalVariability) +
                      "); the master activates only time-based periodic input clocks (intervalVariability constant, "
                      "fixed or tunable, FMI 3.0 section 2.2.8.2) at their ticks (docs/master.md)");
    }
  }
  requireUsableModelIdentifier(fmu, description.coSimulation->modelIdentifier);
  return description;
}

std::filesystem::path locateBinary(const std::filesystem::path& fmu,
                                   const std::filesystem::path& folder,
                                   const std::string& modelIdentifier, int fmiVersion) {
  const std::filesystem::path relative =
      fmiVersion == 3 ? hostFmi3BinaryEntryName(modelIdentifier) : hostBinaryEntryName(modelIdentifier);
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
  Unpacked(const std::filesystem::path& fmu, const PackageOptions& options) : folder(options.temporaryPrefix) {
    // The archive's own messages already name the .fmu file.
    extractArchive(fmu, folder.path(), options.limits);
    if (fmiVersionOf(fmu, folder.path()) == "3.0") {
      fmiVersion = 3;
      fmi3 = std::make_shared<const md::Fmi3ModelDescription>(readFmi3Description(fmu, folder.path()));
      view = std::make_shared<const Fmi3ScalarView>(withFmuContext(fmu, folder.path(), [&] { return makeScalarView(*fmi3); }));
      description = view->description;
      binaryPath = locateBinary(fmu, folder.path(), fmi3->coSimulation->modelIdentifier, 3);
      binary3 = withFmuContext(fmu, folder.path(), [&] { return std::make_shared<const Fmi3Binary>(binaryPath); });
    } else {
      description = readDescription(fmu, folder.path());
      binaryPath = locateBinary(fmu, folder.path(), description.coSimulation->modelIdentifier, 2);
      binary = withFmuContext(fmu, folder.path(), [&] { return std::make_shared<const Fmi2Binary>(binaryPath); });
    }
    resourceUri = fileUriFromPath(folder.path() / "resources") + "/";
    std::error_code ignored;
    if (std::filesystem::is_directory(folder.path() / "resources", ignored))
      resourcePath = (folder.path() / "resources" / "").string();  // "" appends the trailing separator
  }

  TemporaryFolder folder;
  int fmiVersion = 2;
  md::ModelDescription description;
  std::shared_ptr<const md::Fmi3ModelDescription> fmi3;
  std::shared_ptr<const Fmi3ScalarView> view;
  std::filesystem::path binaryPath;
  std::shared_ptr<const Fmi2Binary> binary;
  std::shared_ptr<const Fmi3Binary> binary3;
  std::string resourceUri;
  std::string resourcePath;  // FMI 3.0: a native path with a trailing separator, "" without resources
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

int FmuPackage::fmiVersion() const noexcept { return unpacked_->fmiVersion; }

const md::Fmi3ModelDescription* FmuPackage::fmi3Description() const noexcept { return unpacked_->fmi3.get(); }

std::shared_ptr<const Fmi2Binary> FmuPackage::binary() const {
  if (unpacked_->fmiVersion != 2)
    throw Error(ErrorCode::InvalidState, fmuLabel(fmuFile_) + " is an FMI 3.0 FMU: it has no FMI 2.0 binary");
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

FmuInstance FmuPackage::open(InstanceSettings settings) const {
  if (unpacked_->fmiVersion == 2) return FmuInstance(instantiate(std::move(settings)));
  Fmi3InstanceSettings fmi3;
  fmi3.instanceName = settings.instanceName;
  fmi3.instantiationToken = settings.guid.empty() ? unpacked_->fmi3->instantiationToken : settings.guid;
  fmi3.resourcePath = unpacked_->resourcePath;
  fmi3.visible = settings.visible;
  fmi3.loggingOn = settings.loggingOn;
  fmi3.sink = std::move(settings.sink);
  // Aliasing, as binary() does: the instance keeps the whole unpacked FMU alive.
  return FmuInstance(Fmi3CoSimulation(std::shared_ptr<const Fmi3Binary>(unpacked_, unpacked_->binary3.get()),
                                      unpacked_->fmi3, unpacked_->view, std::move(fmi3)));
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

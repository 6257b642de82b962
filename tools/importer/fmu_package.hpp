#pragma once
// An FMU opened end to end, knowing it only through the packaged file (FMI 2.0 section 2.4) and
// the C ABI: unzipped into a private temporary folder, modelDescription.xml parsed into the
// project's description data model, the binary of this platform (binaries/linux64/<id>.so,
// platform.hpp) loaded and checked.
// The folder and the library stay alive while the package or any of its instances lives (an FMU
// may read its resources at any time), and are removed when the last one goes.
#include <filesystem>
#include <memory>
#include <string>

#include "modelDescription/model_description.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/fmi2_binary.hpp"
#include "tools/importer/fmi2_instance.hpp"
#include "tools/importer/platform.hpp"

namespace flexarm::importer {

// The folder this program loads binaries from, "binaries/linux64" on x86-64 Linux.
inline const std::string kPlatformFolder = "binaries/" + std::string(kHostPlatform);

struct PackageOptions {
  ExtractionLimits limits;
  std::string temporaryPrefix = "flexarm-fmu-";
};

class FmuPackage {
 public:
  // Throws flexarm::Error with a message naming the .fmu file ("archive '<file>': ..." for archive
  // problems, "FMU '<file>' ..." for the rest, with paths inside the archive shown relative to
  // it): Io for a missing file, Parse for a bad archive or description, Unsupported for an FMI version other than 2.0, an FMU without
  // CoSimulation, a missing binary (naming the expected path inside the archive) or a binary that
  // lacks a function or reports another version or types platform.
  explicit FmuPackage(const std::filesystem::path& fmuFile, const PackageOptions& options = {});

  const std::filesystem::path& fmuFile() const noexcept { return fmuFile_; }
  const md::ModelDescription& description() const noexcept;
  const md::CoSimulationCapabilities& coSimulation() const noexcept;
  const std::filesystem::path& unpackedFolder() const noexcept;
  std::filesystem::path binaryPath() const;
  // file:///.../resources/ — with the trailing slash, so that an FMU can append file names.
  std::string resourceUri() const;
  // The loaded binary; holding it keeps the unpacked folder alive too.
  std::shared_ptr<const Fmi2Binary> binary() const;

  // A co-simulation instance with the description's GUID and the resource URI.
  Fmi2Instance instantiate(const std::string& instanceName, bool loggingOn = false,
                           LogSink sink = standardErrorSink()) const;
  // Same, with every setting given; an empty guid or resourceUri is filled from the package.
  Fmi2Instance instantiate(InstanceSettings settings) const;

 private:
  struct Unpacked;

  std::filesystem::path fmuFile_;
  std::shared_ptr<const Unpacked> unpacked_;
};

}  // namespace flexarm::importer

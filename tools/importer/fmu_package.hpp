#pragma once
// An FMU opened end to end, knowing it only through the packaged file (FMI 2.0 section 2.4, FMI
// 3.0 section 2.5) and the C ABI: unzipped into a private temporary folder, modelDescription.xml
// parsed by the parser of its fmiVersion, the binary of this platform (binaries/linux64/<id>.so
// for FMI 2.0, binaries/x86_64-linux/<id>.so for FMI 3.0; platform.hpp) loaded and checked.
// description() is the FMI 2.0-shaped model the master works on: for an FMI 3.0 FMU its scalar
// view (fmi3_scalar_view.hpp), and open() gives the instance the master uses for either version.
// The folder and the library stay alive while the package or any of its instances lives (an FMU
// may read its resources at any time), and are removed when the last one goes.
#include <filesystem>
#include <memory>
#include <string>

#include "modelDescription/model_description.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/fmi2_binary.hpp"
#include "modelDescription/fmi3_model_description.hpp"
#include "tools/importer/fmi2_instance.hpp"
#include "tools/importer/fmi3_binary.hpp"
#include "tools/importer/fmi3_scalar_view.hpp"
#include "tools/importer/fmu_instance.hpp"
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
  // it): Io for a missing file, Parse for a bad archive or description, Unsupported for an FMI version other than 2.0
  // and 3.0, an FMU without CoSimulation (an FMI 3.0 FMU of Model Exchange or Scheduled Execution
  // only), an FMI 3.0 FMU with a clock other than a time-based periodic input clock
  // (md::isPeriodicInputClock), a missing binary (naming the expected path inside the archive)
  // or a binary that lacks a function or reports another version or types platform.
  explicit FmuPackage(const std::filesystem::path& fmuFile, const PackageOptions& options = {});

  const std::filesystem::path& fmuFile() const noexcept { return fmuFile_; }
  const md::ModelDescription& description() const noexcept;
  int fmiVersion() const noexcept;  // 2 or 3
  // The FMI 3.0 description as the FMU gives it, or nullptr for an FMI 2.0 FMU.
  const md::Fmi3ModelDescription* fmi3Description() const noexcept;
  const md::CoSimulationCapabilities& coSimulation() const noexcept;
  const std::filesystem::path& unpackedFolder() const noexcept;
  std::filesystem::path binaryPath() const;
  // file:///.../resources/ — with the trailing slash, so that an FMU can append file names.
  std::string resourceUri() const;
  // The loaded FMI 2.0 binary; holding it keeps the unpacked folder alive too. Throws
  // flexarm::Error(InvalidState) for an FMI 3.0 FMU.
  std::shared_ptr<const Fmi2Binary> binary() const;

  // A co-simulation instance of either version, as the master uses it; an empty guid or
  // resourceUri is filled from the package (for FMI 3.0 the instantiationToken and the resources
  // folder's path).
  FmuInstance open(InstanceSettings settings) const;

  // An FMI 2.0 co-simulation instance with the description's GUID and the resource URI (throws
  // flexarm::Error(InvalidState) for an FMI 3.0 FMU: use open()).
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

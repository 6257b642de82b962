#include "tools/check/schema_location.hpp"

#include <cstdlib>

#include "common/error.hpp"
#include "tools/importer/program_path.hpp"

#ifndef FLEXARM_CHECK_DEFAULT_SCHEMA_DIR
#define FLEXARM_CHECK_DEFAULT_SCHEMA_DIR ""
#endif
#ifndef FLEXARM_CHECK_DEFAULT_FMI3_SCHEMA_DIR
#define FLEXARM_CHECK_DEFAULT_FMI3_SCHEMA_DIR ""
#endif

namespace flexarm::check {
namespace {

namespace fs = std::filesystem;

bool holdsSchema(const fs::path& folder, const SchemaKind& kind) {
  std::error_code ignored;
  return !folder.empty() && fs::is_regular_file(folder / kind.entryFile, ignored);
}

std::string shown(const fs::path& folder, const SchemaKind& kind) {
  return (folder / kind.entryFile).lexically_normal().string();
}

}  // namespace

std::vector<fs::path> installedSchemaFolders(const fs::path& executable, const SchemaKind& kind) {
  std::vector<fs::path> folders;
  if (!executable.empty() && executable.has_parent_path())
    folders.push_back((executable.parent_path().parent_path() / "share" / "flexarm" / kind.installedFolder).lexically_normal());
  folders.push_back(fs::path("/usr/local/share/flexarm") / kind.installedFolder);
  folders.push_back(fs::path("/usr/share/flexarm") / kind.installedFolder);
  return folders;
}

SchemaSearch processSchemaSearch(const std::optional<fs::path>& option, const SchemaKind& kind) {
  SchemaSearch search;
  search.kind = &kind;
  search.option = option;
  if (const char* value = std::getenv(kind.environmentVariable); value != nullptr && *value != '\0')
    search.environment = value;
  // An installed program never looks into the folder its build was configured with (beside the
  // source tree); it has its own prefix.
  if (!importer::runningProgramData().installed)
    search.buildFolder = &kind == &kFmi3Schema ? FLEXARM_CHECK_DEFAULT_FMI3_SCHEMA_DIR : FLEXARM_CHECK_DEFAULT_SCHEMA_DIR;
  search.installedFolders = installedSchemaFolders(importer::runningProgramPath().value_or(fs::path()), kind);
  return search;
}

SchemaLocation locateSchema(const SchemaSearch& search) {
  SchemaLocation location;
  const SchemaKind& kind = *search.kind;
  location.kind = search.kind;
  if (search.option) {
    if (!holdsSchema(*search.option, kind))
      throw Error(ErrorCode::InvalidArgument, std::string(kind.option) + " '" + search.option->string() +
                                                  "': the folder holds no " + kind.entryFile +
                                                  " (give the folder of the FMI " + kind.version + " XSD files)");
    location.source = SchemaSource::Option;
    location.folder = *search.option;
    return location;
  }
  if (search.environment) {
    if (holdsSchema(*search.environment, kind)) {
      location.source = SchemaSource::Environment;
      location.folder = fs::path(*search.environment);
      return location;
    }
    location.skipped = std::string(kind.environmentVariable) + "='" + *search.environment + "' holds no " +
                       kind.entryFile + ", so it was passed over";
  }
  if (holdsSchema(search.buildFolder, kind)) {
    location.source = SchemaSource::Build;
    location.folder = search.buildFolder;
    return location;
  }
  for (const fs::path& folder : search.installedFolders) {
    if (holdsSchema(folder, kind)) {
      location.source = SchemaSource::Installed;
      location.folder = folder;
      return location;
    }
  }
  return location;
}

std::string describeSchemaLocation(const SchemaLocation& location) {
  std::string line;
  const SchemaKind& kind = *location.kind;
  const std::string xsd = std::string("schema: FMI ") + kind.version + " XSD ";
  switch (location.source) {
    case SchemaSource::Option: line = xsd + "from " + kind.option + ": " + shown(*location.folder, kind); break;
    case SchemaSource::Environment:
      line = xsd + "from " + kind.environmentVariable + ": " + shown(*location.folder, kind);
      break;
    case SchemaSource::Build: line = xsd + "from the build's folder: " + shown(*location.folder, kind); break;
    case SchemaSource::Installed: line = xsd + "installed at " + shown(*location.folder, kind); break;
    case SchemaSource::None:
      line = std::string("schema: none found, so the description is checked without XSD validation (give the "
                         "folder of ") +
             kind.entryFile + " with " + kind.option + " DIR or " + kind.environmentVariable + ")";
      break;
  }
  if (!location.skipped.empty()) line += " (" + location.skipped + ")";
  return line;
}

}  // namespace flexarm::check

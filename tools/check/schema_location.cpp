#include "tools/check/schema_location.hpp"

#include <cstdlib>

#include "common/error.hpp"
#include "tools/importer/program_path.hpp"

#ifndef FLEXARM_CHECK_DEFAULT_SCHEMA_DIR
#define FLEXARM_CHECK_DEFAULT_SCHEMA_DIR ""
#endif

namespace flexarm::check {
namespace {

namespace fs = std::filesystem;

bool holdsSchema(const fs::path& folder) {
  std::error_code ignored;
  return !folder.empty() && fs::is_regular_file(folder / kSchemaEntryFile, ignored);
}

std::string shown(const fs::path& folder) { return (folder / kSchemaEntryFile).lexically_normal().string(); }

}  // namespace

std::vector<fs::path> installedSchemaFolders(const fs::path& executable) {
  std::vector<fs::path> folders;
  if (!executable.empty() && executable.has_parent_path())
    folders.push_back((executable.parent_path().parent_path() / "share" / "flexarm" / "fmi2-schema").lexically_normal());
  folders.emplace_back("/usr/local/share/flexarm/fmi2-schema");
  folders.emplace_back("/usr/share/flexarm/fmi2-schema");
  return folders;
}

SchemaSearch processSchemaSearch(const std::optional<fs::path>& option) {
  SchemaSearch search;
  search.option = option;
  if (const char* value = std::getenv(kSchemaEnvironmentVariable); value != nullptr && *value != '\0')
    search.environment = value;
  // An installed program never looks into the folder its build was configured with (beside the
  // source tree); it has its own prefix.
  if (!importer::runningProgramData().installed) search.buildFolder = FLEXARM_CHECK_DEFAULT_SCHEMA_DIR;
  search.installedFolders = installedSchemaFolders(importer::runningProgramPath().value_or(fs::path()));
  return search;
}

SchemaLocation locateSchema(const SchemaSearch& search) {
  SchemaLocation location;
  if (search.option) {
    if (!holdsSchema(*search.option))
      throw Error(ErrorCode::InvalidArgument, "--schema '" + search.option->string() + "': the folder holds no " +
                                                  kSchemaEntryFile + " (give the folder of the FMI 2.0 XSD files)");
    location.source = SchemaSource::Option;
    location.folder = *search.option;
    return location;
  }
  if (search.environment) {
    if (holdsSchema(*search.environment)) {
      location.source = SchemaSource::Environment;
      location.folder = fs::path(*search.environment);
      return location;
    }
    location.skipped = std::string(kSchemaEnvironmentVariable) + "='" + *search.environment + "' holds no " +
                       kSchemaEntryFile + ", so it was passed over";
  }
  if (holdsSchema(search.buildFolder)) {
    location.source = SchemaSource::Build;
    location.folder = search.buildFolder;
    return location;
  }
  for (const fs::path& folder : search.installedFolders) {
    if (holdsSchema(folder)) {
      location.source = SchemaSource::Installed;
      location.folder = folder;
      return location;
    }
  }
  return location;
}

std::string describeSchemaLocation(const SchemaLocation& location) {
  std::string line;
  switch (location.source) {
    case SchemaSource::Option: line = "schema: FMI 2.0 XSD from --schema: " + shown(*location.folder); break;
    case SchemaSource::Environment:
      line = std::string("schema: FMI 2.0 XSD from ") + kSchemaEnvironmentVariable + ": " + shown(*location.folder);
      break;
    case SchemaSource::Build: line = "schema: FMI 2.0 XSD from the build's folder: " + shown(*location.folder); break;
    case SchemaSource::Installed: line = "schema: FMI 2.0 XSD installed at " + shown(*location.folder); break;
    case SchemaSource::None:
      line = std::string("schema: none found, so the description is checked without XSD validation (give the "
                         "folder of ") +
             kSchemaEntryFile + " with --schema DIR or " + kSchemaEnvironmentVariable + ")";
      break;
  }
  if (!location.skipped.empty()) line += " (" + location.skipped + ")";
  return line;
}

}  // namespace flexarm::check

#pragma once
// Where `flexarm check` finds the official FMI 2.0 XSD files (fmi2ModelDescription.xsd and the
// files it includes), in this order, the first folder that holds fmi2ModelDescription.xsd:
//   1. --schema DIR                       (a folder without the file is an error: the user asked)
//   2. the environment's FLEXARM_FMI2_SCHEMA_DIR (skipped, and said so, when it lacks the file)
//   3. the build's folder                 (FLEXARM_FMI2_SCHEMA_DIR of the CMake configuration; not
//      for an installed program, tools/importer/program_path.hpp)
//   4. installed copies: <prefix>/share/flexarm/fmi2-schema, where <prefix> is the folder above
//      the one that holds the running program (an install of bin/flexarm), then
//      /usr/local/share/flexarm/fmi2-schema and /usr/share/flexarm/fmi2-schema
// Without any, the description is checked without XSD validation (the semantic rules still run),
// and the report's first line says so and how to give a schema.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace flexarm::check {

inline constexpr const char* kSchemaEnvironmentVariable = "FLEXARM_FMI2_SCHEMA_DIR";
inline constexpr const char* kSchemaEntryFile = "fmi2ModelDescription.xsd";

enum class SchemaSource { Option, Environment, Build, Installed, None };

// What to search, so that every source can be tested without changing the process.
struct SchemaSearch {
  std::optional<std::filesystem::path> option;       // --schema
  std::optional<std::string> environment;            // the variable's value, when set and not empty
  std::filesystem::path buildFolder;                 // empty when the build configured none
  std::vector<std::filesystem::path> installedFolders;
};

struct SchemaLocation {
  SchemaSource source = SchemaSource::None;
  std::optional<std::filesystem::path> folder;  // holds fmi2ModelDescription.xsd; none for None
  std::string skipped;                          // why an environment folder was passed over, or ""
};

// The installed folders for a program at `executable` (step 4 above).
std::vector<std::filesystem::path> installedSchemaFolders(const std::filesystem::path& executable);

// The search of this process: the given --schema, the environment, the build's folder and the
// installed folders of the running program (importer::runningProgramPath).
SchemaSearch processSchemaSearch(const std::optional<std::filesystem::path>& option);

// Throws flexarm::Error(InvalidArgument), naming the folder, when --schema holds no
// fmi2ModelDescription.xsd.
SchemaLocation locateSchema(const SchemaSearch& search);

// The report's first line: "schema: FMI 2.0 XSD from --schema: /x/fmi2ModelDescription.xsd", or
// "schema: none found; ..." with how to give one.
std::string describeSchemaLocation(const SchemaLocation& location);

}  // namespace flexarm::check

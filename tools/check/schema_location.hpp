#pragma once
// Where `flexarm check` finds the official FMI 2.0 XSD files (fmi2ModelDescription.xsd and the
// files it includes), or for an FMI 3.0 FMU the FMI 3.0 ones (fmi3ModelDescription.xsd: the same
// search with --fmi3-schema, FLEXARM_FMI3_SCHEMA_DIR, the build's FLEXARM_FMI3_STANDARD_DIR/schema
// and .../share/flexarm/fmi3-schema, SchemaKind), in this order, the first folder that holds
// fmi2ModelDescription.xsd:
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

// The names of one version's search.
struct SchemaKind {
  const char* version;              // "2.0"
  const char* entryFile;            // "fmi2ModelDescription.xsd"
  const char* environmentVariable;  // "FLEXARM_FMI2_SCHEMA_DIR"
  const char* installedFolder;      // "fmi2-schema", under share/flexarm
  const char* option;               // "--schema"
};
inline constexpr SchemaKind kFmi2Schema{"2.0", kSchemaEntryFile, kSchemaEnvironmentVariable, "fmi2-schema", "--schema"};
inline constexpr SchemaKind kFmi3Schema{"3.0", "fmi3ModelDescription.xsd", "FLEXARM_FMI3_SCHEMA_DIR", "fmi3-schema",
                                        "--fmi3-schema"};

enum class SchemaSource { Option, Environment, Build, Installed, None };

// What to search, so that every source can be tested without changing the process.
struct SchemaSearch {
  std::optional<std::filesystem::path> option;       // --schema
  std::optional<std::string> environment;            // the variable's value, when set and not empty
  std::filesystem::path buildFolder;                 // empty when the build configured none
  std::vector<std::filesystem::path> installedFolders;
  const SchemaKind* kind = &kFmi2Schema;
};

struct SchemaLocation {
  SchemaSource source = SchemaSource::None;
  std::optional<std::filesystem::path> folder;  // holds fmi2ModelDescription.xsd; none for None
  std::string skipped;                          // why an environment folder was passed over, or ""
  const SchemaKind* kind = &kFmi2Schema;
};

// The installed folders for a program at `executable` (step 4 above).
std::vector<std::filesystem::path> installedSchemaFolders(const std::filesystem::path& executable,
                                                          const SchemaKind& kind = kFmi2Schema);

// The search of this process: the given --schema, the environment, the build's folder and the
// installed folders of the running program (importer::runningProgramPath).
SchemaSearch processSchemaSearch(const std::optional<std::filesystem::path>& option,
                                 const SchemaKind& kind = kFmi2Schema);

// Throws flexarm::Error(InvalidArgument), naming the folder, when --schema holds no
// fmi2ModelDescription.xsd.
SchemaLocation locateSchema(const SchemaSearch& search);

// The report's first line: "schema: FMI 2.0 XSD from --schema: /x/fmi2ModelDescription.xsd", or
// "schema: none found; ..." with how to give one.
std::string describeSchemaLocation(const SchemaLocation& location);

}  // namespace flexarm::check

// The packaged FMUs as an importer's machine sees them.
#include <gtest/gtest.h>
#include <zip.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "modelDescription/parser.hpp"
#include "modelDescription/rules.hpp"
#include "modelDescription/xsd_check.hpp"

namespace {

std::vector<std::string> fmuIds() {
  std::vector<std::string> ids;
  std::stringstream list(FLEXARM_FMU_IDS);
  for (std::string id; std::getline(list, id, ',');)
    if (!id.empty()) ids.push_back(id);
  return ids;
}

std::filesystem::path fmuPath(const std::string& id) { return std::filesystem::path(FLEXARM_FMU_OUTPUT_DIR) / (id + ".fmu"); }
std::filesystem::path binaryPath(const std::string& id) {
  return std::filesystem::path(FLEXARM_FMU_STAGING_DIR) / id / "binaries" / "linux64" / (id + ".so");
}

std::string run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe.get()) != nullptr) out += buffer.data();
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// Every function of FMI 2.0 for Co-Simulation (sections 2.1 and 4.2), written out from the standard.
const std::set<std::string> kFmi2CoSimulationFunctions = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
    "fmi2Reset", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal",
    "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus"};

}  // namespace

TEST(Packaging, EveryFmuIsAZipWithTheStandardLayout) {
  ASSERT_FALSE(fmuIds().empty());
  for (const auto& id : fmuIds()) {
    int error = 0;
    zip_t* archive = zip_open(fmuPath(id).c_str(), ZIP_RDONLY, &error);
    ASSERT_NE(archive, nullptr) << fmuPath(id);
    std::set<std::string> files;
    for (zip_int64_t i = 0; i < zip_get_num_entries(archive, 0); ++i) {
      const std::string name = zip_get_name(archive, static_cast<zip_uint64_t>(i), 0);
      EXPECT_NE(name.front(), '/') << name;
      EXPECT_EQ(name.find(".."), std::string::npos) << name;
      EXPECT_EQ(name.find('\\'), std::string::npos) << name;
      if (name.back() != '/') files.insert(name);
    }
    zip_close(archive);
    std::set<std::string> expected{"modelDescription.xml", "binaries/linux64/" + id + ".so",
                                   "documentation/index.html"};
#if defined(FLEXARM_CROSS_PLATFORMS)
    // FLEXARM_CROSS: the win64 and 64-bit ARM binaries in the same archive (docs/platforms.md).
    expected.insert({"binaries/win64/" + id + ".dll", "binaries/aarch64-linux/" + id + ".so"});
#endif
    EXPECT_EQ(files, expected) << id;
  }
}

TEST(Packaging, BinariesExportExactlyTheFmi2CoSimulationFunctions) {
  for (const auto& id : fmuIds()) {
    const auto exported = lines(run("nm -D --defined-only --format=posix '" + binaryPath(id).string() + "' | cut -d' ' -f1"));
    EXPECT_EQ(std::set<std::string>(exported.begin(), exported.end()), kFmi2CoSimulationFunctions) << id;
  }
}

TEST(Packaging, BinariesNeedOnlyTheCLibraryLibmAndTheLoader) {
  // No libsundials_*, libstdc++, libgcc_s or libxml2: they are linked in statically (or not at all).
  for (const auto& id : fmuIds()) {
    const auto needed = lines(run("objdump -p '" + binaryPath(id).string() + "' | awk '/NEEDED/ {print $2}'"));
    ASSERT_FALSE(needed.empty()) << id;
    for (const auto& library : needed)
      EXPECT_TRUE(library == "libc.so.6" || library == "libm.so.6" || library.rfind("ld-linux", 0) == 0)
          << id << " needs " << library;
    const std::string ldd = run("ldd '" + binaryPath(id).string() + "'");
    EXPECT_EQ(ldd.find("sundials"), std::string::npos) << ldd;
    EXPECT_EQ(ldd.find("stdc++"), std::string::npos) << ldd;
  }
}

TEST(Packaging, GeneratedDescriptionsPassTheFmiRulesAndTheSchema) {
  const char* schemaEnv = std::getenv("FLEXARM_FMI2_SCHEMA_DIR");
  const std::filesystem::path schema = schemaEnv != nullptr && *schemaEnv ? schemaEnv : FLEXARM_DEFAULT_FMI2_SCHEMA_DIR;
  const bool haveSchema = !schema.empty() && std::filesystem::exists(schema / "fmi2ModelDescription.xsd");
  if (!haveSchema) std::cout << "[ NOTE ] FMI 2.0 schema folder " << schema << " is missing: XSD check skipped\n";
  for (const auto& id : fmuIds()) {
    const auto path = std::filesystem::path(FLEXARM_FMU_STAGING_DIR) / id / "modelDescription.xml";
    std::ifstream in(path);
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto description = flexarm::md::parseModelDescription(xml);
    EXPECT_EQ(description.coSimulation->modelIdentifier, id);
    const auto findings = flexarm::md::checkRules(description, {.strictUniqueValueReferences = true});
    EXPECT_TRUE(flexarm::md::passes(findings)) << id << ":\n" << flexarm::md::formatFindings(findings);
    if (haveSchema) {
      const auto errors = flexarm::md::validateAgainstSchema(xml, schema);
      EXPECT_TRUE(errors.empty()) << id << ": " << (errors.empty() ? "" : errors.front());
    }
  }
}

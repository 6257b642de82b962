// Every SSP file of the source tree, the shipped scenarios and the test systems, validates
// against the SSP 1.0 schemas of ../shared/ssp-schema (the packages `flexarm pack` writes are
// checked in tests/master/pack_test.cpp). Skipped with a message where the folder is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "tests/support/ssp_schema.hpp"

namespace flexarm::testing {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<fs::path> sspFilesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!sspSchemaFor(entry.path()).empty()) files.push_back(entry.path());
  }
  return files;
}

TEST(SspSchema, TheShippedScenariosAndEveryTestSystemValidate) {
  if (!haveSspSchemas()) GTEST_SKIP() << "no SSP 1.0 schemas at " << sspSchemaFolder();
  const fs::path source = FLEXARM_SOURCE_DIR;
  std::size_t checked = 0;
  for (const char* folder : {"tools/scenarios", "tests/data/ssd", "tests/data/ssp"}) {
    for (const fs::path& file : sspFilesIn(source / folder)) {
      EXPECT_EQ(sspSchemaProblems(readText(file), sspSchemaFor(file)), "") << file;
      ++checked;
    }
  }
  EXPECT_GE(checked, 19u);  // 9 scenarios, two_components.ssd, the files of tests/data/ssp
}

TEST(SspSchema, TheValidatorRefusesWhatTheSchemaForbids) {
  if (!haveSspSchemas()) GTEST_SKIP() << "no SSP 1.0 schemas at " << sspSchemaFolder();
  // An ssd:Connectors element must hold one ssd:Connector or more; version must be 1.x.
  const std::string problems = sspSchemaProblems(
      "<ssd:SystemStructureDescription xmlns:ssd='http://ssp-standard.org/SSP1/SystemStructureDescription' "
      "version='2.0' name='x'><ssd:System name='s'><ssd:Connectors/></ssd:System>"
      "</ssd:SystemStructureDescription>",
      sspSchemaFolder() / "SystemStructureDescription.xsd");
  EXPECT_NE(problems.find("version"), std::string::npos) << problems;
  EXPECT_NE(problems.find("Connectors"), std::string::npos) << problems;
}

}  // namespace
}  // namespace flexarm::testing

// SSP 1.0 parameter mappings (section 7): .ssm files and their entries.
#include "tools/ssp/ssm_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::ssp {
namespace {

namespace fs = std::filesystem;

class SsmReaderTest : public ::testing::Test {
 protected:
  fs::path write(const std::string& entries) {
    const fs::path file = folder_.path() / "m.ssm";
    std::ofstream(file) << "<?xml version='1.0'?>\n<ssm:ParameterMapping "
                           "xmlns:ssm='http://ssp-standard.org/SSP1/SystemStructureParameterMapping' "
                           "xmlns:ssc='http://ssp-standard.org/SSP1/SystemStructureCommon' version='1.0'>\n"
                        << entries << "</ssm:ParameterMapping>";
    return file;
  }
  std::string error(const fs::path& file) {
    try {
      readParameterMappingFile(file);
    } catch (const Error& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
  }
  importer::TemporaryFolder folder_{"flexarm-ssm-test-"};
};

TEST_F(SsmReaderTest, EntriesHaveSourceTargetSuppressionAndTransformation) {
  const ParameterMapping mapping = readParameterMappingFile(write(
      "<ssm:MappingEntry source='a' target='x.k'><ssc:LinearTransformation factor='3'/></ssm:MappingEntry>\n"
      "<ssm:MappingEntry source='b' target='y' suppressUnitConversion='true'/>\n"));
  ASSERT_EQ(mapping.entries.size(), 2u);
  EXPECT_EQ(mapping.entries[0].source, "a");
  EXPECT_EQ(mapping.entries[0].target, "x.k");
  EXPECT_EQ(std::get<LinearTransformation>(*mapping.entries[0].transformation).factor, 3.0);
  EXPECT_FALSE(mapping.entries[0].suppressUnitConversion);
  EXPECT_TRUE(mapping.entries[1].suppressUnitConversion);
  EXPECT_FALSE(mapping.entries[1].transformation);
  EXPECT_NE(mapping.entries[1].where.find("m.ssm: line 4"), std::string::npos) << mapping.entries[1].where;
}

TEST_F(SsmReaderTest, TwoEntriesWithOneTargetAndOtherRootsAreRefused) {
  EXPECT_NE(error(write("<ssm:MappingEntry source='a' target='k'/><ssm:MappingEntry source='b' target='k'/>"))
                .find("two mapping entries have the target 'k'"),
            std::string::npos);
  EXPECT_NE(error(write("<ssm:MappingEntry source='a'/>")).find("lacks the required attribute 'target'"),
            std::string::npos);
  const fs::path other = folder_.path() / "o.ssm";
  std::ofstream(other) << "<ParameterMapping/>";
  EXPECT_NE(error(other).find("expected ParameterMapping in namespace"), std::string::npos);
}

}  // namespace
}  // namespace flexarm::ssp

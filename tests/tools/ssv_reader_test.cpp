// SSP 1.0 parameter sets (.ssv): the four value types, the root element, and hostile files refused
// by the hardened reader's limits.
#include "tools/ssp/ssv_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "common/error.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::ssp {
namespace {

namespace fs = std::filesystem;

std::string parameterSet(const std::string& parameters, const std::string& name = "rig") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\""
         " version=\"1.0\" name=\"" + name + "\">\n<ssv:Parameters>\n" + parameters +
         "</ssv:Parameters>\n</ssv:ParameterSet>\n";
}

class SsvReaderTest : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path file = folder_.path() / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  std::string failure(const std::string& text, ErrorCode expectedCode, const xml::Limits& limits = {}) {
    try {
      readParameterSetFile(write("bad.ssv", text), limits);
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), expectedCode) << error.what();
      return error.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
  }
  importer::TemporaryFolder folder_{"flexarm-ssv-test-"};
};

TEST_F(SsvReaderTest, AFileHoldsItsNameAndEveryValueWithItsTypeAndUnit) {
  const ParameterSet set = readParameterSetFile(write(
      "rig.ssv", parameterSet("<ssv:Parameter name='payloadMass'><ssv:Real value='0.06' unit='kg'/></ssv:Parameter>"
                              "<ssv:Parameter name='elementCount'><ssv:Integer value='16'/></ssv:Parameter>"
                              "<ssv:Parameter name='noise'><ssv:Boolean value='false'/></ssv:Parameter>"
                              "<ssv:Parameter name='label'><ssv:String value='arm &amp; hub'/></ssv:Parameter>")));
  EXPECT_EQ(set.name, "rig");
  EXPECT_EQ(set.values, (std::vector<ParameterValue>{{"payloadMass", 0.06, "kg"},
                                                     {"elementCount", 16, ""},
                                                     {"noise", false, ""},
                                                     {"label", std::string("arm & hub"), ""}}));
}

TEST_F(SsvReaderTest, TextAndFileReadTheSame) {
  const std::string text = parameterSet("<ssv:Parameter name='k'><ssv:Real value='2'/></ssv:Parameter>");
  EXPECT_EQ(parseParameterSet(text, "k.ssv").values, readParameterSetFile(write("k.ssv", text)).values);
}

TEST_F(SsvReaderTest, AnEmptySetHasNoValues) {
  EXPECT_TRUE(readParameterSetFile(write("empty.ssv", parameterSet(""))).values.empty());
}

TEST_F(SsvReaderTest, AnotherRootIsRefusedNamingWhatWasFound) {
  const std::string message = failure(
      "<ssd:SystemStructureDescription xmlns:ssd='http://ssp-standard.org/SSP1/SystemStructureDescription'/>",
      ErrorCode::Parse);
  EXPECT_NE(message.find("bad.ssv: line 1: the root element is ssd:SystemStructureDescription in namespace "
                         "'http://ssp-standard.org/SSP1/SystemStructureDescription'; expected ParameterSet"),
            std::string::npos)
      << message;
}

TEST_F(SsvReaderTest, AParameterNeedsExactlyOneSupportedValue) {
  EXPECT_NE(failure(parameterSet("<ssv:Parameter name='k'/>"), ErrorCode::Parse).find("bad.ssv: line 4: parameter 'k' has no value"),
            std::string::npos);
  EXPECT_NE(failure(parameterSet("<ssv:Parameter name='k'><ssv:Real value='1'/><ssv:Real value='2'/></ssv:Parameter>"),
                    ErrorCode::Parse)
                .find("parameter 'k' has more than one value"),
            std::string::npos);
  EXPECT_NE(failure(parameterSet("<ssv:Parameter name='k'><ssv:Binary value='00ff'/></ssv:Parameter>"),
                    ErrorCode::Unsupported)
                .find("parameter 'k' has an ssv:Binary value"),
            std::string::npos);
  EXPECT_NE(failure(parameterSet("<ssv:Parameter name='k'><ssv:Real value='fast'/></ssv:Parameter>"), ErrorCode::Parse)
                .find("is 'fast'; expected a number"),
            std::string::npos);
}

TEST_F(SsvReaderTest, EntityBombsHugeFilesAndMissingFilesAreRefused) {
  // A billion laughs: each entity ten of the one before, 10^10 bytes from one reference.
  std::string laughs = "<?xml version=\"1.0\"?>\n<!DOCTYPE ssv:ParameterSet [<!ENTITY a \"aaaaaaaaaa\">";
  for (char c = 'b'; c <= 'j'; ++c) {
    laughs += std::string("<!ENTITY ") + c + " \"";
    for (int k = 0; k < 10; ++k) laughs += std::string("&") + static_cast<char>(c - 1) + ";";
    laughs += "\">";
  }
  laughs += "]>\n<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\""
            " version=\"1.0\" name=\"&j;\"><ssv:Parameters/></ssv:ParameterSet>\n";
  EXPECT_NE(failure(laughs, ErrorCode::Parse).find("DOCTYPE"), std::string::npos);
  xml::Limits small;
  small.maxFileBytes = 1000;
  const std::string huge = parameterSet("<!--" + std::string(2000, ' ') + "-->");
  EXPECT_NE(failure(huge, ErrorCode::Parse, small).find("is larger than the limit of 1000 bytes"), std::string::npos);
  try {
    readParameterSetFile(folder_.path() / "absent.ssv");
    ADD_FAILURE() << "accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::Io);
    EXPECT_NE(std::string(error.what()).find("absent.ssv"), std::string::npos);
  }
}

}  // namespace
}  // namespace flexarm::ssp

// SSP 1.0 signal dictionaries (section 8): .ssb files and their entries.
#include "tools/ssp/ssb_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::ssp {
namespace {

namespace fs = std::filesystem;

class SsbReaderTest : public ::testing::Test {
 protected:
  fs::path write(const std::string& inner) {
    const fs::path file = folder_.path() / "d.ssb";
    std::ofstream(file) << "<ssb:SignalDictionary xmlns:ssb='http://ssp-standard.org/SSP1/SystemStructureSignalDictionary' "
                           "xmlns:ssc='http://ssp-standard.org/SSP1/SystemStructureCommon' version='1.0'>"
                        << inner << "</ssb:SignalDictionary>";
    return file;
  }
  std::string error(const std::string& inner, ErrorCode code) {
    try {
      readSignalDictionaryFile(write(inner));
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), code) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
  }
  importer::TemporaryFolder folder_{"flexarm-ssb-test-"};
};

TEST_F(SsbReaderTest, EntriesHaveTheirTypesAndTheDictionarysOwnUnits) {
  const std::vector<DictionaryEntry> entries = readSignalDictionaryFile(write(
      "<ssb:DictionaryEntry name='p'><ssc:Real unit='mm'/></ssb:DictionaryEntry>"
      "<ssb:DictionaryEntry name='on'><ssc:Boolean/></ssb:DictionaryEntry>"
      "<ssb:Units><ssc:Unit name='mm'><ssc:BaseUnit m='1' factor='0.001'/></ssc:Unit></ssb:Units>"));
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].declared.type, ConnectorType::Real);
  EXPECT_EQ(entries[0].declared.unit, "mm");
  ASSERT_TRUE(entries[0].declared.unitDefinition);
  EXPECT_EQ(entries[0].declared.unitDefinition->factor, 0.001);
  EXPECT_EQ(entries[1].declared.type, ConnectorType::Boolean);
}

TEST_F(SsbReaderTest, AnEntryNeedsATypeAndAName) {
  EXPECT_NE(error("<ssb:DictionaryEntry name='p'/>", ErrorCode::Parse).find("entry 'p' has no type"),
            std::string::npos);
  EXPECT_NE(error("<ssb:DictionaryEntry name='p'><ssc:Real/></ssb:DictionaryEntry>"
                  "<ssb:DictionaryEntry name='p'><ssc:Real/></ssb:DictionaryEntry>",
                  ErrorCode::Parse)
                .find("entry 'p' is defined twice"),
            std::string::npos);
  EXPECT_NE(error("<ssb:DictionaryEntry name='b'><ssc:Binary/></ssb:DictionaryEntry>", ErrorCode::Unsupported)
                .find("has type ssc:Binary"),
            std::string::npos);
}

}  // namespace
}  // namespace flexarm::ssp

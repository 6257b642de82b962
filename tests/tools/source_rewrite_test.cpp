// Rewriting the sources of an .ssd through libxml2: the sources change, nothing else does.
#include "tools/ssp/source_rewrite.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "test_fmu_paths.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/ssp/ssd_reader.hpp"

namespace flexarm::ssp {
namespace {

namespace fs = std::filesystem;

const fs::path kExample = testing::testDataSource("ssd/two_components.ssd");

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

const SourceReplacements kPackaged{{"fmus/flexible%20arm.fmu", "resources/flexible_arm.fmu"},
                                   {"/opt/fmus/lqr.fmu", "resources/lqr.fmu"}};

// The structure without the file-and-line texts of its stages and bindings: libxml2 writes each
// start tag on one line, so the lines of a rewritten .ssd differ from the original's.
SystemStructure withoutLines(SystemStructure structure) {
  for (Connection& connection : structure.connections) {
    for (ValueStep& step : connection.path) step.what.clear();
  }
  for (Component& component : structure.components) {
    for (ParameterBinding& binding : component.parameterBindings) {
      binding.origin.clear();
      for (ParameterValue& value : binding.values) {
        for (ValueStep& step : value.path) step.what.clear();
      }
    }
  }
  return structure;
}

TEST(SourceRewrite, ComponentSourcesChangeAndTheSystemReadsAsBefore) {
  const std::string rewritten = rewriteSources(kExample, kPackaged);
  const SystemStructure before = readSystemStructure(kExample);
  const SystemStructure after = parseSystemStructure(rewritten, kExample);
  ASSERT_EQ(after.components.size(), 2u);
  EXPECT_EQ(after.components[0].sourceText, "resources/flexible_arm.fmu");
  EXPECT_EQ(after.components[1].sourceText, "resources/lqr.fmu");
  EXPECT_EQ(after.components[1].source, kExample.parent_path() / "resources/lqr.fmu");
  // Everything but the sources is the same structure.
  SystemStructure expected = before;
  for (std::size_t i = 0; i < 2; ++i) {
    expected.components[i].sourceText = after.components[i].sourceText;
    expected.components[i].source = after.components[i].source;
  }
  ASSERT_EQ(after.sources.size(), expected.sources.size());
  for (std::size_t i = 0; i < expected.sources.size(); ++i) {
    EXPECT_EQ(after.sources[i].owner, expected.sources[i].owner);
    expected.sources[i].text = after.sources[i].text;
    expected.sources[i].file = after.sources[i].file;
  }
  EXPECT_EQ(withoutLines(after), withoutLines(expected));
}

TEST(SourceRewrite, CommentsGeometryAndAnnotationsAreKept) {
  const std::string original = readText(kExample);
  const std::string rewritten = rewriteSources(kExample, kPackaged);
  for (const std::string part : {"<!-- Hand-written SSP 1.0 system for the reader tests",
                                 "<ssd:ElementGeometry x1=\"0\" y1=\"0\" x2=\"10\" y2=\"10\"/>",
                                 "<ssc:Annotation type=\"com.example.layout\"><anything xmlns=\"urn:x\"/></ssc:Annotation>",
                                 "<ssv:Parameter name=\"payloadMass\"><ssv:Real value=\"0.25\" unit=\"kg\"/></ssv:Parameter>"}) {
    EXPECT_EQ(count(original, part), 1u) << part;
    EXPECT_EQ(count(rewritten, part), 1u) << part;
  }
  EXPECT_EQ(count(rewritten, "source="), count(original, "source="));
  EXPECT_EQ(rewritten.find("fmus/flexible%20arm.fmu"), std::string::npos);
}

TEST(SourceRewrite, ParameterBindingSourcesChangeToo) {
  importer::TemporaryFolder folder("flexarm-source-rewrite-test-");
  const fs::path ssd = folder.path() / "s.ssd";
  std::ofstream(ssd) << "<?xml version='1.0'?>\n<ssd:SystemStructureDescription "
                        "xmlns:ssd='http://ssp-standard.org/SSP1/SystemStructureDescription' version='1.0' name='s'>"
                        "<ssd:System name='s'><ssd:Elements><ssd:Component name='a' source='a.fmu'>"
                        "<ssd:ParameterBindings><ssd:ParameterBinding source='sets/x.ssv' prefix='p'/>"
                        "</ssd:ParameterBindings></ssd:Component></ssd:Elements></ssd:System>"
                        "</ssd:SystemStructureDescription>\n";
  const std::string rewritten =
      rewriteSources(ssd, {{"a.fmu", "resources/a.fmu"}, {"sets/x.ssv", "resources/x.ssv"}});
  EXPECT_NE(rewritten.find("<ssd:ParameterBinding source=\"resources/x.ssv\" prefix=\"p\"/>"), std::string::npos)
      << rewritten;
  EXPECT_NE(rewritten.find("<ssd:Component name=\"a\" source=\"resources/a.fmu\">"), std::string::npos) << rewritten;
}

TEST(SourceRewrite, ASourceWithoutReplacementIsRefusedNamingIt) {
  try {
    rewriteSources(kExample, {{"/opt/fmus/lqr.fmu", "resources/lqr.fmu"}});
    ADD_FAILURE() << "accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(error.what()).find("ssd:Component source 'fmus/flexible%20arm.fmu' has no replacement"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace flexarm::ssp

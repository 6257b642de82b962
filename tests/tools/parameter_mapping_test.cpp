// How a binding applies its set (SSP 1.0 sections 5.2.3 and 7): the prefix, the mapping's renames
// and transformations, and sets and mappings that lie inside an FMU.
#include "tools/ssp/parameter_mapping.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::ssp {
namespace {

namespace fs = std::filesystem;

const std::vector<ParameterValue> kSet{{"a", 1.5, "kg"}, {"b", 2, ""}, {"c", true, ""}};

TEST(ParameterMapping, WithoutAMappingEveryValueAppliesUnderItsPrefixedName) {
  const std::vector<ParameterValue> values = applyMapping(kSet, "sub.", nullptr, "here");
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[0].name, "sub.a");
  EXPECT_EQ(values[2].name, "sub.c");
  EXPECT_TRUE(values[0].path.empty());
}

TEST(ParameterMapping, AMappingAppliesOnlyItsEntriesUnderTheirTargetsWithTheirTransformations) {
  ParameterMapping mapping;
  mapping.entries.push_back({"p.b", "x.k", false, IntegerMappingTransformation{{{2, 20}}}, "m.ssm: line 3"});
  mapping.entries.push_back({"p.a", "y.m", true, std::nullopt, "m.ssm: line 4"});
  mapping.entries.push_back({"p.a", "z.m", false, LinearTransformation{2.0, 0.0}, "m.ssm: line 5"});
  const std::vector<ParameterValue> values = applyMapping(kSet, "p.", &mapping, "here");
  ASSERT_EQ(values.size(), 3u);  // c is not mapped, a is mapped twice (SSP 1.0 section 7.1 allows it)
  EXPECT_EQ(values[0].name, "x.k");
  EXPECT_EQ(std::get<int>(values[0].value), 2);  // the transformation is applied when resolved
  ASSERT_EQ(values[0].path.size(), 1u);
  EXPECT_EQ(std::get<IntegerMappingTransformation>(*values[0].path[0].transformation).entries[0].second, 20);
  EXPECT_EQ(values[0].path[0].what, "m.ssm: line 3: mapping entry 'p.b' -> 'x.k'");
  EXPECT_TRUE(values[1].path[0].suppressUnitConversion);
  EXPECT_EQ(values[1].path[0].from.unit, "kg");
  EXPECT_EQ(values[2].name, "z.m");
}

TEST(ParameterMapping, AnEntryForAParameterTheSetLacksIsRefused) {
  ParameterMapping mapping;
  mapping.entries.push_back({"missing", "k", false, std::nullopt, "m.ssm: line 2"});
  try {
    applyMapping(kSet, "", &mapping, "x.ssd: line 9: parameter binding of system 'root'");
    ADD_FAILURE() << "accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("m.ssm: line 2: mapping entry 'missing' -> 'k' maps a parameter"),
              std::string::npos)
        << error.what();
  }
}

TEST(ParameterMapping, ASetAndAMappingInsideTheFmuAreReadFromItsFolder) {
  importer::TemporaryFolder fmu("flexarm-mapping-test-");
  fs::create_directories(fmu.path() / "resources");
  std::ofstream(fmu.path() / "resources/p.ssv")
      << "<ssv:ParameterSet xmlns:ssv='http://ssp-standard.org/SSP1/SystemStructureParameterValues' "
         "version='1.0' name='inside'><ssv:Parameters><ssv:Parameter name='g'><ssv:Real value='4'/>"
         "</ssv:Parameter></ssv:Parameters></ssv:ParameterSet>";
  std::ofstream(fmu.path() / "resources/p.ssm")
      << "<ssm:ParameterMapping xmlns:ssm='http://ssp-standard.org/SSP1/SystemStructureParameterMapping' "
         "version='1.0'><ssm:MappingEntry source='g' target='k'/></ssm:ParameterMapping>";
  ParameterBinding binding;
  binding.sourceBase = SourceBase::Component;
  binding.source = "resources/p.ssv";
  binding.origin = "x.ssd: line 7: parameter binding of component 'c'";
  binding.mapping = ParameterMappingSource{SourceBase::Component, "resources/p.ssm", "resources/p.ssm",
                                           std::nullopt, "x.ssd: line 8"};
  const ParameterBinding read = readComponentBinding(binding, fmu.path());
  EXPECT_EQ(read.parameterSetName, "inside");
  ASSERT_EQ(read.values.size(), 1u);
  EXPECT_EQ(read.boundName(read.values[0]), "k");
  EXPECT_EQ(std::get<double>(read.values[0].value), 4.0);
  EXPECT_FALSE(read.mapping);

  binding.source = "resources/absent.ssv";
  try {
    readComponentBinding(binding, fmu.path());
    ADD_FAILURE() << "accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("parameter binding of component 'c': parameter binding source "
                                             "'resources/absent.ssv' inside the FMU"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace flexarm::ssp

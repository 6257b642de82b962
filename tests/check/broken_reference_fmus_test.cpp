// Copies of the Reference FMUs (../shared/reference-fmus/2.0; read, never changed) that each
// break one "must" of FMI 2.0: in the archive, in the description or in the binary (every error
// rule that an edit of a good FMU can reach). The check of
// each copy fails naming exactly that rule, so that making the checker calibrated on good FMUs has
// not made it blind to bad ones. Each copy is built in a temporary folder with the project's zip
// helper; the binary copies are patched in memory.
#include <elf.h>
#include <gtest/gtest.h>
#include <zip.h>

#include <cstring>
#include <functional>

#include "check_test_support.hpp"
#include "tools/check/archive_rules.hpp"
#include "tools/importer/archive.hpp"

namespace flexarm::check {
namespace {

namespace fs = std::filesystem;
using namespace testing;
using Entries = std::map<std::string, std::string>;
using Rules = std::vector<std::string>;

const fs::path kReferenceFolder = FLEXARM_REFERENCE_FMU_DIR;

fs::path referenceFmu(const std::string& model) { return kReferenceFolder / (model + ".fmu"); }

// Every file entry of a Reference FMU, read straight from its archive.
Entries entriesOf(const std::string& model) {
  Entries entries;
  for (const importer::ArchiveEntry& e : importer::listEntries(referenceFmu(model)))
    if (e.kind == importer::ArchiveEntryKind::File)
      entries[e.name] = readArchiveEntry(referenceFmu(model), e.name, std::uint64_t{64} << 20);
  return entries;
}

// Replaces the first `from` after the first `after` (the text a change is meant for, so that an
// edit cannot land on another variable by accident); throws when either is missing.
std::string replacedAfter(const std::string& text, const std::string& after, const std::string& from,
                          const std::string& to) {
  const std::size_t anchor = text.find(after);
  if (anchor == std::string::npos) throw std::runtime_error("'" + after + "' not found");
  const std::size_t at = text.find(from, anchor);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not found after '" + after + "'");
  return std::string(text).replace(at, from.size(), to);
}

// The text between `begin` and `end` (both included) taken out.
std::string without(const std::string& text, const std::string& begin, const std::string& end) {
  const std::size_t from = text.find(begin);
  const std::size_t to = text.find(end, from);
  if (from == std::string::npos || to == std::string::npos) throw std::runtime_error("'" + begin + "' not found");
  return std::string(text).erase(from, to + end.size() - from);
}

// Renames the exported symbol `name` in the ELF dynamic string table (.dynstr) of a shared library
// by changing its last letter: the library still loads, but dlsym(name) finds nothing. Only that
// section is touched (the same text in a log message of .rodata stays).
std::string withRenamedDynamicSymbol(std::string library, const std::string& name) {
  if (library.size() < sizeof(Elf64_Ehdr) || std::memcmp(library.data(), ELFMAG, SELFMAG) != 0)
    throw std::runtime_error("not an ELF file");
  Elf64_Ehdr header;
  std::memcpy(&header, library.data(), sizeof header);
  const auto section = [&](std::size_t i) {
    Elf64_Shdr s;
    std::memcpy(&s, library.data() + header.e_shoff + i * header.e_shentsize, sizeof s);
    return s;
  };
  const Elf64_Shdr names = section(header.e_shstrndx);
  for (std::size_t i = 0; i < header.e_shnum; ++i) {
    const Elf64_Shdr s = section(i);
    if (std::strcmp(library.data() + names.sh_offset + s.sh_name, ".dynstr") != 0) continue;
    const std::string table = library.substr(s.sh_offset, s.sh_size);
    const std::size_t at = table.find('\0' + name + '\0');
    if (at == std::string::npos) throw std::runtime_error(name + " is not in .dynstr");
    char& last = library[s.sh_offset + at + name.size()];  // the name runs from at + 1 to at + size
    last = last == 'x' ? 'y' : 'x';
    return library;
  }
  throw std::runtime_error("no .dynstr section");
}

struct BrokenCopy {
  std::string name;    // of the test, of the copy
  std::string model;   // the Reference FMU it starts from
  std::string broken;  // the "must" it breaks, for the failure message
  std::function<void(Entries&)> edit;
  Rules errors;        // the error rules the check must report, exactly
};

// GoogleTest names a case by this (instead of dumping its bytes).
void PrintTo(const BrokenCopy& copy, std::ostream* out) { *out << copy.name; }

std::string& description(Entries& e) { return e.at("modelDescription.xml"); }

const std::vector<BrokenCopy>& brokenCopies() {
  static const std::vector<BrokenCopy> copies = {
      // ---- archive (section 2.3) ----
      {"EntryClimbingOutOfTheFolder", "Dahlquist", "every entry stays inside the FMU's folder",
       [](Entries& e) { e["../outside.txt"] = "escaped"; }, {"archive-entry-name"}},
      {"BackslashInAnEntryName", "Dahlquist", "'/' is the only path separator",
       [](Entries& e) { e["documentation\\notes.txt"] = "notes"; }, {"archive-entry-name"}},
      {"NoModelDescription", "Dahlquist", "modelDescription.xml is required",
       [](Entries& e) { e.erase("modelDescription.xml"); }, {"model-description-present"}},
      {"NoImplementationAtAll", "Dahlquist",
       "the FMU implements the functions, in source code and/or in binary format (2.3)",
       [](Entries& e) {
         std::erase_if(e, [](const auto& entry) {
           return entry.first.rfind("binaries/", 0) == 0 || entry.first.rfind("sources/", 0) == 0;
         });
       },
       {"binary-present"}},
      // ---- description (section 2.2) ----
      {"FmiVersionFour", "Dahlquist", "fmiVersion is \"2.0\"",
       [](Entries& e) { description(e) = replaced(description(e), "fmiVersion=\"2.0\"", "fmiVersion=\"4.0\""); },
       {"fmi-version"}},
      {"NotWellFormedXml", "Dahlquist", "the description is XML",
       [](Entries& e) { description(e) = replaced(description(e), "</fmiModelDescription>", ""); },
       {"xml-schema", "model-description-parse"}},
      {"TwoVariablesNamedX", "Dahlquist", "every variable name is unique (2.2.7)",
       [](Entries& e) { description(e) = replaced(description(e), "name=\"k\"", "name=\"x\""); }, {"unique-names"}},
      {"FixedParameterWithoutStart", "Dahlquist", "a parameter with initial exact has a start value (2.2.7)",
       [](Entries& e) {
         description(e) = replacedAfter(description(e), "name=\"k\"", "<Real start=\"1\"/>", "<Real/>");
       },
       {"start-required"}},
      {"CalculatedVariableWithStart", "Dahlquist", "a variable with initial calculated has no start (2.2.7)",
       [](Entries& e) {
         description(e) = replaced(description(e), "<Real derivative=\"2\"/>", "<Real derivative=\"2\" start=\"0\"/>");
       },
       {"start-forbidden"}},
      {"ContinuousParameter", "Dahlquist", "a parameter is fixed or tunable (2.2.7)",
       [](Entries& e) {
         description(e) = replacedAfter(description(e), "name=\"k\"", "variability=\"fixed\"", "variability=\"continuous\"");
       },
       {"causality-variability"}},
      {"UndeclaredUnit", "Dahlquist", "a unit is defined in UnitDefinitions (2.2.7)",
       [](Entries& e) {
         description(e) = replacedAfter(description(e), "name=\"k\"", "<Real start=\"1\"/>",
                                        "<Real unit=\"furlong\" start=\"1\"/>");
       },
       {"unit-declared"}},
      {"TwoLogCategoriesOfOneName", "Dahlquist", "log category names are unique (2.2.4)",
       [](Entries& e) {
         description(e) = replaced(description(e), "<Category name=\"logStatusError\"",
                                   "<Category name=\"logEvents\"/>\n    <Category name=\"logStatusError\"");
       },
       {"unique-log-categories"}},
      {"TwoUnitsOfOneName", "BouncingBall", "unit names are unique (2.2.2)",
       [](Entries& e) {
         description(e) = replaced(description(e), "</UnitDefinitions>",
                                   "<Unit name=\"m\"><BaseUnit m=\"1\"/></Unit>\n  </UnitDefinitions>");
       },
       {"unique-unit-names"}},
      {"OutputMissingFromOutputs", "Dahlquist", "every output is listed in ModelStructure/Outputs (2.2.8)",
       [](Entries& e) { description(e) = without(description(e), "<Outputs>", "</Outputs>"); }, {"outputs-complete"}},
      {"DependencyThatIsNoVariable", "Dahlquist", "a dependency is a ScalarVariable index (2.2.8)",
       [](Entries& e) {
         description(e) = replaced(description(e), "dependencies=\"2\" dependenciesKind=\"fixed\"",
                                   "dependencies=\"9\" dependenciesKind=\"fixed\"");
       },
       {"dependencies-index"}},
      {"NoInitialUnknowns", "Dahlquist", "InitialUnknowns lists the state derivative (2.2.8)",
       [](Entries& e) { description(e) = without(description(e), "<InitialUnknowns>", "</InitialUnknowns>"); },
       {"initial-unknowns"}},
      {"DependenciesKindLongerThanDependencies", "Dahlquist",
       "dependenciesKind has as many entries as dependencies (2.2.8)",
       [](Entries& e) {
         description(e) =
             replaced(description(e), "dependenciesKind=\"fixed\"", "dependenciesKind=\"fixed dependent\"");
       },
       {"dependencies-kind"}},
      // ---- binary and runtime (sections 2.1.4, 2.1.5, 2.3) ----
      {"DescriptionGuidTheBinaryDoesNotKnow", "Dahlquist",
       "fmi2Instantiate accepts the GUID of the description it was built with (2.1.5)",
       [](Entries& e) {
         description(e) = replaced(description(e), "guid=\"{221063D2-EF4A-45FE-B954-B5BFEEA9A59B}\"",
                                   "guid=\"{221063D2-EF4A-45FE-B954-000000000000}\"");
       },
       {"instantiate"}},
      {"BinaryWithoutFmi2CancelStep", "Dahlquist", "every co-simulation function is exported (2.3)",
       [](Entries& e) {
         auto& so = e.at("binaries/linux64/Dahlquist.so");
         so = withRenamedDynamicSymbol(so, "fmi2CancelStep");
       },
       {"required-functions"}},
      {"BinaryThatIsNoSharedLibrary", "Dahlquist", "the binary loads (2.3)",
       [](Entries& e) { e.at("binaries/linux64/Dahlquist.so") = "this is not a shared library\n"; },
       {"binary-loadable"}},
      {"LinuxLibraryUnderAnotherName", "Dahlquist",
       "the shared library is named after the modelIdentifier (3.3.1, 4.3.1): an importer on linux64 loads "
       "Dahlquist.so, and the platform folder holds another",
       [](Entries& e) {
         e["binaries/linux64/dahlquist_model.so"] = e.at("binaries/linux64/Dahlquist.so");
         e.erase("binaries/linux64/Dahlquist.so");
       },
       {"binary-present"}},
  };
  return copies;
}

class BrokenReferenceFmu : public ::testing::TestWithParam<BrokenCopy> {
 protected:
  void SetUp() override {
    if (!fs::is_regular_file(referenceFmu(GetParam().model)))
      GTEST_SKIP() << "the Reference FMU " << referenceFmu(GetParam().model).string() << " is not there";
  }
  CheckOptions options() const {
    CheckOptions o;
    // The schema only adds xml-schema findings; the expected rules are those with it when the
    // build has it, so give it explicitly when there, and say so when not.
    const fs::path schema = FLEXARM_DEFAULT_FMI2_SCHEMA_DIR;
    if (fs::exists(schema / "fmi2ModelDescription.xsd")) o.schemaFolder = schema;
    return o;
  }
  ScratchFolder scratch_;
};

TEST_P(BrokenReferenceFmu, FailsTheCheckNamingTheRuleItBreaks) {
  const BrokenCopy& copy = GetParam();
  Entries entries = entriesOf(copy.model);
  copy.edit(entries);
  const fs::path fmu = buildFmu(scratch_.path() / (copy.name + ".fmu"), entries);
  const CheckOptions o = options();
  Rules expected = copy.errors;
  if (!o.schemaFolder) expected.erase(std::remove(expected.begin(), expected.end(), "xml-schema"), expected.end());
  const CheckReport report = checkFmu(fmu, o);
  EXPECT_FALSE(report.passed()) << "breaks: " << copy.broken << "\n" << shown(report);
  EXPECT_EQ(errorRules(report), expected) << "breaks: " << copy.broken << "\n" << shown(report);
}

INSTANTIATE_TEST_SUITE_P(CheckFmu, BrokenReferenceFmu, ::testing::ValuesIn(brokenCopies()),
                         [](const ::testing::TestParamInfo<BrokenCopy>& p) { return p.param.name; });

// ---- What the table cannot build, and what is only a warning -----------------------------------

TEST(BrokenReferenceFmus, ASymbolicLinkEntryIsTheEntryKindRule) {
  if (!fs::is_regular_file(referenceFmu("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  ScratchFolder scratch;
  flexarm::testing::ZipBuilder zip(scratch.path() / "link.fmu");
  for (const auto& [name, bytes] : entriesOf("Dahlquist")) zip.addFile(name, bytes);
  zip.addSymbolicLink("resources/passwd", "/etc/passwd");  // "Links must not be used"
  zip.close();
  const CheckReport report = checkFmu(scratch.path() / "link.fmu");
  EXPECT_EQ(errorRules(report), Rules{"archive-entry-kind"}) << shown(report);
}

TEST(BrokenReferenceFmus, AnEncryptedEntryIsTheEncryptionRule) {
  if (!fs::is_regular_file(referenceFmu("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  if (zip_encryption_method_supported(ZIP_EM_AES_256, 1) == 0) GTEST_SKIP() << "this libzip cannot encrypt";
  ScratchFolder scratch;
  const fs::path file = buildFmu(scratch.path() / "encrypted.fmu", entriesOf("Dahlquist"));
  int code = 0;
  zip_t* archive = zip_open(file.c_str(), 0, &code);
  ASSERT_NE(archive, nullptr);
  const zip_int64_t index = zip_name_locate(archive, "sources/model.c", 0);
  ASSERT_GE(index, 0);
  ASSERT_EQ(zip_file_set_encryption(archive, static_cast<zip_uint64_t>(index), ZIP_EM_AES_256, "secret"), 0);
  ASSERT_EQ(zip_close(archive), 0);
  const CheckReport report = checkFmu(file);
  EXPECT_EQ(errorRules(report), Rules{"archive-encryption"}) << shown(report);
}

TEST(BrokenReferenceFmus, WithoutItsBinariesButWithItsSourcesAnFmuIsOnlyWarnedOf) {
  // 2.3: "An FMU implementation may be distributed in source code and/or in binary format": valid,
  // but flexarm runs linux64 binaries only, so the runtime stage is skipped and said so.
  if (!fs::is_regular_file(referenceFmu("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  ScratchFolder scratch;
  Entries entries = entriesOf("Dahlquist");
  std::erase_if(entries, [](const auto& entry) { return entry.first.rfind("binaries/", 0) == 0; });
  ASSERT_TRUE(entries.count("sources/model.c"));
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "sources_only.fmu", entries));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.rules(Severity::Warning), Rules{"binary-present"}) << shown(report);
  EXPECT_NE(std::find(report.stages.begin(), report.stages.end(),
                      "binary and runtime: skipped: no binaries/linux64/Dahlquist.so"),
            report.stages.end())
      << shown(report);
}

TEST(BrokenReferenceFmus, ALibraryUnderAnotherNameIsNamedInTheError) {
  if (!fs::is_regular_file(referenceFmu("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  ScratchFolder scratch;
  Entries entries = entriesOf("Dahlquist");
  entries["binaries/linux64/libDahlquist.so"] = entries.at("binaries/linux64/Dahlquist.so");
  entries.erase("binaries/linux64/Dahlquist.so");
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "renamed.fmu", entries));
  EXPECT_EQ(errorRules(report), Rules{"binary-present"}) << shown(report);
  const auto f = std::find_if(report.findings.begin(), report.findings.end(),
                              [](const Finding& x) { return x.rule == "binary-present"; });
  ASSERT_NE(f, report.findings.end());
  EXPECT_EQ(f->location, "entry 'binaries/linux64/Dahlquist.so'");
  EXPECT_NE(f->message.find("though binaries/linux64/ holds the shared library 'libDahlquist.so': an importer on "
                            "linux64 loads the library the modelIdentifier names"),
            std::string::npos)
      << f->message;
}

TEST(BrokenReferenceFmus, ASharedValueReferenceIsAnAliasAndOnlyAWarning) {
  // 2.2.7 allows aliases (variables that share a value reference): not a "must" broken, so the
  // check passes, and fails only with strict.
  if (!fs::is_regular_file(referenceFmu("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  ScratchFolder scratch;
  Entries entries = entriesOf("Dahlquist");
  description(entries) = replaced(description(entries), "name=\"k\" valueReference=\"3\"", "name=\"k\" valueReference=\"1\"");
  const fs::path fmu = buildFmu(scratch.path() / "alias.fmu", entries);
  const CheckReport report = checkFmu(fmu);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  const Rules warnings = report.rules(Severity::Warning);
  EXPECT_NE(std::find(warnings.begin(), warnings.end(), "unique-value-references"), warnings.end()) << shown(report);
  CheckOptions strict;
  strict.strict = true;
  EXPECT_FALSE(checkFmu(fmu, strict).passed());
}

}  // namespace
}  // namespace flexarm::check

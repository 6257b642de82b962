// The platform folders of `flexarm check` (tools/check/platform_binaries.hpp): hand-made headers
// whose machine fields are written here from the ELF and PE specifications, and doctored copies of
// the BangBangTorque FMU with a declared platform's binary missing, of the wrong kind, or in a
// folder no importer looks in.
#include "tools/check/platform_binaries.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/check/check_test_support.hpp"

namespace flexarm::check {
namespace {

using namespace flexarm::check::testing;
using Rules = std::vector<std::string>;

// A 64-byte ELF header: class 64-bit (2) or 32-bit (1), little-endian, e_machine at offset 18.
std::string elfHeader(std::uint16_t machine, char elfClass = 2) {
  std::string h(64, '\0');
  h.replace(0, 4, "\x7f" "ELF");
  h[4] = elfClass;
  h[5] = 1;
  h[18] = static_cast<char>(machine & 0xff);
  h[19] = static_cast<char>(machine >> 8);
  return h;
}

// An MZ stub whose e_lfanew (offset 0x3c) points at "PE\0\0" and the COFF Machine field at 0x80.
std::string peHeader(std::uint16_t machine) {
  std::string h(0x100, '\0');
  h.replace(0, 2, "MZ");
  h[0x3c] = static_cast<char>(0x80);
  h.replace(0x80, 4, std::string("PE\0\0", 4));
  h[0x84] = static_cast<char>(machine & 0xff);
  h[0x85] = static_cast<char>(machine >> 8);
  return h;
}

const std::vector<std::string> kProjectFmus = {"FlexibleArm", "BangBangTorque", "RigAdapter", "LqrController",
                                               "ComputedTorqueController"};

bool hasStage(const CheckReport& report, const std::string& text) {
  return std::any_of(report.stages.begin(), report.stages.end(),
                     [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

const Finding* findingOf(const CheckReport& report, const std::string& rule, const std::string& location) {
  for (const Finding& f : report.findings)
    if (f.rule == rule && f.location == location) return &f;
  return nullptr;
}

const importer::PlatformFolder& folder(const char* name) { return *importer::findPlatformFolder(name); }

importer::ArchiveEntry file(const std::string& name) { return {name, importer::ArchiveEntryKind::File, 0, false}; }

TEST(PlatformBinaries, TheDeclaredPlatformsAreTheFoldersUnderBinariesSorted) {
  const std::vector<importer::ArchiveEntry> entries{file("modelDescription.xml"), file("binaries/win64/m.dll"),
                                                    file("binaries/linux64/m.so"), file("binaries/win64/extra.dll"),
                                                    file("binaries/readme.txt"), file("sources/m.c")};
  EXPECT_EQ(declaredPlatforms(entries), (std::vector<std::string>{"linux64", "win64"}));
}

TEST(PlatformBinaries, EachFolderAcceptsItsOwnMachineOnly) {
  EXPECT_EQ(binaryFormatMismatch(folder("linux64"), elfHeader(62)), "");
  EXPECT_EQ(binaryFormatMismatch(folder("aarch64-linux"), elfHeader(183)), "");
  EXPECT_EQ(binaryFormatMismatch(folder("win64"), peHeader(0x8664)), "");
  EXPECT_EQ(binaryFormatMismatch(folder("win32"), peHeader(0x014c)), "");
  EXPECT_EQ(binaryFormatMismatch(folder("linux64"), elfHeader(183)), "an ELF file for machine 0xb7 (64-bit), not 0x3e");
  EXPECT_EQ(binaryFormatMismatch(folder("aarch64-linux"), elfHeader(62)), "an ELF file for machine 0x3e (64-bit), not 0xb7");
  EXPECT_EQ(binaryFormatMismatch(folder("linux32"), elfHeader(3, 2)), "an ELF file for machine 0x3 (64-bit), not 0x3");
  EXPECT_EQ(binaryFormatMismatch(folder("win64"), peHeader(0xaa64)), "a PE file for machine 0xaa64, not 0x8664");
  EXPECT_EQ(binaryFormatMismatch(folder("win64"), elfHeader(62)), "not a PE file (no MZ header)");
  EXPECT_EQ(binaryFormatMismatch(folder("linux64"), peHeader(0x8664)), "not an ELF file");
}

TEST(PlatformBinaries, ATruncatedPeHeaderIsNotAPeFile) {
  std::string stub = peHeader(0x8664).substr(0, 0x60);  // e_lfanew points past the end
  EXPECT_EQ(binaryFormatMismatch(folder("win64"), stub), "not a PE file (no PE signature)");
}

TEST(PlatformBinaries, ADeclaredPlatformWithoutTheBinaryIsAnError) {
  ScratchFolder scratch;
  flexarm::testing::ZipBuilder zip(scratch.path() / "no_dll.fmu");
  for (const auto& [name, bytes] : bangBangEntries()) zip.addFile(name, bytes);
  zip.addDirectory("binaries/win64/");
  zip.close();
  const CheckReport report = checkFmu(scratch.path() / "no_dll.fmu");
  EXPECT_EQ(errorRules(report), Rules{"platform-binary-missing"}) << shown(report);
  EXPECT_NE(findingOf(report, "platform-binary-missing", "entry 'binaries/win64/BangBangTorque.dll'"), nullptr);
  EXPECT_TRUE(hasStage(report, "platforms: linux64 (this program's, loaded below), win64 (binary missing)"))
      << shown(report);
}

TEST(PlatformBinaries, ALinuxLibraryInTheWindowsFolderIsTheWrongFormat) {
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries["binaries/win64/BangBangTorque.dll"] = entries.at("binaries/linux64/BangBangTorque.so");
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "elf_as_dll.fmu", entries));
  EXPECT_EQ(errorRules(report), Rules{"platform-binary-format"}) << shown(report);
  EXPECT_NE(findingOf(report, "platform-binary-format", "entry 'binaries/win64/BangBangTorque.dll'"), nullptr);
}

TEST(PlatformBinaries, AnX86LibraryInTheArmFolderIsTheWrongFormat) {
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries["binaries/aarch64-linux/BangBangTorque.so"] = entries.at("binaries/linux64/BangBangTorque.so");
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "x86_as_arm.fmu", entries));
  EXPECT_EQ(errorRules(report), Rules{"platform-binary-format"}) << shown(report);
  const Finding* finding = findingOf(report, "platform-binary-format", "entry 'binaries/aarch64-linux/BangBangTorque.so'");
  ASSERT_NE(finding, nullptr) << shown(report);
  EXPECT_NE(finding->message.find("machine 0x3e"), std::string::npos) << finding->message;
}

TEST(PlatformBinaries, AFolderNoImporterLooksInIsAWarning) {
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries["binaries/linux-aarch64/BangBangTorque.so"] = elfHeader(183);
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "unknown_folder.fmu", entries));
  EXPECT_EQ(errorRules(report), Rules{}) << shown(report);
  EXPECT_NE(findingOf(report, "platform-folder", "folder 'binaries/linux-aarch64/'"), nullptr) << shown(report);
}

#if defined(FLEXARM_CROSS_PLATFORMS)
// With FLEXARM_CROSS the project's FMUs carry every platform, each of its own machine.
TEST(PlatformBinaries, EveryProjectFmuCarriesWin64AndArmBinariesOfTheirMachines) {
  for (const char* id : {"FlexibleArm", "RigAdapter", "LqrController", "ComputedTorqueController", "BangBangTorque",
                         "TwoLinkArm", "TwoLinkComputedTorque", "TwoLinkLqr"}) {
    CheckOptions options;
    const CheckReport report = checkFmu(projectFmu(id), options);
    EXPECT_EQ(errorRules(report), Rules{}) << shown(report);
    EXPECT_TRUE(hasStage(report, "platforms: aarch64-linux (ELF header checked), linux64 (this program's, loaded "
                                 "below), win64 (PE header checked)"))
        << shown(report);
  }
}
#endif

}  // namespace
}  // namespace flexarm::check

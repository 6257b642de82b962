#include "tools/check/platform_binaries.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "common/error.hpp"
#include "tools/check/archive_rules.hpp"

namespace flexarm::check {
namespace {

constexpr std::string_view kBinariesPrefix = "binaries/";

// Little-endian, as ELF files for every machine in kPlatformFolders and every PE file are.
std::uint32_t readLittle(const std::string& bytes, std::size_t at, std::size_t width) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < width; ++i) {
    value |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  }
  return value;
}

std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%x", value);
  return text;
}

std::string elfMismatch(const importer::PlatformFolder& platform, const std::string& h) {
  if (h.size() < 20 || h.compare(0, 4, "\x7f" "ELF") != 0) return "not an ELF file";
  const bool is64 = h[4] == 2;  // EI_CLASS: ELFCLASS64
  if (h[5] != 1) return "a big-endian ELF file";  // EI_DATA: ELFDATA2LSB
  const std::uint32_t machine = readLittle(h, 18, 2);
  if (machine != platform.machine || is64 != platform.is64Bit) {
    return std::string("an ELF file for machine ") + hex(machine) + (is64 ? " (64-bit)" : " (32-bit)") +
           ", not " + hex(platform.machine);
  }
  return {};
}

std::string peMismatch(const importer::PlatformFolder& platform, const std::string& h) {
  if (h.size() < 0x40 || h.compare(0, 2, "MZ") != 0) return "not a PE file (no MZ header)";
  const std::uint32_t peOffset = readLittle(h, 0x3c, 4);
  if (peOffset > h.size() - 6 || h.compare(peOffset, 4, std::string("PE\0\0", 4)) != 0) {
    return "not a PE file (no PE signature)";
  }
  const std::uint32_t machine = readLittle(h, peOffset + 4, 2);
  if (machine != platform.machine) return "a PE file for machine " + hex(machine) + ", not " + hex(platform.machine);
  return {};
}

std::string machOMismatch(const std::string& h) {
  if (h.size() < 4) return "not a Mach-O file";
  const std::uint32_t magic = readLittle(h, 0, 4);
  const bool machO = magic == 0xfeedfaceU || magic == 0xfeedfacfU || magic == 0xcafebabeU || magic == 0xbebafecaU;
  return machO ? std::string() : "not a Mach-O file";
}

}  // namespace

std::vector<std::string> declaredPlatforms(const std::vector<importer::ArchiveEntry>& entries) {
  std::vector<std::string> platforms;
  for (const importer::ArchiveEntry& entry : entries) {
    if (entry.name.compare(0, kBinariesPrefix.size(), kBinariesPrefix) != 0) continue;
    const std::string rest = entry.name.substr(kBinariesPrefix.size());
    const std::size_t slash = rest.find('/');
    // "binaries/x" alone is a file directly under binaries/, which names no platform.
    if (slash == std::string::npos || slash == 0) continue;
    const std::string folder = rest.substr(0, slash);
    if (std::find(platforms.begin(), platforms.end(), folder) == platforms.end()) platforms.push_back(folder);
  }
  std::sort(platforms.begin(), platforms.end());
  return platforms;
}

std::string binaryFormatMismatch(const importer::PlatformFolder& platform, const std::string& header) {
  switch (platform.format) {
    case importer::BinaryFormat::Elf: return elfMismatch(platform, header);
    case importer::BinaryFormat::PortableExecutable: return peMismatch(platform, header);
    case importer::BinaryFormat::MachO: return machOMismatch(header);
  }
  return {};
}

const PlatformConvention kFmi2Platforms{
    [](std::string_view name) { return importer::findPlatformFolder(name); }, importer::kHostPlatform, "2.3", "2.0",
    "a platform folder of FMI 2.0 (win32, win64, linux32, linux64, darwin32, darwin64) nor an FMI 3.0 platform tuple "
    "flexarm knows (aarch64-linux, aarch64-darwin)"};

const PlatformConvention kFmi3Platforms{
    [](std::string_view name) { return importer::findFmi3PlatformTuple(name); }, importer::kHostPlatformTuple,
    "2.5.1.4.1", "3.0",
    "a platform tuple <arch>-<sys> of FMI 3.0 (arch aarch32, aarch64, x86, x86_64; sys darwin, linux, windows)"};

PlatformSummary checkPlatformBinaries(const std::vector<std::string>& identifiers,
                                      const std::vector<importer::ArchiveEntry>& entries,
                                      const std::function<std::string(const std::string&)>& readEntry,
                                      const PlatformConvention& convention) {
  PlatformSummary summary;
  const auto add = [&](Finding finding) {
    finding.standard = convention.standard;
    summary.findings.push_back(std::move(finding));
  };
  std::string shown;
  for (const std::string& name : declaredPlatforms(entries)) {
    const std::string location = "folder 'binaries/" + name + "/'";
    if (!shown.empty()) shown += ", ";
    const importer::PlatformFolder* platform = convention.find(name);
    if (platform == nullptr) {
      add(warningFinding("platform-folder", convention.section, location,
                         std::string("is not ") + convention.knownFolders +
                             "; importers look for their own platform's folder only, so none will load what it holds"));
      shown += name + " (unknown)";
      continue;
    }
    const bool host = platform->name == convention.hostFolder;
    std::string what = host ? "this program's, loaded below" : "";
    for (const std::string& id : identifiers) {
      const std::string entry = importer::binaryEntryName(*platform, id);
      if (!hasFileEntry(entries, entry)) {
        // The host platform's missing binary is binary-present's finding.
        if (!host) {
          add(errorFinding(
              "platform-binary-missing", convention.section, "entry '" + entry + "'",
              "is missing: the FMU has a binaries/" + name + "/ folder, so it declares that platform, but an "
              "importer there looks for this file (modelIdentifier '" + id + "') and cannot load the FMU"));
        }
        what = "binary missing";
        continue;
      }
      if (host) continue;
      std::string mismatch;
      try {
        mismatch = binaryFormatMismatch(*platform, readEntry(entry));
      } catch (const Error& e) {
        mismatch = std::string("unreadable (") + e.what() + ")";
      }
      if (!mismatch.empty()) {
        add(errorFinding("platform-binary-format", convention.section, "entry '" + entry + "'",
                         "is " + mismatch + "; a binary in binaries/" + name +
                             "/ must be a shared library for that platform"));
        what = "wrong format";
      } else if (what.empty()) {
        what = platform->format == importer::BinaryFormat::Elf ? "ELF header checked"
               : platform->format == importer::BinaryFormat::PortableExecutable ? "PE header checked"
                                                                                 : "Mach-O header checked";
      }
    }
    shown += name + (what.empty() ? "" : " (" + what + ")");
  }
  summary.stage = "platforms: " + (shown.empty() ? std::string("none (no binaries/ folder)") : shown);
  return summary;
}

PlatformSummary checkPlatformBinaries(const md::ModelDescription& description,
                                      const std::vector<importer::ArchiveEntry>& entries,
                                      const std::function<std::string(const std::string&)>& readEntry) {
  std::vector<std::string> identifiers;
  if (description.coSimulation) identifiers.push_back(description.coSimulation->modelIdentifier);
  if (description.modelExchange &&
      std::find(identifiers.begin(), identifiers.end(), description.modelExchange->modelIdentifier) == identifiers.end())
    identifiers.push_back(description.modelExchange->modelIdentifier);
  return checkPlatformBinaries(identifiers, entries, readEntry, kFmi2Platforms);
}

}  // namespace flexarm::check

#include "tools/check/archive_rules.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "tools/importer/archive_entry_name.hpp"
#include "tools/importer/fmu_package.hpp"
#include "tools/importer/zip_handles.hpp"
#include "common/path_text.hpp"

namespace flexarm::check {
namespace {

std::string entryLocation(const std::string& name) { return "entry '" + name + "'"; }

}  // namespace

std::vector<Finding> checkArchiveEntries(const std::vector<importer::ArchiveEntry>& entries) {
  std::vector<Finding> findings;
  for (const importer::ArchiveEntry& entry : entries) {
    if (const auto reason = importer::unsafeEntryNameReason(entry.name)) {
      findings.push_back(errorFinding("archive-entry-name", "2.3", entryLocation(entry.name),
                                      *reason + "; an entry must be a relative path inside the FMU's folder"));
    }
    if (entry.kind == importer::ArchiveEntryKind::SymbolicLink || entry.kind == importer::ArchiveEntryKind::Special) {
      findings.push_back(errorFinding("archive-entry-kind", "2.3", entryLocation(entry.name),
                                      std::string(entry.kind == importer::ArchiveEntryKind::SymbolicLink
                                                      ? "is a symbolic link"
                                                      : "is a special file") +
                                          "; an FMU's archive holds the files of its pre-defined structure "
                                          "(section 2.3), and an importer that extracts safely refuses links"));
    }
    if (entry.encrypted) {
      findings.push_back(errorFinding("archive-encryption", "2.3", entryLocation(entry.name),
                                      "is encrypted; no importer can read it, as the standard has no way to give "
                                      "a password"));
    }
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const importer::ArchiveEntry& entry = entries[i];
    const bool earlier = std::any_of(entries.begin(), entries.begin() + static_cast<std::ptrdiff_t>(i),
                                     [&](const importer::ArchiveEntry& e) { return e.name == entry.name; });
    if (!earlier) continue;
    if (importer::isIdenticalRepeat(entries, i))
      findings.push_back(warningFinding("archive-duplicate-entry", "2.3", entryLocation(entry.name),
                                        "appears twice with the same size and CRC-32 (a warning: the copies are "
                                        "identical, so every importer extracts the same file, but an archive tool "
                                        "may refuse or ask which to keep)"));
    else
      findings.push_back(errorFinding("archive-duplicate-entry", "2.3", entryLocation(entry.name),
                                      "appears twice with different contents: importers differ in which copy they "
                                      "keep, so the FMU is not one thing"));
  }
  if (!hasFileEntry(entries, kModelDescriptionEntry)) {
    findings.push_back(errorFinding("model-description-present", "2.3", "archive",
                                    "there is no modelDescription.xml at the top level of the archive"));
  }
  return findings;
}

bool hasFileEntry(const std::vector<importer::ArchiveEntry>& entries, const std::string& name) {
  for (const importer::ArchiveEntry& entry : entries)
    if (entry.name == name && entry.kind == importer::ArchiveEntryKind::File) return true;
  return false;
}

std::string binaryEntryName(const std::string& modelIdentifier) {
  return importer::hostBinaryEntryName(modelIdentifier);
}

std::vector<std::string> hostSharedLibraries(const std::vector<importer::ArchiveEntry>& entries) {
  const std::string folder = std::string(importer::kPlatformFolder) + "/";
  const std::string_view suffix = importer::kSharedLibrarySuffix;
  std::vector<std::string> libraries;
  for (const importer::ArchiveEntry& e : entries) {
    if (e.kind != importer::ArchiveEntryKind::File || e.name.rfind(folder, 0) != 0) continue;
    const std::string file = e.name.substr(folder.size());
    if (file.find('/') == std::string::npos && file.size() > suffix.size() &&
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0)
      libraries.push_back(file);
  }
  return libraries;
}

std::vector<Finding> checkBinariesPresent(const md::ModelDescription& d,
                                          const std::vector<importer::ArchiveEntry>& entries) {
  // 2.3: "An FMU implementation may be distributed in source code and/or in binary format", so a
  // missing linux64 binary is only an error when the archive holds no other implementation.
  const bool otherImplementation = std::any_of(entries.begin(), entries.end(), [](const importer::ArchiveEntry& e) {
    return e.kind == importer::ArchiveEntryKind::File &&
           (e.name.rfind("sources/", 0) == 0 ||
            (e.name.rfind("binaries/", 0) == 0 && e.name.rfind(importer::kPlatformFolder, 0) != 0));
  });
  const std::vector<std::string> libraries = hostSharedLibraries(entries);
  std::vector<Finding> findings;
  auto require = [&](const char* interface, const std::string& identifier) {
    const std::string name = binaryEntryName(identifier);
    if (hasFileEntry(entries, name)) return;
    const std::string missing = std::string("is missing: the FMU declares ") + interface + " with modelIdentifier '" +
                                identifier + "', which names its shared library";
    if (!libraries.empty()) {
      // The platform is there, but under another name: "modelIdentifier is also used as name of
      // the static library or DLL/SharedObject" (3.3.1, 4.3.1), and an importer looks for no other.
      std::string found;
      for (const std::string& library : libraries) found += (found.empty() ? "'" : ", '") + library + "'";
      findings.push_back(errorFinding("binary-present", "2.3", entryLocation(name),
                                      missing + ", though " + std::string(importer::kPlatformFolder) +
                                          "/ holds the shared library " + found + ": an importer on " +
                                          std::string(importer::kHostPlatform) +
                                          " loads the library the modelIdentifier names (\"modelIdentifier is also "
                                          "used as name of the static library or DLL/SharedObject\") and cannot load "
                                          "this FMU"));
    } else if (otherImplementation) {
      findings.push_back(warningFinding(
          "binary-present", "2.3", entryLocation(name),
          missing + " (a warning: the archive holds sources or binaries of another platform, which the standard "
                    "allows, but this flexarm runs " + std::string(importer::kHostPlatform) +
                    " binaries only and cannot run or check this FMU's runtime)"));
    } else {
      findings.push_back(errorFinding("binary-present", "2.3", entryLocation(name),
                                      missing + ", and the archive holds no other implementation (no sources, no "
                                                "binaries): the FMU implements none of the functions it must"));
    }
  };
  if (d.coSimulation) require("CoSimulation", d.coSimulation->modelIdentifier);
  if (d.modelExchange && (!d.coSimulation || d.modelExchange->modelIdentifier != d.coSimulation->modelIdentifier))
    require("ModelExchange", d.modelExchange->modelIdentifier);
  return findings;
}

std::string readArchiveEntry(const std::filesystem::path& archive, const std::string& name, std::uint64_t maxBytes) {
  const std::string label = "archive '" + archive.string() + "'";
  int code = 0;
  importer::zip::Archive zip(zip_open(utf8Path(archive).c_str(), ZIP_RDONLY, &code));
  if (!zip) {
    importer::zip::ErrorRecord error(code);
    throw Error(ErrorCode::Parse, label + ": " + error.message());
  }
  importer::zip::Entry entry(zip_fopen(zip.get(), name.c_str(), 0));
  if (!entry) throw Error(ErrorCode::Parse, label + ": cannot read the entry '" + name + "'");
  std::string bytes;
  char buffer[65536];
  while (true) {
    const zip_int64_t n = zip_fread(entry.get(), buffer, sizeof buffer);
    if (n < 0) throw Error(ErrorCode::Parse, label + ": the entry '" + name + "' is damaged");
    if (n == 0) break;
    bytes.append(buffer, static_cast<std::size_t>(n));
    if (bytes.size() > maxBytes)
      throw Error(ErrorCode::Parse, label + ": the entry '" + name + "' inflates to more than " +
                                        std::to_string(maxBytes) + " bytes");
  }
  return bytes;
}

}  // namespace flexarm::check

#pragma once
// The archive rules of FMI 2.0 section 2.3 (FMU Distribution) that `flexarm check` applies to the
// entries of a .fmu before anything is extracted:
//   archive-entry-name  every entry a relative '/'-separated path that stays inside the folder: no
//                       leading '/' or '.', no '\' (the ZIP format's APPNOTE 4.4.17: "All slashes
//                       MUST be forward slashes"), no '..' component
//                       (tools/importer/archive_entry_name.hpp)
//   archive-entry-kind  no symbolic links or special files: the archive holds the files of the
//                       FMU's pre-defined structure, and a safe importer refuses links
//   archive-encryption  no encrypted entries: no importer could read them
//   archive-duplicate-entry  a name that appears twice: identical copies (same size and CRC-32)
//                       are a warning and extracted once, different contents an error
//   model-description-present  modelDescription.xml at the top level ("required file")
//   binary-present      the binary of this program's platform (binaries/linux64/<modelIdentifier>.so
//                       on x86-64 Linux, tools/importer/platform.hpp) for every declared interface; an
//                       error when the platform's folder holds shared libraries but not that one
//                       (an importer there fails to load the FMU) or when the archive holds no
//                       other implementation (no sources, no binaries of another platform), else a
//                       warning ("An FMU implementation may be distributed in source code and/or in
//                       binary format")
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "modelDescription/model_description.hpp"
#include "tools/check/finding.hpp"
#include "tools/importer/archive.hpp"

namespace flexarm::check {

inline constexpr const char* kModelDescriptionEntry = "modelDescription.xml";

std::vector<Finding> checkArchiveEntries(const std::vector<importer::ArchiveEntry>& entries);

bool hasFileEntry(const std::vector<importer::ArchiveEntry>& entries, const std::string& name);

// "binaries/linux64/<id>.so" (this program's platform folder).
std::string binaryEntryName(const std::string& modelIdentifier);

// The shared libraries directly in this program's platform folder ("Other.so"), in archive order.
std::vector<std::string> hostSharedLibraries(const std::vector<importer::ArchiveEntry>& entries);

std::vector<Finding> checkBinariesPresent(const md::ModelDescription& description,
                                          const std::vector<importer::ArchiveEntry>& entries);

// The bytes of one entry, read straight from the archive (so that the description can be checked
// even when unsafe entries forbid extracting the whole archive). Throws flexarm::Error(Parse)
// when the entry is missing, larger than maxBytes (counted as inflated) or unreadable.
std::string readArchiveEntry(const std::filesystem::path& archive, const std::string& name, std::uint64_t maxBytes);

}  // namespace flexarm::check

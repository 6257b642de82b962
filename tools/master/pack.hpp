#pragma once
// `flexarm pack SYSTEM.ssd -o SYSTEM.ssp`: a system and every file it references written as one
// SSP 1.0 package, so that a study is shared as one file that other SSP tools import as it is.
// The package holds, in this order:
//   SystemStructure.ssd         the .ssd, its sources (of components, parameter bindings and
//                               mappings, signal dictionaries) rewritten to the entries below
//                               (source_rewrite.hpp), its annotations made portable
//                               (package_annotations.hpp: OMSimulator's org.openmodelica
//                               annotation added, step multiples moved from the components to
//                               their system), all else as it was;
//   resources/<name>            each distinct FMU, .ssv, .ssm and .ssb once, sorted by entry name; <name> is
//                               the file's name with characters outside [A-Za-z0-9._-] made '_',
//                               and a second file of the same name becomes <stem>_2<ext>, ...
// written deterministically (zip_writer.hpp): the same inputs give the same bytes. The .ssd is
// read and validated first (tools/ssp), so a system that does not read is not packed.
#include <filesystem>
#include <string>
#include <vector>

namespace flexarm::master {

struct PackedEntry {
  std::string name;             // the entry in the package
  std::filesystem::path from;   // the file it holds
};

struct PackReport {
  std::filesystem::path output;
  std::vector<PackedEntry> entries;  // in package order
};

// Throws flexarm::Error with one readable line: InvalidArgument for an input that is an .ssp
// already, an output not named *.ssp or one that is the .ssd or a file it references; the .ssd
// reader's errors; Io for a referenced file that is missing and for a failed write (after which
// no partial package exists).
PackReport packSystem(const std::filesystem::path& ssdFile, const std::filesystem::path& output);

}  // namespace flexarm::master

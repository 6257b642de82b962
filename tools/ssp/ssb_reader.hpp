#pragma once
// SSP 1.0 System Structure Signal Dictionary (section 8): an ssb:SignalDictionary, inline in an
// .ssd's ssd:SignalDictionary or the root element of an .ssb file, read into its entries, each
// with its type, unit and enumeration (and their definitions from the dictionary's own
// ssb:Units and ssb:Enumerations: they are file-scoped). Files are read through the hardened
// reader with the caller's limits.
#include <libxml/tree.h>

#include <filesystem>
#include <vector>

#include "tools/ssp/element_reader.hpp"
#include "tools/ssp/hardened_xml.hpp"
#include "tools/ssp/system_tree.hpp"

namespace flexarm::ssp {

// Throws flexarm::Error(Parse) for an entry without a name or a type, or one named twice;
// Unsupported for Binary entries.
std::vector<DictionaryEntry> readDictionaryEntries(const xmlNode* dictionary,
                                                   const ElementReader& reader);

// Reads an .ssb file, whose root must be ssb:SignalDictionary. Throws flexarm::Error: Io when it
// cannot be read, Parse for malformed XML, a DOCTYPE, a violated limit or another root element.
std::vector<DictionaryEntry> readSignalDictionaryFile(const std::filesystem::path& ssbFile,
                                                      const xml::Limits& limits = {});

}  // namespace flexarm::ssp

#pragma once
// Reads an SSP 1.0 System Structure Description (.ssd) with libxml2 through the hardened reader.
// Understood: ssd:SystemStructureDescription (version 1.x) with its root ssd:System, ssd:Units and
// ssd:Enumerations (section 4.4) and ssd:DefaultExperiment; in a system its ssd:Connectors,
// ssd:ParameterBindings, ssd:Elements (ssd:Component of FMUs, nested ssd:System to any depth,
// ssd:SignalDictionaryReference), ssd:Connections with their transformations and
// suppressUnitConversion, and ssd:SignalDictionaries (inline or .ssb files, ssb_reader.hpp). A
// parameter binding holds an ssv:ParameterSet inline or names an .ssv file (ssv_reader.hpp),
// relative to the .ssd or, with sourceBase="component", inside the component's FMU (read when it
// is opened); its ssd:ParameterMapping is inline or an .ssm file (ssm_reader.hpp), likewise.
// Geometry, graphics, annotations of any vendor, and a DefaultExperiment written inside a nested
// system are skipped. Refused as unsupported, with the element and its line named: components of
// other types than FMUs (another .ssd or .ssp), an FMU's ModelExchange implementation, binding or
// mapping types other than SSP's own, non-local sources, inout connectors outside signal
// dictionary references, and Binary types.
#include <filesystem>
#include <string>

#include "tools/ssp/hardened_xml.hpp"
#include "tools/ssp/namespaces.hpp"
#include "tools/ssp/ssv_reader.hpp"
#include "tools/ssp/system_structure.hpp"
#include "tools/ssp/system_tree.hpp"

namespace flexarm::ssp {

// Reads and parses the file into its hierarchy. Sources that are relative references are
// resolved from the .ssd's folder. With a packageRoot (the folder an .ssp was unpacked into)
// every source must resolve to a path inside it. Throws flexarm::Error: Io when a file cannot be
// read, Parse for malformed XML or content ("<file>: line N: <what>"), a source outside the
// package, or a bad .ssv/.ssm/.ssb (the message names both files), Unsupported for the features
// listed above.
SystemTree readSystemTree(const std::filesystem::path& ssdFile, const xml::Limits& limits = {},
                          const std::filesystem::path& packageRoot = {});

// The same from text; `ssdFile` names the file in messages and anchors relative sources.
SystemTree parseSystemTree(const std::string& text, const std::filesystem::path& ssdFile,
                           const xml::Limits& limits = {},
                           const std::filesystem::path& packageRoot = {});

// readSystemTree, flattened (flatten.hpp) and structurally validated (ssd_validation.hpp):
// InvalidArgument for a structural error, besides the errors above.
SystemStructure readSystemStructure(const std::filesystem::path& ssdFile,
                                    const xml::Limits& limits = {},
                                    const std::filesystem::path& packageRoot = {});

// The same from text.
SystemStructure parseSystemStructure(const std::string& text, const std::filesystem::path& ssdFile,
                                     const xml::Limits& limits = {},
                                     const std::filesystem::path& packageRoot = {});

}  // namespace flexarm::ssp

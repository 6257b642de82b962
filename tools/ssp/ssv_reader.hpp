#pragma once
// SSP 1.0 System Structure Parameter Values: an ssv:ParameterSet, inline in an .ssd's
// ssd:ParameterValues or the root element of an .ssv file, read into plain values. Understood:
// ssv:Parameters of ssv:Parameter elements, each with one value element ssv:Real (value, unit),
// ssv:Integer, ssv:Boolean, ssv:String or ssv:Enumeration (the item's name, and the type it
// names); the set's ssv:Units and ssv:Enumerations, whose definitions are attached to the values
// that name them. Refused as unsupported, naming the parameter: ssv:Binary values. Annotations
// are skipped.
// Files are read through the hardened reader (hardened_xml.hpp) with the caller's limits.
#include <libxml/tree.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tools/ssp/element_reader.hpp"
#include "tools/ssp/hardened_xml.hpp"
#include "tools/ssp/namespaces.hpp"
#include "tools/ssp/system_structure.hpp"

namespace flexarm::ssp {

struct ParameterSet {
  std::string name;                    // the ParameterSet's name attribute
  std::vector<ParameterValue> values;  // in file order
};

// Reads the ssv:ParameterSet element `set`; `reader` names the file that holds it in messages.
// Throws flexarm::Error: Parse for a parameter without a value, two values or a malformed value
// ("<file>: line N: ..."), Unsupported for Binary values.
ParameterSet readParameterSet(const xmlNode* set, const ElementReader& reader);

// Reads an .ssv file: its root must be ssv:ParameterSet in the SSV namespace. Throws
// flexarm::Error: Io when it cannot be read, Parse for malformed XML, a DOCTYPE, a violated limit
// or another root element, and the errors of readParameterSet.
ParameterSet readParameterSetFile(const std::filesystem::path& ssvFile,
                                  const xml::Limits& limits = {});

// The same from text; `ssvFile` names the file in messages.
ParameterSet parseParameterSet(const std::string& text, const std::filesystem::path& ssvFile,
                               const xml::Limits& limits = {});

}  // namespace flexarm::ssp

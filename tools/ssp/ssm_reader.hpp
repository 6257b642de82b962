#pragma once
// SSP 1.0 System Structure Parameter Mapping (section 7): an ssm:ParameterMapping, inline in an
// .ssd's ssd:ParameterMapping or the root element of an .ssm file, read into its entries: the
// source name, the target name, suppressUnitConversion and the optional transformation of each.
// Files are read through the hardened reader with the caller's limits.
#include <libxml/tree.h>

#include <filesystem>
#include <string>

#include "tools/ssp/element_reader.hpp"
#include "tools/ssp/hardened_xml.hpp"
#include "tools/ssp/system_structure.hpp"

namespace flexarm::ssp {

// Reads the ssm:ParameterMapping element `mapping`; `reader` names its file in messages. Throws
// flexarm::Error(Parse) for an entry without source or target, two entries with one target
// (section 7.1: "Implementations MUST NOT map multiple parameters to the same name") and
// malformed transformations.
ParameterMapping readParameterMapping(const xmlNode* mapping, const ElementReader& reader);

// Reads an .ssm file, whose root must be ssm:ParameterMapping. Throws flexarm::Error: Io when it
// cannot be read, Parse for malformed XML, a DOCTYPE, a violated limit, another root element and
// the errors of readParameterMapping.
ParameterMapping readParameterMappingFile(const std::filesystem::path& ssmFile,
                                          const xml::Limits& limits = {});

}  // namespace flexarm::ssp

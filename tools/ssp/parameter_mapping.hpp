#pragma once
// How an ssd:ParameterBinding applies its parameter set (SSP 1.0 section 5.2.3): the binding's
// prefix is prepended to every name of the set, then, with an ssd:ParameterMapping, only the
// values its entries name are applied, under their target names, each with the entry's
// transformation as the first stage of its way (section 7.1). Without a mapping every value
// applies under its prefixed name.
#include <filesystem>
#include <string>
#include <vector>

#include "tools/ssp/hardened_xml.hpp"
#include "tools/ssp/ssv_reader.hpp"
#include "tools/ssp/system_structure.hpp"

namespace flexarm::ssp {

// Throws flexarm::Error(InvalidArgument) naming the entry and `where` for an entry whose source
// the set does not hold (a misspelt name is not ignored); an entry with an empty source, as
// mapping templates hold, maps nothing.
std::vector<ParameterValue> applyMapping(const std::vector<ParameterValue>& values,
                                         const std::string& prefix, const ParameterMapping* mapping,
                                         const std::string& where);

// A component's binding whose set or mapping lies inside its FMU (sourceBase="component"),
// read from the unpacked FMU in `fmuRoot` with the hardened readers and applied: the result has
// its values under their bound names and no mapping left to apply. A binding that needs nothing
// from the FMU comes back with its mapping applied. Throws flexarm::Error naming the binding and
// the file inside the FMU.
ParameterBinding readComponentBinding(const ParameterBinding& binding,
                                      const std::filesystem::path& fmuRoot,
                                      const xml::Limits& limits = {});

}  // namespace flexarm::ssp

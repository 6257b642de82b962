#pragma once
// The GUID of a description: a fingerprint of its content (FMI 2.0 section 2.2.1, attribute guid:
// "used to check that the XML file is compatible with the C functions of the FMU"). Importers cache
// unpacked FMUs by GUID, so it must change whenever the interface changes and never otherwise:
// SHA-1 of a canonical text of every field, never std::hash and never a timestamp.
#include <string>

#include "modelDescription/model_description.hpp"

namespace flexarm::md {

// The canonical text that computeGuid hashes: every field of the description in a fixed order,
// each value length-prefixed so that no two different descriptions give the same text, doubles with
// 17 significant digits. Excludes guid, generationTool and generationDateAndTime (none is part of
// the interface). Exposed for diagnostics.
std::string canonicalInterfaceText(const ModelDescription& description);

// "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}": the first 128 bits of SHA-1(canonicalInterfaceText) in
// lower-case hex, in the 8-4-4-4-12 grouping that tools expect of a GUID.
std::string computeGuid(const ModelDescription& description);

}  // namespace flexarm::md

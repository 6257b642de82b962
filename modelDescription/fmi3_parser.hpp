#pragma once
// Reads any tool's FMI 3.0 modelDescription.xml into the 3.0 data model (FMI 3.0.2 section 2.4),
// for the master. Hardened against hostile files as the FMI 2.0 parser is (xml_support.hpp): no
// network, no DTD, no entity expansion, at most 64 MiB, 64 levels and 1 MiB per attribute value.
#include <filesystem>
#include <string>

#include "modelDescription/fmi3_model_description.hpp"

namespace flexarm::md {

// The fmiVersion attribute of the root fmiModelDescription, whatever the version, so that an
// importer picks its parser. Throws flexarm::Error(Parse) for malformed XML, another root, or a
// missing fmiVersion.
std::string readFmiVersion(const std::string& xmlText);

// Throws flexarm::Error(Parse) with "line N: problem" for malformed XML, a violated limit, an
// fmiVersion that is not 3.0 (3.0.x is not a separate version: the standard keeps "3.0"), a
// missing required attribute (naming the element) or an attribute value that is not of its schema
// type. TypeDefinitions, Terminals, Annotations and unknown elements are ignored.
Fmi3ModelDescription parseFmi3ModelDescription(const std::string& xmlText);

}  // namespace flexarm::md

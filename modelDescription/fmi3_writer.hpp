#pragma once
// Writes the project's FMI 3.0 description (fmi3_export.hpp) as modelDescription.xml with
// libxml2's xmlTextWriter, in the order of fmi3ModelDescription.xsd: CoSimulation,
// UnitDefinitions, TypeDefinitions, LogCategories, DefaultExperiment, ModelVariables (one element
// per variable, named by its type, with a Dimension child for an array), ModelStructure (Output,
// InitialUnknown). Empty optional lists are left out.
#include <string>

#include "modelDescription/fmi3_export.hpp"

namespace flexarm::md {

// UTF-8 text with an XML declaration; doubles in their shortest round-trip form. Throws
// flexarm::Error(InvalidArgument) for a string that is not valid UTF-8 or holds a character that
// XML 1.0 cannot represent, naming where it is.
std::string writeFmi3ModelDescriptionXml(const Fmi3Export& description);

}  // namespace flexarm::md

#pragma once
// Internal to flexarm_md_xml: <UnitDefinitions>, the same element in the FMI 2.0 and the FMI 3.0
// schema, written once for both description writers.
#include <vector>

#include "modelDescription/model_description.hpp"
#include "modelDescription/xml_text_writer.hpp"

namespace flexarm::md::xml {

void writeUnitDefinitions(TextWriter& w, const std::vector<Unit>& units);

}  // namespace flexarm::md::xml

#pragma once
// documentation/index.html of an FMU's FMI 3.0 version (FMI 3.0 section 2.5.1.1): the same notes as
// the FMI 2.0 page (documentation.hpp), with the FMI 3.0 variables (arrays, value references,
// clocks) and capability flags.
#include <string>

#include "fmu/fmi3_definition.hpp"

namespace flexarm::fmu {

// description: the definition's, with the generationTool md_gen stamps (common/build_version.hpp).
std::string fmi3DocumentationPage(const Fmi3Definition& definition, const md::Fmi3Export& description);

}  // namespace flexarm::fmu

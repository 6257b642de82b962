#pragma once
// documentation/index.html of an FMU (FMI 2.0 section 2.4): the variables with units and ranges,
// the capability flags, and the FMU's own notes (equations with their seed references).
#include <string>

#include "fmu/fmu_definition.hpp"

namespace flexarm::fmu {

// `description` is the one written beside it (the definition's, with md_gen's generationTool).
std::string documentationPage(const FmuDefinition& definition, const md::ModelDescription& description);
std::string escapeHtml(const std::string& text);

}  // namespace flexarm::fmu

#include "fmu/fmi3_definition.hpp"

namespace flexarm::fmu {

Fmi3Definition::Fmi3Definition(const FmuDefinition& fmi2)
    : fmi2_(fmi2),
      description_(md::exportFmi3(fmi2.description(), fmi2.declarations(), fmi2.fmi3Options())),
      discreteSlot_(fmi2.declarations().size(), -1) {
  for (std::size_t i = 0; i < description_.variables.size(); ++i) {
    const md::Fmi3ExportVariable& v = description_.variables[i];
    // The value references are small block offsets (fmi3_export.hpp), so the table stays ~4000 entries.
    if (v.valueReference >= indexByReference_.size()) indexByReference_.resize(v.valueReference + std::size_t{1}, -1);
    indexByReference_[v.valueReference] = static_cast<std::int32_t>(i);
    if (v.type == md::Fmi3ExportType::Clock) clocks_.push_back(&v);
    if (v.causality != md::Causality::Output || v.variability != md::Variability::Discrete ||
        v.type == md::Fmi3ExportType::String)
      continue;
    for (const std::size_t e : v.elements) {
      discreteSlot_[e] = static_cast<std::int32_t>(discreteOutputs_.size());
      discreteOutputs_.push_back(e);
    }
  }
}

}  // namespace flexarm::fmu

#pragma once
// Everything the FMI 3.0 layer knows about one FMU: its FMI 2.0 definition (fmu_definition.hpp)
// and the FMI 3.0 description derived from it (md::exportFmi3: arrays, value references, clocks,
// the instantiationToken), with the look-ups every FMI 3.0 call needs. Each FMI 3.0 binary holds
// exactly one, built from thisFmu() by thisFmi3Fmu() (fmu/fmi3_entry_points.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "fmu/fmu_definition.hpp"
#include "modelDescription/fmi3_export.hpp"

namespace flexarm::fmu {

class Fmi3Definition {
 public:
  explicit Fmi3Definition(const FmuDefinition& fmi2);

  const FmuDefinition& fmi2() const { return fmi2_; }
  const md::Fmi3Export& description() const { return description_; }
  const std::string& instantiationToken() const { return description_.instantiationToken; }
  const std::string& modelIdentifier() const { return description_.coSimulation.modelIdentifier; }
  // The variable with this FMI 3.0 value reference, or nullptr: a dense look-up, since every get
  // and set goes through it.
  const md::Fmi3ExportVariable* variable(std::uint32_t valueReference) const {
    if (valueReference >= indexByReference_.size() || indexByReference_[valueReference] < 0) return nullptr;
    return &description_.variables[static_cast<std::size_t>(indexByReference_[valueReference])];
  }
  // The FMI 2.0 value reference of the element at this position of the FMI 2.0 table.
  std::uint32_t fmi2Reference(std::size_t element) const { return fmi2_.declarations()[element].valueReference; }
  const std::vector<const md::Fmi3ExportVariable*>& clocks() const { return clocks_; }
  // The positions of the discrete outputs: with Event Mode they change only there (section 2.4.7.4,
  // variability discrete), so Step Mode shows them as the last Event Mode left them.
  const std::vector<std::size_t>& discreteOutputs() const { return discreteOutputs_; }
  // The index into discreteOutputs() of the element at this FMI 2.0 position, or -1.
  std::int32_t discreteSlot(std::size_t element) const { return discreteSlot_[element]; }

  Fmi3Definition(const Fmi3Definition&) = delete;
  Fmi3Definition& operator=(const Fmi3Definition&) = delete;

 private:
  const FmuDefinition& fmi2_;
  md::Fmi3Export description_;
  std::vector<std::int32_t> indexByReference_;
  std::vector<const md::Fmi3ExportVariable*> clocks_;
  std::vector<std::size_t> discreteOutputs_;
  std::vector<std::int32_t> discreteSlot_;
};

// The link-time seam of an FMI 3.0 binary (defined in fmu/fmi3_entry_points.cpp).
const Fmi3Definition& thisFmi3Fmu();

}  // namespace flexarm::fmu

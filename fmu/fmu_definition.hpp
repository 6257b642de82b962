#pragma once
// Everything the generic FMI layer knows about one FMU: its description (built once from the
// variable table by md::describe, GUID included), a factory for its Slave and its documentation.
// Each FMU binary links exactly one definition through thisFmu() (fmu/this_fmu.cpp).
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fmu/call_state.hpp"
#include "fmu/slave.hpp"
#include "modelDescription/describe.hpp"
#include "modelDescription/fmi3_export.hpp"
#include "modelDescription/model_description.hpp"

namespace flexarm::fmu {

using SlaveFactory = std::function<std::unique_ptr<Slave>(const SlaveContext&)>;

class FmuDefinition {
 public:
  // fmi3: what the FMU declares for its FMI 3.0 version beyond the variable table (its clocks, the
  // order of the output derivatives its slave gives); fmu/fmi3_definition.hpp builds that version.
  FmuDefinition(md::ModelInfo info, std::vector<md::VariableDeclaration> declarations, SlaveFactory factory,
                std::string documentationHtml, md::Fmi3ExportOptions fmi3 = {});

  const md::ModelDescription& description() const { return description_; }
  const std::string& guid() const { return description_.guid; }
  const std::string& modelIdentifier() const { return description_.coSimulation->modelIdentifier; }
  const std::vector<md::VariableDeclaration>& declarations() const { return declarations_; }
  const std::vector<std::string>& logCategoryNames() const { return logCategoryNames_; }
  const std::string& documentationHtml() const { return documentationHtml_; }
  const md::Fmi3ExportOptions& fmi3Options() const { return fmi3Options_; }
  std::unique_ptr<Slave> createSlave(const SlaveContext& context) const { return factory_(context); }
  // Table index of the variable with this value reference in the value-reference space of `type`.
  std::optional<std::size_t> indexOf(md::VariableType type, std::uint32_t valueReference) const {
    const auto& table = indexByReference_[referenceSpace(type)];
    if (valueReference >= table.size() || table[valueReference] == 0) return std::nullopt;
    return table[valueReference] - 1;
  }
  // Whether fmi2SetXXX may set the variable at this table index in this state (FMI 2.0 section
  // 4.2.4), precomputed for every variable.
  bool settableIn(std::size_t index, CallState state) const {
    return (settableStates_[index] & static_cast<std::uint16_t>(state)) != 0;
  }

 private:
  std::vector<md::VariableDeclaration> declarations_;
  md::ModelDescription description_;
  SlaveFactory factory_;
  std::string documentationHtml_;
  md::Fmi3ExportOptions fmi3Options_;
  std::vector<std::string> logCategoryNames_;
  // Per value-reference space (Real, Integer, Boolean, String), the table index + 1 of each value
  // reference, 0 where there is none: a dense look-up, since every FMI get and set goes through it.
  std::array<std::vector<std::uint32_t>, 4> indexByReference_;
  std::vector<std::uint16_t> settableStates_;  // per variable: the CallState bits it may be set in

  static std::size_t referenceSpace(md::VariableType type) {
    switch (type) {
      case md::VariableType::Real: return 0;
      case md::VariableType::Integer:
      case md::VariableType::Enumeration: return 1;
      case md::VariableType::Boolean: return 2;
      default: return 3;
    }
  }
};

// The ModelInfo every project FMU shares: author, tool, log categories, the capability flags that
// the generic layer implements, and the units (from fmu/units.hpp) that the variables use.
md::ModelInfo projectModelInfo(const std::string& modelIdentifier, const std::string& modelName,
                               const std::string& description, const std::vector<md::VariableDeclaration>& variables);

// The link-time seam: defined once per FMU binary (and per md_gen) in fmu/this_fmu.cpp.
const FmuDefinition& thisFmu();

}  // namespace flexarm::fmu

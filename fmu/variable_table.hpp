#pragma once
// An FMU's variables, declared once: the modelDescription attributes (name, value reference,
// causality, variability, initial, unit, description, range, direct dependencies) and the member
// of the FMU's plain variables struct that holds the value. Start values are read from a
// default-constructed struct, so the description and the code cannot disagree about them.
#include <charconv>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "modelDescription/causality_table.hpp"
#include "modelDescription/describe.hpp"
#include "common/error.hpp"

namespace flexarm::fmu {

template <class Vars>
using Member = std::variant<double Vars::*, std::int32_t Vars::*, bool Vars::*, std::string Vars::*>;

template <class Vars>
struct VariableEntry {
  md::VariableDeclaration declaration;
  Member<Vars> member;
};

// Fluent construction of one entry:
//   real("payloadMass", 1, &PlantVariables::payloadMass).parameter().unit("kg").range(0, 1e3)
template <class Vars>
class VariableBuilder {
 public:
  VariableBuilder(std::string name, std::uint32_t valueReference, Member<Vars> member) : entry_{{}, member} {
    auto& d = entry_.declaration;
    d.name = std::move(name);
    d.valueReference = valueReference;
    d.type = std::visit(
        [](auto m) {
          using T = std::remove_reference_t<decltype(std::declval<Vars&>().*m)>;
          if constexpr (std::is_same_v<T, double>) return md::VariableType::Real;
          else if constexpr (std::is_same_v<T, std::int32_t>) return md::VariableType::Integer;
          else if constexpr (std::is_same_v<T, bool>) return md::VariableType::Boolean;
          else return md::VariableType::String;
        },
        member);
    d.variability = d.type == md::VariableType::Real ? md::Variability::Continuous : md::Variability::Discrete;
  }
  // A fixed parameter (set before or during initialisation only).
  VariableBuilder& parameter() { return causality(md::Causality::Parameter, md::Variability::Fixed); }
  // A parameter that may also be set between steps.
  VariableBuilder& tunableParameter() { return causality(md::Causality::Parameter, md::Variability::Tunable); }
  VariableBuilder& calculatedParameter() {
    return causality(md::Causality::CalculatedParameter, md::Variability::Fixed);
  }
  VariableBuilder& input() {
    auto& d = entry_.declaration;
    return causality(md::Causality::Input, d.type == md::VariableType::Real ? md::Variability::Continuous
                                                                            : md::Variability::Discrete);
  }
  VariableBuilder& output() {
    auto& d = entry_.declaration;
    return causality(md::Causality::Output, d.type == md::VariableType::Real ? md::Variability::Continuous
                                                                             : md::Variability::Discrete);
  }
  // An Integer member declared as an FMI Enumeration of the given type definition.
  VariableBuilder& enumeration(std::string declaredType) {
    entry_.declaration.type = md::VariableType::Enumeration;
    entry_.declaration.declaredType = std::move(declaredType);
    return *this;
  }
  VariableBuilder& discrete() {
    entry_.declaration.variability = md::Variability::Discrete;
    return *this;
  }
  VariableBuilder& unit(std::string u, std::string displayUnit = {}) {
    entry_.declaration.unit = std::move(u);
    entry_.declaration.displayUnit = std::move(displayUnit);
    return *this;
  }
  VariableBuilder& range(double lo, double hi) {
    auto& d = entry_.declaration;
    // An Enumeration is an integer as well: its range is an integer range (FMI 2.0 section 2.2.7).
    if (d.type == md::VariableType::Integer || d.type == md::VariableType::Enumeration) {
      d.integerMin = static_cast<std::int32_t>(lo);
      d.integerMax = static_cast<std::int32_t>(hi);
    } else {
      d.min = lo;
      d.max = hi;
    }
    return *this;
  }
  VariableBuilder& describe(std::string text) {
    entry_.declaration.description = std::move(text);
    return *this;
  }
  // Direct dependencies of an output or calculated parameter (ModelStructure).
  VariableBuilder& dependsOn(std::vector<std::string> names) {
    entry_.declaration.dependsOn = std::move(names);
    return *this;
  }
  operator VariableEntry<Vars>() const { return entry_; }  // NOLINT: fluent builder

 private:
  VariableBuilder& causality(md::Causality c, md::Variability v) {
    entry_.declaration.causality = c;
    entry_.declaration.variability = v;
    return *this;
  }
  VariableEntry<Vars> entry_;
};

template <class Vars, class T>
VariableBuilder<Vars> variable(std::string name, std::uint32_t valueReference, T Vars::*member) {
  return VariableBuilder<Vars>(std::move(name), valueReference, Member<Vars>(member));
}

// Formats a start value in the XML lexical form: shortest round-trip for doubles.
inline std::string lexicalForm(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}
inline std::string lexicalForm(std::int32_t v) { return std::to_string(v); }
inline std::string lexicalForm(bool v) { return v ? "true" : "false"; }
inline std::string lexicalForm(const std::string& v) { return v; }

template <class Vars>
class VariableTable {
 public:
  explicit VariableTable(std::vector<VariableEntry<Vars>> entries) : entries_(std::move(entries)) {
    const Vars defaults{};
    for (auto& e : entries_) {
      auto& d = e.declaration;
      // The start value where the standard allows one: required for inputs, parameters and
      // exact/approx variables, forbidden for calculated ones (section 2.2.7).
      if (!md::startForbidden(d)) d.start = std::visit([&](auto m) { return lexicalForm(defaults.*m); }, e.member);
      declarations_.push_back(d);
    }
  }

  const std::vector<md::VariableDeclaration>& declarations() const { return declarations_; }
  std::size_t size() const { return entries_.size(); }
  const Member<Vars>& member(std::size_t index) const { return entries_.at(index).member; }

 private:
  std::vector<VariableEntry<Vars>> entries_;
  std::vector<md::VariableDeclaration> declarations_;
};

}  // namespace flexarm::fmu

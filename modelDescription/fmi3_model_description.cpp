#include "modelDescription/fmi3_model_description.hpp"

#include <array>
#include <utility>

namespace flexarm::md {
namespace {

constexpr std::array<std::pair<Fmi3Type, std::string_view>, 15> kTypeNames{{
    {Fmi3Type::Float32, "Float32"},
    {Fmi3Type::Float64, "Float64"},
    {Fmi3Type::Int8, "Int8"},
    {Fmi3Type::UInt8, "UInt8"},
    {Fmi3Type::Int16, "Int16"},
    {Fmi3Type::UInt16, "UInt16"},
    {Fmi3Type::Int32, "Int32"},
    {Fmi3Type::UInt32, "UInt32"},
    {Fmi3Type::Int64, "Int64"},
    {Fmi3Type::UInt64, "UInt64"},
    {Fmi3Type::Boolean, "Boolean"},
    {Fmi3Type::String, "String"},
    {Fmi3Type::Binary, "Binary"},
    {Fmi3Type::Enumeration, "Enumeration"},
    {Fmi3Type::Clock, "Clock"},
}};

}  // namespace

std::string_view toString(Fmi3Type type) {
  for (const auto& [value, name] : kTypeNames) {
    if (value == type) return name;
  }
  return "unknown";
}

std::optional<Fmi3Type> fmi3TypeFromElement(std::string_view element) {
  for (const auto& [value, name] : kTypeNames) {
    if (name == element) return value;
  }
  return std::nullopt;
}

std::string_view toString(Fmi3Causality causality) {
  switch (causality) {
    case Fmi3Causality::Parameter:
      return "parameter";
    case Fmi3Causality::CalculatedParameter:
      return "calculatedParameter";
    case Fmi3Causality::StructuralParameter:
      return "structuralParameter";
    case Fmi3Causality::Input:
      return "input";
    case Fmi3Causality::Output:
      return "output";
    case Fmi3Causality::Local:
      return "local";
    case Fmi3Causality::Independent:
      return "independent";
  }
  return "local";
}

bool isPeriodicInputClock(const Fmi3Variable& variable) {
  const std::string& v = variable.intervalVariability;
  return variable.type == Fmi3Type::Clock && variable.causality == Fmi3Causality::Input &&
         (v == "constant" || v == "fixed" || v == "tunable");
}

bool Fmi3ModelDescription::declaresClocks() const {
  for (const Fmi3Variable& variable : modelVariables)
    if (variable.type == Fmi3Type::Clock) return true;
  return false;
}

const Fmi3Variable* Fmi3ModelDescription::findVariable(std::uint32_t valueReference) const {
  for (const Fmi3Variable& variable : modelVariables) {
    if (variable.valueReference == valueReference) return &variable;
  }
  return nullptr;
}

}  // namespace flexarm::md

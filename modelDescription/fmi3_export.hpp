#pragma once
// The FMI 3.0 co-simulation description of one of the project's FMUs (FMI 3.0.2 sections 2.4 and
// 4.4), derived from its FMI 2.0 description and variable table, so that the two versions of an
// FMU cannot disagree: the same variables, units, ranges, start values and dependencies, with
//   - every family x[1] .. x[n] of scalars that agree in type, causality, variability, initial,
//     unit, display unit, declared type and range as one array x with <Dimension start="n"/>
//     (section 2.4.7.2; the elements in row-major order, 2.2.7.1) at the place of x[1];
//   - value references unique over all types (2.4.7.4, valueReference): a Float64 keeps its FMI 2.0
//     Real value reference, Int32 and Enumeration are 1000 + the Integer one, Boolean 2000 + the
//     Boolean one, String 3000 + the String one, the k-th clock 4000 + k and the independent
//     variable `time` 0; an array takes its first element's;
//   - `time`, the one independent variable (2.4.7.4, causality: "exactly one variable of an FMU
//     must be defined as independent"; its unit is then implicitly s);
//   - the FMU's sampling as time-based periodic input clocks (2.2.8.2), intervalVariability fixed:
//     the interval is the value of a fixed parameter (the sample period), intervalDecimal its start
//     value, which fmi3SetIntervalDecimal may change in Initialization Mode;
//   - Event Mode for every FMU (hasEventMode: the standard's place for direct feedthrough at a
//     communication point, section 4; and required with clocks, 4.4);
//   - Outputs and InitialUnknowns (2.4.8) with dependencies as value references. FMI 3.0 counts
//     parameters among the knowns of Outputs at communication points (2.4.8, dependencies), where
//     FMI 2.0 does not: an output's dependencies are every variable its dependsOn names, in both
//     lists.
// Plain data without libxml2, so that an FMU binary computes its own instantiationToken; the XML is
// written by fmi3_writer.hpp.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "modelDescription/describe.hpp"
#include "modelDescription/model_description.hpp"

namespace flexarm::md {

// The FMI 3.0 variable elements the project's FMUs use.
enum class Fmi3ExportType { Float64, Int32, Enumeration, Boolean, String, Clock };
std::string_view toString(Fmi3ExportType type);  // the element name: "Float64", ...

// The first value reference of each block (see above).
inline constexpr std::uint32_t kFmi3TimeReference = 0;
inline constexpr std::uint32_t kFmi3IntegerBlock = 1000;
inline constexpr std::uint32_t kFmi3BooleanBlock = 2000;
inline constexpr std::uint32_t kFmi3StringBlock = 3000;
inline constexpr std::uint32_t kFmi3ClockBlock = 4000;

// A clock that an FMU declares: it ticks at t_start + k * interval, k = 0, 1, 2, ...
struct Fmi3ClockDeclaration {
  std::string name;              // "sampleClock"
  std::string intervalVariable;  // the fixed Real parameter that holds the interval: "samplePeriod"
  std::string description;
};

// What an FMU declares for FMI 3.0 beyond its FMI 2.0 description.
struct Fmi3ExportOptions {
  std::vector<Fmi3ClockDeclaration> clocks;
  // fmi3GetOutputDerivatives up to this order for every continuous output (Slave::outputDerivative).
  std::uint32_t maxOutputDerivativeOrder = 0;
};

struct Fmi3ExportVariable {
  std::string name;
  std::uint32_t valueReference = 0;
  std::string description;
  Fmi3ExportType type = Fmi3ExportType::Float64;
  Causality causality = Causality::Local;
  Variability variability = Variability::Continuous;
  Initial initial = Initial::Unset;  // the attribute as written; Unset: absent
  std::string declaredType;
  std::string unit;
  std::string displayUnit;
  std::optional<double> min;  // Float64
  std::optional<double> max;
  std::optional<std::int64_t> integerMin;  // Int32 and Enumeration
  std::optional<std::int64_t> integerMax;
  std::vector<std::string> start;  // the lexical form of each element's start value; empty: none
  std::optional<std::uint64_t> extent;  // an array's number of elements; nullopt: a scalar
  // The 0-based positions in the FMI 2.0 ModelVariables of the elements, in order (one for a
  // scalar); empty for `time` and for a clock.
  std::vector<std::size_t> elements;
  // A clock: the FMI 2.0 position of the parameter that holds its interval, and intervalDecimal.
  std::optional<std::size_t> intervalElement;
  std::optional<double> intervalDecimal;

  // How many values the variable holds in an fmi3Get/Set call.
  std::size_t valueCount() const { return elements.empty() ? 1 : elements.size(); }
  bool operator==(const Fmi3ExportVariable&) const = default;
};

// An Output or InitialUnknown; every dependency is of kind "dependent".
struct Fmi3ExportUnknown {
  std::uint32_t valueReference = 0;
  std::vector<std::uint32_t> dependencies;  // ascending value references

  bool operator==(const Fmi3ExportUnknown&) const = default;
};

// The CoSimulation element (section 4.4 and the common flags of 2.4.2).
struct Fmi3ExportCoSimulation {
  std::string modelIdentifier;
  bool needsExecutionTool = false;
  bool canBeInstantiatedOnlyOncePerProcess = false;
  bool canHandleVariableCommunicationStepSize = false;
  bool canGetAndSetFMUState = false;
  bool canSerializeFMUState = false;
  bool providesDirectionalDerivatives = false;
  bool providesAdjointDerivatives = false;
  std::uint32_t maxOutputDerivativeOrder = 0;
  bool hasEventMode = false;
  bool mightReturnEarlyFromDoStep = false;

  bool operator==(const Fmi3ExportCoSimulation&) const = default;
};

struct Fmi3Export {
  std::string modelName;
  std::string instantiationToken;
  std::string description;
  std::string author;
  std::string version;
  std::string copyright;
  std::string license;
  std::string generationTool;
  NamingConvention variableNamingConvention = NamingConvention::Structured;
  Fmi3ExportCoSimulation coSimulation;
  std::vector<Unit> units;
  std::vector<SimpleType> typeDefinitions;
  std::vector<LogCategory> logCategories;
  DefaultExperiment defaultExperiment;
  std::vector<Fmi3ExportVariable> variables;
  std::vector<Fmi3ExportUnknown> outputs;
  std::vector<Fmi3ExportUnknown> initialUnknowns;

  // The variable with this value reference, or nullptr.
  const Fmi3ExportVariable* find(std::uint32_t valueReference) const;
  const Fmi3ExportVariable* findByName(std::string_view name) const;
  bool operator==(const Fmi3Export&) const = default;
};

// The FMI 3.0 description of an FMU from its FMI 2.0 description (made by describe() from the same
// declarations) and what it declares for FMI 3.0. Throws flexarm::Error(InvalidArgument) naming the
// variable when a family x[1..n] has a gap or elements that cannot share one declaration, a value
// reference does not fit its block, or a clock's interval variable is not a fixed Real parameter.
Fmi3Export exportFmi3(const ModelDescription& fmi2, const std::vector<VariableDeclaration>& declarations,
                      const Fmi3ExportOptions& options);

// What the instantiationToken hashes: the FMI 2.0 description's canonical text (guid.hpp) followed by
// every FMI 3.0 field above, so that the token changes with anything either description says.
std::string fmi3CanonicalText(const ModelDescription& fmi2, const Fmi3Export& description);

}  // namespace flexarm::md

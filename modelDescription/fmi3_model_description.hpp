#pragma once
// The data model of an FMI 3.0 modelDescription.xml (FMI 3.0.2 section 2.4, and 3.4, 4.4 and 5.4
// for the interface elements), the 3.0 counterpart of model_description.hpp. The master's parser
// fills it from any tool's XML (fmi3_parser.hpp); the importer turns it into the scalar view the
// master works on (tools/importer/fmi3_scalar_view.hpp). Plain data without libxml2.
//
// Unlike FMI 2.0, variables are identified by their valueReference (ModelStructure, Dimension,
// derivative and clocks attributes all name value references), a variable may be an array whose
// extents are fixed numbers or structural parameters, and there are eleven numeric types.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "modelDescription/model_description.hpp"

namespace flexarm::md {

// Section 2.4.7.4: the element name of a variable (and of its TypeDefinition).
enum class Fmi3Type {
  Float32,
  Float64,
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Boolean,
  String,
  Binary,
  Enumeration,
  Clock
};

// "Float64", "UInt8", ...
std::string_view toString(Fmi3Type type);
// The element names; nullopt for any other name.
std::optional<Fmi3Type> fmi3TypeFromElement(std::string_view element);

// Section 2.4.7.4: causality; FMI 3.0 adds structuralParameter (a parameter that sizes arrays).
enum class Fmi3Causality {
  Parameter,
  CalculatedParameter,
  StructuralParameter,
  Input,
  Output,
  Local,
  Independent
};
std::string_view toString(Fmi3Causality causality);

// Section 2.4.7.4.1 (Dimension): one extent of an array, a fixed start or the value of a
// structural parameter (its valueReference).
struct Fmi3Dimension {
  std::optional<std::uint64_t> start;
  std::optional<std::uint32_t> valueReference;

  bool operator==(const Fmi3Dimension&) const = default;
};

// Section 2.4.7.4. One struct for every type; attributes a type does not have keep their defaults.
struct Fmi3Variable {
  std::string name;
  std::uint32_t valueReference = 0;
  std::string description;
  Fmi3Type type = Fmi3Type::Float64;
  Fmi3Causality causality = Fmi3Causality::Local;
  // Default: continuous for Float32 and Float64, discrete for every other type (2.4.7.4).
  Variability variability = Variability::Continuous;
  Initial initial = Initial::Unset;
  std::string declaredType;
  std::string quantity;
  std::string unit;
  std::string displayUnit;
  std::optional<double> min;  // numeric types, in the variable's own type converted to double
  std::optional<double> max;
  std::optional<double> nominal;
  // The start values in their lexical forms, one per array element in row-major order (an
  // attribute list for the numeric and Boolean types, <Start value=...> children for String and
  // Binary); empty when there is none.
  std::vector<std::string> start;
  std::vector<Fmi3Dimension> dimensions;  // empty for a scalar
  std::optional<std::uint32_t> derivative;  // valueReference of the variable differentiated
  bool reinit = false;
  bool intermediateUpdate = false;
  std::vector<std::uint32_t> clocks;  // valueReferences of the clocks this variable belongs to
  std::vector<std::string> aliases;   // names of <Alias> children
  // A Clock's intervalVariability (section 2.2.8.2): "constant", "fixed" or "tunable" for a
  // time-based periodic clock, "changing" or "countdown" for an aperiodic one, "triggered";
  // empty for the other types.
  std::string intervalVariability;
  std::optional<double> shiftDecimal;  // a Clock's first tick after the start time; absent: 0

  bool isArray() const { return !dimensions.empty(); }
  bool operator==(const Fmi3Variable&) const = default;
};

// Section 4.4.1: the CoSimulation element's attributes (all default false / 0 / absent).
struct Fmi3CoSimulation {
  std::string modelIdentifier;
  bool needsExecutionTool = false;
  bool canBeInstantiatedOnlyOncePerProcess = false;
  bool canGetAndSetFMUState = false;
  bool canSerializeFMUState = false;
  bool providesDirectionalDerivatives = false;
  bool providesAdjointDerivatives = false;
  bool providesPerElementDependencies = false;
  bool canHandleVariableCommunicationStepSize = false;
  std::optional<double> fixedInternalStepSize;
  std::uint32_t maxOutputDerivativeOrder = 0;
  std::uint32_t recommendedIntermediateInputSmoothness = 0;
  bool providesIntermediateUpdate = false;
  bool mightReturnEarlyFromDoStep = false;
  bool canReturnEarlyAfterIntermediateUpdate = false;
  bool hasEventMode = false;
  bool providesEvaluateDiscreteStates = false;

  bool operator==(const Fmi3CoSimulation&) const = default;
};

// Section 2.2.8.2: a time-based periodic input clock (intervalVariability constant, fixed or
// tunable), ticking at t_start + shift + k interval, the interval given by the FMU
// (fmi3GetIntervalDecimal): a fixed-step importer can activate it at its ticks. Aperiodic clocks
// (changing, countdown) and triggered ones need an importer that schedules events.
bool isPeriodicInputClock(const Fmi3Variable& variable);

// Section 2.4.8: an Output, ContinuousStateDerivative, ClockedState, InitialUnknown or
// EventIndicator. No dependencies attribute means "depends on all knowns"; an empty list none.
struct Fmi3Unknown {
  std::uint32_t valueReference = 0;
  std::optional<std::vector<std::uint32_t>> dependencies;  // valueReferences
  std::optional<std::vector<DependencyKind>> dependenciesKind;

  bool operator==(const Fmi3Unknown&) const = default;
};

struct Fmi3ModelStructure {
  std::vector<Fmi3Unknown> outputs;
  std::vector<Fmi3Unknown> continuousStateDerivatives;
  std::vector<Fmi3Unknown> clockedStates;
  std::vector<Fmi3Unknown> initialUnknowns;
  std::vector<Fmi3Unknown> eventIndicators;

  bool operator==(const Fmi3ModelStructure&) const = default;
};

// Section 2.4.1: the root element. Annotations and terminals are not kept.
struct Fmi3ModelDescription {
  std::string fmiVersion = "3.0";
  std::string modelName;
  std::string instantiationToken;
  std::string description;
  std::string author;
  std::string version;
  std::string copyright;
  std::string license;
  std::string generationTool;
  std::string generationDateAndTime;
  NamingConvention variableNamingConvention = NamingConvention::Flat;
  std::optional<ModelExchangeInterface> modelExchange;  // only its modelIdentifier is kept
  std::optional<Fmi3CoSimulation> coSimulation;
  std::optional<ModelExchangeInterface> scheduledExecution;  // likewise
  std::vector<Unit> units;
  std::vector<LogCategory> logCategories;
  DefaultExperiment defaultExperiment;
  std::vector<Fmi3Variable> modelVariables;
  Fmi3ModelStructure modelStructure;

  // The variable with this value reference, or nullptr.
  const Fmi3Variable* findVariable(std::uint32_t valueReference) const;
  bool declaresClocks() const;

  bool operator==(const Fmi3ModelDescription&) const = default;
};

}  // namespace flexarm::md

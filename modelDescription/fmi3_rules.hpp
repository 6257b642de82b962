#pragma once
// The semantic rules of FMI 3.0 (version 3.0.2 of the standard) that the XML schema cannot express,
// applied to a parsed description (fmi3_parser.hpp): the FMI 3.0 counterpart of rules.hpp, with the
// same Finding (standard "3.0", section the FMI 3.0.2 section). A finding is an Error when the
// standard's words make it a "must" of the description, a Warning when the standard allows it or no
// importer acts on it (its message says why it is only a warning), an Info otherwise.
//
// Checked, by section:
//   2.4.1    fmiVersion "3.0"; an interface element present; modelName and instantiationToken
//            not empty (warnings: the standard asks nothing of their text)
//   2.4.2    modelIdentifier a C identifier (it also names the binary, 2.5.1); canSerializeFMUState
//            requires canGetAndSetFMUState (CoSimulation only, see below)
//   2.4.3    Unit names unique, DisplayUnit names unique per Unit
//   2.4.4    min <= max, and every start value within [min, max]; a Clock's shiftDecimal >= 0
//   2.4.5    Category names unique
//   2.4.6    DefaultExperiment startTime < stopTime, tolerance > 0, stepSize > 0 (warnings)
//   2.4.7.2  Dimension: a start > 0, or a valueReference naming a UInt64 constant or structural
//            parameter whose start is > 0; a structural parameter has no Dimension
//   2.4.7.3  alias names unique among variables and aliases
//   2.4.7.4  unique names and value references; causality x variability (the table, with
//            structuralParameter); continuous only for Float32/Float64; exactly one independent
//            variable, of a float type; Clocks: causality input, output or local, variability
//            discrete, no intermediateUpdate; clocks naming existing Clocks, only on discrete or
//            tunable variables; intermediateUpdate only on continuous variables; continuous states
//            and event indicators local or output
//   2.4.7.5  initial allowed per causality x variability (the table of initial); start required
//            (initial exact or approx, parameters, structural parameters, inputs, constants) and
//            forbidden (initial calculated, independent); as many start values as elements (or
//            one) where the extents are known; unit and displayUnit declared in UnitDefinitions;
//            derivative naming an existing float variable; reinit only on a continuous state
//            (a warning without ModelExchange, where reinit is ignored)
//   2.4.7.5.1 names valid under variableNamingConvention (names.hpp)
//   2.2.8.2  Clocks scalar; output and local Clocks triggered; shiftDecimal only on periodic Clocks
//   2.4.8    Outputs: every output listed, only outputs; ContinuousStateDerivative: continuous
//            float variables with derivative; ClockedState: discrete clocked non-Clock variables;
//            EventIndicator: continuous float, local or output; InitialUnknown: exactly the
//            variables the standard lists, no duplicates; every listed and depended-on value
//            reference names a variable; dependencies on a Known (a warning); dependenciesKind
//            only with dependencies and of the same length, and no fixed/tunable/discrete in
//            InitialUnknown
//   4.4      canReturnEarlyAfterIntermediateUpdate requires providesIntermediateUpdate; Clocks
//            require hasEventMode; fixedInternalStepSize > 0 (a warning: the standard states no bound)
//
// Not checked, because Fmi3ModelDescription does not keep what they need:
//   - TypeDefinitions (not kept): declaredType existing and of the variable's type, Enumeration
//     items, type names distinct from variable names, and the unit, displayUnit, min and max a
//     variable inherits from its declared type (a displayUnit with no unit of its own is not
//     reported when the variable has a declaredType, for the type may give the unit);
//   - the capability flags of ModelExchange and ScheduledExecution (only their modelIdentifier is
//     kept), so canSerializeFMUState => canGetAndSetFMUState is checked for CoSimulation only;
//   - previous, canHandleMultipleSetPerTimeInstant, a Clock's intervalDecimal, intervalCounter,
//     resolution, priority, supportsFraction and canBeDeactivated, Alias displayUnit, Terminals
//     and Annotations; so ClockedState's "must have previous" and intervalDecimal's "required for
//     constant, fixed and tunable Clocks" are not checked;
//   - whether an attribute was absent or given with its default (the parser applies 2.4.7.4's
//     defaults, fixed for the parameters): reinit, intermediateUpdate "false" and absent look
//     the same.
#include <vector>

#include "modelDescription/fmi3_model_description.hpp"
#include "modelDescription/rules.hpp"

namespace flexarm::md {

// Every finding, in a stable order (description, interfaces, units, default experiment, variables,
// structure); each has standard "3.0".
std::vector<Finding> checkFmi3Rules(const Fmi3ModelDescription& description);

}  // namespace flexarm::md

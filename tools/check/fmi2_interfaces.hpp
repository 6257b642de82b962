#pragma once
// The two interfaces of FMI 2.0 as the checker sees a binary: the functions each must export
// (section 2.3: "it is required that all functions specified for Model Exchange and/or
// Co-Simulation are present, even if they are only needed for capabilities that the FMU does not
// support"), and the Model Exchange functions of section 3.2, which the importer's Fmi2Functions
// (a co-simulation master's) does not hold.
//   common          section 2.1: every FMU exports them
//   co-simulation   section 4.2 (tools/importer/fmi2_functions.hpp lists common + these)
//   Model Exchange  section 3.2
#include <string>
#include <vector>

#include "fmi2/fmi2FunctionTypes.h"
#include "modelDescription/model_description.hpp"
#include "tools/importer/fmi2_functions.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {

enum class Fmi2Interface { CoSimulation, ModelExchange };

// "co-simulation" / "Model Exchange"
const char* toString(Fmi2Interface interface);
// fmi2CoSimulation / fmi2ModelExchange
fmi2Type fmuTypeOf(Fmi2Interface interface);

struct Fmi2ModelExchangeFunctions {
  fmi2EnterEventModeTYPE* enterEventMode = nullptr;
  fmi2NewDiscreteStatesTYPE* newDiscreteStates = nullptr;
  fmi2EnterContinuousTimeModeTYPE* enterContinuousTimeMode = nullptr;
  fmi2CompletedIntegratorStepTYPE* completedIntegratorStep = nullptr;
  fmi2SetTimeTYPE* setTime = nullptr;
  fmi2SetContinuousStatesTYPE* setContinuousStates = nullptr;
  fmi2GetDerivativesTYPE* getDerivatives = nullptr;
  fmi2GetEventIndicatorsTYPE* getEventIndicators = nullptr;
  fmi2GetContinuousStatesTYPE* getContinuousStates = nullptr;
  fmi2GetNominalsOfContinuousStatesTYPE* getNominalsOfContinuousStates = nullptr;
};

// The names of the functions an FMU of this interface must export that the library does not.
std::vector<std::string> missingFunctions(const importer::SharedLibrary& library, Fmi2Interface interface);

// The common functions (section 2.1) in an Fmi2Functions whose co-simulation members stay null,
// so that the variable access of fmu_session.hpp serves a Model Exchange FMU too. Throws
// flexarm::Error(Unsupported) naming what is missing.
importer::Fmi2Functions resolveCommonFunctions(const importer::SharedLibrary& library);
Fmi2ModelExchangeFunctions resolveModelExchangeFunctions(const importer::SharedLibrary& library);

// The interfaces the description declares, co-simulation first, with their modelIdentifier.
struct DeclaredInterface {
  Fmi2Interface interface;
  std::string modelIdentifier;
};
std::vector<DeclaredInterface> declaredInterfaces(const md::ModelDescription& description);

}  // namespace flexarm::check

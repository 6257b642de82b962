#pragma once
// The (exported name, member) pairs of Fmi2Functions: the one list the importer resolves and the
// checker resolves, lists and counts, so that a function cannot be added to one and forgotten in
// another. The common functions of FMI 2.0 section 2.1, then the co-simulation ones of 4.2.
#include "tools/importer/fmi2_functions.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::importer {

template <typename Visitor>
void forEachCommonFmi2Function(Fmi2Functions& f, Visitor&& visit) {
  visit("fmi2GetTypesPlatform", f.getTypesPlatform);
  visit("fmi2GetVersion", f.getVersion);
  visit("fmi2SetDebugLogging", f.setDebugLogging);
  visit("fmi2Instantiate", f.instantiate);
  visit("fmi2FreeInstance", f.freeInstance);
  visit("fmi2SetupExperiment", f.setupExperiment);
  visit("fmi2EnterInitializationMode", f.enterInitializationMode);
  visit("fmi2ExitInitializationMode", f.exitInitializationMode);
  visit("fmi2Terminate", f.terminate);
  visit("fmi2Reset", f.reset);
  visit("fmi2GetReal", f.getReal);
  visit("fmi2GetInteger", f.getInteger);
  visit("fmi2GetBoolean", f.getBoolean);
  visit("fmi2GetString", f.getString);
  visit("fmi2SetReal", f.setReal);
  visit("fmi2SetInteger", f.setInteger);
  visit("fmi2SetBoolean", f.setBoolean);
  visit("fmi2SetString", f.setString);
  visit("fmi2GetFMUstate", f.getFMUstate);
  visit("fmi2SetFMUstate", f.setFMUstate);
  visit("fmi2FreeFMUstate", f.freeFMUstate);
  visit("fmi2SerializedFMUstateSize", f.serializedFMUstateSize);
  visit("fmi2SerializeFMUstate", f.serializeFMUstate);
  visit("fmi2DeSerializeFMUstate", f.deSerializeFMUstate);
  visit("fmi2GetDirectionalDerivative", f.getDirectionalDerivative);
}

template <typename Visitor>
void forEachFmi2Function(Fmi2Functions& f, Visitor&& visit) {
  forEachCommonFmi2Function(f, visit);
  visit("fmi2SetRealInputDerivatives", f.setRealInputDerivatives);
  visit("fmi2GetRealOutputDerivatives", f.getRealOutputDerivatives);
  visit("fmi2DoStep", f.doStep);
  visit("fmi2CancelStep", f.cancelStep);
  visit("fmi2GetStatus", f.getStatus);
  visit("fmi2GetRealStatus", f.getRealStatus);
  visit("fmi2GetIntegerStatus", f.getIntegerStatus);
  visit("fmi2GetBooleanStatus", f.getBooleanStatus);
  visit("fmi2GetStringStatus", f.getStringStatus);
}

}  // namespace flexarm::importer

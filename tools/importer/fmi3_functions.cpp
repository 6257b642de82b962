#include "tools/importer/fmi3_functions.hpp"

#include <type_traits>

#include "common/error.hpp"

namespace flexarm::importer {
namespace {

// The single list of (exported name, member) pairs, as in fmi2_functions.cpp.
template <typename Visitor>
void forEachFunction(Fmi3Functions& f, Visitor&& visit) {
  visit("fmi3GetVersion", f.getVersion);
  visit("fmi3SetDebugLogging", f.setDebugLogging);
  visit("fmi3InstantiateCoSimulation", f.instantiateCoSimulation);
  visit("fmi3FreeInstance", f.freeInstance);
  visit("fmi3EnterInitializationMode", f.enterInitializationMode);
  visit("fmi3ExitInitializationMode", f.exitInitializationMode);
  visit("fmi3EnterEventMode", f.enterEventMode);
  visit("fmi3Terminate", f.terminate);
  visit("fmi3Reset", f.reset);
  visit("fmi3GetFloat32", f.getFloat32);
  visit("fmi3GetFloat64", f.getFloat64);
  visit("fmi3GetInt8", f.getInt8);
  visit("fmi3GetUInt8", f.getUInt8);
  visit("fmi3GetInt16", f.getInt16);
  visit("fmi3GetUInt16", f.getUInt16);
  visit("fmi3GetInt32", f.getInt32);
  visit("fmi3GetUInt32", f.getUInt32);
  visit("fmi3GetInt64", f.getInt64);
  visit("fmi3GetUInt64", f.getUInt64);
  visit("fmi3GetBoolean", f.getBoolean);
  visit("fmi3GetString", f.getString);
  visit("fmi3SetFloat32", f.setFloat32);
  visit("fmi3SetFloat64", f.setFloat64);
  visit("fmi3SetInt8", f.setInt8);
  visit("fmi3SetUInt8", f.setUInt8);
  visit("fmi3SetInt16", f.setInt16);
  visit("fmi3SetUInt16", f.setUInt16);
  visit("fmi3SetInt32", f.setInt32);
  visit("fmi3SetUInt32", f.setUInt32);
  visit("fmi3SetInt64", f.setInt64);
  visit("fmi3SetUInt64", f.setUInt64);
  visit("fmi3SetBoolean", f.setBoolean);
  visit("fmi3SetString", f.setString);
  visit("fmi3GetFMUState", f.getFMUState);
  visit("fmi3SetFMUState", f.setFMUState);
  visit("fmi3FreeFMUState", f.freeFMUState);
  visit("fmi3SerializedFMUStateSize", f.serializedFMUStateSize);
  visit("fmi3SerializeFMUState", f.serializeFMUState);
  visit("fmi3DeserializeFMUState", f.deserializeFMUState);
  visit("fmi3UpdateDiscreteStates", f.updateDiscreteStates);
  visit("fmi3SetClock", f.setClock);
  visit("fmi3GetIntervalDecimal", f.getIntervalDecimal);
  visit("fmi3EnterStepMode", f.enterStepMode);
  visit("fmi3DoStep", f.doStep);
}

}  // namespace

const std::vector<std::string>& requiredFmi3FunctionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    Fmi3Functions unused;
    forEachFunction(unused, [&](const char* name, auto&) { list.emplace_back(name); });
    return list;
  }();
  return names;
}

Fmi3Functions resolveFmi3Functions(const SharedLibrary& library) {
  Fmi3Functions functions;
  std::string missing;
  forEachFunction(functions, [&](const char* name, auto& slot) {
    if (!resolveSymbol(library, name, slot)) missing += (missing.empty() ? "" : ", ") + std::string(name);
  });
  if (!missing.empty()) {
    throw Error(ErrorCode::Unsupported,
                "FMU binary '" + library.path().string() + "' does not export " + missing +
                    "; a co-simulation FMU must export every common and co-simulation function "
                    "(FMI 3.0 sections 2.2, 2.3 and 4.2)");
  }
  return functions;
}

}  // namespace flexarm::importer

#pragma once
// The project FMUs' definitions and the instance preparations shared by the FMU-state fuzz target
// and the program that writes its seed corpus.
#include <memory>
#include <string>
#include <vector>

#include "fmu/bang_bang/bang_bang_slave.hpp"
#include "fmu/computed_torque/computed_torque_slave.hpp"
#include "fmu/instance.hpp"
#include "fmu/lqr/lqr_slave.hpp"
#include "fmu/plant/plant_slave.hpp"
#include "fmu/rig_adapter/rig_adapter_slave.hpp"
#include "fmu/two_link_computed_torque/two_link_computed_torque_slave.hpp"
#include "fmu/two_link_lqr/two_link_lqr_slave.hpp"
#include "fmu/two_link_plant/two_link_plant_slave.hpp"
#include "fuzz_target.hpp"

namespace flexarm::fuzz::state {

using fmu::FmuDefinition;
using fmu::Instance;

// Every project FMU; an input's first byte b picks FMU b % kFmus.
inline constexpr int kFmus = 8;
inline constexpr int kPreparations = 5;
inline const char* const kPreparationNames[kPreparations] = {"instantiated", "initialization_mode", "initialized",
                                                            "stepped", "terminated"};

inline const FmuDefinition& definition(int index) {
  switch (index) {
    case 0: return fmu::flexibleArmFmu();
    case 1: return fmu::bangBangTorqueFmu();
    case 2: return fmu::rigAdapterFmu();
    case 3: return fmu::lqrControllerFmu();
    case 4: return fmu::computedTorqueControllerFmu();
    case 5: return fmu::twoLinkArmFmu();
    case 6: return fmu::twoLinkComputedTorqueFmu();
    default: return fmu::twoLinkLqrFmu();
  }
}

inline void checkingLogger(fmi2ComponentEnvironment, fmi2String instanceName, fmi2Status status, fmi2String category,
                           fmi2String message, ...) {
  require(instanceName != nullptr && category != nullptr && message != nullptr, "log arguments are never NULL");
  require(status >= fmi2OK && status <= fmi2Pending, "log status is valid");
}

struct InstanceDeleter {
  void operator()(Instance* i) const {
    if (i != nullptr && i->mayBeFreed()) delete i;
  }
};
using InstancePtr = std::unique_ptr<Instance, InstanceDeleter>;

inline InstancePtr instantiate(const FmuDefinition& d) {
  static fmi2CallbackFunctions callbacks{checkingLogger, nullptr, nullptr, nullptr, nullptr};
  Instance* i = Instance::instantiate(d, "fuzz", fmi2CoSimulation, d.guid().c_str(), "", &callbacks, fmi2False);
  require(i != nullptr, "the FMU instantiates with its own GUID");
  return InstancePtr(i);
}

// Takes a fresh instance to preparation p: 0 instantiated, 1 initialisation mode, 2 initialised,
// 3 three steps of 1 ms, 4 terminated.
inline void prepare(Instance& i, int p) {
  if (p == 0) return;
  require(i.setupExperiment(fmi2False, 0.0, 0.0, fmi2True, 10.0) == fmi2OK, "setup of a fresh instance");
  require(i.enterInitializationMode() == fmi2OK, "enter initialisation");
  if (p == 1) return;
  require(i.exitInitializationMode() == fmi2OK, "exit initialisation with the start values");
  if (p == 2) return;
  for (int k = 0; k < 3; ++k) require(i.doStep(k * 1e-3, 1e-3, fmi2True) == fmi2OK, "a step of 1 ms");
  if (p == 3) return;
  require(i.terminate() == fmi2OK, "terminate");
}

inline std::vector<std::uint8_t> serialized(Instance& i, fmi2FMUstate s) {
  std::size_t size = 0;
  require(i.serializedFmuStateSize(s, &size) == fmi2OK, "size of an own state");
  std::vector<std::uint8_t> bytes(size);
  require(i.serializeFmuState(s, reinterpret_cast<fmi2Byte*>(bytes.data()), size) == fmi2OK, "serialize an own state");
  return bytes;
}

}  // namespace flexarm::fuzz::state

// Fuzz target: FMU-state deserialisation and restore (fmu/state_archive + fmu::Instance, the code
// behind fmi2DeSerializeFMUstate and fmi2SetFMUstate) of every project FMU, linked directly so
// that libFuzzer's coverage reaches the slaves' restoreState.
//
// Input: byte 0 picks the FMU (b % kFmus, fmu_state_support.hpp) and whether the rest is a payload
// that the target frames itself with the FMU's GUID and a valid checksum (b / kFmus even: the
// fuzzer then explores the restore code, not the checksum) or raw bytes handed to
// fmi2DeSerializeFMUstate as they are;
// byte 1 picks the instance's state before the restore (instantiated, initialisation mode,
// initialised, stepped, terminated); the rest is the state.
//
// Properties: every call returns a valid status; a refused state changes nothing (the instance,
// when it can still save its state, saves the same bytes as before) and leaves it able to
// restore its own earlier state; an accepted state is a fixed point (saving it, restoring that and
// saving again gives the same bytes), can be stepped from its time (any status, no crash, no
// hang) and all its variables can be read.
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fmu/state_archive.hpp"
#include "fmu_state_support.hpp"
#include "fuzz_target.hpp"

namespace {

using flexarm::fmu::Instance;
using flexarm::fuzz::require;
using namespace flexarm::fuzz::state;

bool valid(fmi2Status status) { return status >= fmi2OK && status <= fmi2Pending; }

// One prepared instance per FMU and preparation, kept across inputs (preparing the controllers
// means designing them), with the state it had when prepared.
struct Prepared {
  InstancePtr instance;
  fmi2FMUstate state = nullptr;
  std::vector<std::uint8_t> restoredBytes;  // what the instance saves right after restoring `state`
};

Prepared& prepared(int fmu, int preparation) {
  static Prepared cache[kFmus][kPreparations];
  Prepared& p = cache[fmu][preparation];
  if (!p.instance) {
    p.instance = instantiate(definition(fmu));
    prepare(*p.instance, preparation);
    require(p.instance->getFmuState(&p.state) == fmi2OK, "save the prepared state");
    require(p.instance->setFmuState(p.state) == fmi2OK, "the prepared state restores");
    fmi2FMUstate again = nullptr;
    require(p.instance->getFmuState(&again) == fmi2OK, "save the restored prepared state");
    p.restoredBytes = serialized(*p.instance, again);
    require(p.instance->freeFmuState(&again) == fmi2OK, "free a saved state");
  }
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const int fmu = data[0] % kFmus;
  const bool frame = (data[0] / kFmus) % 2 == 0;
  const int preparation = data[1] % kPreparations;
  Prepared& p = prepared(fmu, preparation);
  Instance& i = *p.instance;
  require(i.setFmuState(p.state) == fmi2OK, "the prepared state restores");

  const std::vector<std::uint8_t> rest(data + 2, data + size);
  const std::vector<std::uint8_t> bytes = frame ? flexarm::fmu::frameState(definition(fmu).guid(), rest) : rest;
  fmi2FMUstate state = nullptr;
  const fmi2Status read = i.deserializeFmuState(reinterpret_cast<const fmi2Byte*>(bytes.data()), bytes.size(), &state);
  require(valid(read), "fmi2DeSerializeFMUstate returns a status");
  if (read != fmi2OK) {
    require(state == nullptr, "a refused state gives no handle");
    return 0;
  }
  const fmi2Status set = i.setFmuState(state);
  require(valid(set), "fmi2SetFMUstate returns a status");
  if (set != fmi2OK) {
    fmi2FMUstate now = nullptr;
    if (i.getFmuState(&now) == fmi2OK) {  // refused (an error state cannot save)
      require(serialized(i, now) == p.restoredBytes, "a refused state changes nothing");
      require(i.freeFmuState(&now) == fmi2OK, "free a saved state");
    }
    require(i.freeFmuState(&state) == fmi2OK, "free a refused state");
    require(i.setFmuState(p.state) == fmi2OK, "after a refused state the instance restores its own");
    return 0;
  }
  // A fixed point: save, restore that, save again.
  fmi2FMUstate first = nullptr, second = nullptr;
  if (i.getFmuState(&first) == fmi2OK) {
    const std::vector<std::uint8_t> a = serialized(i, first);
    require(i.setFmuState(first) == fmi2OK, "a state saved after a restore restores");
    require(i.getFmuState(&second) == fmi2OK, "a restored state can be saved");
    require(serialized(i, second) == a, "saving, restoring and saving again gives the same bytes");
    require(i.freeFmuState(&first) == fmi2OK && i.freeFmuState(&second) == fmi2OK, "free own states");
  }
  // Read every variable and step from the restored time.
  const auto& declarations = definition(fmu).declarations();
  for (const auto& d : declarations) {
    const fmi2ValueReference vr = d.valueReference;
    fmi2Status s = fmi2OK;
    switch (d.type) {
      case flexarm::md::VariableType::Real: {
        fmi2Real v;
        s = i.getReal(&vr, 1, &v);
        break;
      }
      case flexarm::md::VariableType::Integer:
      case flexarm::md::VariableType::Enumeration: {
        fmi2Integer v;
        s = i.getInteger(&vr, 1, &v);
        break;
      }
      case flexarm::md::VariableType::Boolean: {
        fmi2Boolean v;
        s = i.getBoolean(&vr, 1, &v);
        break;
      }
      case flexarm::md::VariableType::String: {
        fmi2String v = nullptr;
        s = i.getString(&vr, 1, &v);
        require(s != fmi2OK || v != nullptr, "a string read with fmi2OK is not NULL");
        break;
      }
    }
    require(valid(s), "reading a restored variable returns a status");
  }
  fmi2Real t = 0.0;
  if (i.getRealStatus(fmi2LastSuccessfulTime, &t) == fmi2OK) {
    require(valid(i.doStep(t, 1e-3, fmi2False)), "a step from a restored state returns a status");
    require(valid(i.doStep(t + 1e-3, 0.25, fmi2False)), "a longer step returns a status");
  }
  require(i.freeFmuState(&state) == fmi2OK, "free the read state");
  return 0;
}

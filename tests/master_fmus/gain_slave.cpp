// TestGain: y = k u + offset, with direct feedthrough from u; no state.
#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"

namespace flexarm::fmu {
namespace {

struct GainVariables {
  double k = 1.0;
  double offset = 0.0;
  double u = 0.0;
  double y = 0.0;
};
using V = GainVariables;

const VariableTable<V>& gainTable() {
  static const VariableTable<V> table({
      variable("k", 1, &V::k).tunableParameter().describe("Gain"),
      variable("offset", 2, &V::offset).parameter().describe("Added to k u"),
      variable("u", 3, &V::u).input().describe("Input"),
      variable("y", 4, &V::y).output().dependsOn({"u", "k", "offset"}).describe("k u + offset"),
  });
  return table;
}

class GainSlave final : public SlaveWithVariables<V> {
 public:
  GainSlave() : SlaveWithVariables(gainTable()) {}
  void exitInitialization() override { updateOutputs(); }
  void doStep(double, double) override { updateOutputs(); }
  void updateOutputs() override { vars_.y = vars_.k * vars_.u + vars_.offset; }
  void reset() override { vars_ = V{}; }
  void saveState(StateWriter&) const override {}
  void restoreState(StateReader&) override {}
  bool initialized() const override { return true; }  // stateless: y = k u
};

}  // namespace

const FmuDefinition& testGainFmu() {
  static const FmuDefinition definition(
      projectModelInfo("TestGain", "flexarm.test.Gain", "y = k u + offset (test FMU)",
                       gainTable().declarations()),
      gainTable().declarations(), [](const SlaveContext&) { return std::make_unique<GainSlave>(); },
      "<p>y = k u + offset, direct feedthrough.</p>");
  return definition;
}

}  // namespace flexarm::fmu

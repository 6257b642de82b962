// TestIntegrator: x' = u, y = x, x(t0) = x0. The input is held over a step, so the step is exact:
// x(t + h) = x(t) + h u. y depends on the state only (no direct feedthrough).
#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"

namespace flexarm::fmu {
namespace {

struct IntegratorVariables {
  double x0 = 0.0;
  double u = 0.0;
  double y = 0.0;
};
using V = IntegratorVariables;

const VariableTable<V>& integratorTable() {
  static const VariableTable<V> table({
      variable("x0", 1, &V::x0).parameter().describe("Initial state"),
      variable("u", 2, &V::u).input().describe("Derivative of the state, held over each step"),
      variable("y", 3, &V::y).output().dependsOn({}).describe("The state x"),
  });
  return table;
}

class IntegratorSlave final : public SlaveWithVariables<V> {
 public:
  IntegratorSlave() : SlaveWithVariables(integratorTable()) {}
  void exitInitialization() override {
    x_ = vars_.x0;
    initialized_ = true;
    updateOutputs();
  }
  void doStep(double, double stepSize) override {
    x_ += stepSize * vars_.u;
    updateOutputs();
  }
  void updateOutputs() override { vars_.y = initialized_ ? x_ : vars_.x0; }
  void reset() override {
    vars_ = V{};
    x_ = 0.0;
    initialized_ = false;
  }
  void saveState(StateWriter& writer) const override {
    writer.f64(x_);
    writer.f64(initialized_ ? 1.0 : 0.0);
  }
  void restoreState(StateReader& reader) override {
    const double x = reader.f64();
    const double initialized = reader.f64();
    x_ = x;
    initialized_ = initialized != 0.0;
  }
  bool initialized() const override { return initialized_; }

 private:
  double x_ = 0.0;
  bool initialized_ = false;
};

}  // namespace

const FmuDefinition& testIntegratorFmu() {
  static const FmuDefinition definition(
      projectModelInfo("TestIntegrator", "flexarm.test.Integrator", "x' = u, y = x (test FMU)",
                       integratorTable().declarations()),
      integratorTable().declarations(),
      [](const SlaveContext&) { return std::make_unique<IntegratorSlave>(); },
      "<p>x' = u, y = x; exact over a step with u held: x += h u.</p>");
  return definition;
}

}  // namespace flexarm::fmu

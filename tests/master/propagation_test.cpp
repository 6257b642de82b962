// Propagation at one communication point, driven directly on instances of the test FMUs in
// Initialization Mode. Gains: y = k u + offset; source: y = offset + slope t.
#include "tools/master/propagation.hpp"

#include <gtest/gtest.h>

#include "master_test_support.hpp"
#include "common/error.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::master {
namespace {

using testing::masterTestFmu;
using testing::SsdBuilder;

class PropagationTest : public ::testing::Test {
 protected:
  // Loads the system and brings one instance per component into Initialization Mode with the
  // .ssd's parameter values set.
  void start(const SsdBuilder& ssd) {
    system_ = std::make_unique<LoadedSystem>(loadSystem(ssd.writeTo(folder_.path() / "s.ssd")));
    graph_ = std::make_unique<PortGraph>(*system_);
    for (const SystemComponent& c : system_->components) {
      instances_.push_back(importer::FmuInstance(c.package->instantiate(c.name, false, testing::silentLog())));
      instances_.back().setupExperiment(std::nullopt, 0.0, std::nullopt);
      instances_.back().enterInitializationMode();
      for (const auto& [index, value] : c.bindings) {
        writeValue(instances_.back(), c.description().variableAt(index), value);
      }
    }
  }
  double value(const std::string& name) {
    const VariableRef ref = system_->resolve(name);
    return std::get<double>(readValue(instances_[ref.component], system_->variable(ref)));
  }
  std::vector<bool> allDue() const { return std::vector<bool>(system_->components.size(), true); }

  importer::TemporaryFolder folder_{"flexarm-master-test-"};
  std::unique_ptr<LoadedSystem> system_;
  std::unique_ptr<PortGraph> graph_;
  std::vector<importer::FmuInstance> instances_;
};

SsdBuilder chain() {
  return SsdBuilder()
      .component("i", masterTestFmu("TestIntegrator"))
      .component("g", masterTestFmu("TestGain"))
      .real("k", 3)
      .component("src", masterTestFmu("TestSource"))
      .real("offset", 2)
      .connect("g.y", "i.u")
      .connect("src.y", "g.u");
}

// Two gains in a loop: a.y = k1 a.u + c1, b.y = k2 b.u, a.u = b.y, b.u = a.y.
// Fixed point: a.u = k2 (k1 a.u + c1), so a.u = k2 c1 / (1 - k1 k2) and b.u = c1 / (1 - k1 k2).
SsdBuilder loopOfTwoGains(double k1, double c1, double k2) {
  return SsdBuilder()
      .component("a", masterTestFmu("TestGain"))
      .real("k", k1)
      .real("offset", c1)
      .component("b", masterTestFmu("TestGain"))
      .real("k", k2)
      .connect("a.y", "b.u")
      .connect("b.y", "a.u");
}

TEST_F(PropagationTest, AChainPropagatesInDependencyOrderWhateverTheFileOrder) {
  start(chain());
  Propagator propagator(*system_, *graph_);
  propagator.propagate(instances_, allDue(), 0.0);
  EXPECT_EQ(value("g.u"), 2.0);  // src.y = offset
  EXPECT_EQ(value("i.u"), 6.0);  // g.y = 3 * 2, read after g.u was set
}

TEST_F(PropagationTest, InputsOfAComponentThatIsNotDueHoldTheirValues) {
  start(chain());
  Propagator propagator(*system_, *graph_);
  std::vector<bool> due = allDue();
  due[1] = false;  // g holds its input (start value 0): g.y = 0
  propagator.propagate(instances_, due, 0.0);
  EXPECT_EQ(value("g.u"), 0.0);
  EXPECT_EQ(value("i.u"), 0.0);
}

TEST_F(PropagationTest, AnAlgebraicLoopWithLoopGainBelowOneIsSolvedToItsFixedPoint) {
  // k1 = 1/2, c1 = 1, k2 = -1/2: 1 - k1 k2 = 5/4, so a.u = -0.4 and b.u = 0.8.
  start(loopOfTwoGains(0.5, 1.0, -0.5));
  Propagator propagator(*system_, *graph_);
  propagator.propagate(instances_, allDue(), 0.0);
  EXPECT_NEAR(value("a.u"), -0.4, 1e-10 * 0.8);
  EXPECT_NEAR(value("b.u"), 0.8, 1e-10 * 0.8);
  EXPECT_NEAR(value("b.y"), -0.4, 1e-10 * 0.8);
  EXPECT_EQ(propagator.statistics().solves, 1u);
  EXPECT_LE(propagator.statistics().largestResidual, 1e-10);
  // The error halves every iteration (|k1 k2|^(1/2) per evaluation of both gains): about 35.
  EXPECT_GT(propagator.statistics().mostIterations, 20);
  EXPECT_LE(propagator.statistics().mostIterations, 40);
}

TEST_F(PropagationTest, ASolvedLoopStartsFromItsLastSolutionAndConvergesAtOnce) {
  start(loopOfTwoGains(0.5, 1.0, -0.5));
  Propagator propagator(*system_, *graph_);
  propagator.propagate(instances_, allDue(), 0.0);
  EXPECT_GT(propagator.statistics().lastIterations, 1);
  propagator.propagate(instances_, allDue(), 0.0);
  EXPECT_EQ(propagator.statistics().solves, 2u);
  // The stored solution u* = G(u_n) already meets the tolerance: G halves its distance to the
  // fixed point, so |G(u*) - u*| <= |u* - u_n| / 2.
  EXPECT_EQ(propagator.statistics().lastIterations, 1);
}

TEST_F(PropagationTest, ALoopWithLoopGainAboveOneIsReportedWithItsPortsTimeAndResidual) {
  start(loopOfTwoGains(2.0, 1.0, -2.0));
  Propagator propagator(*system_, *graph_);
  try {
    propagator.propagate(instances_, allDue(), 0.25);
    FAIL() << "a diverging loop was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::NotConverged);
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("algebraic loop a.y -> b.u -> b.y -> a.u at t = 0.25 s did not "
                            "converge in 100 fixed-point iterations: relative residual ",
                            0),
              0u)
        << message;
    EXPECT_NE(message.find("> tolerance 1e-10"), std::string::npos) << message;
  }
}

TEST_F(PropagationTest, RefreshingInputsReadsTheFeedingOutputsAsTheyAreNow) {
  start(SsdBuilder()
            .component("src", masterTestFmu("TestSource"))
            .real("slope", 1)
            .component("g", masterTestFmu("TestGain"))
            .connect("src.y", "g.u"));
  Propagator propagator(*system_, *graph_);
  propagator.propagate(instances_, allDue(), 0.0);
  for (importer::FmuInstance& instance : instances_) instance.exitInitializationMode();
  ASSERT_EQ(instances_[0].doStep(0.0, 0.5), importer::StepResult::Completed);  // src.y = 0.5 now
  EXPECT_EQ(value("g.u"), 0.0);
  propagator.refreshInputs(instances_, 1);
  EXPECT_EQ(value("g.u"), 0.5);
}

}  // namespace
}  // namespace flexarm::master

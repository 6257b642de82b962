// The FMI 3.0 version of every project FMU computes the FMI 2.0 version's results, bit for bit.
// Each packaged FMU is driven through both C ABIs (two binaries, dlopened from their .fmu files)
// with the inputs of its own cross-check set, and after every step every variable of the FMI 3.0
// FMU (each array element by its name, "torque[2]") must hold the bits of the FMI 2.0 scalar of
// that name. The FMI 3.0 FMU is driven three ways, all of which must agree, also in the final
// FMU state byte for byte:
//   - set the inputs of t_k, step, read after the step (FMPy and fmusim);
//   - read every variable, set the inputs, step (a read before the step, in the order section 4.2.1
//     allows in Step Mode: no fmi3Get after an fmi3Set before the step);
//   - set the inputs, read every variable, step (the FMI 2.0 master's order: the FMU answers it
//     with the outputs that follow the inputs, as its FMI 2.0 version does).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>

#include "cross_check_experiment.hpp"
#include "fmi3_test_support.hpp"
#include "fmu_test_support.hpp"

namespace flexarm::test {
namespace {

using Bits = std::map<std::string, std::uint64_t>;

// FMI 2.0: every Real, Integer and Boolean variable by name.
Bits readAllFmi2(const importer::Fmi2Functions& f, fmi2Component c, const md::ModelDescription& d) {
  Bits bits;
  for (const md::ScalarVariable& v : d.modelVariables) {
    const fmi2ValueReference ref = v.valueReference;
    switch (md::valueReferenceSpace(v.type)) {
      case md::VariableType::Real: {
        double x = 0;
        EXPECT_EQ(f.getReal(c, &ref, 1, &x), fmi2OK) << v.name;
        bits[v.name] = std::bit_cast<std::uint64_t>(x);
        break;
      }
      case md::VariableType::Integer: {
        fmi2Integer x = 0;
        EXPECT_EQ(f.getInteger(c, &ref, 1, &x), fmi2OK) << v.name;
        bits[v.name] = static_cast<std::uint64_t>(static_cast<std::int64_t>(x));
        break;
      }
      case md::VariableType::Boolean: {
        fmi2Boolean x = 0;
        EXPECT_EQ(f.getBoolean(c, &ref, 1, &x), fmi2OK) << v.name;
        bits[v.name] = x != fmi2False ? 1u : 0u;
        break;
      }
      default: break;
    }
  }
  return bits;
}

std::vector<Bits> driveFmi2(const importer::FmuPackage& package, const Experiment& e) {
  std::vector<Bits> afterStep;
  RawInstance raw(package, "fmi2");
  const auto& f = raw.f();
  fmi2Component c = raw.c();
  EXPECT_NE(c, nullptr);
  if (c == nullptr) return afterStep;
  auto setInputs = [&](double t) {
    for (std::size_t i = 0; i < e.inputs.size(); ++i) {
      const fmi2ValueReference ref = e.inputs[i]->valueReference;
      const double value = e.signals.value(i, t);
      EXPECT_EQ(f.setReal(c, &ref, 1, &value), fmi2OK);
    }
  };
  EXPECT_EQ(f.setupExperiment(c, fmi2False, 0.0, e.options.startTime, fmi2True, e.options.stopTime), fmi2OK);
  EXPECT_EQ(f.enterInitializationMode(c), fmi2OK);
  setInputs(e.options.startTime);
  EXPECT_EQ(f.exitInitializationMode(c), fmi2OK);
  for (long k = 0; k < e.steps; ++k) {
    setInputs(e.time(k));
    EXPECT_EQ(f.doStep(c, e.time(k), e.time(k + 1) - e.time(k), fmi2True), fmi2OK) << "step " << k;
    afterStep.push_back(readAllFmi2(f, c, package.description()));
  }
  return afterStep;
}

// The FMI 3.0 inputs the cross-check columns set: each array variable whole, its elements without
// a column at their start values.
struct Fmi3Input {
  fmi3ValueReference valueReference = 0;
  std::vector<double> values;          // the start values, overwritten per point
  std::vector<std::pair<std::size_t, std::size_t>> columns;  // (element, signal column)
};

std::vector<Fmi3Input> fmi3Inputs(const Fmi3DescriptionInfo& d, const Experiment& e) {
  std::vector<Fmi3Input> inputs;
  for (std::size_t column = 0; column < e.inputs.size(); ++column) {
    const std::string& name = e.inputs[column]->name;
    bool found = false;
    for (const Fmi3VariableInfo& v : d.variables)
      for (std::size_t k = 0; k < v.count() && !found; ++k) {
        if (v.elementName(k) != name) continue;
        found = true;
        if (v.element != "Float64") throw std::runtime_error(name + ": the project's inputs are Float64");
        auto it = std::find_if(inputs.begin(), inputs.end(), [&](const Fmi3Input& in) { return in.valueReference == v.valueReference; });
        if (it == inputs.end()) {
          Fmi3Input in;
          in.valueReference = v.valueReference;
          for (const auto& s : v.start) in.values.push_back(std::stod(s));
          in.values.resize(v.count(), 0.0);
          inputs.push_back(in);
          it = inputs.end() - 1;
        }
        it->columns.emplace_back(k, column);
      }
    if (!found) throw std::runtime_error("no FMI 3.0 element named " + name);
  }
  return inputs;
}

enum class Drive { ReadAfterStep, ReadBeforeSettingInputs, ReadAfterSettingInputs };

struct Fmi3DriveResult {
  std::vector<Bits> afterStep;
  std::vector<std::uint8_t> finalState;
};

Fmi3DriveResult driveFmi3(const Fmi3Package& package, const Experiment& e, Drive drive) {
  Fmi3DriveResult result;
  Fmi3Raw raw(package, "fmi3");
  const auto& f = raw.f();
  fmi3Instance c = raw.i();
  EXPECT_NE(c, nullptr) << raw.log().text();
  if (c == nullptr) return result;
  const Fmi3DescriptionInfo& d = package.description();
  std::vector<Fmi3Input> inputs = fmi3Inputs(d, e);
  auto setInputs = [&](double t) {
    for (Fmi3Input& in : inputs) {
      for (const auto& [element, column] : in.columns) in.values[element] = e.signals.value(column, t);
      EXPECT_EQ(f.SetFloat64(c, &in.valueReference, 1, in.values.data(), in.values.size()), fmi3OK) << raw.log().text();
    }
  };
  EXPECT_EQ(f.EnterInitializationMode(c, false, 0.0, e.options.startTime, true, e.options.stopTime), fmi3OK);
  setInputs(e.options.startTime);
  EXPECT_EQ(f.ExitInitializationMode(c), fmi3OK) << raw.log().text();
  for (long k = 0; k < e.steps; ++k) {
    if (drive == Drive::ReadBeforeSettingInputs) readAllFmi3(f, c, d);
    setInputs(e.time(k));
    if (drive == Drive::ReadAfterSettingInputs) readAllFmi3(f, c, d);
    EXPECT_EQ(raw.step(e.time(k), e.time(k + 1) - e.time(k)), fmi3OK) << "step " << k << ": " << raw.log().text();
    result.afterStep.push_back(readAllFmi3(f, c, d));
  }
  fmi3FMUState state = nullptr;
  std::size_t size = 0;
  EXPECT_EQ(f.GetFMUState(c, &state), fmi3OK);
  EXPECT_EQ(f.SerializedFMUStateSize(c, state, &size), fmi3OK);
  result.finalState.resize(size);
  EXPECT_EQ(f.SerializeFMUState(c, state, result.finalState.data(), size), fmi3OK);
  f.FreeFMUState(c, &state);
  return result;
}

// The first name whose bits differ, for the failure message.
std::string firstDifference(const Bits& a, const Bits& b) {
  for (const auto& [name, bits] : a) {
    const auto it = b.find(name);
    if (it == b.end()) return name + " (missing)";
    if (it->second != bits)
      return name + " (" + std::to_string(std::bit_cast<double>(bits)) + " vs " + std::to_string(std::bit_cast<double>(it->second)) + ")";
  }
  return a.size() != b.size() ? "a variable only the second has" : "";
}

class Fmi3Results : public ::testing::TestWithParam<std::string> {};

TEST_P(Fmi3Results, EqualTheFmi2VersionBitForBitAfterEveryStepUnderEveryDrive) {
  const importer::FmuPackage fmi2(projectFmu(GetParam()));
  const Fmi3Package fmi3(projectFmi3Fmu(GetParam()));
  Experiment e = experimentOf(fmi2.description(), GetParam());
  ASSERT_GT(e.steps, 0);
  // The first second at most (1000 steps of the sets' 1 ms): every sampled instant of it, the
  // controllers' moves begin in it, and the two-link plant's CVODE steps keep the test to seconds.
  e.steps = std::min(e.steps, 1000L);
  const std::vector<Bits> reference = driveFmi2(fmi2, e);
  ASSERT_EQ(reference.size(), static_cast<std::size_t>(e.steps));
  ASSERT_FALSE(reference.front().empty());
  const Fmi3DriveResult after = driveFmi3(fmi3, e, Drive::ReadAfterStep);
  const Fmi3DriveResult beforeInputs = driveFmi3(fmi3, e, Drive::ReadBeforeSettingInputs);
  const Fmi3DriveResult afterInputs = driveFmi3(fmi3, e, Drive::ReadAfterSettingInputs);
  const std::pair<const char*, const Fmi3DriveResult*> drives[] = {
      {"read after the step", &after}, {"read before setting the inputs", &beforeInputs},
      {"read after setting the inputs", &afterInputs}};
  for (const auto& [name, r] : drives) {
    ASSERT_EQ(r->afterStep.size(), reference.size()) << name;
    for (std::size_t k = 0; k < reference.size(); ++k)
      ASSERT_EQ(r->afterStep[k], reference[k])
          << GetParam() << " (" << name << ") after the step to t = " << e.time(static_cast<long>(k) + 1) << ": "
          << firstDifference(reference[k], r->afterStep[k]);
  }
  EXPECT_EQ(after.finalState, beforeInputs.finalState) << "reading before the step changed the final FMU state";
  EXPECT_EQ(after.finalState, afterInputs.finalState) << "reading after setting the inputs changed the final FMU state";
}

INSTANTIATE_TEST_SUITE_P(EveryProjectFmu, Fmi3Results, ::testing::ValuesIn(packagedFmi3Models()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace flexarm::test

// Reading never changes what an FMU computes. Every packaged project FMU is driven twice through
// its C ABI with the inputs of its own cross-check set: once as a master drives it (set the inputs
// of t_k, read every variable, step, read again) and once as FMPy and fmusim do (set the inputs of
// t_k, step, read only after the step). After every step both must hold bit-identical values of
// every variable, and at the end the same FMU state, byte for byte.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>

#include "cross_check_experiment.hpp"
#include "fmu_test_support.hpp"

namespace flexarm::test {
namespace {

namespace fs = std::filesystem;

// Every .fmu the build packaged: a new FMU is covered without editing this file.
std::vector<std::string> packagedModels() {
  std::vector<std::string> models;
  for (const auto& entry : fs::directory_iterator(FLEXARM_FMU_OUTPUT_DIR))
    if (entry.path().extension() == ".fmu") models.push_back(entry.path().stem().string());
  std::sort(models.begin(), models.end());
  return models;
}

// The bits of every Real, Integer and Boolean variable, in description order.
std::vector<std::uint64_t> readAll(const importer::Fmi2Functions& f, fmi2Component c, const md::ModelDescription& d) {
  std::vector<std::uint64_t> bits;
  for (const md::ScalarVariable& v : d.modelVariables) {
    const fmi2ValueReference ref = v.valueReference;
    switch (md::valueReferenceSpace(v.type)) {
      case md::VariableType::Real: {
        double x = 0;
        EXPECT_EQ(f.getReal(c, &ref, 1, &x), fmi2OK) << v.name;
        bits.push_back(std::bit_cast<std::uint64_t>(x));
        break;
      }
      case md::VariableType::Integer: {
        fmi2Integer x = 0;
        EXPECT_EQ(f.getInteger(c, &ref, 1, &x), fmi2OK) << v.name;
        bits.push_back(static_cast<std::uint64_t>(static_cast<std::int64_t>(x)));
        break;
      }
      case md::VariableType::Boolean: {
        fmi2Boolean x = 0;
        EXPECT_EQ(f.getBoolean(c, &ref, 1, &x), fmi2OK) << v.name;
        bits.push_back(static_cast<std::uint64_t>(x));
        break;
      }
      default: break;
    }
  }
  return bits;
}

void setInputs(const importer::Fmi2Functions& f, fmi2Component c, const Experiment& e, double t) {
  for (std::size_t i = 0; i < e.inputs.size(); ++i) {
    const fmi2ValueReference ref = e.inputs[i]->valueReference;
    const double value = e.signals.value(i, t);
    switch (md::valueReferenceSpace(e.inputs[i]->type)) {
      case md::VariableType::Real: ASSERT_EQ(f.setReal(c, &ref, 1, &value), fmi2OK); break;
      case md::VariableType::Integer: {
        const fmi2Integer v = static_cast<fmi2Integer>(std::lround(value));
        ASSERT_EQ(f.setInteger(c, &ref, 1, &v), fmi2OK);
        break;
      }
      case md::VariableType::Boolean: {
        const fmi2Boolean v = value != 0.0 ? fmi2True : fmi2False;
        ASSERT_EQ(f.setBoolean(c, &ref, 1, &v), fmi2OK);
        break;
      }
      default: break;
    }
  }
}

struct DriveResult {
  std::vector<std::vector<std::uint64_t>> afterStep;  // every variable after each step
  std::vector<fmi2Byte> finalState;
};

DriveResult drive(const importer::FmuPackage& package, const Experiment& e, bool readBeforeSteps) {
  DriveResult result;
  RawInstance raw(package, readBeforeSteps ? "reads-before-steps" : "reads-after-steps");
  const auto& f = raw.f();
  const auto& d = package.description();
  fmi2Component c = raw.c();
  EXPECT_NE(c, nullptr);
  if (c == nullptr) return result;
  EXPECT_EQ(f.setupExperiment(c, fmi2False, 0.0, e.options.startTime, fmi2True, e.options.stopTime), fmi2OK);
  EXPECT_EQ(f.enterInitializationMode(c), fmi2OK);
  setInputs(f, c, e, e.options.startTime);
  EXPECT_EQ(f.exitInitializationMode(c), fmi2OK);
  for (long k = 0; k < e.steps; ++k) {
    setInputs(f, c, e, e.time(k));
    if (readBeforeSteps) readAll(f, c, d);
    EXPECT_EQ(f.doStep(c, e.time(k), e.time(k + 1) - e.time(k), fmi2True), fmi2OK) << "step " << k;
    result.afterStep.push_back(readAll(f, c, d));
  }
  fmi2FMUstate state = nullptr;
  std::size_t size = 0;
  EXPECT_EQ(f.getFMUstate(c, &state), fmi2OK);
  EXPECT_EQ(f.serializedFMUstateSize(c, state, &size), fmi2OK);
  result.finalState.resize(size);
  EXPECT_EQ(f.serializeFMUstate(c, state, result.finalState.data(), size), fmi2OK);
  f.freeFMUstate(c, &state);
  return result;
}

class ReadIndependence : public ::testing::TestWithParam<std::string> {};

TEST_P(ReadIndependence, ReadingBeforeEachStepChangesNoValueAfterItNorTheFinalState) {
  const importer::FmuPackage package(projectFmu(GetParam()));
  const md::ModelDescription& d = package.description();
  const Experiment e = experimentOf(d, GetParam());
  ASSERT_GT(e.steps, 0);
  const DriveResult master = drive(package, e, true), importerStyle = drive(package, e, false);
  ASSERT_EQ(master.afterStep.size(), importerStyle.afterStep.size());
  for (std::size_t k = 0; k < master.afterStep.size(); ++k) {
    if (master.afterStep[k] == importerStyle.afterStep[k]) continue;
    std::size_t i = 0;
    while (master.afterStep[k][i] == importerStyle.afterStep[k][i]) ++i;
    // Name the first variable that differs (description order, skipping String variables).
    std::size_t seen = 0;
    std::string name;
    for (const md::ScalarVariable& v : d.modelVariables)
      if (v.type != md::VariableType::String && seen++ == i) name = v.name;
    FAIL() << GetParam() << ": after the step to t = " << e.time(static_cast<long>(k) + 1) << ", '" << name
           << "' differs when the importer did not read before the step";
  }
  EXPECT_EQ(master.finalState, importerStyle.finalState) << "the saved FMU states differ";
}

INSTANTIATE_TEST_SUITE_P(EveryProjectFmu, ReadIndependence, ::testing::ValuesIn(packagedModels()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace flexarm::test

// The project's FMI 3.0 FMUs (build/fmus/fmi3/<id>.fmu) as an outside importer meets them: the
// shipped scenarios run through the `flexarm` executable with every component replaced by its
// FMI 3.0 version give the FMI 2.0 run's CSV byte for byte (the CSV writes each value in its
// shortest round-trip form, std::to_chars, so equal text is equal bits); each packaged description
// validates against the standard's schema (../shared/fmi3-standard/schema) and is read by the
// master's own FMI 3.0 parser; a clock the master cannot leave to the FMU is refused with one line.
//
// The rig adapter and the controllers declare their sampling as time-based periodic input clocks
// (FMI 3.0 section 2.2.8.2), which the master activates in Event Mode at their ticks; the inputs
// it sets at a communication point go to Event Mode, where the feedthrough outputs read next are
// evaluated, as FMI 2.0's set-then-get is (tools/importer/fmi3_cosimulation.hpp). The scenarios
// run Jacobi with propagation at every point, so a one-step lag anywhere would show.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "master_test_support.hpp"
#include "modelDescription/fmi3_parser.hpp"
#include "modelDescription/xsd_check.hpp"
#include "subprocess.hpp"
#include "tests/tools/zip_builder.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::master {
namespace {

using namespace flexarm::master::testing;

fs::path fmi3Fmu(const std::string& id) { return fs::path(FLEXARM_FMU_OUTPUT_DIR) / "fmi3" / (id + ".fmu"); }

std::vector<fs::path> packagedFmi3Fmus() {
  std::vector<fs::path> fmus;
  for (const auto& entry : fs::directory_iterator(fs::path(FLEXARM_FMU_OUTPUT_DIR) / "fmi3"))
    if (entry.path().extension() == ".fmu") fmus.push_back(entry.path());
  std::sort(fmus.begin(), fmus.end());
  return fmus;
}

class Fmi3ProjectFmus : public ::testing::Test {
 protected:
  fs::path path(const std::string& name) const { return folder_.path() / name; }

  // The shipped scenario with each source="../fmus/<id>.fmu" turned into the FMI 3.0 version;
  // returns the copy's path and counts the components replaced.
  fs::path fmi3Copy(const std::string& scenario, int& replaced) {
    const std::string text = readText(shippedScenario(scenario));
    const std::regex source(R"(source="\.\./fmus/(\w+)\.fmu")");
    replaced = static_cast<int>(std::distance(std::sregex_iterator(text.begin(), text.end(), source), std::sregex_iterator()));
    const fs::path copy = path("fmi3_" + scenario);
    writeText(copy, std::regex_replace(text, source, "source=\"" + (fs::path(FLEXARM_FMU_OUTPUT_DIR) / "fmi3").string() + "/$1.fmu\""));
    return copy;
  }

  // `flexarm run system -q -o csv`; the CSV's text.
  std::string run(const fs::path& system, const std::string& csv) {
    const ProcessResult r = runFlexarm({"run", system.string(), "-q", "-o", path(csv).string()}, folder_.path());
    EXPECT_EQ(r.exitStatus, 0) << r.standardError;
    return readText(path(csv));
  }

  void expectSameRun(const std::string& scenario, int components) {
    int replaced = 0;
    const fs::path fmi3System = fmi3Copy(scenario, replaced);
    ASSERT_EQ(replaced, components) << scenario;
    const std::string fmi2Csv = run(shippedScenario(scenario), "fmi2.csv");
    const std::string fmi3Csv = run(fmi3System, "fmi3.csv");
    ASSERT_GT(fmi2Csv.size(), 1000u) << scenario;
    EXPECT_TRUE(fmi3Csv == fmi2Csv) << scenario << ": the FMI 3.0 run differs from the FMI 2.0 run ("
                                    << fmi3Csv.size() << " against " << fmi2Csv.size() << " bytes)";
  }

  importer::TemporaryFolder folder_{"flexarm-fmi3-project-fmus-"};
};

// Plant, rig adapter (1 ms clock) and LQR controller (1 ms clock, stepMultiple 10), 25000 steps.
TEST_F(Fmi3ProjectFmus, TheLqrScenarioThroughTheRigGivesTheFmi2RunBitForBit) { expectSameRun("lqr_30deg.ssd", 3); }

// The computed-torque controller through the rig: the other sampled controller.
TEST_F(Fmi3ProjectFmus, TheComputedTorqueScenarioGivesTheFmi2RunBitForBit) {
  expectSameRun("computed_torque_30deg.ssd", 3);
}

// The bang-bang torque source through the rig.
TEST_F(Fmi3ProjectFmus, TheBangBangRigScenarioGivesTheFmi2RunBitForBit) { expectSameRun("bang_bang_rig.ssd", 3); }

// The two-link arm with computed torque and per-link LQR: arrays (joint and mode vectors) carried
// element by element, no clocks.
TEST_F(Fmi3ProjectFmus, TheTwoLinkLqrScenarioGivesTheFmi2RunBitForBit) { expectSameRun("two_link_lqr.ssd", 3); }

TEST_F(Fmi3ProjectFmus, EveryPackagedDescriptionValidatesAndTheMastersParserReadsIt) {
  const fs::path schema = fs::path(FLEXARM_FMI3_STANDARD_DIR) / "schema";
  if (!fs::exists(schema / "fmi3ModelDescription.xsd"))
    GTEST_SKIP() << "FMI 3.0 schema folder " << schema << " is missing: XSD validation not tested";
  const std::vector<fs::path> fmus = packagedFmi3Fmus();
  ASSERT_GE(fmus.size(), 8u);
  int clocked = 0;
  for (const fs::path& fmu : fmus) {
    const importer::TemporaryFolder unpacked("flexarm-fmi3-description-");
    importer::extractArchive(fmu, unpacked.path());
    const std::string xml = readText(unpacked.path() / "modelDescription.xml");
    const auto errors = md::validateAgainstFmi3Schema(xml, schema);
    EXPECT_TRUE(errors.empty()) << fmu << ": " << (errors.empty() ? "" : errors.front());
    const md::Fmi3ModelDescription d = md::parseFmi3ModelDescription(xml);
    ASSERT_TRUE(d.coSimulation) << fmu;
    EXPECT_EQ(d.coSimulation->modelIdentifier, fmu.stem().string());
    for (const md::Fmi3Variable& v : d.modelVariables)
      if (v.type == md::Fmi3Type::Clock) {
        EXPECT_TRUE(md::isPeriodicInputClock(v)) << fmu << ": " << v.name;
        ++clocked;
      }
  }
  // The rig adapter and the single-link LQR and computed-torque controllers (the two-link
  // controllers step at their communication points, without a sample period of their own).
  EXPECT_EQ(clocked, 3);
}

// A triggered input clock is the importer's to activate (section 2.2.8.2): the master, which
// activates none, refuses it, naming the clock and what it runs instead.
TEST_F(Fmi3ProjectFmus, AClockTheMasterWouldHaveToActivateIsRefusedWithOneLine) {
  const importer::TemporaryFolder unpacked("flexarm-fmi3-rig-");
  importer::extractArchive(fmi3Fmu("RigAdapter"), unpacked.path());
  std::string xml = readText(unpacked.path() / "modelDescription.xml");
  const std::string fixed = "intervalVariability=\"fixed\"";
  ASSERT_NE(xml.find(fixed), std::string::npos);
  xml.replace(xml.find(fixed), fixed.size(), "intervalVariability=\"triggered\"");
  const fs::path broken = path("RigAdapter.fmu");
  flexarm::testing::ZipBuilder(broken)
      .addFile("modelDescription.xml", xml)
      .addFile("binaries/x86_64-linux/RigAdapter.so", readText(unpacked.path() / "binaries/x86_64-linux/RigAdapter.so"))
      .close();
  const fs::path system = SsdBuilder().component("rig", broken).experiment(0, 0.01, 0.001).writeTo(path("one.ssd"));
  const ProcessResult r = runFlexarm({"run", system.string(), "-q", "-o", path("one.csv").string()}, folder_.path());
  EXPECT_EQ(r.signal, 0) << "crashed";
  EXPECT_EQ(r.exitStatus, 1);
  const std::string& e = r.standardError;
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e.find('\n'), e.size() - 1) << "more than one line:\n" << e;
  EXPECT_NE(e.find("declares clock 'sampleClock' (causality input, intervalVariability triggered)"), std::string::npos)
      << e;
  EXPECT_NE(e.find("time-based periodic input clocks"), std::string::npos) << e;
}

}  // namespace
}  // namespace flexarm::master

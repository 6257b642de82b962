// The real `flexarm` program as a user runs it (a child process): the shipped scenario against the
// monolithic simulation, help and info, every kind of bad input as exactly one line on stderr with
// a non-zero exit status, and Ctrl-C in the middle of a run.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "master_test_support.hpp"
#include "model/bang_bang_torque.hpp"
#include "model/simulation.hpp"
#include "model/zoh_stepper.hpp"
#include "subprocess.hpp"
#include "tests/tools/zip_builder.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::master {
namespace {

using namespace flexarm::master::testing;

class FlexarmExecutableTest : public ::testing::Test {
 protected:
  ProcessResult flexarm(const std::vector<std::string>& arguments) {
    return runFlexarm(arguments, folder_.path());
  }
  fs::path path(const std::string& name) const { return folder_.path() / name; }
  // A system of one component whose FMU is `fmu`.
  std::string systemOf(const fs::path& fmu) {
    return SsdBuilder().component("c", fmu).experiment(0, 1, 0.25).writeTo(path("one.ssd")).string();
  }
  // An FMU archive with a modelDescription.xml of the given text and nothing else.
  fs::path fmuWithDescription(const std::string& name, const std::string& description) {
    const fs::path file = path(name);
    ZipBuilder(file).addFile("modelDescription.xml", description).close();
    return file;
  }
  // Runs and expects failure: exit status 1, nothing on stdout, one line "flexarm: ..." on stderr
  // containing `expected`.
  void expectOneLineError(const std::vector<std::string>& arguments, const std::string& expected) {
    const ProcessResult r = flexarm(arguments);
    EXPECT_EQ(r.signal, 0) << "crashed";
    EXPECT_EQ(r.exitStatus, 1);
    EXPECT_EQ(r.standardOutput, "");
    const std::string& e = r.standardError;
    EXPECT_EQ(e.rfind("flexarm: ", 0), 0u) << e;
    ASSERT_FALSE(e.empty());
    EXPECT_EQ(e.find('\n'), e.size() - 1) << "more than one line:\n" << e;
    EXPECT_NE(e.find(expected), std::string::npos) << e;
  }

  importer::TemporaryFolder folder_{"flexarm-executable-test-"};
};

TEST_F(FlexarmExecutableTest, ShippedScenarioRunEqualsTheMonolithicSimulation) {
  const ProcessResult r = flexarm({"run", shippedScenario("bang_bang_open_loop.ssd").string(), "-o",
                                   path("open_loop.csv").string()});
  ASSERT_EQ(r.exitStatus, 0) << r.standardError;
  EXPECT_EQ(r.standardError, "");  // not a terminal: no progress bar
  EXPECT_NE(r.standardOutput.find("3000 steps, jacobi"), std::string::npos) << r.standardOutput;
  EXPECT_NE(r.standardOutput.find(": 3001 rows, 10 variables"), std::string::npos) << r.standardOutput;
  std::printf("%s", r.standardOutput.c_str());

  model::ArmParameters p;
  p.payloadMass = 0.02;
  p.elementCount = 8;
  const model::FlexibleArm arm(p);
  model::ZohStepper stepper(arm);
  const model::BangBangTorque torque{0.3, 0.2, 0.5, 0.8};
  model::SimulationOptions o;
  o.stopTime = 3.0;
  o.stepSize = 1e-3;
  const auto reference = model::simulate(arm, stepper, [&](double t) { return torque.torqueAt(t); }, o);
  std::vector<double> hub, tip;
  for (const auto& s : reference) {
    hub.push_back(s.outputs.hubAngle);
    tip.push_back(s.outputs.tipDisplacement);
  }
  const Csv csv = readCsv(path("open_loop.csv"));
  ASSERT_EQ(csv.rows.size(), reference.size());
  // The round-off of 3000 steps, of order N eps = 6.7e-13 (run_test.cpp says why; 4.6e-13
  // measured): the %.17g rows carry the doubles exactly.
  EXPECT_LT(maxRelativeDifference(csv.values("plant.hubAngle"), hub), 1e-12);
  EXPECT_LT(maxRelativeDifference(csv.values("plant.tipDisplacement"), tip), 1e-12);
}

TEST_F(FlexarmExecutableTest, HelpAndVersionSucceedOnStdout) {
  for (const auto& arguments : std::vector<std::vector<std::string>>{
           {"--help"}, {"run", "--help"}, {"info", "--help"}, {"help", "run"}, {"pack", "--help"}, {"--version"}}) {
    const ProcessResult r = flexarm(arguments);
    EXPECT_EQ(r.exitStatus, 0) << arguments.front();
    EXPECT_EQ(r.standardError, "");
    EXPECT_NE(r.standardOutput.find("flexarm"), std::string::npos);
  }
  EXPECT_NE(flexarm({"run", "--help"}).standardOutput.find("--step-multiple C=M"), std::string::npos);
}

TEST_F(FlexarmExecutableTest, InfoDescribesAnFmu) {
  const ProcessResult r = flexarm({"info", projectFmu("FlexibleArm").string()});
  ASSERT_EQ(r.exitStatus, 0) << r.standardError;
  EXPECT_NE(r.standardOutput.find("model name          flexarm.FlexibleArm"), std::string::npos);
  EXPECT_NE(r.standardOutput.find("providesDirectionalDerivative"), std::string::npos);
  EXPECT_NE(r.standardOutput.find("  payloadMass"), std::string::npos);
}

TEST_F(FlexarmExecutableTest, AMissingFileIsOneLine) {
  expectOneLineError({"run", path("absent.ssd").string()}, "absent.ssd");
  expectOneLineError({"run", systemOf(path("absent.fmu"))}, "component 'c': ");
  expectOneLineError({"info", path("absent.fmu").string()}, "absent.fmu");
}

TEST_F(FlexarmExecutableTest, AFileThatIsNotAZipIsOneLine) {
  writeText(path("text.fmu"), "this is not a zip archive\n");
  expectOneLineError({"run", systemOf(path("text.fmu"))}, "text.fmu");
  expectOneLineError({"info", path("text.fmu").string()}, "text.fmu");
}

TEST_F(FlexarmExecutableTest, AZipWithoutModelDescriptionIsOneLine) {
  ZipBuilder(path("empty.fmu")).addFile("binaries/linux64/x.so", "not really").close();
  expectOneLineError({"run", systemOf(path("empty.fmu"))}, "has no modelDescription.xml");
}

TEST_F(FlexarmExecutableTest, MalformedXmlIsOneLine) {
  expectOneLineError({"run", systemOf(fmuWithDescription("bad.fmu", "<fmiModelDescription fmiVersion="))},
                     "bad.fmu");
}

TEST_F(FlexarmExecutableTest, FmiVersionsOtherThanTwoAreOneLine) {
  expectOneLineError({"run", systemOf(dataFmu("dahlquist_fmi1"))}, "1.0");
  // FMI 3.0 is run (reference_fmus3_test); one the master cannot run is refused in one line.
  const std::string fmi3 =
      "<?xml version=\"1.0\"?><fmiModelDescription fmiVersion=\"3.0\" modelName=\"m\" "
      "instantiationToken=\"{x}\"><ModelExchange modelIdentifier=\"m\"/><ModelVariables/></fmiModelDescription>";
  expectOneLineError({"run", systemOf(fmuWithDescription("fmi3.fmu", fmi3))},
                     "is an FMI 3.0 FMU of Model Exchange only");
}

TEST_F(FlexarmExecutableTest, AMissingBinaryOrFunctionIsOneLineNamingIt) {
  expectOneLineError({"run", systemOf(dataFmu("dahlquist_without_binary"))},
                     "binaries/linux64/dahlquist.so is missing");
  expectOneLineError({"run", systemOf(dataFmu("dahlquist_without_cancel_step"))}, "fmi2CancelStep");
}

TEST_F(FlexarmExecutableTest, AGuidMismatchIsOneLine) {
  expectOneLineError({"run", systemOf(dataFmu("dahlquist_stale_guid"))},
                     "fmi2Instantiate failed for instance 'c'");
}

TEST_F(FlexarmExecutableTest, AnUnknownVariableInSetOrInAConnectionIsOneLine) {
  const std::string system = SsdBuilder()
                                 .component("g", masterTestFmu("TestGain"))
                                 .experiment(0, 1, 0.25)
                                 .writeTo(path("gain.ssd"))
                                 .string();
  expectOneLineError({"run", system, "--set", "g.gain=2", "-o", path("o.csv").string()},
                     "--set 'g.gain=2': 'g.gain': component 'g' (flexarm.test.Gain) has no variable 'gain'");
  const std::string connected = SsdBuilder()
                                    .component("a", masterTestFmu("TestGain"))
                                    .component("b", masterTestFmu("TestGain"))
                                    .connect("a.out", "b.u")
                                    .writeTo(path("wrong.ssd"))
                                    .string();
  expectOneLineError({"run", connected}, "component 'a': connector 'out' is not a variable");
}

TEST_F(FlexarmExecutableTest, AZipEntryEscapingTheFolderIsRefusedAndNothingLandsOutside) {
  ZipBuilder(path("escape.fmu"))
      .addFile("modelDescription.xml", "<fmiModelDescription/>")
      .addFile("../flexarm-escaped.txt", "gotcha")
      .close();
  expectOneLineError({"run", systemOf(path("escape.fmu"))}, "escape.fmu");
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "flexarm-escaped.txt"));
}

TEST_F(FlexarmExecutableTest, UnknownOptionsAndBadNumbersAreOneLine) {
  const std::string scenario = shippedScenario("bang_bang_open_loop.ssd").string();
  expectOneLineError({"run", scenario, "--speed", "2"}, "unknown option '--speed' for 'flexarm run'");
  expectOneLineError({"run", scenario, "--stop", "three"}, "--stop: 'three' is not a finite number");
  expectOneLineError({"run", scenario, "--step", "1ms"}, "--step: '1ms' is not a finite number");
  expectOneLineError({"frobnicate"}, "unknown command 'frobnicate'");
}

TEST_F(FlexarmExecutableTest, ADiscardedStepStopsWithOneLineAndKeepsTheRows) {
  const std::string system = SsdBuilder()
                                 .component("src", masterTestFmu("TestSource"))
                                 .real("discardFrom", 0.5)
                                 .experiment(0, 2, 0.25)
                                 .writeTo(path("discard.ssd"))
                                 .string();
  expectOneLineError({"run", system, "-o", path("d.csv").string()},
                     "component 'src' discarded the step from t = 0.5 s (fmi2Discard)");
  EXPECT_EQ(readCsv(path("d.csv")).rows.size(), 3u);
}

TEST_F(FlexarmExecutableTest, CtrlCStopsAtAStepTerminatesAndKeepsTheRowsSoFar) {
  // A long run: 10 million steps of a source and an integrator.
  const std::string system = SsdBuilder()
                                 .component("src", masterTestFmu("TestSource"))
                                 .real("slope", 1)
                                 .component("i", masterTestFmu("TestIntegrator"))
                                 .connect("src.y", "i.u")
                                 .experiment(0, 1e7, 1)
                                 .writeTo(path("long.ssd"))
                                 .string();
  const fs::path csvFile = path("long.csv");
  ChildProcess child({"run", system, "-o", csvFile.string()}, folder_.path());
  // Wait (at most a minute, never as a pass criterion) until rows are flowing, then interrupt.
  for (int i = 0; i < 600 && (!fs::exists(csvFile) || fs::file_size(csvFile) < 4096); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  child.signal(SIGINT);
  const ProcessResult r = child.wait();
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exitStatus, 130);
  const Csv csv = readCsv(csvFile);
  EXPECT_EQ(csv.header, (std::vector<std::string>{"time", "src.y", "i.u", "i.y"}));
  ASSERT_GT(csv.rows.size(), 10u);
  EXPECT_LT(csv.rows.size(), 10'000'001u);
  // Every row is complete and in order: t_k = k, src.y = t_k, i.y = k (k - 1) / 2 (Jacobi would
  // give that; Gauss-Seidel, the default, holds src.y(t_k+1): i.y = k (k + 1) / 2).
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    ASSERT_EQ(csv.rows[k].size(), 4u) << k;
    EXPECT_EQ(csv.rows[k][0], static_cast<double>(k));
    EXPECT_EQ(csv.rows[k][1], static_cast<double>(k));
    EXPECT_EQ(csv.rows[k][3], static_cast<double>(k) * static_cast<double>(k + 1) / 2) << k;
  }
  // The one line on stderr says how many rows were kept.
  EXPECT_EQ(r.standardError.find('\n'), r.standardError.size() - 1) << r.standardError;
  EXPECT_NE(r.standardError.find("flexarm: interrupted at t = "), std::string::npos) << r.standardError;
  EXPECT_NE(r.standardError.find("holds " + std::to_string(csv.rows.size()) + " rows"), std::string::npos)
      << r.standardError;
  EXPECT_NE(r.standardOutput.find("interrupted"), std::string::npos) << r.standardOutput;
}

// ---- SSP packages and parameter sets ----

TEST_F(FlexarmExecutableTest, TheShippedPackageOfTheOpenLoopScenarioRunsValueForValueAsItsSsd) {
  const ProcessResult fromSsd = flexarm({"run", shippedScenario("bang_bang_open_loop.ssd").string(), "-q", "-o",
                                         path("ssd.csv").string()});
  ASSERT_EQ(fromSsd.exitStatus, 0) << fromSsd.standardError;
  const ProcessResult fromSsp = flexarm({"run", shippedScenario("bang_bang_open_loop.ssp").string(), "-o",
                                         path("ssp.csv").string()});
  ASSERT_EQ(fromSsp.exitStatus, 0) << fromSsp.standardError;
  EXPECT_NE(fromSsp.standardOutput.find("(" + shippedScenario("bang_bang_open_loop.ssp").string() + ")"),
            std::string::npos)
      << fromSsp.standardOutput;
  const Csv a = readCsv(path("ssd.csv"));
  const Csv b = readCsv(path("ssp.csv"));
  EXPECT_EQ(b.header, a.header);
  ASSERT_EQ(b.rows.size(), 3001u);
  EXPECT_EQ(b.rows, a.rows);  // every value, as a double
  EXPECT_EQ(readText(path("ssp.csv")), readText(path("ssd.csv")));
}

TEST_F(FlexarmExecutableTest, PackTwiceGivesTheSameBytesAndTheDefaultNameInTheWorkingFolder) {
  const std::string scenario = shippedScenario("lqr_30deg.ssd").string();
  const ProcessResult first = flexarm({"pack", scenario, "-o", path("one.ssp").string()});
  ASSERT_EQ(first.exitStatus, 0) << first.standardError;
  EXPECT_EQ(first.standardOutput,
            "wrote " + path("one.ssp").string() + ": SystemStructure.ssd and 3 file(s) under resources/\n");
  // Without -o: lqr_30deg.ssp in the working folder.
  fs::create_directories(path("captured"));
  flexarm::testing::ChildOptions inFolder;
  inFolder.workingFolder = folder_.path();
  const ProcessResult second =
      flexarm::testing::ChildProcess({FLEXARM_EXECUTABLE, "pack", scenario}, path("captured"), inFolder).wait();
  ASSERT_EQ(second.exitStatus, 0) << second.standardError;
  // Compared as booleans: a failure must not print a megabyte of zip.
  EXPECT_TRUE(readText(path("lqr_30deg.ssp")) == readText(path("one.ssp")));
  EXPECT_TRUE(readText(path("one.ssp")) == readText(shippedScenario("lqr_30deg.ssp")));  // the build's package
}

TEST_F(FlexarmExecutableTest, PackRefusesToOverwriteItsInputInOneLine) {
  const fs::path ssd = SsdBuilder().component("g", masterTestFmu("TestGain")).writeTo(path("g.ssd"));
  const std::string before = readText(ssd);
  expectOneLineError({"pack", ssd.string(), "-o", ssd.string()}, "is one of its own inputs");
  expectOneLineError({"pack", ssd.string(), "-o", path("g.zip").string()}, "must be named *.ssp");
  EXPECT_EQ(readText(ssd), before);
  EXPECT_FALSE(fs::exists(path("g.zip")));
}

TEST_F(FlexarmExecutableTest, ParametersFromAFileAreOverriddenBySet) {
  // TestSource: y = offset + slope t; the last row (t = 1) holds offset + slope.
  const std::string system = SsdBuilder()
                                 .component("src", masterTestFmu("TestSource"))
                                 .real("slope", 1)
                                 .experiment(0, 1, 0.25)
                                 .writeTo(path("src.ssd"))
                                 .string();
  const std::string ssv = SsvBuilder().real("src.slope", 4).real("src.offset", 2).writeTo(path("p.ssv")).string();
  ASSERT_EQ(flexarm({"run", system, "-q", "--parameters", ssv, "-o", path("a.csv").string()}).exitStatus, 0);
  EXPECT_EQ(readCsv(path("a.csv")).values("src.y").back(), 6.0);  // 2 + 4
  ASSERT_EQ(flexarm({"run", system, "-q", "--set", "src.slope=8", "--parameters", ssv, "-o", path("b.csv").string()})
                .exitStatus,
            0);
  EXPECT_EQ(readCsv(path("b.csv")).values("src.y").back(), 10.0);  // 2 + 8: --set wins wherever it stands
  expectOneLineError({"run", system, "--parameters", path("absent.ssv").string()}, "absent.ssv");
}

}  // namespace
}  // namespace flexarm::master

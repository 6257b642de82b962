// The master runs the Modelica Association's Reference FMUs 3.0 (v0.0.41, FMI 3.0 co-simulation,
// read from ../shared/reference-fmus/3.0; never copied) through .ssd files written here, beside
// the FMI 2.0 ones, and every value is checked against what their C sources (sources/ inside each
// .fmu) give by hand, as reference_fmus_test.cpp does for FMI 2.0. The Reference FMUs step with a
// fixed-step forward Euler of FIXED_SOLVER_STEP (config.h); fmi3DoStep loops while the next
// solver step does not pass the next communication point.
//
// What FMI 3.0 changes for the master, and is asserted here: events reported by fmi3DoStep
// (eventHandlingNeeded) are handled in Event Mode at the communication point (BouncingBall,
// Stair); terminateSimulation ends the run after the step that reported it (Stair); arrays are
// carried element by element (StateSpace); an input set at a communication point is set in Event
// Mode, where a get evaluates, so a feedthrough output follows it at once (Feedthrough under
// Jacobi, as with FMI 2.0); the two
// versions run side by side in one system; Scheduled Execution and Model Exchange only FMUs are
// refused with one line.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <fstream>
#include <iterator>

#include "master_test_support.hpp"
#include "subprocess.hpp"
#include "tests/tools/zip_builder.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/master/fmu_info.hpp"
#include "tools/master/assignment.hpp"
#include "tools/master/loaded_system.hpp"
#include "tools/master/master.hpp"
#include "tools/master/pack.hpp"
#include "tools/master/run.hpp"

namespace flexarm::master {
namespace {

using testing::Csv;
using testing::readCsv;
using testing::SsdBuilder;
namespace fs = std::filesystem;

const fs::path kReferenceFolder = FLEXARM_REFERENCE_FMU3_DIR;
const fs::path kReference2Folder = FLEXARM_REFERENCE_FMU_DIR;

fs::path reference3(const std::string& model) { return kReferenceFolder / (model + ".fmu"); }
fs::path reference2(const std::string& model) { return kReference2Folder / (model + ".fmu"); }

// Round-off of n multiplications and additions in double: within n eps relative (a margin of 2).
double roundOff(long n) { return static_cast<double>(n) * DBL_EPSILON; }

class ReferenceFmu3Run : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(kReferenceFolder))
      GTEST_SKIP() << "the Reference FMUs 3.0 are not at " << kReferenceFolder.string()
                   << " (put the Modelica Association Reference FMUs 3.0 folder beside the project's ../shared)";
  }
  RunReport runReport(const SsdBuilder& ssd, const std::string& record, std::vector<std::string> assignments,
                      std::optional<std::string> algorithm = std::nullopt) {
    RunOptions o;
    o.systemFile = ssd.writeTo(folder_.path() / "system.ssd");
    o.outputFile = folder_.path() / "out.csv";
    if (!record.empty()) o.record = record;
    o.assignments = std::move(assignments);
    if (algorithm) o.algorithm = algorithmFromString(*algorithm);
    return runSystem(o);
  }
  Csv run(const SsdBuilder& ssd, const std::string& record = {}, std::vector<std::string> assignments = {},
          std::optional<std::string> algorithm = std::nullopt) {
    const RunReport report = runReport(ssd, record, std::move(assignments), algorithm);
    EXPECT_EQ(report.reachedTime, report.stopTime);
    return readCsv(folder_.path() / "out.csv");
  }
  std::string loadError(const fs::path& fmu) {
    const fs::path ssd = SsdBuilder().component("c", fmu).experiment(0, 1, 0.1).writeTo(folder_.path() / "bad.ssd");
    try {
      loadSystem(ssd);
    } catch (const Error& error) {
      return error.what();
    }
    return "loaded";
  }

  importer::TemporaryFolder folder_{"flexarm-reference-fmus3-"};
};

TEST_F(ReferenceFmu3Run, DahlquistIsForwardEulerOfItsOwnStepAsTheFmi2OneIs) {
  // config.h: FIXED_SOLVER_STEP 0.1; model.c: x = 1, k = 1, der(x) = -k x: x_n = (1 - k dt)^n.
  const double dt = 0.1;
  const Csv csv = run(SsdBuilder().component("d", reference3("Dahlquist")).experiment(0, 10, dt));
  ASSERT_EQ(csv.rows.size(), 101u);
  const std::vector<double> x = csv.values("d.x");
  for (std::size_t n = 0; n < x.size(); ++n) {
    const double expected = std::pow(1.0 - dt, static_cast<double>(n));
    EXPECT_NEAR(x[n], expected, roundOff(static_cast<long>(n) + 1) * expected) << "row " << n;
  }
  EXPECT_NEAR(x.back(), 2.6561398887587544e-05, 1e-18);
}

TEST_F(ReferenceFmu3Run, FeedthroughPassesEveryIntegerWidthFloat32BooleanAndEnumeration) {
  // model.c: every output is its input. Values chosen at the ends of the narrow types' ranges
  // (Int8 -128, UInt16 65535) and exact in Float32 (2.5, -1.25).
  const Csv csv = run(SsdBuilder().component("f", reference3("Feedthrough")).experiment(0, 1, 0.1),
                      "f.Float32_continuous_output,f.Float64_discrete_output,f.Int8_output,f.UInt16_output,"
                      "f.Int64_output,f.UInt64_output,f.Boolean_output,f.Enumeration_output",
                      {"f.Float32_continuous_input=2.5", "f.Float64_discrete_input=-1.25", "f.Int8_input=-128",
                       "f.UInt16_input=65535", "f.Int64_input=-7", "f.UInt64_input=7", "f.Boolean_input=true",
                       "f.Enumeration_input=2"});
  ASSERT_EQ(csv.rows.size(), 11u);
  for (const auto& row : csv.rows) {
    EXPECT_EQ(row[csv.column("f.Float32_continuous_output")], 2.5);
    EXPECT_EQ(row[csv.column("f.Float64_discrete_output")], -1.25);
    EXPECT_EQ(row[csv.column("f.Int8_output")], -128.0);
    EXPECT_EQ(row[csv.column("f.UInt16_output")], 65535.0);
    EXPECT_EQ(row[csv.column("f.Int64_output")], -7.0);
    EXPECT_EQ(row[csv.column("f.UInt64_output")], 7.0);
    EXPECT_EQ(row[csv.column("f.Boolean_output")], 1.0);
    EXPECT_EQ(row[csv.column("f.Enumeration_output")], 2.0);
  }
}

TEST_F(ReferenceFmu3Run, FeedthroughRefusesAValueOutsideItsIntegerType) {
  RunOptions o;
  o.systemFile = SsdBuilder().component("f", reference3("Feedthrough")).experiment(0, 1, 0.1).writeTo(folder_.path() / "f.ssd");
  o.assignments = {"f.Int8_input=128"};
  try {
    runSystem(o);
    FAIL() << "Int8 took 128";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("value 128 is outside the range of variable 'Int8_input'"), std::string::npos)
        << error.what();
  }
}

TEST_F(ReferenceFmu3Run, DahlquistIntoFeedthroughUnderGaussSeidelArrivesUnchangedAtEveryRow) {
  // Gauss-Seidel sets f's input from x(t_{k+1}) before f steps to t_{k+1}, so the value f's step
  // computes, and the one read at t_{k+1}, is x(t_{k+1}).
  const Csv csv = run(SsdBuilder()
                          .component("d", reference3("Dahlquist"))
                          .component("f", reference3("Feedthrough"))
                          .connect("d.x", "f.Float64_continuous_input")
                          .experiment(0, 2, 0.1),
                      "d.x,f.Float64_continuous_output");
  ASSERT_EQ(csv.rows.size(), 21u);
  const std::vector<double> x = csv.values("d.x"), y = csv.values("f.Float64_continuous_output");
  for (std::size_t n = 0; n < x.size(); ++n) EXPECT_EQ(y[n], x[n]) << "row " << n;
}

TEST_F(ReferenceFmu3Run, FeedthroughUnderJacobiGivesTheValueEvaluatedAfterTheSetInEventMode) {
  // FMI 3.0 section 4.2.1: in Step Mode a get does not evaluate the equations, and a get after a
  // set is not allowed before the next fmi3DoStep; in Event Mode a get evaluates. Feedthrough has
  // hasEventMode, so the master sets f's input at t_{k+1} in Event Mode and reads x(t_{k+1}) there,
  // as the FMI 2.0 Feedthrough, which evaluates on a get, gives it. (In Step Mode alone the output
  // would be x(t_k), what f's step from t_k computed.)
  const Csv csv = run(SsdBuilder()
                          .component("d", reference3("Dahlquist"))
                          .component("f", reference3("Feedthrough"))
                          .component("f2", reference2("Feedthrough"))
                          .connect("d.x", "f.Float64_continuous_input")
                          .connect("d.x", "f2.Float64_continuous_input")
                          .experiment(0, 1, 0.1),
                      "d.x,f.Float64_continuous_output,f2.Float64_continuous_output", {}, "jacobi");
  ASSERT_EQ(csv.rows.size(), 11u);
  const std::vector<double> x = csv.values("d.x"), y3 = csv.values("f.Float64_continuous_output"),
                            y2 = csv.values("f2.Float64_continuous_output");
  EXPECT_EQ(y3[0], 1.0);
  for (std::size_t n = 1; n < x.size(); ++n) {
    EXPECT_EQ(y3[n], x[n]) << "row " << n;
    EXPECT_EQ(y2[n], x[n]) << "row " << n;
  }
  EXPECT_NE(x[1], x[0]) << "x changes from row to row, so a lag would show";
}

TEST_F(ReferenceFmu3Run, BouncingBallHandlesItsImpactInEventModeAtTheStepForwardEulerSays) {
  // config.h: FIXED_SOLVER_STEP 1e-3; model.c: h = 1, v = 0, g = -9.81, e = 0.7; hasEventMode.
  // Euler from rest: the impact ends step n, the first with n (n - 1) >= 2 h0 / (|g| dt^2): 453.
  // fmi3DoStep reports eventHandlingNeeded there; the master's fmi3UpdateDiscreteStates sets
  // h = DBL_MIN and v = -e v at that communication point, as the FMI 2.0 FMU does inside its step.
  const double h0 = 1.0, g = 9.81, e = 0.7, dt = 1e-3;
  const double n = std::ceil((1.0 + std::sqrt(1.0 + 8.0 * h0 / (g * dt * dt))) / 2.0);
  ASSERT_EQ(n, 453.0);
  const Csv csv = run(SsdBuilder().component("b", reference3("BouncingBall")).experiment(0, 0.5, dt));
  const std::vector<double> t = csv.values("time"), h = csv.values("b.h"), v = csv.values("b.v");
  std::size_t impact = 0;
  while (impact < v.size() && !(v[impact] > 0.0)) ++impact;
  ASSERT_LT(impact, v.size()) << "the ball never bounced";
  EXPECT_NEAR(t[impact], n * dt, 1e-9);
  EXPECT_EQ(h[impact], DBL_MIN);
  EXPECT_NEAR(v[impact], e * n * g * dt, roundOff(static_cast<long>(n)) * 10.0);
  EXPECT_NEAR(v[impact - 1], -(n - 1) * g * dt, roundOff(static_cast<long>(n)) * 10.0);
}

TEST_F(ReferenceFmu3Run, VanDerPolStartsWithTheEulerStepsOfItsEquations) {
  // config.h: FIXED_SOLVER_STEP 1e-2; x0' = x1, x1' = mu (1 - x0^2) x1 - x0 from (2, 0), mu = 1:
  // (2, -2 dt), then (2 - 2 dt^2, -4 dt + 6 mu dt^2).
  const double dt = 0.01, mu = 1.0;
  const Csv csv = run(SsdBuilder().component("p", reference3("VanDerPol")).experiment(0, 1, dt));
  const std::vector<double> x0 = csv.values("p.x0"), x1 = csv.values("p.x1");
  ASSERT_EQ(x0.size(), 101u);
  EXPECT_NEAR(x0[1], 2.0, 1e-15);
  EXPECT_NEAR(x1[1], -2.0 * dt, 1e-15);
  EXPECT_NEAR(x0[2], 2.0 - 2.0 * dt * dt, 1e-15);
  EXPECT_NEAR(x1[2], -4.0 * dt + 6.0 * mu * dt * dt, 1e-15);
}

TEST_F(ReferenceFmu3Run, StairCountsTheWholeSecondsInEventModeAndEndsAfterTheStepThatAsks) {
  // model.c: counter = 1 and a time event every whole second that adds 1 (nextEventTime); at
  // counter 10, at t = 9, fmi3UpdateDiscreteStates answers terminateSimulation. The step from
  // 8.8 s completed, so the run ends at 9 s with its row (FMI 2.0's Stair discards that step
  // instead and the run ends at 8.8 s).
  RunOptions o;
  o.systemFile = SsdBuilder().component("s", reference3("Stair")).experiment(0, 10, 0.2).writeTo(folder_.path() / "stair.ssd");
  o.outputFile = folder_.path() / "stair.csv";
  const RunReport report = runSystem(o);
  ASSERT_TRUE(report.endedBy);
  EXPECT_EQ(*report.endedBy, "s");
  EXPECT_TRUE(report.endedAfterStep);
  EXPECT_NEAR(report.reachedTime, 9.0, 1e-12);
  EXPECT_EQ(report.steps, 45);
  const Csv csv = readCsv(*o.outputFile);
  ASSERT_EQ(csv.rows.size(), 46u);  // 0, 0.2, ..., 9.0
  for (const auto& row : csv.rows) {
    const double t = row[csv.column("time")];
    EXPECT_EQ(row[csv.column("s.counter")], 1.0 + std::floor(t + 1e-9)) << "t = " << t;
  }
}

TEST_F(ReferenceFmu3Run, ResourceReadsItsFileThroughTheResourcePath) {
  // FMI 3.0 hands resources as a file path (section 2.3.1); resources/y.txt starts with 'a'.
  const Csv csv = run(SsdBuilder().component("r", reference3("Resource")).experiment(0, 1, 0.1));
  ASSERT_EQ(csv.rows.size(), 11u);
  for (const double y : csv.values("r.y")) EXPECT_EQ(y, static_cast<double>('a'));
}

TEST_F(ReferenceFmu3Run, StateSpaceArraysAreCarriedElementByElement) {
  // model.c: m = n = r = 3, A = B = C = D = I, x(0) = 0, u = (1, 2, 3); x' = A x + B u,
  // y = C x + D u. config.h: FIXED_SOLVER_STEP 1e-3, so after N Euler steps
  // x = u ((1 + dt)^N - 1) and y = x + u = u (1 + dt)^N; N = 100 per communication step of 0.1.
  // u[2] is set to 5 (the whole array u is written, its other elements kept) and y[3] is
  // connected to a second StateSpace's u[1], whose y[1] then follows.
  const double dt = 1e-3;
  const Csv csv = run(SsdBuilder()
                          .component("s", reference3("StateSpace"))
                          .component("t", reference3("StateSpace"))
                          .connect("s.y[3]", "t.u[1]")
                          .experiment(0, 1, 0.1),
                      "s.y[1],s.y[2],s.y[3],s.x[2],t.u[1]", {"s.u[2]=5"});
  ASSERT_EQ(csv.rows.size(), 11u);
  const std::vector<double> y1 = csv.values("s.y[1]"), y2 = csv.values("s.y[2]"), y3 = csv.values("s.y[3]"),
                            x2 = csv.values("s.x[2]"), u = csv.values("t.u[1]");
  for (std::size_t k = 0; k < y1.size(); ++k) {
    const double growth = std::pow(1.0 + dt, 100.0 * static_cast<double>(k));
    const double tolerance = roundOff(100 * static_cast<long>(k) + 1) * growth * 10.0;
    EXPECT_NEAR(y1[k], 1.0 * growth, tolerance) << "row " << k;
    EXPECT_NEAR(y2[k], 5.0 * growth, 5.0 * tolerance) << "row " << k;
    EXPECT_NEAR(y3[k], 3.0 * growth, 3.0 * tolerance) << "row " << k;
    EXPECT_NEAR(x2[k], 5.0 * (growth - 1.0), 5.0 * tolerance) << "row " << k;
    EXPECT_EQ(u[k], y3[k]) << "row " << k;
  }
  // The solver, not the round-off, separates this from exp(1) at t = 1: (1.001)^1000 = 2.71692.
  EXPECT_NEAR(y1.back(), 2.7169239322355936, 1e-12);
}

TEST_F(ReferenceFmu3Run, AStudysRestartResetsTheFmi3InstanceAndRunsTheNextCase) {
  // Master::restart calls fmi3Reset and initialises again: the second case, u[1] = 2, gives twice
  // the first's y[1] = (1 + dt)^1000 at t = 1 (dt = 1e-3), as a fresh run would.
  const LoadedSystem system = loadSystem(
      SsdBuilder().component("s", reference3("StateSpace")).experiment(0, 1, 0.1).writeTo(folder_.path() / "ss.ssd"));
  MasterSettings settings;
  settings.stopTime = 1.0;
  settings.stepSize = 0.1;
  Master master(system, settings);
  const VariableRef y1 = system.resolve("s.y[1]");
  master.initialize();
  while (!master.finished()) master.advance();
  const double first = std::get<double>(master.read(y1));
  master.restart({parseAssignment(system, "s.u[1]=2")});
  while (!master.finished()) master.advance();
  const double second = std::get<double>(master.read(y1));
  EXPECT_NEAR(first, std::pow(1.001, 1000.0), 1e-12);
  EXPECT_EQ(second, 2.0 * first);  // doubling is exact in binary floating point
  EXPECT_EQ(master.resetsRefused(), 0u);
}

TEST_F(ReferenceFmu3Run, Fmi2AndFmi3DahlquistRunSideBySideAndFeedEachOthersFeedthrough) {
  // The same equations in both versions give the same numbers bit for bit, and each version's
  // Feedthrough passes the other version's state on unchanged under Gauss-Seidel.
  if (!fs::is_directory(kReference2Folder)) GTEST_SKIP() << "the Reference FMUs 2.0 are not at " << kReference2Folder;
  const Csv csv = run(SsdBuilder()
                          .component("d2", reference2("Dahlquist"))
                          .component("d3", reference3("Dahlquist"))
                          .component("f2", reference2("Feedthrough"))
                          .component("f3", reference3("Feedthrough"))
                          .connect("d3.x", "f2.Float64_continuous_input")
                          .connect("d2.x", "f3.Float64_continuous_input")
                          .experiment(0, 2, 0.1),
                      "d2.x,d3.x,f2.Float64_continuous_output,f3.Float64_continuous_output");
  ASSERT_EQ(csv.rows.size(), 21u);
  const std::vector<double> x2 = csv.values("d2.x"), x3 = csv.values("d3.x");
  const std::vector<double> y2 = csv.values("f2.Float64_continuous_output"), y3 = csv.values("f3.Float64_continuous_output");
  for (std::size_t n = 0; n < x2.size(); ++n) {
    EXPECT_EQ(x3[n], x2[n]) << "row " << n;
    EXPECT_EQ(y2[n], x3[n]) << "row " << n;
    EXPECT_EQ(y3[n], x2[n]) << "row " << n;
    EXPECT_NEAR(x2[n], std::pow(0.9, static_cast<double>(n)), roundOff(static_cast<long>(n) + 1));
  }
}

TEST_F(ReferenceFmu3Run, AMixedSystemPacksIntoOneSspThatRunsAsTheSsdDoes) {
  if (!fs::is_directory(kReference2Folder)) GTEST_SKIP() << "the Reference FMUs 2.0 are not at " << kReference2Folder;
  const SsdBuilder ssd = SsdBuilder()
                             .component("d2", reference2("Dahlquist"))
                             .component("s3", reference3("StateSpace"))
                             .connect("d2.x", "s3.u[1]")
                             .experiment(0, 1, 0.1);
  const Csv direct = run(ssd, "s3.y[1]");
  const fs::path ssp = folder_.path() / "mixed.ssp";
  packSystem(ssd.writeTo(folder_.path() / "mixed.ssd"), ssp);
  RunOptions o;
  o.systemFile = ssp;
  o.outputFile = folder_.path() / "packed.csv";
  o.record = "s3.y[1]";
  runSystem(o);
  const Csv packed = readCsv(*o.outputFile);
  ASSERT_EQ(packed.rows.size(), 11u);
  EXPECT_EQ(packed.values("s3.y[1]"), direct.values("s3.y[1]"));
  // Row 1: u = x(0.1) = 0.9 under Gauss-Seidel, x(0) = 0, so y = u (1 + dt)^100 after 100 Euler
  // steps of x' = x + u (dt = 1e-3): 0.9 * 1.001^100.
  EXPECT_NEAR(packed.values("s3.y[1]")[1], 0.9 * std::pow(1.001, 100.0), 1e-12);
}

TEST_F(ReferenceFmu3Run, InfoListsTheArrayElementsAndTheInstantiationToken) {
  const importer::FmuPackage package(reference3("StateSpace"));
  const std::string text = formatFmuInfo(package.description());
  EXPECT_NE(text.find("FMI version         3.0"), std::string::npos) << text;
  EXPECT_NE(text.find("token               {D773325B-AB94-4630-BF85-643EB24FCB78}"), std::string::npos) << text;
  // time, m, n, r, A, B, C, D (9 each), x0, u, y, x, der(x) (3 each): 4 + 36 + 15 = 55.
  EXPECT_NE(text.find("variables (55)"), std::string::npos) << text;
  EXPECT_NE(text.find("  D[3,3] "), std::string::npos) << text;
}

TEST_F(ReferenceFmu3Run, ScheduledExecutionIsRefusedWithOneLine) {
  // Clocks.fmu offers Scheduled Execution only (FMI 3.0 section 5).
  const std::string message = loadError(reference3("Clocks"));
  EXPECT_NE(message.find("Clocks.fmu' is an FMI 3.0 FMU of Scheduled Execution only"), std::string::npos) << message;
  EXPECT_NE(message.find("does not run Scheduled Execution"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST_F(ReferenceFmu3Run, AModelExchangeOnlyFmuIsRefusedWithOneLine) {
  // BouncingBall 3.0 with its CoSimulation element removed: Model Exchange only.
  const fs::path unpacked = folder_.path() / "unpacked";
  fs::create_directories(unpacked);
  importer::extractArchive(reference3("BouncingBall"), unpacked);
  std::ifstream in(unpacked / "modelDescription.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t begin = xml.find("<CoSimulation");
  const std::size_t end = xml.find("/>", begin);
  ASSERT_NE(begin, std::string::npos);
  xml.erase(begin, end + 2 - begin);
  const fs::path fmu = folder_.path() / "BouncingBallME.fmu";
  flexarm::testing::ZipBuilder(fmu).addFile("modelDescription.xml", xml).close();
  const std::string message = loadError(fmu);
  EXPECT_NE(message.find("is an FMI 3.0 FMU of Model Exchange only (no CoSimulation element"), std::string::npos)
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST_F(ReferenceFmu3Run, TheProgramRefusesScheduledExecutionWithOneLineAndExitsNonZero) {
  const fs::path ssd = SsdBuilder().component("c", reference3("Clocks")).experiment(0, 1, 0.1).writeTo(folder_.path() / "se.ssd");
  const auto result = testing::runFlexarm({"run", ssd.string()}, folder_.path());
  EXPECT_NE(result.exitStatus, 0);
  EXPECT_NE(result.standardError.find("Scheduled Execution"), std::string::npos) << result.standardError;
  ASSERT_FALSE(result.standardError.empty());
  EXPECT_EQ(result.standardError.find('\n'), result.standardError.size() - 1) << result.standardError;
}

}  // namespace
}  // namespace flexarm::master

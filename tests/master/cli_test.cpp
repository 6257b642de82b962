// The command line of `flexarm`, parsed without running anything.
#include "tools/master/cli.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace flexarm::master {
namespace {

Command parse(std::vector<std::string> arguments) { return parseCommandLine(arguments); }

std::string error(std::vector<std::string> arguments) {
  try {
    parseCommandLine(arguments);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    return e.what();
  }
  return "accepted";
}

TEST(Cli, RunTakesEveryOptionInBothSpellings) {
  const Command command =
      parse({"run", "sys.ssd", "--start", "0.5", "--stop=3", "--step", "1e-3", "--algorithm=jacobi",
             "--set", "plant.payloadMass=0.06", "--set=ctrl.k=2", "--step-multiple", "ctrl=10",
             "-o", "out.csv", "--record", "plant.hubAngle", "--output-interval", "0.01",
             "--tolerance", "1e-8", "--no-loop-solving", "-v"});
  const auto& run = std::get<RunCommand>(command);
  const RunOptions& o = run.options;
  EXPECT_EQ(o.systemFile, "sys.ssd");
  EXPECT_EQ(o.startTime, 0.5);
  EXPECT_EQ(o.stopTime, 3.0);
  EXPECT_EQ(o.stepSize, 1e-3);
  EXPECT_EQ(o.algorithm, Algorithm::Jacobi);
  EXPECT_EQ(o.assignments, (std::vector<std::string>{"plant.payloadMass=0.06", "ctrl.k=2"}));
  ASSERT_EQ(o.stepMultiples.size(), 1u);
  EXPECT_EQ(o.stepMultiples[0], (std::pair<std::string, int>{"ctrl", 10}));
  EXPECT_EQ(o.outputFile, std::filesystem::path("out.csv"));
  EXPECT_EQ(o.record, "plant.hubAngle");
  EXPECT_EQ(o.outputInterval, 0.01);
  EXPECT_EQ(o.tolerance, 1e-8);
  EXPECT_FALSE(o.loopSolving);
  EXPECT_TRUE(run.verbose);
  EXPECT_FALSE(run.quiet);
}

TEST(Cli, RunWithOnlyTheSystemLeavesEverythingToTheSsd) {
  const Command command = parse({"run", "sys.ssd"});
  const auto& run = std::get<RunCommand>(command);
  EXPECT_FALSE(run.options.stopTime);
  EXPECT_FALSE(run.options.stepSize);
  EXPECT_FALSE(run.options.algorithm);
  EXPECT_TRUE(run.options.loopSolving);
}

TEST(Cli, NoOutputIsAFlagThatExcludesAnOutputFileAndARecordList) {
  EXPECT_TRUE(std::get<RunCommand>(parse({"run", "sys.ssd"})).options.writeOutput);
  EXPECT_FALSE(std::get<RunCommand>(parse({"run", "--no-output", "sys.ssd"})).options.writeOutput);
  EXPECT_NE(error({"run", "sys.ssd", "--no-output", "-o", "a.csv"}).find("--no-output writes no file"),
            std::string::npos);
  EXPECT_NE(error({"run", "sys.ssd", "--record", "a.x", "--no-output"}).find("--no-output"), std::string::npos);
  EXPECT_NE(error({"run", "sys.ssd", "--no-output=yes"}).find("--no-output"), std::string::npos);
}

TEST(Cli, CheckTakesTheFmuAndEveryCrossCheckOption) {
  const Command command = parse({"check", "a.fmu", "--schema", "xsd", "--reference=a_ref.csv", "--input", "a_in.csv",
                                 "--options", "a_ref.opt", "--tolerance", "0.05", "--max-outside=0.2",
                                 "--timeout", "60"});
  const auto& check = std::get<CheckCommand>(command);
  EXPECT_EQ(check.fmu, std::filesystem::path("a.fmu"));
  EXPECT_EQ(check.schemaFolder, std::filesystem::path("xsd"));
  EXPECT_EQ(check.referenceFile, std::filesystem::path("a_ref.csv"));
  EXPECT_EQ(check.inputFile, std::filesystem::path("a_in.csv"));
  EXPECT_EQ(check.optionsFile, std::filesystem::path("a_ref.opt"));
  EXPECT_EQ(check.tolerance, 0.05);
  EXPECT_EQ(check.maxOutsideFraction, 0.2);
  EXPECT_EQ(check.timeoutSeconds, 60.0);
}

TEST(Cli, CheckWithOnlyTheFmuLeavesEveryOptionUnset) {
  const Command command = parse({"check", "a.fmu"});
  const auto& check = std::get<CheckCommand>(command);
  EXPECT_FALSE(check.schemaFolder);
  EXPECT_FALSE(check.referenceFile);
  EXPECT_FALSE(check.tolerance);
  EXPECT_FALSE(check.strict);
  EXPECT_EQ(std::get<HelpCommand>(parse({"check", "--help"})).text, checkUsage());
  EXPECT_EQ(std::get<HelpCommand>(parse({"help", "check"})).text, checkUsage());
}

TEST(Cli, CheckStrictIsAFlagBeforeOrAfterTheFmu) {
  EXPECT_TRUE(std::get<CheckCommand>(parse({"check", "--strict", "a.fmu"})).strict);
  EXPECT_TRUE(std::get<CheckCommand>(parse({"check", "a.fmu", "--strict"})).strict);
  EXPECT_EQ(error({"check", "a.fmu", "--strict=1"}), "--strict takes no value (see 'flexarm check --help')");
}

TEST(Cli, CheckRefusesAMissingFmuAFractionAboveOneAndASecondFmu) {
  EXPECT_EQ(error({"check"}), "'flexarm check' needs an FMU file (see 'flexarm check --help')");
  EXPECT_EQ(error({"check", "a.fmu", "--max-outside", "1.5"}), "--max-outside: '1.5' must be a fraction in (0, 1]");
  EXPECT_EQ(error({"check", "a.fmu", "b.fmu"}),
            "'flexarm check' takes one FMU; 'b.fmu' is one too many (see 'flexarm check --help')");
}

TEST(Cli, NegativeStartTimeIsAValueNotAnOption) {
  EXPECT_EQ(std::get<RunCommand>(parse({"run", "s.ssd", "--start", "-1"})).options.startTime, -1.0);
}

TEST(Cli, HelpIsAvailableEverywhere) {
  EXPECT_EQ(std::get<HelpCommand>(parse({"--help"})).text, mainUsage());
  EXPECT_EQ(std::get<HelpCommand>(parse({"help"})).text, mainUsage());
  EXPECT_EQ(std::get<HelpCommand>(parse({"help", "run"})).text, runUsage());
  EXPECT_EQ(std::get<HelpCommand>(parse({"run", "--help"})).text, runUsage());
  EXPECT_EQ(std::get<HelpCommand>(parse({"run", "s.ssd", "-h"})).text, runUsage());
  EXPECT_EQ(std::get<HelpCommand>(parse({"info", "--help"})).text, infoUsage());
  EXPECT_TRUE(std::holds_alternative<VersionCommand>(parse({"--version"})));
}

TEST(Cli, InfoTakesOneFmu) {
  EXPECT_EQ(std::get<InfoCommand>(parse({"info", "a.fmu"})).fmu, "a.fmu");
  EXPECT_EQ(error({"info"}), "'flexarm info' needs an FMU file (see 'flexarm info --help')");
  EXPECT_EQ(error({"info", "a.fmu", "b.fmu"}),
            "'flexarm info' takes one FMU; 'b.fmu' is one too many (see 'flexarm info --help')");
}

TEST(Cli, MistakesAreOneLineSayingWhereToLook) {
  EXPECT_EQ(error({}), "missing command; try 'flexarm --help'");
  EXPECT_EQ(error({"fly"}),
            "unknown command 'fly'; the commands are run, sweep, report, pack, info and check (see 'flexarm --help')");
  EXPECT_EQ(error({"--fast"}), "unknown option '--fast' for 'flexarm' (see 'flexarm --help')");
  EXPECT_EQ(error({"run", "s.ssd", "--fast"}),
            "unknown option '--fast' for 'flexarm run' (see 'flexarm run --help')");
  EXPECT_EQ(error({"run"}), "'flexarm run' needs a system file (see 'flexarm run --help')");
  EXPECT_EQ(error({"run", "a.ssd", "b.ssd"}),
            "'flexarm run' takes one system file; 'b.ssd' is one too many (see 'flexarm run --help')");
  EXPECT_EQ(error({"run", "s.ssd", "--stop"}), "--stop needs a value (see 'flexarm run --help')");
  EXPECT_EQ(error({"run", "s.ssd", "--verbose", "--quiet"}),
            "--verbose and --quiet contradict each other");
}

TEST(Cli, BadNumbersAreRefusedNamingTheOption) {
  EXPECT_EQ(error({"run", "s.ssd", "--stop", "3s"}), "--stop: '3s' is not a finite number");
  EXPECT_EQ(error({"run", "s.ssd", "--step", "0"}), "--step: '0' must be positive");
  EXPECT_EQ(error({"run", "s.ssd", "--step", "-1e-3"}), "--step: '-1e-3' must be positive");
  EXPECT_EQ(error({"run", "s.ssd", "--tolerance", "nan"}), "--tolerance: 'nan' is not a finite number");
  EXPECT_EQ(error({"run", "s.ssd", "--step-multiple", "ctrl=0"}),
            "--step-multiple 'ctrl=0': '0' is not a whole number >= 1");
  EXPECT_EQ(error({"run", "s.ssd", "--step-multiple", "ctrl"}),
            "--step-multiple 'ctrl': expected component=m");
  EXPECT_EQ(error({"run", "s.ssd", "--algorithm", "rk4"}),
            "--algorithm: unknown algorithm 'rk4'; allowed are gauss-seidel and jacobi");
}

TEST(Cli, ParameterFilesAreRepeatableInOrderForRunAndSweep) {
  const auto run = std::get<RunCommand>(
      parse({"run", "s.ssp", "--parameters", "a.ssv", "--set", "c.v=1", "--parameters=b.ssv"}));
  EXPECT_EQ(run.options.systemFile, "s.ssp");
  EXPECT_EQ(run.options.parameterFiles, (std::vector<std::filesystem::path>{"a.ssv", "b.ssv"}));
  EXPECT_EQ(run.options.assignments, (std::vector<std::string>{"c.v=1"}));
  const auto sweep = std::get<SweepCommand>(parse({"sweep", "s.ssd", "--vary", "c.v=1,2", "--parameters", "a.ssv"}));
  EXPECT_EQ(sweep.run.parameterFiles, (std::vector<std::filesystem::path>{"a.ssv"}));
  EXPECT_EQ(error({"run", "s.ssd", "--parameters"}), "--parameters needs a value (see 'flexarm run --help')");
  EXPECT_NE(runUsage().find("--parameters FILE.ssv"), std::string::npos);
  EXPECT_NE(runUsage().find("C.V"), std::string::npos);
}

TEST(Cli, SweepTakesItsOptionsAndTheRunOptions) {
  const auto sweep = std::get<SweepCommand>(
      parse({"sweep", "s.ssd", "--vary", "p.m=0:0.01:0.1", "--vary=p.i=1,2", "--sample", "p.d=normal(0,1)",
             "--cases", "5", "--seed", "7", "--metric", "a=final(p.x)", "-o", "study.csv", "--per-case-results",
             "cases", "-j3", "--isolate", "--case-timeout", "2.5", "--shard", "1/4", "--resume", "--stop", "2",
             "--set", "c.k=1", "--no-simulation"}));
  EXPECT_EQ(sweep.run.systemFile, "s.ssd");
  EXPECT_EQ(sweep.vary, (std::vector<std::string>{"p.m=0:0.01:0.1", "p.i=1,2"}));
  EXPECT_EQ(sweep.samples, (std::vector<std::string>{"p.d=normal(0,1)"}));
  EXPECT_EQ(sweep.cases, 5);
  EXPECT_EQ(sweep.seed, 7u);
  EXPECT_EQ(sweep.metrics, (std::vector<std::string>{"a=final(p.x)"}));
  EXPECT_EQ(sweep.output, std::filesystem::path("study.csv"));
  EXPECT_EQ(sweep.perCaseResults, std::filesystem::path("cases"));
  EXPECT_EQ(sweep.jobs, 3);
  EXPECT_TRUE(sweep.isolate);
  EXPECT_EQ(sweep.caseTimeout, 2.5);
  EXPECT_EQ(sweep.shard, (std::pair<long, long>{1, 4}));
  EXPECT_TRUE(sweep.resume);
  EXPECT_TRUE(sweep.noSimulation);
  EXPECT_EQ(sweep.run.stopTime, 2.0);
  EXPECT_EQ(sweep.run.assignments, (std::vector<std::string>{"c.k=1"}));
  EXPECT_EQ(std::get<SweepCommand>(parse({"sweep", "s.ssd", "-j", "2"})).jobs, 2);
  const auto merge = std::get<SweepCommand>(parse({"sweep", "--merge", "all.csv", "a.csv", "b.csv"}));
  EXPECT_EQ(merge.mergeOutput, std::filesystem::path("all.csv"));
  EXPECT_EQ(merge.mergeShards, (std::vector<std::filesystem::path>{"a.csv", "b.csv"}));
}

TEST(Cli, SweepMistakesNameTheOptionAndTheAllowedRange) {
  EXPECT_EQ(error({"sweep", "s.ssd", "--shard", "4/4"}), "--shard '4/4': the slice i must be below N (0 <= i < N)");
  EXPECT_EQ(error({"sweep", "s.ssd", "--shard", "2"}), "--shard '2': expected i/N, 0 <= i < N");
  EXPECT_EQ(error({"sweep", "s.ssd", "--case-timeout", "3"}),
            "--case-timeout goes with --isolate (threads cannot be stopped)");
  EXPECT_EQ(error({"sweep", "s.ssd", "--sample", "p.m=uniform(0,1)"}),
            "--sample needs --cases N (the number of Monte Carlo draws)");
  EXPECT_EQ(error({"sweep", "s.ssd", "--cases", "3"}), "--cases N goes with --sample");
  EXPECT_NE(error({"sweep", "s.ssd", "-j", "0"}).find("-j"), std::string::npos);
  EXPECT_NE(error({"sweep", "s.ssd", "-j0"}).find("-j"), std::string::npos);
  EXPECT_EQ(error({"sweep", "--merge", "all.csv"}),
            "--merge OUT.csv needs the shard files to merge (see 'flexarm sweep --help')");
  EXPECT_EQ(error({"sweep"}), "'flexarm sweep' needs a system file (see 'flexarm sweep --help')");
}

TEST(Cli, PackTakesOneSystemAndAnOptionalOutput) {
  const auto pack = std::get<PackCommand>(parse({"pack", "s.ssd", "-o", "out.ssp"}));
  EXPECT_EQ(pack.system, "s.ssd");
  EXPECT_EQ(pack.output, std::filesystem::path("out.ssp"));
  EXPECT_EQ(std::get<PackCommand>(parse({"pack", "--output=x.ssp", "s.ssd"})).output, std::filesystem::path("x.ssp"));
  EXPECT_EQ(std::get<PackCommand>(parse({"pack", "s.ssd"})).output, std::nullopt);
  EXPECT_EQ(std::get<PackCommand>(parse({"pack", "--", "-odd.ssd"})).system, "-odd.ssd");
  EXPECT_EQ(error({"pack"}), "'flexarm pack' needs a system file (see 'flexarm pack --help')");
  EXPECT_EQ(error({"pack", "a.ssd", "b.ssd"}),
            "'flexarm pack' takes one system file; 'b.ssd' is one too many (see 'flexarm pack --help')");
  EXPECT_EQ(error({"pack", "a.ssd", "--force"}), "unknown option '--force' for 'flexarm pack' (see 'flexarm pack --help')");
  EXPECT_EQ(error({"pack", "a.ssd", "-o"}), "-o needs a value (see 'flexarm pack --help')");
  EXPECT_EQ(std::get<HelpCommand>(parse({"help", "pack"})).text, packUsage());
  EXPECT_EQ(std::get<HelpCommand>(parse({"pack", "s.ssd", "--help"})).text, packUsage());
  EXPECT_NE(mainUsage().find("pack SYSTEM.ssd"), std::string::npos);
}

}  // namespace
}  // namespace flexarm::master

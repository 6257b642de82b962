#include "tools/sweep/sweep_command.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "common/error.hpp"
#include "tools/master/interrupt.hpp"
#include "tools/master/progress_bar.hpp"
#include "tools/sweep/case_runner.hpp"
#include "tools/sweep/isolated_workers.hpp"
#include "tools/sweep/mpi_study.hpp"
#include "tools/sweep/study.hpp"

namespace flexarm::sweep {
namespace {

constexpr int kExitInterrupted = 130;

CasePlan planOf(const master::SweepCommand& c) {
  std::vector<std::string> fileParameters;
  std::vector<std::vector<std::string>> fileRows;
  if (c.casesFile) {
    CasesFile file = readCasesFile(*c.casesFile);
    fileParameters = std::move(file.parameters);
    fileRows = std::move(file.rows);
  }
  std::vector<GridAxis> grid;
  for (const std::string& v : c.vary) grid.push_back(parseGridAxis(v));
  std::vector<Sampled> samples;
  for (const std::string& s : c.samples) samples.push_back(parseSampled(s));
  return CasePlan(std::move(fileParameters), std::move(fileRows), std::move(grid), std::move(samples),
                  c.cases.value_or(1), c.seed.value_or(0));
}

std::string duration(double seconds) {
  char text[32];
  if (seconds < 120) std::snprintf(text, sizeof text, "%.0f s", seconds);
  else std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
  return text;
}

}  // namespace

CaseWorkerFactory caseWorkers(const master::SweepCommand& command, const master::LoadedSystem& system,
                              const StudySpec& spec) {
  // An FMU that can be instantiated only once per process runs in worker processes too, one
  // instance each, a fresh process wherever a case would need a second instance.
  if (command.isolate || instantiatedOnlyOncePerProcess(system))
    return processWorkers(spec.plan, spec.cases.metrics.size(), command.caseTimeout);
  return [&system, &spec] { return inProcessWorker(system, spec.plan, spec.cases); };
}

StudySpec studySpecOf(const master::SweepCommand& command, const master::LoadedSystem& system) {
  StudySpec spec;
  spec.plan = planOf(command);
  spec.cases.run = command.run;
  spec.cases.parameters = spec.plan.parameters();
  spec.cases.simulate = !command.noSimulation;
  spec.cases.perCaseResults = command.perCaseResults;
  for (const std::string& m : command.metrics) spec.cases.metrics.push_back(parseMetric(m));
  if (spec.cases.metrics.empty()) {
    spec.cases.metrics = defaultMetrics(system, !command.noSimulation);
  }
  checkMetrics(spec.cases.metrics, system, spec.cases.simulate);
  for (const std::string& p : spec.cases.parameters) system.resolve(p);  // names every unknown parameter
  spec.output = command.output.value_or(std::filesystem::path(command.run.systemFile.stem().string() + "_sweep.csv"));
  spec.resume = command.resume;
  spec.shard = command.shard;
  const unsigned cores = std::thread::hardware_concurrency();
  spec.jobs = command.jobs.value_or(cores == 0 ? 1 : static_cast<int>(cores));
  return spec;
}

int runSweepCommand(const master::SweepCommand& command) {
  if (command.mergeOutput) {
    const std::string merged = mergeShards(command.mergeShards);
    std::ofstream out(*command.mergeOutput, std::ios::binary);
    if (!out || !(out << merged) || !out.flush())
      throw Error(ErrorCode::Io, "cannot write '" + command.mergeOutput->string() + "'");
    if (!command.quiet)
      std::printf("merged %zu shards into %s\n", command.mergeShards.size(), command.mergeOutput->string().c_str());
    return 0;
  }
  if (isWorkerProcess()) return runWorkerProcess(command);
  MpiSession mpi;
  const master::InterruptGuard guard;
  if (mpi.rank() > 0) {
    // A rank that cannot load the system or the study tells rank 0 why instead of ending the job.
    std::optional<master::LoadedSystem> system;
    std::optional<StudySpec> spec;
    runMpiWorker(mpi, [&] {
      system.emplace(master::loadSystem(command.run.systemFile));
      spec.emplace(studySpecOf(command, *system));
      spec->cases.interrupt = &master::InterruptGuard::flag();
      return caseWorkers(command, *system, *spec)();
    });
    return 0;
  }
  const master::LoadedSystem system = master::loadSystem(command.run.systemFile);
  StudySpec spec = studySpecOf(command, system);
  spec.cases.interrupt = &master::InterruptGuard::flag();
  StudyHooks hooks;
  hooks.interrupt = spec.cases.interrupt;
  const bool showProgress = !command.quiet && master::ProgressBar::isTerminal(stderr);
  if (showProgress) {
    hooks.progress = [](const StudyProgress& p) {
      const double rate = p.seconds > 0 ? static_cast<double>(p.done) / p.seconds : 0.0;
      const double left = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0.0;
      std::fprintf(stderr, "\r%ld/%ld cases, %ld failed, %.3g cases/s, %s left   ", p.done, p.total, p.failed, rate,
                   duration(left).c_str());
      std::fflush(stderr);
    };
  }
  hooks.workers = caseWorkers(command, system, spec);
  if (mpi.size() > 1) {
    hooks.executor = [&](const std::vector<long>& cases, const std::function<void(long, std::string)>& sink) {
      runMpiCoordinator(mpi, hooks.workers, cases, sink, hooks.interrupt);
    };
  }
  const StudyReport report = runStudy(system, spec, hooks);
  if (showProgress) std::fputs("\n", stderr);
  if (!command.quiet) {
    std::printf("study %s: %ld cases", report.id.c_str(), report.cases);
    if (report.resumed > 0) std::printf(" (%ld taken over from the file)", report.resumed);
    std::printf(", %ld run, %ld failed, in %.3g s (%.3g cases/s); %s\n", report.ran, report.failed, report.seconds,
                report.seconds > 0 ? static_cast<double>(report.ran) / report.seconds : 0.0, spec.output.string().c_str());
  }
  if (report.interrupted) {
    std::fflush(stdout);
    std::fprintf(stderr, "flexarm: interrupted; %s holds the %ld cases done (--resume continues)\n",
                 spec.output.string().c_str(), report.resumed + report.ran);
    return kExitInterrupted;
  }
  return 0;
}

}  // namespace flexarm::sweep

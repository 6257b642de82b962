#include "tools/sweep/study.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "common/error.hpp"
#include "common/path_text.hpp"
#include "common/number_text.hpp"
#include "modelDescription/sha1.hpp"

namespace flexarm::sweep {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Writes the rows of `order` in that order, each as soon as it and every one before it are there;
// at the end (or when interrupted) the rest that are there, still in order.
class OrderedWriter {
 public:
  OrderedWriter(const std::filesystem::path& file, const std::string& header, std::vector<long> order,
                std::map<long, std::string> ready)
      : file_(file), order_(std::move(order)), pending_(std::move(ready)) {
    stream_ = openFile(file_, "wb");
    if (stream_ == nullptr)
      throw Error(ErrorCode::Io, "cannot write the study file '" + file_.string() + "': " + std::strerror(errno));
    write(header);
    advance();
  }
  ~OrderedWriter() {
    if (stream_ != nullptr) std::fclose(stream_);
  }
  OrderedWriter(const OrderedWriter&) = delete;
  OrderedWriter& operator=(const OrderedWriter&) = delete;

  void add(long index, std::string row) {
    pending_[index] = std::move(row);
    advance();
  }
  void finish() {
    for (auto& [index, row] : pending_) write(row + "\n");  // gaps only after an interruption
    pending_.clear();
    if (std::fclose(stream_) != 0) {
      stream_ = nullptr;
      throw Error(ErrorCode::Io, "error while writing '" + file_.string() + "'");
    }
    stream_ = nullptr;
  }

 private:
  void advance() {
    bool wrote = false;
    while (next_ < order_.size()) {
      const auto it = pending_.find(order_[next_]);
      if (it == pending_.end()) break;
      write(it->second + "\n");
      pending_.erase(it);
      ++next_;
      wrote = true;
    }
    if (wrote) std::fflush(stream_);  // a row per case: the file shows the study's progress
  }
  void write(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), stream_) != text.size())
      throw Error(ErrorCode::Io, "error while writing '" + file_.string() + "': " + std::strerror(errno));
  }

  std::filesystem::path file_;
  std::FILE* stream_ = nullptr;
  std::vector<long> order_;
  std::size_t next_ = 0;
  std::map<long, std::string> pending_;
};

void runInThreads(const CaseWorkerFactory& makeWorker, int jobs, const std::atomic<bool>* interrupt,
                  const std::vector<long>& cases, const std::function<void(long, std::string)>& finished) {
  std::atomic<std::size_t> next{0};
  std::mutex errorLock;
  std::exception_ptr error;
  const auto interrupted = [&] { return interrupt != nullptr && interrupt->load(); };
  const auto worker = [&] {
    try {
      const std::unique_ptr<CaseWorker> caseWorker = makeWorker();
      for (std::size_t position = next++; position < cases.size(); position = next++) {
        if (interrupted()) return;
        const long index = cases[position];
        std::string row = caseWorker->row(index);
        // A case stopped by the interrupt did not finish: it is left to --resume.
        if (!rowIsOk(row) && interrupted()) return;
        finished(index, std::move(row));
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(errorLock);
      if (!error) error = std::current_exception();
    }
  };
  const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), cases.size());
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < count; ++t) threads.emplace_back(worker);
  if (count > 0) worker();  // this thread works too
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

std::string studyId(const StudySpec& spec, const master::LoadedSystem& system) {
  std::ostringstream s;
  s << "flexarm sweep study 1\n" << spec.plan.canonical();
  for (const Metric& m : spec.cases.metrics)
    s << "metric " << m.name << ' ' << static_cast<int>(m.kind) << ' ' << m.variable << ' ' << shortestNumber(m.from)
      << ' ' << shortestNumber(m.to) << ' ' << static_cast<int>(m.figure) << '\n';
  const master::MasterSettings settings = master::resolveSettings(spec.cases.run, system);
  s << "run " << shortestNumber(settings.startTime) << ' ' << shortestNumber(settings.stopTime) << ' '
    << shortestNumber(settings.stepSize) << ' ' << toString(settings.algorithm) << ' '
    << (settings.tolerance ? shortestNumber(*settings.tolerance) : "-") << ' ' << settings.loopSolving << ' '
    << spec.cases.simulate << '\n';
  for (const std::string& a : spec.cases.run.assignments) s << "set " << a << '\n';
  for (const auto& [component, m] : spec.cases.run.stepMultiples) s << "multiple " << component << ' ' << m << '\n';
  for (const master::SystemComponent& c : system.components)
    s << "component " << c.name << ' ' << c.description().guid << ' ' << c.stepMultiple << '\n';
  return md::toHex(md::sha1(s.str()));
}

StudyHeader studyHeader(const StudySpec& spec, const master::LoadedSystem& system) {
  StudyHeader header;
  header.id = studyId(spec, system);
  header.cases = spec.plan.count();
  header.columns = spec.plan.parameters();
  for (const Metric& m : spec.cases.metrics) header.columns.push_back(m.name);
  header.columns.push_back("status");
  header.columns.push_back("error");
  return header;
}

StudyReport runStudy(const master::LoadedSystem& system, const StudySpec& spec, const StudyHooks& hooks) {
  const auto start = std::chrono::steady_clock::now();
  StudyReport report;
  StudyHeader header = studyHeader(spec, system);
  header.shard = spec.shard;
  report.id = header.id;
  std::vector<long> mine;
  for (long i = 0; i < spec.plan.count(); ++i)
    if (!spec.shard || i % spec.shard->second == spec.shard->first) mine.push_back(i);
  report.cases = static_cast<long>(mine.size());

  std::map<long, std::string> previous;
  std::error_code ignored;
  if (spec.resume && std::filesystem::exists(spec.output, ignored)) {
    StudyFile done = readStudyFile(spec.output);
    if (done.header.id != header.id || done.header.shard != header.shard || done.header.columns != header.columns)
      throw Error(ErrorCode::InvalidArgument, "--resume: " + spec.output.string() + " holds study " + done.header.id +
                                                   ", not this one (" + header.id +
                                                   "): the options, the cases or the FMUs differ");
    previous = std::move(done.rows);
  }
  report.resumed = static_cast<long>(previous.size());
  std::vector<long> toRun;
  for (const long i : mine)
    if (!previous.count(i)) toRun.push_back(i);

  CaseRunner probe(system, spec.cases);  // the settings all cases share, checked before any output
  if (spec.cases.perCaseResults) {
    std::error_code failed;
    std::filesystem::create_directories(*spec.cases.perCaseResults, failed);
    if (failed)
      throw Error(ErrorCode::Io, "--per-case-results: cannot create the folder '" + spec.cases.perCaseResults->string() +
                                     "': " + failed.message());
  }
  const std::filesystem::path target =
      spec.resume ? std::filesystem::path(spec.output.string() + ".partial") : spec.output;
  OrderedWriter writer(target, headerText(header), mine, std::move(previous));
  std::mutex lock;
  StudyProgress progress;
  progress.total = static_cast<long>(toRun.size());
  const auto finished = [&](long index, std::string row) {
    const std::lock_guard<std::mutex> guard(lock);
    const bool ok = rowIsOk(row);
    writer.add(index, std::move(row));
    ++progress.done;
    if (!ok) ++progress.failed;
    progress.seconds = secondsSince(start);
    if (hooks.progress) hooks.progress(progress);
  };
  if (hooks.executor) {
    hooks.executor(toRun, finished);
  } else {
    const CaseWorkerFactory inProcess = [&] { return inProcessWorker(system, spec.plan, spec.cases); };
    runInThreads(hooks.workers ? hooks.workers : inProcess, spec.jobs, hooks.interrupt, toRun, finished);
  }
  writer.finish();
  if (spec.resume) std::filesystem::rename(target, spec.output);
  report.ran = progress.done;
  report.failed = progress.failed;
  report.interrupted = progress.done < progress.total;
  report.seconds = secondsSince(start);
  return report;
}

}  // namespace flexarm::sweep

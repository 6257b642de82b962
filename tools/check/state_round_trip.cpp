#include "tools/check/state_round_trip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>

#include "common/number_text.hpp"
#include "tools/check/row_difference.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {
namespace {

std::string relative(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  return text;
}

std::string cell(const RowDifference& d) {
  return "'" + d.variable + "' at t = " + formatTime(d.time) + ": " + shortestNumber(d.second) + " instead of " +
         shortestNumber(d.first);
}

// The finding for a repeat of the window, or nothing when it is the first run bit for bit.
std::optional<Finding> judgeRepeat(const RelativeDifference& d, std::size_t firstRows, std::size_t repeatRows,
                                   const std::string& rule, const std::string& location, const std::string& what) {
  if (repeatRows != firstRows)
    return errorFinding(rule, "2.1.8", location,
                        what + " gives " + std::to_string(repeatRows) + " rows instead of " +
                            std::to_string(firstRows));
  if (d.identical()) return std::nullopt;
  const RowDifference& at = d.largestAt();
  // Relative to the larger of the value and the variable's largest magnitude in the first run.
  const std::string largest = cell(at) + ", " + relative(d.largest()) + " relative to " +
                              shortestNumber(std::max(d.scaleOf(at.variable), std::abs(at.second)));
  if (d.largest() <= kStateRestoreTolerance)
    return warningFinding(
        rule, "2.1.8", location,
        what + " repeats the first to within " + relative(d.largest()) + " relative, not bit for bit: the largest "
            "difference is " + largest + " (a warning: within " + relative(kStateRestoreTolerance) +
            " relative, the accuracy a variable-step solver inside the FMU works to when it restarts at the "
            "restored state, the simulation continues; section 2.1.8's \"all values that are needed to continue a "
            "simulation\" would make it bit for bit, which --strict asks for)");
  return errorFinding(rule, "2.1.8", location,
                      what + " differs from the first: " + cell(*d.firstDifference()) +
                          " (the first difference); the largest difference is " + largest +
                          ", beyond the " + relative(kStateRestoreTolerance) +
                          " relative a solver's tolerance explains: the state was not restored");
}

// The first run's rows, one after the other in one block (a vector per row would double the
// memory the window takes).
class KeptRows {
 public:
  explicit KeptRows(std::size_t width, std::size_t rows) : width_(width) { values_.reserve(width * rows); }
  void push(const std::vector<double>& row) {
    if (row.size() == width_) values_.insert(values_.end(), row.begin(), row.end());
  }
  std::size_t size() const { return values_.size() / width_; }
  std::span<const double> operator[](std::size_t r) const { return {values_.data() + r * width_, width_}; }

 private:
  std::size_t width_;
  std::vector<double> values_;
};

// The first m steps, without recording.
bool runTo(FmuSession& session, const ExperimentPlan& plan, long m, ChildChannel& channel) {
  const auto& f = session.functions();
  for (long k = 0; k < m; ++k) {
    const double t = plan.time(k);
    if (!session.setInputs(t)) return false;
    channel.progress("fmi2DoStep", t);
    const fmi2Status status = f.doStep(session.component(), t, plan.stepFrom(k), fmi2False);
    if (status == fmi2Discard) return false;  // the default run reports the discard
    if (!session.checked(status, [&] { return "fmi2DoStep(t = " + formatTime(t) + ")"; }, "4.2.2")) return false;
  }
  return true;
}

// The window once more, each row compared with the first run's; the rows it gave, or nullopt
// when it did not complete (a discard included: the default run reports it).
std::optional<std::size_t> repeatWindow(FmuSession& session, const StateWindow& window, const KeptRows& first,
                                        RelativeDifference& difference) {
  std::size_t r = 0;
  const FmuSession::RunEnd end = session.run(
      window.middle,
      [&](const std::vector<double>& row, ReadPoint) {
        if (r < first.size()) difference.compare(first[r], row);
        ++r;
      },
      false, readsOf(DriveMode::Master), window.last);
  if (end != FmuSession::RunEnd::Completed) return std::nullopt;
  return r;
}

RelativeDifference comparerFor(const KeptRows& first, const std::vector<VariableRef>& recorded) {
  RelativeDifference d(recorded);
  for (std::size_t r = 0; r < first.size(); ++r) d.observeFirst(first[r]);
  return d;
}

void reportIf(const std::optional<Finding>& finding, ChildChannel& channel) {
  if (finding) channel.finding(*finding);
}

}  // namespace

StateWindow stateWindow(const ExperimentPlan& plan, std::size_t recordedVariables) {
  StateWindow w;
  w.middle = plan.steps / 2;
  // A run in the master drive from t_m to t_last gives a row before each step and one at t_last.
  const std::size_t fits = std::max<std::size_t>(2, kMaxKeptStateValues / (recordedVariables + 1));
  const auto all = static_cast<std::size_t>(plan.steps - w.middle) + 1;
  w.rows = std::min(all, fits);
  w.last = w.middle + static_cast<long>(w.rows) - 1;
  return w;
}

void checkStateRoundTrip(const RuntimeTarget& target, ChildChannel& channel) {
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi2Functions f = importer::resolveFmi2Functions(library);
  CheckerCallbacks callbacks("flexarm-check-state");
  FmuSession session(f, target, callbacks, channel);
  const auto finish = [&] { reportLogging(callbacks.log(), target.description, channel); };
  if (!session.instantiate("flexarm-check-state", false) || !session.initialise()) return finish();
  const ExperimentPlan& plan = target.plan;
  const StateWindow window = stateWindow(plan, target.recorded.size());
  if (!runTo(session, plan, window.middle, channel)) return finish();
  const std::string at = " at t = " + formatTime(plan.time(window.middle));

  fmi2FMUstate saved = nullptr;
  channel.progress("fmi2GetFMUstate" + at);
  if (!session.check(f.getFMUstate(session.component(), &saved), "fmi2GetFMUstate" + at, "2.1.8")) return finish();
  KeptRows first(target.recorded.size() + 1, window.rows);
  if (session.run(window.middle, [&](const std::vector<double>& row, ReadPoint) { first.push(row); }, false,
                  readsOf(DriveMode::Master), window.last) != FmuSession::RunEnd::Completed)
    return finish();

  channel.progress("fmi2SetFMUstate");
  if (!session.check(f.setFMUstate(session.component(), saved), "fmi2SetFMUstate (the state of" + at + ")", "2.1.8"))
    return finish();
  {
    RelativeDifference d = comparerFor(first, target.recorded);
    if (const auto rows = repeatWindow(session, window, first, d))
      reportIf(judgeRepeat(d, first.size(), *rows, "state-round-trip", "fmi2SetFMUstate",
                         "the run from the state saved" + at),
             channel);
  }

  if (target.description.coSimulation->canSerializeFMUstate) {
    std::size_t size = 0;
    channel.progress("fmi2SerializedFMUstateSize");
    if (!session.check(f.serializedFMUstateSize(session.component(), saved, &size), "fmi2SerializedFMUstateSize",
                       "2.1.8"))
      return finish();
    std::vector<fmi2Byte> bytes(size);
    channel.progress("fmi2SerializeFMUstate");
    if (!session.check(f.serializeFMUstate(session.component(), saved, bytes.data(), size), "fmi2SerializeFMUstate",
                       "2.1.8"))
      return finish();
    fmi2FMUstate restored = nullptr;
    channel.progress("fmi2DeSerializeFMUstate");
    if (!session.check(f.deSerializeFMUstate(session.component(), bytes.data(), size, &restored),
                       "fmi2DeSerializeFMUstate", "2.1.8") ||
        !session.check(f.setFMUstate(session.component(), restored), "fmi2SetFMUstate (deserialised)", "2.1.8"))
      return finish();
    {
      RelativeDifference d = comparerFor(first, target.recorded);
      if (const auto rows = repeatWindow(session, window, first, d))
        reportIf(judgeRepeat(d, first.size(), *rows, "state-serialization", "fmi2DeSerializeFMUstate",
                           "the run from the deserialised state"),
               channel);
    }
    channel.progress("fmi2FreeFMUstate");
    session.check(f.freeFMUstate(session.component(), &restored), "fmi2FreeFMUstate", "2.1.8");

    // A second instance, initialised the same way, continues from the serialised bytes.
    FmuSession other(f, target, callbacks, channel);
    if (other.instantiate("flexarm-check-state-2", false) && other.initialise()) {
      fmi2FMUstate copied = nullptr;
      channel.progress("fmi2DeSerializeFMUstate in a second instance");
      if (other.check(f.deSerializeFMUstate(other.component(), bytes.data(), size, &copied),
                      "fmi2DeSerializeFMUstate (second instance)", "2.1.8") &&
          other.check(f.setFMUstate(other.component(), copied), "fmi2SetFMUstate (second instance)", "2.1.8")) {
        RelativeDifference d = comparerFor(first, target.recorded);
        if (const auto rows = repeatWindow(other, window, first, d))
          reportIf(judgeRepeat(d, first.size(), *rows, "state-serialization", "fmi2DeSerializeFMUstate (second instance)",
                             "the run of a second instance from the serialised state"),
                 channel);
        channel.progress("fmi2FreeFMUstate (second instance)");
        other.check(f.freeFMUstate(other.component(), &copied), "fmi2FreeFMUstate (second instance)", "2.1.8");
      }
    }
  }
  channel.progress("fmi2FreeFMUstate");
  session.check(f.freeFMUstate(session.component(), &saved), "fmi2FreeFMUstate", "2.1.8");
  finish();
}

}  // namespace flexarm::check

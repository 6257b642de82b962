#include "tools/sweep/metric.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "common/error.hpp"
#include "tools/sweep/csv_fields.hpp"

namespace flexarm::sweep {
namespace {

[[noreturn]] void invalidMetric(const std::string& message) { throw Error(ErrorCode::InvalidArgument, message); }

struct MoveName {
  const char* name;
  MoveFigure figure;
};
constexpr MoveName kMoveNames[] = {{"rise", MoveFigure::Rise},
                                   {"settling", MoveFigure::Settling},
                                   {"overshoot", MoveFigure::Overshoot},
                                   {"finalError", MoveFigure::FinalError},
                                   {"residualVibration", MoveFigure::ResidualVibration},
                                   {"peakTorque", MoveFigure::PeakTorque},
                                   {"controlEnergy", MoveFigure::ControlEnergy}};

double asNumber(const master::Value& v) {
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const int* i = std::get_if<int>(&v)) return static_cast<double>(*i);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  return std::numeric_limits<double>::quiet_NaN();
}

bool isSeries(MetricKind k) { return k != MetricKind::Value && k != MetricKind::Move; }

}  // namespace

Metric parseMetric(const std::string& text) {
  // NAME=EXPR, or EXPR alone, which is then its own name ("settling", "max(plant.hubAngle)").
  const std::size_t equals = text.find('=');
  if (equals == 0) invalidMetric("--metric '" + text + "': expected NAME=EXPR or EXPR");
  Metric m;
  m.name = trimmed(equals == std::string::npos ? text : text.substr(0, equals));
  if (m.name.empty() || m.name.find_first_of(",\"\r\n") != std::string::npos)
    invalidMetric("--metric '" + text + "': the name must be a plain word, without commas or quotes (NAME=EXPR)");
  const std::string expression = trimmed(equals == std::string::npos ? text : text.substr(equals + 1));
  for (const MoveName& move : kMoveNames) {
    if (expression == move.name) {
      m.kind = MetricKind::Move;
      m.figure = move.figure;
      return m;
    }
  }
  const std::size_t open = expression.find('(');
  if (open == std::string::npos || expression.back() != ')')
    invalidMetric("--metric '" + text + "': '" + expression +
            "' is not final(C.V), min(C.V), max(C.V), ptp(C.V), mean(C.V,T0,T1), value(C.V) or a move metric "
            "(rise, settling, overshoot, finalError, residualVibration, peakTorque, controlEnergy)");
  const std::string function = trimmed(expression.substr(0, open));
  std::string inside = expression.substr(open + 1, expression.size() - open - 2);
  if (function == "mean") {
    const std::size_t c1 = inside.find(','), c2 = c1 == std::string::npos ? c1 : inside.find(',', c1 + 1);
    if (c2 == std::string::npos) invalidMetric("--metric '" + text + "': mean(C.V,T0,T1) needs a variable and a window");
    char* end = nullptr;
    const std::string t0 = trimmed(inside.substr(c1 + 1, c2 - c1 - 1)), t1 = trimmed(inside.substr(c2 + 1));
    m.from = std::strtod(t0.c_str(), &end);
    const bool fromOk = !t0.empty() && end == t0.c_str() + t0.size();
    m.to = std::strtod(t1.c_str(), &end);
    const bool toOk = !t1.empty() && end == t1.c_str() + t1.size();
    if (!fromOk || !toOk || !std::isfinite(m.from) || !std::isfinite(m.to) || !(m.from <= m.to))
      invalidMetric("--metric '" + text + "': the window T0, T1 must be finite numbers with T0 <= T1");
    inside = inside.substr(0, c1);
    m.kind = MetricKind::Mean;
  } else if (function == "final") {
    m.kind = MetricKind::Final;
  } else if (function == "min") {
    m.kind = MetricKind::Minimum;
  } else if (function == "max") {
    m.kind = MetricKind::Maximum;
  } else if (function == "ptp") {
    m.kind = MetricKind::PeakToPeak;
  } else if (function == "value") {
    m.kind = MetricKind::Value;
  } else {
    invalidMetric("--metric '" + text + "': unknown function '" + function + "' (final, min, max, ptp, mean, value)");
  }
  m.variable = trimmed(inside);
  if (m.variable.find('.') == std::string::npos)
    invalidMetric("--metric '" + text + "': '" + m.variable + "' is not component.variable");
  return m;
}

std::vector<Metric> defaultMetrics(const master::LoadedSystem& system, bool simulated) {
  std::vector<Metric> metrics;
  if (simulated && system.annotations.move) {
    for (const MoveName& move : kMoveNames) metrics.push_back({move.name, MetricKind::Move, {}, 0, 0, move.figure});
    return metrics;
  }
  // Without a move: the final value of every output; without simulation: every calculated
  // parameter (the plant's frequencies, the controllers' design figures), as value(C.V).
  const md::Causality wanted = simulated ? md::Causality::Output : md::Causality::CalculatedParameter;
  for (std::size_t c = 0; c < system.components.size(); ++c) {
    const auto& variables = system.components[c].description().modelVariables;
    for (std::uint32_t i = 1; i <= variables.size(); ++i) {
      if (variables[i - 1].causality != wanted) continue;
      const std::string name = system.nameOf({c, i});
      if (simulated) metrics.push_back({"final(" + name + ")", MetricKind::Final, name});
      else metrics.push_back({name, MetricKind::Value, name});
    }
  }
  return metrics;
}

void checkMetrics(const std::vector<Metric>& metrics, const master::LoadedSystem& system, bool simulated) {
  if (metrics.empty()) invalidMetric(simulated ? "the study has no metric (the system declares no move and has no output)"
                      : "the study has no metric (no component has a calculated parameter)");
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const Metric& m = metrics[i];
    for (std::size_t j = 0; j < i; ++j)
      if (metrics[j].name == m.name) invalidMetric("--metric: the name '" + m.name + "' is used twice");
    if (m.kind == MetricKind::Move && !system.annotations.move)
      invalidMetric("--metric " + m.name + ": the system declares no move (org.flexarm.metrics annotation)");
    if (!simulated && m.kind != MetricKind::Value)
      invalidMetric("--metric " + m.name + ": needs a simulation; with --no-simulation only value(C.V) can be computed");
    if (m.kind != MetricKind::Move) {
      try {
        system.resolve(m.variable);
      } catch (const Error& error) {
        invalidMetric("--metric " + m.name + ": " + error.what());
      }
    }
  }
}

MetricCollector::MetricCollector(const master::LoadedSystem& system, std::vector<Metric> metrics)
    : system_(system), metrics_(std::move(metrics)) {
  std::vector<master::VariableRef> values;
  for (const Metric& m : metrics_) {
    seriesOfMetric_.push_back(seriesVariables_.size());
    if (isSeries(m.kind)) {
      metricOfSeries_.push_back(seriesOfMetric_.size() - 1);
      seriesVariables_.push_back(system.resolve(m.variable));
    }
    if (m.kind == MetricKind::Value) values.push_back(system.resolve(m.variable));
  }
  if (!seriesVariables_.empty()) seriesRecorder_.emplace(system, seriesVariables_);
  if (!values.empty()) valueRecorder_.emplace(system, values);
  const bool usesMove = std::any_of(metrics_.begin(), metrics_.end(), [](const Metric& m) { return m.kind == MetricKind::Move; });
  if (usesMove && system.annotations.move) {
    const master::MoveAnnotation& a = *system.annotations.move;
    moveRecorder_.emplace(system, std::vector<master::VariableRef>{system.resolve(a.hubAngle), system.resolve(a.endPoint),
                                                                   system.resolve(a.torque)});
    moveSpecification_ = master::MoveSpecification{a.startAngle, a.targetAngle, a.moveStart, a.settlingBand, a.vibrationFrom};
  }
  series_.resize(seriesVariables_.size());
}

void MetricCollector::begin() {
  std::fill(series_.begin(), series_.end(), Series{});
  values_.clear();
  move_ = master::ResponseSeries{};
}

void MetricCollector::afterInitialisation(master::Master& m) {
  if (valueRecorder_) {
    valueRecorder_->read(m, scratch_);
    for (const master::Value& v : scratch_) values_.push_back(asNumber(v));
  }
  sample(m, m.currentTime());
}

void MetricCollector::sample(master::Master& m, double time) {
  if (seriesRecorder_) {
    seriesRecorder_->read(m, scratch_);
    for (std::size_t s = 0; s < series_.size(); ++s) {
      const double v = asNumber(scratch_[s]);
      Series& acc = series_[s];
      acc.lowest = acc.count == 0 ? v : std::min(acc.lowest, v);
      acc.highest = acc.count == 0 ? v : std::max(acc.highest, v);
      acc.last = v;
      ++acc.count;
      // The window's ends count when the time is on them up to rounding of t0 + k h.
      const Metric& spec = metrics_[metricOfSeries_[s]];
      const double slack = 1e-9 * std::max(1.0, std::abs(time));
      if (spec.kind == MetricKind::Mean && time >= spec.from - slack && time <= spec.to + slack) {
        acc.sum += v;
        ++acc.inWindow;
      }
    }
  }
  if (moveRecorder_) {
    moveRecorder_->read(m, scratch_);
    move_.time.push_back(time);
    move_.hubAngle.push_back(asNumber(scratch_[0]));
    move_.endPoint.push_back(asNumber(scratch_[1]));
    move_.torque.push_back(asNumber(scratch_[2]));
  }
}

std::vector<double> MetricCollector::results() const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::optional<master::MoveMetrics> move;
  if (moveRecorder_ && !move_.time.empty()) move = master::measureMove(move_, *moveSpecification_);
  std::vector<double> out;
  std::size_t value = 0;
  for (std::size_t i = 0; i < metrics_.size(); ++i) {
    const Metric& m = metrics_[i];
    const Series* s = isSeries(m.kind) ? &series_[seriesOfMetric_[i]] : nullptr;
    switch (m.kind) {
      case MetricKind::Final: out.push_back(s->count ? s->last : nan); break;
      case MetricKind::Minimum: out.push_back(s->count ? s->lowest : nan); break;
      case MetricKind::Maximum: out.push_back(s->count ? s->highest : nan); break;
      case MetricKind::PeakToPeak: out.push_back(s->count ? s->highest - s->lowest : nan); break;
      case MetricKind::Mean: out.push_back(s->inWindow ? s->sum / static_cast<double>(s->inWindow) : nan); break;
      case MetricKind::Value: out.push_back(value < values_.size() ? values_[value] : nan); ++value; break;
      case MetricKind::Move: {
        if (!move) {
          out.push_back(nan);
          break;
        }
        switch (m.figure) {
          case MoveFigure::Rise: out.push_back(move->riseTime); break;
          case MoveFigure::Settling: out.push_back(move->settlingTime); break;
          case MoveFigure::Overshoot: out.push_back(move->overshoot); break;
          case MoveFigure::FinalError: out.push_back(move->finalError); break;
          case MoveFigure::ResidualVibration: out.push_back(move->residualVibration); break;
          case MoveFigure::PeakTorque: out.push_back(move->peakTorque); break;
          case MoveFigure::ControlEnergy: out.push_back(move->controlEnergy); break;
        }
        break;
      }
    }
  }
  return out;
}

}  // namespace flexarm::sweep

#include "tools/master/run_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <numbers>

namespace flexarm::master {
namespace {

std::string number(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string padded(const std::string& text, std::size_t width) {
  return text + std::string(width > text.size() ? width - text.size() : 0, ' ');
}

}  // namespace

std::string formatSeconds(double seconds) { return number("%.6g", seconds) + " s"; }

std::string formatRunSummary(const RunReport& r) {
  std::string text;
  const auto line = [&](const std::string& key, const std::string& value) {
    text += padded(key, 14) + value + "\n";
  };
  line("system", r.systemName + " (" + r.systemFile.string() + ")");
  const double simulated = r.reachedTime - r.startTime;
  line("simulated", formatSeconds(r.startTime) + " to " + formatSeconds(r.reachedTime) + " (" +
                        formatSeconds(simulated) + "), base step " + formatSeconds(r.stepSize) +
                        ", " + std::to_string(r.steps) + " steps, " +
                        std::string(toString(r.algorithm)));
  if (r.endedBy) {
    line("ended", "at " + formatSeconds(r.reachedTime) + " of " + formatSeconds(r.stopTime) + ": component '" +
                      *r.endedBy +
                      (r.endedAfterStep ? "' asked to end the simulation after its step (terminateSimulation)"
                                        : "' discarded its step and asked to end the simulation (fmi2Terminated)"));
  }
  if (r.interrupted) {
    line("interrupted", "at " + formatSeconds(r.reachedTime) + " of " +
                            formatSeconds(r.stopTime) + " (" + std::to_string(r.steps) + " of " +
                            std::to_string(r.stepCount) + " steps)");
  }
  const std::string factor =
      r.wallSeconds > 0.0 ? number("%.3g", simulated / r.wallSeconds) : std::string("n/a");
  std::string wall = number("%.3g", r.wallSeconds) + " s, real-time factor " + factor + " (simulated time / wall time)";
  // The set-up (unpacking and loading the FMUs, initialising them) does not grow with the run.
  const double steps = r.wallSeconds - r.setupSeconds;
  if (r.setupSeconds > 0.0 && steps > 0.0)
    wall += "; set-up " + number("%.3g", r.setupSeconds) + " s, " + number("%.3g", simulated / steps) +
            " over the steps alone";
  line("wall time", wall);
  std::size_t nameWidth = 0, modelWidth = 0;
  for (const ComponentReport& c : r.components) {
    nameWidth = std::max(nameWidth, c.name.size());
    modelWidth = std::max(modelWidth, c.modelName.size());
  }
  for (std::size_t i = 0; i < r.components.size(); ++i) {
    const ComponentReport& c = r.components[i];
    std::string value = padded(c.name, nameWidth + 2) + padded(c.modelName, modelWidth + 2) +
                        "step " + formatSeconds(c.stepSize);
    if (c.stepMultiple > 1) {
      value += " (" + std::to_string(c.stepMultiple) + " base steps)";
    }
    line(i == 0 ? "components" : "", value);
  }
  if (r.loops > 0) {
    line("loops", std::to_string(r.loops) + " algebraic loop(s), " +
                      std::to_string(r.loopStatistics.solves) + " solves, at most " +
                      std::to_string(r.loopStatistics.mostIterations) +
                      " iterations, largest residual " +
                      number("%.2g", r.loopStatistics.largestResidual));
  }
  if (r.fmuWarnings > 0) {
    line("warnings", std::to_string(r.fmuWarnings) +
                         " FMU warning(s) (run with --verbose to see them)");
  }
  if (r.outputFile.empty()) {
    line("output", "none (--no-output)");
  } else {
    line("output", r.outputFile.string() + ": " + std::to_string(r.rows) + " rows, " +
                       std::to_string(r.columns) + " variables");
  }
  if (r.metrics) {
    const MoveMetrics& m = *r.metrics;
    constexpr double kDeg = 180.0 / std::numbers::pi;  // display only
    line("move", "rise " + number("%.3f", m.riseTime) + " s, settling " + number("%.3f", m.settlingTime) +
                     " s, overshoot " + number("%.3f", m.overshoot * kDeg) + " deg, final error " +
                     number("%.4f", m.finalError * kDeg) + " deg");
    line("", "residual end-point vibration " + number("%.3f", m.residualVibration * 1e3) + " mm peak to peak");
    line("", "peak torque " + number("%.3f", m.peakTorque) + " N m, control energy " +
                 number("%.5f", m.controlEnergy) + " N^2 m^2 s");
  }
  return text;
}

}  // namespace flexarm::master

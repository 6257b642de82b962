// The clocks of an FMI 3.0 instance: the sampled FMUs' time-based periodic input clocks (FMI 3.0
// section 2.2.8.2, intervalVariability fixed), each ticking at t_start + k T, T being the value of
// the parameter that holds its interval (the sample period), the instants at which the slave
// samples (model/sample_clock.hpp, whose tolerance they share).
//
// With eventModeUsed the importer is the source of the ticks: it activates a clock with
// fmi3SetClock in Event Mode at each tick, which the FMU refuses at any other time; a step from a
// tick that was not activated is refused, a step that would cross a tick returns early at it (or
// is refused when early return is not allowed), and a step that reaches a tick asks for Event
// Mode (eventHandlingNeeded). The sampled instant is then computed in that Event Mode from the
// inputs set there and committed by the step that leaves it, exactly as at an FMI 2.0
// communication point. Without Event Mode the FMU samples at its own instants (fmi3_instance.cpp).
#include <algorithm>
#include <cmath>

#include "common/number_text.hpp"
#include "fmu/fmi3_instance.hpp"
#include "fmu/fmi3_instance_calls.hpp"
#include "model/sample_clock.hpp"

namespace flexarm::fmu {

double Fmi3Instance::clockInterval(const md::Fmi3ExportVariable& clock) const {
  return inner_->slave().getReal(*clock.intervalElement);
}

std::optional<std::int64_t> Fmi3Instance::dueTick(std::size_t clock) const {
  model::SampleClock ticks(startTime_, clockInterval(*definition_.clocks()[clock]));
  ticks.restore(ticks_[clock].next);
  return ticks.due(inner_->time());
}

std::size_t Fmi3Instance::clockIndex(fmi3ValueReference vr, Fmi3Call call) const {
  const auto& clocks = definition_.clocks();
  for (std::size_t c = 0; c < clocks.size(); ++c)
    if (clocks[c]->valueReference == vr) return c;
  const md::Fmi3ExportVariable* v = definition_.variable(vr);
  throw refusal("value reference " + std::to_string(vr) +
                (v != nullptr ? " ('" + v->name + "') is not a clock"
                              : " is not a variable of " + definition_.modelIdentifier()) +
                (clocks.empty() ? std::string(": this FMU has no clocks") : std::string()) + " (" + toString(call) + ")");
}

Fmi3Instance::StepPlan Fmi3Instance::planStep(double t, double h) const {
  StepPlan plan{h};
  // A bad t or h is the generic instance's to refuse, with its message.
  if (!std::isfinite(t) || !std::isfinite(h) || !(h > 0.0)) return plan;
  const auto& clocks = definition_.clocks();
  for (std::size_t c = 0; c < clocks.size(); ++c) {
    const std::optional<std::int64_t> due = dueTick(c);
    if (due && !ticks_[c].activated)
      throw refusal("'" + clocks[c]->name + "' ticks at t = " + shortestNumber(inner_->time()) +
                    " s and was not activated: with eventModeUsed the importer activates an input clock at each of "
                    "its ticks with fmi3SetClock in Event Mode (section 2.2.8.2)");
    model::SampleClock ticks(startTime_, clockInterval(*clocks[c]));
    const std::int64_t nextIndex = due ? *due + 1 : ticks_[c].next;
    const double next = ticks.instant(nextIndex);
    const double end = t + plan.stepSize;
    if (!model::SampleClock::reached(end, next)) continue;  // the step ends before the tick
    if (std::abs(end - next) <= model::SampleClock::slack(next)) {
      plan.endsOnTick = true;  // lands on the tick (up to the rounding of t0 + k h against t0 + j T)
      continue;
    }
    if (!earlyReturnAllowed_)
      throw refusal("the step from " + shortestNumber(t) + " s to " + shortestNumber(t + h) + " s crosses the tick of '" +
                    clocks[c]->name + "' at " + shortestNumber(next) +
                    " s: with eventModeUsed the importer stops there to activate it (or allows early return)");
    plan.stepSize = next - t;  // return early at the tick (section 4.2.1, earlyReturn)
    plan.early = true;
    plan.endsOnTick = true;
  }
  return plan;
}

void Fmi3Instance::commitTicks() {
  // The step that leaves a tick commits it, as it commits the slave's sampled instant.
  for (std::size_t c = 0; c < ticks_.size(); ++c) {
    if (!ticks_[c].activated) continue;
    ticks_[c].next += 1;
    ticks_[c].activated = false;
  }
}

fmi3Status Fmi3Instance::getClock(const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[]) noexcept {
  return run(Fmi3Call::GetClock, false, [&]() -> fmi3Status {
    if (nvr > 0 && (vr == nullptr || values == nullptr)) throw refusal("valueReferences[] or values[] is NULL");
    if (nvr == 0) return fmi3OK;
    const std::size_t c = clockIndex(vr[0], Fmi3Call::GetClock);
    throw refusal("'" + definition_.clocks()[c]->name +
                  "' is an input clock: the importer activates it; fmi3GetClock is for output clocks (section 2.2.8.2)");
  });
}

fmi3Status Fmi3Instance::setClock(const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[]) noexcept {
  return run(Fmi3Call::SetClock, false, [&] {
    if (nvr > 0 && (vr == nullptr || values == nullptr)) throw refusal("valueReferences[] or values[] is NULL");
    std::vector<std::size_t> activate;
    for (size_t i = 0; i < nvr; ++i) {
      const std::size_t c = clockIndex(vr[i], Fmi3Call::SetClock);
      const md::Fmi3ExportVariable& clock = *definition_.clocks()[c];
      if (!values[i])
        throw refusal("'" + clock.name + "' cannot be deactivated (canBeDeactivated = false, section 2.3.5)");
      if (!dueTick(c)) {
        model::SampleClock ticks(startTime_, clockInterval(clock));
        throw refusal("'" + clock.name + "' does not tick at t = " + shortestNumber(inner_->time()) +
                      " s: it ticks at the start time plus multiples of " + shortestNumber(clockInterval(clock)) +
                      " s, the next at " + shortestNumber(ticks.instant(ticks_[c].next)) + " s");
      }
      activate.push_back(c);
    }
    for (const std::size_t c : activate) ticks_[c].activated = true;
    logCall(Fmi3Call::SetClock, [&] {
      std::string text;
      for (const std::size_t c : activate) text += (text.empty() ? "" : ", ") + definition_.clocks()[c]->name + "=active";
      return text;
    });
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::getIntervalDecimal(const fmi3ValueReference vr[], size_t nvr, fmi3Float64 intervals[],
                                            fmi3IntervalQualifier qualifiers[]) noexcept {
  return run(Fmi3Call::GetIntervalDecimal, false, [&] {
    if (nvr > 0 && (vr == nullptr || intervals == nullptr || qualifiers == nullptr))
      throw refusal("valueReferences[], intervals[] or qualifiers[] is NULL");
    for (size_t i = 0; i < nvr; ++i) clockIndex(vr[i], Fmi3Call::GetIntervalDecimal);
    for (size_t i = 0; i < nvr; ++i) {
      const std::size_t c = clockIndex(vr[i], Fmi3Call::GetIntervalDecimal);
      intervals[i] = clockInterval(*definition_.clocks()[c]);
      // Section 2.2.8.4: Changed the first time and after a change, Unchanged otherwise.
      std::optional<double>& reported = ticks_[c].reportedInterval;
      qualifiers[i] = reported && *reported == intervals[i] ? fmi3IntervalUnchanged : fmi3IntervalChanged;
      reported = intervals[i];
    }
    logCall(Fmi3Call::GetIntervalDecimal, [&] {
      std::string text;
      for (size_t i = 0; i < nvr; ++i)
        text += (i > 0 ? ", " : "") + definition_.variable(vr[i])->name + "=" + shortestNumber(intervals[i]);
      return text;
    });
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::getShiftDecimal(const fmi3ValueReference vr[], size_t nvr, fmi3Float64 shifts[]) noexcept {
  return run(Fmi3Call::GetShiftDecimal, false, [&] {
    if (nvr > 0 && (vr == nullptr || shifts == nullptr)) throw refusal("valueReferences[] or shifts[] is NULL");
    for (size_t i = 0; i < nvr; ++i) clockIndex(vr[i], Fmi3Call::GetShiftDecimal);
    // The devices sample first at the start time (model/sample_clock.hpp: t_j = t0 + j T).
    for (size_t i = 0; i < nvr; ++i) shifts[i] = 0.0;
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::setIntervalDecimal(const fmi3ValueReference vr[], size_t nvr,
                                            const fmi3Float64 intervals[]) noexcept {
  return run(Fmi3Call::SetIntervalDecimal, false, [&] {
    if (nvr > 0 && (vr == nullptr || intervals == nullptr)) throw refusal("valueReferences[] or intervals[] is NULL");
    if (state_ != Fmi3State::InitializationMode)
      throw refusal("a fixed clock's interval is set in Initialization Mode only (section 2.2.8.2, fixed periodic clock)");
    references_.clear();
    for (size_t i = 0; i < nvr; ++i) {
      const md::Fmi3ExportVariable& clock = *definition_.clocks()[clockIndex(vr[i], Fmi3Call::SetIntervalDecimal)];
      references_.push_back(definition_.fmi2Reference(*clock.intervalElement));
    }
    // The interval is the sample period parameter itself: the generic instance checks its range.
    return fromInner(inner_->setReal(references_.data(), references_.size(), intervals));
  });
}

fmi3Status Fmi3Instance::refuseClockFunction(Fmi3Call call, const char* reason) noexcept {
  return refuse(call, reason);
}

}  // namespace flexarm::fmu

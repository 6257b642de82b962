#include "tools/check/fmu_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "common/number_text.hpp"
#include "tools/importer/fmi2_status.hpp"

namespace flexarm::check {
namespace {

std::vector<fmi2ValueReference> referencesOf(const std::vector<VariableRef>& variables, md::VariableType space) {
  std::vector<fmi2ValueReference> refs;
  for (const VariableRef& v : variables)
    if (md::valueReferenceSpace(v.type) == md::valueReferenceSpace(space)) refs.push_back(v.valueReference);
  return refs;
}

double parseStart(const std::string& text, md::VariableType type) {
  if (type == md::VariableType::Boolean) return text == "true" || text == "1" ? 1.0 : 0.0;
  return std::strtod(text.c_str(), nullptr);
}

}  // namespace

std::string formatTime(double t) { return shortestNumber(t); }

std::string_view toString(DriveMode mode) { return mode == DriveMode::Master ? "master drive" : "after-step drive"; }

Reads readsOf(DriveMode mode) {
  return mode == DriveMode::Master ? Reads{true, false} : Reads{false, true};
}

FmuSession::FmuSession(const importer::Fmi2Functions& functions, const RuntimeTarget& target,
                       CheckerCallbacks& callbacks, ChildChannel& channel)
    : f_(functions),
      target_(target),
      callbacks_(callbacks),
      channel_(channel),
      reals_(referencesOf(target.recorded, md::VariableType::Real)),
      integers_(referencesOf(target.recorded, md::VariableType::Integer)),
      booleans_(referencesOf(target.recorded, md::VariableType::Boolean)),
      realValues_(reals_.size()),
      integerValues_(integers_.size()),
      booleanValues_(booleans_.size()),
      reachedTime_(target.plan.startTime) {}

FmuSession::~FmuSession() { freeInstance(); }

InstanceNameBuffer::InstanceNameBuffer(std::string_view name) {
  const std::size_t n = std::min(name.size(), sizeof text_ - 1);
  std::memcpy(text_, name.data(), n);
  text_[n] = '\0';
}

void InstanceNameBuffer::overwrite() { std::memset(text_, '#', std::strlen(text_)); }

bool isOverwrittenName(const std::string& logged, const std::vector<std::string>& names) {
  if (logged.empty() || logged.find_first_not_of('#') != std::string::npos) return false;
  return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return n.size() == logged.size(); });
}

bool FmuSession::instantiate(std::string_view instanceName, bool loggingOn, fmi2Type type) {
  channel_.progress("fmi2Instantiate");
  names_.push_back(std::make_unique<InstanceNameBuffer>(instanceName));
  InstanceNameBuffer& name = *names_.back();
  callbacks_.expectInstanceName(std::string(instanceName));
  component_ = f_.instantiate(name.get(), type, target_.description.guid.c_str(), target_.resourceUri.c_str(),
                              callbacks_.functions(), fmi2False, loggingOn ? fmi2True : fmi2False);
  name.overwrite();
  if (component_ == nullptr) {
    channel_.finding(errorFinding("instantiate", "2.1.5", "fmi2Instantiate",
                                  "returned NULL for the description's GUID " + target_.description.guid +
                                      lastMessageSuffix(callbacks_.log())));
    return false;
  }
  return true;
}

bool FmuSession::check(fmi2Status status, const std::string& call, const std::string& section) {
  if (status == fmi2OK || status == fmi2Warning) return true;
  if (status == fmi2Fatal) fatal_ = true;
  channel_.finding(errorFinding("call-status", section, call,
                                "returned " + importer::statusName(status) + lastMessageSuffix(callbacks_.log())));
  return false;
}

bool FmuSession::setInputs(double t, bool continuousTimeOnly) {
  const auto& signals = target_.inputs.signals;
  if (!target_.inputs.bindings.empty()) channel_.progress("fmi2SetXXX of the inputs", t);
  for (const InputBinding& b : target_.inputs.bindings) {
    if (continuousTimeOnly && !b.continuousTime) continue;
    const fmi2ValueReference vr = b.variable.valueReference;
    const double value = b.column ? signals.value(*b.column, t) : parseStart(b.startValue, b.variable.type);
    const auto call = [&](const char* function) {
      return std::string(function) + " '" + b.variable.name + "' = " + formatTime(value) + " at t = " + formatTime(t);
    };
    switch (b.variable.type) {
      case md::VariableType::Real: {
        if (!checked(f_.setReal(component_, &vr, 1, &value), [&] { return call("fmi2SetReal"); }, "2.1.7"))
          return false;
        break;
      }
      case md::VariableType::Integer:
      case md::VariableType::Enumeration: {
        const fmi2Integer v = static_cast<fmi2Integer>(std::llround(value));
        if (!checked(f_.setInteger(component_, &vr, 1, &v), [&] { return call("fmi2SetInteger"); }, "2.1.7"))
          return false;
        break;
      }
      case md::VariableType::Boolean: {
        const fmi2Boolean v = value != 0.0 ? fmi2True : fmi2False;
        if (!checked(f_.setBoolean(component_, &vr, 1, &v), [&] { return call("fmi2SetBoolean"); }, "2.1.7"))
          return false;
        break;
      }
      case md::VariableType::String: {
        const fmi2String v = b.startValue.c_str();
        if (!checked(f_.setString(component_, &vr, 1, &v),
                     [&] { return "fmi2SetString '" + b.variable.name + "'"; }, "2.1.7"))
          return false;
        break;
      }
    }
  }
  return true;
}

bool FmuSession::readRow(double t, std::vector<double>& row) {
  const auto& recorded = target_.recorded;
  const auto& reals = reals_;
  const auto& integers = integers_;
  const auto& booleans = booleans_;
  auto& realValues = realValues_;
  auto& integerValues = integerValues_;
  auto& booleanValues = booleanValues_;
  channel_.progress("fmi2GetXXX of the recorded variables", t);
  const auto at = [t](const char* function) { return std::string(function) + " at t = " + formatTime(t); };
  if (!reals.empty() && !checked(f_.getReal(component_, reals.data(), reals.size(), realValues.data()),
                                 [&] { return at("fmi2GetReal"); }, "2.1.7"))
    return false;
  if (!integers.empty() &&
      !checked(f_.getInteger(component_, integers.data(), integers.size(), integerValues.data()),
               [&] { return at("fmi2GetInteger"); }, "2.1.7"))
    return false;
  if (!booleans.empty() &&
      !checked(f_.getBoolean(component_, booleans.data(), booleans.size(), booleanValues.data()),
               [&] { return at("fmi2GetBoolean"); }, "2.1.7"))
    return false;
  row.assign(1, t);
  std::size_t r = 0, i = 0, b = 0;
  for (const VariableRef& v : recorded) {
    switch (md::valueReferenceSpace(v.type)) {
      case md::VariableType::Real: row.push_back(realValues[r++]); break;
      case md::VariableType::Integer: row.push_back(static_cast<double>(integerValues[i++])); break;
      case md::VariableType::Boolean: row.push_back(booleanValues[b++] != fmi2False ? 1.0 : 0.0); break;
      default: row.push_back(NAN); break;
    }
  }
  return true;
}

bool FmuSession::initialise() {
  const ExperimentPlan& p = target_.plan;
  channel_.progress("fmi2SetupExperiment");
  if (!check(f_.setupExperiment(component_, p.tolerance ? fmi2True : fmi2False, p.tolerance.value_or(0.0), p.startTime,
                                fmi2True, p.stopTime),
             "fmi2SetupExperiment(start " + formatTime(p.startTime) + ", stop " + formatTime(p.stopTime) + ")",
             "2.1.6"))
    return false;
  channel_.progress("fmi2EnterInitializationMode");
  if (!check(f_.enterInitializationMode(component_), "fmi2EnterInitializationMode", "2.1.6")) return false;
  if (!setInputs(p.startTime)) return false;
  channel_.progress("fmi2ExitInitializationMode");
  return check(f_.exitInitializationMode(component_), "fmi2ExitInitializationMode", "2.1.6");
}

FmuSession::RunEnd FmuSession::run(long firstStep, const ReadSink& onRow, bool noSetPrior, Reads reads,
                                   std::optional<long> lastStep) {
  const ExperimentPlan& p = target_.plan;
  const long end = std::min(lastStep.value_or(p.steps), p.steps);
  std::vector<double> row;
  if (reads.afterStep) {
    if (!readRow(p.time(firstStep), row)) return RunEnd::Failed;
    onRow(row, ReadPoint::AfterStep);
  }
  for (long k = firstStep; k < end; ++k) {
    const double t = p.time(k);
    const double h = p.stepFrom(k);
    if (!setInputs(t)) return RunEnd::Failed;
    if (reads.beforeStep) {
      if (!readRow(t, row)) return RunEnd::Failed;
      onRow(row, ReadPoint::BeforeStep);
    }
    channel_.progress("fmi2DoStep", t);
    const fmi2Status status = f_.doStep(component_, t, h, noSetPrior ? fmi2True : fmi2False);
    if (status == fmi2Discard) {
      fmi2Boolean terminated = fmi2False;
      fmi2Real lastTime = NAN;
      const fmi2Status terminatedStatus = f_.getBooleanStatus(component_, fmi2Terminated, &terminated);
      const fmi2Status timeStatus = f_.getRealStatus(component_, fmi2LastSuccessfulTime, &lastTime);
      const std::string where = "fmi2DoStep(t = " + formatTime(t) + ", h = " + formatTime(h) + ")";
      for (const auto& [s, getter] : {std::pair{terminatedStatus, "fmi2GetBooleanStatus(fmi2Terminated)"},
                                      std::pair{timeStatus, "fmi2GetRealStatus(fmi2LastSuccessfulTime)"}}) {
        if (s == fmi2Error || s == fmi2Fatal) {
          if (s == fmi2Fatal) fatal_ = true;
          channel_.finding(errorFinding("status-after-discard", "4.2.3", getter,
                                        "returned " + importer::statusName(s) + " after " + where +
                                            " returned fmi2Discard" + lastMessageSuffix(callbacks_.log())));
        }
      }
      const std::string last = timeStatus == fmi2OK ? formatTime(lastTime) : std::string("unknown");
      if (terminatedStatus == fmi2OK && terminated != fmi2False) {
        channel_.finding(infoFinding("step-discarded", "4.2.3", where,
                                     "fmi2Discard with fmi2Terminated = true: the FMU ended the simulation; last "
                                     "successful time " + last));
        reachedTime_ = timeStatus == fmi2OK ? lastTime : t;
        return RunEnd::Terminated;
      }
      channel_.finding(warningFinding("step-discarded", "4.2.2", where,
                                      "returned fmi2Discard: the experiment stopped before its stop time (last "
                                      "successful time " + last + ")" + lastMessageSuffix(callbacks_.log())));
      reachedTime_ = t;
      return RunEnd::Discarded;
    }
    if (!checked(status, [&] { return "fmi2DoStep(t = " + formatTime(t) + ", h = " + formatTime(h) + ")"; }, "4.2.2")) {
      return RunEnd::Failed;
    }
    reachedTime_ = p.time(k + 1);
    if (reads.afterStep) {
      if (!readRow(reachedTime_, row)) return RunEnd::Failed;
      onRow(row, ReadPoint::AfterStep);
    }
  }
  if (reads.beforeStep) {
    const double stop = p.time(end);
    if (!setInputs(stop) || !readRow(stop, row)) return RunEnd::Failed;
    onRow(row, ReadPoint::BeforeStep);
  }
  return RunEnd::Completed;
}

bool FmuSession::terminate() {
  channel_.progress("fmi2Terminate");
  return check(f_.terminate(component_), "fmi2Terminate", "2.1.6");
}

void FmuSession::freeInstance() {
  if (component_ == nullptr || fatal_) return;
  channel_.progress("fmi2FreeInstance");
  f_.freeInstance(component_);
  component_ = nullptr;
}

void reportLogging(const CallbackLog& log, const md::ModelDescription& description, ChildChannel& channel) {
  // 2.1.5: "The allowed values for "category" are defined in the modelDescription.xml file via
  // the element "<fmiModelDescription><LogCategories>" ... If the FMU does not define any log
  // categories, "category" must be "NULL"."
  if (log.nullCategoryMessage && !description.logCategories.empty())
    channel.finding(errorFinding("log-category", "2.1.5", "fmi2CallbackLogger",
                                 "the FMU logged with category NULL (message: '" + *log.nullCategoryMessage +
                                     "'), though it declares log categories; the category of a message is one of "
                                     "those (NULL only for an FMU that declares none)"));
  if (log.environmentChanged)
    channel.finding(errorFinding("logger-environment", "2.1.5", "fmi2CallbackLogger",
                                 "the FMU did not pass componentEnvironment back unchanged"));
  if (log.unexpectedInstanceName) {
    const std::string& logged = *log.unexpectedInstanceName;
    std::string given;
    for (const std::string& name : log.expectedInstanceNames) given += (given.empty() ? "'" : ", '") + name + "'";
    if (isOverwrittenName(logged, log.expectedInstanceNames))
      channel.finding(errorFinding(
          "instance-name-copied", "2.1.5", "fmi2CallbackLogger",
          "the FMU logged under the name '" + logged + "', the bytes the checker wrote over its instanceName " +
              given +
              " after fmi2Instantiate returned: it kept the pointer, which is only valid during the call "
              "(\"all pointers passed into this function are only valid during the extent of the call\"), and reads "
              "memory its importer may since have freed"));
    else
      channel.finding(warningFinding(
          "logger-instance-name", "2.1.5", "fmi2CallbackLogger",
          "the FMU logged under the name '" + logged + "', not the instanceName " + given +
              " it was given (a warning: section 2.1.5 uses instanceName \"to name the instance, for example, in "
              "error or information messages\" without a \"must\"; an importer with several instances cannot tell "
              "whose message it is)"));
  }
  channel.fmuMessages(log.messages);
}

}  // namespace flexarm::check

#include "tools/check/runtime_checks.hpp"

#include "tools/importer/shared_library.hpp"

namespace flexarm::check {

void checkGuidRefused(const RuntimeTarget& target, ChildChannel& channel, fmi2Type type) {
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi2Functions f = resolveCommonFunctions(library);
  CheckerCallbacks callbacks(kGuidInstanceName);
  InstanceNameBuffer name(kGuidInstanceName);
  channel.progress("fmi2Instantiate with a wrong GUID");
  fmi2Component c = f.instantiate(name.get(), type, kWrongGuid, target.resourceUri.c_str(), callbacks.functions(),
                                  fmi2False, fmi2False);
  name.overwrite();
  if (c != nullptr) {
    channel.finding(errorFinding("guid-refused", "2.1.5", "fmi2Instantiate",
                                 std::string("returned an instance for the GUID ") + kWrongGuid +
                                     ", though the description's is " + target.description.guid +
                                     ": the GUID \"must be identical to the one stored inside the fmi2Instantiate "
                                     "function\", so an FMU refuses a description it was not built from"));
    channel.progress("fmi2FreeInstance");
    f.freeInstance(c);
  }
  reportLogging(callbacks.log(), target.description, channel);
}

void runDefaultExperiment(const RuntimeTarget& target, ChildChannel& channel) {
  channel.progress("dlopen");
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi2Functions f = importer::resolveFmi2Functions(library);
  CheckerCallbacks callbacks(kCheckInstanceName);
  FmuSession session(f, target, callbacks, channel);
  if (session.instantiate(kCheckInstanceName, true)) {
    FmuSession::RunEnd end = FmuSession::RunEnd::Failed;
    if (session.initialise())
      end = session.run(0, [&](const std::vector<double>& row, ReadPoint) { channel.row(row); });
    if (!session.fatal() && end != FmuSession::RunEnd::Failed) session.terminate();
    session.freeInstance();
  }
  reportLogging(callbacks.log(), target.description, channel);
}

void runAfterStepExperiment(const RuntimeTarget& target, ChildChannel& channel) {
  channel.progress("dlopen");
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi2Functions f = importer::resolveFmi2Functions(library);
  CheckerCallbacks callbacks(kAfterStepInstanceName);
  FmuSession session(f, target, callbacks, channel);
  if (session.instantiate(kAfterStepInstanceName, false)) {
    if (session.initialise()) {
      const FmuSession::RunEnd end =
          session.run(0, [&](const std::vector<double>& row, ReadPoint) { channel.row(row); }, true,
                      readsOf(DriveMode::AfterStep));
      if (!session.fatal() && end != FmuSession::RunEnd::Failed) session.terminate();
    }
    session.freeInstance();
  }
  reportLogging(callbacks.log(), target.description, channel);
}

}  // namespace flexarm::check

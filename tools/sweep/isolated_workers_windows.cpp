// Windows: no worker processes yet (the POSIX ones, isolated_workers.cpp, spawn this program
// again with pipes and reap it by signal). A study that needs them is refused up front, naming why.
#include "tools/sweep/isolated_workers.hpp"

#include "common/error.hpp"

namespace flexarm::sweep {

bool isWorkerProcess() { return false; }

int runWorkerProcess(const master::SweepCommand&) { return 2; }

CaseWorkerFactory processWorkers(const CasePlan&, std::size_t, std::optional<double>) {
  throw Error(ErrorCode::Unsupported,
              "sweep: worker processes (--isolate, or an FMU that can be instantiated only once per "
              "process) are not available in the win64 build; run the study without --isolate, or on Linux");
}

}  // namespace flexarm::sweep

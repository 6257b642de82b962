// flexarm-crosscheck OUT_DIR: writes the FMI cross-check set of every project FMU into
// OUT_DIR/<model>/ (see cross_check_set.hpp); run by the build. Errors: one line on stderr, exit 1.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <vector>

#include "tools/crosscheck/cross_check_set.hpp"

int main(int argc, char** argv) {
  using namespace flexarm::crosscheck;
  if (argc != 2) {
    std::fprintf(stderr, "usage: flexarm-crosscheck OUT_DIR\n");
    return 1;
  }
  try {
    const std::filesystem::path folder(argv[1]);
    const std::vector<std::function<CrossCheckSet()>> sets = {bangBangTorqueCrossCheck, flexibleArmCrossCheck, twoLinkArmCrossCheck,
                                                              rigAdapterCrossCheck, lqrControllerCrossCheck,
                                                              computedTorqueControllerCrossCheck, twoLinkComputedTorqueCrossCheck,
                                                              twoLinkLqrCrossCheck};
    for (const auto& make : sets) {
      const CrossCheckSet set = make();
      writeCrossCheckSet(set, folder);
      std::printf("flexarm-crosscheck: %s: %zu reference rows of %zu variables%s\n", set.model.c_str(),
                  set.reference.rows(), set.reference.names.size(),
                  set.inputs ? (", " + std::to_string(set.inputs->rows()) + " input rows").c_str() : "");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flexarm-crosscheck: %s\n", e.what());
    return 1;
  }
}

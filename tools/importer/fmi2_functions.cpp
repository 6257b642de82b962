#include "tools/importer/fmi2_functions.hpp"

#include "tools/importer/fmi2_function_list.hpp"

#include "common/error.hpp"

namespace flexarm::importer {
namespace {

// Fills what resolves and returns the names that do not.
std::vector<std::string> resolveInto(const SharedLibrary& library, Fmi2Functions& functions) {
  std::vector<std::string> missing;
  forEachFmi2Function(functions, [&](const char* name, auto& slot) {
    if (!resolveSymbol(library, name, slot)) missing.emplace_back(name);
  });
  return missing;
}

}  // namespace

const std::vector<std::string>& requiredFmi2FunctionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    Fmi2Functions unused;
    forEachFmi2Function(unused, [&](const char* name, auto&) { list.emplace_back(name); });
    return list;
  }();
  return names;
}

std::vector<std::string> missingFmi2Functions(const SharedLibrary& library) {
  Fmi2Functions functions;
  return resolveInto(library, functions);
}

Fmi2Functions resolveFmi2Functions(const SharedLibrary& library) {
  Fmi2Functions functions;
  const std::vector<std::string> missing = resolveInto(library, functions);
  if (!missing.empty()) {
    std::string list;
    for (const std::string& name : missing) {
      list += (list.empty() ? "" : ", ") + name;
    }
    throw Error(ErrorCode::Unsupported,
                "FMU binary '" + library.path().string() + "' does not export " + list +
                    "; a co-simulation FMU must export every common and co-simulation function "
                    "(FMI 2.0 sections 2.1 and 4.2)");
  }
  return functions;
}

}  // namespace flexarm::importer

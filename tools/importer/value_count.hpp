#pragma once
// The check every batched get and set of an importer makes before it calls the FMU: as many
// values as value references, so that the FMU never reads or writes past the caller's buffer.

#include <cstddef>
#include <string>

#include "common/error.hpp"

namespace flexarm::importer {

inline void requireSameSize(std::size_t references, std::size_t values, const char* function,
                            const std::string& instance) {
  if (references != values) {
    throw Error(ErrorCode::InvalidArgument, std::string(function) + " for instance '" + instance + "': " +
                                                std::to_string(references) + " value references but " +
                                                std::to_string(values) + " values");
  }
}

}  // namespace flexarm::importer

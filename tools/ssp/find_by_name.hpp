#pragma once
// The element of a range whose `name` is the one given, or nullptr: how the SSP data model looks
// up connectors, components, units and enumerations (names are unique in their scope).

#include <algorithm>
#include <string_view>

namespace flexarm::ssp {

template <typename Range>
auto findByName(const Range& range, std::string_view name) -> decltype(&*range.begin()) {
  const auto it = std::find_if(range.begin(), range.end(), [&](const auto& item) { return item.name == name; });
  return it == range.end() ? nullptr : &*it;
}

}  // namespace flexarm::ssp

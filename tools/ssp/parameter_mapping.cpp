#include "tools/ssp/parameter_mapping.hpp"

#include "common/error.hpp"
#include "tools/ssp/ssm_reader.hpp"

namespace flexarm::ssp {
namespace {

DeclaredType declaredType(const ParameterValue& value) {
  return {value.type(), value.unit, value.unitDefinition, value.enumerationDefinition};
}

// The file inside the FMU a component-based source names, confined to the FMU's folder.
std::filesystem::path insideFmu(const std::filesystem::path& fmuRoot,
                                const std::filesystem::path& relative) {
  return (fmuRoot / relative).lexically_normal();
}

}  // namespace

std::vector<ParameterValue> applyMapping(const std::vector<ParameterValue>& values,
                                         const std::string& prefix, const ParameterMapping* mapping,
                                         const std::string& where) {
  std::vector<ParameterValue> result;
  if (mapping == nullptr) {
    for (ParameterValue value : values) {
      value.name = prefix + value.name;
      result.push_back(std::move(value));
    }
    return result;
  }
  for (const MappingEntry& entry : mapping->entries) {
    if (entry.source.empty()) {
      continue;  // an entry of a mapping template that names no parameter maps nothing
    }
    const ParameterValue* found = nullptr;
    for (const ParameterValue& value : values) {
      if (prefix + value.name == entry.source) {
        found = &value;
      }
    }
    if (found == nullptr) {
      throw Error(ErrorCode::InvalidArgument,
                  entry.where + ": mapping entry '" + entry.source + "' -> '" + entry.target +
                      "' maps a parameter that the set of the binding (" + where +
                      ") does not hold" + (prefix.empty() ? "" : " (under its prefix '" + prefix + "')"));
    }
    ParameterValue mapped = *found;
    mapped.name = entry.target;
    ValueStep step;
    step.what = entry.where + ": mapping entry '" + entry.source + "' -> '" + entry.target + "'";
    step.from = declaredType(*found);
    step.suppressUnitConversion = entry.suppressUnitConversion;
    step.transformation = entry.transformation;
    mapped.path.insert(mapped.path.begin(), std::move(step));
    result.push_back(std::move(mapped));
  }
  return result;
}

ParameterBinding readComponentBinding(const ParameterBinding& binding,
                                      const std::filesystem::path& fmuRoot,
                                      const xml::Limits& limits) {
  ParameterBinding result = binding;
  const auto failing = [&](const std::string& what, const std::filesystem::path& inside,
                           const Error& error) {
    return Error(error.code(), binding.origin + ": " + what + " '" + inside.generic_string() +
                                   "' inside the FMU: " + error.what());
  };
  std::vector<ParameterValue> values = binding.values;
  if (binding.sourceBase == SourceBase::Component) {
    try {
      ParameterSet set = readParameterSetFile(insideFmu(fmuRoot, binding.source), limits);
      result.parameterSetName = std::move(set.name);
      values = std::move(set.values);
    } catch (const Error& error) {
      throw failing("parameter binding source", binding.source, error);
    }
  }
  if (!binding.mapping) {
    result.values = std::move(values);  // the prefix stays: boundName prepends it
    return result;
  }
  ParameterMapping mapping;
  if (binding.mapping->mapping) {
    mapping = *binding.mapping->mapping;
  } else {
    try {
      mapping = readParameterMappingFile(insideFmu(fmuRoot, binding.mapping->source), limits);
    } catch (const Error& error) {
      throw failing("parameter mapping source", binding.mapping->source, error);
    }
  }
  result.values = applyMapping(values, binding.prefix, &mapping, binding.origin);
  result.prefix.clear();
  result.mapping.reset();
  return result;
}

}  // namespace flexarm::ssp

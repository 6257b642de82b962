#include "tools/master/loaded_system.hpp"

#include <map>
#include <system_error>

#include "common/error.hpp"
#include "tools/master/system_package.hpp"
#include "tools/ssp/interface_check.hpp"
#include "tools/ssp/parameter_mapping.hpp"
#include "tools/ssp/ssd_reader.hpp"
#include "tools/ssp/value_resolution.hpp"

namespace flexarm::master {
namespace {

std::shared_ptr<const importer::FmuPackage> openPackage(
    const ssp::Component& component, const LoadOptions& options,
    std::map<std::filesystem::path, std::shared_ptr<const importer::FmuPackage>>& opened) {
  std::error_code ignored;
  std::filesystem::path key = std::filesystem::weakly_canonical(component.source, ignored);
  if (key.empty()) {
    key = component.source;
  }
  if (const auto found = opened.find(key); found != opened.end()) {
    return found->second;
  }
  try {
    auto package = std::make_shared<const importer::FmuPackage>(component.source, options.package);
    opened.emplace(key, package);
    return package;
  } catch (const Error& error) {
    throw Error(error.code(), "component '" + component.name + "': " + error.what());
  }
}

std::uint32_t indexOrThrow(const md::ModelDescription& description, const std::string& name,
                           const std::string& component) {
  const auto index = description.indexOf(name);
  if (!index) {
    // checkInterfaces has already reported unknown connectors; this guards the invariant.
    throw Error(ErrorCode::InvalidArgument,
                "component '" + component + "' has no variable '" + name + "'");
  }
  return *index;
}

// An FMU variable as the system sees it: what its connector declares (SSP 1.0 section 4.5.1: a
// unit, an enumeration type) before what the FMU's description says.
ssp::VariableEnd endOf(const LoadedSystem& system, const VariableRef& ref) {
  const md::ScalarVariable& variable = system.variable(ref);
  ssp::VariableEnd end =
      ssp::variableEnd(system.components[ref.component].description(), variable, system.nameOf(ref));
  const ssp::Connector* connector =
      system.structure.components[ref.component].findConnector(variable.name);
  if (connector != nullptr && !connector->unit.empty()) {
    end.unit = connector->unit;
    end.unitDefinition = connector->unitDefinition;  // else looked up in the FMUs by name
  }
  if (connector != nullptr && connector->enumerationDefinition) {
    end.enumeration = connector->enumerationDefinition;
  }
  return end;
}

// Problems of the connections themselves are prefixed with the .ssd; those of their stages name
// the file and line of the stage already.
void resolveConnections(LoadedSystem& system, const std::filesystem::path& ssdFile) {
  for (const ssp::Connection& connection : system.structure.connections) {
    if (connection.start.isSystem() || connection.end.isSystem()) {
      system.systemConnections.push_back(connection);
      continue;
    }
    Link link;
    link.source.component = *system.findComponent(connection.start.element);
    link.target.component = *system.findComponent(connection.end.element);
    link.source.index = indexOrThrow(system.components[link.source.component].description(),
                                     connection.start.connector, connection.start.element);
    link.target.index = indexOrThrow(system.components[link.target.component].description(),
                                     connection.end.connector, connection.end.element);
    const md::ScalarVariable& source = system.variable(link.source);
    const md::ScalarVariable& target = system.variable(link.target);
    const std::string text = ssdFile.string() + ": connection '" + toString(connection) + "'";
    if (target.causality != md::Causality::Input) {
      throw Error(ErrorCode::Unsupported,
                  text + " ends at " + std::string(md::toString(target.causality)) + " '" +
                      toString(connection.end) +
                      "'; the master connects outputs to inputs (set parameters with a "
                      "parameter binding or --set)");
    }
    if (source.causality != md::Causality::Output &&
        source.causality != md::Causality::CalculatedParameter) {
      throw Error(ErrorCode::InvalidArgument,
                  text + " starts at " + std::string(md::toString(source.causality)) + " '" +
                      toString(connection.start) + "'; it must start at an output");
    }
    if (md::valueReferenceSpace(source.type) != md::valueReferenceSpace(target.type)) {
      throw Error(ErrorCode::InvalidArgument,
                  text + " joins " + std::string(md::toString(source.type)) + " '" +
                      toString(connection.start) + "' to " +
                      std::string(md::toString(target.type)) + " '" + toString(connection.end) +
                      "'");
    }
    link.conversion =
        ssp::resolveConversion(endOf(system, link.source), connection.path, endOf(system, link.target));
    system.links.push_back(std::move(link));
  }
}

// The bindings whose set or mapping lies inside the FMU (sourceBase="component"), read from the
// unpacked FMU and applied.
void readBindingsInFmus(LoadedSystem& system, const LoadOptions& options) {
  for (std::size_t i = 0; i < system.components.size(); ++i) {
    for (ssp::ParameterBinding& binding : system.structure.components[i].parameterBindings) {
      if (binding.sourceBase == ssp::SourceBase::Component || binding.mapping) {
        binding = ssp::readComponentBinding(
            binding, system.components[i].package->unpackedFolder(), options.xml);
      }
    }
  }
}

}  // namespace

const md::ScalarVariable& LoadedSystem::variable(const VariableRef& ref) const {
  return components.at(ref.component).description().variableAt(ref.index);
}

std::string LoadedSystem::nameOf(const VariableRef& ref) const {
  return components.at(ref.component).name + "." + variable(ref).name;
}

std::optional<std::size_t> LoadedSystem::findComponent(std::string_view name) const {
  for (std::size_t i = 0; i < components.size(); ++i) {
    if (components[i].name == name) {
      return i;
    }
  }
  return std::nullopt;
}

VariableRef LoadedSystem::resolve(std::string_view qualifiedName) const {
  std::optional<std::size_t> component;
  std::size_t split = std::string_view::npos;
  for (std::size_t dot = qualifiedName.find('.'); dot != std::string_view::npos;
       dot = qualifiedName.find('.', dot + 1)) {
    if (const auto found = findComponent(qualifiedName.substr(0, dot))) {
      component = found;
      split = dot;  // keep the longest matching prefix
    }
  }
  const std::string text(qualifiedName);
  if (!component) {
    const std::size_t dot = qualifiedName.find('.');
    if (dot == std::string_view::npos) {
      throw Error(ErrorCode::InvalidArgument,
                  "'" + text + "' is not of the form component.variable");
    }
    throw Error(ErrorCode::InvalidArgument, "'" + text + "': the system has no component '" +
                                                std::string(qualifiedName.substr(0, dot)) + "'");
  }
  const std::string variableName(qualifiedName.substr(split + 1));
  const md::ModelDescription& description = components[*component].description();
  const auto index = description.indexOf(variableName);
  if (!index) {
    throw Error(ErrorCode::InvalidArgument,
                "'" + text + "': component '" + components[*component].name + "' (" +
                    description.modelName + ") has no variable '" + variableName + "'");
  }
  return {*component, *index};
}

const Link* LoadedSystem::linkInto(const VariableRef& input) const {
  for (const Link& link : links) {
    if (link.target == input) {
      return &link;
    }
  }
  return nullptr;
}

namespace {

// The .ssd and its FMUs; with a packageRoot every source must lie inside it.
LoadedSystem loadDescription(const std::filesystem::path& ssdFile, const LoadOptions& options,
                             const std::filesystem::path& packageRoot) {
  LoadedSystem system;
  system.file = ssdFile;
  system.structure = ssp::readSystemStructure(ssdFile, options.xml, packageRoot);
  system.annotations = readFlexarmAnnotations(ssdFile, options.xml);
  std::map<std::filesystem::path, std::shared_ptr<const importer::FmuPackage>> opened;
  ssp::ComponentDescriptions descriptions;
  for (const ssp::Component& component : system.structure.components) {
    SystemComponent loaded;
    loaded.name = component.name;
    loaded.package = openPackage(component, options, opened);
    system.components.push_back(std::move(loaded));
  }
  for (const SystemComponent& component : system.components) {
    descriptions.emplace(component.name, &component.description());
  }
  readBindingsInFmus(system, options);
  ssp::checkInterfaces(system.structure, descriptions);

  for (const auto& [name, multiple] : system.annotations.stepMultiples) {
    const auto index = system.findComponent(name);
    if (!index) {
      throw Error(ErrorCode::InvalidArgument,
                  ssdFile.string() + ": a flexarm annotation names unknown component '" + name +
                      "'");
    }
    system.components[*index].stepMultiple = multiple;
  }
  for (std::size_t i = 0; i < system.components.size(); ++i) {
    const ssp::Component& component = system.structure.components[i];
    SystemComponent& loaded = system.components[i];
    for (const ssp::ParameterBinding& binding : component.parameterBindings) {
      for (const ssp::ParameterValue& parameter : binding.values) {
        const std::string name = binding.boundName(parameter);
        const std::uint32_t index = indexOrThrow(loaded.description(), name, component.name);
        try {
          // checkInterfaces has matched the types already; this guards the invariant.
          const md::ScalarVariable& variable = loaded.description().variableAt(index);
          ssp::ParameterValue resolved = parameter;
          resolved.value = ssp::resolveParameter(parameter, endOf(system, {i, index}));
          loaded.bindings.emplace_back(index, parameterValue(resolved, variable));
        } catch (const Error& error) {
          throw Error(error.code(), (binding.origin.empty() ? ssdFile.string() : binding.origin) +
                                        ": component '" + component.name + "': " + error.what());
        }
      }
    }
  }
  resolveConnections(system, ssdFile);
  return system;
}

}  // namespace

LoadedSystem loadSystem(const std::filesystem::path& systemFile, const LoadOptions& options) {
  if (!isSystemPackage(systemFile)) {
    return loadDescription(systemFile, options, {});
  }
  const UnpackedSystemPackage package(systemFile, options.package.limits);
  try {
    LoadedSystem system = loadDescription(package.systemFile(), options, package.root());
    system.file = systemFile;
    system.packageFolder = package.folder();
    return system;
  } catch (const Error& error) {
    throw Error(error.code(), package.describe(error.what()));
  }
}

}  // namespace flexarm::master

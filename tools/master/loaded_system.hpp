#pragma once
// A system ready to run: the .ssd read, flattened and validated (tools/ssp: nested systems,
// signal dictionaries, system-level bindings and parameter mappings are resolved there, once, so
// nothing after the loader sees them), one FmuPackage per distinct FMU file (instances of the
// same FMU share it: one unzip, one dlopen), the parameter sets and mappings that lie inside an FMU
// (sourceBase="component") read from it, the interfaces checked against the FMUs' descriptions,
// every component-to-component connection resolved to the two variables it joins and the
// conversion it makes (units, transformations: tools/ssp/value_resolution.hpp), the parameter
// bindings resolved to values, and the flexarm annotations (step multiples, base step, algorithm)
// read. Nothing is instantiated yet. An .ssp package is unpacked first (system_package.hpp) and
// its SystemStructure.ssd loaded, its sources confined to the package. Once loaded the system is
// only read, so threads may share one (a study's workers do).
//
// Accepted connections join an output (or calculated parameter) of one component to an input of
// another (or the same) component, of the same base type. A connection that ends at a parameter
// is refused (parameters are set by bindings or --set); connections to or from the root system's
// own connectors carry nothing in a standalone run and are kept aside (systemConnections).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "modelDescription/model_description.hpp"
#include "tools/importer/fmu_package.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/master/flexarm_annotations.hpp"
#include "tools/master/value.hpp"
#include "tools/ssp/hardened_xml.hpp"
#include "tools/ssp/system_structure.hpp"
#include "tools/ssp/value_conversion.hpp"

namespace flexarm::master {

// One variable of one component: the component's position in the .ssd and the variable's 1-based
// ScalarVariable index in its FMU's description.
struct VariableRef {
  std::size_t component = 0;
  std::uint32_t index = 0;

  auto operator<=>(const VariableRef&) const = default;
};

struct SystemComponent {
  std::string name;
  std::shared_ptr<const importer::FmuPackage> package;
  int stepMultiple = 1;  // from the flexarm annotation; the master's settings may override it
  // The ssd:ParameterBindings values, in file order: (1-based variable index, value).
  std::vector<std::pair<std::uint32_t, Value>> bindings;

  const md::ModelDescription& description() const { return package->description(); }
};

struct Link {
  VariableRef source;  // an output or calculated parameter
  VariableRef target;  // an input
  // What the connection does to each value on its way (unit conversions, transformations);
  // identity for most.
  ssp::ValueConversion conversion{};
};

struct LoadedSystem {
  std::filesystem::path file;  // as given: the .ssd, or the .ssp it was unpacked from
  // The unpacked .ssp (none for an .ssd), kept while the system lives: the structure's file and
  // the packages' fmuFile() name files in it.
  std::shared_ptr<const importer::TemporaryFolder> packageFolder;
  ssp::SystemStructure structure;
  FlexarmAnnotations annotations;
  std::vector<SystemComponent> components;  // in .ssd order
  std::vector<Link> links;                  // in .ssd order
  std::vector<ssp::Connection> systemConnections;

  const md::ScalarVariable& variable(const VariableRef& ref) const;
  // "component.variable"
  std::string nameOf(const VariableRef& ref) const;
  std::optional<std::size_t> findComponent(std::string_view name) const;
  // Resolves "component.variable" (the component name is the longest prefix before a '.' that
  // names a component; a component of a nested system is named by its path, "outer.inner.c"). Throws flexarm::Error(InvalidArgument) naming what is unknown.
  VariableRef resolve(std::string_view qualifiedName) const;
  // The link that feeds this input, or nullptr.
  const Link* linkInto(const VariableRef& input) const;
};

struct LoadOptions {
  importer::PackageOptions package;
  ssp::xml::Limits xml;
};

// Loads an .ssd, or an .ssp (isSystemPackage). Throws flexarm::Error with one readable line: the
// .ssd reader's and validation's errors as they are, an FMU's errors prefixed "component
// '<name>': ", interface and connection problems; for a package the archive's errors, and the
// others prefixed with the .ssp and naming files inside it ("x.ssp: SystemStructure.ssd: ...").
LoadedSystem loadSystem(const std::filesystem::path& systemFile, const LoadOptions& options = {});

}  // namespace flexarm::master

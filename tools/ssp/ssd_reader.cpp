#include "tools/ssp/ssd_reader.hpp"

#include <algorithm>
#include <string_view>
#include <vector>

#include "common/error.hpp"
#include "tools/importer/resource_uri.hpp"
#include "tools/ssp/common_content_reader.hpp"
#include "tools/ssp/element_reader.hpp"
#include "tools/ssp/flatten.hpp"
#include "tools/ssp/ssb_reader.hpp"
#include "tools/ssp/ssd_validation.hpp"
#include "tools/ssp/ssm_reader.hpp"
#include "tools/ssp/ssv_reader.hpp"

namespace flexarm::ssp {
namespace {

constexpr const char* kFmuComponentType = "application/x-fmu-sharedlibrary";
constexpr const char* kParameterSetType = "application/x-ssp-parameter-set";
constexpr const char* kParameterMappingType = "application/x-ssp-parameter-mapping";
constexpr const char* kSignalDictionaryType = "application/x-ssp-signal-dictionary";

// True when `inner` lies at or below `outer`; both absolute and lexically normal.
bool isWithin(const std::filesystem::path& inner, const std::filesystem::path& outer) {
  return std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end()).first ==
         outer.end();
}

// Context of one read: the file name for messages, its folder for relative sources, its unit
// and enumeration definitions, the limits for the files it names and, inside an SSP package, the
// folder every source must stay in.
class SsdReader : private ElementReader {
 public:
  SsdReader(const std::filesystem::path& file, const xml::Limits& limits,
            const std::filesystem::path& packageRoot)
      : ElementReader(file),
        limits_(limits),
        packageRoot_(packageRoot.empty()
                         ? packageRoot
                         : std::filesystem::absolute(packageRoot).lexically_normal()) {}

  SystemTree read(const xmlDoc* document) {
    const xmlNode* root = xmlDocGetRootElement(document);
    requireRoot(root);
    SystemTree tree;
    tree.file = file();
    tree.version = required(root, "version");
    // SSP 1.0 SystemStructureDescription.xsd: version matches 1[.][0-9]+(-.*)?
    if (tree.version.rfind("1.", 0) != 0) {
      unsupported(root, "SSP version " + tree.version + " is not supported: only 1.x");
    }
    tree.name = required(root, "name");
    definitions_ = readFileDefinitions(root, kSsdNamespace, *this);
    const xmlNode* system = nullptr;
    for (const xmlNode* child = root->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsdNamespace, "System")) {
        if (system != nullptr) {
          fail(child, "ssd:SystemStructureDescription has more than one ssd:System");
        }
        system = child;
      } else if (xml::isElement(child, kSsdNamespace, "DefaultExperiment")) {
        tree.defaultExperiment = readDefaultExperiment(child);
      }
    }
    if (system == nullptr) {
      fail(root, "ssd:SystemStructureDescription has no ssd:System");
    }
    tree.root = readSystem(system, "");
    tree.sources = std::move(sources_);
    return tree;
  }

 private:
  Location locationOf(const xmlNode* node) const { return {file(), xml::lineOf(node)}; }

  void requireRoot(const xmlNode* root) const {
    if (root == nullptr) {
      throw Error(ErrorCode::Parse, file().string() + ": has no root element");
    }
    if (xml::isElement(root, kSsdNamespace, "SystemStructureDescription")) {
      return;
    }
    fail(root, "the root element is " + xml::displayName(root) + " " +
                   xml::namespaceDescription(root) +
                   "; expected SystemStructureDescription in namespace '" + kSsdNamespace + "'");
  }

  DefaultExperiment readDefaultExperiment(const xmlNode* node) const {
    DefaultExperiment experiment;
    experiment.startTime = optionalDouble(node, "startTime");
    experiment.stopTime = optionalDouble(node, "stopTime");
    return experiment;
  }

  // `path` is the system's place in the hierarchy, "" for the root, "outer.inner." below it.
  SystemNode readSystem(const xmlNode* node, const std::string& path) {
    SystemNode system;
    system.name = required(node, "name");
    system.location = locationOf(node);
    const std::string owner = path.empty() ? "system '" + system.name + "'"
                                           : "system '" + path.substr(0, path.size() - 1) + "'";
    for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsdNamespace, "Connectors")) {
        appendConnectors(child, false, system.connectors);
      } else if (xml::isElement(child, kSsdNamespace, "ParameterBindings")) {
        appendBindings(child, owner, false, system.bindings);
      } else if (xml::isElement(child, kSsdNamespace, "Elements")) {
        readElements(child, path, system);
      } else if (xml::isElement(child, kSsdNamespace, "Connections")) {
        readConnections(child, system);
      } else if (xml::isElement(child, kSsdNamespace, "SignalDictionaries")) {
        readSignalDictionaries(child, owner, system);
      }
      // ElementGeometry, SystemGeometry, GraphicalElements, Annotations (of any vendor) and a
      // DefaultExperiment that a tool wrote inside a system do not change what runs: skipped.
    }
    return system;
  }

  void readElements(const xmlNode* elements, const std::string& path, SystemNode& system) {
    for (const xmlNode* child = elements->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsdNamespace, "Component")) {
        system.elements.push_back({SystemNode::ElementKind::Component, system.components.size()});
        system.components.push_back(readComponent(child, path));
      } else if (xml::isElement(child, kSsdNamespace, "System")) {
        const std::string name = required(child, "name");
        system.elements.push_back({SystemNode::ElementKind::System, system.systems.size()});
        system.systems.push_back(readSystem(child, path + name + "."));
      } else if (xml::isElement(child, kSsdNamespace, "SignalDictionaryReference")) {
        system.elements.push_back(
            {SystemNode::ElementKind::DictionaryReference, system.references.size()});
        system.references.push_back(readReference(child));
      }
    }
  }

  ComponentNode readComponent(const xmlNode* node, const std::string& path) {
    ComponentNode component;
    component.name = required(node, "name");
    component.location = locationOf(node);
    const std::string owner = "component '" + path + component.name + "'";
    const std::string type = xml::attribute(node, "type").value_or(kFmuComponentType);
    if (type != kFmuComponentType) {
      unsupported(node, owner + " has type '" + type + "'; only " + kFmuComponentType +
                            " (an FMU) is supported");
    }
    if (const auto implementation = xml::attribute(node, "implementation");
        implementation && *implementation == "ModelExchange") {
      unsupported(node, owner + " asks for implementation='ModelExchange'; the master runs "
                                "FMUs as CoSimulation");
    }
    component.sourceText = required(node, "source");
    component.source = resolveSource(node, owner, component.sourceText);
    sources_.push_back({owner, component.sourceText, component.source});
    for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsdNamespace, "Connectors")) {
        appendConnectors(child, false, component.connectors);
      } else if (xml::isElement(child, kSsdNamespace, "ParameterBindings")) {
        appendBindings(child, owner, true, component.bindings);
      }
    }
    return component;
  }

  DictionaryReferenceNode readReference(const xmlNode* node) {
    DictionaryReferenceNode reference;
    reference.name = required(node, "name");
    reference.location = locationOf(node);
    reference.dictionary = required(node, "dictionary");
    for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsdNamespace, "Connectors")) {
        appendConnectors(child, true, reference.connectors);
      } else if (xml::isElement(child, kSsdNamespace, "ParameterBindings")) {
        unsupported(child, "signal dictionary reference '" + reference.name +
                               "' has parameter bindings; bind the parameters of the "
                               "components instead");
      }
    }
    return reference;
  }

  // SSP 1.0: source is a URI reference. file: URIs and plain (percent-encoded) paths are local;
  // relative ones are relative to the .ssd file. `owner` names the element in messages.
  std::filesystem::path resolveSource(const xmlNode* node, const std::string& owner,
                                      const std::string& text) const {
    std::filesystem::path resolved;
    try {
      if (text.rfind("file:", 0) == 0) {
        resolved = importer::pathFromFileUri(text).lexically_normal();
      } else if (text.find("://") != std::string::npos) {
        unsupported(node, owner + " has source '" + text + "'; only local files are supported");
      } else {
        const std::filesystem::path decoded = importer::percentDecodeUriPath(text);
        if (decoded.empty()) {
          fail(node, owner + " has an empty source");
        }
        const std::filesystem::path folder = std::filesystem::absolute(file()).parent_path();
        resolved = (decoded.is_absolute() ? decoded : folder / decoded).lexically_normal();
      }
    } catch (const Error& error) {
      if (error.code() != ErrorCode::InvalidArgument) {
        throw;
      }
      fail(node, owner + ": " + error.what());
    }
    // A package is a closed whole: a source climbing out of it would read the sharer's files.
    if (!packageRoot_.empty() && !isWithin(resolved, packageRoot_)) {
      fail(node, owner + " has source '" + text +
                     "', which lies outside the SSP package; a package's sources must name "
                     "files inside it");
    }
    return resolved;
  }

  // SSP 1.0 section 5.2.3, sourceBase="component": a relative URI resolved against the
  // component's source, i.e. a file inside the FMU. Kept relative to the FMU's root.
  std::filesystem::path resolveInComponent(const xmlNode* node, const std::string& owner,
                                           const std::string& text) const {
    std::filesystem::path decoded;
    try {
      decoded = std::filesystem::path(importer::percentDecodeUriPath(text)).lexically_normal();
    } catch (const Error& error) {
      fail(node, owner + ": " + error.what());
    }
    if (text.find(':') != std::string::npos || decoded.empty() || decoded.is_absolute() ||
        (!decoded.empty() && *decoded.begin() == "..")) {
      fail(node, owner + " has sourceBase='component' and source '" + text +
                     "'; that must be a relative path inside the FMU");
    }
    return decoded;
  }

  void appendConnectors(const xmlNode* connectors, bool inoutAllowed,
                        std::vector<Connector>& result) const {
    for (const xmlNode* child = connectors->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsdNamespace, "Connector")) {
        result.push_back(readConnector(child, inoutAllowed));
      }
    }
  }

  Connector readConnector(const xmlNode* node, bool inoutAllowed) const {
    Connector connector;
    connector.name = required(node, "name");
    const std::string kind = required(node, "kind");
    if (kind == "input") {
      connector.kind = ConnectorKind::Input;
    } else if (kind == "output") {
      connector.kind = ConnectorKind::Output;
    } else if (kind == "parameter") {
      connector.kind = ConnectorKind::Parameter;
    } else if (kind == "calculatedParameter") {
      connector.kind = ConnectorKind::CalculatedParameter;
    } else if (kind == "inout") {
      if (!inoutAllowed) {
        unsupported(node, "connector '" + connector.name +
                              "' has kind 'inout', which no FMI 2.0 causality matches (SSP 1.0 "
                              "allows it on signal dictionary references only)");
      }
      connector.kind = ConnectorKind::Inout;
    } else {
      fail(node, "connector '" + connector.name + "' has kind '" + kind +
                     "'; allowed are input, output, parameter, calculatedParameter");
    }
    readTypeChoice(node, "connector '" + connector.name + "'", connector, definitions_, *this);
    return connector;
  }

  void appendBindings(const xmlNode* bindings, const std::string& owner, bool ofComponent,
                      std::vector<BindingNode>& result) {
    for (const xmlNode* child = bindings->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsdNamespace, "ParameterBinding")) {
        result.push_back(readParameterBinding(child, owner, ofComponent));
      }
    }
  }

  SourceBase readSourceBase(const xmlNode* node, const std::string& what, bool ofComponent) const {
    const std::string base = xml::attribute(node, "sourceBase").value_or("SSD");
    if (base == "SSD") {
      return SourceBase::Ssd;
    }
    if (base != "component") {
      fail(node, what + " has sourceBase='" + base + "'; allowed are SSD and component");
    }
    if (!ofComponent) {
      unsupported(node, what + " has sourceBase='component', but it belongs to a system, which "
                               "has no component source to resolve against");
    }
    return SourceBase::Component;
  }

  BindingNode readParameterBinding(const xmlNode* node, const std::string& owner,
                                   bool ofComponent) {
    const std::string what = "ssd:ParameterBinding of " + owner;
    const std::string type = xml::attribute(node, "type").value_or(kParameterSetType);
    if (type != kParameterSetType) {
      unsupported(node, "ssd:ParameterBinding has type '" + type + "'; only " +
                            kParameterSetType + " (an SSP parameter set) is supported");
    }
    BindingNode binding;
    binding.location = locationOf(node);
    binding.prefix = xml::attribute(node, "prefix").value_or("");
    binding.sourceBase = readSourceBase(node, what, ofComponent);
    const xmlNode* inlineValues = nullptr;
    for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsdNamespace, "ParameterValues")) {
        if (inlineValues != nullptr) {
          fail(child, "ssd:ParameterBinding has more than one ssd:ParameterValues");
        }
        inlineValues = child;
      } else if (xml::isElement(child, kSsdNamespace, "ParameterMapping")) {
        if (binding.mapping) {
          fail(child, "ssd:ParameterBinding has more than one ssd:ParameterMapping");
        }
        binding.mapping = readMappingSource(child, owner, ofComponent);
      }
    }
    if (const auto source = xml::attribute(node, "source")) {
      if (inlineValues != nullptr) {
        fail(node, "ssd:ParameterBinding has both source='" + *source +
                       "' and ssd:ParameterValues; give one of them");
      }
      binding.sourceText = *source;
      if (binding.sourceBase == SourceBase::Component) {
        binding.source = resolveInComponent(node, "ssd:ParameterBinding", *source);
      } else {
        binding.source = resolveSource(node, "ssd:ParameterBinding", *source);
        sources_.push_back({"parameter binding of " + owner, binding.sourceText, binding.source});
        binding.set = readReferencedFile(node, "parameter binding source", binding.sourceText, [&] {
          return readParameterSetFile(binding.source, limits_);
        });
      }
    } else if (inlineValues != nullptr) {
      if (binding.sourceBase == SourceBase::Component) {
        fail(node, what + " has sourceBase='component' but no source");
      }
      binding.set = readInlineValues(inlineValues);
    } else {
      fail(node, "ssd:ParameterBinding has neither a source nor ssd:ParameterValues");
    }
    return binding;
  }

  ParameterMappingSource readMappingSource(const xmlNode* node, const std::string& owner,
                                           bool ofComponent) {
    const std::string type = xml::attribute(node, "type").value_or(kParameterMappingType);
    if (type != kParameterMappingType) {
      unsupported(node, "ssd:ParameterMapping has type '" + type + "'; only " +
                            kParameterMappingType + " (an SSP parameter mapping) is supported");
    }
    ParameterMappingSource mapping;
    mapping.where = file().string() + ": line " + std::to_string(xml::lineOf(node));
    mapping.sourceBase = readSourceBase(node, "ssd:ParameterMapping of " + owner, ofComponent);
    const xmlNode* inlineMapping = nullptr;
    for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, kSsmNamespace, "ParameterMapping")) {
        inlineMapping = child;
      }
    }
    if (const auto source = xml::attribute(node, "source")) {
      if (inlineMapping != nullptr) {
        fail(node, "ssd:ParameterMapping has both source='" + *source +
                       "' and an inline ssm:ParameterMapping; give one of them");
      }
      mapping.sourceText = *source;
      if (mapping.sourceBase == SourceBase::Component) {
        mapping.source = resolveInComponent(node, "ssd:ParameterMapping", *source);
      } else {
        mapping.source = resolveSource(node, "ssd:ParameterMapping", *source);
        sources_.push_back({"parameter mapping of " + owner, mapping.sourceText, mapping.source});
        mapping.mapping = readReferencedFile(node, "parameter mapping source", mapping.sourceText,
                                             [&] { return readParameterMappingFile(mapping.source, limits_); });
      }
    } else if (inlineMapping != nullptr) {
      mapping.mapping = readParameterMapping(inlineMapping, *this);
    } else {
      fail(node, "ssd:ParameterMapping has neither a source nor an inline ssm:ParameterMapping");
    }
    return mapping;
  }

  // A file a source names, read with the .ssd's limits; its errors name both files.
  template <typename Read>
  auto readReferencedFile(const xmlNode* node, const std::string& what, const std::string& text,
                          Read read) const -> decltype(read()) {
    try {
      return read();
    } catch (const Error& error) {
      throw Error(error.code(), file().string() + ": line " + std::to_string(xml::lineOf(node)) +
                                    ": " + what + " '" + text + "': " + error.what());
    }
  }

  // The ssv:ParameterSet inside ssd:ParameterValues (several sets are read as one).
  ParameterSet readInlineValues(const xmlNode* values) const {
    ParameterSet result;
    for (const xmlNode* set = values->children; set != nullptr; set = set->next) {
      if (xml::isElement(set, kSsvNamespace, "ParameterSet")) {
        ParameterSet read = readParameterSet(set, *this);
        result.name = std::move(read.name);
        result.values.insert(result.values.end(), read.values.begin(), read.values.end());
      }
    }
    return result;
  }

  void readSignalDictionaries(const xmlNode* node, const std::string& owner, SystemNode& system) {
    for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
      if (!xml::isElement(child, kSsdNamespace, "SignalDictionary")) {
        continue;
      }
      SignalDictionary dictionary;
      dictionary.name = required(child, "name");
      dictionary.location = locationOf(child);
      const std::string type = xml::attribute(child, "type").value_or(kSignalDictionaryType);
      if (type != kSignalDictionaryType) {
        unsupported(child, "ssd:SignalDictionary '" + dictionary.name + "' has type '" + type +
                               "'; only " + kSignalDictionaryType + " is supported");
      }
      const xmlNode* inlineDictionary = nullptr;
      for (const xmlNode* inner = child->children; inner != nullptr; inner = inner->next) {
        if (xml::isElement(inner, kSsbNamespace, "SignalDictionary")) {
          inlineDictionary = inner;
        }
      }
      if (const auto source = xml::attribute(child, "source")) {
        if (inlineDictionary != nullptr) {
          fail(child, "ssd:SignalDictionary '" + dictionary.name +
                          "' has both a source and an inline ssb:SignalDictionary");
        }
        dictionary.sourceText = *source;
        dictionary.source = resolveSource(child, "signal dictionary '" + dictionary.name + "'", *source);
        sources_.push_back({"signal dictionary '" + dictionary.name + "' of " + owner,
                            dictionary.sourceText, dictionary.source});
        dictionary.entries = readReferencedFile(child, "signal dictionary source", *source, [&] {
          return readSignalDictionaryFile(dictionary.source, limits_);
        });
      } else if (inlineDictionary != nullptr) {
        dictionary.entries = readDictionaryEntries(inlineDictionary, *this);
      } else {
        fail(child, "ssd:SignalDictionary '" + dictionary.name +
                        "' has neither a source nor an inline ssb:SignalDictionary");
      }
      for (const SignalDictionary& known : system.dictionaries) {
        if (known.name == dictionary.name) {
          fail(child, owner + " defines signal dictionary '" + dictionary.name + "' twice");
        }
      }
      system.dictionaries.push_back(std::move(dictionary));
    }
  }

  void readConnections(const xmlNode* connections, SystemNode& system) const {
    for (const xmlNode* child = connections->children; child != nullptr; child = child->next) {
      if (!xml::isElement(child, kSsdNamespace, "Connection")) {
        continue;
      }
      ConnectionNode connection;
      connection.location = locationOf(child);
      connection.start.element = xml::attribute(child, "startElement").value_or("");
      connection.start.connector = required(child, "startConnector");
      connection.end.element = xml::attribute(child, "endElement").value_or("");
      connection.end.connector = required(child, "endConnector");
      if (const auto suppress = xml::attribute(child, "suppressUnitConversion")) {
        connection.suppressUnitConversion = toBool(child, "suppressUnitConversion", *suppress);
      }
      connection.transformation = readTransformation(
          child,
          "connection '" + toString(Connection{connection.start, connection.end}) + "'", *this);
      system.connections.push_back(std::move(connection));
    }
  }

  xml::Limits limits_;
  std::filesystem::path packageRoot_;
  FileDefinitions definitions_;
  std::vector<SourceReference> sources_;
};

}  // namespace

SystemTree parseSystemTree(const std::string& text, const std::filesystem::path& ssdFile,
                           const xml::Limits& limits, const std::filesystem::path& packageRoot) {
  const xml::Document document = xml::parse(text, ssdFile.string(), limits);
  return SsdReader(ssdFile, limits, packageRoot).read(document.get());
}

SystemTree readSystemTree(const std::filesystem::path& ssdFile, const xml::Limits& limits,
                          const std::filesystem::path& packageRoot) {
  const xml::Document document = xml::readFile(ssdFile, limits);
  return SsdReader(ssdFile, limits, packageRoot).read(document.get());
}

SystemStructure parseSystemStructure(const std::string& text, const std::filesystem::path& ssdFile,
                                     const xml::Limits& limits,
                                     const std::filesystem::path& packageRoot) {
  SystemStructure structure = flattenSystem(parseSystemTree(text, ssdFile, limits, packageRoot));
  validateStructure(structure);
  return structure;
}

SystemStructure readSystemStructure(const std::filesystem::path& ssdFile,
                                    const xml::Limits& limits,
                                    const std::filesystem::path& packageRoot) {
  SystemStructure structure = flattenSystem(readSystemTree(ssdFile, limits, packageRoot));
  validateStructure(structure);
  return structure;
}

}  // namespace flexarm::ssp

#pragma once
// An SSP 1.0 System Structure Description as written: the root system with its nested systems
// to any depth, components, signal dictionaries and the references to them, connectors,
// connections (with their transformations) and parameter bindings (with their mappings), each
// element with the file and line it came from. ssd_reader.hpp fills it; flatten.hpp turns it into
// the flat SystemStructure the master runs, so that nothing after the loader sees a hierarchy.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/ssp/common_content.hpp"
#include "tools/ssp/ssv_reader.hpp"
#include "tools/ssp/system_structure.hpp"

namespace flexarm::ssp {

// "x.ssd: line 12", for messages.
struct Location {
  std::filesystem::path file;
  long line = 0;

  std::string text() const;
};

// An ssd:ParameterBinding as read: its set (read unless it lies inside the FMU) and mapping.
struct BindingNode {
  Location location;
  std::string prefix;
  SourceBase sourceBase = SourceBase::Ssd;
  std::string sourceText;
  std::filesystem::path source;   // resolved (inside the FMU: relative to its root)
  ParameterSet set;               // empty when sourceBase is Component
  std::optional<ParameterMappingSource> mapping;
};

struct ComponentNode {
  std::string name;
  Location location;
  std::string sourceText;
  std::filesystem::path source;
  std::vector<Connector> connectors;
  std::vector<BindingNode> bindings;
};

// An ssd:SignalDictionaryReference: an element whose connectors are entries of a dictionary.
struct DictionaryReferenceNode {
  std::string name;
  Location location;
  std::string dictionary;
  std::vector<Connector> connectors;
};

// An ssb:DictionaryEntry: one signal of a dictionary, with its type.
struct DictionaryEntry {
  std::string name;
  Connector declared;  // name, type, unit and enumeration with their definitions (kind unused)
};

// An ssd:SignalDictionary of a system: inline ssb:SignalDictionary or an .ssb file.
struct SignalDictionary {
  std::string name;
  Location location;
  std::string sourceText;
  std::filesystem::path source;
  std::vector<DictionaryEntry> entries;

  const DictionaryEntry* findEntry(std::string_view entryName) const;
};

struct ConnectionNode {
  Location location;
  ConnectionEnd start;  // element empty: a connector of this system
  ConnectionEnd end;
  bool suppressUnitConversion = false;
  std::optional<Transformation> transformation;
};

struct SystemNode {
  enum class ElementKind { Component, System, DictionaryReference };
  struct ElementRef {
    ElementKind kind;
    std::size_t index;  // into components, systems or references
  };

  std::string name;
  Location location;
  std::vector<Connector> connectors;
  std::vector<BindingNode> bindings;
  std::vector<ComponentNode> components;
  std::vector<SystemNode> systems;
  std::vector<DictionaryReferenceNode> references;
  std::vector<ElementRef> elements;  // every element in file order
  std::vector<ConnectionNode> connections;
  std::vector<SignalDictionary> dictionaries;
};

struct SystemTree {
  std::filesystem::path file;
  std::string name;
  std::string version;
  SystemNode root;
  std::optional<DefaultExperiment> defaultExperiment;
  std::vector<SourceReference> sources;  // every file referenced, in file order
};

}  // namespace flexarm::ssp

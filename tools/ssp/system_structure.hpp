#pragma once
// The data model of an SSP 1.0 System Structure Description (.ssd) as the master runs it: the
// system flattened (flatten.hpp) into plain FMU components, their connectors, the connections
// between them and the parameter values that apply to each. A nested system's components are
// named by their path, "outer.inner.component"; a connection that passed through the connectors
// of nested systems or through a signal dictionary joins the two components it links and keeps
// the stages it passed (`path`), each with its transformation and the units declared at its
// ends; a parameter binding of a system is distributed to the components it reaches. The
// hierarchical form as read is system_tree.hpp. Plain data, no libxml2.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tools/ssp/common_content.hpp"

namespace flexarm::ssp {

// SSP 1.0 ssd:Connector, attribute kind. "inout" is valid only on a signal dictionary reference
// (SSP 1.0 section 5.2.1), which FMI 2.0 has no causality for; the reader refuses it elsewhere.
enum class ConnectorKind { Input, Output, Parameter, CalculatedParameter, Inout };

// SSP 1.0 section 4.5.1, the type choice ssc:Real, ssc:Integer, ssc:Boolean, ssc:String,
// ssc:Enumeration (ssc:Binary is refused by the reader).
enum class ConnectorType { Real, Integer, Boolean, String, Enumeration };

std::string_view toString(ConnectorKind kind);  // the XML spelling: "calculatedParameter", ...
std::string_view toString(ConnectorType type);  // "Real", ...
// Whether a connection may join the two types: equal, or Integer and Enumeration, which are both
// fmi2Integer (FMI 2.0 section 2.1.7).
bool typesFit(ConnectorType a, ConnectorType b);

struct Connector {
  std::string name;
  ConnectorKind kind = ConnectorKind::Input;
  std::optional<ConnectorType> type;  // the type element is optional in SSP 1.0
  std::string unit;                   // ssc:Real unit, if given
  std::string enumeration{};          // ssc:Enumeration name, if given
  // The definitions the connector's file gives for them (ssd:Units, ssd:Enumerations), if any.
  std::optional<md::BaseUnit> unitDefinition{};
  std::optional<EnumerationDefinition> enumerationDefinition{};

  bool operator==(const Connector&) const = default;
};

// What one end of a stage declares of the value that passes: its type, unit and enumeration,
// each with its definition where the file gives one. Empty parts were not declared.
struct DeclaredType {
  std::optional<ConnectorType> type;
  std::string unit;
  std::optional<md::BaseUnit> unitDefinition;
  std::optional<EnumerationDefinition> enumeration;

  bool operator==(const DeclaredType&) const = default;
};
DeclaredType declaredType(const Connector& connector);

// One stage on the way a value takes to the variable that receives it: a connection (through
// the connectors of systems and signal dictionaries there are several in a row) or a parameter
// mapping entry. SSP 1.0 section 5.3.2: unit conversion between the declared units of its two
// ends first, unless suppressUnitConversion, then the transformation.
struct ValueStep {
  std::string what;  // "x.ssd: line 12: connection 'a.y -> sub.u'", for messages
  DeclaredType from;
  DeclaredType to;
  bool suppressUnitConversion = false;
  std::optional<Transformation> transformation;

  bool operator==(const ValueStep&) const = default;
};

// An ssv:Enumeration value: the item's name, and the enumeration type it names, if it does.
struct EnumerationItemValue {
  std::string item;
  std::string type;

  bool operator==(const EnumerationItemValue&) const = default;
};

// One ssv:Parameter with its single value element.
using ParameterData = std::variant<double, int, bool, std::string, EnumerationItemValue>;

struct ParameterValue {
  std::string name;
  ParameterData value;
  std::string unit;  // ssv:Real unit, if given
  // The definitions the set's ssv:Units and ssv:Enumerations give for the unit and the value's
  // enumeration type, if any.
  std::optional<md::BaseUnit> unitDefinition{};
  std::optional<EnumerationDefinition> enumerationDefinition{};
  // The stages between the set and the variable: the mapping entry that renamed it, and the
  // connections from the system connector a system-level binding set, in order. Empty for a
  // value bound to the component directly.
  std::vector<ValueStep> path{};

  ConnectorType type() const;
  bool operator==(const ParameterValue&) const = default;
};

// SSP 1.0 section 5.2.3: a source resolved against the .ssd (the default) or against the
// component's own source, i.e. a file inside the FMU.
enum class SourceBase { Ssd, Component };

// An ssm:MappingEntry (SSP 1.0 section 7).
struct MappingEntry {
  std::string source;
  std::string target;
  bool suppressUnitConversion = false;
  std::optional<Transformation> transformation;
  std::string where;  // "x.ssm: line 4", for messages

  bool operator==(const MappingEntry&) const = default;
};

struct ParameterMapping {
  std::vector<MappingEntry> entries;
  bool operator==(const ParameterMapping&) const = default;
};

// An ssd:ParameterMapping: inline, in an .ssm beside the .ssd, or in an .ssm inside the FMU
// (read when the FMU is opened).
struct ParameterMappingSource {
  SourceBase sourceBase = SourceBase::Ssd;
  std::string sourceText;          // empty for an inline mapping
  std::filesystem::path source;    // resolved (inside the FMU: relative to its root)
  std::optional<ParameterMapping> mapping;  // absent until read when it lies in the FMU
  std::string where;               // "x.ssd: line 9", for messages

  bool operator==(const ParameterMappingSource&) const = default;
};

// An ssd:ParameterBinding of a component, or the part of a system's binding that reaches it:
// the values of its ssv:ParameterSet (inline in ssd:ParameterValues, or in the .ssv file its
// source names) that apply to this component, with names as in the component.
struct ParameterBinding {
  std::string prefix;            // SSP 1.0 attribute prefix, prepended to every name of the set
  std::string parameterSetName;  // ssv:ParameterSet name
  std::vector<ParameterValue> values;
  std::string sourceText{};        // the source attribute as written; empty for inline values
  std::filesystem::path source{};  // the .ssv it names, resolved like a component source
  // Component: the .ssv lies inside the FMU (`source` relative to its root); its values, and
  // those of a mapping, are read when the FMU is opened (readComponentBinding).
  SourceBase sourceBase{SourceBase::Ssd};
  std::optional<ParameterMappingSource> mapping{};  // kept until applied (values are mapped)
  std::string origin{};  // "x.ssd: line 7: parameter binding of system 'sub'", for messages

  // The variable a value of this binding sets: the prefix followed by the value's name.
  std::string boundName(const ParameterValue& value) const { return prefix + value.name; }
  bool operator==(const ParameterBinding&) const = default;
};

struct Component {
  std::string name;                   // its path: "outer.inner.component" in a nested system
  std::string sourceText;             // the source attribute as written (a URI reference)
  std::filesystem::path source;       // resolved: relative references from the .ssd's folder
  std::vector<Connector> connectors;
  // In the order they apply: the component's own bindings, then those of the systems above it,
  // innermost first, so that later ones win (SSP 1.0 section 5.2.3: "bindings at a system level
  // take precedence over bindings at a sub-system or component level").
  std::vector<ParameterBinding> parameterBindings;

  const Connector* findConnector(std::string_view connectorName) const;
  bool operator==(const Component&) const = default;
};

// One end of a flat connection: a component (by its path) and its connector. An empty element
// names the root system itself (SSP 1.0: startElement and endElement are optional and then refer
// to the enclosing system's connectors).
struct ConnectionEnd {
  std::string element;
  std::string connector;

  bool isSystem() const { return element.empty(); }
  bool operator==(const ConnectionEnd&) const = default;
};

// "plant.torque", or "torque" for a connector of the system itself.
std::string toString(const ConnectionEnd& end);

// A connection from a source (an output or calculated parameter, or a connector of the root
// system) to a sink, however many connectors of nested systems and signal dictionaries it passed:
// `path` holds its stages in order (one for a connection within one system).
struct Connection {
  ConnectionEnd start;
  ConnectionEnd end;
  std::vector<ValueStep> path{};

  bool operator==(const Connection&) const = default;
};

// "plant.y -> controller.u"
std::string toString(const Connection& connection);

// ssd:DefaultExperiment of the SystemStructureDescription.
struct DefaultExperiment {
  std::optional<double> startTime;
  std::optional<double> stopTime;

  bool operator==(const DefaultExperiment&) const = default;
};

// A file the description references (a component's FMU, an .ssv, an .ssm, an .ssb), as a
// package must carry it. Sources inside an FMU (sourceBase="component") are not listed.
struct SourceReference {
  std::string owner;   // "component 'plant'", "parameter binding of system 'sub'", ...
  std::string text;    // the source attribute as written
  std::filesystem::path file;

  bool operator==(const SourceReference&) const = default;
};

struct SystemStructure {
  std::filesystem::path file;  // the .ssd it was read from
  std::string name;            // SystemStructureDescription name
  std::string version;         // SSP version, "1.0"
  std::string systemName;      // the root ssd:System's name
  std::vector<Connector> systemConnectors;  // the root system's own connectors
  std::vector<Component> components;        // depth first, in file order
  std::vector<Connection> connections;
  std::optional<DefaultExperiment> defaultExperiment;
  std::vector<SourceReference> sources;     // in file order

  const Component* findComponent(std::string_view componentName) const;
  const Connector* findSystemConnector(std::string_view connectorName) const;
  // The connector an end names, or nullptr when its component or connector does not exist.
  const Connector* findConnector(const ConnectionEnd& end) const;
  bool operator==(const SystemStructure&) const = default;
};

}  // namespace flexarm::ssp

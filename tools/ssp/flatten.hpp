#pragma once
// Flattens an SSP 1.0 system hierarchy (system_tree.hpp) into the plain SystemStructure the master
// runs, once, when the system is loaded: after this nothing knows of nested systems, signal
// dictionaries, system-level bindings or parameter mappings.
//
// Components. Every component at any depth, depth first in file order, named by its path:
// "outer.inner.component" for a component of system "inner" inside system "outer" of the root.
//
// Connections. Values flow as SSP 1.0 section 5.3.2 ("Allowed connections") says, whichever end
// is written first: from an output or calculated parameter of an element, or an input or
// parameter of the enclosing system, to an input or parameter of an element, or an output or
// calculated parameter of the enclosing system. The connectors of nested systems pass values
// through, and so do the entries of a signal dictionary (section 5.3.3), which all references to
// it share: each entry takes its value from one connection and gives it to all the others. Every
// component input or parameter that a chain of connections reaches from a component output or
// calculated parameter becomes one flat connection between the two, with the chain's stages in
// order (each with its transformation and the units declared at its ends). Chains from or to a
// connector of the root system are kept as connections of the system itself.
//
// Parameters (section 5.2.3). A component's own bindings apply to its variables; a system's
// bindings apply to hierarchical names: a connector of the system by its name, a variable of an
// element by "element.name" (to any depth; a name that fits several elements, by punning, applies
// to all). A value bound to a system connector goes to every component variable the connector's
// connections reach, through their transformations. The order of application is the standard's
// precedence: a component's own bindings first, then those of the systems above it, innermost
// first; within one element in file order, so later ones win.
//
// Problems are one line naming the file, the line and the element ("x.ssd: line 12: system
// 'sub': ..."): an element name used twice in a system, a connection to an element or connector
// that does not exist, two ends that both give (or both take) a value, declared types that do not
// match, a connector fed by two connections, a cycle of pass-through connectors, a signal
// dictionary that no enclosing system defines, a bound name that names nothing.
#include "tools/ssp/system_structure.hpp"
#include "tools/ssp/system_tree.hpp"

namespace flexarm::ssp {

// Throws flexarm::Error(InvalidArgument) for the problems above.
SystemStructure flattenSystem(const SystemTree& tree);

}  // namespace flexarm::ssp

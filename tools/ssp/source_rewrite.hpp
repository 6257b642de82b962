#pragma once
// The text of an .ssd with the source attributes of its ssd:Component, ssd:ParameterBinding,
// ssd:ParameterMapping and ssd:SignalDictionary elements replaced (not those resolved inside an
// FMU, sourceBase="component"), and nothing else changed: the document is read through the hardened reader,
// the attributes are set in the libxml2 tree and the tree is written back (comments, annotations,
// namespaces and attribute order as they were; libxml2 writes the XML declaration as
// version 1.0, UTF-8). `flexarm pack` points the sources of a system into its package this way.
#include <libxml/tree.h>

#include <filesystem>
#include <map>
#include <string>

#include "tools/ssp/hardened_xml.hpp"

namespace flexarm::ssp {

// Source attribute as written -> its replacement.
using SourceReplacements = std::map<std::string, std::string, std::less<>>;

// Throws flexarm::Error as xml::readFile does, and flexarm::Error(InvalidArgument) naming the
// source when an element has a source that `replacements` lacks.
std::string rewriteSources(const std::filesystem::path& ssdFile,
                           const SourceReplacements& replacements, const xml::Limits& limits = {});

// The same on a parsed document (`ssdFile` names it in messages), for a caller that changes more.
void rewriteSources(xmlDoc* document, const SourceReplacements& replacements,
                    const std::filesystem::path& ssdFile);

// The document as libxml2 writes it back (the XML declaration as version 1.0, UTF-8).
std::string serialiseDocument(xmlDoc* document, const std::filesystem::path& ssdFile);

}  // namespace flexarm::ssp

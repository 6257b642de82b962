#pragma once
// Reads the common content of SSP 1.0 (section 4, namespace ssc) for the readers of every file
// kind: the file-scoped unit and enumeration definitions, a connector's type choice, and the
// transformation choice of a connection or mapping entry. Messages name the file and the line.
#include <libxml/tree.h>

#include <optional>
#include <string>
#include <string_view>

#include "tools/ssp/common_content.hpp"
#include "tools/ssp/element_reader.hpp"
#include "tools/ssp/namespaces.hpp"
#include "tools/ssp/system_structure.hpp"

namespace flexarm::ssp {

// The <Units> and <Enumerations> children (in `fileNamespace`, e.g. ssd:Units) of a file's top
// element, each ssc:Unit with its ssc:BaseUnit and each ssc:Enumeration with its ssc:Items.
// Fails on a unit or enumeration defined twice, a unit without its BaseUnit, a malformed number.
FileDefinitions readFileDefinitions(const xmlNode* topElement, std::string_view fileNamespace,
                                    const ElementReader& reader);

// The type choice among the children of `owner` (an ssd:Connector or ssb:DictionaryEntry) into
// `declared`: ssc:Real (unit), ssc:Integer, ssc:Boolean, ssc:String, ssc:Enumeration (name), with
// the definitions `definitions` gives. ssc:Binary is refused as unsupported; a unit or an
// enumeration the file does not define is kept by name (an FMU's description may define it).
void readTypeChoice(const xmlNode* owner, const std::string& ownerText, Connector& declared,
                    const FileDefinitions& definitions, const ElementReader& reader);

// The transformation among the children of `owner` (an ssd:Connection or ssm:MappingEntry), if
// it has one; fails on two, on a mapping without entries and on malformed values.
std::optional<Transformation> readTransformation(const xmlNode* owner, const std::string& ownerText,
                                                 const ElementReader& reader);

}  // namespace flexarm::ssp

#pragma once
// Validation of a modelDescription.xml against the official FMI 2.0 XML schema
// (fmi2ModelDescription.xsd and the files it includes) or the FMI 3.0 one, with libxml2's XML
// Schema support.
#include <filesystem>
#include <string>
#include <vector>

namespace flexarm::md {

// Every schema violation as "line N: message", in document order; empty when the document is
// valid. A document that is not well-formed XML (or breaks the parser's limits) gives one message.
// The schema is read from schemaFolder/fmi2ModelDescription.xsd on every call (no cache, no global
// state); throws flexarm::Error(Io) when it cannot be loaded.
std::vector<std::string> validateAgainstSchema(const std::string& xmlText, const std::filesystem::path& schemaFolder);

// The same against the FMI 3.0 schema, schemaFolder/fmi3ModelDescription.xsd (the schema folder of
// the 3.0.2 standard).
std::vector<std::string> validateAgainstFmi3Schema(const std::string& xmlText, const std::filesystem::path& schemaFolder);

}  // namespace flexarm::md

#pragma once
// Test helper: validates an SSP 1.0 file against the standard's own XML schemas in
// ../shared/ssp-schema (SystemStructureDescription.xsd for .ssd, ...ParameterValues.xsd for .ssv,
// ...ParameterMapping.xsd for .ssm, ...SignalDictionary.xsd for .ssb), with libxml2's XML Schema
// support; tests skip with a message where the folder is absent.
#include <libxml/parser.h>
#include <libxml/xmlschemas.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace flexarm::testing {

// Where the schemas are: FLEXARM_SSP_SCHEMA_DIR, else ../shared/ssp-schema beside the source tree.
inline std::filesystem::path sspSchemaFolder() {
  if (const char* folder = std::getenv("FLEXARM_SSP_SCHEMA_DIR")) return folder;
  return std::filesystem::path(FLEXARM_SOURCE_DIR) / ".." / "shared" / "ssp-schema";
}

inline bool haveSspSchemas() {
  return std::filesystem::exists(sspSchemaFolder() / "SystemStructureDescription.xsd");
}

// The schema file for a file name by its extension (.ssd, .ssv, .ssm, .ssb), or empty.
inline std::filesystem::path sspSchemaFor(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  const char* name = extension == ".ssd"   ? "SystemStructureDescription.xsd"
                     : extension == ".ssv" ? "SystemStructureParameterValues.xsd"
                     : extension == ".ssm" ? "SystemStructureParameterMapping.xsd"
                     : extension == ".ssb" ? "SystemStructureSignalDictionary.xsd"
                                           : nullptr;
  return name == nullptr ? std::filesystem::path() : sspSchemaFolder() / name;
}

namespace detail {
inline void collectSchemaMessage(void* context, const char* format, ...) {
  char text[1024];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(text, sizeof text, format, arguments);
  va_end(arguments);
  static_cast<std::string*>(context)->append(text);
}
}  // namespace detail

// Every problem libxml2 reports, one string; empty when the text conforms to the schema.
inline std::string sspSchemaProblems(const std::string& text, const std::filesystem::path& schemaFile) {
  std::string messages;
  std::unique_ptr<xmlSchemaParserCtxt, void (*)(xmlSchemaParserCtxt*)> parser(
      xmlSchemaNewParserCtxt(schemaFile.string().c_str()), xmlSchemaFreeParserCtxt);
  if (!parser) return "cannot read " + schemaFile.string();
  xmlSchemaSetParserErrors(parser.get(), detail::collectSchemaMessage, detail::collectSchemaMessage, &messages);
  std::unique_ptr<xmlSchema, void (*)(xmlSchema*)> schema(xmlSchemaParse(parser.get()), xmlSchemaFree);
  if (!schema) return "cannot parse " + schemaFile.string() + ": " + messages;
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> document(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), "document.xml", nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      xmlFreeDoc);
  if (!document) return "not well-formed XML";
  std::unique_ptr<xmlSchemaValidCtxt, void (*)(xmlSchemaValidCtxt*)> validator(
      xmlSchemaNewValidCtxt(schema.get()), xmlSchemaFreeValidCtxt);
  xmlSchemaSetValidErrors(validator.get(), detail::collectSchemaMessage, detail::collectSchemaMessage, &messages);
  const int result = xmlSchemaValidateDoc(validator.get(), document.get());
  if (result != 0 && messages.empty()) messages = "does not conform (libxml2 code " + std::to_string(result) + ")";
  return messages;
}

}  // namespace flexarm::testing

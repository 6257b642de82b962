#include "modelDescription/xsd_check.hpp"

#include <libxml/xmlschemas.h>

#include <memory>

#include "common/error.hpp"
#include "common/path_text.hpp"
#include "modelDescription/xml_support.hpp"

namespace flexarm::md {

namespace {

struct SchemaParserDeleter {
  void operator()(xmlSchemaParserCtxt* p) const { xmlSchemaFreeParserCtxt(p); }
};
struct SchemaDeleter {
  void operator()(xmlSchema* s) const { xmlSchemaFree(s); }
};
struct ValidDeleter {
  void operator()(xmlSchemaValidCtxt* v) const { xmlSchemaFreeValidCtxt(v); }
};

// One version's schema: its root file and the name messages give it.
struct SchemaFile {
  const char* file;
  const char* label;
};
constexpr SchemaFile kFmi2Schema{"fmi2ModelDescription.xsd", "FMI 2.0"};
constexpr SchemaFile kFmi3Schema{"fmi3ModelDescription.xsd", "FMI 3.0"};

std::unique_ptr<xmlSchema, SchemaDeleter> loadSchema(const std::filesystem::path& folder, const SchemaFile& which) {
  const std::filesystem::path file = folder / which.file;
  const std::string label = which.label;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error(ErrorCode::Io, "cannot load the " + label + " schema: " + file.string() + " does not exist");

  std::unique_ptr<xmlSchemaParserCtxt, SchemaParserDeleter> parser(xmlSchemaNewParserCtxt(utf8Path(file).c_str()));
  if (!parser) throw Error(ErrorCode::Io, "cannot load the " + label + " schema " + file.string());
  // Per-call collection of the schema parser's messages (never libxml2's global handlers).
  xml::MessageLog log;
  xmlSchemaSetParserStructuredErrors(parser.get(), xml::MessageLog::collect, &log);
  std::unique_ptr<xmlSchema, SchemaDeleter> schema(xmlSchemaParse(parser.get()));
  if (!schema) {
    std::string detail;
    for (const xml::Message& m : log.errors) detail += "; " + xml::format(m);
    throw Error(ErrorCode::Io, "cannot load the " + label + " schema " + file.string() + detail);
  }
  return schema;
}

std::vector<std::string> validate(const std::string& xmlText, const std::filesystem::path& schemaFolder,
                                  const SchemaFile& which) {
  xml::initialiseLibxml2();
  const auto schema = loadSchema(schemaFolder, which);

  xml::DocPtr doc;
  try {
    doc = xml::readHardened(xmlText, "modelDescription.xml");
  } catch (const Error& e) {
    if (e.code() != ErrorCode::Parse) throw;
    return {e.what()};
  }

  std::unique_ptr<xmlSchemaValidCtxt, ValidDeleter> validator(xmlSchemaNewValidCtxt(schema.get()));
  if (!validator) throw Error(ErrorCode::Io, "libxml2 could not create a schema validation context");
  xml::MessageLog log;
  xmlSchemaSetValidStructuredErrors(validator.get(), xml::MessageLog::collect, &log);
  const int rc = xmlSchemaValidateDoc(validator.get(), doc.get());

  std::vector<std::string> messages;
  for (const xml::Message& m : log.errors) messages.push_back(xml::format(m));
  if (rc != 0 && messages.empty())
    messages.push_back(rc < 0 ? "libxml2 could not validate the document (internal error)"
                              : std::string("the document does not conform to the ") + which.label + " schema");
  return messages;
}

}  // namespace

std::vector<std::string> validateAgainstSchema(const std::string& xmlText, const std::filesystem::path& schemaFolder) {
  return validate(xmlText, schemaFolder, kFmi2Schema);
}

std::vector<std::string> validateAgainstFmi3Schema(const std::string& xmlText, const std::filesystem::path& schemaFolder) {
  return validate(xmlText, schemaFolder, kFmi3Schema);
}

}  // namespace flexarm::md

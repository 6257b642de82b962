#pragma once
// Internal to flexarm_md_xml: libxml2's xmlTextWriter behind a class that turns every failed call
// into an exception and checks every string before it is written (the FMI 2.0 and 3.0 writers).
#include <libxml/xmlwriter.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "common/error.hpp"
#include "modelDescription/lexical.hpp"

namespace flexarm::md::xml {

// True when text is well-formed UTF-8 (no overlong forms, no surrogates) of XML 1.0 characters only.
bool isXmlText(std::string_view text);

struct WriterDeleter {
  void operator()(xmlTextWriter* w) const { xmlFreeTextWriter(w); }
};
struct BufferDeleter {
  void operator()(xmlBuffer* b) const { xmlBufferFree(b); }
};

inline const xmlChar* xmlText(const char* text) { return reinterpret_cast<const xmlChar*>(text); }

// A thin wrapper that turns every failed libxml2 call into an exception and checks every string.
class TextWriter {
 public:
  TextWriter() : buffer_(xmlBufferCreate()) {
    if (!buffer_) throw Error(ErrorCode::Io, "libxml2 could not allocate an output buffer");
    writer_.reset(xmlNewTextWriterMemory(buffer_.get(), 0));
    if (!writer_) throw Error(ErrorCode::Io, "libxml2 could not create an xmlTextWriter");
    check(xmlTextWriterSetIndent(writer_.get(), 1), "xmlTextWriterSetIndent");
    check(xmlTextWriterSetIndentString(writer_.get(), xmlText("  ")), "xmlTextWriterSetIndentString");
    check(xmlTextWriterStartDocument(writer_.get(), "1.0", "UTF-8", nullptr), "xmlTextWriterStartDocument");
  }

  void start(const char* element) {
    element_ = element;
    check(xmlTextWriterStartElement(writer_.get(), xmlText(element)), element);
  }
  void end() { check(xmlTextWriterEndElement(writer_.get()), "xmlTextWriterEndElement"); }

  void text(const char* name, std::string_view value) {
    if (!isXmlText(value))
      throw Error(ErrorCode::InvalidArgument, "attribute " + std::string(name) + " of <" + element_ + "> (" + where_ +
                                                  ") is not valid UTF-8 or holds a character XML 1.0 cannot represent");
    const std::string copy(value);  // NUL-terminated for libxml2
    check(xmlTextWriterWriteAttribute(writer_.get(), xmlText(name), xmlText(copy.c_str())), name);
  }
  void nonEmpty(const char* name, const std::string& value) {
    if (!value.empty()) text(name, value);
  }
  void flag(const char* name, bool value) { text(name, value ? "true" : "false"); }
  void trueOnly(const char* name, bool value) {
    if (value) flag(name, true);
  }
  void number(const char* name, double value) { text(name, formatDouble(value)); }
  void number(const char* name, const std::optional<double>& value) {
    if (value) number(name, *value);
  }
  template <typename Int>
  void integer(const char* name, Int value) {
    text(name, std::to_string(value));
  }
  template <typename Int>
  void integer(const char* name, const std::optional<Int>& value) {
    if (value) integer(name, *value);
  }

  // Where the next strings come from, for error messages ("variable 'torque'").
  void at(std::string where) { where_ = std::move(where); }

  std::string finish() {
    check(xmlTextWriterEndDocument(writer_.get()), "xmlTextWriterEndDocument");
    writer_.reset();  // flushes into the buffer
    return std::string(reinterpret_cast<const char*>(xmlBufferContent(buffer_.get())),
                       static_cast<std::size_t>(xmlBufferLength(buffer_.get())));
  }

 private:
  static void check(int rc, const char* what) {
    if (rc < 0) throw Error(ErrorCode::Io, std::string("libxml2 xmlTextWriter failed at ") + what);
  }

  std::unique_ptr<xmlBuffer, BufferDeleter> buffer_;
  std::unique_ptr<xmlTextWriter, WriterDeleter> writer_;
  std::string element_;
  std::string where_ = "fmiModelDescription";
};

}  // namespace flexarm::md::xml

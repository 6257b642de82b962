#include "tools/ssp/source_rewrite.hpp"

#include <libxml/tree.h>
#include <libxml/xmlsave.h>

#include <memory>
#include <vector>

#include "common/error.hpp"
#include "tools/ssp/ssd_reader.hpp"

namespace flexarm::ssp {
namespace {

struct SaveContextCloser {
  void operator()(xmlSaveCtxt* context) const noexcept { xmlSaveClose(context); }
};
struct BufferFreer {
  void operator()(xmlBuffer* buffer) const noexcept { xmlBufferFree(buffer); }
};

// The elements whose source names a file of the system (SSP 1.0 sections 5.2.3, 5.3.3, 5.4); a
// source resolved against the component (sourceBase="component") lies inside the FMU and stays.
bool hasSource(const xmlNode* node) {
  const bool referencing = xml::isElement(node, kSsdNamespace, "Component") ||
                           xml::isElement(node, kSsdNamespace, "ParameterBinding") ||
                           xml::isElement(node, kSsdNamespace, "ParameterMapping") ||
                           xml::isElement(node, kSsdNamespace, "SignalDictionary");
  return referencing && xml::attribute(node, "sourceBase").value_or("SSD") != "component";
}

void replaceSource(xmlNode* node, const SourceReplacements& replacements,
                   const std::filesystem::path& ssdFile) {
  const auto source = xml::attribute(node, "source");
  if (!source) {
    return;
  }
  const auto replacement = replacements.find(*source);
  if (replacement == replacements.end()) {
    throw Error(ErrorCode::InvalidArgument,
                ssdFile.string() + ": line " + std::to_string(xml::lineOf(node)) + ": " +
                    xml::displayName(node) + " source '" + *source + "' has no replacement");
  }
  if (xmlSetProp(node, reinterpret_cast<const xmlChar*>("source"),
                 reinterpret_cast<const xmlChar*>(replacement->second.c_str())) == nullptr) {
    throw Error(ErrorCode::Io, ssdFile.string() + ": out of memory while rewriting sources");
  }
}

}  // namespace

// Libxml2's own writer, without reformatting: the text between elements stays as it was.
std::string serialiseDocument(xmlDoc* document, const std::filesystem::path& ssdFile) {
  const std::unique_ptr<xmlBuffer, BufferFreer> buffer(xmlBufferCreate());
  if (!buffer) {
    throw Error(ErrorCode::Io, ssdFile.string() + ": out of memory while writing");
  }
  {
    const std::unique_ptr<xmlSaveCtxt, SaveContextCloser> context(
        xmlSaveToBuffer(buffer.get(), "UTF-8", 0));
    if (!context || xmlSaveDoc(context.get(), document) < 0) {
      throw Error(ErrorCode::Io, ssdFile.string() + ": cannot be written back as XML");
    }
  }  // closing the context flushes it into the buffer
  return {reinterpret_cast<const char*>(xmlBufferContent(buffer.get())),
          static_cast<std::size_t>(xmlBufferLength(buffer.get()))};
}

void rewriteSources(xmlDoc* document, const SourceReplacements& replacements,
                    const std::filesystem::path& ssdFile) {
  // Without recursion; the reader has bounded the depth, the walk does not need it to.
  std::vector<xmlNode*> pending;
  if (xmlNode* root = xmlDocGetRootElement(document)) {
    pending.push_back(root);
  }
  while (!pending.empty()) {
    xmlNode* node = pending.back();
    pending.pop_back();
    if (hasSource(node)) {
      replaceSource(node, replacements, ssdFile);
    }
    for (xmlNode* child = node->children; child != nullptr; child = child->next) {
      if (child->type == XML_ELEMENT_NODE) {
        pending.push_back(child);
      }
    }
  }
}

std::string rewriteSources(const std::filesystem::path& ssdFile,
                           const SourceReplacements& replacements, const xml::Limits& limits) {
  const xml::Document document = xml::readFile(ssdFile, limits);
  rewriteSources(document.get(), replacements, ssdFile);
  return serialiseDocument(document.get(), ssdFile);
}

}  // namespace flexarm::ssp

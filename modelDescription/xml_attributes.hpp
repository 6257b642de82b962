#pragma once
// Internal to flexarm_md_xml: typed access to the attributes of one libxml2 element, shared by the
// FMI 2.0 and FMI 3.0 parsers. Every error names the element and its line.
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.hpp"
#include "modelDescription/lexical.hpp"
#include "modelDescription/model_description.hpp"
#include "modelDescription/xml_support.hpp"

namespace flexarm::md::xml {

inline std::string nameOf(const xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

inline bool isElement(const xmlNode* node, const char* name) {
  return node->type == XML_ELEMENT_NODE && xmlStrEqual(node->name, reinterpret_cast<const xmlChar*>(name));
}

inline std::vector<const xmlNode*> childElements(const xmlNode* node) {
  std::vector<const xmlNode*> children;
  for (const xmlNode* c = node->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE) children.push_back(c);
  return children;
}

[[noreturn]] inline void fail(const xmlNode* node, const std::string& problem) {
  throw Error(ErrorCode::Parse, format(Message{xmlGetLineNo(node), problem}));
}

// Typed access to the attributes of one element; every error names the element and its line.
class Attributes {
 public:
  explicit Attributes(const xmlNode* node) : node_(node) {}

  std::optional<std::string> optional(const char* name) const {
    for (const xmlAttr* a = node_->properties; a; a = a->next)
      if (!a->ns && xmlStrEqual(a->name, reinterpret_cast<const xmlChar*>(name))) return attributeText(a);
    return std::nullopt;
  }

  std::string required(const char* name) const {
    std::optional<std::string> value = optional(name);
    if (!value) fail(node_, "<" + nameOf(node_) + "> is missing the required attribute " + name);
    return *value;
  }

  std::string text(const char* name) const { return optional(name).value_or(std::string()); }

  std::optional<double> optionalDouble(const char* name) const { return typed(name, parseDouble, "xs:double"); }
  double doubleOr(const char* name, double fallback) const { return optionalDouble(name).value_or(fallback); }
  std::optional<std::int32_t> optionalInt(const char* name) const { return typed(name, parseInt32, "xs:int"); }
  int intOr(const char* name, int fallback) const { return optionalInt(name).value_or(fallback); }
  std::optional<std::uint32_t> optionalUnsigned(const char* name) const {
    return typed(name, parseUint32, "xs:unsignedInt");
  }
  std::uint32_t requiredUnsigned(const char* name) const {
    required(name);
    return *optionalUnsigned(name);
  }
  std::optional<bool> optionalBool(const char* name) const { return typed(name, parseBoolean, "xs:boolean"); }
  bool boolOr(const char* name, bool fallback) const { return optionalBool(name).value_or(fallback); }

  template <typename Enum>
  Enum enumeration(const char* name, Enum fallback) const {
    const std::optional<std::string> value = optional(name);
    if (!value) return fallback;
    try {
      return fromString<Enum>(trimXmlSpace(*value));
    } catch (const Error& e) {
      fail(node_, "attribute " + std::string(name) + " of <" + nameOf(node_) + ">: " + e.what());
    }
  }

  // An xs:list: items separated by XML white space.
  std::optional<std::vector<std::string>> list(const char* name) const {
    const std::optional<std::string> value = optional(name);
    if (!value) return std::nullopt;
    std::vector<std::string> items;
    std::istringstream stream(*value);
    for (std::string item; stream >> item;) items.push_back(item);
    return items;
  }

 private:
  template <typename Parse>
  auto typed(const char* name, Parse parse, const char* typeName) const -> decltype(parse(std::string_view())) {
    const std::optional<std::string> value = optional(name);
    if (!value) return std::nullopt;
    auto parsed = parse(*value);
    if (!parsed)
      fail(node_, "attribute " + std::string(name) + " of <" + nameOf(node_) + "> is '" + *value + "', not a valid " +
                      typeName);
    return parsed;
  }

  const xmlNode* node_;
};

}  // namespace flexarm::md::xml

#include "tools/ssp/ssm_reader.hpp"

#include <set>

#include "common/error.hpp"
#include "tools/ssp/common_content_reader.hpp"
#include "tools/ssp/namespaces.hpp"

namespace flexarm::ssp {

ParameterMapping readParameterMapping(const xmlNode* mapping, const ElementReader& reader) {
  ParameterMapping result;
  std::set<std::string> targets;
  for (const xmlNode* child = mapping->children; child != nullptr; child = child->next) {
    if (!xml::isElement(child, kSsmNamespace, "MappingEntry")) {
      continue;
    }
    MappingEntry entry;
    entry.source = reader.required(child, "source");
    entry.target = reader.required(child, "target");
    entry.where = reader.file().string() + ": line " + std::to_string(xml::lineOf(child));
    if (const auto suppress = xml::attribute(child, "suppressUnitConversion")) {
      entry.suppressUnitConversion = reader.toBool(child, "suppressUnitConversion", *suppress);
    }
    entry.transformation = readTransformation(
        child, "mapping entry '" + entry.source + "' -> '" + entry.target + "'", reader);
    if (!targets.insert(entry.target).second) {
      reader.fail(child, "two mapping entries have the target '" + entry.target +
                             "'; SSP 1.0 section 7.1: multiple parameters must not be mapped "
                             "to the same name");
    }
    result.entries.push_back(std::move(entry));
  }
  return result;
}

ParameterMapping readParameterMappingFile(const std::filesystem::path& ssmFile,
                                          const xml::Limits& limits) {
  const xml::Document document = xml::readFile(ssmFile, limits);
  const xmlNode* root = xmlDocGetRootElement(document.get());
  const ElementReader reader(ssmFile);
  if (root == nullptr) {
    throw Error(ErrorCode::Parse, ssmFile.string() + ": has no root element");
  }
  if (!xml::isElement(root, kSsmNamespace, "ParameterMapping")) {
    reader.fail(root, "the root element is " + xml::displayName(root) + " " +
                          xml::namespaceDescription(root) +
                          "; expected ParameterMapping in namespace '" + kSsmNamespace + "'");
  }
  return readParameterMapping(root, reader);
}

}  // namespace flexarm::ssp

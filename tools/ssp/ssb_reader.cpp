#include "tools/ssp/ssb_reader.hpp"

#include "common/error.hpp"
#include "tools/ssp/common_content_reader.hpp"
#include "tools/ssp/namespaces.hpp"

namespace flexarm::ssp {

std::vector<DictionaryEntry> readDictionaryEntries(const xmlNode* dictionary,
                                                   const ElementReader& reader) {
  const FileDefinitions definitions = readFileDefinitions(dictionary, kSsbNamespace, reader);
  std::vector<DictionaryEntry> entries;
  for (const xmlNode* child = dictionary->children; child != nullptr; child = child->next) {
    if (!xml::isElement(child, kSsbNamespace, "DictionaryEntry")) {
      continue;
    }
    DictionaryEntry entry;
    entry.name = reader.required(child, "name");
    for (const DictionaryEntry& known : entries) {
      if (known.name == entry.name) {
        reader.fail(child, "signal dictionary entry '" + entry.name + "' is defined twice");
      }
    }
    entry.declared.name = entry.name;
    readTypeChoice(child, "signal dictionary entry '" + entry.name + "'", entry.declared,
                   definitions, reader);
    if (!entry.declared.type) {
      reader.fail(child, "signal dictionary entry '" + entry.name +
                             "' has no type; SSP 1.0 section 8.1.1 requires one of ssc:Real, "
                             "ssc:Integer, ssc:Boolean, ssc:String, ssc:Enumeration");
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

std::vector<DictionaryEntry> readSignalDictionaryFile(const std::filesystem::path& ssbFile,
                                                      const xml::Limits& limits) {
  const xml::Document document = xml::readFile(ssbFile, limits);
  const xmlNode* root = xmlDocGetRootElement(document.get());
  const ElementReader reader(ssbFile);
  if (root == nullptr) {
    throw Error(ErrorCode::Parse, ssbFile.string() + ": has no root element");
  }
  if (!xml::isElement(root, kSsbNamespace, "SignalDictionary")) {
    reader.fail(root, "the root element is " + xml::displayName(root) + " " +
                          xml::namespaceDescription(root) +
                          "; expected SignalDictionary in namespace '" + kSsbNamespace + "'");
  }
  return readDictionaryEntries(root, reader);
}

}  // namespace flexarm::ssp

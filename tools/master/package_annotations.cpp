#include "tools/master/package_annotations.hpp"

#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "tools/master/flexarm_annotations.hpp"
#include "tools/ssp/hardened_xml.hpp"
#include "tools/ssp/namespaces.hpp"

namespace flexarm::master {
namespace {

namespace xml = ssp::xml;

const xmlChar* text(const char* value) { return reinterpret_cast<const xmlChar*>(value); }

class Editor {
 public:
  Editor(xmlDoc* document, std::filesystem::path file) : document_(document), file_(std::move(file)) {}

  [[noreturn]] void outOfMemory() const {
    throw Error(ErrorCode::Io, file_.string() + ": out of memory while writing the annotations");
  }

  template <typename T>
  T* check(T* pointer) const {
    if (pointer == nullptr) outOfMemory();
    return pointer;
  }

  // A new element `name` in namespace `uri` with the literal prefix `prefix` (declared on the
  // element itself when the prefix in scope means something else).
  xmlNode* element(xmlNode* scope, const char* uri, const char* prefix, const char* name) {
    xmlNode* node = check(xmlNewDocNode(document_, nullptr, text(name), nullptr));
    xmlNs* ns = xmlSearchNs(document_, scope, text(prefix));
    if (ns == nullptr || ns->href == nullptr || !xmlStrEqual(ns->href, text(uri))) {
      ns = check(xmlNewNs(node, text(uri), text(prefix)));
    }
    xmlSetNs(node, ns);
    return node;
  }

  void attribute(xmlNode* node, const char* name, const std::string& value) {
    check(xmlSetProp(node, text(name), text(value.c_str())));
  }

  xmlNode* append(xmlNode* parent, xmlNode* child) { return check(xmlAddChild(parent, child)); }

  // The system's ssd:Annotations, made as its last child when it has none (the schema's place).
  xmlNode* annotationsOf(xmlNode* system) {
    for (xmlNode* child = system->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, ssp::kSsdNamespace, "Annotations")) return child;
    }
    return append(system, element(system, ssp::kSsdNamespace, "ssd", "Annotations"));
  }

  // Removes the element and the indentation before it.
  static void remove(xmlNode* node) {
    if (xmlNode* before = node->prev; before != nullptr && xmlIsBlankNode(before)) {
      xmlUnlinkNode(before);
      xmlFreeNode(before);
    }
    xmlUnlinkNode(node);
    xmlFreeNode(node);
  }

  [[noreturn]] void fail(const xmlNode* node, const std::string& what) const {
    throw Error(ErrorCode::Parse,
                file_.string() + ": line " + std::to_string(xml::lineOf(node)) + ": " + what);
  }

  // The step multiples of the components' org.flexarm.component annotations, by component name;
  // every component's ssd:Annotations removed.
  std::vector<std::pair<std::string, std::string>> takeComponentAnnotations(xmlNode* system) {
    std::vector<std::pair<std::string, std::string>> multiples;
    for (xmlNode* elements = system->children; elements != nullptr; elements = elements->next) {
      if (!xml::isElement(elements, ssp::kSsdNamespace, "Elements")) continue;
      for (xmlNode* component = elements->children; component != nullptr; component = component->next) {
        if (!xml::isElement(component, ssp::kSsdNamespace, "Component")) continue;
        const std::string name = xml::attribute(component, "name").value_or("");
        std::vector<xmlNode*> annotationLists;
        for (xmlNode* child = component->children; child != nullptr; child = child->next) {
          if (xml::isElement(child, ssp::kSsdNamespace, "Annotations")) annotationLists.push_back(child);
        }
        for (xmlNode* annotations : annotationLists) {
          collectStepMultiples(annotations, name, multiples);
          remove(annotations);
        }
      }
    }
    return multiples;
  }

  void collectStepMultiples(const xmlNode* annotations, const std::string& component,
                            std::vector<std::pair<std::string, std::string>>& multiples) const {
    for (const xmlNode* annotation = annotations->children; annotation != nullptr;
         annotation = annotation->next) {
      if (!xml::isElement(annotation, ssp::kSscNamespace, "Annotation") ||
          xml::attribute(annotation, "type").value_or("") != kComponentAnnotationType) {
        continue;
      }
      for (const xmlNode* settings = annotation->children; settings != nullptr; settings = settings->next) {
        if (!xml::isElement(settings, kFlexarmNamespace, "Settings")) continue;
        const auto multiple = xml::attribute(settings, "stepMultiple");
        if (!multiple) continue;
        if (component.empty()) fail(settings, "a component with a step multiple has no name");
        multiples.emplace_back(component, *multiple);
      }
    }
  }

  void addSystemAnnotation(xmlNode* system,
                           const std::vector<std::pair<std::string, std::string>>& multiples) {
    if (multiples.empty()) return;
    xmlNode* annotations = annotationsOf(system);
    xmlNode* annotation =
        append(annotations, element(annotations, ssp::kSscNamespace, "ssc", "Annotation"));
    attribute(annotation, "type", kSystemAnnotationType);
    for (const auto& [component, multiple] : multiples) {
      xmlNode* settings = append(annotation, element(annotation, kFlexarmNamespace, "flexarm", "Settings"));
      attribute(settings, "component", component);
      attribute(settings, "stepMultiple", multiple);
    }
  }

  // SSP 1.0 puts the systems' annotations last; the flexarm ones of nested systems first, so
  // that each system's move happens once.
  void moveStepMultiples(xmlNode* system) {
    for (xmlNode* elements = system->children; elements != nullptr; elements = elements->next) {
      if (!xml::isElement(elements, ssp::kSsdNamespace, "Elements")) continue;
      for (xmlNode* inner = elements->children; inner != nullptr; inner = inner->next) {
        if (xml::isElement(inner, ssp::kSsdNamespace, "System")) moveStepMultiples(inner);
      }
    }
    addSystemAnnotation(system, takeComponentAnnotations(system));
  }

  void addOpenModelicaAnnotation(xmlNode* system, const PortableSettings& settings) {
    xmlNode* annotations = annotationsOf(system);
    for (const xmlNode* child = annotations->children; child != nullptr; child = child->next) {
      if (xml::isElement(child, ssp::kSscNamespace, "Annotation") &&
          xml::attribute(child, "type").value_or("") == kOpenModelicaAnnotationType) {
        return;  // the system's own, from OMSimulator or written by hand
      }
    }
    xmlNode* annotation = element(annotations, ssp::kSscNamespace, "ssc", "Annotation");
    attribute(annotation, "type", kOpenModelicaAnnotationType);
    xmlNode* omsAnnotations = append(annotation, element(annotation, kOpenModelicaNamespace, "oms", "Annotations"));
    xmlNode* information =
        append(omsAnnotations, element(omsAnnotations, kOpenModelicaNamespace, "oms", "SimulationInformation"));
    xmlNode* master =
        append(information, element(information, kOpenModelicaNamespace, "oms", "FixedStepMaster"));
    attribute(master, "description", "oms-ma");
    attribute(master, "stepSize", shortestNumber(settings.stepSize));
    attribute(master, "relativeTolerance", shortestNumber(settings.relativeTolerance));
    // First: OMSimulator looks at the first ssc:Annotation of a system only.
    xmlNode* first = annotations->children;
    while (first != nullptr && first->type != XML_ELEMENT_NODE) first = first->next;
    if (first != nullptr) {
      check(xmlAddPrevSibling(first, annotation));
    } else {
      append(annotations, annotation);
    }
  }

 private:
  xmlDoc* document_;
  std::filesystem::path file_;
};

}  // namespace

void makeAnnotationsPortable(xmlDoc* document, const PortableSettings& settings,
                             const std::filesystem::path& ssdFile) {
  xmlNode* root = xmlDocGetRootElement(document);
  if (root == nullptr) return;  // the reader has refused such a file already
  Editor editor(document, ssdFile);
  for (xmlNode* child = root->children; child != nullptr; child = child->next) {
    if (xml::isElement(child, ssp::kSsdNamespace, "System")) {
      editor.moveStepMultiples(child);
      editor.addOpenModelicaAnnotation(child, settings);
    }
  }
}

}  // namespace flexarm::master

#include "tools/master/flexarm_annotations.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "common/error.hpp"
#include "tools/ssp/ssd_reader.hpp"

namespace flexarm::master {
namespace {

class AnnotationReader {
 public:
  explicit AnnotationReader(const std::filesystem::path& file) : file_(file) {}

  FlexarmAnnotations read(const xmlDoc* document) {
    FlexarmAnnotations result;
    const xmlNode* root = xmlDocGetRootElement(document);
    if (root == nullptr) {
      return result;  // readSystemStructure reports a missing root
    }
    for (const xmlNode* child = root->children; child != nullptr; child = child->next) {
      if (ssp::xml::isElement(child, ssp::kSsdNamespace, "DefaultExperiment")) {
        for (const xmlNode* settings : settingsOf(child, kExperimentAnnotationType)) {
          readExperiment(settings, result);
        }
        for (const xmlNode* settings : settingsOf(child, kMetricsAnnotationType)) {
          readMove(settings, result);
        }
      } else if (ssp::xml::isElement(child, ssp::kSsdNamespace, "System")) {
        readSystem(child, "", result);
      }
    }
    return result;
  }

 private:
  [[noreturn]] void fail(const xmlNode* node, const std::string& what) const {
    throw Error(ErrorCode::Parse,
                file_.string() + ": line " + std::to_string(ssp::xml::lineOf(node)) + ": " + what);
  }

  // The flexarm:Settings elements in <ssd:Annotations><ssc:Annotation type="..."> of `owner`.
  std::vector<const xmlNode*> settingsOf(const xmlNode* owner, const char* type) const {
    std::vector<const xmlNode*> found;
    for (const xmlNode* annotations = owner->children; annotations != nullptr;
         annotations = annotations->next) {
      if (!ssp::xml::isElement(annotations, ssp::kSsdNamespace, "Annotations")) {
        continue;
      }
      for (const xmlNode* annotation = annotations->children; annotation != nullptr;
           annotation = annotation->next) {
        if (!ssp::xml::isElement(annotation, ssp::kSscNamespace, "Annotation") ||
            ssp::xml::attribute(annotation, "type").value_or("") != type) {
          continue;
        }
        for (const xmlNode* element = annotation->children; element != nullptr;
             element = element->next) {
          if (element->type != XML_ELEMENT_NODE) {
            continue;
          }
          if (!ssp::xml::isElement(element, kFlexarmNamespace, "Settings")) {
            fail(element, "annotation '" + std::string(type) + "' holds " +
                              ssp::xml::displayName(element) + "; expected Settings in namespace '" +
                              kFlexarmNamespace + "'");
          }
          found.push_back(element);
        }
      }
    }
    return found;
  }

  void requireKnownAttributes(const xmlNode* settings,
                              const std::vector<std::string>& allowed) const {
    for (const xmlAttr* attribute = settings->properties; attribute != nullptr;
         attribute = attribute->next) {
      const std::string name = reinterpret_cast<const char*>(attribute->name);
      bool known = false;
      for (const std::string& candidate : allowed) {
        known = known || candidate == name;
      }
      if (!known) {
        std::string list;
        for (const std::string& candidate : allowed) {
          list += (list.empty() ? "" : ", ") + candidate;
        }
        fail(settings, ssp::xml::displayName(settings) + " has unknown attribute '" + name +
                           "'; allowed here: " + list);
      }
    }
  }

  void readExperiment(const xmlNode* settings, FlexarmAnnotations& result) const {
    requireKnownAttributes(settings, {"stepSize", "algorithm", "outputInterval"});
    const auto seconds = [&](const char* name) -> std::optional<double> {
      const auto text = ssp::xml::attribute(settings, name);
      if (!text) return std::nullopt;
      char* end = nullptr;
      const double value = std::strtod(text->c_str(), &end);
      if (text->empty() || end != text->c_str() + text->size() || !std::isfinite(value) || !(value > 0.0)) {
        fail(settings, std::string(name) + " '" + *text + "' is not a positive finite number of seconds");
      }
      return value;
    };
    result.stepSize = seconds("stepSize");
    result.outputInterval = seconds("outputInterval");
    if (const auto text = ssp::xml::attribute(settings, "algorithm")) {
      try {
        result.algorithm = algorithmFromString(*text);
      } catch (const Error& error) {
        fail(settings, error.what());
      }
    }
  }

  double number(const xmlNode* settings, const char* name) const {
    const auto text = ssp::xml::attribute(settings, name);
    if (!text) fail(settings, std::string(kMetricsAnnotationType) + " needs the attribute '" + name + "'");
    char* end = nullptr;
    const double value = std::strtod(text->c_str(), &end);
    if (text->empty() || end != text->c_str() + text->size() || !std::isfinite(value))
      fail(settings, std::string(name) + " '" + *text + "' is not a finite number");
    return value;
  }

  void readMove(const xmlNode* settings, FlexarmAnnotations& result) const {
    requireKnownAttributes(settings, {"hubAngle", "endPoint", "torque", "startAngle", "targetAngle",
                                      "moveStart", "settlingBand", "vibrationFrom"});
    MoveAnnotation move;
    for (auto [name, field] : {std::pair{"hubAngle", &move.hubAngle}, std::pair{"endPoint", &move.endPoint},
                               std::pair{"torque", &move.torque}}) {
      const auto text = ssp::xml::attribute(settings, name);
      if (!text || text->empty()) fail(settings, std::string(kMetricsAnnotationType) + " needs the attribute '" + name + "'");
      *field = *text;
    }
    move.startAngle = number(settings, "startAngle");
    move.targetAngle = number(settings, "targetAngle");
    move.moveStart = number(settings, "moveStart");
    move.settlingBand = number(settings, "settlingBand");
    if (ssp::xml::attribute(settings, "vibrationFrom")) move.vibrationFrom = number(settings, "vibrationFrom");
    if (!(move.settlingBand > 0.0)) fail(settings, "settlingBand must be positive");
    if (move.targetAngle == move.startAngle) fail(settings, "targetAngle must differ from startAngle");
    result.move = move;
  }

  // `path` is the system's place in the hierarchy: "" for the root, "outer.inner." below it, so
  // that a component is named as the flat system names it.
  void readSystem(const xmlNode* system, const std::string& path, FlexarmAnnotations& result) const {
    for (const xmlNode* elements = system->children; elements != nullptr;
         elements = elements->next) {
      if (!ssp::xml::isElement(elements, ssp::kSsdNamespace, "Elements")) {
        continue;
      }
      for (const xmlNode* element = elements->children; element != nullptr;
           element = element->next) {
        const std::string name = ssp::xml::attribute(element, "name").value_or("");
        if (ssp::xml::isElement(element, ssp::kSsdNamespace, "Component")) {
          for (const xmlNode* settings : settingsOf(element, kComponentAnnotationType)) {
            requireKnownAttributes(settings, {"stepMultiple"});
            readStepMultiple(settings, path + name, result);
          }
        } else if (ssp::xml::isElement(element, ssp::kSsdNamespace, "System")) {
          readSystem(element, path + name + ".", result);
        }
      }
    }
    for (const xmlNode* settings : settingsOf(system, kSystemAnnotationType)) {
      requireKnownAttributes(settings, {"component", "stepMultiple"});
      const auto component = ssp::xml::attribute(settings, "component");
      if (!component || component->empty()) {
        fail(settings, std::string(kSystemAnnotationType) + " needs the attribute 'component'");
      }
      readStepMultiple(settings, path + *component, result);
    }
  }

  void readStepMultiple(const xmlNode* settings, const std::string& component,
                        FlexarmAnnotations& result) const {
    const auto text = ssp::xml::attribute(settings, "stepMultiple");
    if (!text) {
      return;
    }
    int value = 0;
    const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
    if (text->empty() || error != std::errc() || end != text->data() + text->size() || value < 1) {
      fail(settings, "component '" + component + "': stepMultiple '" + *text +
                         "' is not a whole number >= 1");
    }
    const auto [known, inserted] = result.stepMultiples.emplace(component, value);
    if (!inserted && known->second != value) {
      fail(settings, "component '" + component + "' has two step multiples, " +
                         std::to_string(known->second) + " and " + std::to_string(value));
    }
  }

  std::filesystem::path file_;
};

}  // namespace

FlexarmAnnotations readFlexarmAnnotations(const std::filesystem::path& ssdFile,
                                          const ssp::xml::Limits& limits) {
  const ssp::xml::Document document = ssp::xml::readFile(ssdFile, limits);
  return AnnotationReader(ssdFile).read(document.get());
}

FlexarmAnnotations parseFlexarmAnnotations(const std::string& text,
                                           const std::filesystem::path& ssdFile,
                                           const ssp::xml::Limits& limits) {
  const ssp::xml::Document document = ssp::xml::parse(text, ssdFile.string(), limits);
  return AnnotationReader(ssdFile).read(document.get());
}

}  // namespace flexarm::master

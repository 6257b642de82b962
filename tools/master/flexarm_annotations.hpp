#pragma once
// The master's own settings inside an SSP 1.0 .ssd, as SSP annotations (SSP 1.0 section 4.2,
// ssc:Annotation with a type naming the tool) that every other tool skips:
//
//   on a system, keyed by component name (multi-rate: the component steps every m-th base step;
//   a name relative to the system, so "inner.controller" from the root names component
//   "controller" of nested system "inner"); one Settings element per component
//     <ssd:System name="loop">
//       ...
//       <ssd:Annotations>
//         <ssc:Annotation type="org.flexarm.system">
//           <flexarm:Settings xmlns:flexarm="urn:flexarm" component="controller" stepMultiple="10"/>
//         </ssc:Annotation>
//       </ssd:Annotations>
//     </ssd:System>
//
//   or, as earlier versions wrote it and still read, on the component itself (SSP 1.0 allows
//   it; OMSimulator refuses any annotation on a component, so `flexarm pack` moves it to the
//   system: package_annotations.hpp)
//     <ssd:Component name="controller" ...>
//       <ssd:Annotations>
//         <ssc:Annotation type="org.flexarm.component">
//           <flexarm:Settings xmlns:flexarm="urn:flexarm" stepMultiple="10"/>
//         </ssc:Annotation>
//       </ssd:Annotations>
//     </ssd:Component>
//
//   on the default experiment (the base communication step and the algorithm)
//     <ssd:DefaultExperiment startTime="0" stopTime="3">
//       <ssd:Annotations>
//         <ssc:Annotation type="org.flexarm.experiment">
//           <flexarm:Settings xmlns:flexarm="urn:flexarm" stepSize="1e-3" algorithm="jacobi"/>
//         </ssc:Annotation>
//       </ssd:Annotations>
//     </ssd:DefaultExperiment>
//
// tools/ssp's reader skips annotations, so this is a second, small pass over the same file
// with the same hardened libxml2 reader. Unknown attributes on flexarm:Settings are errors (a typo
// must not be ignored silently); annotations of other types are skipped.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "tools/master/algorithm.hpp"
#include "tools/ssp/hardened_xml.hpp"

namespace flexarm::master {

inline constexpr const char* kFlexarmNamespace = "urn:flexarm";
inline constexpr const char* kComponentAnnotationType = "org.flexarm.component";
inline constexpr const char* kSystemAnnotationType = "org.flexarm.system";
inline constexpr const char* kExperimentAnnotationType = "org.flexarm.experiment";
// On the DefaultExperiment: a point-to-point move whose figures the run summary reports
// (tools/metrics/response_metrics.hpp), e.g.
//   <ssc:Annotation type="org.flexarm.metrics"><flexarm:Settings xmlns:flexarm="urn:flexarm"
//     hubAngle="plant.hubAngle" endPoint="plant.tipDeflection" torque="plant.torque"
//     startAngle="0" targetAngle="0.5236" moveStart="0.1" settlingBand="0.0015" vibrationFrom="1"/>
//   </ssc:Annotation>   (vibrationFrom is optional)
inline constexpr const char* kMetricsAnnotationType = "org.flexarm.metrics";

struct MoveAnnotation {
  std::string hubAngle, endPoint, torque;  // "component.variable"
  double startAngle = 0.0, targetAngle = 0.0, moveStart = 0.0, settlingBand = 0.0;
  std::optional<double> vibrationFrom;
};

struct FlexarmAnnotations {
  std::optional<double> stepSize;                         // > 0, finite
  std::optional<double> outputInterval;                   // > 0, finite: a row every this many seconds
  std::optional<Algorithm> algorithm;
  std::map<std::string, int, std::less<>> stepMultiples;  // component path -> m >= 1
  std::optional<MoveAnnotation> move;
};

// Throws flexarm::Error: Io when the file cannot be read, Parse ("<file>: line N: ...") for
// malformed XML, a bad value or an unknown attribute.
FlexarmAnnotations readFlexarmAnnotations(const std::filesystem::path& ssdFile,
                                          const ssp::xml::Limits& limits = {});

// The same from text; `ssdFile` names the file in messages.
FlexarmAnnotations parseFlexarmAnnotations(const std::string& text,
                                           const std::filesystem::path& ssdFile,
                                           const ssp::xml::Limits& limits = {});

}  // namespace flexarm::master

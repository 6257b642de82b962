#pragma once
// The annotations `flexarm pack` writes so that other SSP tools take a package as it is, shaped
// by what OMSimulator 2.1's SSP importer accepts (its src/OMSimulatorLib/System.cpp,
// ComponentFMUCS.cpp and Model.cpp, read for this). Every annotation stays one a tool may ignore
// (SSP 1.0 section 4.2), and the .ssd stays valid against the SSP 1.0 schemas:
//
//   - A component keeps no ssd:Annotations: OMSimulator refuses the system ("Wrong xml schema
//     detected. Unexpected tag ssd:Annotations"). A flexarm step multiple there
//     (org.flexarm.component) moves to the enclosing system's org.flexarm.system annotation,
//     keyed by the component's name, where flexarm reads it the same (flexarm_annotations.hpp);
//     another vendor's component annotations are dropped.
//   - The root system gets, as the first of its annotations, OpenModelica's
//       <ssc:Annotation type="org.openmodelica"><oms:Annotations><oms:SimulationInformation>
//         <oms:FixedStepMaster description="oms-ma" stepSize="..." relativeTolerance="..."/>
//       </oms:SimulationInformation></oms:Annotations></ssc:Annotation>
//     with the base step of the system's default experiment: OMSimulator creates a system only
//     with a master algorithm named there (without one it stops with "internal error"), and reads
//     only the first ssc:Annotation of a system. An existing org.openmodelica annotation is kept.
//     OMSimulator takes the start and stop times from ssd:DefaultExperiment itself.
//   - The elements added use the prefixes ssd:, ssc: and oms:, which OMSimulator's reader
//     (pugixml, without namespaces) matches literally; each declares its namespace where needed.
#include <libxml/tree.h>

#include <filesystem>

namespace flexarm::master {

inline constexpr const char* kOpenModelicaAnnotationType = "org.openmodelica";
inline constexpr const char* kOpenModelicaNamespace =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

struct PortableSettings {
  double stepSize = 1e-3;           // the base step: the flexarm experiment annotation's, or 1e-3
  double relativeTolerance = 1e-4;  // OMSimulator's own default for oms:FixedStepMaster
};

// Changes the parsed .ssd in place. Throws flexarm::Error(Parse) naming `ssdFile` and the line for
// a malformed step multiple (as flexarm_annotations.hpp reads them), Io when libxml2 runs out of
// memory.
void makeAnnotationsPortable(xmlDoc* document, const PortableSettings& settings,
                             const std::filesystem::path& ssdFile);

}  // namespace flexarm::master

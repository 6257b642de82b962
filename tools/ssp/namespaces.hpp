#pragma once
// The XML namespaces of the SSP 1.0 file formats (SSP 1.0 sections 4 to 8).
namespace flexarm::ssp {

inline constexpr const char* kSsdNamespace = "http://ssp-standard.org/SSP1/SystemStructureDescription";
inline constexpr const char* kSscNamespace = "http://ssp-standard.org/SSP1/SystemStructureCommon";
inline constexpr const char* kSsvNamespace =
    "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
inline constexpr const char* kSsmNamespace =
    "http://ssp-standard.org/SSP1/SystemStructureParameterMapping";
inline constexpr const char* kSsbNamespace =
    "http://ssp-standard.org/SSP1/SystemStructureSignalDictionary";

}  // namespace flexarm::ssp

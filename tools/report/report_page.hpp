#pragma once
// The report's two files of text: the manifest the plotting script draws from (JSON) and the HTML
// page (self-contained: inline style, the figures referenced relative to the page).
#include <filesystem>
#include <string>

#include "tools/report/report_content.hpp"

namespace flexarm::report {

std::string figureManifestJson(const ReportContent& content);
std::string reportPageHtml(const ReportContent& content);

// Text escaped for HTML element content and attribute values.
std::string escapeHtml(const std::string& text);

}  // namespace flexarm::report

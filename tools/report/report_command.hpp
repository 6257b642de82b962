#pragma once
// `flexarm report [--out DIR] [--quick] [--scenarios DIR] [-j N]`: runs the studies and scenarios
// of the report (report_sections.hpp), writes their data under DIR/data, draws the figures with
// the plotting script (matplotlib) into DIR/figures as PNG and SVG, and writes DIR/index.html.
// DIR defaults to report/ beside the build's scenarios (build/report); the scenarios default to
// the build's (build/scenarios, found from this program's location).
#include <string>
#include <vector>

namespace flexarm::report {

// `arguments` after "report". Returns the exit status; throws flexarm::Error for bad options and
// for what stops the report (a missing scenario, the plotting script failing).
int runReportCommand(const std::vector<std::string>& arguments);

const std::string& reportUsage();

}  // namespace flexarm::report

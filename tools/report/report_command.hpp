#pragma once
// `flexarm report [--out DIR] [--quick] [--scenarios DIR] [-j N]`: runs the studies and scenarios
// of the report (report_sections.hpp), writes their data under DIR/data, draws the figures with
// the plotting script (matplotlib) into DIR/figures as PNG and SVG, and writes DIR/index.html.
// DIR defaults to report/ beside the build's scenarios (build/report), or report/ in the current
// folder for an installed program; the scenarios and the script default to those of the program's
// data folder (build/scenarios and build/tools/plot_report.py, or the same below
// <prefix>/share/flexarm: tools/importer/program_path.hpp).
#include <string>
#include <vector>

namespace flexarm::report {

// `arguments` after "report". Returns the exit status; throws flexarm::Error for bad options and
// for what stops the report (a missing scenario, the plotting script failing).
int runReportCommand(const std::vector<std::string>& arguments);

const std::string& reportUsage();

}  // namespace flexarm::report

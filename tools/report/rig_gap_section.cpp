// The gap to the rig: each candidate addition to the model fitted to the rig's mode 1 at 0 g, and
// what it then does to the other measured modes and to the hub angle (model/rig_gap_study.hpp).
#include <cmath>
#include <fstream>

#include "common/number_text.hpp"
#include "model/rig_gap_study.hpp"
#include "tools/report/report_sections.hpp"
#include "tools/report/section_support.hpp"

namespace flexarm::report {
namespace {

std::string modes(const std::array<double, 3>& f) { return cell(f[0]) + ", " + cell(f[1]) + ", " + cell(f[2]); }

}  // namespace

Section rigGapSection(const ReportContext& context) {
  const std::vector<model::RigGapRow> rows = model::rigGapStudy();
  {
    std::ofstream out(context.data("rig_gap.csv"), std::ios::binary);
    model::writeRigGapTable(out, rows);
  }
  Table table{"rig_gap", "Candidates for the gap in mode 1, each fitted to the rig's 11.72 Hz at 0 g", "",
              {"candidate", "fitted value", "0 g: modes (Hz)", "20 g: modes (Hz)", "60 g: modes (Hz)",
               "rms error of the other modes", "hub angle 0/20/60 g (deg)", "verdict"},
              {}, {"flexarm-model --rig-gap   # the same table as CSV, data/rig_gap.csv"}};
  for (const model::RigGapRow& r : rows) {
    const std::string fitted = r.parameter == "-" ? "-"
                               : std::isnan(r.fittedValue) ? "no fit"
                                                           : r.parameter + " = " + cell(r.fittedValue) + " " + r.unit;
    table.rows.push_back({r.candidate, fitted, modes(r.modesHz[0]), modes(r.modesHz[1]), modes(r.modesHz[2]),
                          cell(100.0 * r.rmsError, 2) + " %",
                          cell(r.hubAngleDeg[0], 4) + " / " + cell(r.hubAngleDeg[1], 4) + " / " + cell(r.hubAngleDeg[2], 4),
                          r.plausibility});
  }
  table.caption = "The rig measured 11.72, 35.15, 65.60 Hz at 0 g and 10.3, 33, 59.4 Hz at 20 g, and hub angles "
                  "of 38, 31 and 24 deg. The rms error is over the five measured modes not fitted (all six for "
                  "today's model); 32 elements. None of the candidates fits: the best, a beam root off the motor "
                  "axis (plant parameter hubRadius, 0 by default), misses mode 3 by 7 % and the 0 g hub angle "
                  "by 8 deg (docs/rig_gap.md).";
  Section section{"rig_gap", "The gap to the rig", "", {}, {table}};
  return section;
}

}  // namespace flexarm::report

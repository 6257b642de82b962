#include "tools/report/rig_spectra.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/number_text.hpp"

namespace flexarm::report {

const std::array<const char*, 3> kRigSignals{"rig.measuredHubAngle", "rig.measuredHubVelocity",
                                             "rig.measuredTipAcceleration"};

RigSpectraSettings rigSpectraSettings(bool quick) {
  RigSpectraSettings s;
  s.duration = quick ? 4.096 : 16.384;
  s.segment = quick ? 2048 : 8192;
  return s;
}

RigSpectra analyseRigRun(const CsvTable& run, const RigSpectraSettings& settings) {
  const std::vector<double> time = run.numbers("time");
  const double period = 1.0 / settings.sampleRate;
  RigSpectra result;
  for (std::size_t s = 0; s < kRigSignals.size(); ++s) {
    const std::vector<double> values = run.numbers(kRigSignals[s]);
    std::vector<double> samples;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] < settings.start - 0.5 * period) continue;
      if (time[i] >= settings.stopTime() - 0.5 * period) break;
      if (std::abs(time[i] - settings.start - static_cast<double>(samples.size()) * period) > 1e-9)
        throw Error(ErrorCode::InvalidArgument, "rig spectra: the run must record every " + shortestNumber(period) +
                                                    " s (row at t = " + shortestNumber(time[i]) + ")");
      samples.push_back(values[i]);
    }
    result.spectra[s] = welchSpectrum(samples, settings.sampleRate, settings.segment);
    result.peaks[s] = spectralPeaks(result.spectra[s], 3, settings.fromHz, settings.toHz);
  }
  return result;
}

CsvTable spectraTable(const RigSpectra& spectra) {
  CsvTable table{{"frequency"}, {}};
  for (const char* s : kRigSignals) table.header.push_back(s);
  for (std::size_t k = 0; k < spectra.spectra[0].frequency.size(); ++k) {
    std::vector<std::string> row{shortestNumber(spectra.spectra[0].frequency[k])};
    for (const Spectrum& s : spectra.spectra) row.push_back(shortestNumber(s.density[k]));
    table.rows.push_back(row);
  }
  return table;
}

}  // namespace flexarm::report

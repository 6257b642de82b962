#pragma once
// The spectra of a bang-bang run through the rig adapter: the measured hub angle, hub velocity
// and end-point acceleration, each with its Welch PSD and the modes read off it.
#include <array>
#include <vector>

#include "tools/report/csv_table.hpp"
#include "tools/report/spectrum.hpp"

namespace flexarm::report {

struct RigSpectraSettings {
  // The free vibration after the torque (which ends at 0.8 s) is analysed, from `start` for
  // `duration` s: the torque's own spectral lobes (every 1 / 0.3 s) would pass for modes.
  double start = 1.0;
  double duration = 0.0;
  double sampleRate = 1e3;  // Hz: the rig's converters; the run records every 1 ms
  int segment = 0;          // samples per Welch segment
  // Where modes are looked for: above the rigid-body content, below mode 4 (above 100 Hz).
  double fromHz = 3.0, toHz = 90.0;
  double resolution() const { return sampleRate / segment; }
  double stopTime() const { return start + duration; }
};
// Full: 16.384 s in segments of 8192 (0.12 Hz); quick: 4.096 s in segments of 2048 (0.49 Hz).
RigSpectraSettings rigSpectraSettings(bool quick);

// The columns, in this order: rig.measuredHubAngle, rig.measuredHubVelocity, rig.measuredTipAcceleration.
extern const std::array<const char*, 3> kRigSignals;

struct RigSpectra {
  std::array<Spectrum, 3> spectra;
  std::array<std::vector<SpectralPeak>, 3> peaks;  // up to 3 each, ascending
};

// From a run's CSV (a row every 1/sampleRate s from t = 0): the samples with start <= t < start + duration.
RigSpectra analyseRigRun(const CsvTable& run, const RigSpectraSettings& settings);
// frequency and one PSD column per signal (named like the signal).
CsvTable spectraTable(const RigSpectra& spectra);

}  // namespace flexarm::report

#pragma once
// Power spectral densities of sampled signals (Welch's method: Hann-windowed segments overlapping
// by half, each detrended by its mean, averaged) and the resonances read off them.
#include <vector>

namespace flexarm::report {

struct Spectrum {
  std::vector<double> frequency;  // Hz, 0 .. fs/2 in steps of resolution()
  std::vector<double> density;    // one-sided PSD, (unit of the signal)^2 / Hz
  double resolution() const { return frequency.size() > 1 ? frequency[1] - frequency[0] : 0.0; }
};

// `segment` samples per segment (a power of two is fastest), at least 8 and at most the signal's
// length; the samples are taken at `sampleRate` Hz. Throws flexarm::Error for anything else. The
// one-sided scaling makes the sum of density * resolution the signal's variance (Parseval).
Spectrum welchSpectrum(const std::vector<double>& samples, double sampleRate, int segment);

struct SpectralPeak {
  double frequency = 0.0;   // Hz, refined by a parabola through the log-density of three bins
  double density = 0.0;     // at the peak bin
  double prominence = 0.0;  // ratio of the peak to the higher of the two valleys that bound it
};

// The `count` highest local maxima within [fromHz, toHz] whose prominence is at least
// `minProminence` (the resonances that carry the power, not ripples), in ascending frequency. Prominence is topographic: from the peak, walk each
// way to the first higher bin (or the end); the lowest bin on that walk is that side's valley.
std::vector<SpectralPeak> spectralPeaks(const Spectrum& spectrum, int count, double fromHz, double toHz,
                                        double minProminence = 10.0);

}  // namespace flexarm::report

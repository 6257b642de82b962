#include "tools/report/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <unsupported/Eigen/FFT>

#include "common/error.hpp"

namespace flexarm::report {

Spectrum welchSpectrum(const std::vector<double>& samples, double sampleRate, int segment) {
  const auto n = static_cast<long>(samples.size());
  if (!(sampleRate > 0.0) || !std::isfinite(sampleRate))
    throw Error(ErrorCode::InvalidArgument, "spectrum: the sample rate must be a positive number of Hz");
  if (segment < 8 || segment > n)
    throw Error(ErrorCode::InvalidArgument, "spectrum: the segment length " + std::to_string(segment) +
                                                " must be in [8, " + std::to_string(n) + "] (the signal's samples)");
  std::vector<double> window(static_cast<std::size_t>(segment));
  double windowPower = 0.0;
  for (int i = 0; i < segment; ++i) {
    // Periodic Hann window: its 50 % overlaps add up to a constant.
    window[static_cast<std::size_t>(i)] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / segment);
    windowPower += window[static_cast<std::size_t>(i)] * window[static_cast<std::size_t>(i)];
  }
  const int bins = segment / 2 + 1;
  Spectrum result;
  result.frequency.resize(static_cast<std::size_t>(bins));
  result.density.assign(static_cast<std::size_t>(bins), 0.0);
  for (int k = 0; k < bins; ++k) result.frequency[static_cast<std::size_t>(k)] = k * sampleRate / segment;

  Eigen::FFT<double> fft;
  std::vector<double> piece(static_cast<std::size_t>(segment));
  std::vector<std::complex<double>> transform;
  const long hop = segment / 2;
  long segments = 0;
  for (long start = 0; start + segment <= n; start += hop, ++segments) {
    double mean = 0.0;
    for (int i = 0; i < segment; ++i) mean += samples[static_cast<std::size_t>(start + i)];
    mean /= segment;
    for (int i = 0; i < segment; ++i)
      piece[static_cast<std::size_t>(i)] =
          (samples[static_cast<std::size_t>(start + i)] - mean) * window[static_cast<std::size_t>(i)];
    fft.fwd(transform, piece);
    for (int k = 0; k < bins; ++k) result.density[static_cast<std::size_t>(k)] += std::norm(transform[static_cast<std::size_t>(k)]);
  }
  const double scale = 1.0 / (static_cast<double>(segments) * sampleRate * windowPower);
  for (int k = 0; k < bins; ++k) {
    // One-sided: every bin but DC and (for an even segment) Nyquist stands for two.
    const bool single = k == 0 || (segment % 2 == 0 && k == bins - 1);
    result.density[static_cast<std::size_t>(k)] *= scale * (single ? 1.0 : 2.0);
  }
  return result;
}

std::vector<SpectralPeak> spectralPeaks(const Spectrum& spectrum, int count, double fromHz, double toHz,
                                        double minProminence) {
  const std::vector<double>& p = spectrum.density;
  const auto bins = static_cast<long>(p.size());
  std::vector<SpectralPeak> peaks;
  for (long k = 1; k + 1 < bins; ++k) {
    const double f = spectrum.frequency[static_cast<std::size_t>(k)];
    if (f < fromHz || f > toHz) continue;
    if (!(p[k] > p[k - 1] && p[k] >= p[k + 1])) continue;
    double leftValley = p[k], rightValley = p[k];
    for (long j = k - 1; j >= 0 && p[j] <= p[k]; --j) leftValley = std::min(leftValley, p[j]);
    for (long j = k + 1; j < bins && p[j] <= p[k]; ++j) rightValley = std::min(rightValley, p[j]);
    const double valley = std::max(leftValley, rightValley);
    const double prominence = valley > 0.0 ? p[k] / valley : INFINITY;
    if (prominence < minProminence) continue;
    // Vertex of the parabola through the log-densities of bins k-1, k, k+1.
    const double a = std::log(std::max(p[k - 1], 1e-300)), b = std::log(p[k]), c = std::log(std::max(p[k + 1], 1e-300));
    const double denominator = a - 2.0 * b + c;
    const double offset = denominator < 0.0 ? 0.5 * (a - c) / denominator : 0.0;
    peaks.push_back({f + std::clamp(offset, -0.5, 0.5) * spectrum.resolution(), p[k], prominence});
  }
  std::sort(peaks.begin(), peaks.end(), [](const SpectralPeak& x, const SpectralPeak& y) { return x.density > y.density; });
  if (static_cast<int>(peaks.size()) > count) peaks.resize(static_cast<std::size_t>(count));
  std::sort(peaks.begin(), peaks.end(), [](const SpectralPeak& x, const SpectralPeak& y) { return x.frequency < y.frequency; });
  return peaks;
}

}  // namespace flexarm::report

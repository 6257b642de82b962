// Welch's estimate and the peak reader against closed forms: a sinusoid at a bin centre carries
// exactly A^2 / 2 (Parseval with the window's power), the peak of a sinusoid between bins is found
// within a fraction of a bin, white noise has the flat density sigma^2 / (fs / 2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "common/error.hpp"
#include "tools/report/spectrum.hpp"

namespace flexarm::report {
namespace {

std::vector<double> sinusoids(const std::vector<std::pair<double, double>>& amplitudeAndHz, double fs, int n) {
  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i)
    for (const auto& [a, f] : amplitudeAndHz) x[static_cast<std::size_t>(i)] += a * std::sin(2.0 * std::numbers::pi * f * i / fs);
  return x;
}

double integral(const Spectrum& s) {
  double sum = 0.0;
  for (const double d : s.density) sum += d * s.resolution();
  return sum;
}

TEST(WelchSpectrum, ASinusoidAtABinCentreCarriesHalfItsAmplitudeSquared) {
  // fs = 1000 Hz, 1024-sample segments: bin k at k * 0.9765625 Hz; 40 bins = 39.0625 Hz.
  const double fs = 1000.0, f = 40 * fs / 1024;
  const Spectrum s = welchSpectrum(sinusoids({{3.0, f}}, fs, 8192), fs, 1024);
  EXPECT_DOUBLE_EQ(s.resolution(), fs / 1024);
  ASSERT_EQ(s.frequency.size(), 513u);
  EXPECT_NEAR(integral(s), 3.0 * 3.0 / 2.0, 1e-12 * 4.5);
}

TEST(WelchSpectrum, WhiteNoiseHasTheFlatDensityOfItsVariance) {
  std::mt19937_64 generator(7);
  std::normal_distribution<double> normal(0.0, 0.5);
  std::vector<double> x(1 << 18);
  for (double& v : x) v = normal(generator);
  const double fs = 200.0;
  const Spectrum s = welchSpectrum(x, fs, 256);
  // sigma^2 spread over 0 .. fs/2: 0.25 / 100 = 2.5e-3 per Hz; ~2047 segments average each bin.
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < s.density.size(); ++k) mean += s.density[k];
  mean /= static_cast<double>(s.density.size() - 2);
  EXPECT_NEAR(mean, 2.5e-3, 0.02 * 2.5e-3);
  EXPECT_NEAR(integral(s), 0.25, 0.02 * 0.25);
}

TEST(SpectralPeaks, FindSinusoidsBetweenBinsWithinAFractionOfABin) {
  const double fs = 1000.0;
  const Spectrum s = welchSpectrum(sinusoids({{1.0, 13.31}, {0.2, 35.11}, {0.05, 64.86}}, fs, 16384), fs, 4096);
  const std::vector<SpectralPeak> peaks = spectralPeaks(s, 3, 3.0, 90.0);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_NEAR(peaks[0].frequency, 13.31, 0.1 * s.resolution());
  EXPECT_NEAR(peaks[1].frequency, 35.11, 0.1 * s.resolution());
  EXPECT_NEAR(peaks[2].frequency, 64.86, 0.1 * s.resolution());
  EXPECT_GT(peaks[2].prominence, 1e3);
}

TEST(SpectralPeaks, KeepTheHighestWithinTheBandInAscendingFrequency) {
  const double fs = 1000.0;
  const Spectrum s = welchSpectrum(sinusoids({{0.01, 20.0}, {1.0, 50.0}, {0.5, 80.0}, {2.0, 200.0}}, fs, 16384), fs, 2048);
  const std::vector<SpectralPeak> peaks = spectralPeaks(s, 2, 3.0, 100.0);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].frequency, 50.0, s.resolution());
  EXPECT_NEAR(peaks[1].frequency, 80.0, s.resolution());
}

TEST(WelchSpectrum, RefusesSegmentsOutsideTheSignal) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welchSpectrum(x, 1000.0, 4), Error);
  EXPECT_THROW(welchSpectrum(x, 1000.0, 101), Error);
  EXPECT_THROW(welchSpectrum(x, 0.0, 64), Error);
  try {
    welchSpectrum(x, 1000.0, 200);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("[8, 100]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flexarm::report

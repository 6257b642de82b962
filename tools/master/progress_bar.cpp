#include "tools/master/progress_bar.hpp"

#if defined(_WIN32)
#include <io.h>
#define isatty _isatty
#define fileno _fileno
#else
#include <unistd.h>
#endif

#include <algorithm>
#include <cmath>

namespace flexarm::master {

ProgressBar::ProgressBar(std::FILE* stream, bool enabled, int width)
    : stream_(stream), enabled_(enabled && stream != nullptr), width_(std::max(width, 1)) {}

ProgressBar::~ProgressBar() { clear(); }

bool ProgressBar::isTerminal(std::FILE* stream) {
  return stream != nullptr && isatty(fileno(stream)) == 1;
}

std::string ProgressBar::render(double fraction, double time) const {
  const double clamped = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(std::floor(clamped * width_));
  char tail[64];
  std::snprintf(tail, sizeof tail, "] %3d%%  t = %.6g s", static_cast<int>(std::floor(clamped * 100)),
                time);
  return "[" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(width_ - filled), '.') + tail;
}

void ProgressBar::update(double fraction, double time) {
  if (!enabled_) {
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && fraction < 1.0 && now - lastDraw_ < std::chrono::milliseconds(100)) {
    return;
  }
  const std::string text = render(fraction, time);
  const std::string padding(lastLength_ > text.size() ? lastLength_ - text.size() : 0, ' ');
  std::fprintf(stream_, "\r%s%s", text.c_str(), padding.c_str());
  std::fflush(stream_);
  drawn_ = true;
  lastLength_ = text.size();
  lastDraw_ = now;
}

void ProgressBar::clear() {
  if (!enabled_ || !drawn_) {
    return;
  }
  std::fprintf(stream_, "\r%s\r", std::string(lastLength_, ' ').c_str());
  std::fflush(stream_);
  drawn_ = false;
  lastLength_ = 0;
}

}  // namespace flexarm::master

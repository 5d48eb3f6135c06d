#include "progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace scole::cli {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), tty_(::isatty(STDERR_FILENO) == 1),
      start_(Clock::now()), last_draw_(start_) {}

void ProgressBar::Update(double fraction, const std::string& detail) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> g(mutex_);
  const Clock::time_point now = Clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;  // short runs show nothing
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int percent = static_cast<int>(std::floor(100 * fraction));
  if (!tty_) {
    const int decile = percent / 10;
    if (decile <= last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %3d %% %s\n", label_.c_str(), percent, detail.c_str());
    shown_ = true;
    return;
  }
  if (shown_ && now - last_draw_ < std::chrono::milliseconds(100) && fraction < 1) return;
  last_draw_ = now;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(std::round(kWidth * fraction));
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                          std::string(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\r%s [%s] %3d %% %s\033[K", label_.c_str(), bar.c_str(), percent, detail.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void ProgressBar::Finish() {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> g(mutex_);
  if (shown_ && tty_) std::fputc('\n', stderr);
  shown_ = false;
  enabled_ = false;
}

}  // namespace scole::cli

#pragma once
// A progress bar on stderr for runs that take more than a second: redrawn in place on a
// terminal, a plain line every 10 % otherwise (logs, CI), nothing with --quiet.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace scole::cli {

class ProgressBar {
 public:
  /// `label` starts each line ("run", "sweep"); `enabled` false: silent.
  ProgressBar(std::string label, bool enabled);
  ~ProgressBar() { Finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// fraction in [0, 1]; `detail` follows the percentage ("t = 1.20 of 6.00 s"). Thread-safe
  /// and cheap: redraws at most ten times a second.
  void Update(double fraction, const std::string& detail);
  /// Ends the bar's line (terminal) if anything was shown.
  void Finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  bool enabled_, tty_;
  Clock::time_point start_, last_draw_;
  int last_decile_ = -1;
  bool shown_ = false;
  std::mutex mutex_;
};

}  // namespace scole::cli

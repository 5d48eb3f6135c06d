#pragma once
// SIGTERM and SIGINT stop a run cleanly: the handler only records the signal; the run checks
// it at each output time (and a sweep between cases), writes no result and exits 128 + signal.
// A second signal while nothing is being written ends the program at once.
#include <atomic>

namespace scole::cli {

/// Installs the handlers; returns the flag they set (the signal number, 0 until one arrives).
const std::atomic<int>& InstallStopHandlers();

}  // namespace scole::cli

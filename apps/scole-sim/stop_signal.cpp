#include "stop_signal.hpp"

#include <unistd.h>

#include <csignal>

namespace scole::cli {

namespace {
// A signal handler can reach only globals; this is the one in the program.
std::atomic<int> g_stop{0};

extern "C" void OnStopSignal(int sig) {
  // Outputs are written only after the run, through a staging directory, so a second signal
  // can end the program at once and still leave no partial result in place.
  if (g_stop.exchange(sig) != 0) ::_exit(128 + sig);
}
}  // namespace

const std::atomic<int>& InstallStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  return g_stop;
}

}  // namespace scole::cli

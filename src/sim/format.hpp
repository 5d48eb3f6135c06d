#pragma once
// printf-style formatting of one number (private to src/sim).
#include <cstdio>
#include <string>

namespace scole::sim::detail {
inline std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
}  // namespace scole::sim::detail

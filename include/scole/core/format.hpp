#pragma once
/// @file format.hpp
/// printf-style formatting of one number, as the results tables and reports print them.
/// "%.Ng" goes through std::to_chars (the same characters as printf, C++17 [charconv]: "as if
/// by printf in the C locale", several times faster: a run writes ~10^4 numbers); any other
/// conversion through snprintf.
#include <charconv>
#include <cstdio>
#include <string>

namespace scole {

/// `v` formatted by the printf conversion `f` (one conversion, e.g. "%.8g", "%12.4f").
inline std::string Fmt(const char* f, double v) {
  char b[64];
  if (f[0] == '%' && f[1] == '.' && f[2] >= '1' && f[2] <= '9') {
    int digits = f[2] - '0';
    const char* end = f + 3;
    if (*end >= '0' && *end <= '9') digits = 10 * digits + (*end++ - '0');
    if (end[0] == 'g' && end[1] == '\0') {
      const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, digits);
      if (r.ec == std::errc()) return std::string(b, r.ptr);
    }
  }
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace scole

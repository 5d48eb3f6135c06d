#pragma once
/// @file shortest_text.hpp
/// Numbers as text that reads back exactly (printed configs, sweep values).
#include <charconv>
#include <string>

namespace scole {

/// The shortest decimal text that parses back to exactly `v` (std::to_chars): 20, 0.01,
/// 1e-08, 16.315779562292867.
inline std::string ShortestText(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace scole

#pragma once
/// @file config_override.hpp
/// An override of one value of a YAML config file, applied to the YAML tree before the strict
/// parse (`scole-sim CONFIG --set key.path=value`, and each case of a sweep). An override that
/// names an unknown key or gives a bad value fails exactly like the same mistake in the file,
/// except that the error names the override's origin instead of a line of the file.
#include <string>
#include <vector>

#include "scole/core/error.hpp"

namespace scole::io {

struct ConfigOverride {
  /// Key path as in error messages: map keys joined by '.', list elements as [i] from 0
  /// (`maneuver.max_moment`, `maneuver.table[2][1]`). Missing maps on the way are created;
  /// list elements must exist.
  std::string key;
  /// The value as YAML text (`20`, `nonlinear`, `[0, 1, 0]`, `{method: bdf}`); `null` (or `~`)
  /// removes the key (a whole section: `output=null`), which must then be there.
  std::string value;
  /// Where the override came from, for error messages: {"--set key=value", 0, 0} on the
  /// command line, the value's line and column in a sweep file.
  SourceLocation origin;
};

/// Parses a command-line `key.path=value`. Throws InputError (naming `--set`) when there is
/// no '=', the key path is malformed or the value is empty (`null` is not empty: it removes).
ConfigOverride ParseSetArgument(const std::string& argument);

}  // namespace scole::io

#pragma once
// Shared by the tests/sim tests that run scenarios written into scratch directories.
#include <filesystem>
#include <fstream>
#include <string>

namespace scole::sim::test {

/// A path in the source tree.
inline std::string Source(const std::string& relative) { return std::string(SCOLE_SOURCE_DIR) + "/" + relative; }

/// A scratch directory `<temp>/scole-<prefix>-<name>`, removed and made again.
inline std::string Scratch(const std::string& prefix, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("scole-" + prefix + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

/// Writes `text` to `path`.
inline void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace scole::sim::test

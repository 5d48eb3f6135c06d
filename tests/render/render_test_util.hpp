#pragma once
// Helpers for the tests/render unit tests: source-tree paths, a scratch directory, pixel sets.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "scole/render/image.hpp"

namespace scole::render::test {

inline std::string SourcePath(const std::string& relative) {
  return std::string(SCOLE_SOURCE_DIR) + "/" + relative;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A fresh, empty directory per test, removed afterwards (kept if $SCOLE_TEST_KEEP is set, to
/// look at the pictures).
class ScratchDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("scole-render-test-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (std::getenv("SCOLE_TEST_KEEP")) return;
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  /// Writes `bytes` to `name` in the scratch directory and returns its path.
  std::string Write(const std::string& name, const std::string& bytes) const {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

using Rgba = std::array<std::uint8_t, 4>;

/// The set of pixels that differ from `background`, as a mask (1 = differs), row-major.
inline std::vector<char> Mask(const Image& image, Rgba background) {
  std::vector<char> mask(std::size_t(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) mask[std::size_t(y) * image.width + x] = image.pixel(x, y) != background;
  return mask;
}

inline int Count(const std::vector<char>& mask) {
  int n = 0;
  for (char m : mask) n += m;
  return n;
}

}  // namespace scole::render::test

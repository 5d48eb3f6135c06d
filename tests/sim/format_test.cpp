// Fmt (scole/core/format.hpp) writes the results tables; its std::to_chars path for "%.Ng" must
// give exactly printf's characters (no tolerance: the files are compared byte for byte
// across versions), including the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "scole/core/format.hpp"

namespace {

std::string Printf(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

TEST(sim_Format, GeneralFormatIsPrintfs) {
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.1, 1.0 / 3, 123456789.0, 1e-5, 1e-4, 9.9999999995e-5,
                                1e15, 1e16, 1e-300, 1e300, 4.9e-324, 2.2250738585072014e-308,
                                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                std::nan(""), 0.5, 2.5, 1e10 - 0.5, 999999.5, 0.000123456789};
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> mant(-1, 1);
  std::uniform_int_distribution<int> expo(-40, 40);
  for (int i = 0; i < 2000; ++i) values.push_back(mant(gen) * std::pow(10.0, expo(gen)));
  for (const char* f : {"%.3g", "%.6g", "%.8g", "%.9g", "%.10g", "%.12g", "%.17g"})
    for (double v : values) EXPECT_EQ(Printf(f, v), scole::Fmt(f, v)) << f << " " << v;
}

TEST(sim_Format, OtherFormatsGoThroughPrintf) {
  EXPECT_EQ("3.14", scole::Fmt("%.2f", 3.14159));
  EXPECT_EQ("1.00e+03", scole::Fmt("%.2e", 1000.0));
  EXPECT_EQ("12%", scole::Fmt("%.0f%%", 12.3));
}

}  // namespace

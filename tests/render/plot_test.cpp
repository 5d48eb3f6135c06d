// render::WritePlotPng (PLplot, pngcairo): a valid PNG of the requested size with the curves
// drawn, repeatable in one process, silent on stdout, and bad figures rejected before PLplot.
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/maneuver/profile.hpp"
#include "scole/render/image.hpp"
#include "scole/render/plot.hpp"

namespace scole::render {
namespace {

using render_Plot = test::ScratchDir;

// Width and height from the PNG signature and IHDR chunk (bytes 16-23, big-endian).
std::pair<int, int> PngSize(const std::string& bytes) {
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  auto be32 = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

// The Sec. VIII roll (180 deg, 60 lb-ft, I_xx 65.9409, actuator rate 10): theta, theta-dot,
// theta-ddot and M versus time, four stacked panels.
Figure RollFigure() {
  const maneuver::BangBang roll(65.9409, M_PI, 60, 10);
  PlotSeries th, rate, acc, moment;
  for (int i = 0; i <= 400; ++i) {
    const double t = 4.0 * i / 400;
    const maneuver::AxisState s = roll.At(t);
    for (PlotSeries* p : {&th, &rate, &acc, &moment}) p->x.push_back(t);
    th.y.push_back(s.angle);
    rate.y.push_back(s.rate);
    acc.y.push_back(s.accel);
    moment.y.push_back(s.moment);
  }
  th.label = "θ (bang-bang)";
  PlotSeries target{{0, 4}, {M_PI, M_PI}, "target #1", {}, 2, true};  // '#' is literal
  Figure f;
  f.title = "SCOLE 180° roll, Sec. VIII";
  f.width = 640;
  f.height = 900;
  f.panels = {{"", "t [s]", "θ [rad]", {th, target}, true, PlotPanel::Corner::kBottomRight},
              {"", "t [s]", "θ' [rad/s]", {rate}, false},
              {"", "t [s]", "θ'' [rad/s²]", {acc}, false},
              {"", "t [s]", "M [lb ft]", {moment}, false}};
  return f;
}

TEST_F(render_Plot, FourPanelFigureIsAPngOfTheRequestedSizeWithCurves) {
  const std::string path = Path("roll.png");
  WritePlotPng(RollFigure(), path);
  const std::string bytes = test::ReadFile(path);
  EXPECT_EQ(PngSize(bytes), std::make_pair(640, 900));
  const Image img = DecodePng(bytes, path);
  int ink = 0, blue = 0, orange = 0;  // any non-white; the first two colours of the cycle
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.pixel(x, y);
      ink += p[0] < 250 || p[1] < 250 || p[2] < 250;
      blue += std::abs(p[0] - 31) < 20 && std::abs(p[1] - 119) < 20 && std::abs(p[2] - 180) < 20;
      orange += p[0] > 200 && p[1] > 110 && p[1] < 200 && p[2] < 150;  // anti-aliased dashes
    }
  EXPECT_GT(ink, 5000);
  EXPECT_GT(blue, 500);   // four curves
  EXPECT_GT(orange, 50);  // the dashed target line
  EXPECT_EQ(img.pixel(2, 2), (test::Rgba{255, 255, 255, 255}));  // white background
}

TEST_F(render_Plot, RepeatedCallsWorkPrintNothingAndGiveTheSameBytes) {
  // More figures than PLplot's stream table has slots (100): every stream is ended.
  Figure small;
  small.width = small.height = 120;
  small.panels = {{"", "x", "y", {{{0, 1, 2}, {0, 1, 0}, "a", {}, 1, false}}, true}};
  testing::internal::CaptureStdout();
  for (int i = 0; i < 105; ++i) WritePlotPng(small, Path("small.png"));
  WritePlotPng(RollFigure(), Path("a.png"));
  WritePlotPng(RollFigure(), Path("b.png"));
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(PngSize(test::ReadFile(Path("small.png"))), std::make_pair(120, 120));
  EXPECT_EQ(test::ReadFile(Path("a.png")), test::ReadFile(Path("b.png")));
}

TEST_F(render_Plot, NonFinitePointsBreakTheCurve) {
  Figure f;
  f.width = 300, f.height = 200;
  f.panels = {{"gap", "x [m]", "y [m]", {{{0, 1, 2, 3}, {0, 1, NAN, 1}, "", {}, 1, false}}, true}};
  EXPECT_NO_THROW(WritePlotPng(f, Path("gap.png")));
  EXPECT_EQ(PngSize(test::ReadFile(Path("gap.png"))), std::make_pair(300, 200));
}

TEST_F(render_Plot, BadFiguresAndPathsAreInputErrors) {
  Figure f = RollFigure();
  f.panels[1].series[0].y.pop_back();
  EXPECT_THROW(WritePlotPng(f, Path("x.png")), InputError);
  f = RollFigure();
  f.panels.clear();
  EXPECT_THROW(WritePlotPng(f, Path("x.png")), InputError);
  f = RollFigure();
  f.panels[0].series[0].y.assign(f.panels[0].series[0].y.size(), NAN);
  EXPECT_THROW(WritePlotPng(f, Path("x.png")), InputError);
  f = RollFigure();
  f.width = 10;
  EXPECT_THROW(WritePlotPng(f, Path("x.png")), InputError);
  try {
    WritePlotPng(RollFigure(), "/nonexistent-dir/plot.png");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/plot.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scole::render

// render::Renderer (OSMesa): the pixels of known scenes, the image orientation, anti-aliasing,
// depth, labels, deterministic PNG bytes, the rigid and deformed drawings.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <thread>
#include <cstdlib>

#include "render_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/render/image.hpp"
#include "scole/render/renderer.hpp"

namespace scole::render {
namespace {

using test::Count;
using test::Mask;
using test::Rgba;

constexpr Rgba kWhite = {255, 255, 255, 255};
constexpr Rgba kRed = {255, 0, 0, 255};
constexpr Color kRedColor{1, 0, 0, 1};

// A flat view: looking down -z, world x to the right, world y up the image; the image spans
// x in [-aspect, aspect], y in [-1, 1]. An odd height puts world y = 0 on a pixel row's centre.
Scene FlatScene(int width, int height, int supersampling) {
  Scene s;
  s.camera = Camera::Orthographic(-Vec3::UnitZ(), Vec3::UnitY(), Vec3::Zero(), 1);
  s.image.width = width;
  s.image.height = height;
  s.image.supersampling = supersampling;
  return s;
}

TEST(render_Renderer, HorizontalRedLineFillsTheMiddleRowOnly) {
  for (int k : {1, 3}) {
    Scene s = FlatScene(64, 49, k);  // row 24 covers y in [-1/49, 1/49]
    s.polylines.push_back({{{-10, 0, 0}, {10, 0, 0}}, kRedColor, 1, false, 8});
    const Image img = Render(s);
    ASSERT_EQ(img.width, 64);
    ASSERT_EQ(img.height, 49);
    for (int x = 0; x < 64; ++x) {
      EXPECT_EQ(img.pixel(x, 24), kRed) << "k " << k << " x " << x;
      EXPECT_EQ(img.pixel(x, 0), kWhite) << "k " << k << " x " << x;
      EXPECT_EQ(img.pixel(x, 23), kWhite) << "k " << k << " x " << x;
      EXPECT_EQ(img.pixel(x, 25), kWhite) << "k " << k << " x " << x;
      EXPECT_EQ(img.pixel(x, 48), kWhite) << "k " << k << " x " << x;
    }
  }
}

TEST(render_Renderer, ImageIsTheRightWayUp) {
  // A marker at the top of the scene (world y = 0.8) and one at the left (x = -1): they must
  // appear in the top rows and the left columns, where ProjectToPixel puts them.
  Scene s = FlatScene(80, 60, 2);
  s.solids.push_back({Solid::Shape::kCube, {0, 0.8, 0}, 0.1, kRedColor});
  s.solids.push_back({Solid::Shape::kCube, {-1, 0, 0}, 0.1, {0, 0, 1, 1}});
  const Image img = Render(s);
  auto centroid = [&](auto is_marker) {
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (is_marker(img.pixel(x, y))) sx += x + 0.5, sy += y + 0.5, ++n;
    EXPECT_GT(n, 0);
    return Eigen::Vector2d(sx / n, sy / n);
  };
  const Eigen::Vector2d top = centroid([](Rgba p) { return p[0] > 100 && p[2] < 50; });
  const Eigen::Vector2d left = centroid([](Rgba p) { return p[2] > 100 && p[0] < 50; });
  EXPECT_LT(top.y(), 12);   // top fifth of 60 rows
  EXPECT_LT(left.x(), 20);  // left quarter of 80 columns
  // Where the geometry helper says (a cube seen face-on is a symmetric square): 0.5 px.
  EXPECT_NEAR((top - ProjectToPixel(s.camera, 80, 60, {0, 0.8, 0})).norm(), 0, 0.5);
  EXPECT_NEAR((left - ProjectToPixel(s.camera, 80, 60, {-1, 0, 0})).norm(), 0, 0.5);
}

TEST(render_Renderer, SupersamplingBlendsEdges) {
  // A diagonal line: without supersampling every pixel is line or background; with it the
  // edge pixels are averages in between.
  auto intermediate = [](int k) {
    Scene s = FlatScene(60, 60, k);
    s.polylines.push_back({{{-1, -1, 0}, {1, 0.7, 0}}, kRedColor, 2, false, 8});
    const Image img = Render(s);
    int n = 0;
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 60; ++x) n += img.pixel(x, y) != kWhite && img.pixel(x, y) != kRed;
    return n;
  };
  EXPECT_EQ(intermediate(1), 0);
  EXPECT_GT(intermediate(4), 40);
}

TEST(render_Renderer, NearerTubeHidesTheFartherOneWhateverTheOrder) {
  for (bool near_first : {true, false}) {
    Scene s = FlatScene(50, 51, 1);
    const Tube near_tube{{-1, 0, 0.5}, {1, 0, 0.5}, 0.1, kRedColor};       // along x, nearer the eye
    const Tube far_tube{{0, -1, -0.5}, {0, 1, -0.5}, 0.1, {0, 0, 1, 1}};  // along y, behind
    s.tubes = near_first ? std::vector<Tube>{near_tube, far_tube} : std::vector<Tube>{far_tube, near_tube};
    const Image img = Render(s);
    const Rgba centre = img.pixel(25, 25);
    EXPECT_GT(centre[0], 100) << "near_first " << near_first;  // lit red
    EXPECT_LT(centre[1], 40);  // the specular highlight adds a little white
    EXPECT_LT(centre[2], 40);
    const Rgba on_far = img.pixel(25, 10);  // only the blue tube there
    EXPECT_GT(on_far[2], 100);
    EXPECT_LT(on_far[0], 40);
  }
}

TEST(render_Renderer, LitSphereIsBrighterFacingTheLight) {
  // The light comes from the viewer's upper left: the upper-left part of a sphere is brighter
  // than the lower right, and every lit pixel keeps the sphere's hue (red only).
  Scene s = FlatScene(101, 101, 2);
  s.solids.push_back({Solid::Shape::kSphere, {0, 0, 0}, 0.8, kRedColor});
  const Image img = Render(s);
  EXPECT_GT(img.pixel(35, 35)[0], img.pixel(65, 65)[0] + 40);
  EXPECT_LT(img.pixel(50, 50)[1], 90);  // the specular highlight adds a little white
  EXPECT_EQ(img.pixel(2, 2), kWhite);
}

TEST(render_Renderer, SameSceneGivesTheSamePngBytes) {
  Scene s = FlatScene(120, 90, 3);
  s.tubes.push_back({{-1, -0.5, 0}, {1, 0.6, 0.3}, 0.08, {0.2f, 0.5f, 0.8f, 1}});
  s.solids.push_back({Solid::Shape::kSphere, {0.3, 0.2, 0}, 0.2, kRedColor});
  s.polylines.push_back({{{-1, 0.8, 0}, {1, -0.8, 0}}, {0, 0, 0, 1}, 2, true, 6});
  s.labels.push_back({"t = 1.25 s", 4, 4, 14, Label::Align::kLeft, {}});
  Renderer renderer;
  const std::string a = EncodePng(renderer.Render(s));
  const std::string b = EncodePng(renderer.Render(s));
  const std::string c = EncodePng(Render(s));  // a second context
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  const Image back = DecodePng(a);  // the PNG holds the pixels
  EXPECT_EQ(back.rgba, renderer.Render(s).rgba);
}

// Threads: Renderers in two threads draw at the same time (a sweep's cases with pictures do,
// issue 14), each in its own context, and give the bytes one Renderer gives alone. Two scenes
// of different sizes, each drawn 20 times per thread while the other thread draws the other
// one: a context shared or a buffer crossed between threads would show as a wrong pixel.
TEST(render_Renderer, ThreadsDrawAtOnceAndGiveTheSameBytes) {
  Scene small = FlatScene(120, 90, 3), large = FlatScene(200, 150, 2);
  small.tubes.push_back({{-1, -0.5, 0}, {1, 0.6, 0.3}, 0.08, {0.2f, 0.5f, 0.8f, 1}});
  small.labels.push_back({"t = 1.25 s", 4, 4, 14, Label::Align::kLeft, {}});
  large.solids.push_back({Solid::Shape::kSphere, {0.3, 0.2, 0}, 0.4, kRedColor});
  large.polylines.push_back({{{-1, 0.8, 0}, {1, -0.8, 0}}, {0, 0, 0, 1}, 2, true, 6});
  const std::string alone_small = EncodePng(Render(small)), alone_large = EncodePng(Render(large));
  std::array<int, 2> wrong{0, 0};
  auto draw = [&](int t) {
    Renderer renderer;
    const Scene& s = t == 0 ? small : large;
    const std::string& want = t == 0 ? alone_small : alone_large;
    for (int k = 0; k < 20; ++k) wrong[t] += EncodePng(renderer.Render(s)) != want;
  };
  std::thread a(draw, 0), b(draw, 1);
  a.join();
  b.join();
  EXPECT_EQ(wrong[0], 0);
  EXPECT_EQ(wrong[1], 0);
}

TEST(render_Renderer, RigidAndDeformedCoincideAtZeroAmplification) {
  // A cantilever-like chain of nodes with a bending displacement, drawn as a dashed "rigid"
  // and a solid "deformed" polyline (MakeDeformedShape) in a perspective view.
  std::vector<Vec3> nodes, u;
  for (int i = 0; i <= 10; ++i) {
    const double x = -1 + 0.2 * i;
    nodes.emplace_back(x, 0.1 * x, 0);
    u.emplace_back(0, 0.05 * (x + 1) * (x + 1), 0.02 * (x + 1));
  }
  const std::vector<std::vector<int>> members = {{0, 1, 2, 3, 4, 5}, {5, 6, 7, 8, 9, 10}};
  auto render = [&](double fact, bool rigid, bool deformed, bool dashed) {
    Scene s;
    s.camera = Camera::Perspective({0.3, -0.4, 4}, {0, 0, 0}, Vec3::UnitY(), 40);
    s.image = {160, 120, {1, 1, 1, 1}, 3};
    DeformedShape d = MakeDeformedShape(nodes, u, members, fact);
    for (Polyline& p : d.rigid) p.dashed = dashed;
    if (rigid) s.polylines.insert(s.polylines.end(), d.rigid.begin(), d.rigid.end());
    if (deformed) s.polylines.insert(s.polylines.end(), d.deformed.begin(), d.deformed.end());
    return Render(s);
  };
  const auto deformed = Mask(render(0, false, true, true), kWhite);
  const auto rigid_solid = Mask(render(0, true, false, false), kWhite);
  const auto rigid_dashed = Mask(render(0, true, false, true), kWhite);
  ASSERT_GT(Count(deformed), 150);
  EXPECT_EQ(rigid_solid, deformed);  // identical pixel sets
  int outside = 0;                   // dashed: a subset, with gaps
  for (std::size_t i = 0; i < deformed.size(); ++i) outside += rigid_dashed[i] && !deformed[i];
  EXPECT_EQ(outside, 0);
  EXPECT_LT(Count(rigid_dashed), 0.8 * Count(deformed));
  EXPECT_GT(Count(rigid_dashed), 0.3 * Count(deformed));
  // Both drawn (rigid first): the deformed one covers the rigid one exactly.
  EXPECT_EQ(render(0, true, true, true).rgba, render(0, false, true, true).rgba);
  // The check is sensitive: amplified, the drawings part and grey rigid pixels show.
  const auto apart = Mask(render(5, false, true, true), kWhite);
  EXPECT_NE(apart, rigid_solid);
  EXPECT_NE(render(5, true, true, true).rgba, render(5, false, true, true).rgba);
}

TEST(render_Renderer, LabelsAreDrawnWhereAsked) {
  // The box of the label's pixels (anything not background), one label at a time.
  struct Box {
    int xmin = 999, xmax = -1, ymin = 999, ymax = -1;
  };
  auto box = [](const Label& label) {
    Scene s = FlatScene(200, 60, 2);
    s.labels.push_back(label);
    const Image img = Render(s);
    Box b;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (img.pixel(x, y) != kWhite)
          b.xmin = std::min(b.xmin, x), b.xmax = std::max(b.xmax, x), b.ymin = std::min(b.ymin, y),
          b.ymax = std::max(b.ymax, y);
    return b;
  };
  // DejaVu Sans at 20 px: ascender about 18.6 px, cap height about 14.6 px, descender 4.7 px.
  const Box left = box({"Left", 10, 10, 20, Label::Align::kLeft, {0, 0, 0, 1}});
  EXPECT_GE(left.xmin, 10);  // the 'L' has a small left side bearing
  EXPECT_LE(left.xmin, 14);
  EXPECT_GT(left.xmax, 40);
  EXPECT_LT(left.xmax, 70);
  EXPECT_GE(left.ymin, 10);       // below the ascender line at y = 10
  EXPECT_NEAR(left.ymax, 10 + 18.6, 1.5);  // the baseline (no descender in "Left")
  const Box right = box({"Right", 190, 10, 20, Label::Align::kRight, {0, 0, 1, 1}});
  EXPECT_LE(right.xmax, 190);
  EXPECT_GE(right.xmax, 185);
  EXPECT_NEAR(right.ymax, 10 + 18.6 + 4.7, 1.5);  // the 'g' descender
  const Box centre = box({"Centre", 100, 10, 20, Label::Align::kCenter, {0, 0, 0, 1}});
  EXPECT_NEAR(0.5 * (centre.xmin + centre.xmax), 100, 2);
}

TEST(render_Renderer, MissingFontIsAnInputErrorNamingIt) {
  Scene s = FlatScene(20, 20, 1);
  s.labels.push_back({"x", 1, 1, 10, Label::Align::kLeft, {}});
  ::setenv("SCOLE_FONT", "/nonexistent/font.ttf", 1);
  try {
    Render(s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos) << e.what();
  }
  ::unsetenv("SCOLE_FONT");
  EXPECT_NO_THROW(Render(s));
  EXPECT_EQ(FindFont(), "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
}

TEST(render_Renderer, BadSceneIsAnInputError) {
  Scene s = FlatScene(20, 20, 1);
  s.solids.push_back({Solid::Shape::kSphere, {0, 0, 0}, 0, kRedColor});
  EXPECT_THROW(Render(s), InputError);
}

TEST(render_Renderer, PngFileRoundTrip) {
  Image img(3, 2);
  img.at(2, 1)[0] = 200;
  img.at(2, 1)[3] = 255;
  const std::string path = std::filesystem::temp_directory_path() /
                           ("scole-render-png-" + std::to_string(::getpid()) + ".png");
  WritePng(img, path);
  EXPECT_EQ(ReadPng(path).rgba, img.rgba);
  std::filesystem::remove(path);
  EXPECT_THROW(ReadPng(path), InputError);
  EXPECT_THROW(DecodePng("not a png", "x.png"), InputError);
  EXPECT_THROW(WritePng(img, "/nonexistent-dir/x.png"), InputError);
}

}  // namespace
}  // namespace scole::render

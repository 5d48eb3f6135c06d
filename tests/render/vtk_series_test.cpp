// render::VtkSeries / VtpFile: well-formed XML, the .pvd index, each .vtp's counts and
// numbers, written all-or-nothing through io::AtomicOutputs.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "render_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/io/atomic_outputs.hpp"
#include "scole/render/vtk_series.hpp"
#include "xml_check.hpp"

namespace scole::render {
namespace {

using test::XmlElement;
using test::XmlReader;

std::vector<double> Numbers(const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string word;
  while (in >> word) out.push_back(std::stod(word));
  return out;
}

// A hexagonal rim of 6 nodes plus a hub: 6 spokes and one closed rim polyline.
VtkGeometry Wheel() {
  VtkGeometry g;
  g.points.emplace_back(0, 0, 0);
  for (int k = 0; k < 6; ++k) g.points.emplace_back(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), -10.375);
  for (int k = 1; k <= 6; ++k) g.lines.push_back({0, k});
  g.lines.push_back({1, 2, 3, 4, 5, 6, 1});
  return g;
}

std::vector<VtkFrame> Frames(int n, std::size_t points) {
  std::vector<VtkFrame> frames;
  for (int i = 0; i < n; ++i) {
    VtkFrame f{0.01 * i, {}};
    for (std::size_t p = 0; p < points; ++p) f.displacement.emplace_back(1e-3 * i * p, -0.1 / 3 * i, 1.0 / 7);
    frames.push_back(f);
  }
  return frames;
}

TEST(render_VtkSeries, PvdIndexesEveryFrameByTime) {
  const VtkGeometry g = Wheel();
  const auto files = VtkSeries("roll", g, Frames(12, g.points.size()));
  ASSERT_EQ(files.size(), 13u);
  EXPECT_EQ(files.front().first, "roll_0000.vtp");
  EXPECT_EQ(files[11].first, "roll_0011.vtp");
  ASSERT_EQ(files.back().first, "roll.pvd");
  const XmlElement root = XmlReader::Parse(files.back().second);
  EXPECT_EQ(root.name, "VTKFile");
  EXPECT_EQ(root.attributes.at("type"), "Collection");
  const auto sets = root.One("Collection").All("DataSet");
  ASSERT_EQ(sets.size(), 12u);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(std::stod(sets[i]->attributes.at("timestep")), 0.01 * i);  // exact round trip
    EXPECT_EQ(sets[i]->attributes.at("file"), files[i].first);
  }
}

TEST(render_VtkSeries, EachVtpHoldsThePointsLinesAndDisplacements) {
  const VtkGeometry g = Wheel();
  const std::vector<VtkFrame> frames = Frames(3, g.points.size());
  const auto files = VtkSeries("wheel", g, frames);
  for (int i = 0; i < 3; ++i) {
    const XmlElement root = XmlReader::Parse(files[i].second);
    EXPECT_EQ(root.attributes.at("type"), "PolyData");
    const XmlElement& piece = root.One("PolyData").One("Piece");
    EXPECT_EQ(piece.attributes.at("NumberOfPoints"), "7");
    EXPECT_EQ(piece.attributes.at("NumberOfLines"), "7");
    const XmlElement& disp = piece.One("PointData").One("DataArray");
    EXPECT_EQ(disp.attributes.at("Name"), "displacement");
    EXPECT_EQ(disp.attributes.at("NumberOfComponents"), "3");
    const std::vector<double> u = Numbers(disp.text);
    ASSERT_EQ(u.size(), 21u);
    for (std::size_t p = 0; p < 7; ++p)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(u[3 * p + k], frames[i].displacement[p][k]);  // exact
    const std::vector<double> x = Numbers(piece.One("Points").One("DataArray").text);
    ASSERT_EQ(x.size(), 21u);
    EXPECT_EQ(x[3 * 2 + 1], g.points[2].y());
    const auto arrays = piece.One("Lines").All("DataArray");
    ASSERT_EQ(arrays.size(), 2u);
    EXPECT_EQ(arrays[0]->attributes.at("Name"), "connectivity");
    EXPECT_EQ(Numbers(arrays[0]->text).size(), 6u * 2 + 7);
    const std::vector<double> offsets = Numbers(arrays[1]->text);
    ASSERT_EQ(offsets.size(), 7u);
    EXPECT_EQ(offsets.front(), 2);
    EXPECT_EQ(offsets.back(), 19);
  }
}

using render_VtkFiles = test::ScratchDir;

TEST_F(render_VtkFiles, WrittenThroughAtomicOutputs) {
  const auto dir = dir_ / "series";  // created by Commit()
  const VtkGeometry g = Wheel();
  io::AtomicOutputs out(dir.string());
  for (auto& [name, text] : VtkSeries("s", g, Frames(4, g.points.size()))) out.Add(name, text);
  out.Commit();
  EXPECT_TRUE(std::filesystem::exists(dir / "s.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir / "s_0003.vtp"));
  EXPECT_NO_THROW(XmlReader::Parse(test::ReadFile((dir / "s_0003.vtp").string())));
}

TEST(render_VtkSeries, BadInputIsAnInputError) {
  const VtkGeometry g = Wheel();
  EXPECT_THROW(VtpFile(g, std::vector<Vec3>(3)), InputError);  // displacement count
  VtkGeometry bad = g;
  bad.lines.push_back({0, 7});
  EXPECT_THROW(VtpFile(bad, std::vector<Vec3>(7, Vec3::Zero())), InputError);  // index
  EXPECT_THROW(VtkSeries("../up", g, Frames(1, 7)), InputError);              // not a plain name
  std::vector<VtkFrame> frames = Frames(2, 7);
  frames[1].time = frames[0].time;
  EXPECT_THROW(VtkSeries("s", g, frames), InputError);  // times not increasing
  frames = Frames(1, 7);
  frames[0].displacement[3].x() = NAN;
  EXPECT_THROW(VtkSeries("s", g, frames), InputError);
}

TEST(render_VtkSeries, TheXmlCheckerCatchesFaults) {
  // The checker itself: these are not well-formed.
  for (const char* bad : {"<a><b></a></b>", "<a x=1/>", "<a>1 < 2</a>", "<a/><b/>", "<a x='1' x='2'/>",
                          "<a>&nbsp;</a>"})
    EXPECT_THROW(XmlReader::Parse(bad), std::runtime_error) << bad;
  EXPECT_NO_THROW(XmlReader::Parse("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/>t &amp; u<!-- c --></a>\n"));
}

}  // namespace
}  // namespace scole::render

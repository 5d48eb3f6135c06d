// sim::MakePictures (pictures.hpp): the time-lapse's rigid and deformed drawings (pixels), its
// orientation on the image, the composite, repeatability, the ParaView series, the options'
// errors, the scenario's output: section, and a full set of SCOLE pictures (kept with
// SCOLE_TEST_KEEP=1 to look at them). sim::MakeModePictures: the mode shapes' scale, side,
// composite, repeatability and errors, and SCOLE's free-free modes from the modal job.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "../render/render_test_util.hpp"
#include "../dynamics/test_models.hpp"
#include "../render/xml_check.hpp"
#include "scole/core/error.hpp"
#include "scole/io/model_file.hpp"
#include "scole/model/modes.hpp"
#include "scole/render/image.hpp"
#include "scole/sim/modal_job.hpp"
#include "scole/sim/pictures.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::sim {
namespace {

using render::Image;

// A body (I = diag(4, 6, 8) kg m^2, 20 kg) with a mast along -z0 (root 0.2 m below O, tip at
// z0 = -3 m, 6 elements), a cross arm at the tip along +y0 (1 m, 2 elements) and a 0.3 kg point
// mass at the arm's end: tests/dynamics' bent arm (A2 -> K2 -> T2) moved into place, arm1 left out.
model::ModelSpec Mast() {
  model::ModelSpec m = testing::FlexibleArms();
  m.name = "mast";
  m.points = {{"A2", Vec3(0, 0, -0.2)}, {"K2", Vec3(0, 0, -3)}, {"T2", Vec3(0, 1, -3)}};
  m.members.erase(m.members.begin());  // arm1
  m.members[0].elements = 6;
  m.members[1].elements = 2;
  m.bodies[0].attached = {"A2"};
  return m;
}

const model::Spacecraft& MastCraft() {
  static const model::Spacecraft sc = model::Spacecraft::Build(Mast(), {false, 0.0});
  return sc;
}

/// A bending shape along y0: u_y = ((z_root - z) / 2.8)^2 (0 at the root, 1 at the tip and
/// the arm), full DOF vector (rotations and the body's DOFs zero).
Vec BendingY(const model::Spacecraft& sc) {
  Vec u = Vec::Zero(sc.num_full());
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) u[6 * i + 1] = std::pow((-0.2 - sc.mesh().nodes[i].z()) / 2.8, 2);
  return u;
}

/// Times 0, dt, ..., t_end; attitude turning about x0 at `rate` [rad/s]; displacement
/// `growth` t BendingY.
SchemeMotion Growing(const std::string& name, double rate, double growth, double t_end = 2, double dt = 0.25) {
  const model::Spacecraft& sc = MastCraft();
  SchemeMotion m;
  m.scheme = name;
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    m.times.push_back(t);
    m.attitude.push_back(Eigen::AngleAxisd(rate * t, Vec3::UnitX()).toRotationMatrix());
    m.origin.push_back(Vec3::Zero());
    m.displacement.push_back(growth * t * BendingY(sc));
  }
  return m;
}

/// Small pictures (time-lapse 240 x 320) keep the tests fast.
PicturesConfig Small(std::vector<double> times, double fact) {
  PicturesConfig c;
  c.plots = false;
  c.timelapse.times = std::move(times);
  c.timelapse.amplification = fact;
  c.timelapse.width = 240;
  c.timelapse.height = 320;
  return c;
}

const std::string& File(const std::vector<NamedFile>& files, const std::string& name) {
  for (const auto& f : files)
    if (f.first == name) return f.second;
  static const std::string none;
  ADD_FAILURE() << "no file " << name;
  return none;
}

bool Has(const std::vector<NamedFile>& files, const std::string& name) {
  for (const auto& f : files)
    if (f.first == name) return true;
  return false;
}

// Pixel classes. Anti-aliasing (3x3 box filter) blends a line's colour with the white
// background (and with lines crossing it); a blend keeps the hue. Darkness = 255 - min channel.
//   grey (the rigid drawing, 0.45 grey): all channels within a quarter of the darkness
//     (a red-white blend has r - g = 0.78 darkness; blue-white b - r = 0.53 darkness);
//   red (deformed members, 0.8/0.1/0.1): r - g > half the darkness and g ~ b.
// Pixels less than 8 below white are not counted (the lightest 1/9 blends: 13 to 25).
int Darkness(const Image& im, int x, int y) {
  const auto p = im.pixel(x, y);
  return 255 - std::min({p[0], p[1], p[2]});
}
bool IsGrey(const Image& im, int x, int y) {
  const auto p = im.pixel(x, y);
  const int spread = std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]});
  const int dark = Darkness(im, x, y);
  return dark >= 8 && 4 * spread < dark;
}
bool IsRed(const Image& im, int x, int y) {
  const auto p = im.pixel(x, y);
  return Darkness(im, x, y) >= 8 && 2 * (p[0] - p[1]) > Darkness(im, x, y) && std::abs(p[1] - p[2]) < 12;
}
bool IsBlue(const Image& im, int x, int y) {
  const auto p = im.pixel(x, y);
  return Darkness(im, x, y) >= 8 && 2 * (p[2] - p[0]) > Darkness(im, x, y);
}

/// Count and centroid of a pixel class in the drawing region: rows 10 % to 90 % of the height
/// (the labels sit in bands of 2.2 label sizes at the top and bottom, 7 % at 320 px).
struct Blob {
  int count = 0;
  double x = 0, y = 0;
};
template <class Pred>
Blob Find(const Image& im, Pred pred) {
  Blob b;
  for (int y = im.height / 10; y < im.height * 9 / 10; ++y)
    for (int x = 0; x < im.width; ++x)
      if (pred(im, x, y)) {
        ++b.count;
        b.x += x;
        b.y += y;
      }
  if (b.count) b.x /= b.count, b.y /= b.count;
  return b;
}

Image Picture(const std::vector<NamedFile>& files, const std::string& name) {
  return render::DecodePng(File(files, name), name);
}

TEST(sim_Pictures, FactZeroHidesTheRigidDrawingUnderTheDeformedOne) {
  const SchemeMotion m = Growing("s", 0.3, 0.05);
  // FACT = 0: both drawings coincide; the deformed one, drawn last, covers every rigid pixel.
  const auto zero = MakePictures(Small({2.0}, 0), MastCraft(), {m}, {});
  const Image a = Picture(zero, "timelapse-s-t2.000.png");
  EXPECT_EQ(Find(a, IsGrey).count, 0);
  EXPECT_GT(Find(a, IsRed).count, 200);   // the mast: ~3 m at ~70 px/m, 2 px wide
  EXPECT_GT(Find(a, IsBlue).count, 50);   // the body's outline
  // The criterion sees the rigid drawing once the two differ (tip moved 0.1 m x 5).
  const auto five = MakePictures(Small({2.0}, 5), MastCraft(), {m}, {});
  EXPECT_GT(Find(Picture(five, "timelapse-s-t2.000.png"), IsGrey).count, 100);
}

TEST(sim_Pictures, DeformationAppearsOnTheSideItPointsTo) {
  // Viewed along +x0 with -z0 up, +y0 points to the right: right = view x up = x0 x -z0 = +y0.
  for (double sign : {1.0, -1.0}) {
    const SchemeMotion m = Growing("s", 0, sign * 0.1);
    const auto files = MakePictures(Small({1.0}, 5), MastCraft(), {m}, {});
    const Image im = Picture(files, "timelapse-s-t1.000.png");
    const Blob red = Find(im, IsRed), grey = Find(im, IsGrey), blue = Find(im, IsBlue);
    ASSERT_GT(red.count, 100);
    ASSERT_GT(grey.count, 100);
    // The tip moves 0.5 m; the members' centroids ~0.2 m: some 15 px at ~70 px/m.
    EXPECT_GT(sign * (red.x - grey.x), 5) << "sign " << sign;
    // The mast hangs along -z0, which is up: above the body.
    EXPECT_LT(red.y + 20, blue.y);
  }
}

TEST(sim_Pictures, CompositeIsTheInstantsSideBySide) {
  const auto files = MakePictures(Small({0.0, 0.75, 2.0}, 10), MastCraft(), {Growing("s", 0.3, 0.05)}, {});
  const Image all = Picture(files, "timelapse-s.png");
  EXPECT_EQ(all.width, 3 * 240);
  EXPECT_EQ(all.height, 320);
  int k = 0;
  for (const char* name : {"timelapse-s-t0.000.png", "timelapse-s-t0.750.png", "timelapse-s-t2.000.png"}) {
    const Image one = Picture(files, name);
    ASSERT_EQ(one.width, 240);
    ASSERT_EQ(one.height, 320);
    bool same = true;
    for (int y = 0; y < one.height; ++y)
      for (int x = 0; x < one.width; ++x) same = same && one.pixel(x, y) == all.pixel(240 * k + x, y);
    EXPECT_TRUE(same) << name;
    ++k;
  }
}

TEST(sim_Pictures, OneCameraScaleForAllInstantsAndSchemes) {
  // Two schemes, one still, one bending: the still structure is drawn at the same place and
  // scale in every picture (the camera is fitted once on all of them), so its t = 0 and t = 2
  // pictures and those of the other scheme at t = 0 (undeformed too) agree pixel for pixel
  // below the top label (which names the scheme).
  const auto files = MakePictures(Small({0.0, 2.0}, 10), MastCraft(),
                                  {Growing("a", 0, 0.0), Growing("b", 0, 0.1)}, {});
  const Image a0 = Picture(files, "timelapse-a-t0.000.png"), a2 = Picture(files, "timelapse-a-t2.000.png"),
              b0 = Picture(files, "timelapse-b-t0.000.png"), b2 = Picture(files, "timelapse-b-t2.000.png");
  int differ_a = 0, differ_b = 0, differ_b2 = 0;
  for (int y = 32; y < 288; ++y)
    for (int x = 0; x < 240; ++x) {
      differ_a += a0.pixel(x, y) != a2.pixel(x, y);
      differ_b += a0.pixel(x, y) != b0.pixel(x, y);
      differ_b2 += a0.pixel(x, y) != b2.pixel(x, y);
    }
  EXPECT_EQ(differ_a, 0);
  EXPECT_EQ(differ_b, 0);
  EXPECT_GT(differ_b2, 100);  // and the bent one does differ
}

TEST(sim_Pictures, InstantsBetweenOutputTimesAreInterpolatedLinearly) {
  // a: output times 0 and 1; b: the same motion with its exact midpoint added (attitude
  // 0.1 rad, displacement halfway). At t = 0.5 both give the same drawing (the attitude by
  // spherical interpolation, linear in the angle); the pixels agree exactly, as the points
  // agree to rounding (1e-16 m, far below a pixel's 1/70 m).
  const Vec d1 = 0.2 * BendingY(MastCraft());
  auto R = [](double a) { return Mat3(Eigen::AngleAxisd(a, Vec3::UnitX())); };
  const SchemeMotion a{"a", {0, 1}, {R(0), R(0.2)}, {Vec3::Zero(), Vec3::Zero()}, {0 * d1, d1}};
  const SchemeMotion b{"b", {0, 0.5, 1}, {R(0), R(0.1), R(0.2)}, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()},
                       {0 * d1, 0.5 * d1, d1}};
  const auto files = MakePictures(Small({0.5}, 5), MastCraft(), {a, b}, {});
  const Image ia = Picture(files, "timelapse-a-t0.500.png"), ib = Picture(files, "timelapse-b-t0.500.png");
  int differ = 0;
  for (int y = 32; y < 288; ++y)
    for (int x = 0; x < 240; ++x) differ += ia.pixel(x, y) != ib.pixel(x, y);
  EXPECT_EQ(differ, 0);
  EXPECT_GT(Find(ia, IsRed).count, 100);
}

PlotData SomePlots(const model::Spacecraft& sc) {
  PlotData d;
  d.length_unit = "m";
  d.force_unit = "N";
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.05 * k;
    d.time.push_back(t);
    d.theta.push_back(t * t);
    d.rate.push_back(2 * t);
    d.accel.push_back(2);
    d.moment.push_back(12);
  }
  for (const char* name : {"a", "b"}) {
    PlotData::Scheme s;
    s.scheme = name;
    for (double t : d.time) s.energy.push_back(name[0] == 'a' ? t : 0.5 * t);
    s.control = s.energy;  // tangential and centrifugal not recorded: panels left out
    d.schemes.push_back(s);
  }
  for (const Vec3& p : sc.mesh().nodes) d.force_distribution.push_back(Vec3::UnitX().cross(p));
  d.eigen_times = {0, 1, 2};
  d.eigen_real_parts = Mat::Zero(3, 2);
  d.eigen_frequencies_hz = Mat::Constant(3, 2, 1.5);
  return d;
}

TEST(sim_Pictures, SameInputSameBytes) {
  PicturesConfig c = Small({0.5, 1.5}, 10);
  c.plots = true;
  c.paraview = true;
  c.frames.times = {1.0};
  c.frames.width = 320;
  c.frames.height = 240;
  const std::vector<SchemeMotion> m{Growing("a", 0.3, 0.05), Growing("b", -0.2, 0.08)};
  const PlotData d = SomePlots(MastCraft());
  const auto first = MakePictures(c, MastCraft(), m, d);
  const auto second = MakePictures(c, MastCraft(), m, d);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].first, second[i].first);
    EXPECT_TRUE(first[i].second == second[i].second) << first[i].first;
  }
  for (const char* name : {"timelapse-a.png", "timelapse-b-t1.500.png", "frame-a-0.png", "frame-b-0.png",
                           "plot-maneuver.png", "plot-energy.png", "plot-modal-forces.png", "plot-eigenvalues.png",
                           "plot-force-distribution.png", "motion-a.pvd", "motion-b_0008.vtp"})
    EXPECT_TRUE(Has(first, name)) << name;
  const Image frame = Picture(first, "frame-a-0.png");
  EXPECT_EQ(frame.width, 320);
  EXPECT_EQ(frame.height, 240);
  const Image force = Picture(first, "plot-force-distribution.png");
  int arrows = 0;  // the arrows' blue (0.1, 0.3, 0.75)
  for (int y = 0; y < force.height; ++y)
    for (int x = 0; x < force.width; ++x) arrows += IsBlue(force, x, y);
  EXPECT_GT(arrows, 200);
}

// Issue 14: a scheme that leaves no vibration (all zeros, or round-off below 1e-8 of the
// other's peak) has nothing to draw on the energy plot's log scale; the figure is drawn with
// that scheme left out of the log panel (it failed the whole run before).
TEST(sim_Pictures, LogEnergyPanelDropsASchemeWithoutVibration) {
  PicturesConfig c;  // plots only
  for (double quiet : {0.0, 1e-12}) {
    PlotData d = SomePlots(MastCraft());
    for (double& e : d.schemes[1].energy) e *= quiet;  // "b": zeros, or 1e-12 of "a"'s energy
    std::vector<std::string> warnings;
    const auto files = MakePictures(c, MastCraft(), {}, d, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    EXPECT_TRUE(Has(files, "plot-energy.png")) << quiet;
    // Without the warnings list the same figure is drawn too (no exception).
    EXPECT_TRUE(Has(MakePictures(c, MastCraft(), {}, d), "plot-energy.png"));
  }
  PlotData flat = SomePlots(MastCraft());  // constant and all-zero series: a flat log range
  for (auto& s : flat.schemes) std::fill(s.energy.begin(), s.energy.end(), s.scheme == "a" ? 2.0 : 0.0);
  EXPECT_TRUE(Has(MakePictures(c, MastCraft(), {}, flat), "plot-energy.png"));
}

// Issue 14: with a warnings list, a figure that cannot be made is left out and named, and the
// other pictures are still made; without one, the failure is thrown as before.
TEST(sim_Pictures, AFigureThatCannotBeMadeIsAWarning) {
  PicturesConfig c = Small({1.0}, 10);
  c.plots = true;
  PlotData d = SomePlots(MastCraft());
  d.schemes[0].energy.pop_back();  // one value short: plot-energy.png cannot be drawn
  std::vector<std::string> warnings;
  const auto files = MakePictures(c, MastCraft(), {Growing("a", 0.3, 0.05)}, d, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("plot-energy.png not written: ", 0), 0u) << warnings[0];
  EXPECT_FALSE(Has(files, "plot-energy.png"));
  for (const char* name : {"timelapse-a.png", "plot-maneuver.png", "plot-modal-forces.png", "plot-eigenvalues.png",
                           "plot-force-distribution.png"})
    EXPECT_TRUE(Has(files, name)) << name;
  EXPECT_THROW(MakePictures(c, MastCraft(), {Growing("a", 0.3, 0.05)}, d), InputError);
}

TEST(sim_Pictures, SmallestPicturesAreDrawn) {
  PicturesConfig c = Small({1}, 10);
  c.timelapse.width = c.timelapse.height = PicturesConfig::kMinSize;
  c.frames.times = {1};
  c.frames.width = c.frames.height = PicturesConfig::kMinSize;
  const auto files = MakePictures(c, MastCraft(), {Growing("a", 0.3, 0.05)}, {});
  EXPECT_EQ(Picture(files, "timelapse-a-t1.000.png").width, 16);
  EXPECT_EQ(Picture(files, "frame-a-0.png").height, 16);
}

TEST(sim_Pictures, NoDataNoPlots) {
  PicturesConfig c;  // plots on, nothing else
  const auto files = MakePictures(c, MastCraft(), {Growing("a", 0.3, 0.05)}, {});
  EXPECT_TRUE(files.empty());
}

TEST(sim_Pictures, ParaviewSeriesIndexesEveryOutputTime) {
  PicturesConfig c;
  c.plots = false;
  c.paraview = true;
  const SchemeMotion m = Growing("ten actuators", 0.3, 0.05);  // 9 output times; ' ' -> '_'
  const auto files = MakePictures(c, MastCraft(), {m}, {});
  ASSERT_EQ(files.size(), m.times.size() + 1);
  const auto root = render::test::XmlReader::Parse(File(files, "motion-ten_actuators.pvd"));
  const auto sets = root.One("Collection").All("DataSet");
  ASSERT_EQ(sets.size(), m.times.size());
  EXPECT_EQ(std::stod(sets[4]->attributes.at("timestep")), m.times[4]);
  const auto vtp = render::test::XmlReader::Parse(File(files, sets[8]->attributes.at("file")));
  const auto& piece = vtp.One("PolyData").One("Piece");
  EXPECT_EQ(piece.attributes.at("NumberOfPoints"), std::to_string(MastCraft().mesh().num_nodes()));
  EXPECT_EQ(piece.attributes.at("NumberOfLines"), "1");  // the arm goes on from the mast tip: one chain
  // The point field is the elastic displacement: node 1's u_y at t = 2.
  std::istringstream in(piece.One("PointData").One("DataArray").text);
  std::vector<double> u{std::istream_iterator<double>(in), std::istream_iterator<double>()};
  ASSERT_EQ(u.size(), 3u * MastCraft().mesh().num_nodes());
  EXPECT_EQ(u[3 * 1 + 1], m.displacement[8][6 * 1 + 1]);  // exact: shortest round-trip digits
}

void ExpectInputError(const PicturesConfig& c, const std::vector<SchemeMotion>& m, const std::string& key) {
  try {
    MakePictures(c, MastCraft(), m, {});
    ADD_FAILURE() << "no error for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
  }
}

TEST(sim_Pictures, BadOptionsAreInputErrors) {
  const std::vector<SchemeMotion> m{Growing("a", 0.3, 0.05)};  // 0 to 2 s
  ExpectInputError(Small({2.5}, 10), m, "output.timelapse.times");
  ExpectInputError(Small({-0.1}, 10), m, "output.timelapse.times");
  ExpectInputError(Small({1.0001, 1.0002}, 10), m, "output.timelapse.times");  // same file name
  PicturesConfig f;
  f.plots = false;
  f.frames.times = {3};
  ExpectInputError(f, m, "output.frames.times");
  PicturesConfig w = Small({1}, 10);
  w.timelapse.width = 0;
  ExpectInputError(w, m, "output.timelapse.width");
  PicturesConfig up = Small({1}, 10);
  up.timelapse.up = Vec3(2, 0, 0);
  ExpectInputError(up, m, "output.timelapse.up");
  PicturesConfig neg = Small({1}, -1);
  ExpectInputError(neg, m, "output.timelapse.amplification");
  SchemeMotion short_u = m[0];
  short_u.displacement[3].resize(5);
  ExpectInputError(Small({1}, 1), {short_u}, "motions[0].displacement[3]");
  ExpectInputError(Small({1}, 1), {m[0], m[0]}, "motions[1].scheme");
}

TEST(sim_Pictures, LaboratoryCableHangsInTheInertialFrame) {
  // SCOLE in the laboratory turned 90 degrees about B's x0 axis, no deformation: the mast
  // swings to +y0 (right on the picture seen along x0, -z0 up), the cable stays hanging from
  // the ceiling straight above B (down on the picture). Red pixels: as tall as wide (11 ft of
  // cable; 10.4 ft of mast). A cable turned with the body would lie on the left: a picture
  // some six times as wide as tall.
  const model::ModelSpec spec = io::LoadModel(render::test::SourcePath("data/models/scole.yaml"));
  const model::Spacecraft sc = model::Spacecraft::Build(spec, {true, spec.units.standard_gravity});
  const Vec3 B = sc.pivot();
  const Mat3 A(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()));
  const SchemeMotion m{"lab", {0}, {A}, {B - A * B}, {Vec::Zero(sc.num_full())}};
  PicturesConfig c = Small({0}, 0);
  c.timelapse.width = c.timelapse.height = 400;
  const Image im = render::DecodePng(File(MakePictures(c, sc, {m}, {}), "timelapse-lab-t0.000.png"));
  int x0 = im.width, x1 = 0, y0 = im.height, y1 = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (IsRed(im, x, y)) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  ASSERT_GT(x1, x0);
  EXPECT_GT(y1 - y0, 0.6 * (x1 - x0));
  EXPECT_LT(y1 - y0, 1.6 * (x1 - x0));
}

// --- the scenario's output: section --------------------------------------------------------------

class sim_OutputSection : public render::test::ScratchDir {
 protected:
  /// A free-space scenario with `output` (text from line 3 on): a quasi-modal run, whose
  /// pictures may be every kind but mode shapes, or (simulation false) the modal job.
  Scenario Load(const std::string& output, bool simulation = true) {
    const std::string model = render::test::SourcePath("data/models/scole.yaml");
    return LoadScenario(Write("s.yaml", "model: " + model + "\nenvironment: {type: space}\n" + output +
                                            (simulation ? "simulation: {equations: quasi_modal, duration: 3}\n" : "")));
  }
  /// Each output: text (starting on line 3) fails with an InputError naming the key and a line.
  void ExpectErrors(const std::map<std::string, std::string>& text_to_key, bool simulation = true) {
    for (const auto& [text, key] : text_to_key) {
      try {
        Load(text, simulation);
        ADD_FAILURE() << "no error for " << text;
      } catch (const InputError& e) {
        EXPECT_EQ(e.key(), key) << e.what();
        EXPECT_GE(e.where().line, 3) << e.what();
      }
    }
  }
};

TEST_F(sim_OutputSection, Defaults) {
  EXPECT_FALSE(Load("").pictures);  // no output: section, no pictures
  const Scenario s = Load("output: {}\n");
  ASSERT_TRUE(s.pictures);
  EXPECT_TRUE(s.pictures->plots);
  EXPECT_FALSE(s.pictures->paraview);
  EXPECT_TRUE(s.pictures->timelapse.times.empty());
  EXPECT_TRUE(s.pictures->frames.times.empty());
}

TEST_F(sim_OutputSection, EveryKey) {
  const Scenario s = Load(
      "output:\n"
      "  plots: false\n"
      "  paraview: true\n"
      "  timelapse: {times: [0, 1.5, 3], amplification: 50, view: -y, up: [0, 0, 2], width: 300, height: 400}\n"
      "  frames: {times: [1], amplification: 20, width: 640, height: 480}\n");
  ASSERT_TRUE(s.pictures);
  const PicturesConfig& p = *s.pictures;
  EXPECT_FALSE(p.plots);
  EXPECT_TRUE(p.paraview);
  EXPECT_EQ(p.timelapse.times, (std::vector<double>{0, 1.5, 3}));
  EXPECT_EQ(p.timelapse.amplification, 50);
  EXPECT_EQ(p.timelapse.view, Vec3(0, -1, 0));
  EXPECT_EQ(p.timelapse.up, Vec3(0, 0, 1));  // normalised
  EXPECT_EQ(p.timelapse.width, 300);
  EXPECT_EQ(p.timelapse.height, 400);
  EXPECT_EQ(p.frames.times, (std::vector<double>{1}));
  EXPECT_EQ(p.frames.amplification, 20);
  EXPECT_EQ(p.frames.width, 640);
  EXPECT_EQ(p.frames.height, 480);
}

TEST_F(sim_OutputSection, BadValuesNameTheirKeyAndLine) {
  const std::map<std::string, std::string> cases{
      {"output:\n  frames: {amplification: -2}\n", "output.frames.amplification"},
      {"output:\n  timelapse: {view: w}\n", "output.timelapse.view"},
      {"output:\n  timelapse: {view: [0, 0, 0]}\n", "output.timelapse.view"},
      {"output:\n  timelapse: {times: [-1]}\n", "output.timelapse.times[0]"},
      {"output:\n  timelapse: {times: [0, 1, 2, 3, 4], width: 4000}\n", "output.timelapse.times"},
      {"output:\n  plots: yes\n", "output.plots"},
      {"output:\n  gif: true\n", "output.gif"},
      // Keys the run cannot use (PicturesConfig::Use): mode shapes of a simulation, a series' step
      // without the series.
      {"output:\n  modes: {count: 3}\n", "output.modes"},
      {"output:\n  paraview_step: 0.5\n", "output.paraview_step"},
  };
  ExpectErrors(cases);
  // The modal job draws mode shapes only.
  ExpectErrors({{"output:\n  plots: true\n", "output.plots"},
                {"output:\n  timelapse: {times: [1]}\n", "output.timelapse"},
                {"output:\n  paraview: true\n", "output.paraview"},
                {"output:\n  frames: {times: [1]}\n", "output.frames.times"}},
               false);
}

// --- SCOLE ---------------------------------------------------------------------------------------

/// The SCOLE article rolling 180 degrees about B's x0 axis (a cycloid in 4 s) while a flexible
/// mode grows; two schemes, every kind of picture. Checks the file set and sizes;
/// SCOLE_TEST_KEEP=1 keeps them in the scratch directory to look at.
using sim_ScolePictures = render::test::ScratchDir;

TEST_F(sim_ScolePictures, EveryKindOfPicture) {
  // The plate from the URDF's mesh (shuttle-plate.obj), and from scole.yaml's mass properties
  // (the equivalent-inertia box).
  for (const char* file : {"scole-urdf.yaml", "scole.yaml"}) {
    SCOPED_TRACE(file);
    const model::ModelSpec spec = io::LoadModel(render::test::SourcePath(std::string("data/models/") + file));
    const model::Spacecraft sc = model::Spacecraft::Build(spec, {false, 0.0});
    const model::Modes modes = model::ComputeModes(sc, sc.K_elastic(), 12);
    // Of the flexible modes (the six rigid ones are ~0 Hz), the one moving most in y0 z0, the
    // plane of the time-lapse pictures (seen along x0).
    int flex = -1;
    double best = 0;
    for (int k = 0; k < modes.shapes.cols(); ++k) {
      if (modes.frequencies_hz[k] < 0.1) continue;
      const Vec u = sc.T() * modes.shapes.col(k);
      double yz = 0, all = 0;
      for (int i = 0; i < sc.mesh().num_nodes(); ++i) {
        yz += u.segment<2>(6 * i + 1).squaredNorm();
        all += u.segment<3>(6 * i).squaredNorm();
      }
      if (yz / all > best) best = yz / all, flex = k;
    }
    ASSERT_GE(flex, 0);
    Vec shape = sc.T() * modes.shapes.col(flex);
    double peak = 0;
    for (int i = 0; i < sc.mesh().num_nodes(); ++i) peak = std::max(peak, shape.segment<3>(6 * i).norm());
    shape /= peak;  // largest node translation 1 ft
    const Vec3 B = spec.FindPoint("B")->x;
    const double T = 4, f = modes.frequencies_hz[flex];
    std::vector<SchemeMotion> motions;
    for (const auto& [name, amp] : {std::pair{"shuttle", 0.1}, std::pair{"distributed", 0.03}}) {
      SchemeMotion m;
      m.scheme = name;
      for (int k = 0; k <= 80; ++k) {
        const double t = 0.05 * k, s = t / T;
        const Mat3 A(Eigen::AngleAxisd(M_PI * (s - std::sin(2 * M_PI * s) / (2 * M_PI)), Vec3::UnitX()));
        m.times.push_back(t);
        m.attitude.push_back(A);
        m.origin.push_back(B - A * B);  // turning about B
        m.displacement.push_back(amp * s * std::sin(2 * M_PI * f * t) * shape);
      }
      motions.push_back(m);
    }
    PicturesConfig c;
    c.paraview = true;
    c.timelapse.times = {0, 1, 2, 3, 4};
    c.timelapse.amplification = 20;
    c.frames.times = {1.3, 3};
    c.frames.amplification = 20;
    PlotData d;
    d.length_unit = "ft";
    d.force_unit = "lb";
    for (double t : motions[0].times) {
      const double s = t / T, w = 2 * M_PI / T;
      d.time.push_back(t);
      d.theta.push_back(M_PI * (s - std::sin(2 * M_PI * s) / (2 * M_PI)));
      d.rate.push_back(M_PI / T * (1 - std::cos(w * t)));
      d.accel.push_back(M_PI / T * w * std::sin(w * t));
      d.moment.push_back(65.94 * d.accel.back());
    }
    for (const auto& m : motions) {
      PlotData::Scheme s{m.scheme, {}, {}, {}, {}};
      for (const Vec& u : m.displacement) s.energy.push_back(0.5 * u.dot(sc.full_stiffness() * u));
      s.tangential = s.energy;
      d.schemes.push_back(s);
    }
    for (int i = 0; i < sc.mesh().num_nodes(); ++i)  // m_i (x0 x (r_i - B)): a roll about B
      d.force_distribution.push_back(sc.full_mass().coeff(6 * i + 1, 6 * i + 1) * Vec3::UnitX().cross(sc.mesh().nodes[i] - B));
    d.eigen_times = {0, 1, 2, 3, 4};
    d.eigen_real_parts = Mat::Random(5, 4) * 0.01;  // Eigen's fixed-seed generator: repeatable
    d.eigen_frequencies_hz = Mat::Constant(5, 4, 1) + Mat::Random(5, 4) * 0.05;

    const auto files = MakePictures(c, sc, motions, d);
    const std::string sub = std::filesystem::path(file).stem().string();
    std::filesystem::create_directories(dir_ / sub);
    for (const auto& [name, bytes] : files) Write(sub + "/" + name, bytes);
    for (const char* scheme : {"shuttle", "distributed"}) {
      const std::string stem = std::string("timelapse-") + scheme;
      EXPECT_EQ(Picture(files, stem + ".png").width, 5 * 480);
      EXPECT_EQ(Picture(files, stem + "-t4.000.png").height, 640);
      EXPECT_EQ(Picture(files, std::string("frame-") + scheme + "-1.png").width, 1024);
      EXPECT_TRUE(Has(files, std::string("motion-") + scheme + ".pvd"));
    }
    for (const char* name : {"plot-maneuver.png", "plot-energy.png", "plot-modal-forces.png", "plot-force-distribution.png",
                             "plot-eigenvalues.png"})
      EXPECT_GT(Picture(files, name).width, 0) << name;
    // Per scheme: 5 instants + composite, 2 frames, the ParaView series one step every 0.1 s
    // (the default paraview_step) of the 81 outputs 0.05 s apart: 41 .vtp + the .pvd; 5 plots.
    EXPECT_EQ(files.size(), 2u * (6 + 2 + 41 + 1) + 5);
  }
}

// --- mode shapes (MakeModePictures) ---------------------------------------------------------------

TEST(sim_ModePictures, DrawingSpanIsTheBoundingBoxDiagonal) {
  // The mast's nodes span x0 = 0, y0 0..1, z0 -3..-0.2; the body (20 kg, I = diag(4, 6, 8) at
  // O) is drawn as its equivalent box, sides a_k^2 = 6 (I_1 + I_2 + I_3 - 2 I_k) / m = 3, 1.8,
  // 0.6 m^2 around O. The union: x0 +-sqrt(3)/2, y0 -sqrt(1.8)/2..1, z0 -3..sqrt(0.6)/2.
  const double dx = std::sqrt(3.0), dy = 1 + std::sqrt(1.8) / 2, dz = 3 + std::sqrt(0.6) / 2;
  // 1e-12: the box's corners come from an eigen-decomposition of a diagonal matrix (exact up to
  // a few roundings of numbers of order 1).
  EXPECT_NEAR(DrawingSpan(MastCraft()), std::sqrt(dx * dx + dy * dy + dz * dz), 1e-12);
}

TEST(sim_ModePictures, ScalingMakesTheLargestNodalTranslationTheRequestedSize) {
  const model::Spacecraft& sc = MastCraft();
  Vec shape = BendingY(sc);
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) shape[6 * i + 3] = 5.0 * i;  // rotations: not translations
  shape.tail(6) << 0.1, 0.2, 0.3, 7, 8, 9;                                     // the body's DOFs: neither
  const Vec scaled = ScaleModeShape(sc, shape, 0.3);
  double largest = 0;
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) largest = std::max(largest, scaled.segment<3>(6 * i).norm());
  // BendingY's largest translation is 1 (the tip and the arm): the factor is 0.3, exact up to
  // one rounding of each product (relative 1e-16; 1e-14 leaves room).
  EXPECT_NEAR(largest, 0.3, 1e-14);
  EXPECT_TRUE(scaled.isApprox(0.3 * shape, 1e-14));  // every DOF with the same factor
  const Vec none = Vec::Zero(sc.num_full());
  EXPECT_EQ(ScaleModeShape(sc, none, 0.3), none);  // nothing to scale: unchanged, not NaN
}

/// Mast's free-free modes (6 rigid, then flexible) as full-DOF nodal displacements.
struct MastModes {
  std::vector<Vec> shapes;
  std::vector<double> hz;
};
const MastModes& MastModeShapes() {
  static const MastModes m = [] {
    const model::Spacecraft& sc = MastCraft();
    const model::Modes modes = model::ComputeModes(sc, sc.K_elastic(), 10);
    MastModes out;
    for (int k = 0; k < modes.shapes.cols(); ++k) {
      out.shapes.push_back(sc.T() * modes.shapes.col(k));
      out.hz.push_back(modes.frequencies_hz[k]);
    }
    return out;
  }();
  return m;
}

/// Small mode pictures (240 x 320) keep the tests fast.
PicturesConfig SmallModes(int count) {
  PicturesConfig c;
  c.modes.count = count;
  c.modes.width = 240;
  c.modes.height = 320;
  return c;
}

TEST(sim_ModePictures, RigidModesAreSkippedAndFlexibleOnesNumberedAsInModesCsv) {
  const MastModes& m = MastModeShapes();
  for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(m.hz[k]), kRigidModeHz) << k;  // free-free: six rigid
  EXPECT_GT(m.hz[6], 100 * kRigidModeHz);  // the first bending mode, near 1 Hz (EI 80 N m^2 over 3 m)
  const auto files = MakeModePictures(SmallModes(3), MastCraft(), m.shapes, m.hz);
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.first);
  EXPECT_EQ(names, (std::vector<std::string>{"mode-7.png", "mode-8.png", "mode-9.png", "modes.png"}));
  EXPECT_TRUE(MakeModePictures(SmallModes(0), MastCraft(), m.shapes, m.hz).empty());
}

/// Keeps its pictures with SCOLE_TEST_KEEP=1.
using sim_ModeSide = render::test::ScratchDir;

TEST_F(sim_ModeSide, BendingModeIsDrawnOnTheSideItMovesTo) {
  // Of the flexible modes, the one moving most along y0: seen along +x0 with -z0 up, +y0 points
  // to the right on the picture (as in DeformationAppearsOnTheSideItPointsTo). Its sign is
  // arbitrary: the expected side is the side its largest y0 translation points to.
  const MastModes& m = MastModeShapes();
  const model::Spacecraft& sc = MastCraft();
  int bend = -1;
  double best = 0, side = 0;
  for (int k = 6; k < static_cast<int>(m.shapes.size()); ++k) {
    double y = 0, all = 0, uy = 0;
    for (int i = 0; i < sc.mesh().num_nodes(); ++i) {
      y += std::pow(m.shapes[k][6 * i + 1], 2);
      all += m.shapes[k].segment<3>(6 * i).squaredNorm();
      if (std::abs(m.shapes[k][6 * i + 1]) > std::abs(uy)) uy = m.shapes[k][6 * i + 1];
    }
    if (y / all > best) best = y / all, bend = k, side = uy > 0 ? 1 : -1;
  }
  ASSERT_GE(bend, 0);
  // Mostly y0 motion (0.69 here): the mast's bending in y0 turns its tip about x0, so the arm
  // (along y0 on it) swings in z0 and carries the rest. Not torsion or x0 bending (~0).
  ASSERT_GT(best, 0.5);
  for (double sign : {1.0, -1.0}) {  // the mode with either sign: the drawing follows it
    std::vector<Vec> one{sign * m.shapes[bend]};
    const auto files = MakeModePictures(SmallModes(1), sc, one, {m.hz[bend]});
    Write(sign > 0 ? "mode-plus.png" : "mode-minus.png", File(files, "mode-1.png"));
    const Image im = Picture(files, "mode-1.png");
    // How far each drawing reaches towards the side: side * x, largest over its pixels in the
    // upper half of the picture (below the label band): the mast's outer part and the arm, as
    // the mast hangs along -z0, drawn up. The body's outline (lower half; the undeformed one is
    // grey too) is left out: in this free-free mode the body turns the other way.
    auto reach = [&](auto pred) {
      double r = -1e9;
      for (int y = im.height / 10; y < im.height * 55 / 100; ++y)
        for (int x = 0; x < im.width; ++x)
          if (pred(im, x, y)) r = std::max(r, sign * side * x);
      return r;
    };
    ASSERT_GT(Find(im, IsRed).count, 100);
    ASSERT_GT(Find(im, IsGrey).count, 100);
    // The largest translation is 0.15 of the 4.2 m span, 0.62 m, some 40 px at ~70 px/m: the
    // deformed mast tip and arm reach about that far beyond the undeformed ones (centroids would
    // move less: the body turns the other way, and the mast's root with it). 15 px: well clear of the lines' width and anti-aliasing (3 px).
    EXPECT_GT(reach(IsRed) - reach(IsGrey), 15) << "sign " << sign;
  }
}

TEST(sim_ModePictures, CompositeIsAGridOfFourPerRow) {
  const MastModes& m = MastModeShapes();
  const auto files = MakeModePictures(SmallModes(12), MastCraft(), m.shapes, m.hz);
  // 10 modes computed, 6 rigid: modes 7 to 10 drawn, one full row; then the mast again with 5
  // flexible modes (7 to 10 and 7 repeated as an 11th), a second row with 3 white cells.
  const Image four = Picture(files, "modes.png");
  EXPECT_EQ(four.width, 4 * 2 * 240);  // each mode in two views side by side
  EXPECT_EQ(four.height, 320);
  std::vector<Vec> shapes = m.shapes;
  std::vector<double> hz = m.hz;
  shapes.push_back(m.shapes[6]);
  hz.push_back(m.hz[6]);
  const auto more = MakeModePictures(SmallModes(12), MastCraft(), shapes, hz);
  const Image grid = Picture(more, "modes.png");
  ASSERT_EQ(grid.width, 4 * 2 * 240);
  ASSERT_EQ(grid.height, 2 * 320);
  int k = 0;
  for (const char* name : {"mode-7.png", "mode-8.png", "mode-9.png", "mode-10.png", "mode-11.png"}) {
    const Image one = Picture(more, name);
    bool same = true;
    for (int y = 0; y < one.height; ++y)
      for (int x = 0; x < one.width; ++x) same = same && one.pixel(x, y) == grid.pixel(480 * (k % 4) + x, 320 * (k / 4) + y);
    EXPECT_TRUE(same) << name;
    ++k;
  }
  bool white = true;  // the empty cells of the second row
  for (int y = 320; y < 640; ++y)
    for (int x = 480; x < 1920; ++x) white = white && grid.pixel(x, y) == (render::test::Rgba{255, 255, 255, 255});
  EXPECT_TRUE(white);
}

TEST(sim_ModePictures, SameInputSameBytes) {
  PicturesConfig c = SmallModes(2);
  c.modes.frames = true;
  c.frames.width = 320;
  c.frames.height = 240;
  const MastModes& m = MastModeShapes();
  const auto first = MakeModePictures(c, MastCraft(), m.shapes, m.hz);
  const auto second = MakeModePictures(c, MastCraft(), m.shapes, m.hz);
  ASSERT_EQ(first.size(), 5u);  // mode-7, mode-8, modes, mode-7-3d, mode-8-3d
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].first, second[i].first);
    EXPECT_TRUE(first[i].second == second[i].second) << first[i].first;
  }
  const Image frame = Picture(first, "mode-8-3d.png");
  EXPECT_EQ(frame.width, 320);
  EXPECT_EQ(frame.height, 240);
}

TEST(sim_ModePictures, BadOptionsAndInputsAreInputErrors) {
  const MastModes& m = MastModeShapes();
  auto expect = [&](const PicturesConfig& c, const std::vector<Vec>& shapes, const std::vector<double>& hz,
                    const std::string& key) {
    try {
      MakeModePictures(c, MastCraft(), shapes, hz);
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  PicturesConfig c = SmallModes(-1);
  expect(c, m.shapes, m.hz, "output.modes.count");
  c = SmallModes(2);
  c.modes.amplification = 0;
  expect(c, m.shapes, m.hz, "output.modes.amplification");
  c.modes.amplification = 1.5;
  expect(c, m.shapes, m.hz, "output.modes.amplification");
  c = SmallModes(2);
  c.modes.up = Vec3(-3, 0, 0);
  expect(c, m.shapes, m.hz, "output.modes.up");
  c = SmallModes(2);
  c.modes.height = 4;
  expect(c, m.shapes, m.hz, "output.modes.height");
  expect(SmallModes(2), m.shapes, {1.0}, "modes.frequencies_hz");
  std::vector<Vec> short_shapes = m.shapes;
  short_shapes[7].resize(3);
  expect(SmallModes(2), short_shapes, m.hz, "modes.shapes[7]");
}

TEST_F(sim_OutputSection, ModesKeys) {
  const PicturesConfig::Modes def = Load("output: {}\n", false).pictures->modes;
  EXPECT_EQ(def.count, 12);
  EXPECT_EQ(def.amplification, 0.15);
  EXPECT_EQ(def.view, Vec3::UnitX());
  EXPECT_EQ(def.up, -Vec3::UnitZ());
  EXPECT_FALSE(def.frames);
  const PicturesConfig::Modes m =
      Load("output:\n  modes: {count: 4, amplification: 0.2, view: -y, up: z, width: 300, height: 200, frames: true}\n",
           false)
          .pictures->modes;
  EXPECT_EQ(m.count, 4);
  EXPECT_EQ(m.amplification, 0.2);
  EXPECT_EQ(m.view, Vec3(0, -1, 0));
  EXPECT_EQ(m.up, Vec3(0, 0, 1));
  EXPECT_EQ(m.width, 300);
  EXPECT_EQ(m.height, 200);
  EXPECT_TRUE(m.frames);
  const std::map<std::string, std::string> cases{
      {"output:\n  modes: {count: 101}\n", "output.modes.count"},
      {"output:\n  modes: {count: -1}\n", "output.modes.count"},
      {"output:\n  modes: {count: 2.5}\n", "output.modes.count"},
      {"output:\n  modes: {count: 40, height: 4096}\n", "output.modes.count"},  // 10 rows: too tall
      {"output:\n  modes: {amplification: 0}\n", "output.modes.amplification"},
      {"output:\n  modes: {amplification: 2}\n", "output.modes.amplification"},
      {"output:\n  modes: {view: z, up: -z}\n", "output.modes.up"},
      {"output:\n  modes: {width: 10}\n", "output.modes.width"},
      {"output:\n  modes: {frames: 1}\n", "output.modes.frames"},
      {"output:\n  modes: {colour: red}\n", "output.modes.colour"},
  };
  ExpectErrors(cases, false);
}

/// The modal job on scole-space.yaml (its output: section: ten modes): the pictures of Table 4's
/// ten flexible modes, 7 to 16. SCOLE_TEST_KEEP=1 keeps them (and the 3-D ones) to look at.
using sim_ScoleModePictures = render::test::ScratchDir;

TEST_F(sim_ScoleModePictures, ModalJobDrawsTheTenFlexibleModes) {
  Scenario s = LoadScenario(render::test::SourcePath("data/configs/scole-space.yaml"));
  ASSERT_TRUE(s.pictures);
  EXPECT_EQ(s.pictures->modes.count, 10);
  s.pictures->modes.frames = true;
  const ModalJobResult r = RunModalJob(s);
  for (const auto& [name, bytes] : r.files) Write(name, bytes);
  ASSERT_EQ(r.files.size(), 10u + 1 + 10);
  EXPECT_EQ(r.files.front().first, "mode-7.png");
  EXPECT_EQ(r.files[9].first, "mode-16.png");
  const Image all = Picture(r.files, "modes.png");
  EXPECT_EQ(all.width, 4 * 2 * 480);  // each mode in two views side by side
  EXPECT_EQ(all.height, 3 * 640);
  EXPECT_EQ(Picture(r.files, "mode-16.png").width, 2 * 480);
  EXPECT_EQ(Picture(r.files, "mode-16-3d.png").width, 1024);
}
}  // namespace
}  // namespace scole::sim

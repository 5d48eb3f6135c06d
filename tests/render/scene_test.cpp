// render::Scene and its helpers: camera matrices, projection to pixels, bounding box, camera
// fitting, validation, the rigid/deformed drawing helper. Pure geometry, no GL.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scole/core/error.hpp"
#include "scole/render/scene.hpp"

namespace scole::render {
namespace {

// Matrices are built from unit vectors and a few products: 1e-12 is rounding, not physics.
constexpr double kTol = 1e-12;

TEST(render_Scene, ViewMatrixIsARigidMotionPuttingTheTargetOnTheAxis) {
  const Camera c = Camera::Perspective({3, -4, 2}, {1, 1, 0}, Vec3::UnitZ(), 40);
  const Eigen::Matrix4d V = ViewMatrix(c);
  const Mat3 R = V.block<3, 3>(0, 0);
  EXPECT_NEAR((R * R.transpose() - Mat3::Identity()).norm(), 0, kTol);
  EXPECT_NEAR(R.determinant(), 1, kTol);
  const Eigen::Vector4d eye = V * Vec3(3, -4, 2).homogeneous();
  EXPECT_NEAR(eye.head<3>().norm(), 0, kTol);  // the eye at the eye-space origin
  const Eigen::Vector4d t = V * Vec3(1, 1, 0).homogeneous();
  EXPECT_NEAR(t.x(), 0, kTol);
  EXPECT_NEAR(t.y(), 0, kTol);
  EXPECT_LT(t.z(), 0);  // in front: down -z
  // World up projects to eye-space +y (positive dot product).
  EXPECT_GT((R * Vec3::UnitZ()).y(), 0);
}

TEST(render_Scene, OrthographicProjectionMapsTheViewToThePixelGrid) {
  // Looking down -z with y up: world x to the right, world y up the image.
  const Camera c = Camera::Orthographic(-Vec3::UnitZ(), Vec3::UnitY(), {0, 0, 0}, 2);
  const int w = 200, h = 100;  // aspect 2: half-width 4
  Eigen::Vector2d p = ProjectToPixel(c, w, h, {0, 0, 5});
  EXPECT_NEAR(p.x(), 100, kTol);
  EXPECT_NEAR(p.y(), 50, kTol);
  p = ProjectToPixel(c, w, h, {-4, 2, -3});  // top-left corner
  EXPECT_NEAR(p.x(), 0, kTol);
  EXPECT_NEAR(p.y(), 0, kTol);
  p = ProjectToPixel(c, w, h, {4, -2, 0});  // bottom-right corner
  EXPECT_NEAR(p.x(), 200, kTol);
  EXPECT_NEAR(p.y(), 100, kTol);
}

TEST(render_Scene, PerspectiveProjectionFollowsTheFieldOfView) {
  // Eye 10 in front of the target, 90 deg vertical field of view: a point 10 above the target
  // is at the top edge; one further away at the same height lands lower, nearer the centre.
  const Camera c = Camera::Perspective({0, -10, 0}, {0, 0, 0}, Vec3::UnitZ(), 90);
  EXPECT_NEAR(ProjectToPixel(c, 100, 100, {0, 0, 10}).y(), 0, 1e-9);
  EXPECT_NEAR(ProjectToPixel(c, 100, 100, {0, 10, 10}).y(), 25, 1e-9);  // tan = 1/2
  EXPECT_NEAR(ProjectToPixel(c, 100, 100, {5, 0, 0}).x(), 75, 1e-9);
}

TEST(render_Scene, BoundsCoverEveryItemWithItsSize) {
  Scene s;
  EXPECT_TRUE(Bounds(s).empty());
  s.tubes.push_back({{0, 0, 0}, {1, 0, 0}, 0.5, {}});
  s.solids.push_back({Solid::Shape::kSphere, {0, 3, 0}, 0.25, {}});
  s.polylines.push_back({{{0, 0, -2}}, {}, 1, false, 8});
  const BoundingBox b = Bounds(s);
  EXPECT_EQ(b.min, Vec3(-0.5, -0.5, -2));
  EXPECT_EQ(b.max, Vec3(1.5, 3.25, 0.5));
}

TEST(render_Scene, FitCameraMakesTheBoxJustFitWithTheMargin) {
  for (const Camera& c0 : {Camera::Orthographic({1, 2, -1}, Vec3::UnitZ(), Vec3::Zero(), 1),
                           Camera::Perspective({20, -30, 10}, Vec3::Zero(), Vec3::UnitZ(), 35)}) {
    Scene s;
    s.camera = c0;
    s.image.width = 400;
    s.image.height = 300;
    s.tubes.push_back({{-1, -2, 0}, {3, 1, 4}, 0.2, {}});
    s.solids.push_back({Solid::Shape::kCube, {2, -1, -3}, 0.5, {}});
    const double margin = 0.1;
    FitCamera(s, margin);
    const BoundingBox b = Bounds(s);
    double worst = 0;  // largest |NDC| coordinate of a box corner
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? b.max.x() : b.min.x(), (k & 2) ? b.max.y() : b.min.y(),
                        (k & 4) ? b.max.z() : b.min.z());
      const Eigen::Vector2d p = ProjectToPixel(s.camera, 400, 300, corner);
      worst = std::max({worst, std::abs(p.x() / 200 - 1), std::abs(p.y() / 150 - 1)});
    }
    EXPECT_NEAR(worst, 1 - margin, 1e-9);  // tight: one corner touches the margin
    EXPECT_NEAR((s.camera.ViewDirection() - c0.ViewDirection()).norm(), 0, 1e-12);  // direction kept
  }
}

TEST(render_Scene, FitCameraOnAnEmptySceneIsAnInputError) {
  Scene s;
  EXPECT_THROW(FitCamera(s), InputError);
}

TEST(render_Scene, ValidateNamesTheBadItem) {
  auto message = [](const Scene& s) {
    try {
      s.Validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Scene s;
  EXPECT_EQ(message(s), "no error");
  s.polylines.push_back({{{0, 0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0, 0}}, {}, 1, false, 8});
  EXPECT_NE(message(s).find("scene.polylines[0].points"), std::string::npos) << message(s);
  s.polylines.clear();
  s.tubes.push_back({{0, 0, 0}, {1, 0, 0}, -1, {}});
  EXPECT_NE(message(s).find("scene.tubes[0].radius"), std::string::npos) << message(s);
  s.tubes.clear();
  s.camera = Camera::Orthographic(Vec3::UnitZ(), Vec3::UnitZ(), Vec3::Zero(), 1);
  EXPECT_NE(message(s).find("scene.camera.up"), std::string::npos) << message(s);
  s.camera = Camera();
  s.image.supersampling = 9;
  EXPECT_NE(message(s).find("image.supersampling"), std::string::npos) << message(s);
  s.image.supersampling = 4;
  s.image.width = 5000;  // 20000 px supersampled: beyond llvmpipe's 16384
  EXPECT_NE(message(s).find("too large"), std::string::npos) << message(s);
  s.image.width = 100;
  s.meshes.push_back({{{0, 0, 0}}, {}, {0, 0, 0}, {}});
  EXPECT_NE(message(s).find("scene.meshes[0].normals"), std::string::npos) << message(s);
}

TEST(render_Scene, DeformedShapeIsNodesPlusAmplifiedDisplacements) {
  const std::vector<Vec3> nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<Vec3> u = {{0, 0, 0}, {0, 0.1, 0}, {0, 0.3, 0.1}};
  const DeformedShape d = MakeDeformedShape(nodes, u, {{0, 1, 2}, {2, 0}}, 10);
  ASSERT_EQ(d.rigid.size(), 2u);
  ASSERT_EQ(d.deformed.size(), 2u);
  EXPECT_TRUE(d.rigid[0].dashed);
  EXPECT_FALSE(d.deformed[0].dashed);
  EXPECT_EQ(d.rigid[0].points[2], Vec3(2, 0, 0));
  EXPECT_NEAR((d.deformed[0].points[2] - Vec3(2, 3, 1)).norm(), 0, 1e-15);
  EXPECT_EQ(d.deformed[1].points[0], d.deformed[0].points[2]);  // shared node, same point
  const DeformedShape zero = MakeDeformedShape(nodes, u, {{0, 1, 2}}, 0);
  EXPECT_EQ(zero.rigid[0].points, zero.deformed[0].points);
  EXPECT_THROW(MakeDeformedShape(nodes, {{0, 0, 0}}, {{0, 1}}, 1), InputError);  // counts differ
  EXPECT_THROW(MakeDeformedShape(nodes, u, {{0, 3}}, 1), InputError);           // bad index
}

TEST(render_Scene, TransformedRotatesNormalsAndMovesVertices) {
  TriangleMesh m{{{1, 0, 0}}, {{1, 0, 0}}, {}, {}};
  const Mat3 R = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  const TriangleMesh t = Transformed(m, R, {0, 0, 5});
  EXPECT_NEAR((t.vertices[0] - Vec3(0, 1, 5)).norm(), 0, kTol);
  EXPECT_NEAR((t.normals[0] - Vec3(0, 1, 0)).norm(), 0, kTol);
}

}  // namespace
}  // namespace scole::render

// render::LoadMesh (assimp): the shipped shuttle plate, OBJ / STL / glTF, and broken files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>

#include "render_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/render/mesh_file.hpp"

namespace scole::render {
namespace {

using render_MeshFiles = test::ScratchDir;

// Closed-surface integrals over the triangles: area, and volume by the divergence theorem
// (positive only when every triangle winds counter-clockwise seen from outside).
std::pair<double, double> AreaAndVolume(const TriangleMesh& m) {
  double area = 0, volume = 0;
  for (int t = 0; t < m.num_triangles(); ++t) {
    const Vec3& a = m.vertices[m.indices[3 * t]];
    const Vec3& b = m.vertices[m.indices[3 * t + 1]];
    const Vec3& c = m.vertices[m.indices[3 * t + 2]];
    area += 0.5 * (b - a).cross(c - a).norm();
    volume += a.dot(b.cross(c)) / 6;
  }
  return {area, volume};
}

std::string Base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

TEST(render_MeshFile, ShuttlePlateIsTheTrapezoidOfTheGeometrySpec) {
  const TriangleMesh m = LoadMesh(test::SourcePath("data/models/shuttle-plate.obj"));
  // 6 flat faces of 4 corners each (a corner is shared by 3 faces with different normals).
  EXPECT_EQ(m.vertices.size(), 24u);
  EXPECT_EQ(m.normals.size(), 24u);
  EXPECT_EQ(m.num_triangles(), 12);
  BoundingBox box;
  for (const Vec3& v : m.vertices) box.Extend(v);
  // Numbers of docs/scole-geometry.md; the OBJ stores 6 decimals.
  EXPECT_NEAR(box.min.x(), -2.6708, 1e-6);
  EXPECT_NEAR(box.max.x(), 3.2992, 1e-6);
  EXPECT_NEAR(box.max.y(), 1.93, 1e-6);
  EXPECT_NEAR(box.min.y(), -1.93, 1e-6);
  EXPECT_NEAR(box.max.z() - box.min.z(), 0.62 / 12, 1e-5);
  EXPECT_NEAR(box.max.z() + box.min.z(), 0, 1e-6);  // centred on the plate's mid-plane
  for (const Vec3& n : m.normals) EXPECT_NEAR(n.norm(), 1, 1e-6);
  // Trapezoid area (5.97 ft long, 3.86 and 2.01 ft wide) times the thickness (as stored, 6
  // decimals); assimp's floats (7 digits) limit the agreement.
  const double planform = 5.97 * (3.86 + 2.01) / 2, t = box.max.z() - box.min.z();
  const auto [area, volume] = AreaAndVolume(m);
  EXPECT_NEAR(volume, planform * t, 1e-6);
  const double side = std::hypot(5.97, (3.86 - 2.01) / 2);
  EXPECT_NEAR(area, 2 * planform + (3.86 + 2.01 + 2 * side) * t, 1e-4);
  // Centroid of the planform at the origin (the centre of mass): first moment about y0 = 0.
  double moment = 0;
  for (int k = 0; k < m.num_triangles(); ++k) {
    const Vec3& a = m.vertices[m.indices[3 * k]];
    const Vec3& b = m.vertices[m.indices[3 * k + 1]];
    const Vec3& c = m.vertices[m.indices[3 * k + 2]];
    const Vec3 n = (b - a).cross(c - a);
    if (n.z() > 0) moment += 0.5 * n.z() * (a.x() + b.x() + c.x()) / 3;  // the top face
  }
  // The trapezoid's centroid is 2.6714 ft from the rear, the paper's centre of mass 2.6708 ft:
  // the planform is a guess fitted to about 3 digits.
  EXPECT_NEAR(moment / planform, 0.0006, 1e-4);
}

TEST_F(render_MeshFiles, ObjWithoutNormalsGetsFlatNormals) {
  const std::string path = Write("quad.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const TriangleMesh m = LoadMesh(path);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.num_triangles(), 2);
  for (const Vec3& n : m.normals) EXPECT_NEAR((n - Vec3::UnitZ()).norm(), 0, 1e-6);
}

TEST_F(render_MeshFiles, AsciiStl) {
  const std::string path = Write("tri.stl",
                                 "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                                 "   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n");
  const TriangleMesh m = LoadMesh(path);
  EXPECT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.num_triangles(), 1);
}

TEST_F(render_MeshFiles, GltfWithANodeTranslation) {
  // One triangle in an embedded buffer; the node lifts it by 2 in z (transforms are applied).
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string buffer(sizeof xyz, '\0');
  std::memcpy(buffer.data(), xyz, sizeof xyz);
  const std::string gltf =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
      R"("nodes":[{"mesh":0,"translation":[0,0,2]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
      R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" + Base64(buffer) + R"("}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
  const TriangleMesh m = LoadMesh(Write("tri.gltf", gltf));
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.num_triangles(), 1);
  for (const Vec3& v : m.vertices) EXPECT_DOUBLE_EQ(v.z(), 2);
}

TEST_F(render_MeshFiles, MissingAndBrokenFilesAreInputErrorsNamingTheFile) {
  auto expect_error = [](const std::string& path) {
    try {
      LoadMesh(path);
      ADD_FAILURE() << path << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("mesh"), std::string::npos) << e.what();
    }
  };
  expect_error(Path("missing.obj"));
  // A binary STL header that promises 1000 triangles and holds none.
  std::string stl(80, ' ');
  stl += std::string("\xe8\x03\x00\x00", 4);
  expect_error(Write("truncated.stl", stl));
  expect_error(Write("garbage.obj", "this is not a mesh\n"));
  expect_error(Write("unknown.xyz", "1 2 3\n"));
}

// Issue 15, class 5: a mesh is read through scole::ReadInputFile (an assimp IOSystem): a FIFO
// (which blocked) and a device are refused with the reason, and so is an OBJ whose .mtl is one.
TEST_F(render_MeshFiles, SpecialFilesAreRefused) {
  auto error_of = [](const std::string& path) -> std::string {
    try {
      LoadMesh(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string fifo = Path("fifo.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_of(fifo).find("cannot load the mesh: " + fifo + ": not a regular file (got 'a FIFO"), std::string::npos)
      << error_of(fifo);
  const std::string mtl = Path("m.mtl");
  ASSERT_EQ(::mkfifo(mtl.c_str(), 0600), 0);
  const std::string obj = Write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(error_of(obj).find(mtl + ": not a regular file"), std::string::npos) << error_of(obj);
  EXPECT_NE(error_of("/dev/zero").find("/dev/zero: not a regular file"), std::string::npos) << error_of("/dev/zero");
}

}  // namespace
}  // namespace scole::render

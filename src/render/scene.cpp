#include "scole/render/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "scole/core/error.hpp"

namespace scole::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool Finite(const Vec3& v) { return v.allFinite(); }

[[noreturn]] void Bad(const std::string& key, const std::string& message,
                      const std::string& value = {}, const std::string& allowed = {}) {
  throw InputError({}, key, message, value, allowed);
}

std::string Item(const char* list, std::size_t i, const char* field) {
  return std::string("scene.") + list + "[" + std::to_string(i) + "]" + (*field ? "." : "") + field;
}

void CheckColor(const Color& c, const std::string& key) {
  for (float v : {c.r, c.g, c.b, c.a})
    if (!(v >= 0 && v <= 1)) Bad(key + ".color", "colour channel out of range", std::to_string(v), "0 to 1");
}

// Orthonormal camera basis: s (image right), u (image up), f (into the scene).
struct Basis {
  Vec3 s, u, f;
};
Basis CameraBasis(const Camera& c) {
  Basis b;
  b.f = c.ViewDirection();
  b.s = b.f.cross(c.up).normalized();
  b.u = b.s.cross(b.f);
  return b;
}

}  // namespace

Camera Camera::Orthographic(const Vec3& direction, const Vec3& up, const Vec3& target,
                            double half_height) {
  Camera c;
  c.projection = Projection::kOrthographic;
  c.direction = direction;
  c.up = up;
  c.target = target;
  c.half_height = half_height;
  return c;
}

Camera Camera::Perspective(const Vec3& eye, const Vec3& target, const Vec3& up, double fov_y) {
  Camera c;
  c.projection = Projection::kPerspective;
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.fov_y = fov_y;
  return c;
}

Vec3 Camera::ViewDirection() const {
  return (projection == Projection::kOrthographic ? direction : Vec3(target - eye)).normalized();
}

void ImageOptions::Validate() const {
  if (width < 1 || width > 8192) Bad("image.width", "out of range", std::to_string(width), "1 to 8192");
  if (height < 1 || height > 8192) Bad("image.height", "out of range", std::to_string(height), "1 to 8192");
  if (supersampling < 1 || supersampling > 8)
    Bad("image.supersampling", "out of range", std::to_string(supersampling), "1 to 8");
  if (std::max(width, height) * supersampling > 16384)  // llvmpipe's largest buffer
    Bad("image.supersampling", "image size x supersampling too large",
        std::to_string(std::max(width, height) * supersampling) + " px", "at most 16384 px");
  CheckColor(background, "image.background");
}

namespace {

void CheckCamera(const Camera& c) {
  if (!Finite(c.target) || !Finite(c.up) || !Finite(c.direction) || !Finite(c.eye))
    Bad("scene.camera", "non-finite camera vector");
  const Vec3 f = c.projection == Camera::Projection::kOrthographic ? c.direction : Vec3(c.target - c.eye);
  if (f.norm() == 0) Bad("scene.camera", "no view direction (direction zero, or eye at the target)");
  if (f.normalized().cross(c.up).norm() < 1e-9)
    Bad("scene.camera.up", "up vector zero or parallel to the view direction");
  if (c.projection == Camera::Projection::kOrthographic && !(c.half_height > 0 && std::isfinite(c.half_height)))
    Bad("scene.camera.half_height", "must be positive", std::to_string(c.half_height));
  if (c.projection == Camera::Projection::kPerspective && !(c.fov_y > 0 && c.fov_y < 180))
    Bad("scene.camera.fov_y", "out of range", std::to_string(c.fov_y), "0 < fov_y < 180 [deg]");
}

void CheckMesh(const TriangleMesh& m, std::size_t i) {
  if (m.normals.size() != m.vertices.size())
    Bad(Item("meshes", i, "normals"), "one normal per vertex needed",
        std::to_string(m.normals.size()) + " normals, " + std::to_string(m.vertices.size()) + " vertices");
  if (m.indices.size() % 3 != 0) Bad(Item("meshes", i, "indices"), "not a multiple of 3");
  for (int k : m.indices)
    if (k < 0 || k >= static_cast<int>(m.vertices.size()))
      Bad(Item("meshes", i, "indices"), "vertex index out of range", std::to_string(k));
  for (std::size_t k = 0; k < m.vertices.size(); ++k)
    if (!Finite(m.vertices[k]) || !Finite(m.normals[k]))
      Bad(Item("meshes", i, "vertices"), "non-finite vertex or normal", std::to_string(k));
  CheckColor(m.color, Item("meshes", i, ""));
}

void CheckTube(const Tube& t, std::size_t i) {
  if (!Finite(t.a) || !Finite(t.b)) Bad(Item("tubes", i, "a"), "non-finite end point");
  if (!(t.radius > 0 && std::isfinite(t.radius))) Bad(Item("tubes", i, "radius"), "must be positive", std::to_string(t.radius));
  CheckColor(t.color, Item("tubes", i, ""));
}

void CheckSolid(const Solid& s, std::size_t i) {
  if (!Finite(s.center)) Bad(Item("solids", i, "center"), "non-finite");
  if (!(s.size > 0 && std::isfinite(s.size))) Bad(Item("solids", i, "size"), "must be positive", std::to_string(s.size));
  CheckColor(s.color, Item("solids", i, ""));
}

// GL limits at the supersampled size: line width <= 255 px, stipple factor <= 256 px.
void CheckPolyline(const Polyline& p, std::size_t i, int k) {
  for (const Vec3& x : p.points)
    if (!Finite(x)) Bad(Item("polylines", i, "points"), "non-finite point");
  if (!(p.width > 0 && p.width * k <= 255))
    Bad(Item("polylines", i, "width"), "out of range", std::to_string(p.width),
        "0 < width <= " + std::to_string(255 / k) + " [px] at supersampling " + std::to_string(k));
  if (p.dashed && !(p.dash * k >= 1 && p.dash * k <= 256))
    Bad(Item("polylines", i, "dash"), "out of range", std::to_string(p.dash),
        "1 to " + std::to_string(256 / k) + " [px] at supersampling " + std::to_string(k));
  CheckColor(p.color, Item("polylines", i, ""));
}

void CheckLabel(const Label& l, std::size_t i) {
  if (!std::isfinite(l.x) || !std::isfinite(l.y)) Bad(Item("labels", i, "x"), "non-finite position");
  if (!(l.size >= 1 && l.size <= 512)) Bad(Item("labels", i, "size"), "out of range", std::to_string(l.size), "1 to 512 [px]");
  CheckColor(l.color, Item("labels", i, ""));
}

}  // namespace

void Scene::Validate() const {
  image.Validate();
  CheckCamera(camera);
  for (std::size_t i = 0; i < meshes.size(); ++i) CheckMesh(meshes[i], i);
  for (std::size_t i = 0; i < tubes.size(); ++i) CheckTube(tubes[i], i);
  for (std::size_t i = 0; i < solids.size(); ++i) CheckSolid(solids[i], i);
  for (std::size_t i = 0; i < polylines.size(); ++i) CheckPolyline(polylines[i], i, image.supersampling);
  for (std::size_t i = 0; i < labels.size(); ++i) CheckLabel(labels[i], i);
}

BoundingBox Bounds(const Scene& scene) {
  BoundingBox box;
  for (const TriangleMesh& m : scene.meshes)
    for (const Vec3& v : m.vertices) box.Extend(v);
  for (const Polyline& p : scene.polylines)
    for (const Vec3& v : p.points) box.Extend(v);
  for (const Tube& t : scene.tubes) {
    const Vec3 r = Vec3::Constant(t.radius);
    for (const Vec3& e : {t.a, t.b}) {
      box.Extend(e - r);
      box.Extend(e + r);
    }
  }
  for (const Solid& s : scene.solids) {
    const double h = s.shape == Solid::Shape::kCube ? s.size * std::sqrt(3.0) : s.size;
    box.Extend(s.center - Vec3::Constant(h));
    box.Extend(s.center + Vec3::Constant(h));
  }
  return box;
}

void FitCamera(Scene& scene, double margin) {
  if (!(margin >= 0 && margin < 1)) Bad("margin", "out of range", std::to_string(margin), "0 <= margin < 1");
  const BoundingBox box = Bounds(scene);
  if (box.empty()) Bad("scene", "nothing to fit the camera to (empty scene)");
  Camera& c = scene.camera;
  const Basis b = CameraBasis(c);
  const Vec3 center = box.center();
  const double aspect = double(scene.image.width) / scene.image.height;
  const double keep = 1 - margin;
  if (c.projection == Camera::Projection::kOrthographic) {
    double hx = 0, hy = 0;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(),
                        (k & 4) ? box.max.z() : box.min.z());
      hx = std::max(hx, std::abs((corner - center).dot(b.s)));
      hy = std::max(hy, std::abs((corner - center).dot(b.u)));
    }
    const double h = std::max(hy, hx / aspect) / keep;
    c.target = center;
    c.half_height = h > 0 ? h : 1;
    return;
  }
  const double ty = std::tan(0.5 * c.fov_y * kPi / 180) * keep, tx = ty * aspect;
  double distance = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 o = Vec3((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(),
                        (k & 4) ? box.max.z() : box.min.z()) - center;
    const double z = o.dot(b.f);
    distance = std::max({distance, std::abs(o.dot(b.u)) / ty - z, std::abs(o.dot(b.s)) / tx - z,
                         1.01 * -z});
  }
  if (distance <= 0) distance = 1;
  c.target = center;
  c.eye = center - distance * b.f;
}

Eigen::Matrix4d ViewMatrix(const Camera& camera) {
  const Basis b = CameraBasis(camera);
  const Vec3 eye = camera.projection == Camera::Projection::kPerspective ? camera.eye : camera.target;
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = b.s.transpose();
  V.block<1, 3>(1, 0) = b.u.transpose();
  V.block<1, 3>(2, 0) = -b.f.transpose();
  V.block<3, 1>(0, 3) = -V.block<3, 3>(0, 0) * eye;
  return V;
}

Eigen::Matrix4d ProjectionMatrix(const Camera& camera, double aspect, double near, double far) {
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  if (camera.projection == Camera::Projection::kOrthographic) {  // glOrtho
    const double t = camera.half_height, r = t * aspect;
    P(0, 0) = 1 / r;
    P(1, 1) = 1 / t;
    P(2, 2) = -2 / (far - near);
    P(2, 3) = -(far + near) / (far - near);
    P(3, 3) = 1;
  } else {  // gluPerspective
    const double f = 1 / std::tan(0.5 * camera.fov_y * kPi / 180);
    P(0, 0) = f / aspect;
    P(1, 1) = f;
    P(2, 2) = (far + near) / (near - far);
    P(2, 3) = 2 * far * near / (near - far);
    P(3, 2) = -1;
  }
  return P;
}

Eigen::Vector2d ProjectToPixel(const Camera& camera, int width, int height, const Vec3& p) {
  const Eigen::Vector4d clip = ProjectionMatrix(camera, double(width) / height, 1, 2) *
                               ViewMatrix(camera) * p.homogeneous();
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {0.5 * (x + 1) * width, 0.5 * (1 - y) * height};
}

DeformedShape MakeDeformedShape(const std::vector<Vec3>& nodes,
                                const std::vector<Vec3>& displacements,
                                const std::vector<std::vector<int>>& members, double amplification,
                                Color deformed_color, double width) {
  if (displacements.size() != nodes.size())
    Bad("displacements", "one displacement per node needed", std::to_string(displacements.size()),
        std::to_string(nodes.size()));
  if (!std::isfinite(amplification)) Bad("amplification", "non-finite");
  DeformedShape out;
  for (std::size_t m = 0; m < members.size(); ++m) {
    Polyline rigid{{}, {0.45f, 0.45f, 0.45f, 1}, width, true, 8};
    Polyline deformed{{}, deformed_color, width, false, 8};
    for (int n : members[m]) {
      if (n < 0 || n >= static_cast<int>(nodes.size()))
        Bad("members[" + std::to_string(m) + "]", "node index out of range", std::to_string(n));
      rigid.points.push_back(nodes[n]);
      deformed.points.push_back(nodes[n] + amplification * displacements[n]);
    }
    out.rigid.push_back(std::move(rigid));
    out.deformed.push_back(std::move(deformed));
  }
  return out;
}

TriangleMesh Transformed(const TriangleMesh& mesh, const Mat3& R, const Vec3& t) {
  TriangleMesh out = mesh;
  for (Vec3& v : out.vertices) v = R * v + t;
  for (Vec3& n : out.normals) n = R * n;
  return out;
}

void Append(TriangleMesh& to, const TriangleMesh& m) {
  const int base = static_cast<int>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), m.vertices.begin(), m.vertices.end());
  to.normals.insert(to.normals.end(), m.normals.begin(), m.normals.end());
  for (int i : m.indices) to.indices.push_back(base + i);
}

TriangleMesh BoxMesh(const Vec3& center, const Mat3& axes, const Vec3& half) {
  TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const int base = static_cast<int>(m.vertices.size());
      const double ca[4] = {-1, 1, 1, -1}, cb[4] = {-1, -1, 1, 1};
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      for (int k = 0; k < 4; ++k) {
        Vec3 c;
        c[axis] = sign;
        c[a] = ca[k];
        c[b] = cb[k];
        m.vertices.push_back(center + axes * half.cwiseProduct(c));
        m.normals.push_back(axes * n);
      }
      // e_a x e_b = e_axis: the corners above turn counter-clockwise about +axis.
      const std::array<int, 6> ccw{0, 1, 2, 0, 2, 3}, cw{0, 2, 1, 0, 3, 2};
      for (int k : sign > 0 ? ccw : cw) m.indices.push_back(base + k);
    }
  return m;
}

std::vector<std::array<Vec3, 2>> FeatureEdges(const TriangleMesh& m) {
  std::map<std::array<double, 3>, int> id;
  auto key = [&](const Vec3& p) { return id.emplace(std::array{p.x(), p.y(), p.z()}, int(id.size())).first->second; };
  std::map<std::pair<int, int>, std::vector<Vec3>> normals;  // face normals around each edge
  std::map<std::pair<int, int>, std::array<Vec3, 2>> ends;
  for (int t = 0; t < m.num_triangles(); ++t) {
    const std::array<Vec3, 3> p{m.vertices[m.indices[3 * t]], m.vertices[m.indices[3 * t + 1]],
                                m.vertices[m.indices[3 * t + 2]]};
    const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (n.norm() == 0) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3 &a = p[k], &b = p[(k + 1) % 3];
      const int ia = key(a), ib = key(b);
      const std::pair e{std::min(ia, ib), std::max(ia, ib)};
      normals[e].push_back(n.normalized());
      ends[e] = {a, b};
    }
  }
  const double cos_crease = std::cos(20 * 3.14159265358979323846 / 180);
  std::vector<std::array<Vec3, 2>> out;
  for (const auto& [e, n] : normals)
    if (n.size() != 2 || n[0].dot(n[1]) < cos_crease) out.push_back(ends[e]);
  return out;
}

}  // namespace scole::render

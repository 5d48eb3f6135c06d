// The only file that knows the GL context: OSMesa (Mesa's off-screen software GL, llvmpipe),
// legacy fixed-function OpenGL. The scene is drawn at supersampling x the image size into a
// client buffer (bottom row first), box-filtered down and flipped to top-down rows, and the
// labels are rasterised on top with FreeType (text.cpp).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "text.hpp"
#include "scole/core/error.hpp"
#include "scole/render/renderer.hpp"

namespace scole::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kTubeSides = 20;
constexpr int kSphereRings = 12, kSphereSegments = 24;

// Unit shapes drawn with a per-item model matrix: vertex and normal arrays (xyz each).
struct UnitShape {
  std::vector<GLfloat> vertices, normals;
  GLenum mode = GL_TRIANGLES;

  void Add(const Vec3& v, const Vec3& n) {
    for (int k = 0; k < 3; ++k) {
      vertices.push_back(static_cast<GLfloat>(v[k]));
      normals.push_back(static_cast<GLfloat>(n[k]));
    }
  }
  void Draw() const {
    glVertexPointer(3, GL_FLOAT, 0, vertices.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size() / 3));
  }
};

// Cylinder of radius 1 from z = 0 to z = 1 with both end caps, as triangles.
UnitShape MakeCylinder() {
  UnitShape s;
  for (int i = 0; i < kTubeSides; ++i) {
    const double a0 = 2 * kPi * i / kTubeSides, a1 = 2 * kPi * (i + 1) / kTubeSides;
    const Vec3 n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
    const Vec3 ez = Vec3::UnitZ();
    s.Add(n0, n0), s.Add(n1, n1), s.Add(n1 + ez, n1);  // side
    s.Add(n0, n0), s.Add(n1 + ez, n1), s.Add(n0 + ez, n0);
    s.Add(Vec3::Zero(), -ez), s.Add(n1, -ez), s.Add(n0, -ez);  // bottom cap
    s.Add(ez, ez), s.Add(n0 + ez, ez), s.Add(n1 + ez, ez);     // top cap
  }
  return s;
}

// Sphere of radius 1 (latitude-longitude triangles).
UnitShape MakeSphere() {
  UnitShape s;
  auto p = [](int ring, int seg) {
    const double th = kPi * ring / kSphereRings, ph = 2 * kPi * seg / kSphereSegments;
    return Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  };
  for (int r = 0; r < kSphereRings; ++r)
    for (int q = 0; q < kSphereSegments; ++q) {
      const Vec3 a = p(r, q), b = p(r + 1, q), c = p(r + 1, q + 1), d = p(r, q + 1);
      s.Add(a, a), s.Add(b, b), s.Add(c, c);
      s.Add(a, a), s.Add(c, c), s.Add(d, d);
    }
  return s;
}

// Cube [-1, 1]^3 with flat faces.
UnitShape MakeCube() {
  UnitShape s;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      const Vec3 n = sign * Vec3::Unit(axis);
      const Vec3 u = Vec3::Unit((axis + 1) % 3), v = sign * Vec3::Unit((axis + 2) % 3);
      const Vec3 c[4] = {n - u - v, n + u - v, n + u + v, n - u + v};
      s.Add(c[0], n), s.Add(c[1], n), s.Add(c[2], n);
      s.Add(c[0], n), s.Add(c[2], n), s.Add(c[3], n);
    }
  return s;
}

const char* GlErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
  }
}

void SetColor(const Color& c) { glColor4f(c.r, c.g, c.b, c.a); }

// Column-major 4x4 model matrix mapping a unit shape: columns x, y, z axes and the origin.
void MultModel(const Vec3& ex, const Vec3& ey, const Vec3& ez, const Vec3& origin) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.block<3, 1>(0, 0) = ex;
  M.block<3, 1>(0, 1) = ey;
  M.block<3, 1>(0, 2) = ez;
  M.block<3, 1>(0, 3) = origin;
  glMultMatrixd(M.data());
}

}  // namespace

// Threads: each Renderer owns its context and buffer, made current in the calling thread (Mesa
// keeps the current context per thread), so Renderers in different threads draw at the same
// time; the sweep's cases with pictures do (tests/render/renderer_test.cpp, "Threads": the
// same bytes drawn in two threads at once as alone). PLplot, with its global state, takes
// turns instead (plot.cpp).
struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // supersampled RGBA, bottom row first
  int buffer_width = 0, buffer_height = 0;
  UnitShape cylinder = MakeCylinder(), sphere = MakeSphere(), cube = MakeCube();
  std::optional<TextRasterizer> text;

  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
  void MakeCurrent(int w, int h);
  void Draw(const Scene& scene, int k);
  void DrawLit(const Scene& scene);  // meshes, tubes, solids
  Image Downsample(int width, int height, int k) const;
};

void Renderer::Impl::MakeCurrent(int w, int h) {
  if (!context) {
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context) throw NumericalError("OSMesa: cannot create an off-screen GL context", "OSMesa");
  }
  if (w != buffer_width || h != buffer_height) {
    buffer.assign(std::size_t(4) * w * h, 0);
    buffer_width = w;
    buffer_height = h;
  }
  // Made current on every render: another Renderer in this thread may have been current.
  if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, w, h))
    throw NumericalError("OSMesa: cannot bind a " + std::to_string(w) + " x " + std::to_string(h) +
                             " buffer (image size x supersampling)", "OSMesa");
}

namespace {

// The projection, with clip depths from the scene's bounding sphere along the view direction.
void SetProjection(const Scene& scene) {
  const Camera& cam = scene.camera;
  const ImageOptions& img = scene.image;
  const BoundingBox box = Bounds(scene);
  const Vec3 f = cam.ViewDirection();
  const Vec3 eye = cam.projection == Camera::Projection::kPerspective ? cam.eye : cam.target;
  double near = 0.1, far = 10;
  if (!box.empty()) {
    const double r = 0.5 * box.size().norm() * 1.01 + 1e-9 * (1 + box.max.cwiseAbs().maxCoeff());
    const double d = (box.center() - eye).dot(f);
    near = d - r;
    far = d + r;
    if (cam.projection == Camera::Projection::kPerspective) {
      far = std::max(far, 1e-6);
      near = std::max(near, 1e-4 * far);
    }
  }
  const double aspect = double(img.width) / img.height;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(ProjectionMatrix(cam, aspect, near, far).data());
}

// Fixed lights and materials, the light in eye space: from the viewer's upper left.
void SetLighting() {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat light_dir[4] = {-0.35f, 0.5f, 1.0f, 0.0f};
  const GLfloat diffuse[4] = {0.75f, 0.75f, 0.75f, 1}, specular[4] = {0.25f, 0.25f, 0.25f, 1};
  const GLfloat ambient[4] = {0.3f, 0.3f, 0.3f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32);
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);  // equal depth: the later item wins
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

// Polylines are hidden by the lit items but do not write depth: among themselves the later
// one covers the earlier (dashed and solid lines at the same depth do not rasterise to the
// same depths, the stipple cuts the line into pieces).
void DrawPolylines(const Scene& scene, int k) {
  glDepthMask(GL_FALSE);
  for (const Polyline& p : scene.polylines) {
    if (p.points.empty()) continue;
    SetColor(p.color);
    glLineWidth(static_cast<GLfloat>(p.width * k));
    if (p.dashed) {  // 0x5555: alternate on/off bits, each stretched to one dash
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(std::clamp(static_cast<int>(std::lround(p.dash * k)), 1, 256), 0x5555);
    }
    glVertexPointer(3, GL_DOUBLE, sizeof(Vec3), p.points.data());
    glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(p.points.size()));
    glDisable(GL_LINE_STIPPLE);
  }
}

}  // namespace

void Renderer::Impl::DrawLit(const Scene& scene) {
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const TriangleMesh& m : scene.meshes) {
    SetColor(m.color);
    glVertexPointer(3, GL_DOUBLE, sizeof(Vec3), m.vertices.data());
    glNormalPointer(GL_DOUBLE, sizeof(Vec3), m.normals.data());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT,
                   m.indices.data());
  }
  for (const Tube& t : scene.tubes) {
    const Vec3 axis = t.b - t.a;
    if (axis.norm() == 0) continue;
    const Vec3 ez = axis.normalized();
    const Vec3 ex = ez.unitOrthogonal(), ey = ez.cross(ex);
    SetColor(t.color);
    glPushMatrix();
    MultModel(t.radius * ex, t.radius * ey, axis, t.a);
    cylinder.Draw();
    glPopMatrix();
  }
  for (const Solid& s : scene.solids) {
    SetColor(s.color);
    glPushMatrix();
    MultModel(s.size * Vec3::UnitX(), s.size * Vec3::UnitY(), s.size * Vec3::UnitZ(), s.center);
    (s.shape == Solid::Shape::kSphere ? sphere : cube).Draw();
    glPopMatrix();
  }
  glDisableClientState(GL_NORMAL_ARRAY);
}

void Renderer::Impl::Draw(const Scene& scene, int k) {
  const ImageOptions& img = scene.image;
  glViewport(0, 0, buffer_width, buffer_height);
  glClearColor(img.background.r, img.background.g, img.background.b, img.background.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  SetProjection(scene);
  SetLighting();
  glLoadMatrixd(ViewMatrix(scene.camera).data());
  glEnable(GL_LIGHTING);
  glEnableClientState(GL_VERTEX_ARRAY);
  DrawLit(scene);
  glDisable(GL_LIGHTING);
  DrawPolylines(scene, k);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDepthMask(GL_TRUE);
  glFinish();
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw NumericalError("GL error while drawing the scene", GlErrorName(e));
}

Image Renderer::Impl::Downsample(int width, int height, int k) const {
  Image image(width, height);
  const int n = k * k;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int j = 0; j < k; ++j) {
        const std::size_t row = std::size_t(buffer_height - 1 - (y * k + j));  // bottom-up source
        const std::uint8_t* src = &buffer[4 * (row * buffer_width + std::size_t(x) * k)];
        for (int i = 0; i < 4 * k; ++i) sum[i & 3] += src[i];
      }
      std::uint8_t* dst = image.at(x, y);
      for (int c = 0; c < 4; ++c) dst[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  return image;
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

Image Renderer::Render(const Scene& scene) {
  scene.Validate();
  const int k = scene.image.supersampling;
  if (!scene.labels.empty() && !impl_->text) impl_->text.emplace(FindFont());
  impl_->MakeCurrent(scene.image.width * k, scene.image.height * k);
  impl_->Draw(scene, k);
  Image image = impl_->Downsample(scene.image.width, scene.image.height, k);
  for (const Label& label : scene.labels) impl_->text->Draw(image, label);
  return image;
}

Image Render(const Scene& scene) { return Renderer().Render(scene); }

}  // namespace scole::render

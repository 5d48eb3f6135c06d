#pragma once
/// @file scene.hpp
/// An abstract scene: what to draw, in world coordinates (any length unit), and how to look at
/// it. Pure data and geometry helpers; no GL. The renderer (renderer.hpp) draws only this.
/// The render module knows nothing about equations of motion: a caller turns its model and
/// state into a Scene (e.g. with DeformedShape below), then renders it.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "scole/core/types.hpp"

namespace scole::render {

/// Linear RGBA, each channel in [0, 1]; alpha 1 is opaque.
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

/// A line through points, drawn without lighting, `width` pixels wide in the final image.
/// Dashed: `dash` pixels drawn, `dash` pixels left out, along the screen-space line.
struct Polyline {
  std::vector<Vec3> points;
  Color color;
  double width = 1;   ///< [px]
  bool dashed = false;
  double dash = 8;    ///< dash and gap length [px]
};

/// A lit cylinder from a to b with flat end caps.
struct Tube {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double radius = 0;  ///< [length]
  Color color;
};

/// A small lit solid at a point: a sphere of radius `size` or a cube of half-edge `size`
/// (axes aligned with the world frame).
struct Solid {
  enum class Shape { kSphere, kCube } shape = Shape::kSphere;
  Vec3 center = Vec3::Zero();
  double size = 0;  ///< sphere radius or cube half-edge [length]
  Color color;
};

/// A lit triangle mesh: triangle t has corners indices[3t], indices[3t+1], indices[3t+2];
/// normals[i] is the unit normal at vertices[i] (same length as vertices).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;
  std::vector<int> indices;
  Color color{0.7f, 0.7f, 0.72f, 1};

  int num_triangles() const { return static_cast<int>(indices.size() / 3); }
};

/// Text in screen space, drawn after the 3-D scene (not hidden by it), not supersampled
/// (the font rasteriser anti-aliases it). (x, y): pixels from the image's top-left corner to
/// the top of the text line (the font's ascender) at its left end, centre or right end.
struct Label {
  enum class Align { kLeft, kCenter, kRight };
  std::string text;  ///< UTF-8
  double x = 0, y = 0;  ///< [px]
  double size = 16;     ///< font size (em height) [px]
  Align align = Align::kLeft;
  Color color;
};

/// The viewer. Orthographic: parallel projection along `direction`, the image `half_height`
/// world units from its centre to its top edge. Perspective: from `eye`, vertical field of
/// view `fov_y`. Both look at `target` (the image centre) with `up` pointing to the image's
/// top (up must not be parallel to the view direction).
struct Camera {
  enum class Projection { kOrthographic, kPerspective } projection = Projection::kOrthographic;
  Vec3 target = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();
  Vec3 direction = Vec3::UnitY();  ///< orthographic: view direction (into the scene)
  double half_height = 1;          ///< orthographic [length]
  Vec3 eye = -10 * Vec3::UnitY();  ///< perspective: eye position [length]
  double fov_y = 30;               ///< perspective [deg]

  static Camera Orthographic(const Vec3& direction, const Vec3& up, const Vec3& target,
                             double half_height);
  static Camera Perspective(const Vec3& eye, const Vec3& target, const Vec3& up, double fov_y);
  /// Unit vector from the viewer into the scene.
  Vec3 ViewDirection() const;
};

/// The picture's size and quality (the render module's options).
struct ImageOptions {
  int width = 1024, height = 768;  ///< final image [px]
  Color background{1, 1, 1, 1};
  /// Anti-aliasing: the 3-D scene is drawn at supersampling x the size and each block of
  /// supersampling^2 pixels is averaged (box filter). 1: no anti-aliasing.
  int supersampling = 3;
  /// Throws InputError naming the bad option (sizes 1..8192, supersampling 1..8).
  void Validate() const;
};

/// Everything the renderer draws, in this order: meshes, tubes, solids (depth-tested against
/// each other), polylines (hidden behind those; among themselves in vector order, a later
/// one on top of an earlier one where they cross or coincide), then labels on top.
struct Scene {
  std::vector<TriangleMesh> meshes;
  std::vector<Tube> tubes;
  std::vector<Solid> solids;
  std::vector<Polyline> polylines;
  std::vector<Label> labels;
  Camera camera;
  ImageOptions image;

  /// Throws InputError for non-finite coordinates, negative sizes, out-of-range indices,
  /// normals missing, a degenerate camera, or bad image options; the key names the item
  /// (e.g. "scene.tubes[3].radius").
  void Validate() const;
};

/// Axis-aligned bounding box; empty() when nothing was added.
struct BoundingBox {
  Vec3 min = Vec3::Constant(1e300), max = Vec3::Constant(-1e300);
  bool empty() const { return (min.array() > max.array()).any(); }
  void Extend(const Vec3& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
  Vec3 center() const { return 0.5 * (min + max); }
  Vec3 size() const { return max - min; }
};

/// The box around every mesh vertex, polyline point, tube (with its radius) and solid (with
/// its size). Labels (screen space) do not count.
BoundingBox Bounds(const Scene& scene);

/// Aims scene.camera at the centre of Bounds(scene) and sizes it (orthographic: half_height;
/// perspective: the eye's distance along its current direction) so that the whole box fits
/// the image with `margin` (fraction of the image's half-size left free on each side,
/// 0 <= margin < 1). Keeps the projection, view direction and up vector. Throws InputError
/// on an empty scene.
void FitCamera(Scene& scene, double margin = 0.05);

/// World-to-eye (view) matrix: looking down the eye's -z axis with y up (OpenGL convention).
/// The eye sits at `eye` (perspective) or at `target` (orthographic).
Eigen::Matrix4d ViewMatrix(const Camera& camera);
/// Eye-to-clip (projection) matrix for an image of width/height `aspect`; near and far are
/// the clip distances along the view direction from the eye (perspective: 0 < near < far;
/// orthographic: measured from `target`, near < far, either may be negative).
Eigen::Matrix4d ProjectionMatrix(const Camera& camera, double aspect, double near, double far);

/// Where a world point lands in a width x height image: pixel coordinates from the top-left
/// corner, x right, y down; pixel (i, j) covers [i, i+1) x [j, j+1).
Eigen::Vector2d ProjectToPixel(const Camera& camera, int width, int height, const Vec3& p);

/// Two drawings of a structure: its undeformed members (`rigid`, dashed grey) and its
/// members at nodes[i] + amplification * displacements[i] (`deformed`, solid). Each member is
/// a chain of node indices drawn as one polyline. With amplification 0 both coincide.
struct DeformedShape {
  std::vector<Polyline> rigid, deformed;
};
DeformedShape MakeDeformedShape(const std::vector<Vec3>& nodes,
                                const std::vector<Vec3>& displacements,
                                const std::vector<std::vector<int>>& members, double amplification,
                                Color deformed_color = {0.8f, 0.1f, 0.1f, 1}, double width = 2);

/// The mesh with every vertex mapped to R v + t and every normal to R n (R a rotation).
TriangleMesh Transformed(const TriangleMesh& mesh, const Mat3& R, const Vec3& t);

/// Appends `m`'s vertices, normals and triangles to `to`.
void Append(TriangleMesh& to, const TriangleMesh& m);

/// A box of half-sides `half` along the columns of `axes` (a rotation) around `center`,
/// four vertices and one outward normal per face.
TriangleMesh BoxMesh(const Vec3& center, const Mat3& axes, const Vec3& half);

/// The edges of a mesh that an outline shows: boundary edges and those between faces meeting
/// at more than 20 degrees (a quad's diagonal is not one). Vertices are identified by position
/// (flat-shaded files repeat them per face).
std::vector<std::array<Vec3, 2>> FeatureEdges(const TriangleMesh& m);

}  // namespace scole::render

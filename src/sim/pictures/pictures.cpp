// MakePictures (pictures.hpp): the run's motions turned into render scenes (time-lapse, 3-D
// frames, the force distribution), PLplot figures (picture_plots.cpp) and ParaView series;
// MakeModePictures: the modal job's mode shapes, drawn as time-lapse instants and frames.
// The dynamics never sees the renderer; this file is where the two meet (docs/rendering.md,
// "Pictures of a run").
#include "scole/sim/pictures.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>

#include "picture_plots.hpp"
#include "scole/core/error.hpp"
#include "scole/render/image.hpp"
#include "scole/render/mesh_file.hpp"
#include "scole/render/renderer.hpp"
#include "scole/render/scene.hpp"
#include "scole/render/vtk_series.hpp"

namespace scole::sim {
namespace {

namespace r = scole::render;

// Colours and sizes of the pictures.
constexpr r::Color kMemberColor{0.8f, 0.1f, 0.1f, 1};   // deformed members (time-lapse)
constexpr r::Color kBodyColor{0.15f, 0.25f, 0.6f, 1};   // deformed body outline (time-lapse)
constexpr r::Color kRigidColor{0.45f, 0.45f, 0.45f, 1}; // rigid reference, dashed (as MakeDeformedShape)
constexpr r::Color kTubeColor{0.2f, 0.5f, 0.8f, 1};     // members (frames)
constexpr r::Color kCableColor{0.35f, 0.35f, 0.35f, 1}; // suspension members (frames)
constexpr r::Color kPlateColor{0.55f, 0.6f, 0.7f, 1};   // the reference body (frames)
constexpr r::Color kMassColor{0.8f, 0.25f, 0.15f, 1};   // lumped masses (frames)
constexpr r::Color kArrowColor{0.1f, 0.3f, 0.75f, 1};   // force arrows
constexpr double kLineWidth = 2;        // time-lapse lines [px]
constexpr double kTubeRadius = 0.005;   // frames: tube radius / span
constexpr double kMassSize = 0.012;     // frames: lumped-mass solid size / span
constexpr double kMargin = 0.05;        // free fraction of the image's half-size around a fit

[[noreturn]] void Bad(const std::string& key, const std::string& message, const std::string& value = {},
                      const std::string& allowed = {}) {
  throw InputError({}, key, message, value, allowed);
}

std::string Format(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

/// A scheme's name as part of a file name: letters, digits, '-' and '_' kept, others '_'.
std::string FileStem(const std::string& scheme) {
  std::string s = scheme.empty() ? "scheme" : scheme;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  return s;
}

// --- the structure as drawn --------------------------------------------------------------------

/// What the pictures draw of the spacecraft, undeformed, in the body frame x0 y0 z0 [length].
struct Drawing {
  std::vector<Vec3> nodes;                     ///< mesh nodes
  /// Suspension and support nodes: the cable hangs in the inertial frame (Eq. 25), which the
  /// pictures' frame (the pre-maneuver body frame) is; the attitude does not turn them.
  std::vector<bool> inertial;
  std::vector<std::vector<int>> members;       ///< node chains: consecutive elements sharing a node
  std::vector<std::array<int, 2>> elements;    ///< element end nodes
  std::vector<bool> element_is_cable;
  r::TriangleMesh body;                        ///< reference body (may be empty)
  std::vector<std::array<Vec3, 2>> body_edges; ///< its feature edges, the time-lapse outline
  std::vector<Vec3> body_masses;               ///< lumped masses carried by the body
  std::vector<int> mass_nodes;                 ///< nodes carrying a point mass
  double span = 1;                             ///< diagonal of the undeformed bounding box
};

std::vector<std::vector<int>> MemberChains(const fe::Mesh& mesh) {
  std::vector<std::vector<int>> chains;
  for (const auto& e : mesh.elements) {
    if (chains.empty() || chains.back().back() != e.n1) chains.push_back({e.n1});
    chains.back().push_back(e.n2);
  }
  return chains;
}

/// The reference body when the model has no visual mesh: the uniform box with the body's own
/// mass and principal inertia (sides a_k^2 = 6 (I_1 + I_2 + I_3 - 2 I_k) / m), at least 1 %
/// of its longest side thick. SCOLE's plate (13.85 slug; 10.917, 39.747, 50.685 slug ft^2)
/// gives 5.87 x 3.08 ft, nearly the 5.97 x 2.9 ft (mean width) of shuttle-plate.obj.
r::TriangleMesh EquivalentBox(const model::RigidBodySpec& b) {
  if (!(b.mass > 0)) return {};
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(b.inertia);
  const Vec3 I = eig.eigenvalues();
  Mat3 axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1;
  Vec3 side;
  for (int k = 0; k < 3; ++k) side[k] = std::sqrt(std::max(0.0, 6 * (I.sum() - 2 * I[k]) / b.mass));
  if (!(side.maxCoeff() > 0)) return {};
  side = side.cwiseMax(0.01 * side.maxCoeff());
  return r::BoxMesh(b.center_of_mass, axes, side / 2);
}

/// The reference body's visual meshes (URDF), posed in the body frame, or its equivalent box.
r::TriangleMesh BodyMesh(const model::ModelSpec& spec) {
  r::TriangleMesh all;
  for (const auto& v : spec.visual_meshes) {
    r::TriangleMesh m = r::LoadMesh(v.file);
    for (auto& p : m.vertices) p = v.position + v.rotation * v.scale.cwiseProduct(p);
    for (auto& n : m.normals) n = (v.rotation * n.cwiseQuotient(v.scale)).normalized();
    r::Append(all, m);
  }
  if (!spec.visual_meshes.empty()) return all;
  const model::RigidBodySpec* b = spec.FindBody(spec.reference_body);
  return b ? EquivalentBox(*b) : r::TriangleMesh{};
}

Drawing MakeDrawing(const model::Spacecraft& sc) {
  const fe::Mesh& mesh = sc.mesh();
  Drawing d;
  d.nodes = mesh.nodes;
  for (model::NodeRole role : sc.roles())
    d.inertial.push_back(role == model::NodeRole::kSuspension || role == model::NodeRole::kSupport);
  d.members = MemberChains(mesh);
  for (const auto& e : mesh.elements) {
    d.elements.push_back({e.n1, e.n2});
    d.element_is_cable.push_back(d.inertial[e.n1] || d.inertial[e.n2]);
  }
  d.body = BodyMesh(sc.spec());
  d.body_edges = r::FeatureEdges(d.body);
  const model::ModelSpec& spec = sc.spec();
  for (const auto& l : spec.lumped_masses)
    if (l.body == spec.reference_body && spec.FindPoint(l.point)) d.body_masses.push_back(spec.FindPoint(l.point)->x);
  for (const auto& p : mesh.point_masses) d.mass_nodes.push_back(p.node);
  r::BoundingBox box;
  for (const Vec3& p : d.nodes) box.Extend(p);
  for (const Vec3& p : d.body.vertices) box.Extend(p);
  d.span = box.empty() ? 1 : std::max(box.size().norm(), 1e-9);
  return d;
}

// --- motions -------------------------------------------------------------------------------------

/// One instant of a motion: the rigid reference and the elastic displacement (SchemeMotion).
struct Instant {
  Mat3 attitude = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
  Vec displacement;
};

void CheckMotion(const SchemeMotion& m, std::size_t index, int n_full) {
  const std::string key = "motions[" + std::to_string(index) + "]";
  const std::size_t n = m.times.size();
  if (n == 0) Bad(key + ".times", "no output times");
  if (m.attitude.size() != n || m.origin.size() != n || m.displacement.size() != n)
    Bad(key, "attitude, origin and displacement need one entry per time",
        std::to_string(m.attitude.size()) + ", " + std::to_string(m.origin.size()) + ", " +
            std::to_string(m.displacement.size()),
        std::to_string(n));
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(m.times[k]) || (k > 0 && !(m.times[k] > m.times[k - 1])))
      Bad(key + ".times", "times must be finite and increase", Format("%g", m.times[k]));
    if (m.displacement[k].size() != n_full)
      Bad(key + ".displacement[" + std::to_string(k) + "]", "one value per full DOF needed",
          std::to_string(m.displacement[k].size()), std::to_string(n_full));
  }
}

/// The motion at time t, linear between output times (the attitude by spherical
/// interpolation, i.e. linear in the rotation angle). `key` names the option t came from.
Instant Sample(const SchemeMotion& m, double t, const std::string& key) {
  const auto& ts = m.times;
  if (!(t >= ts.front() && t <= ts.back()))
    Bad(key, "instant outside the run of scheme '" + m.scheme + "'", Format("%g", t),
        "times from " + Format("%g", ts.front()) + " to " + Format("%g", ts.back()) + " s");
  std::size_t k = std::upper_bound(ts.begin(), ts.end(), t) - ts.begin();  // first time > t
  k = k == 0 ? 0 : k - 1;
  if (ts[k] == t || k + 1 == ts.size()) return {m.attitude[k], m.origin[k], m.displacement[k]};
  const double s = (t - ts[k]) / (ts[k + 1] - ts[k]);
  const Eigen::Quaterniond q0(m.attitude[k]), q1(m.attitude[k + 1]);
  return {q0.slerp(s, q1).toRotationMatrix(), (1 - s) * m.origin[k] + s * m.origin[k + 1],
          (1 - s) * m.displacement[k] + s * m.displacement[k + 1]};
}

/// The drawing at one instant, in the pictures' frame: each node's rigid position
/// (attitude * node + origin) and the displacement to add, amplified, for the deformed one
/// (attitude * u); the body's rigid pose and its deformed pose (its own small motion, the
/// rotation amplified as a finite rotation so that the body stays rigid).
struct Placed {
  std::vector<Vec3> rigid, displacement;
  Mat3 body_rigid_R = Mat3::Identity(), body_R = Mat3::Identity();
  Vec3 body_rigid_t = Vec3::Zero(), body_t = Vec3::Zero();

  Vec3 Deformed(std::size_t i, double fact) const { return rigid[i] + fact * displacement[i]; }
};

Placed Place(const Drawing& d, const model::Spacecraft& sc, const Instant& at, double fact) {
  Placed p;
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    const Vec3 u = at.displacement.segment<3>(6 * static_cast<Eigen::Index>(i));
    p.rigid.push_back(d.inertial[i] ? d.nodes[i] : Vec3(at.attitude * d.nodes[i] + at.origin));
    p.displacement.push_back(d.inertial[i] ? u : Vec3(at.attitude * u));
  }
  const Vec3 R_O = at.displacement.segment<3>(sc.body_dof());
  const Vec3 beta = fact * at.displacement.segment<3>(sc.body_dof() + 3);
  const Mat3 turn = beta.norm() > 0 ? Eigen::AngleAxisd(beta.norm(), beta.normalized()).toRotationMatrix()
                                    : Mat3::Identity();
  p.body_rigid_R = at.attitude;
  p.body_rigid_t = at.origin;
  p.body_R = at.attitude * turn;
  p.body_t = at.attitude * (fact * R_O) + at.origin;
  return p;
}

// --- cameras --------------------------------------------------------------------------------------

/// The orthographic camera along `view` with `up` that fits every point into the image with
/// kMargin, leaving `band` px free at the top and the bottom for labels.
r::Camera FitOrthographic(const std::vector<Vec3>& points, const Vec3& view, const Vec3& up_hint, int width,
                          int height, double band) {
  const Vec3 dir = view.normalized();
  const Vec3 up = (up_hint - up_hint.dot(dir) * dir).normalized();
  const Vec3 right = dir.cross(up);
  Eigen::Vector3d lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& p : points) {
    const Vec3 c(p.dot(right), p.dot(up), p.dot(dir));
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  if (points.empty()) lo = hi = Vec3::Zero();
  const Vec3 mid = (lo + hi) / 2, ext = hi - lo;
  const double usable = std::max(0.2, (height - 2 * band) / height);  // tiny pictures: labels overlap
  double half = std::max(ext.y() / 2 / usable, ext.x() / 2 * height / width) / (1 - kMargin);
  if (!(half > 0)) half = 1;
  return r::Camera::Orthographic(dir, up, mid.x() * right + mid.y() * up + mid.z() * dir, half);
}

/// Label size for an image `height` px high, and the band it needs at the top and bottom.
double LabelSize(int height) { return std::clamp(height / 32.0, 11.0, 40.0); }
double LabelBand(int height) { return 2.2 * LabelSize(height); }

// --- time-lapse (Figs. 5, 8a) ---------------------------------------------------------------------

void AddEdges(std::vector<r::Polyline>& to, const std::vector<std::array<Vec3, 2>>& edges, const Mat3& R,
              const Vec3& t, r::Color color, bool dashed) {
  for (const auto& e : edges) to.push_back({{R * e[0] + t, R * e[1] + t}, color, kLineWidth, dashed, 8});
}

/// One drawn shape (a time-lapse instant, a mode): the rigid reference dashed grey, then the
/// deformed structure (displacement x fact) solid on top (members red, the body's outline
/// blue), `top` at the top and `bottom` below.
r::Scene ShapeScene(const Drawing& d, const Placed& p, double fact, int width, int height, const std::string& top,
                    const std::string& bottom) {
  r::Scene s;
  const r::DeformedShape shape = r::MakeDeformedShape(p.rigid, p.displacement, d.members, fact, kMemberColor, kLineWidth);
  s.polylines = shape.rigid;
  AddEdges(s.polylines, d.body_edges, p.body_rigid_R, p.body_rigid_t, kRigidColor, true);
  s.polylines.insert(s.polylines.end(), shape.deformed.begin(), shape.deformed.end());
  AddEdges(s.polylines, d.body_edges, p.body_R, p.body_t, kBodyColor, false);
  const double size = LabelSize(height);
  const double cx = width / 2.0;
  s.labels.push_back({top, cx, 0.5 * size, size, r::Label::Align::kCenter, {}});
  s.labels.push_back({bottom, cx, height - 1.6 * size, size, r::Label::Align::kCenter, {}});
  s.image = {width, height, {1, 1, 1, 1}, 3};
  return s;
}

/// Every polyline point of the scenes: what a shared camera must show.
std::vector<Vec3> PolylinePoints(const std::vector<r::Scene>& scenes) {
  std::vector<Vec3> out;
  for (const auto& s : scenes)
    for (const auto& l : s.polylines) out.insert(out.end(), l.points.begin(), l.points.end());
  return out;
}

// --- 3-D frames -------------------------------------------------------------------------------------

/// One perspective frame: members as tubes, the body's mesh, lumped masses as small solids (at
/// their deformed places, displacement x fact), the rigid reference as thin dashed lines, and
/// the legend: `title` and `subtitle` at the top left.
r::Scene FrameScene(const Drawing& d, const Placed& p, double fact, int width, int height, const std::string& title,
                    const std::string& subtitle) {
  r::Scene s;
  if (!d.body.vertices.empty()) {
    r::TriangleMesh body = r::Transformed(d.body, p.body_R, p.body_t);
    body.color = kPlateColor;
    s.meshes.push_back(std::move(body));
  }
  for (std::size_t e = 0; e < d.elements.size(); ++e)
    s.tubes.push_back({p.Deformed(d.elements[e][0], fact), p.Deformed(d.elements[e][1], fact), kTubeRadius * d.span,
                       d.element_is_cable[e] ? kCableColor : kTubeColor});
  for (const Vec3& m : d.body_masses)
    s.solids.push_back({r::Solid::Shape::kCube, p.body_R * m + p.body_t, kMassSize * d.span, kMassColor});
  for (int n : d.mass_nodes)
    s.solids.push_back({r::Solid::Shape::kSphere, p.Deformed(n, fact), kMassSize * d.span, kMassColor});
  for (auto& l : r::MakeDeformedShape(p.rigid, p.displacement, d.members, 0, kMemberColor, 1.5).rigid)
    s.polylines.push_back(std::move(l));
  const double size = std::clamp(height / 36.0, 11.0, 36.0);
  s.labels.push_back({title, 0.6 * size, 0.6 * size, size, r::Label::Align::kLeft, {}});
  s.labels.push_back({subtitle, 0.6 * size, 2.0 * size, 0.8 * size, r::Label::Align::kLeft, {}});
  s.image = {width, height, {1, 1, 1, 1}, 3};
  return s;
}

/// One perspective camera for all frames (from behind `look_view`, to the side and above,
/// `look_up` on top), distanced so that every frame fits.
r::Camera FitFrames(const std::vector<r::Scene>& frames, const Vec3& look_view, const Vec3& look_up) {
  r::Scene all;
  for (const auto& f : frames) {
    all.meshes.insert(all.meshes.end(), f.meshes.begin(), f.meshes.end());
    all.tubes.insert(all.tubes.end(), f.tubes.begin(), f.tubes.end());
    all.solids.insert(all.solids.end(), f.solids.begin(), f.solids.end());
    all.polylines.insert(all.polylines.end(), f.polylines.begin(), f.polylines.end());
  }
  all.image = frames.front().image;
  const Vec3 view = look_view.normalized();
  const Vec3 up = (look_up - look_up.dot(view) * view).normalized();
  const Vec3 dir = (view + 0.8 * view.cross(up) - 0.45 * up).normalized();
  all.camera = r::Camera::Perspective(-dir, Vec3::Zero(), up, 30);
  r::FitCamera(all, 0.04);
  return all.camera;
}

// --- force distribution (Fig. 7) -----------------------------------------------------------------

/// The undeformed structure seen along the time-lapse view, an arrow at each node for the
/// distributed actuation's force per unit angular acceleration (its projection on the image
/// plane), the longest arrow 15 % of the span; nullopt without data.
std::optional<r::Scene> ForceScene(const Drawing& d, const PlotData& data, const PicturesConfig::Timelapse& look) {
  const auto& f = data.force_distribution;
  if (f.empty()) return std::nullopt;
  if (f.size() != d.nodes.size())
    Bad("plots.force_distribution", "one force per mesh node needed", std::to_string(f.size()),
        std::to_string(d.nodes.size()));
  double f_max = 0;
  for (const Vec3& v : f) f_max = std::max(f_max, v.norm());
  if (!std::isfinite(f_max)) Bad("plots.force_distribution", "non-finite force");
  r::Scene s;
  const r::DeformedShape shape = r::MakeDeformedShape(d.nodes, std::vector<Vec3>(d.nodes.size(), Vec3::Zero()),
                                                      d.members, 0, {0.3f, 0.3f, 0.3f, 1}, 1.5);
  s.polylines = shape.deformed;
  AddEdges(s.polylines, d.body_edges, Mat3::Identity(), Vec3::Zero(), {0.3f, 0.3f, 0.3f, 1}, false);
  const Vec3 dir = look.view.normalized();
  const Vec3 up = (look.up - look.up.dot(dir) * dir).normalized();
  const double scale = f_max > 0 ? 0.15 * d.span / f_max : 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 a = scale * (f[i] - f[i].dot(dir) * dir);  // on the image plane
    if (a.norm() < 1e-3 * d.span) continue;
    const double head = std::min(0.3 * a.norm(), 0.03 * d.span);  // arrowhead length
    const Vec3 tip = d.nodes[i] + a, back = -head * a.normalized(), side = 0.4 * head * dir.cross(a.normalized());
    s.polylines.push_back({{d.nodes[i], tip}, kArrowColor, 2, false, 8});
    s.polylines.push_back({{tip + back + side, tip, tip + back - side}, kArrowColor, 2, false, 8});
  }
  const int w = 900, h = 900;
  const double size = LabelSize(h) * 0.8;
  const std::string unit = data.force_unit + " / (rad/s²)";
  s.labels.push_back({"Distributed actuation: nodal force per unit angular acceleration", w / 2.0, 0.5 * size, size,
                      r::Label::Align::kCenter, {}});
  s.labels.push_back({"longest arrow " + Format("%.4g", f_max) + " " + unit + " (projected on the picture)", w / 2.0,
                      h - 1.6 * size, size, r::Label::Align::kCenter, {}});
  s.image = {w, h, {1, 1, 1, 1}, 3};
  s.camera = FitOrthographic(PolylinePoints({s}), dir, up, w, h, LabelBand(h));
  return s;
}

// --- the pictures, by kind --------------------------------------------------------------------

void CheckSize(int v, const std::string& key) {
  if (v < PicturesConfig::kMinSize || v > PicturesConfig::kMaxSize)
    Bad(key, "image size out of range", std::to_string(v),
        std::to_string(PicturesConfig::kMinSize) + " to " + std::to_string(PicturesConfig::kMaxSize) + " px");
}

/// A view direction and an up direction not parallel to it; `key`: "output.timelapse" etc.
void CheckLook(const Vec3& view, const Vec3& up, const std::string& key) {
  if (!(view.norm() > 0) || !view.allFinite()) Bad(key + ".view", "not a direction", "", "a non-zero vector");
  if (!(view.normalized().cross(up).norm() > 1e-6 * up.norm()))
    Bad(key + ".up", "the up direction is parallel to the view direction", "", "a direction not parallel to 'view'");
}

void CheckConfig(const PicturesConfig& c) {
  CheckSize(c.timelapse.width, "output.timelapse.width");
  CheckSize(c.timelapse.height, "output.timelapse.height");
  CheckSize(c.frames.width, "output.frames.width");
  CheckSize(c.frames.height, "output.frames.height");
  CheckSize(c.modes.width, "output.modes.width");
  CheckSize(c.modes.height, "output.modes.height");
  for (const auto& [times, key] : {std::pair{&c.timelapse.times, "output.timelapse.times"},
                                   std::pair{&c.frames.times, "output.frames.times"}})
    if (times->size() > std::size_t(PicturesConfig::kMaxInstants))
      Bad(key, "too many instants", std::to_string(times->size()),
          "at most " + std::to_string(PicturesConfig::kMaxInstants));
  if (c.timelapse.times.size() * c.timelapse.width > std::size_t(PicturesConfig::kMaxCompositeWidth))
    Bad("output.timelapse.times", "the composite picture would be too wide", std::to_string(c.timelapse.times.size()),
        "instants x width <= " + std::to_string(PicturesConfig::kMaxCompositeWidth) + " px");
  for (const auto& [v, key] : {std::pair{c.timelapse.amplification, "output.timelapse.amplification"},
                               std::pair{c.frames.amplification, "output.frames.amplification"}})
    if (!(std::isfinite(v) && v >= 0)) Bad(key, "out of range", Format("%g", v), "a finite number >= 0");
  CheckLook(c.timelapse.view, c.timelapse.up, "output.timelapse");
  const auto& m = c.modes;
  if (m.count < 0 || m.count > PicturesConfig::Modes::kMaxCount)
    Bad("output.modes.count", "out of range", std::to_string(m.count),
        "an integer from 0 to " + std::to_string(PicturesConfig::Modes::kMaxCount));
  const int rows = (m.count + PicturesConfig::Modes::kColumns - 1) / PicturesConfig::Modes::kColumns;
  if (rows * m.height > PicturesConfig::kMaxCompositeWidth)
    Bad("output.modes.count", "the composite picture would be too tall", std::to_string(m.count),
        "rows of " + std::to_string(PicturesConfig::Modes::kColumns) + " x height <= " +
            std::to_string(PicturesConfig::kMaxCompositeWidth) + " px");
  if (!(m.amplification > 0 && m.amplification <= 1))
    Bad("output.modes.amplification", "out of range", Format("%g", m.amplification), "a fraction > 0 and <= 1");
  CheckLook(m.view, m.up, "output.modes");
}

/// Every scheme's instants, one shared camera (the same scale throughout), then the composites.
void Timelapse(const PicturesConfig& c, const Drawing& d, const model::Spacecraft& sc,
               const std::vector<SchemeMotion>& motions, r::Renderer& renderer, std::vector<NamedFile>& files) {
  const auto& tl = c.timelapse;
  if (tl.times.empty()) return;
  std::vector<r::Scene> scenes;  // scheme m, instant k: scenes[m * times + k]
  for (const auto& m : motions)
    for (double t : tl.times)
      scenes.push_back(ShapeScene(d, Place(d, sc, Sample(m, t, "output.timelapse.times"), tl.amplification),
                                  tl.amplification, tl.width, tl.height,
                                  m.scheme + ":  deformation × " + Format("%g", tl.amplification),
                                  "t = " + Format("%.3f", t) + " s"));
  const r::Camera camera =
      FitOrthographic(PolylinePoints(scenes), tl.view, tl.up, tl.width, tl.height, LabelBand(tl.height));
  std::set<std::string> names;
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const std::string stem = "timelapse-" + FileStem(motions[m].scheme);
    std::vector<r::Image> images;
    for (std::size_t k = 0; k < tl.times.size(); ++k) {
      r::Scene& scene = scenes[m * tl.times.size() + k];
      scene.camera = camera;
      images.push_back(renderer.Render(scene));
      const std::string name = stem + "-t" + Format("%.3f", tl.times[k]) + ".png";
      if (!names.insert(name).second)
        Bad("output.timelapse.times", "two instants give the same picture name", name,
            "times differing in the first 3 decimals");
      files.emplace_back(name, r::EncodePng(images.back()));
    }
    files.emplace_back(stem + ".png", r::EncodePng(r::Grid(images, images.size())));
  }
}

void Frames(const PicturesConfig& c, const Drawing& d, const model::Spacecraft& sc,
            const std::vector<SchemeMotion>& motions, r::Renderer& renderer, std::vector<NamedFile>& files) {
  const auto& fr = c.frames;
  if (fr.times.empty() || motions.empty()) return;
  std::vector<r::Scene> scenes;
  for (const auto& m : motions)
    for (double t : fr.times)
      scenes.push_back(FrameScene(d, Place(d, sc, Sample(m, t, "output.frames.times"), fr.amplification),
                                  fr.amplification, fr.width, fr.height, m.scheme + ",  t = " + Format("%.3f", t) + " s",
                                  "deformation × " + Format("%g", fr.amplification) + "   (dashed: rigid reference)"));
  const r::Camera camera = FitFrames(scenes, c.timelapse.view, c.timelapse.up);
  std::size_t i = 0;
  for (const auto& m : motions)
    for (std::size_t k = 0; k < fr.times.size(); ++k, ++i) {
      scenes[i].camera = camera;
      files.emplace_back("frame-" + FileStem(m.scheme) + "-" + std::to_string(k) + ".png",
                         r::EncodePng(renderer.Render(scenes[i])));
    }
}

/// motion-<scheme>.pvd and a .vtp per output time: the undeformed structure in the body frame,
/// the elastic displacement u (body axes) as the point field (ParaView: Warp By Vector).
/// One step every `step` seconds of the run (the first output time at or after each multiple).
void Paraview(const Drawing& d, const std::vector<SchemeMotion>& motions, double step, std::vector<NamedFile>& files) {
  const r::VtkGeometry geometry{d.nodes, d.members};
  for (const auto& m : motions) {
    std::vector<r::VtkFrame> frames;
    double next = -1e300;
    for (std::size_t k = 0; k < m.times.size(); ++k) {
      if (m.times[k] < next - 1e-9 * std::max(step, 1.0)) continue;
      next = step > 0 ? (std::floor(m.times[k] / step + 1e-9) + 1) * step : -1e300;
      r::VtkFrame f{m.times[k], {}};
      for (std::size_t i = 0; i < d.nodes.size(); ++i)
        f.displacement.push_back(m.displacement[k].segment<3>(6 * static_cast<Eigen::Index>(i)));
      frames.push_back(std::move(f));
    }
    for (auto& file : r::VtkSeries("motion-" + FileStem(m.scheme), geometry, frames)) files.push_back(std::move(file));
  }
}

}  // namespace

std::vector<NamedFile> MakePictures(const PicturesConfig& config, const model::Spacecraft& spacecraft,
                                    const std::vector<SchemeMotion>& motions, const PlotData& data,
                                    std::vector<std::string>* warnings) {
  CheckConfig(config);
  std::set<std::string> stems;
  for (std::size_t m = 0; m < motions.size(); ++m) {
    CheckMotion(motions[m], m, spacecraft.num_full());
    if (!stems.insert(FileStem(motions[m].scheme)).second)
      Bad("motions[" + std::to_string(m) + "].scheme", "two schemes give the same file names", motions[m].scheme);
  }
  const Drawing drawing = MakeDrawing(spacecraft);
  std::vector<NamedFile> files;
  r::Renderer renderer;
  using detail::PictureStage;
  PictureStage("the time-lapse pictures", files, warnings,
               [&] { Timelapse(config, drawing, spacecraft, motions, renderer, files); });
  PictureStage("the 3-D frames", files, warnings, [&] { Frames(config, drawing, spacecraft, motions, renderer, files); });
  if (config.plots) {
    for (auto& f : detail::MakePlots(data, warnings)) files.push_back(std::move(f));
    PictureStage("plot-force-distribution.png", files, warnings, [&] {
      if (auto scene = ForceScene(drawing, data, config.timelapse))
        files.emplace_back("plot-force-distribution.png", r::EncodePng(renderer.Render(*scene)));
    });
  }
  if (config.paraview)
    PictureStage("the ParaView series", files, warnings,
                 [&] { Paraview(drawing, motions, config.paraview_step, files); });
  return files;
}

double DrawingSpan(const model::Spacecraft& spacecraft) { return MakeDrawing(spacecraft).span; }

Vec ScaleModeShape(const model::Spacecraft& spacecraft, const Vec& shape, double size) {
  double largest = 0;
  for (int i = 0; i < spacecraft.mesh().num_nodes(); ++i)
    largest = std::max(largest, shape.segment<3>(6 * static_cast<Eigen::Index>(i)).norm());
  return largest > 0 ? Vec(shape * (size / largest)) : shape;
}

namespace {

// A view direction as text: "along +x" for an axis, else its components.
std::string ViewName(const Vec3& v) {
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    if (std::abs(std::abs(v[a]) - v.norm()) <= 1e-12 * v.norm()) return std::string("along ") + (v[a] > 0 ? "+" : "-") + axes[a];
  return "along (" + Format("%.3g", v[0]) + ", " + Format("%.3g", v[1]) + ", " + Format("%.3g", v[2]) + ")";
}

}  // namespace

std::vector<NamedFile> MakeModePictures(const PicturesConfig& config, const model::Spacecraft& spacecraft,
                                        const std::vector<Vec>& shapes, const std::vector<double>& frequencies_hz,
                                        std::vector<std::string>* warnings) {
  CheckConfig(config);
  const auto& mc = config.modes;
  if (shapes.size() != frequencies_hz.size())
    Bad("modes.frequencies_hz", "one frequency per shape needed", std::to_string(frequencies_hz.size()),
        std::to_string(shapes.size()));
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    if (shapes[k].size() != spacecraft.num_full())
      Bad("modes.shapes[" + std::to_string(k) + "]", "one value per full DOF needed", std::to_string(shapes[k].size()),
          std::to_string(spacecraft.num_full()));
    if (!shapes[k].allFinite() || !std::isfinite(frequencies_hz[k]))
      Bad("modes.shapes[" + std::to_string(k) + "]", "non-finite mode");
  }
  std::vector<std::size_t> drawn;  // the first `count` flexible modes
  for (std::size_t k = 0; k < shapes.size() && drawn.size() < std::size_t(mc.count); ++k)
    if (std::abs(frequencies_hz[k]) >= kRigidModeHz) drawn.push_back(k);
  if (drawn.empty()) return {};

  const Drawing d = MakeDrawing(spacecraft);
  const double size = mc.amplification * d.span;
  const std::string legend = "largest translation " + Format("%g", mc.amplification) + " × size";
  std::vector<Placed> placed;
  std::vector<std::string> titles;
  for (std::size_t k : drawn) {
    placed.push_back(Place(d, spacecraft, {Mat3::Identity(), Vec3::Zero(), ScaleModeShape(spacecraft, shapes[k], size)}, 1));
    titles.push_back("mode " + std::to_string(k + 1) + ":  " + Format("%.4g", frequencies_hz[k]) + " Hz");
  }
  // Two orthogonal views side by side: along modes.view, and turned 90 degrees about modes.up
  // (what moves along the first view's line of sight shows in the second).
  const Vec3 side = mc.up.cross(mc.view).normalized();
  std::vector<r::Scene> scenes, sides;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    scenes.push_back(ShapeScene(d, placed[i], 1, mc.width, mc.height, titles[i] + "   (view " + ViewName(mc.view) + ")", legend));
    sides.push_back(ShapeScene(d, placed[i], 1, mc.width, mc.height, "(view " + ViewName(side) + ")", legend));
  }
  const r::Camera camera = FitOrthographic(PolylinePoints(scenes), mc.view, mc.up, mc.width, mc.height, LabelBand(mc.height));
  const r::Camera side_camera = FitOrthographic(PolylinePoints(sides), side, mc.up, mc.width, mc.height, LabelBand(mc.height));
  std::vector<NamedFile> files;
  detail::PictureStage("the mode pictures", files, warnings, [&] {
    std::vector<r::Image> images;
    r::Renderer renderer;
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      scenes[i].camera = camera;
      sides[i].camera = side_camera;
      images.push_back(r::Grid({renderer.Render(scenes[i]), renderer.Render(sides[i])}, 2));
      files.emplace_back("mode-" + std::to_string(drawn[i] + 1) + ".png", r::EncodePng(images.back()));
    }
    files.emplace_back("modes.png", r::EncodePng(r::Grid(images, PicturesConfig::Modes::kColumns)));
    if (!mc.frames) return;
    const auto& fr = config.frames;
    std::vector<r::Scene> frames;
    for (std::size_t i = 0; i < drawn.size(); ++i)
      frames.push_back(FrameScene(d, placed[i], 1, fr.width, fr.height, titles[i], legend + "   (dashed: undeformed)"));
    const r::Camera perspective = FitFrames(frames, mc.view, mc.up);
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      frames[i].camera = perspective;
      files.emplace_back("mode-" + std::to_string(drawn[i] + 1) + "-3d.png", r::EncodePng(renderer.Render(frames[i])));
    }
  });
  return files;
}

}  // namespace scole::sim

#include "urdf_reader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include "inertia_check.hpp"
#include "scole/core/input_file.hpp"

namespace scole::io::detail {
namespace {

// urdfdom reports through console_bridge, by default on stderr. While it parses, its messages
// go here instead; the errors become part of our own InputError. (console_bridge's handler is
// process-wide: do not parse URDFs from two threads at once.)
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

/// A frame in its parent: x_parent = p + R x.
struct Frame {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Frame operator*(const Frame& b) const { return {p + R * b.p, R * b.R}; }
};

Frame ToFrame(const urdf::Pose& pose) {
  const urdf::Rotation& q = pose.rotation;
  return {Vec3(pose.position.x, pose.position.y, pose.position.z),
          Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix()};
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// Raises InputErrors at the YAML entry that named the URDF; the message starts with the URDF
// file and, for a link, the line of its <link> element ("file.urdf:12: link 'cmg': ...").
class Failer {
 public:
  Failer(const std::string& path, const SourceLocation& where, const std::string& key)
      : path_(path), where_(where), key_(key) {}
  [[noreturn]] void Fail(const std::string& at, const std::string& message, const std::string& value = {},
                         const std::string& allowed = {}) const {
    throw InputError(where_, key_, at + ": " + message, value, allowed);
  }
  /// "file.urdf:LINE: link 'name'" for element "link" (or "joint"), the line from `lines`.
  std::string Element(const std::map<std::pair<std::string, std::string>, int>& lines, const char* element,
                      const std::string& name) const {
    const auto it = lines.find({element, name});
    std::string s = path_;
    if (it != lines.end() && it->second > 0) s.append(":").append(std::to_string(it->second));
    return s.append(": ").append(element).append(" '").append(name).append("'");
  }

 private:
  std::string path_;
  SourceLocation where_;
  std::string key_;
};

}  // namespace

namespace {

std::string ReadText(const std::string& path, const Failer& f) {
  try {
    return ReadInputFile(path);
  } catch (const InputError& e) {
    f.Fail(path, e.message() == "cannot open file" ? "cannot open the URDF file" : "cannot read the URDF file: " + e.message(),
           e.value(),
           "an existing, readable URDF file (a path relative to the model file): " + e.allowed());
  }
}

// The line (1-based) of offset `at` in `text`.
int LineOf(const std::string& text, std::size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// Moves `i` from the '<' of a start tag past its '>' (quoted attribute values may hold '>');
// true for an empty-element tag (<e/>).
bool SkipStartTag(const std::string& x, std::size_t& i) {
  const std::size_t n = x.size();
  char quote = 0;
  for (++i; i < n && (quote || x[i] != '>'); ++i)
    if (quote ? x[i] == quote : (x[i] == '"' || x[i] == '\'')) quote = quote ? 0 : x[i];
  const bool empty_element = i < n && x[i - 1] == '/';
  ++i;
  return empty_element;
}

// One linear pass over the XML text before any parser sees it: TinyXML (ours and urdfdom's)
// recurses once per nesting level (30 000 levels: a stack overflow, or 45 s). Refuses more
// than kMaxUrdfDepth levels or kMaxUrdfElements elements; malformed markup is left to TinyXML.
void CheckXmlSize(const std::string& x, const std::string& path, const Failer& f) {
  const std::size_t n = x.size();
  std::size_t i = 0, elements = 0;
  long depth = 0;
  const auto skip_past = [&](const char* end) {
    const std::size_t j = x.find(end, i);
    i = j == std::string::npos ? n : j + std::strlen(end);
  };
  while ((i = x.find('<', i)) != std::string::npos) {
    if (x.compare(i, 4, "<!--") == 0) {
      skip_past("-->");
    } else if (x.compare(i, 9, "<![CDATA[") == 0) {
      skip_past("]]>");
    } else if (x.compare(i, 2, "<?") == 0) {
      skip_past("?>");
    } else if (x.compare(i, 2, "<!") == 0) {  // <!DOCTYPE ... [ internal subset ] >
      int brackets = 0;
      for (++i; i < n && !(x[i] == '>' && brackets == 0); ++i) brackets += x[i] == '[' ? 1 : x[i] == ']' ? -1 : 0;
      ++i;
    } else if (x.compare(i, 2, "</") == 0) {
      depth = std::max(0L, depth - 1);
      skip_past(">");
    } else {
      const std::size_t start = i;
      const bool empty_element = SkipStartTag(x, i);
      if (++elements > kMaxUrdfElements)
        f.Fail(path + ":" + std::to_string(LineOf(x, start)), "too many XML elements", "more than " + std::to_string(kMaxUrdfElements),
               "at most " + std::to_string(kMaxUrdfElements) + " elements in a URDF file");
      if (!empty_element && ++depth > static_cast<long>(kMaxUrdfDepth))
        f.Fail(path + ":" + std::to_string(LineOf(x, start)), "XML elements nested too deeply",
               "more than " + std::to_string(kMaxUrdfDepth) + " levels",
               "at most " + std::to_string(kMaxUrdfDepth) + " levels (a URDF needs about 5)");
    }
  }
}

// The line of each <link> and <joint> element by name (the last one of a name, as urdfdom).
std::map<std::pair<std::string, std::string>, int> ElementLines(const TiXmlDocument& doc) {
  std::map<std::pair<std::string, std::string>, int> lines;
  for (const char* element : {"link", "joint"})
    for (const TiXmlElement* e = doc.RootElement()->FirstChildElement(element); e; e = e->NextSiblingElement(element))
      if (e->Attribute("name")) lines[{element, e->Attribute("name")}] = e->Row();
  return lines;
}

urdf::ModelInterfaceSharedPtr ParseModel(const std::string& xml, const std::string& path, const Failer& f) {
  urdf::ModelInterfaceSharedPtr model;
  std::string rejected;
  {
    CapturedLog log;
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      rejected = e.what();
    }
    // urdfdom logs some errors (a malformed <inertial>, say) and still returns a model.
    if (!log.errors.empty()) rejected = log.errors;
  }
  if (!model || !rejected.empty())
    f.Fail(path, "urdfdom rejects the URDF: " + (rejected.empty() ? std::string("no model") : rejected), "",
           "a URDF that urdfdom accepts");
  return model;
}

// Mass, centre of mass and inertia about it of a link's <inertial>, in the body frame and the
// model's units.
std::tuple<double, Vec3, Mat3> Inertial(const urdf::Link& link, const Frame& X, const std::string& at,
                                         const UnitSystem& units, const Failer& f) {
  const double L = units.length_in_m, M = units.mass_in_kg;  // SI -> model units: divide
  const urdf::Inertial& inl = *link.inertial;
  const Frame C = X * ToFrame(inl.origin);
  Mat3 I;  // URDF's ixy is the matrix entry, -sum m x y: the model's own convention
  I << inl.ixx, inl.ixy, inl.ixz, inl.ixy, inl.iyy, inl.iyz, inl.ixz, inl.iyz, inl.izz;
  if (!std::isfinite(inl.mass) || inl.mass <= 0)
    f.Fail(at, "<inertial><mass> must be positive", Num(inl.mass),
           "a mass > 0 [kg] (a link without mass is an attachment point: leave out <inertial>)");
  const std::string problem = InertiaProblem(I);
  if (!problem.empty())
    f.Fail(at, "<inertial><inertia> is not a physical inertia matrix", problem + " [kg m^2]", kPhysicalInertia);
  return std::tuple{inl.mass / M, Vec3(C.p / L), Mat3(C.R * I * C.R.transpose() / (M * L * L))};
}

// A link's <visual> meshes, posed in the body frame.
void AddVisuals(const urdf::Link& link, const Frame& X, const std::string& at, const std::string& path,
                double L, const Failer& f, UrdfRigidParts& out) {
  for (const auto& v : link.visual_array) {
    if (!v || !v->geometry || v->geometry->type != urdf::Geometry::MESH) continue;
    const auto& mesh = static_cast<const urdf::Mesh&>(*v->geometry);
    std::string file = mesh.filename;
    if (file.rfind("package://", 0) == 0)
      f.Fail(at, "<visual><mesh> package:// URIs are not resolved", file,
             "a path relative to the URDF file, an absolute path or file://");
    if (file.rfind("file://", 0) == 0) file = file.substr(7);
    const Frame V = X * ToFrame(v->origin);
    out.meshes.push_back({link.name, (std::filesystem::path(path).parent_path() / file).lexically_normal().string(),
                          Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z) / L, V.p / L, V.R});
  }
}

// A link other than the root: an attachment point, and a lumped mass when it has an <inertial>.
void AddPart(const urdf::Link& link, const Frame& X, const std::string& at, const std::string& root_name,
             const UnitSystem& units, const SourceLocation& where, const Failer& f, UrdfRigidParts& out) {
  if (!X.p.allFinite()) f.Fail(at, "position is not finite", "", "finite joint origins");
  out.points.push_back({link.name, X.p / units.length_in_m});
  if (!link.inertial) return;
  const Vec3 offset = ToFrame(link.inertial->origin).p;
  if (offset.norm() > 0)
    f.Fail(at, "<inertial><origin> xyz must be zero on a link other than the root",
           Num(offset.x()) + " " + Num(offset.y()) + " " + Num(offset.z()),
           "0 0 0: put the link's frame at its centre of mass (the joint origin)");
  const auto [m, c, I] = Inertial(link, X, at, units, f);
  out.lumped_masses.push_back({link.name, link.name, m, root_name, where});
  out.body.inertia += I;  // its own rotational inertia, exact for a part of the rigid body
}

}  // namespace

UrdfRigidParts ReadUrdfRigidParts(const std::string& path, const UnitSystem& units, const SourceLocation& where,
                                  const std::string& key) {
  const Failer f(path, where, key);
  const std::string xml = ReadText(path, f);
  CheckXmlSize(xml, path, f);
  // urdfdom's tinyxml says what is wrong with malformed XML but not where: parse it here first.
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    f.Fail(path + ":" + std::to_string(doc.ErrorRow()) + ":" + std::to_string(doc.ErrorCol()),
           std::string("malformed XML: ") + doc.ErrorDesc(), "", "well-formed XML");
  const urdf::ModelInterfaceSharedPtr model = ParseModel(xml, path, f);
  const auto lines = ElementLines(doc);

  UrdfRigidParts out;
  const urdf::LinkConstSharedPtr root = model->getRoot();
  const std::string root_at = f.Element(lines, "link", root->name);
  if (!root->inertial)
    f.Fail(root_at, "the root link is the reference body and needs an <inertial>", "", "<inertial> with mass and inertia");
  out.body.name = root->name;
  std::tie(out.body.mass, out.body.center_of_mass, out.body.inertia) = Inertial(*root, Frame{}, root_at, units, f);

  // Breadth first from the root, each link with its frame in the body frame.
  std::vector<std::pair<urdf::LinkConstSharedPtr, Frame>> links{{root, Frame{}}};
  for (std::size_t i = 0; i < links.size(); ++i) {
    const auto [link, X] = links[i];
    const std::string at = f.Element(lines, "link", link->name);
    if (link != root) AddPart(*link, X, at, root->name, units, where, f, out);
    AddVisuals(*link, X, at, path, units.length_in_m, f, out);
    for (const auto& j : link->child_joints) {
      static const char* const kTypes[] = {"unknown", "revolute", "continuous", "prismatic", "floating", "planar", "fixed"};
      if (j->type != urdf::Joint::FIXED)
        f.Fail(f.Element(lines, "joint", j->name), "only fixed joints are allowed", kTypes[j->type],
               "fixed: the rigid parts are one rigid body; flexible parts are members");
      links.emplace_back(model->getLink(j->child_link_name), X * ToFrame(j->parent_to_joint_origin_transform));
    }
  }
  return out;
}

}  // namespace scole::io::detail

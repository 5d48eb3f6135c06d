#include "scole/io/model_file.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include "inertia_check.hpp"
#include "urdf_reader.hpp"
#include "yaml_reader.hpp"

namespace scole::io {
namespace {

using detail::YamlReader;
using model::ConnectionSpec;
using model::ConnectionType;

// What a point or body name may be, for error messages: with rigid parts from a URDF its links
// count too.
std::string PointNames(const model::ModelSpec& m) {
  return m.rigid_parts_urdf.empty() ? "a name under 'points'" : "a name under 'points' or a link of " + m.rigid_parts_urdf;
}
std::string BodyNames(const model::ModelSpec& m) {
  return m.rigid_parts_urdf.empty() ? "a name under 'bodies'" : "the root link of " + m.rigid_parts_urdf;
}

fe::BeamSection ReadSection(const YamlReader& r) {
  r.ExpectMap({"EA", "EI", "EI_y", "EI_z", "GJ", "mass_per_length", "Ixx_per_m", "source"});
  fe::BeamSection s;
  s.EA = r["EA"].Positive();
  if (r.Has("EI")) {
    if (r.Has("EI_y") || r.Has("EI_z")) r["EI"].Fail("give either EI or EI_y and EI_z, not both");
    s.EI_y = s.EI_z = r["EI"].Positive();
  } else {
    s.EI_y = r["EI_y"].Positive();
    s.EI_z = r["EI_z"].Positive();
  }
  s.GJ = r["GJ"].Positive();
  s.mass_per_length = r["mass_per_length"].Positive();
  // Required and > 0: without it the torsion DOFs carry no mass and M is singular.
  s.polar_gyration_sq = r["Ixx_per_m"].Positive();
  return s;
}

Mat3 ReadInertia(const YamlReader& r) {
  r.ExpectMap({"xx", "yy", "zz", "xy", "xz", "yz"});
  Mat3 I;
  const double xy = r.Get("xy", 0.0), xz = r.Get("xz", 0.0), yz = r.Get("yz", 0.0);
  I << r["xx"].Positive(true), xy, xz, xy, r["yy"].Positive(true), yz, xz, yz, r["zz"].Positive(true);
  const std::string problem = detail::InertiaProblem(I);
  if (!problem.empty())
    r.Fail("not a physical inertia matrix (principal moments must be >= 0 and satisfy the triangle inequality)",
           problem, detail::kPhysicalInertia);
  return I;
}

ConnectionSpec ReadConnection(const YamlReader& r, bool is_joint, const model::ModelSpec& m) {
  if (is_joint)
    r.ExpectMap({"point", "body", "type", "free_rotations", "yaw_swivel"});
  else
    r.ExpectMap({"point", "type", "free_rotations", "yaw_swivel"});
  ConnectionSpec c;
  c.where = r.where();
  c.point = r["point"].AsString();
  if (!m.FindPoint(c.point)) r["point"].Fail("unknown point", c.point, PointNames(m));
  if (is_joint) {
    c.body = r["body"].AsString();
    if (!m.FindBody(c.body)) r["body"].Fail("unknown body", c.body, BodyNames(m));
  }
  const std::string type = r["type"].AsChoice({"clamp", "pin", "universal"});
  if (type == "pin") {
    c.type = ConnectionType::kPin;
    c.free = {true, true, true};
  } else if (type == "universal") {
    c.type = ConnectionType::kUniversal;
    const YamlReader fr = r["free_rotations"];
    for (const auto& a : fr.AsStrings()) {
      if (a == "x") c.free[0] = true;
      else if (a == "y") c.free[1] = true;
      else if (a == "z") c.free[2] = true;
      else fr.Fail("unknown rotation axis", a, "x, y, z");
    }
  } else if (r.Has("free_rotations")) {
    r["free_rotations"].Fail("only a universal joint has free rotations", "", "remove the key or use type: universal");
  }
  if (r.Get("yaw_swivel", false)) c.free[2] = true;  // a swivel frees the rotation about z0
  return c;
}

// Every appendage member must hang on the reference body through a chain of members; a loose
// part has a singular stiffness (it would float away) and is rejected here, with its name.
void CheckConnected(const model::ModelSpec& m, const YamlReader& members) {
  std::map<std::string, std::string> parent;
  // Union-find without recursion (a chain of 10^5 members would be as deep).
  const auto find = [&](const std::string& a) {
    std::string root = a;
    for (auto it = parent.find(root); it != parent.end() && it->second != root; it = parent.find(root)) root = it->second;
    parent[root] = root;
    for (std::string x = a; x != root;) {  // path compression
      std::string& up = parent[x];
      x = std::exchange(up, root);
    }
    return root;
  };
  auto in_suspension = [&](const std::string& n) {
    return m.suspension && m.suspension->members[0] == n;
  };
  for (const auto& mm : m.members)
    if (!in_suspension(mm.name)) parent[find(mm.from)] = find(mm.to);
  const auto& body = *m.FindBody(m.reference_body);
  std::set<std::string> held;
  for (const auto& a : body.attached) held.insert(find(a));
  for (std::size_t i = 0; i < m.members.size(); ++i) {
    const auto& mm = m.members[i];
    if (in_suspension(mm.name)) continue;
    if (!held.count(find(mm.from)))
      members.At(i).Fail("member is not connected to the reference body through members and attached points",
                         mm.name, "members whose chain reaches a point in bodies[].attached");
  }
  for (const auto& l : m.lumped_masses)
    if (l.body.empty() && !held.count(find(l.point)))
      throw InputError(l.where, "lumped_masses[" + std::to_string(&l - m.lumped_masses.data()) + "].point",
                       "lumped mass '" + l.name + "' sits on a point no appendage member reaches",
                       l.point, "a member end point, or give 'body' to put it on the rigid body");
}


std::vector<std::string> ReadAttached(const YamlReader& at, const model::ModelSpec& m) {
  std::vector<std::string> names = at.AsStrings();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (!m.FindPoint(names[k])) at.At(k).Fail("unknown point", names[k], PointNames(m));
  return names;
}

void ReadBodies(const YamlReader& bodies, model::ModelSpec& m) {
  bodies.ExpectSequence();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const YamlReader b = bodies.At(i);
    b.ExpectMap({"name", "mass", "center_of_mass", "inertia", "attached", "source"});
    model::RigidBodySpec rb;
    rb.where = b.where();
    rb.name = b["name"].AsString();
    rb.mass = b["mass"].Positive();
    rb.center_of_mass = b["center_of_mass"].AsVec3();
    rb.inertia = ReadInertia(b["inertia"]);
    if (b.Has("attached")) rb.attached = ReadAttached(b["attached"], m);
    m.bodies.push_back(rb);
  }
  if (m.bodies.empty()) bodies.Fail("at least one rigid body is needed (the reference body)");
  if (m.bodies.size() > 1)
    bodies.At(1).Fail("only one rigid body (the reference body) is supported; carry further parts as lumped masses");
}

// rigid_parts: {urdf: FILE, attached: [...]}: the reference body, its lumped masses, points and
// visual meshes from a URDF file (SI by definition), converted to the model's units. The URDF's
// points and lumped masses come in addition to the YAML's; a name given in both is an error.
void ReadRigidParts(const YamlReader& r, const YamlReader& points, model::ModelSpec& m) {
  r.ExpectMap({"urdf", "attached", "source"});
  const YamlReader u = r["urdf"];
  m.rigid_parts_urdf = detail::Resolve(r.file(), u.AsString());
  detail::UrdfRigidParts parts = detail::ReadUrdfRigidParts(m.rigid_parts_urdf, m.units, u.where(), u.path());
  for (const auto& p : parts.points) {
    if (m.FindPoint(p.name))
      points[p.name].Fail("point given twice: under 'points' and as a link of " + m.rigid_parts_urdf, p.name,
                          "each name once");
    m.points.push_back(p);
  }
  parts.body.where = r.where();
  if (r.Has("attached")) parts.body.attached = ReadAttached(r["attached"], m);
  m.bodies.push_back(parts.body);
  m.lumped_masses = parts.lumped_masses;
  m.visual_meshes = parts.meshes;
}

}  // namespace

namespace {

void ReadUnitsAndMesh(const YamlReader& root, model::ModelSpec& m) {
  const YamlReader units = root["units"];
  const std::string un = units.AsString();
  const UnitSystem* us = FindUnitSystem(un);
  if (!us) units.Fail("unknown unit system", un, KnownUnitSystems());
  m.units = *us;
  if (!root.Has("mesh")) return;
  const YamlReader mesh = root["mesh"];
  mesh.ExpectMap({"refinement"});
  m.refinement = mesh.Get("refinement", 1);
  if (m.refinement < 1 || m.refinement > 64)
    mesh["refinement"].Fail("out of range", std::to_string(m.refinement), "an integer from 1 to 64");
}

model::MemberSpec ReadMember(const YamlReader& r, const model::ModelSpec& m, std::set<std::string>& names) {
  r.ExpectMap({"name", "group", "from", "to", "section", "elements", "reference"});
  model::MemberSpec mm;
  mm.where = r.where();
  mm.name = r["name"].AsString();
  if (!names.insert(mm.name).second) r["name"].Fail("duplicate member name", mm.name, "a unique name");
  mm.group = r.Get("group", mm.name);
  mm.from = r["from"].AsString();
  mm.to = r["to"].AsString();
  for (const char* k : {"from", "to"}) {
    const std::string p = r[k].AsString();
    if (!m.FindPoint(p)) r[k].Fail("unknown point", p, PointNames(m));
  }
  const Vec3 axis = m.FindPoint(mm.to)->x - m.FindPoint(mm.from)->x;
  if (axis.norm() <= 0) r["to"].Fail("the member has zero length", mm.to, "two distinct points");
  mm.section = r["section"].AsString();
  if (!m.FindSection(mm.section)) r["section"].Fail("unknown section", mm.section, "a name under 'sections'");
  mm.elements = r.Get("elements", 1);
  if (mm.elements < 1 || mm.elements > 1000)
    r["elements"].Fail("out of range", std::to_string(mm.elements), "an integer from 1 to 1000");
  if (r.Has("reference")) {
    const Vec3 ref = r["reference"].AsVec3();
    if (ref.cross(axis.normalized()).norm() < 1e-6 * ref.norm() || ref.norm() == 0)
      r["reference"].Fail("parallel to the member (or zero)", "", "a vector not parallel to the member");
    mm.reference = ref;
  }
  return mm;
}

model::LumpedMassSpec ReadLumpedMass(const YamlReader& r, const model::ModelSpec& m, std::set<std::string>& names) {
  r.ExpectMap({"name", "point", "mass", "body", "source"});
  model::LumpedMassSpec l;
  l.where = r.where();
  l.name = r["name"].AsString();
  if (!names.insert(l.name).second)
    r["name"].Fail("duplicate lumped mass name", l.name,
                   m.rigid_parts_urdf.empty() ? "a unique name"
                                              : "a unique name (the links of " + m.rigid_parts_urdf +
                                                    " with <inertial> are lumped masses too)");
  l.point = r["point"].AsString();
  if (!m.FindPoint(l.point)) r["point"].Fail("unknown point", l.point, PointNames(m));
  l.mass = r["mass"].Positive();
  l.body = r.Get("body", std::string());
  if (!l.body.empty() && !m.FindBody(l.body)) r["body"].Fail("unknown body", l.body, BodyNames(m));
  return l;
}

model::SuspensionSpec ReadSuspension(const YamlReader& s, const model::ModelSpec& m) {
  s.ExpectMap({"members", "support", "joint", "placement", "joint_height"});
  model::SuspensionSpec sp;
  const YamlReader sm = s["members"];
  sp.members = sm.AsStrings();
  if (sp.members.size() != 1) sm.Fail("the suspension is one cable member", std::to_string(sp.members.size()) + " members", "a list of one member name");
  sp.support = ReadConnection(s["support"], false, m);
  sp.joint = ReadConnection(s["joint"], true, m);
  if (sp.joint.body != m.reference_body)
    s["joint"]["body"].Fail("the suspension joint must be on the reference body", sp.joint.body, m.reference_body);
  const model::MemberSpec* cable = nullptr;
  for (const auto& mm : m.members)
    if (mm.name == sp.members[0]) cable = &mm;
  if (!cable) sm.At(0).Fail("unknown member", sp.members[0], "a name under 'members'");
  const bool ends_ok = (cable->from == sp.support.point && cable->to == sp.joint.point) ||
                       (cable->to == sp.support.point && cable->from == sp.joint.point);
  if (!ends_ok)
    sm.At(0).Fail("the cable must run from the support point to the joint point", cable->from + " -> " + cable->to,
                  sp.support.point + " -> " + sp.joint.point);
  const std::string pl = s.Has("placement") ? s["placement"].AsChoice({"level", "as_given"}) : "level";
  sp.placement = pl == "level" ? model::JointPlacement::kLevel : model::JointPlacement::kAsGiven;
  if (sp.placement == model::JointPlacement::kLevel) sp.joint_height = s["joint_height"].Positive();
  return sp;
}

}  // namespace

model::ModelSpec LoadModel(const std::string& path) { return LoadModel(path, ReadModelText(path)); }

std::string ReadModelText(const std::string& path) { return detail::ReadYamlText(path); }

model::ModelSpec LoadModel(const std::string& path, const std::string& text) { return LoadModel(path, text, {}); }

std::string ResolvedModelText(const std::string& path, const std::string& text,
                              const std::vector<ConfigOverride>& overrides) {
  YAML::Node tree = YamlReader::FromText(path, text, overrides).node();
  if (tree.IsMap() && tree["rigid_parts"] && tree["rigid_parts"].IsMap()) {
    YAML::Node urdf = tree["rigid_parts"]["urdf"];
    if (urdf && urdf.IsScalar())
      urdf = std::filesystem::absolute(detail::Resolve(path, urdf.Scalar())).lexically_normal().string();
  }
  YAML::Emitter e;
  e << tree;
  return std::string(e.c_str()) + "\n";
}

model::ModelSpec LoadModel(const std::string& path, const std::string& text,
                           const std::vector<ConfigOverride>& overrides) {
  const YamlReader root = YamlReader::FromText(path, text, overrides);
  root.ExpectMap({"name", "units", "description", "source", "mesh", "points", "sections", "members",
                  "bodies", "rigid_parts", "lumped_masses", "reference_body", "suspension"});
  model::ModelSpec m;
  m.file = path;
  m.name = root["name"].AsString();
  ReadUnitsAndMesh(root, m);
  for (const auto& [name, p] : root["points"].Items()) m.points.push_back({name, p.AsVec3()});
  for (const auto& [name, s] : root["sections"].Items()) m.sections.push_back({name, ReadSection(s)});
  if (root.Has("rigid_parts")) {
    if (root.Has("bodies"))
      root["bodies"].Fail("the reference body is given twice: under 'bodies' and by rigid_parts.urdf", "",
                          "one of 'bodies', 'rigid_parts'");
    ReadRigidParts(root["rigid_parts"], root["points"], m);
  } else {
    ReadBodies(root["bodies"], m);
  }
  m.reference_body = root.Get("reference_body", m.bodies.front().name);
  if (!m.FindBody(m.reference_body))
    root["reference_body"].Fail("unknown body", m.reference_body, BodyNames(m));
  const YamlReader members = root["members"];
  members.ExpectSequence();
  std::set<std::string> member_names;
  for (std::size_t i = 0; i < members.size(); ++i) m.members.push_back(ReadMember(members.At(i), m, member_names));
  if (root.Has("lumped_masses")) {
    const YamlReader lm = root["lumped_masses"];
    lm.ExpectSequence();
    std::set<std::string> names;  // with the URDF's lumped masses
    for (const auto& l : m.lumped_masses) names.insert(l.name);
    for (std::size_t i = 0; i < lm.size(); ++i) m.lumped_masses.push_back(ReadLumpedMass(lm.At(i), m, names));
  }
  if (root.Has("suspension")) m.suspension = ReadSuspension(root["suspension"], m);
  CheckConnected(m, members);
  return m;
}

}  // namespace scole::io

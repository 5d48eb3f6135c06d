// Rigid parts from a URDF (rigid_parts.urdf, src/io/urdf_reader.cpp): data/models/scole-urdf.yaml
// against the YAML-only data/models/scole.yaml, the frames, units and meshes of small URDFs, and
// the errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/io/model_file.hpp"
#include "scole/model/modes.hpp"
#include "scole/model/spacecraft.hpp"
#include "scole/model/statics.hpp"

namespace scole::io {
namespace {

using test::ScratchDir;
using test::SourcePath;

struct ScoleBoth {
  model::ModelSpec yaml = LoadModel(SourcePath("data/models/scole.yaml"));
  model::ModelSpec urdf = LoadModel(SourcePath("data/models/scole-urdf.yaml"));
};
const ScoleBoth& Scole() {
  static const ScoleBoth s;
  return s;
}

// Tolerances. The URDF holds the YAML's numbers converted to SI: lengths as exact decimals
// (ft x 0.3048 has 8 decimals), masses and inertias to 15 significant digits (rounding
// <= 5e-16 relative); reading them back divides by 0.3048 and 14.59... (1 ulp each). So every
// number of the model agrees to a few 1e-16 relative, and sums of them to about 1e-15 of their
// largest term (measured: 5e-16 for the plate's mass and inertia, 3e-16 for the total mass and
// I_B). kSpec = 1e-14 relative leaves a factor 10 or more.
constexpr double kSpec = 1e-14;

TEST(io_UrdfScole, RigidPartsEqualTheYamlOnes) {
  const auto& [y, u] = Scole();
  EXPECT_EQ(u.rigid_parts_urdf, SourcePath("data/models/scole.urdf"));
  EXPECT_EQ(u.reference_body, "shuttle");
  ASSERT_EQ(u.bodies.size(), 1u);
  const model::RigidBodySpec &by = y.bodies[0], &bu = u.bodies[0];
  EXPECT_EQ(bu.name, by.name);
  EXPECT_NEAR(bu.mass, by.mass, kSpec * by.mass);
  EXPECT_EQ(bu.center_of_mass, by.center_of_mass);  // O, exactly zero in both
  EXPECT_LT((bu.inertia - by.inertia).norm(), kSpec * by.inertia.norm());
  EXPECT_EQ(bu.attached, by.attached);
  // Every point and lumped mass of scole.yaml is in the URDF model, from either file.
  EXPECT_EQ(u.points.size(), y.points.size());
  for (const auto& p : y.points) {
    const model::PointSpec* q = u.FindPoint(p.name);
    ASSERT_NE(q, nullptr) << p.name;
    EXPECT_LT((q->x - p.x).norm(), kSpec * std::max(1.0, p.x.norm())) << p.name;
  }
  ASSERT_EQ(u.lumped_masses.size(), y.lumped_masses.size());
  for (const auto& l : y.lumped_masses) {
    const auto it = std::find_if(u.lumped_masses.begin(), u.lumped_masses.end(),
                                 [&](const model::LumpedMassSpec& k) { return k.name == l.name; });
    ASSERT_NE(it, u.lumped_masses.end()) << l.name;
    EXPECT_EQ(it->point, l.point);
    EXPECT_EQ(it->body, l.body);
    EXPECT_NEAR(it->mass, l.mass, kSpec * l.mass) << l.name;
  }
  // The plate's picture: the mesh file exists, its ft coordinates scale to ft (0.3048 / 0.3048).
  ASSERT_EQ(u.visual_meshes.size(), 1u);
  const model::VisualMeshSpec& v = u.visual_meshes[0];
  EXPECT_EQ(v.link, "shuttle");
  EXPECT_EQ(v.file, SourcePath("data/models/shuttle-plate.obj"));
  EXPECT_TRUE(std::filesystem::exists(v.file));
  EXPECT_LT((v.scale - Vec3::Ones()).norm(), 1e-15);
  EXPECT_TRUE(y.visual_meshes.empty());
}

TEST(io_UrdfScole, SameMassPropertiesAsTheYamlModel) {
  const auto& [y, u] = Scole();
  const model::MassProperties my = model::Spacecraft::Build(y, {}).Mass();
  const model::MassProperties mu = model::Spacecraft::Build(u, {}).Mass();
  // kSpec, with the spacecraft's own sums (about 50 terms: body, masses, elements) on top; the
  // centre of mass is compared against the structure's size (10 ft), as its components are
  // small differences of large moments.
  EXPECT_NEAR(mu.mass, my.mass, kSpec * my.mass);
  EXPECT_LT((mu.center_of_mass - my.center_of_mass).norm(), kSpec * 10.0);
  const Vec3 B = y.FindPoint("B")->x;
  const Mat3 Iy = my.InertiaAbout(B), Iu = mu.InertiaAbout(B);
  EXPECT_LT((Iu - Iy).cwiseAbs().maxCoeff(), kSpec * Iy.norm()) << (Iu - Iy);
}

std::vector<double> Sorted(const Vec& v) {
  std::vector<double> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end());
  return s;
}

// Frequencies of the two models: the matrices differ by the ~1e-15 above, which moves an
// eigenvalue by as much relative (a few hundred times more for the laboratory rocking modes,
// the small remainder of gravity terms 300 times larger), and the iterative eigen solver adds
// its own convergence error. Measured: 3e-13 (space) and 1.3e-12 (laboratory) at worst; 1e-9
// is far above both and far below any physical difference. Rigid modes are zero to round-off of
// an O(1e6) stiffness in both: compared against 1e-4 Hz, as in tests/model/scole_test.cpp.
void ExpectSameFrequencies(const Vec& fy, const Vec& fu) {
  const std::vector<double> a = Sorted(fy), b = Sorted(fu);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i]) < 1e-4) {
      EXPECT_LT(std::abs(b[i]), 1e-4) << "mode " << i + 1;
      continue;
    }
    EXPECT_NEAR(b[i], a[i], 1e-9 * a[i]) << "mode " << i + 1;
  }
}

TEST(io_UrdfScole, SameFrequenciesInSpace) {
  const auto& [y, u] = Scole();
  const model::Spacecraft sy = model::Spacecraft::Build(y, {}), su = model::Spacecraft::Build(u, {});
  ExpectSameFrequencies(model::ComputeModes(sy, sy.K_elastic(), 16).frequencies_hz,
                        model::ComputeModes(su, su.K_elastic(), 16).frequencies_hz);
}

TEST(io_UrdfScole, SameFrequenciesInTheLaboratory) {
  const auto& [y, u] = Scole();
  auto lab = [](const model::ModelSpec& m) {
    const double g = m.units.standard_gravity;
    const model::Spacecraft sc = model::Spacecraft::Build(m, {true, g});
    const model::GravityEquilibrium eq = model::SolveGravityEquilibrium(sc, g);
    return model::ComputeModes(sc, model::LinearizedStiffness(sc, eq), 20).frequencies_hz;
  };
  ExpectSameFrequencies(lab(y), lab(u));
}

// --- small URDFs --------------------------------------------------------------------------------

// A model around `urdf` (written next to it as hub.urdf): a 2-m boom from the attached link A.
class io_UrdfModel : public ScratchDir {
 protected:
  std::string Model(const std::string& urdf, const std::string& units = "SI", const std::string& extra = "") {
    Write("hub.urdf", urdf);
    return Write("model.yaml", "name: hub\nunits: " + units +
                                   "\nrigid_parts: {urdf: hub.urdf, attached: [A]}\n"
                                   "points:\n  T: [0, 0, -2.5]\n"
                                   "sections:\n  tube: {EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}\n"
                                   "members:\n  - {name: boom, from: A, to: T, section: tube, elements: 2}\n" +
                                   extra);
  }
  /// The InputError LoadModel throws, with nothing printed on stderr meanwhile.
  std::string Error(const std::string& model_path) {
    ::testing::internal::CaptureStderr();
    std::string what;
    try {
      LoadModel(model_path);
    } catch (const InputError& e) {
      what = e.what();
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "urdfdom printed";
    EXPECT_FALSE(what.empty()) << "accepted";
    return what;
  }
};

const std::string kHub = R"(<robot name="hub">
  <link name="hub">
    <inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <link name="A"/>
  <joint name="a" type="fixed"><parent link="hub"/><child link="A"/><origin xyz="0 0 -0.5"/></joint>
</robot>
)";

TEST_F(io_UrdfModel, FramesCompose) {
  // The body's inertial frame turned 90 deg about z; a chain hub -> P (turned 90 deg about z,
  // 1 m along x) -> Q (1 m along the turned x, i.e. along y) carrying 2 kg and a mesh.
  const std::string urdf = R"(<robot name="r">
  <link name="hub">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/><mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.5"/></inertial>
  </link>
  <link name="A"/>
  <joint name="a" type="fixed"><parent link="hub"/><child link="A"/><origin xyz="0 0 -0.5"/></joint>
  <link name="P"/>
  <joint name="p" type="fixed"><parent link="hub"/><child link="P"/><origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/></joint>
  <link name="Q">
    <inertial><mass value="2"/><inertia ixx="0.5" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.5"/></inertial>
    <visual><origin xyz="0 0 0.25"/><geometry><mesh filename="file://meshes/q.stl" scale="2 2 2"/></geometry></visual>
    <visual><geometry><box size="1 1 1"/></geometry></visual>
  </link>
  <joint name="q" type="fixed"><parent link="P"/><child link="Q"/><origin xyz="1 0 0"/></joint>
</robot>
)";
  const model::ModelSpec m = LoadModel(Model(urdf));
  const model::RigidBodySpec& b = m.bodies[0];
  EXPECT_EQ(m.reference_body, "hub");
  EXPECT_LT((b.center_of_mass - Vec3(0.1, 0, 0)).norm(), 1e-15);
  // The hub's principal axes turned about z: xx and yy swap, diag(2, 1, 2.5). Q's own inertia,
  // diag(0.5, 0, 0.5) in Q's frame (turned the same way), is diag(0, 0.5, 0.5) in the body's
  // and adds to the body's: Q is a part of the rigid body.
  EXPECT_LT((b.inertia - Vec3(2, 1.5, 3).asDiagonal().toDenseMatrix()).norm(), 1e-14) << b.inertia;
  EXPECT_LT((m.FindPoint("P")->x - Vec3(1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((m.FindPoint("Q")->x - Vec3(1, 1, 0)).norm(), 1e-15);
  ASSERT_EQ(m.lumped_masses.size(), 1u);
  EXPECT_EQ(m.lumped_masses[0].name, "Q");
  EXPECT_EQ(m.lumped_masses[0].point, "Q");
  EXPECT_EQ(m.lumped_masses[0].body, "hub");
  EXPECT_EQ(m.lumped_masses[0].mass, 2.0);
  // Meshes only (the box is not kept), resolved against the URDF's directory, placed in the
  // body frame.
  ASSERT_EQ(m.visual_meshes.size(), 1u);
  const model::VisualMeshSpec& v = m.visual_meshes[0];
  EXPECT_EQ(v.link, "Q");
  EXPECT_EQ(v.file, (dir_ / "meshes/q.stl").string());
  EXPECT_EQ(v.scale, Vec3(2, 2, 2));
  EXPECT_LT((v.position - Vec3(1, 1, 0.25)).norm(), 1e-15);
  EXPECT_LT((v.rotation - Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix()).norm(), 1e-15);
}

TEST_F(io_UrdfModel, FeetAndSlugsConvertExactly) {
  const std::string urdf = R"(<robot name="r">
  <link name="hub">
    <inertial><origin xyz="0.3048 0 0"/><mass value="14.593902937206362"/>
      <inertia ixx="1.3558179483314003" ixy="0" ixz="0" iyy="1.3558179483314003" iyz="0" izz="1.3558179483314003"/></inertial>
    <visual><geometry><mesh filename="plate.obj" scale="0.3048 0.3048 0.3048"/></geometry></visual>
  </link>
  <link name="A"/>
  <joint name="a" type="fixed"><parent link="hub"/><child link="A"/><origin xyz="0 0 -0.6096"/></joint>
</robot>
)";
  const model::ModelSpec m = LoadModel(Model(urdf, "ft-slug-s"));
  const model::RigidBodySpec& b = m.bodies[0];
  // 1 slug, 1 ft, 1 slug ft^2 (the file has 17 digits): 1 ulp of the division.
  EXPECT_NEAR(b.mass, 1.0, 2e-16);
  EXPECT_NEAR(b.center_of_mass.x(), 1.0, 2e-16);
  EXPECT_NEAR(b.inertia(0, 0), 1.0, 4e-16);
  EXPECT_NEAR(m.FindPoint("A")->x.z(), -2.0, 4e-16);
  EXPECT_NEAR(m.visual_meshes[0].scale.x(), 1.0, 2e-16);
}

TEST_F(io_UrdfModel, ErrorsNameTheUrdfTheLinkAndTheValue) {
  auto with = [&](const std::string& from, const std::string& to) {
    std::string u = kHub;
    u.replace(u.find(from), from.size(), to);
    return Error(Model(u));
  };
  auto has = [](const std::string& what, const std::string& part) {
    return what.find(part) != std::string::npos;
  };
  const std::string hub = (dir_ / "hub.urdf").string();
  std::string e = with("<link name=\"A\"/>", "<link name=\"A\">");  // never closed
  EXPECT_TRUE(has(e, "model.yaml:3:") && has(e, "key 'rigid_parts.urdf': " + hub + ":")) << e;
  EXPECT_TRUE(has(e, "malformed XML")) << e;
  e = with("<joint name=\"a\"", "<link name=\"B\"/><joint name=\"a\"");  // two roots
  EXPECT_TRUE(has(e, hub + ": urdfdom rejects the URDF: Failed to find root link: Two root links found")) << e;
  e = with("<mass value=\"10\"/>", "<mass value=\"ten\"/>");  // urdfdom logs it and goes on
  EXPECT_TRUE(has(e, "urdfdom rejects the URDF: Inertial: mass [ten] is not a float")) << e;
  e = with("<mass value=\"10\"/>", "<mass value=\"-10\"/>");
  EXPECT_TRUE(has(e, hub + ":2: link 'hub': <inertial><mass> must be positive (got '-10'; allowed: a mass > 0 [kg]"))
      << e;
  e = with("ixy=\"0\"", "ixy=\"3\"");
  EXPECT_TRUE(has(e, "link 'hub': <inertial><inertia> is not a physical inertia matrix (got 'principal moments -2"))
      << e;
  e = with("type=\"fixed\"", "type=\"continuous\"");
  EXPECT_TRUE(has(e, hub + ":6: joint 'a': only fixed joints are allowed (got 'continuous'")) << e;
  e = with("<link name=\"hub\">\n", "<link name=\"hub\">\n<visual><geometry><mesh filename=\"package://p/m.stl\"/></geometry></visual>\n");
  EXPECT_TRUE(has(e, "package:// URIs are not resolved (got 'package://p/m.stl'")) << e;
  e = with("<link name=\"A\"/>", "<link name=\"A\"><inertial><origin xyz=\"0 0 1\"/><mass value=\"1\"/>"
                                 "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>");
  EXPECT_TRUE(has(e, "link 'A': <inertial><origin> xyz must be zero on a link other than the root")) << e;
  e = with("<inertial><mass value=\"10\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>", "");
  EXPECT_TRUE(has(e, "link 'hub': the root link is the reference body and needs an <inertial>")) << e;

  std::filesystem::remove(dir_ / "hub.urdf");
  e = Error(Write("missing.yaml", "name: x\nunits: SI\nrigid_parts: {urdf: nowhere.urdf}\npoints: {}\nsections: {}\n"));
  EXPECT_TRUE(has(e, "missing.yaml:3:21: key 'rigid_parts.urdf': " + (dir_ / "nowhere.urdf").string() +
                         ": cannot open the URDF file")) << e;
}

TEST_F(io_UrdfModel, YamlNamesCheckedAgainstTheUrdf) {
  auto has = [](const std::string& what, const std::string& part) {
    return what.find(part) != std::string::npos;
  };
  const std::string hub = (dir_ / "hub.urdf").string();
  // A member end that is neither a YAML point nor a link.
  std::string e = Error(Model(kHub, "SI", "  - {name: stub, from: T, to: C, section: tube}\n"));
  EXPECT_TRUE(has(e, "key 'members[1].to': unknown point (got 'C'; allowed: a name under 'points' or a link of " + hub))
      << e;
  e = Error(Model(kHub, "SI", "reference_body: plate\n"));
  EXPECT_TRUE(has(e, "unknown body (got 'plate'; allowed: the root link of " + hub)) << e;
  // Names given in both files.
  std::string u = kHub;
  u.replace(u.find("<link name=\"A\"/>"), 16,
            "<link name=\"A\"/><link name=\"tip\"><inertial><mass value=\"1\"/>"
            "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>"
            "<joint name=\"t\" type=\"fixed\"><parent link=\"A\"/><child link=\"tip\"/></joint>");
  e = Error(Model(u, "SI", "lumped_masses:\n  - {name: tip, point: T, mass: 1}\n"));
  EXPECT_TRUE(has(e, "key 'lumped_masses[0].name': duplicate lumped mass name (got 'tip'")) << e;
  Write("hub.urdf", kHub);
  e = Error(Write("twice.yaml", "name: x\nunits: SI\nrigid_parts: {urdf: hub.urdf}\npoints:\n  A: [0, 0, 0]\nsections: {}\n"));
  EXPECT_TRUE(has(e, "twice.yaml:5:6: key 'points.A': point given twice: under 'points' and as a link of " + hub)) << e;
  e = Error(Write("both.yaml", "name: x\nunits: SI\nrigid_parts: {urdf: hub.urdf}\npoints: {}\nsections: {}\nbodies: []\n"));
  EXPECT_TRUE(has(e, "key 'bodies': the reference body is given twice: under 'bodies' and by rigid_parts.urdf")) << e;
}

}  // namespace
}  // namespace scole::io

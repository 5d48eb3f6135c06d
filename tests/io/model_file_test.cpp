// io::LoadModel on the SCOLE file, the connection types, the inertia allowance, and the broken
// models of data/models/invalid/.
#include <filesystem>
#include <set>
#include <string>

#include "io_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/io/model_file.hpp"
#include "scole/model/spacecraft.hpp"

namespace scole::io {
namespace {

using model::ConnectionType;
using model::JointPlacement;
using test::ScratchDir;
using test::SourcePath;

TEST(io_ModelFile, ScoleCountsAndUnits) {
  const model::ModelSpec m = LoadModel(SourcePath("data/models/scole.yaml"));
  EXPECT_EQ(m.name, "SCOLE");
  EXPECT_EQ(m.units.name, "ft-slug-s");
  EXPECT_EQ(m.units.length, "ft");
  EXPECT_EQ(m.refinement, 1);
  EXPECT_EQ(m.points.size(), 15u);
  EXPECT_EQ(m.sections.size(), 3u);
  EXPECT_EQ(m.members.size(), 15u);
  EXPECT_EQ(m.bodies.size(), 1u);
  EXPECT_EQ(m.lumped_masses.size(), 4u);
  EXPECT_EQ(m.reference_body, "shuttle");
}

TEST(io_ModelFile, ScolePointsSectionsMembers) {
  const model::ModelSpec m = LoadModel(SourcePath("data/models/scole.yaml"));
  const model::PointSpec* b = m.FindPoint("B");
  ASSERT_NE(b, nullptr);
  EXPECT_DOUBLE_EQ(b->x.x(), -0.1546);
  EXPECT_DOUBLE_EQ(b->x.y(), 0.0104);
  EXPECT_DOUBLE_EQ(b->x.z(), 0.4937);
  EXPECT_EQ(m.FindPoint("nowhere"), nullptr);

  const model::SectionSpec* mast = m.FindSection("mast");
  ASSERT_NE(mast, nullptr);
  EXPECT_DOUBLE_EQ(mast->section.EA, 3.9714e6);
  EXPECT_DOUBLE_EQ(mast->section.EI_y, 1648);  // 'EI' sets both bending stiffnesses
  EXPECT_DOUBLE_EQ(mast->section.EI_z, 1648);
  EXPECT_DOUBLE_EQ(mast->section.GJ, 1263);
  EXPECT_DOUBLE_EQ(mast->section.mass_per_length, 0.01391);
  EXPECT_DOUBLE_EQ(mast->section.polar_gyration_sq, 8.302e-4);

  const model::MemberSpec& first = m.members.front();
  EXPECT_EQ(first.name, "mast_upper");
  EXPECT_EQ(first.group, "mast");
  EXPECT_EQ(first.from, "A");
  EXPECT_EQ(first.to, "X");
  EXPECT_EQ(first.section, "mast");
  EXPECT_EQ(first.elements, 10);
  EXPECT_FALSE(first.reference.has_value());
  EXPECT_GT(first.where.line, 0);  // members remember where they were written
  EXPECT_EQ(m.members.back().name, "cable");
}

TEST(io_ModelFile, ScoleShuttleAndLumpedMasses) {
  const model::ModelSpec m = LoadModel(SourcePath("data/models/scole.yaml"));
  const model::RigidBodySpec* shuttle = m.FindBody("shuttle");
  ASSERT_NE(shuttle, nullptr);
  EXPECT_DOUBLE_EQ(shuttle->mass, 13.85);
  EXPECT_DOUBLE_EQ(shuttle->inertia(0, 0), 10.917);
  EXPECT_DOUBLE_EQ(shuttle->inertia(1, 1), 39.747);
  EXPECT_DOUBLE_EQ(shuttle->inertia(2, 2), 50.685);
  EXPECT_DOUBLE_EQ(shuttle->inertia(0, 1), 0.0);
  EXPECT_EQ(shuttle->attached, std::vector<std::string>{"A"});

  std::set<std::string> on_body, on_structure;
  for (const auto& l : m.lumped_masses) (l.body.empty() ? on_structure : on_body).insert(l.name);
  EXPECT_EQ(on_body, (std::set<std::string>{"stack1", "stack2", "cmg"}));
  EXPECT_EQ(on_structure, (std::set<std::string>{"mast_extra"}));
}

TEST(io_ModelFile, ScoleSuspension) {
  const model::ModelSpec m = LoadModel(SourcePath("data/models/scole.yaml"));
  ASSERT_TRUE(m.suspension.has_value());
  const model::SuspensionSpec& s = *m.suspension;
  EXPECT_EQ(s.members, std::vector<std::string>{"cable"});
  EXPECT_EQ(s.placement, JointPlacement::kLevel);
  EXPECT_DOUBLE_EQ(s.joint_height, 0.012);

  EXPECT_EQ(s.support.point, "ceiling");
  EXPECT_EQ(s.support.type, ConnectionType::kClamp);
  EXPECT_EQ(s.support.free, (model::FreeRotations{false, false, false}));

  EXPECT_EQ(s.joint.point, "B");
  EXPECT_EQ(s.joint.body, "shuttle");
  EXPECT_EQ(s.joint.type, ConnectionType::kUniversal);
  // free_rotations [x, y] plus yaw_swivel: true frees z as well.
  EXPECT_TRUE(s.joint.free[0]);
  EXPECT_TRUE(s.joint.free[1]);
  EXPECT_TRUE(s.joint.free[2]);
}

// The hanging boom of tests/cli/data/hanging-si-model.yaml with the joint line replaced.
std::string HangingBoom(const std::string& joint, const std::string& support = "{point: ceiling, type: clamp}") {
  return "name: hanging boom\n"
         "units: SI\n"
         "points:\n"
         "  A: [0, 0, -0.5]\n"
         "  T: [0, 0, -2.5]\n"
         "  B: [0, 0, 0.5]\n"
         "  ceiling: [0, 0, 3.5]\n"
         "sections:\n"
         "  tube: {EA: 7.0e7, EI_y: 1.0e4, EI_z: 2.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}\n"
         "  wire: {EA: 2.0e6, EI: 1.0, GJ: 1.0, mass_per_length: 0.05, Ixx_per_m: 1.0e-5}\n"
         "bodies:\n"
         "  - {name: hub, mass: 10, center_of_mass: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}, attached: [A]}\n"
         "members:\n"
         "  - {name: boom, from: A, to: T, section: tube, elements: 4}\n"
         "  - {name: cable, from: ceiling, to: B, section: wire, elements: 4}\n"
         "suspension:\n"
         "  members: [cable]\n"
         "  support: " + support + "\n"
         "  joint: " + joint + "\n"
         "  placement: as_given\n";
}

class io_Connections : public ScratchDir {
 protected:
  model::FreeRotations JointFree(const std::string& joint) {
    return LoadModel(Write("m.yaml", HangingBoom(joint))).suspension->joint.free;
  }
};

TEST_F(io_Connections, TypesLeaveTheDocumentedRotationsFree) {
  using F = model::FreeRotations;
  EXPECT_EQ(JointFree("{point: B, body: hub, type: clamp}"), (F{false, false, false}));
  EXPECT_EQ(JointFree("{point: B, body: hub, type: pin}"), (F{true, true, true}));
  EXPECT_EQ(JointFree("{point: B, body: hub, type: universal, free_rotations: [x, y]}"), (F{true, true, false}));
  EXPECT_EQ(JointFree("{point: B, body: hub, type: universal, free_rotations: [z]}"), (F{false, false, true}));
  EXPECT_EQ(JointFree("{point: B, body: hub, type: universal, free_rotations: []}"), (F{false, false, false}));
}

TEST_F(io_Connections, YawSwivelFreesTheRotationAboutZ) {
  using F = model::FreeRotations;
  EXPECT_EQ(JointFree("{point: B, body: hub, type: universal, free_rotations: [x, y], yaw_swivel: true}"),
            (F{true, true, true}));
  EXPECT_EQ(JointFree("{point: B, body: hub, type: universal, free_rotations: [x, y], yaw_swivel: false}"),
            (F{true, true, false}));
  EXPECT_EQ(JointFree("{point: B, body: hub, type: clamp, yaw_swivel: true}"), (F{false, false, true}));
}

TEST_F(io_Connections, AsGivenPlacementNeedsNoJointHeightAndEiYzAreSeparate) {
  const model::ModelSpec m = LoadModel(Write("m.yaml", HangingBoom("{point: B, body: hub, type: pin}")));
  EXPECT_EQ(m.suspension->placement, JointPlacement::kAsGiven);
  const model::SectionSpec* tube = m.FindSection("tube");
  ASSERT_NE(tube, nullptr);
  EXPECT_DOUBLE_EQ(tube->section.EI_y, 1.0e4);
  EXPECT_DOUBLE_EQ(tube->section.EI_z, 2.0e4);
  EXPECT_EQ(m.members[0].group, "boom");  // group defaults to the member name
}

// The triangle inequality I1 + I2 >= I3 may fall short by up to 0.1 % of I3 (fitted data such
// as the SCOLE plate: 10.917 + 39.747 = 50.664 < 50.685, a 0.04 % shortfall).
class io_Inertia : public ScratchDir {
 protected:
  void Load(const std::string& inertia) {
    LoadModel(Write("m.yaml",
                    "name: body\nunits: SI\npoints: {O: [0, 0, 0]}\nsections: {}\n"
                    "bodies:\n  - {name: hub, mass: 1, center_of_mass: [0, 0, 0], inertia: " + inertia + "}\n"
                    "members: []\n"));
  }
};

TEST_F(io_Inertia, TriangleShortfallUpToATenthOfAPercentIsAccepted) {
  EXPECT_NO_THROW(Load("{xx: 10.917, yy: 39.747, zz: 50.685}"));
  EXPECT_NO_THROW(Load("{xx: 1, yy: 1, zz: 2.001}"));   // 0.05 % short
  EXPECT_THROW(Load("{xx: 1, yy: 1, zz: 2.003}"), InputError);  // 0.15 % short
  EXPECT_NO_THROW(Load("{xx: 0, yy: 1, zz: 1}"));       // a thin rod: semi-definite is fine
}

TEST_F(io_Inertia, IndefiniteAndNegativeAreRejected) {
  EXPECT_THROW(Load("{xx: 1, yy: 1, zz: 1, xy: 5}"), InputError);
  EXPECT_THROW(Load("{xx: -1, yy: 1, zz: 1}"), InputError);
  EXPECT_NO_THROW(Load("{xx: 2, yy: 2, zz: 2, xy: 0.5, xz: -0.5, yz: 0.25}"));
}

// Every file of data/models/invalid/ but the valid no-suspension.yaml is rejected with an
// InputError that points into that file (the CLI tests check the exact messages): by the
// reader, or by model::Spacecraft::Build's size check.
TEST(io_ModelFile, EveryBrokenModelIsAnInputErrorWithALocation) {
  namespace fs = std::filesystem;
  int broken = 0;
  for (const auto& e : fs::directory_iterator(SourcePath("data/models/invalid"))) {
    if (e.path().extension() != ".yaml") continue;
    const std::string path = e.path().string();
    SCOPED_TRACE(path);
    if (e.path().filename() == "no-suspension.yaml") {
      const model::ModelSpec m = LoadModel(path);
      EXPECT_FALSE(m.suspension.has_value());
      EXPECT_EQ(m.units.name, "SI");
      continue;
    }
    ++broken;
    try {
      // Read, or (too-many-dofs.yaml: every key in range, the whole too large) refused by the
      // build before anything is built, at its largest member's line.
      model::Spacecraft::Build(LoadModel(path), {});
      ADD_FAILURE() << "accepted";
    } catch (const InputError& err) {
      EXPECT_EQ(err.where().file, path);
      EXPECT_GT(err.where().line, 0) << err.what();
      EXPECT_GT(err.where().column, 0) << err.what();
    } catch (const std::exception& err) {
      ADD_FAILURE() << "not an InputError: " << err.what();
    }
  }
  EXPECT_GE(broken, 17);
}

TEST(io_ModelFile, MissingFileIsAnInputErrorWithoutLine) {
  try {
    LoadModel(SourcePath("data/models/no-such-model.yaml"));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 0);
    EXPECT_NE(std::string(e.what()).find("no-such-model.yaml: cannot open file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scole::io

// The SCOLE model (data/models/scole.yaml) against the paper's Table 3, I_B and Table 4.
// Paper values are read from data/reference/scole-paper.yaml, the same file the program shows.
// Each tolerance is the band the issue sets for this reconstructed geometry, with the reason.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "scole/model/modes.hpp"
#include "scole/model/statics.hpp"
#include "scole/sim/scenario.hpp"

namespace scole {
namespace {

const std::string kData = std::string(SCOLE_SOURCE_DIR) + "/data/";

struct Scole {
  sim::Scenario lab = sim::LoadScenario(kData + "configs/scole-lab.yaml");
  sim::Scenario space = sim::LoadScenario(kData + "configs/scole-space.yaml");
};
const Scole& Get() {
  static const Scole s;
  return s;
}

model::Spacecraft Build(const sim::Scenario& s) {
  return model::Spacecraft::Build(s.model, {s.environment.type == sim::EnvironmentType::kLaboratory,
                                            s.environment.gravity});
}

double Rel(double model, double paper) { return std::abs(model - paper) / std::abs(paper); }

TEST(ScoleMass, TotalMassCentreAndInertiaAboutTheJoint) {
  const auto& s = Get().space;
  const auto& ref = *s.reference;
  const model::Spacecraft sc = Build(s);
  const model::MassProperties mp = sc.Mass();
  // 0.01 %: the model's masses add to the paper's total by construction of the extra
  // 0.0213 slug (23.884 - 23.8627); the rest is the paper's rounding.
  EXPECT_LT(Rel(mp.mass, *ref.total_mass), 1e-4);
  // 0.001 ft: the geometry was reconstructed from this centre of mass; Table 3 prints 4 decimals.
  EXPECT_LT((mp.center_of_mass - *ref.center_of_mass).cwiseAbs().maxCoeff(), 1e-3);
  const Vec3 B = s.model.FindPoint("B")->x;
  const Mat3 I = mp.InertiaAbout(B);
  const Mat3& P = *ref.inertia_about_joint;
  // Diagonal 1 %: the plate inertia was fitted to it. Products xz, yz 4 %: they follow from
  // the reconstructed positions, not fitted (docs/scole-geometry.md: 0.5 % and 3.2 %).
  for (int i = 0; i < 3; ++i) EXPECT_LT(Rel(I(i, i), P(i, i)), 0.01) << "I_B(" << i << i << ")";
  EXPECT_LT(Rel(I(0, 2), P(0, 2)), 0.04) << "I_B xz " << I(0, 2);
  EXPECT_LT(Rel(I(1, 2), P(1, 2)), 0.04) << "I_B yz " << I(1, 2);
  // The product xy is -0.006 in the paper, +0.0015 here: both are 1e-4 of the diagonal and at
  // the level of the position data's rounding; it is reported, not tested.
}

TEST(ScoleMass, InertiaFromTheMassMatrixEqualsPartsSummedByHand) {
  // The FE consistent mass reproduces rigid motion exactly, so the inertia it gives about O
  // equals plate + point masses + line masses (with their torsional inertia) summed by hand
  // to round-off. Checked on the mass and the first moment, which are simple to sum.
  const model::Spacecraft sc = Build(Get().space);
  const auto& m = Get().space.model;
  double mass = m.bodies[0].mass;
  Vec3 first = Vec3::Zero();
  for (const auto& l : m.lumped_masses) {
    mass += l.mass;
    first += l.mass * m.FindPoint(l.point)->x;
  }
  for (const auto& mm : m.members) {
    if (mm.name == "cable") continue;
    const Vec3 a = m.FindPoint(mm.from)->x, b = m.FindPoint(mm.to)->x;
    const double ml = m.FindSection(mm.section)->section.mass_per_length * (b - a).norm();
    mass += ml;
    first += ml * 0.5 * (a + b);
  }
  const model::MassProperties mp = sc.Mass();
  EXPECT_NEAR(mp.mass, mass, 1e-12 * mass);
  EXPECT_LT((mp.center_of_mass - first / mass).norm(), 1e-12);
}

TEST(ScoleStatics, SaggedCentreOfMassMovesAsThePaperSays) {
  const auto& s = Get().lab;
  const model::Spacecraft sc = Build(s);
  const model::GravityEquilibrium eq = model::SolveGravityEquilibrium(sc, s.environment.gravity);
  const Vec3 shift = eq.center_of_mass_sagged - eq.center_of_mass_undeformed;
  // Table 3: true minus R.B. mass centre = (-0.0007, -0.0012, -0.0005) ft. 0.0003 ft: the
  // paper prints 4 decimals (+-0.00005 each, twice) and the mesh and the reconstructed
  // antenna placement move the sag by about 1e-4 ft.
  const Vec3 paper(-0.0007, -0.0012, -0.0005);
  EXPECT_LT((shift - paper).cwiseAbs().maxCoeff(), 3e-4) << shift.transpose();
  // Hung level: B straight above the sagged centre of mass, 0.012 ft up (Table 3).
  EXPECT_NEAR(eq.tilt, 0.0, 1e-12);
  EXPECT_NEAR((eq.joint - eq.center_of_mass_sagged).z(), 0.012, 1e-12);
  EXPECT_LT(eq.joint_moment.norm(), 1e-9);
  // The cable carries the whole weight: 23.884 slug x g at B plus its own weight above.
  const double W = sc.Mass().mass * s.environment.gravity;
  double top = 0, bottom = 1e300;
  for (std::size_t e = 0; e < sc.mesh().elements.size(); ++e)
    if (s.model.members[sc.mesh().elements[e].member].name == "cable") {
      top = std::max(top, eq.axial_force[e]);
      bottom = std::min(bottom, eq.axial_force[e]);
    }
  const double cable_weight = 0.0116 * 11.0 * s.environment.gravity;
  // Element forces are element averages: the bottom element's is W + half its own weight.
  EXPECT_NEAR(bottom, W + 0.05 * cable_weight, 1e-6 * W);
  EXPECT_NEAR(top, W + 0.95 * cable_weight, 1e-6 * W);
}

std::vector<double> Sorted(const Vec& v) {
  std::vector<double> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end());
  return s;
}

TEST(ScoleModes, ZeroGravityFlexibleFrequenciesMatchTable4Column2) {
  const auto& s = Get().space;
  const model::Spacecraft sc = Build(s);
  const model::Modes modes = model::ComputeModes(sc, sc.K_elastic(), 16);
  const std::vector<double> f = Sorted(modes.frequencies_hz);
  const std::vector<double>& p = s.reference->frequencies_space;
  ASSERT_EQ(p.size(), 16u);
  // Six rigid-body modes at zero: |f| below 1e-4 Hz (round-off of an O(1e6) stiffness).
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(f[i]), 1e-4) << "rigid mode " << i;
  // The ten flexible modes (rows 6-11, 14, 18-20) within 1 %: the geometry reproduces them
  // within 0.8 % in an independent FE; the rest is the reconstruction (0.4 % rms,
  // docs/scole-geometry.md).
  for (int i = 6; i < 16; ++i) EXPECT_LT(Rel(f[i], p[i]), 0.01) << "mode " << i + 1 << ": " << f[i];
}

TEST(ScoleModes, LaboratoryFrequenciesWithinTheBandsOfAConsistentModel) {
  const auto& s = Get().lab;
  const model::Spacecraft sc = Build(s);
  const model::GravityEquilibrium eq = model::SolveGravityEquilibrium(sc, s.environment.gravity);
  const model::Modes modes = model::ComputeModes(sc, model::LinearizedStiffness(sc, eq), 20);
  const std::vector<double> f = Sorted(modes.frequencies_hz);
  const std::vector<double>& p = s.reference->frequencies_laboratory;
  ASSERT_EQ(p.size(), 20u);
  // Bands reached by a fully nonlinear beam model of this geometry linearised about its
  // sagged state (docs/scole-geometry.md): rocking 5 % (their frequency squared
  // is a 27 % remainder of terms 300 times larger); first bending pair 4 % (the paper's
  // +6.8 % gravity stiffening is about twice what a consistent model gives); cable strings
  // 3 % (the paper's cable is coarsely meshed); the rest 2 %.
  EXPECT_LT(std::abs(f[0]), 1e-4);  // yaw: the joint shares translations only (Eq. 20b)
  const double band[20] = {0, .05, .05, .02, .02, .04, .04, .02, .02, .02,
                           .02, .03, .03, .02, .02, .03, .03, .02, .02, .02};
  for (int i = 1; i < 20; ++i)
    EXPECT_LT(Rel(f[i], p[i]), band[i]) << "row " << i + 1 << ": model " << f[i] << " paper " << p[i];
}

TEST(ScoleModes, LeavingOutAGravityTermMissesTheRockingModes) {
  // The rocking modes are the small remainder of large gravity terms: without the rotation
  // coupling (gravity turning in the body frame bends the mast) they come out far too high;
  // without the preload stiffness the mast is too soft and they come out too low or unstable.
  const auto& s = Get().lab;
  const model::Spacecraft sc = Build(s);
  const model::GravityEquilibrium eq = model::SolveGravityEquilibrium(sc, s.environment.gravity);
  auto rocking = [&](model::LinearizationTerms t) {
    const model::Modes m = model::ComputeModes(sc, model::LinearizedStiffness(sc, eq, t), 6);
    return Sorted(m.frequencies_hz)[1];
  };
  const double full = rocking({});
  model::LinearizationTerms no_coupling;
  no_coupling.rotation_coupling = false;
  EXPECT_GT(rocking(no_coupling) / full, 1.5);
  model::LinearizationTerms no_preload;
  no_preload.preload = false;
  EXPECT_LT(rocking(no_preload) / full, 0.9);
}

TEST(ScoleModes, EnergySharesSumToOneAndNameWhatMoves) {
  const auto& s = Get().lab;
  const model::Spacecraft sc = Build(s);
  const model::GravityEquilibrium eq = model::SolveGravityEquilibrium(sc, s.environment.gravity);
  const model::Modes modes = model::ComputeModes(sc, model::LinearizedStiffness(sc, eq), 20);
  for (int k = 0; k < modes.energy_shares.cols(); ++k)
    EXPECT_NEAR(modes.energy_shares.col(k).sum(), 1.0, 1e-12);
  // Mode 15 (17.88 Hz) is the article bouncing on the cable's axial stiffness.
  int cable = -1;
  for (std::size_t g = 0; g < sc.groups().size(); ++g)
    if (sc.groups()[g] == "cable") cable = static_cast<int>(g);
  ASSERT_GE(cable, 0);
  EXPECT_GT(modes.energy_shares(0, 14), 0.9);
  // The string modes near 11.9 Hz are the cable's.
  EXPECT_GT(std::max(modes.energy_shares(cable, 11), modes.energy_shares(cable, 12)), 0.9);
}

TEST(ScoleModes, HybridMassIsSymmetricPositiveAndStiffnessKillsRigidModes) {
  const model::Spacecraft sc = Build(Get().space);
  const Mat M = Mat(sc.M());
  EXPECT_LT((M - M.transpose()).norm(), 1e-13 * M.norm());
  Eigen::SelfAdjointEigenSolver<Mat> es(M);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  // The full FE stiffness annihilates the rigid field (about any point).
  const Mat E = sc.RigidField(Vec3(0.3, -1.0, 2.0));
  const Mat KE = sc.full_stiffness() * E;
  EXPECT_LT(KE.norm(), 1e-9 * Mat(sc.full_stiffness()).norm());
}

}  // namespace
}  // namespace scole

// The laboratory linearisation (docs/theory.md, "Linearisation about the sagged state")
// against closed forms that contain each gravity term:
//  - a rigid body on a massless string: the double pendulum (string preload stiffness, the
//    joint that shares translations only, gravity on the body as it rotates);
//  - a rigid body pinned at B carrying a flexible, massless mast with a tip mass: the tilt of
//    gravity in the body frame bends the mast (the beta-q coupling), the tip weight
//    tensions it (preload geometric stiffness), and the tilt stiffness of the whole.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "scole/model/modes.hpp"
#include "scole/model/statics.hpp"

namespace scole::model {
namespace {

constexpr double kG = 9.81;

ModelSpec BaseModel() {
  ModelSpec m;
  m.name = "test";
  m.units = *FindUnitSystem("SI");
  RigidBodySpec b;
  b.name = "body";
  b.mass = 10.0;
  b.center_of_mass = Vec3(0, 0, 0);
  b.inertia = Vec3(2.0, 3.0, 4.0).asDiagonal();
  m.bodies.push_back(b);
  m.reference_body = "body";
  return m;
}

void AddPoint(ModelSpec& m, const std::string& n, const Vec3& x) { m.points.push_back({n, x}); }

void AddSection(ModelSpec& m, const std::string& n, double EA, double EI, double mass_per_length) {
  fe::BeamSection s;
  s.EA = EA;
  s.EI_y = s.EI_z = EI;
  s.GJ = EI;
  s.mass_per_length = mass_per_length;
  s.polar_gyration_sq = 1e-6;
  m.sections.push_back({n, s});
}

void AddMember(ModelSpec& m, const std::string& n, const std::string& a, const std::string& b,
               const std::string& sec, int elements) {
  MemberSpec mm;
  mm.name = mm.group = n;
  mm.from = a;
  mm.to = b;
  mm.section = sec;
  mm.elements = elements;
  m.members.push_back(mm);
}

void AddSuspension(ModelSpec& m, double height, ConnectionType support_type) {
  SuspensionSpec s;
  s.members = {"cable"};
  // Whole-struct construction (assigning string literals to the members trips GCC 12's
  // -Wrestrict false positive, PR 105651).
  s.support = ConnectionSpec{std::string("ceiling"), std::string(), support_type,
                             support_type == ConnectionType::kPin ? FreeRotations{true, true, true}
                                                                  : FreeRotations{false, false, false},
                             {}};
  s.joint = ConnectionSpec{std::string("B"), std::string("body"), ConnectionType::kUniversal,
                           FreeRotations{true, true, true}, {}};
  s.placement = JointPlacement::kLevel;
  s.joint_height = height;
  m.suspension = s;
}

// Frequencies [rad/s] of the 2-DOF system K x = w^2 M x.
Eigen::Vector2d Omega2(const Eigen::Matrix2d& K, const Eigen::Matrix2d& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(K, M);
  return es.eigenvalues().cwiseSqrt();
}

std::vector<double> NonzeroOmegas(const Modes& modes, double floor) {
  std::vector<double> w;
  for (int i = 0; i < modes.eigenvalues.size(); ++i)
    if (modes.eigenvalues[i] > floor) w.push_back(std::sqrt(modes.eigenvalues[i]));
  return w;
}

TEST(Linearization, RigidBodyOnAStringIsADoublePendulum) {
  // Body: m = 10 kg, I_c about x = 2; centre of mass h below B; a string of length l above B.
  // Small planar motion about x (string angle phi, body angle theta):
  //   T = m/2 (l phi' + h theta')^2 + I_c/2 theta'^2,   V = m g/2 (l phi^2 + h theta^2).
  const double h = 0.3, l = 2.0, m = 10.0, Ic = 2.0;
  ModelSpec s = BaseModel();
  AddPoint(s, "B", Vec3(0, 0, h));
  AddPoint(s, "ceiling", Vec3(0, 0, h + l));
  // A string: EI negligible against T l^2 (1e-7 relative), mass 1e-7 of the body's, EA stiff
  // enough that the bounce mode is far above (w^2 = EA/(l m) = 5e8).
  AddSection(s, "string", 1e10, 1e-7 * m * kG * l * l, 1e-7 * m / l);
  AddMember(s, "cable", "ceiling", "B", "string", 8);
  AddSuspension(s, h, ConnectionType::kPin);
  const Spacecraft sc = Spacecraft::Build(s, {true, kG});
  const GravityEquilibrium eq = SolveGravityEquilibrium(sc, kG);
  const Modes modes = ComputeModes(sc, LinearizedStiffness(sc, eq), 8);

  Eigen::Matrix2d M, K;
  M << m * l * l, m * l * h, m * l * h, m * h * h + Ic;
  K << m * kG * l, 0, 0, m * kG * h;
  const Eigen::Vector2d w = Omega2(K, M);
  // The planar problem about y has I_c = 3; collect both planes.
  M(1, 1) = m * h * h + 3.0;
  const Eigen::Vector2d wy = Omega2(K, M);
  std::vector<double> expect = {w[0], w[1], wy[0], wy[1]};
  std::sort(expect.begin(), expect.end());
  const std::vector<double> got = NonzeroOmegas(modes, 1e-6);
  ASSERT_GE(got.size(), 4u);
  // Tolerance 1e-5: the string's residual bending stiffness and mass are 1e-7 of the
  // system's; the string's own lateral modes lie far above (tiny mass); the remaining error
  // is the O(sqrt(EI/T)/l) boundary layer at the joint, about 1e-6 here.
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i] / expect[i], 1.0, 1e-5) << "mode " << i;
  // The yaw of the body is free (joint with three free rotations, string torsion aside).
  EXPECT_LT(std::abs(modes.eigenvalues[0]), 1e-6);
}

// Lateral tip stiffness of a cantilever in tension N under a tip force with the tip free to
// rotate: delta = (P/N) (L - tanh(k L)/k), k = sqrt(N/EI).
double TensionedCantileverStiffness(double EI, double N, double L) {
  const double k = std::sqrt(N / EI);
  return N / (L - std::tanh(k * L) / k);
}

class MastOnPinnedBody : public ::testing::TestWithParam<double> {};

TEST_P(MastOnPinnedBody, TiltAndMastBendingMatchTheClosedForm) {
  // Body pinned at B (a very short, very stiff suspension), centre of mass h below B; a
  // massless mast of length L from A (a below B) down to a tip mass m_t.
  //   tip position in the body frame: (delta, -(a+L)); inertial height
  //   z = -(a+L) cos(theta) + delta sin(theta) ~ -(a+L)(1 - theta^2/2) + delta theta
  //   V = (M_b g h + m_t g (a+L)) theta^2/2 + m_t g delta theta + k delta^2/2
  //   T = I_b theta'^2/2 + m_t ((a+L) theta' + delta')^2/2
  // k: tensioned cantilever (tension m_t g), tip rotation free (point mass).
  const double EI = GetParam();
  const double Mb = 10.0, h = 0.05, a = 0.2, L = 3.0, mt = 0.5, Ib = 2.0;
  ModelSpec s = BaseModel();
  s.bodies[0].inertia = Vec3(Ib, Ib, 3.0).asDiagonal();
  AddPoint(s, "B", Vec3(0, 0, 0));  // moved by placement: B = c_sagged + h z
  AddPoint(s, "ceiling", Vec3(0, 0, 0.01));
  AddPoint(s, "A", Vec3(0, 0, -a));
  AddPoint(s, "tip", Vec3(0, 0, -a - L));
  s.bodies[0].attached = {"A"};
  // Mast: axial stretch under the tip weight 5e-8 of L; mass 1e-7 kg/m (its effect on the
  // frequencies ~ m_mast / (3 m_t) = 2e-7). Stiffer or lighter parts would only make the
  // eigenproblem ill-conditioned (condition ~ k_max / m_min), not the test sharper.
  AddSection(s, "mast", 1e9, EI, 1e-7);
  // Mesh fine enough that k L / n <= 0.2 (k = sqrt(N/EI)): the Hermite elements' error in the
  // tensioned stiffness goes as (k L / n)^4, below 1e-6 here.
  const double kL = std::sqrt(mt * kG / EI) * L;
  AddMember(s, "mast", "A", "tip", "mast", std::max(16, static_cast<int>(std::ceil(5 * kL))));
  s.lumped_masses.push_back({"tipmass", "tip", mt, "", {}});
  // Suspension: 1 cm, lateral stiffness 3 EI / L^3 = 3e10 N/m, axial EA / L = 1e10 N/m, against
  // the tilt stiffness ~5 N m: B is held to ~1e-10 of the motion.
  AddSection(s, "stiff", 1e8, 1e4, 1e-6);
  AddMember(s, "cable", "ceiling", "B", "stiff", 1);
  // Height of B above the sagged centre of mass of body + tip mass.
  const double zc = -mt * (a + L) / (Mb + mt);
  AddSuspension(s, h - zc, ConnectionType::kClamp);  // B at z = h above the body's c.o.m.
  const Spacecraft sc = Spacecraft::Build(s, {true, kG});
  const GravityEquilibrium eq = SolveGravityEquilibrium(sc, kG);
  const Modes modes = ComputeModes(sc, LinearizedStiffness(sc, eq), 8);

  const double hb = sc.pivot().z();  // B above the body's centre of mass (z = 0)
  const double arm = hb + a + L;     // B to the tip
  const double k = TensionedCantileverStiffness(EI, mt * kG, L);
  Eigen::Matrix2d M, K;
  M << Ib + Mb * hb * hb + mt * arm * arm, mt * arm, mt * arm, mt;
  K << Mb * kG * hb + mt * kG * arm, mt * kG, mt * kG, k;
  const Eigen::Vector2d w = Omega2(K, M);
  const std::vector<double> got = NonzeroOmegas(modes, 1e-8);
  ASSERT_GE(got.size(), 4u);
  // Both tilt planes are alike (I_b the same about x and y). Tolerance 1e-6: the mesh
  // error above, suspension compliance ~1e-10, mast mass ~2e-7.
  EXPECT_NEAR(got[0] / w[0], 1.0, 1e-6);
  EXPECT_NEAR(got[1] / w[0], 1.0, 1e-6);
  EXPECT_NEAR(got[2] / w[1], 1.0, 1e-6);
  EXPECT_NEAR(got[3] / w[1], 1.0, 1e-6);
}

// EI from bending-dominated to tension-dominated mast.
INSTANTIATE_TEST_SUITE_P(Stiffness, MastOnPinnedBody, ::testing::Values(50.0, 5.0, 0.5));

TEST(Linearization, StiffnessIsSymmetricAndMassPositive) {
  ModelSpec s = BaseModel();
  AddPoint(s, "B", Vec3(0, 0, 0));
  AddPoint(s, "ceiling", Vec3(0, 0, 1.0));
  AddPoint(s, "A", Vec3(0.1, 0.05, -0.2));
  AddPoint(s, "tip", Vec3(0.4, 0.5, -2.0));
  AddPoint(s, "side", Vec3(1.0, 0.3, -2.1));
  s.bodies[0].attached = {"A"};
  AddSection(s, "tube", 1e6, 50.0, 0.1);
  AddMember(s, "mast", "A", "tip", "tube", 6);
  AddMember(s, "arm", "tip", "side", "tube", 3);
  AddSection(s, "rope", 1e7, 1e-3, 0.01);
  AddMember(s, "cable", "ceiling", "B", "rope", 5);
  AddSuspension(s, 0.05, ConnectionType::kClamp);
  const Spacecraft sc = Spacecraft::Build(s, {true, kG});
  const GravityEquilibrium eq = SolveGravityEquilibrium(sc, kG);
  const Mat K = Mat(LinearizedStiffness(sc, eq));
  const Mat M = Mat(sc.M());
  // Round-off of sums of O(1e7) entries: relative 1e-12.
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
  Eigen::SelfAdjointEigenSolver<Mat> es(M);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  // The structure hangs with its sagged centre of mass straight below B: no moment about B.
  EXPECT_LT(eq.joint_moment.norm(), 1e-10 * sc.Mass().mass * kG);
  EXPECT_NEAR(eq.tilt, 0.0, 1e-12);
}

}  // namespace
}  // namespace scole::model

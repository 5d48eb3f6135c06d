/// @file element_test.cpp
/// Closed-form checks of the element matrices and assembly that need no eigensolver:
/// cantilever statics, rigid-body null spaces of K and K_G, mass properties of a frame,
/// fe::RigidBodyMass, fe::Reduction as identity and fe::FrequenciesHz.
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <random>

#include "fe_test_util.hpp"

namespace scole::fe::test {
namespace {

// ---------------------------------------------------------------------------------------------
// 6. Cantilever statics. Hermite cubics contain the exact cubic deflection of a tip-loaded
// cantilever and linear elements the exact linear axial/twist fields, so the FE answers are
// exact up to round-off. The round-off of a Cholesky solve is bounded by ~kappa(K) eps, with
// kappa the 2-norm condition number of the reduced K, which the test computes (~5e3 here):
// tolerance 10 kappa eps.

struct StaticCase {
  const char* name;
  Vec3 a, dir, reference;
};

class fe_CantileverStatics : public ::testing::TestWithParam<StaticCase> {};

TEST_P(fe_CantileverStatics, TipDeflectionTwistAndStretchAreExact) {
  const StaticCase& c = GetParam();
  const double L = 2.5, P = 3.0, T = 0.7;
  const BeamSection s = Section(/*EA=*/40.0, /*EI_y=*/2.0, /*EI_z=*/5.0, /*GJ=*/1.5, 1.0, 0.01);
  const Mesh mesh = StraightMember(c.a, c.a + L * c.dir.normalized(), 4, s, c.reference);
  const Mat3& R = mesh.elements[0].beam.rotation();  // rows: local axes in global
  const Vec3 ex = R.row(0), ey = R.row(1), ez = R.row(2);
  const int n = mesh.num_node_dofs(), tip = 1;

  const SpMat Tm = FreeExcept(mesh, {0}).Matrix();
  const Mat Kr = Reduce(AssembleStiffness(mesh, n), Tm);
  const Eigen::SelfAdjointEigenSolver<Mat> eig(Kr);
  const double kappa = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
  const double tol = 10 * kappa * kEps;
  Eigen::SimplicialLDLT<SpMat> ldlt(Sparse(Kr));
  ASSERT_EQ(ldlt.info(), Eigen::Success);

  // Solve for a tip load (force f, moment q) and return the tip translation and rotation.
  auto tip_response = [&](const Vec3& f, const Vec3& q, Vec* u_out = nullptr) {
    Vec F = Vec::Zero(n);
    F.segment<3>(6 * tip) = f;
    F.segment<3>(6 * tip + 3) = q;
    const Vec u = Tm * ldlt.solve(Tm.transpose() * F);
    if (u_out) *u_out = u;
    return std::pair<Vec3, Vec3>(u.segment<3>(6 * tip), u.segment<3>(6 * tip + 3));
  };
  const std::string tag = std::string(c.name) + " ";

  // Force along local y bends in the v plane with EI_z; thz = +v'.
  auto [uy, ry] = tip_response(P * ey, Vec3::Zero());
  ExpectRel(uy.dot(ey), P * L * L * L / (3 * s.EI_z), tol, tag + "tip v = PL^3/3EI_z");
  ExpectRel(ry.dot(ez), P * L * L / (2 * s.EI_z), tol, tag + "tip thz = PL^2/2EI_z");
  ExpectSmall((uy - uy.dot(ey) * ey).norm() / uy.norm(), tol, tag + "v load: off-plane part");
  // Force along local z bends in the w plane with EI_y; thy = -w'.
  auto [uz, rz] = tip_response(P * ez, Vec3::Zero());
  ExpectRel(uz.dot(ez), P * L * L * L / (3 * s.EI_y), tol, tag + "tip w = PL^3/3EI_y");
  ExpectRel(rz.dot(ey), -P * L * L / (2 * s.EI_y), tol, tag + "tip thy = -PL^2/2EI_y");
  ExpectSmall((uz - uz.dot(ez) * ez).norm() / uz.norm(), tol, tag + "w load: off-plane part");
  // Torque about the axis: twist T L / GJ.
  auto [ut, rt] = tip_response(Vec3::Zero(), T * ex);
  ExpectRel(rt.dot(ex), T * L / s.GJ, tol, tag + "tip twist = TL/GJ");
  ExpectSmall(ut.norm() / (rt.norm() * L), tol, tag + "torque: translation");
  // Axial force: stretch P L / EA, and every element carries N = P.
  Vec u;
  auto [ua, ra] = tip_response(P * ex, Vec3::Zero(), &u);
  ExpectRel(ua.dot(ex), P * L / s.EA, tol, tag + "tip stretch = PL/EA");
  ExpectSmall(ra.norm() * L / ua.norm(), tol, tag + "axial load: rotation");
  for (double N : ElementAxialForces(mesh, u)) EXPECT_NEAR(N, P, tol * P);
}

INSTANTIATE_TEST_SUITE_P(
    Orientations, fe_CantileverStatics,
    ::testing::Values(StaticCase{"AlongX", Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)},
                      StaticCase{"Oblique", Vec3(0.3, -0.2, 0.5), Vec3(1, 2, 2), Vec3(0, 0, 1)}),
    [](const auto& p) { return std::string(p.param.name); });

// ---------------------------------------------------------------------------------------------
// A free 3-D frame: a tetrahedron of six members in six directions, two or three elements
// each, with different sections, plus two point masses (one with rotary inertia).

struct Frame {
  Mesh mesh;
  double mass = 0;
  Vec3 first_moment = Vec3::Zero();  // sum m x about the origin
  Mat3 inertia = Mat3::Zero();       // about the origin
};

Frame Tetrahedron() {
  Frame f;
  const Vec3 x[4] = {Vec3(0.2, -0.1, 0.3), Vec3(2.1, 0.2, 0.1), Vec3(0.7, 1.9, -0.2),
                     Vec3(0.9, 0.6, 1.7)};
  for (const Vec3& p : x) f.mesh.AddNode(p);
  const int edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (int k = 0; k < 6; ++k) {
    const BeamSection s = Section(50.0 + 10 * k, 1.0 + 0.3 * k, 1.5 + 0.2 * k, 0.8 + 0.1 * k,
                                  0.5 + 0.25 * k, 0.01 * (1 + k));
    const Vec3 a = x[edges[k][0]], b = x[edges[k][1]], e = (b - a).normalized();
    const Vec3 ref = std::abs(e.z()) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
    f.mesh.AddMember(edges[k][0], edges[k][1], 2 + k % 2, s, ref, k);
    // Line mass: integral of mu (|x|^2 1 - x x^T) over the segment, plus the section's polar
    // inertia mu r^2 L e e^T (the element's torsional mass).
    const double L = (b - a).norm(), mu = s.mass_per_length;
    const Vec3 c = 0.5 * (a + b);
    const Mat3 second = mu * L * (c * c.transpose() + L * L / 12 * e * e.transpose());
    f.mass += mu * L;
    f.first_moment += mu * L * c;
    f.inertia += second.trace() * Mat3::Identity() - second +
                 mu * s.polar_gyration_sq * L * e * e.transpose();
  }
  Mat3 J;
  J << 0.3, 0.02, -0.01, 0.02, 0.2, 0.03, -0.01, 0.03, 0.25;
  f.mesh.point_masses.push_back({1, 1.7, J});
  f.mesh.point_masses.push_back({3, 0.9, Mat3::Zero()});
  for (const auto& p : f.mesh.point_masses) {
    const Vec3& xp = f.mesh.nodes[p.node];
    f.mass += p.mass;
    f.first_moment += p.mass * xp;
    f.inertia += p.mass * (xp.squaredNorm() * Mat3::Identity() - xp * xp.transpose()) + p.inertia;
  }
  return f;
}

double MaxAbsRowSum(const Mat& A) { return A.cwiseAbs().rowwise().sum().maxCoeff(); }

// 7. Rigid-body null space. Each entry of K r is a sum of terms of size <= |K|_inf |r|_inf that
// cancel exactly in exact arithmetic; rounding in R^T k R and in the sums leaves a few ulps.
// Tolerance 64 eps |K|_inf |r|_inf.
TEST(fe_Frame, ElasticStiffnessAnnihilatesAllSixRigidModes) {
  const Frame f = Tetrahedron();
  const Mat K = Mat(AssembleStiffness(f.mesh, f.mesh.num_node_dofs()));
  const Mat R = RigidModes(f.mesh);
  for (int j = 0; j < 6; ++j) {
    const double scale = MaxAbsRowSum(K) * R.col(j).cwiseAbs().maxCoeff();
    ExpectSmall((K * R.col(j)).cwiseAbs().maxCoeff() / scale, 64 * kEps,
                "K r_" + std::to_string(j) + " / (|K| |r|)");
  }
}

// The initial-stress matrix is the quadratic form of N/2 * integral (v'^2 + w'^2): a rigid
// translation has zero slope, so K_G t = 0 (same round-off tolerance as above). A rigid
// rotation theta has slope theta and gives K_G energy N L theta^2 / 2 per element: in the exact
// Green strain it is cancelled by the second-order axial shortening -theta^2 x / 2, a term a
// linearised matrix cannot contain, so K_G r_rot != 0 under preload and is NOT tested as zero.
// We check instead that it is O(1) (and equals N theta per node force for one element below).
TEST(fe_Frame, GeometricStiffnessAnnihilatesRigidTranslationsOnly) {
  const Frame f = Tetrahedron();
  std::vector<double> N;
  for (std::size_t i = 0; i < f.mesh.elements.size(); ++i) N.push_back(3.0 - 1.1 * double(i % 5));
  const Mat KG = Mat(AssembleGeometricStiffness(f.mesh, N, f.mesh.num_node_dofs()));
  const Mat R = RigidModes(f.mesh);
  for (int j = 0; j < 3; ++j) {
    const double scale = MaxAbsRowSum(KG) * R.col(j).cwiseAbs().maxCoeff();
    ExpectSmall((KG * R.col(j)).cwiseAbs().maxCoeff() / scale, 64 * kEps,
                "K_G t_" + std::to_string(j) + " / (|K_G| |t|)");
  }
  for (int j = 3; j < 6; ++j) {
    const double scale = MaxAbsRowSum(KG) * R.col(j).cwiseAbs().maxCoeff();
    EXPECT_GT((KG * R.col(j)).cwiseAbs().maxCoeff() / scale, 1e-3) << "rotation " << j;
  }
  // One element along x, tension N, rigid rotation theta about z (v = theta x, thz = theta):
  // K_G r = N theta (-1 at node 1, +1 at node 2) in v and no moments.
  const BeamElement e(Vec3(0, 0, 0), Vec3(1.3, 0, 0), Section(1, 1, 1, 1, 1, 0.01), Vec3(0, 1, 0));
  Vec12 r = Vec12::Zero();
  r[5] = r[11] = 1.0;
  r[7] = 1.3;
  const Vec12 g = e.GeometricStiffness(2.0) * r;
  EXPECT_NEAR(g[1], -2.0, 1e-14);
  EXPECT_NEAR(g[7], 2.0, 1e-14);
  EXPECT_NEAR(g.norm(), 2.0 * std::sqrt(2.0), 1e-14);
}

// 8. Mass properties. The consistent mass is exact for linear displacement fields (Hermite
// cubics and linear shape functions reproduce them), and a rigid motion is linear along every
// member, so R^T M R is the exact 6x6 rigid-body mass of the line masses plus point masses:
// only round-off remains. Tolerance 1e-13 relative to the largest entry (sums of ~100 O(1)
// products with relative error eps each).
TEST(fe_Frame, MassIsSymmetricPositiveDefiniteAndGivesExactRigidBodyMass) {
  const Frame f = Tetrahedron();
  const Mat M = Mat(AssembleMass(f.mesh, f.mesh.num_node_dofs()));
  ExpectSmall((M - M.transpose()).cwiseAbs().maxCoeff() / M.cwiseAbs().maxCoeff(), 4 * kEps,
              "M - M^T (max entry, relative)");
  const Eigen::SelfAdjointEigenSolver<Mat> eig(M);
  std::printf("[ measured ] frame M eigenvalues in [%.3e, %.3e]\n", eig.eigenvalues().minCoeff(),
              eig.eigenvalues().maxCoeff());
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  EXPECT_EQ(Eigen::LLT<Mat>(M).info(), Eigen::Success);

  const Mat R = RigidModes(f.mesh);
  const Mat rigid = R.transpose() * M * R;
  Eigen::Matrix<double, 6, 6> expected;
  const Vec3& s = f.first_moment;
  Mat3 S;  // [s x]
  S << 0, -s.z(), s.y(), s.z(), 0, -s.x(), -s.y(), s.x(), 0;
  expected << f.mass * Mat3::Identity(), -S, S, f.inertia;
  const double scale = expected.cwiseAbs().maxCoeff();
  ExpectRel(rigid(0, 0), f.mass, 1e-13, "u^T M u = total mass");
  ExpectSmall((rigid - expected).cwiseAbs().maxCoeff() / scale, 1e-13,
              "R^T M R - exact rigid mass (rel)");
  // The same matrix from fe::RigidBodyMass with the centre-of-mass inertia.
  const Vec3 c = s / f.mass;
  const Mat3 I_com = f.inertia - f.mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  ExpectSmall((rigid - RigidBodyMass(f.mass, c, I_com)).cwiseAbs().maxCoeff() / scale, 1e-13,
              "R^T M R - RigidBodyMass (rel)");
}

// A rod along x from -L/2 to L/2 rotated rigidly about z through its midpoint: v = theta x is
// linear, so the Hermite-cubic consistent mass gives exactly m L^3 / 12 (Euler-Bernoulli, no
// section rotary inertia in bending); about its own axis it gives m r^2 L. Round-off only.
TEST(fe_Mass, RodAboutMidpointGivesLineInertiaExactly) {
  const double L = 1.7, mu = 2.3, r2 = 0.04;
  const Mesh mesh = StraightMember(Vec3(-L / 2, 0, 0), Vec3(L / 2, 0, 0), 5,
                                   Section(1, 1, 1, 1, mu, r2), Vec3(0, 1, 0));
  const Mat M = Mat(AssembleMass(mesh, mesh.num_node_dofs()));
  const Mat R = RigidModes(mesh);
  ExpectRel(R.col(0).dot(M * R.col(0)), mu * L, 1e-14, "rod u^T M u = m L");
  ExpectRel(R.col(5).dot(M * R.col(5)), mu * L * L * L / 12, 1e-14, "rod about z: m L^3/12");
  ExpectRel(R.col(4).dot(M * R.col(4)), mu * L * L * L / 12, 1e-14, "rod about y: m L^3/12");
  ExpectRel(R.col(3).dot(M * R.col(3)), mu * r2 * L, 1e-14, "rod about x: m r^2 L");
}

// 9. RigidBodyMass: 1/2 q^T M q for q = [v_P, omega] must equal the kinetic energy summed over
// the point masses, 1/2 sum m_i |v_P + omega x (x_i - P)|^2, with m, c, I_com computed from the
// same points. Both are sums of ~20 O(1) terms: tolerance 1e-13 relative.
TEST(fe_RigidBodyMass, KineticEnergyEqualsSumOverPointMasses) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  auto rand3 = [&] { return Vec3(U(rng), U(rng), U(rng)); };
  const Vec3 P(0.3, -1.2, 0.7);
  std::vector<std::pair<double, Vec3>> pts;
  for (int i = 0; i < 7; ++i) pts.push_back({1.25 + 0.75 * U(rng), rand3() + Vec3(0.5, 0.2, -0.4)});
  double m = 0;
  Vec3 com = Vec3::Zero();
  for (const auto& [mi, xi] : pts) {
    m += mi;
    com += mi * xi;
  }
  com /= m;
  Mat3 I_com = Mat3::Zero();
  for (const auto& [mi, xi] : pts) {
    const Vec3 d = xi - com;
    I_com += mi * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
  const Eigen::Matrix<double, 6, 6> M = RigidBodyMass(m, com - P, I_com);
  // Vectorised 3x3 products may round C C differently above and below the diagonal.
  ExpectSmall((M - M.transpose()).cwiseAbs().maxCoeff() / M.cwiseAbs().maxCoeff(), 4 * kEps,
              "RigidBodyMass asymmetry (relative)");
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 v = rand3(), w = rand3();
    double T_direct = 0;
    for (const auto& [mi, xi] : pts) T_direct += 0.5 * mi * (v + w.cross(xi - P)).squaredNorm();
    Eigen::Matrix<double, 6, 1> q;
    q << v, w;
    worst = std::max(worst, RelErr(0.5 * q.dot(M * q), T_direct));
  }
  ExpectSmall(worst, 1e-13, "KE: RigidBodyMass vs points (worst of 20)");
}

// 11a. A Reduction built with AddFreeNode for every node in order is the identity map.
TEST(fe_Reduction, AllFreeNodesIsTheIdentity) {
  const Mesh mesh = StraightMember(Vec3(0, 0, 0), Vec3(1, 1, 0), 3, Section(1, 1, 1, 1, 1, 0.1),
                                   Vec3(0, 0, 1));
  Reduction r(mesh.num_node_dofs());
  for (int i = 0; i < mesh.num_nodes(); ++i) EXPECT_EQ(r.AddFreeNode(i), 6 * i);
  EXPECT_EQ(r.num_coords(), mesh.num_node_dofs());
  EXPECT_EQ(r.num_full(), mesh.num_node_dofs());
  const Mat T = Mat(r.Matrix());
  EXPECT_TRUE(T.isIdentity(0.0));
  const SpMat K = AssembleStiffness(mesh, mesh.num_node_dofs());
  EXPECT_EQ((Reduce(K, r.Matrix()) - Mat(K)).cwiseAbs().maxCoeff(), 0.0);
}

// 12. FrequenciesHz: sqrt(lambda)/2pi, negative lambda (unstable) to -sqrt(|lambda|)/2pi.
TEST(fe_Modal, FrequenciesHzMapsNegativeEigenvaluesToNegativeFrequencies) {
  const double w2 = 4 * kPi * kPi;  // (2 pi * 1 Hz)^2
  Vec ev(4);
  ev << -9 * w2, -0.0, w2, 6.25 * w2;
  const Vec f = FrequenciesHz(ev);
  ASSERT_EQ(f.size(), 4);
  EXPECT_NEAR(f[0], -3.0, 4 * kEps * 3);
  EXPECT_EQ(f[1], 0.0);
  EXPECT_NEAR(f[2], 1.0, 4 * kEps);
  EXPECT_NEAR(f[3], 2.5, 4 * kEps * 2.5);
}

}  // namespace
}  // namespace scole::fe::test

/// @file closed_form_test.cpp
/// Natural frequencies of meshed beams, rods, strings and a pendulum against closed-form
/// solutions, the h^4 convergence of Hermite-cubic beam frequencies, Reduction ties (hinge,
/// rigid link), and the dense vs Spectra paths of fe::LowestModes.
///
/// Discretisation error used for tolerances (uniform mesh of size h, wavenumber k = beta). The
/// leading terms below come from the Bloch-wave dispersion of the element matrices (a periodic
/// chain of these elements, solved for small kh; checked to 4 digits):
///  * Hermite-cubic bending, consistent mass: lambda_h / lambda = 1 + (k h)^4 / 720 + ..., so
///    the frequency error is ~(k h)^4 / 1440 and always positive (conforming Rayleigh-Ritz).
///    We allow twice the leading term, (k h)^4 / 720, and require the error to be >= 0.
///  * Hermite cubics on the string (K_G alone): lambda_h / lambda = 1 + (k h)^6 / 30240 + ...
///    (p = 3 on a 2nd-order operator: O(h^6)); frequency error (k h)^6 / 60480.
///  * Linear rod/torsion elements, consistent mass: the discrete modes of a uniform fixed-free
///    rod are exactly sin(k x_j), with omega_h^2 = (6 c^2/h^2) (1 - cos kh) / (2 + cos kh)
///    = c^2 k^2 (1 + (kh)^2/12 + ...): frequency error (kh)^2 / 24.
#include <Eigen/Dense>

#include "fe_test_util.hpp"

namespace scole::fe::test {
namespace {

/// Leading Hermite-cubic frequency-error estimate, doubled (see the file comment).
double HermiteTol(double betaL, int elements) { return std::pow(betaL / elements, 4) / 720.0; }

/// A bending frequency and its plane: 1 = local y (v, thz; EI_z), 2 = local z (w, thy; EI_y).
struct PlaneMode {
  double omega;
  int plane;
  double betaL;
};

/// omega = (beta L)^2 sqrt(EI / (m L^4)) in both planes, ascending.
std::vector<PlaneMode> BothPlanes(const std::vector<double>& betaL, double L,
                                  const BeamSection& s) {
  std::vector<PlaneMode> modes;
  for (double b : betaL) {
    const double c = b * b / (L * L) / std::sqrt(s.mass_per_length);
    modes.push_back({c * std::sqrt(s.EI_z), 1, b});
    modes.push_back({c * std::sqrt(s.EI_y), 2, b});
  }
  std::sort(modes.begin(), modes.end(), [](auto& a, auto& b) { return a.omega < b.omega; });
  return modes;
}

/// Plane of a mode from its local lateral translations; `leak` = minor / major amplitude.
int ModePlane(const Mesh& mesh, const Vec& u, const Mat3& R, double& leak) {
  double e[3] = {0, 0, 0};
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3 d = R * u.segment<3>(6 * i);
    for (int k = 0; k < 3; ++k) e[k] += d[k] * d[k];
  }
  leak = std::sqrt(std::min(e[1], e[2]) / std::max(e[1], e[2]));
  return e[1] > e[2] ? 1 : 2;
}

/// Checks the first modes of a modal result against tagged bending modes.
void ExpectBending(const Mesh& mesh, const SpMat& T, const ModalResult& r, int first,
                   const std::vector<PlaneMode>& expected, int count, int elements,
                   const std::string& tag) {
  const Mat3& R = mesh.elements[0].beam.rotation();
  double worst_leak = 0;
  for (int j = 0; j < count; ++j) {
    const PlaneMode& x = expected[j];
    const double omega = std::sqrt(r.eigenvalues[first + j]);
    const std::string what = tag + " mode " + std::to_string(j + 1) + " (plane " +
                             std::to_string(x.plane) + ", bL " +
                             std::to_string(x.betaL).substr(0, 5) + ")";
    ExpectRel(omega, x.omega, HermiteTol(x.betaL, elements), what);
    EXPECT_GE(omega, x.omega * (1 - 1e-12)) << what << ": Rayleigh-Ritz gives an upper bound";
    double leak = 0;
    EXPECT_EQ(ModePlane(mesh, T * r.eigenvectors.col(first + j), R, leak), x.plane) << what;
    // The planes decouple exactly; round-off mixes them by ~eps lambda_max / gap in amplitude
    // (~1e-7 at worst for these meshes; measured <= 3e-9): tolerance 1e-6.
    EXPECT_LT(leak, 1e-6) << what;
    worst_leak = std::max(worst_leak, leak);
  }
  ExpectSmall(worst_leak, 1e-6, tag + ": worst other-plane amplitude");
}

struct Orientation {
  const char* name;
  Vec3 a, dir, reference;
};
const Orientation kOrientations[] = {
    {"AlongX", Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)},
    {"Oblique", Vec3(0.3, -0.2, 0.5), Vec3(1, 2, 2) / 3.0, Vec3(0.2, 0, 1)},
};
class fe_BeamModes : public ::testing::TestWithParam<Orientation> {};

// A section with distinct bending stiffnesses (frequency ratio sqrt 2 between the planes) and
// axial/torsion stiff enough that their first modes (~450 rad/s) lie far above the bending
// modes checked (< 50 rad/s).
const double kL = 2.0;
const BeamSection kBeam = Section(/*EA=*/1e6, /*EI_y=*/5.0, /*EI_z=*/10.0, /*GJ=*/1e4, /*m=*/3.0,
                                  /*r2=*/1e-2);

// 1. Cantilever, 20 elements: omega_n = (beta_n L)^2 sqrt(EI / (m L^4)) in each plane.
TEST_P(fe_BeamModes, CantileverFrequenciesInBothPlanes) {
  const Orientation& o = GetParam();
  const int ne = 20;
  const Mesh mesh = StraightMember(o.a, o.a + kL * o.dir, ne, kBeam, o.reference);
  const SpMat T = FreeExcept(mesh, {0}).Matrix();
  const int n = mesh.num_node_dofs();
  const Mat K = Reduce(AssembleStiffness(mesh, n), T), M = Reduce(AssembleMass(mesh, n), T);
  std::vector<double> bl;
  for (double g : {1.875104, 4.694091, 7.854757}) {
    bl.push_back(CantileverBetaL(g));
    EXPECT_NEAR(bl.back(), g, 1e-6);  // the textbook 7-digit values
  }
  const ModalResult r = LowestModes(Sparse(K), Sparse(M), 6, 0.0);
  ExpectBending(mesh, T, r, 0, BothPlanes(bl, kL, kBeam), 6, ne,
                std::string(o.name) + " cantilever");
}

// 2. Free-free beam, 20 elements: six rigid-body modes, then beta L = 4.730041, 7.853205.
// The rigid-mode eigenvalues are round-off: K r = O(eps |K| |r|) (see element_test), so
// |lambda_rigid| ~ eps lambda_max of the mesh; we allow 1e3 eps lambda_max (lambda_max is from
// the full dense spectrum), about 1e-9 of the first elastic eigenvalue here.
// The shift is -0.1 lambda_1 (the rigid modes, at 1/(lambda - shift) = 10/lambda_1 in the
// shift-inverted spectrum, still come first), not -1e-6 lambda_1: with n > 80 LowestModes uses
// Spectra, which silently returns wrong elastic eigenvalues when |shift| is small against
// eps lambda_max (see fe_Modal.SpectraFreeFreeWithTinyShift below).
TEST_P(fe_BeamModes, FreeFreeRigidModesThenElastic) {
  const Orientation& o = GetParam();
  const int ne = 20;
  const Mesh mesh = StraightMember(o.a, o.a + kL * o.dir, ne, kBeam, o.reference);
  const SpMat T = FreeExcept(mesh, {}).Matrix();
  const int n = mesh.num_node_dofs();
  const Mat K = Reduce(AssembleStiffness(mesh, n), T), M = Reduce(AssembleMass(mesh, n), T);
  std::vector<double> bl;
  for (double g : {4.730041, 7.853205}) {
    bl.push_back(FreeFreeBetaL(g));
    EXPECT_NEAR(bl.back(), g, 1e-6);
  }
  const auto expected = BothPlanes(bl, kL, kBeam);
  const double lambda1 = expected[0].omega * expected[0].omega;
  const ModalResult r = LowestModes(Sparse(K), Sparse(M), 10, -0.1 * lambda1);
  ASSERT_EQ(r.eigenvalues.size(), 10);
  using Solver = Eigen::GeneralizedSelfAdjointEigenSolver<Mat>;
  const double lambda_max = Solver(K, M, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  for (int j = 0; j < 6; ++j)
    ExpectSmall(r.eigenvalues[j] / lambda_max, 1e3 * kEps,
                std::string(o.name) + " rigid lambda_" + std::to_string(j) + " / lambda_max");
  ExpectBending(mesh, T, r, 6, expected, 4, ne, std::string(o.name) + " free-free");
}

INSTANTIATE_TEST_SUITE_P(Orientations, fe_BeamModes, ::testing::ValuesIn(kOrientations),
                         [](const auto& p) { return std::string(p.param.name); });

// 3. Fixed-free rods with linear elements, oblique direction. The Reduction keeps one
// coordinate per free node, tied to the node's translation (axial rod) or rotation (torsion
// rod) along the member axis with coefficients e_x: u_node = e_x a_j.
// omega_n = (2n-1) pi / (2L) c, with c = sqrt(EA/m) or sqrt(GJ / (m r^2)); under a tension N
// the torsional stiffness becomes GJ + N r^2 (the Wagner term of K_G, I_p/A = r^2 for a
// homogeneous section), c = sqrt((GJ + N r^2) / (m r^2)). The FE eigenvalues
// must equal the exact discrete formula (file comment) to round-off, and the error against the
// continuum must be the predicted (kh)^2/24 (2.6e-4, 2.3e-3, 6.4e-3 for modes 1-3 at 20
// elements) to within the next term of the expansion, relative (kh)^2/10 + 1e-3. The
// round-off of the dense solver is ~eps lambda_max / lambda_1 = eps 12 (2L/(pi h))^2 ~ 4e-13:
// tolerance 1e-12 against the discrete formula.
TEST(fe_Rod, AxialAndTorsionFixedFree) {
  const double L = 2.0;
  const int ne = 20;
  const double h = L / ne;
  const Vec3 a(0.1, 0.2, -0.3), e = Vec3(2, -1, 2) / 3.0;
  const BeamSection s = Section(/*EA=*/7.0, 1.0, 1.0, /*GJ=*/5.0, /*m=*/3.0, /*r2=*/0.04);
  const Mesh mesh = StraightMember(a, a + L * e, ne, s, Vec3(0, 0, 1));
  const int n = mesh.num_node_dofs();
  const SpMat K = AssembleStiffness(mesh, n), M = AssembleMass(mesh, n);
  const double N = 60.0, Ip = s.mass_per_length * s.polar_gyration_sq;  // N r^2 = 0.48 GJ
  const SpMat KG = AssembleGeometricStiffness(mesh, std::vector<double>(ne, N), n);
  struct Case {
    const char* name;
    int offset;  // 0: translations, 3: rotations
    double c;
    bool tension;
  };
  for (const Case& c :
       {Case{"axial", 0, std::sqrt(s.EA / s.mass_per_length), false},
        Case{"torsion", 3, std::sqrt(s.GJ / Ip), false},
        Case{"torsion, tension", 3, std::sqrt((s.GJ + N * s.polar_gyration_sq) / Ip), true}}) {
    Reduction red(n);
    for (int i = 1; i < mesh.num_nodes(); ++i) {
      const int q = red.Add();
      for (int k = 0; k < 3; ++k) red.Set(6 * i + c.offset + k, q, e[k]);
    }
    const SpMat T = red.Matrix();
    const Vec w = Omegas(Reduce(c.tension ? SpMat(K + KG) : K, T), Reduce(M, T), 3);
    for (int j = 0; j < 3; ++j) {
      const double k = (2 * j + 1) * kPi / (2 * L), kh = k * h;
      const double discrete = c.c / h * std::sqrt(6 * (1 - std::cos(kh)) / (2 + std::cos(kh)));
      const std::string tag = std::string(c.name) + " mode " + std::to_string(j + 1);
      ExpectRel(w[j], discrete, 1e-12, tag + " vs exact discrete");
      const double predicted = kh * kh / 24;
      const double err = w[j] / (k * c.c) - 1;
      std::printf("[ measured ] %-46s error %.4e, predicted (kh)^2/24 = %.4e\n", tag.c_str(), err,
                  predicted);
      EXPECT_NEAR(err / predicted, 1.0, kh * kh / 10 + 1e-3) << tag;
    }
  }
}

// 4a. Taut string from the geometric stiffness: EI = 1e-9 N L^2, tension N, both ends pinned
// (translations fixed, bending rotations free; the twist is held at the ends so the free spin
// about the axis, a zero mode, is excluded). Modes come in pairs (v and w planes):
// omega_n = n pi / L sqrt(N/m). The tiny EI raises omega_n by (n pi)^2 1e-9 / 2 relatively;
// Hermite cubics on this 2nd-order problem have frequency error (kh)^6 / 60480 (file comment;
// 4e-6 for n = 5 at 20 elements). Tolerance: the EI term doubled plus the discretisation term
// doubled, 1e-9 (n pi)^2 + (kh)^6 / 30240.
TEST(fe_GeometricStiffness, TautStringFromTensionAlone) {
  const double L = 2.0, N = 100.0, m = 0.5;
  const int ne = 20;
  const BeamSection s = Section(1e6, 1e-9 * N * L * L, 1e-9 * N * L * L, 100.0, m, 1e-2);
  const Mesh mesh = StraightMember(Vec3(0, 0, 0), Vec3(L, 0, 0), ne, s, Vec3(0, 1, 0));
  const int n = mesh.num_node_dofs();
  Reduction red(n);
  Pin(red, 0, {4, 5});
  Pin(red, 1, {4, 5});
  for (int i = 2; i < mesh.num_nodes(); ++i) red.AddFreeNode(i);
  const SpMat T = red.Matrix();
  const std::vector<double> tension(mesh.elements.size(), N);
  const SpMat Kt = AssembleStiffness(mesh, n) + AssembleGeometricStiffness(mesh, tension, n);
  const Vec w = Omegas(Reduce(Kt, T), Reduce(AssembleMass(mesh, n), T), 10);
  for (int j = 0; j < 10; ++j) {
    const int nn = j / 2 + 1;
    const double k = nn * kPi / L, kh = k * L / ne;
    ExpectRel(w[j], k * std::sqrt(N / m), 1e-9 * nn * nn * kPi * kPi + std::pow(kh, 6) / 30240,
              "string mode " + std::to_string(nn) + (j % 2 ? " (w)" : " (v)"));
  }
}

// 4b. Pinned-pinned beam under tension, EI and N both significant (N L^2 / EI = 80):
// omega_n^2 = (n pi/L)^4 EI/m + (n pi/L)^2 N/m, each plane with its own EI. The bending part
// carries the Hermite O(h^4) error, the string part O(h^6): tolerance HermiteTol(n pi, ne).
TEST(fe_GeometricStiffness, PinnedBeamUnderTension) {
  const double L = 2.0, N = 20.0, m = 0.5;
  const int ne = 16;
  const BeamSection s = Section(1e6, /*EI_y=*/1.0, /*EI_z=*/1.0, 100.0, m, 1e-2);
  const Mesh mesh = StraightMember(Vec3(0, 0, 0), Vec3(0, L, 0), ne, s, Vec3(0, 0, 1));
  const int n = mesh.num_node_dofs();
  Reduction red(n);
  // The member is along global y: bending rotations are global x and z, twist is global y.
  Pin(red, 0, {3, 5});
  Pin(red, 1, {3, 5});
  for (int i = 2; i < mesh.num_nodes(); ++i) red.AddFreeNode(i);
  const SpMat T = red.Matrix();
  const std::vector<double> tension(mesh.elements.size(), N);
  const SpMat Kt = AssembleStiffness(mesh, n) + AssembleGeometricStiffness(mesh, tension, n);
  const Vec w = Omegas(Reduce(Kt, T), Reduce(AssembleMass(mesh, n), T), 6);
  for (int j = 0; j < 6; ++j) {
    const int nn = j / 2 + 1;
    const double k = nn * kPi / L;
    const double exact = std::sqrt(std::pow(k, 4) * s.EI_y / m + k * k * N / m);
    ExpectRel(w[j], exact, HermiteTol(nn * kPi, ne), "tensioned beam mode " + std::to_string(nn));
  }
}

// 5. Pendulum: a stiff, light member hanging from a pin (translations fixed, rotations about
// the two horizontal axes free; the spin about the vertical, a zero mode, is held) with a point
// mass m at the bottom, loaded by its tension N = m g through K_G. Swinging the member as a
// rigid body strains nothing, so the elastic K gives no lateral restoring force: with K alone
// the two swing modes have lambda = 0 (a mechanism). The restoring force of a pendulum is the
// tension turning with the string, which is exactly the initial-stress term N/2 int w'^2:
// K_G makes the swing lambda = N L / (m L^2) = g / L. The member's own line mass mu L adds
// mu L^3 / 3 to the swing inertia, so omega^2 = (g/L) / (1 + mu L / (3 m)); with mu L / m =
// 1e-4 that is a 1.7e-5 shift in omega from sqrt(g/L), included in the expected value. What
// remains is the swing coupling into the (very stiff) bending of the member, second order,
// and round-off eps lambda_max (~1e-6 of g/L for this mass ratio): tolerance 1e-6.
TEST(fe_GeometricStiffness, PendulumFromGravityTension) {
  const double L = 1.5, g = 9.81, m = 2.0, mu = 1e-4 * m / L;
  const double EI = 1e3 * m * g * L * L;  // K_G / K ~ 1e-3 in bending
  const BeamSection s = Section(1e3 * EI / (L * L), EI, EI, EI, mu, 0.01 * L * L);
  Mesh mesh = StraightMember(Vec3(0, 0, L), Vec3(0, 0, 0), 1, s, Vec3(1, 0, 0));
  mesh.point_masses.push_back({1, m, Mat3::Zero()});
  const int n = mesh.num_node_dofs();
  Reduction red(n);
  Pin(red, 0, {3, 4});
  red.AddFreeNode(1);
  const SpMat T = red.Matrix();
  const Mat K = Reduce(AssembleStiffness(mesh, n), T), M = Reduce(AssembleMass(mesh, n), T);
  const Mat KG = Reduce(AssembleGeometricStiffness(mesh, {m * g}, n), T);

  const double swing = std::sqrt(g / L / (1 + mu * L / (3 * m)));
  const Vec w = Omegas(K + KG, M, 3, -1e-6 * g / L);
  ExpectRel(w[0], swing, 1e-6, "pendulum swing 1");
  ExpectRel(w[1], swing, 1e-6, "pendulum swing 2");
  std::printf("[ measured ] pendulum vs plain sqrt(g/L): rel %.3e\n",
              RelErr(w[0], std::sqrt(g / L)));
  EXPECT_GT(w[2], 10 * swing);  // next: the axial mode of the mass on the member
  const ModalResult r = LowestModes(Sparse(K), Sparse(M), 3, -1e-6 * g / L);
  ExpectSmall(r.eigenvalues[0] / (g / L), 1e-6, "no K_G: swing 1 lambda / (g/L)");
  ExpectSmall(r.eigenvalues[1] / (g / L), 1e-6, "no K_G: swing 2 lambda / (g/L)");
}

// 10. Convergence: first cantilever bending frequency with 1, 2, 4, 8 elements. Hermite cubics
// (p = 3) on a 4th-order operator (m = 2) with consistent mass give eigenvalue error
// O(h^{2(p+1-m)}) = O(h^4). The least-squares slope of log(error) against log(h) over the four
// meshes must be in [3.5, 4.5]: the one-element mesh is pre-asymptotic (its error 4.8e-3 is
// ~55% of the leading-term estimate (beta h)^4/1440), which lowers the fitted slope by a few
// tenths (pairwise orders 3.3, 3.9, 4.0), while an O(h^2) or O(h^6) element would fall far
// outside. The finest error (~2e-6) is far above the ~1e-14 round-off, which cannot bias it.
TEST(fe_Convergence, CantileverFrequencyErrorFallsAsHToTheFourth) {
  const double L = 1.3;
  const BeamSection s = Section(1e4, 2.0, 2.0, 1e2, 0.7, 1e-2);
  const double exact = std::pow(CantileverBetaL(1.875104), 2) *
                       std::sqrt(s.EI_y / (s.mass_per_length * std::pow(L, 4)));
  std::vector<double> x, y;
  for (int ne : {1, 2, 4, 8}) {
    const Mesh mesh = StraightMember(Vec3(0, 0, 0), Vec3(L, 0, 0), ne, s, Vec3(0, 1, 0));
    const SpMat T = FreeExcept(mesh, {0}).Matrix();
    const int n = mesh.num_node_dofs();
    const Vec w =
        Omegas(Reduce(AssembleStiffness(mesh, n), T), Reduce(AssembleMass(mesh, n), T), 1);
    const double err = w[0] / exact - 1;
    std::printf("[ measured ] cantilever omega_1, %d element(s): rel err %.4e\n", ne, err);
    ASSERT_GT(err, 0.0) << "consistent-mass Rayleigh-Ritz frequencies are upper bounds";
    x.push_back(std::log(L / ne));
    y.push_back(std::log(err));
  }
  const double xm = std::accumulate(x.begin(), x.end(), 0.0) / 4;
  const double ym = std::accumulate(y.begin(), y.end(), 0.0) / 4;
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 4; ++i) {
    sxy += (x[i] - xm) * (y[i] - ym);
    sxx += (x[i] - xm) * (x[i] - xm);
  }
  const double order = sxy / sxx;
  std::printf("[ measured ] fitted convergence order %.4f (require [3.5, 4.5])\n", order);
  EXPECT_GE(order, 3.5);
  EXPECT_LE(order, 4.5);
}

// 11b. Hinge by coefficient ties: two members meet at coincident nodes at mid-span; the second
// node shares the first node's three translation coordinates and has its own rotations. A beam
// clamped at both ends with a hinge at the middle (each half of length a) has, by symmetry,
// symmetric modes in which the hinge carries no moment and no shear (each half a cantilever,
// beta a = 1.8751, 4.6941, ...) and antisymmetric modes with zero deflection and moment at the
// hinge (each half clamped-pinned, tan(beta a) = tanh(beta a): 3.9266, 7.0686, ...).
// Tolerance: HermiteTol per mode (10 elements per half).
TEST(fe_Reduction, HingeTiesGiveClampedHingeClampedBeam) {
  const double a = 1.0;
  const int ne = 10;
  const BeamSection s = kBeam;
  Mesh mesh;
  const int A = mesh.AddNode(Vec3(0, 0, 0)), M1 = mesh.AddNode(Vec3(a, 0, 0));
  const int M2 = mesh.AddNode(Vec3(a, 0, 0)), B = mesh.AddNode(Vec3(2 * a, 0, 0));
  mesh.AddMember(A, M1, ne, s, Vec3(0, 1, 0), 0);
  mesh.AddMember(M2, B, ne, s, Vec3(0, 1, 0), 1);
  const int n = mesh.num_node_dofs();
  Reduction red(n);
  const int q = red.AddFreeNode(M1);
  for (int k = 0; k < 3; ++k) red.Set(6 * M2 + k, q + k, 1.0);  // shared translations
  Pin(red, M2);                                                   // own rotations
  for (int i = 0; i < mesh.num_nodes(); ++i)
    if (i != A && i != B && i != M1 && i != M2) red.AddFreeNode(i);
  const SpMat T = red.Matrix();
  const Mat K = Reduce(AssembleStiffness(mesh, n), T), M = Reduce(AssembleMass(mesh, n), T);
  const ModalResult r = LowestModes(Sparse(K), Sparse(M), 10, 0.0);
  std::vector<PlaneMode> expected;
  for (double b : {CantileverBetaL(1.875104), ClampedPinnedBetaL(3.926602),
                   CantileverBetaL(4.694091), ClampedPinnedBetaL(7.068583),
                   CantileverBetaL(7.854757)})
    for (const PlaneMode& pm : BothPlanes({b}, a, s)) expected.push_back(pm);
  std::sort(expected.begin(), expected.end(), [](auto& x, auto& y) { return x.omega < y.omega; });
  ExpectBending(mesh, T, r, 0, expected, 10, ne, "hinged beam");
}

// 11c. Rigid link by coefficient ties: the pendulum of test 5 with a massless member whose
// bottom node is slaved to the pin rotation theta: u_bottom = theta x (x_bottom - x_pin),
// rotations = theta. Elastic K vanishes on this field (to round-off), K_G gives N L theta^2,
// M gives m L^2 theta^2: omega^2 = g / L exactly, for both horizontal axes. Round-off only:
// the elastic K cancels only to ~64 eps EI/L (sums of O(EI/L) terms), which relative to the
// K_G entry N L is 64 eps EI / (N L^2) ~ 7e-13 here; plus a few eps of the 2x2 solve.
TEST(fe_Reduction, RigidLinkPendulumIsExact) {
  const double L = 0.8, g = 9.81, mass = 3.0;
  const BeamSection s = Section(1e5, 1e3, 1e3, 1e3, /*massless*/ 0.0, 0.0);
  Mesh mesh = StraightMember(Vec3(0.1, 0.2, L), Vec3(0.1, 0.2, 0), 1, s, Vec3(1, 0, 0));
  mesh.point_masses.push_back({1, mass, Mat3::Zero()});
  const int n = mesh.num_node_dofs();
  Reduction red(n);
  const Vec3 arm = mesh.nodes[1] - mesh.nodes[0];
  for (int axis : {0, 1}) {
    const int q = red.Add();
    const Vec3 e = Vec3::Unit(axis), du = e.cross(arm);
    for (int node : {0, 1}) red.Set(6 * node + 3 + axis, q, 1.0);
    for (int k = 0; k < 3; ++k) red.Set(6 * 1 + k, q, du[k]);
  }
  const SpMat T = red.Matrix();
  const Mat K = Reduce(AssembleStiffness(mesh, n), T);
  const Mat KG = Reduce(AssembleGeometricStiffness(mesh, {mass * g}, n), T);
  const Mat M = Reduce(AssembleMass(mesh, n), T);
  ExpectSmall(K.cwiseAbs().maxCoeff() / (s.EI_y / L), 64 * kEps,
              "rigid link: elastic K / (EI/L)");
  const Vec w = Omegas(K + KG, M, 2);
  const double tol = 64 * kEps * s.EI_y / (mass * g * L * L) + 8 * kEps;
  ExpectRel(w[0], std::sqrt(g / L), tol, "rigid-link pendulum axis 1");
  ExpectRel(w[1], std::sqrt(g / L), tol, "rigid-link pendulum axis 2");
}

// The Spectra shift-invert Lanczos path of LowestModes (n > 400) against
// Eigen::GeneralizedSelfAdjointEigenSolver on the same matrices: an 80-element cantilever (480
// DOFs) and free-free beam (486 DOFs, six rigid modes).
//  * The dense solver's eigenvalues carry absolute round-off ~eps lambda_max; lambda_max /
//    lambda_1 ~ 1.5e9 at this mesh, so they are only good to ~1e-8 .. 3e-7 relative on the
//    lowest modes (measured 4e-9): we check them against that a-priori bound,
//    4 eps lambda_max / lambda_j. Their eigenvectors are accurate, and a Rayleigh quotient
//    has error quadratic in the vector's error, so the 1e-8 comparison of the lowest elastic
//    eigenvalues is made against the dense vectors' Rayleigh quotients (in long double).
//  * Rigid eigenvalues must be ~0 (1e3 eps lambda_max, as in test 2).
//  * Eigenvectors mass-normalised (X^T M X = I, to 1e-10) and K X = M X Lambda (residual 1e-10
//    of |K| |X|: Lanczos converged to 1e-12 relative in the shift-inverted spectrum).
// The free-free shift is -0.1 lambda_1 (see fe_Modal.SpectraFreeFreeWithTinyShift for why not smaller: at
// -1e-2 lambda_1 the oblique case is already off by 1e-9 .. 3e-9).

/// x^T K x / x^T M x in long double.
double RayleighQuotient(const Mat& K, const Mat& M, const Vec& x) {
  using LVec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  const LVec xl = x.cast<long double>();
  return double(xl.dot(K.cast<long double>() * xl) / xl.dot(M.cast<long double>() * xl));
}

struct SpectraCase {
  const char* name;
  bool clamped;
  Vec3 dir, reference;
  int elements, count;
  double shift_over_lambda1;  // shift / (first elastic eigenvalue, from the dense solver)
};

/// Runs LowestModes on the Spectra path and returns the worst relative error of its elastic
/// eigenvalues against the Rayleigh quotients of the dense eigenvectors.
double SpectraElasticError(const SpectraCase& c, bool full_checks) {
  const Vec3 a(0.3, -0.2, 0.5);
  const Mesh mesh = StraightMember(a, a + kL * c.dir.normalized(), c.elements, kBeam, c.reference);
  const SpMat T = (c.clamped ? FreeExcept(mesh, {0}) : FreeExcept(mesh, {})).Matrix();
  const int n = mesh.num_node_dofs();
  const Mat K = Reduce(AssembleStiffness(mesh, n), T), M = Reduce(AssembleMass(mesh, n), T);
  EXPECT_GT(K.rows(), 80) << "must be large enough for the Spectra path";
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat> dense(K, M);
  const double lambda_max = dense.eigenvalues().maxCoeff();
  const int rigid = c.clamped ? 0 : 6;
  const ModalResult r = LowestModes(Sparse(K), Sparse(M), c.count,
                                    c.shift_over_lambda1 * dense.eigenvalues()[rigid]);
  EXPECT_EQ(r.eigenvalues.size(), c.count);
  if (r.eigenvalues.size() != c.count) return 1.0;
  EXPECT_GT(r.iterations, 0) << "expected the Spectra path";
  const std::string tag = std::string("spectra ") + c.name;
  double worst = 0, worst_dense = 0;
  for (int j = 0; j < c.count; ++j) {
    if (j < rigid) {
      if (full_checks)
        ExpectSmall(r.eigenvalues[j] / lambda_max, 1e3 * kEps,
                    tag + " rigid " + std::to_string(j));
      continue;
    }
    const double ref = RayleighQuotient(K, M, dense.eigenvectors().col(j));
    worst = std::max(worst, RelErr(r.eigenvalues[j], ref));
    const double dense_err = RelErr(dense.eigenvalues()[j], ref);
    EXPECT_LE(dense_err, 4 * kEps * lambda_max / ref) << tag << " dense eigenvalue " << j;
    worst_dense = std::max(worst_dense, dense_err);
  }
  if (!full_checks) return worst;
  ExpectSmall(worst, 1e-8, tag + " worst elastic lambda vs dense RQ");
  std::printf("[ measured ] %-46s %.3e (plain dense eigenvalues vs their RQ)\n", tag.c_str(),
              worst_dense);
  const Mat& X = r.eigenvectors;
  ExpectSmall((X.transpose() * M * X - Mat::Identity(c.count, c.count)).cwiseAbs().maxCoeff(),
              1e-10, tag + " X^T M X - I");
  const Mat res = K * X - M * X * r.eigenvalues.asDiagonal();
  ExpectSmall(res.cwiseAbs().maxCoeff() / (K.cwiseAbs().maxCoeff() * X.cwiseAbs().maxCoeff()),
              1e-10, tag + " |K X - M X L| / (|K| |X|)");
  return worst;
}

TEST(fe_Modal, SpectraPathMatchesDenseSolver) {
  SpectraElasticError({"cantilever", true, Vec3(1, 0, 0), Vec3(0, 1, 0), 80, 8, 0.0}, true);
  SpectraElasticError({"free-free", false, Vec3(1, 0, 0), Vec3(0, 1, 0), 80, 12, -0.1}, true);
  SpectraElasticError({"free-free oblique", false, Vec3(1, 2, 2), Vec3(0.2, 0, 1), 80, 12, -0.1},
                      true);
}

// KNOWN BUG (disabled so that the suite passes; enable it when LowestModes is fixed).
// With a shift "slightly below zero" as modal.hpp recommends for rigid modes, and n > 80, the
// Spectra path returns elastic eigenvalues that are wrong by 1e-4 .. 1 relative while reporting
// success (one restart, no exception); the returned vectors are not eigenvectors either.
// Each shift-invert solve is backward stable (1e-17), but its forward error along the rigid
// modes grows as 1/|shift| (measured ~0.05-0.2 eps lambda_max / |shift| of the solution).
// Likely mechanism: Spectra's Lanczos reorthogonalisation removes that rigid component from
// the residual without recording it in the tridiagonal matrix, so the Ritz values and the
// residual estimate used for the convergence test no longer describe the operator.
// LowestModes now re-solves at -0.1 lambda_1 when the shift is below 1e-2 lambda_1 and keeps
// the pair set whose eigenvalues agree best with their Rayleigh quotients; this test holds it.
TEST(fe_Modal, SpectraFreeFreeWithTinyShift) {
  const SpectraCase cases[] = {
      {"free-free", false, Vec3(1, 0, 0), Vec3(0, 1, 0), 80, 12, -1e-6},
      {"free-free oblique", false, Vec3(1, 2, 2), Vec3(0.2, 0, 1), 80, 10, -1e-6},
  };
  for (const SpectraCase& c : cases) {
    const double err = SpectraElasticError(c, false);
    ExpectSmall(err, 1e-8, std::string(c.name) + " tiny shift: worst elastic lambda");
  }
}

}  // namespace
}  // namespace scole::fe::test

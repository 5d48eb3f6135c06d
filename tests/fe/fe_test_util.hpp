#pragma once
/// @file fe_test_util.hpp
/// Small helpers shared by the closed-form finite-element tests: straight-member meshes,
/// boundary conditions as fe::Reduction, reduced matrices, characteristic-equation roots and a
/// relative-error check that also prints the measured number (run the binary to see them).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include "scole/fe/assembly.hpp"
#include "scole/fe/beam_element.hpp"
#include "scole/fe/mesh.hpp"
#include "scole/fe/modal.hpp"

namespace scole::fe::test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kEps = std::numeric_limits<double>::epsilon();

inline BeamSection Section(double EA, double EI_y, double EI_z, double GJ, double m,
                           double r2) {
  BeamSection s;
  s.EA = EA;
  s.EI_y = EI_y;
  s.EI_z = EI_z;
  s.GJ = GJ;
  s.mass_per_length = m;
  s.polar_gyration_sq = r2;
  return s;
}

/// A straight member a -> b cut into `count` elements. Node 0 is a, node 1 is b, the interior
/// nodes follow (that is how Mesh::AddMember numbers them).
inline Mesh StraightMember(const Vec3& a, const Vec3& b, int count, const BeamSection& s,
                           const Vec3& reference) {
  Mesh mesh;
  const int n1 = mesh.AddNode(a);
  const int n2 = mesh.AddNode(b);
  mesh.AddMember(n1, n2, count, s, reference, 0);
  return mesh;
}

/// Every node free except those listed, which get no coordinates (clamped).
inline Reduction FreeExcept(const Mesh& mesh, const std::vector<int>& clamped) {
  Reduction r(mesh.num_node_dofs());
  for (int i = 0; i < mesh.num_nodes(); ++i)
    if (std::find(clamped.begin(), clamped.end(), i) == clamped.end()) r.AddFreeNode(i);
  return r;
}

/// Pinned node: translations fixed, coordinates for the listed rotation DOFs (3 = thx, 4, 5).
inline void Pin(Reduction& r, int node, const std::vector<int>& rotations = {3, 4, 5}) {
  for (int k : rotations) r.Set(6 * node + k, r.Add(), 1.0);
}

/// T^T A T.
inline Mat Reduce(const SpMat& A, const SpMat& T) { return Mat(SpMat(T.transpose() * A * T)); }
inline SpMat Sparse(const Mat& A) { return A.sparseView(0.0, 0.0); }

/// Angular frequencies sqrt(lambda) of the `count` modes above `shift`.
inline Vec Omegas(const Mat& K, const Mat& M, int count, double shift = 0.0) {
  const ModalResult r = LowestModes(Sparse(K), Sparse(M), count, shift);
  return r.eigenvalues.cwiseMax(0.0).cwiseSqrt();
}

/// Root of f in [lo, hi] by bisection to machine precision (f changes sign in the bracket).
inline double Bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 4 * kEps * hi; ++i) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/// beta L of Euler-Bernoulli beams to full double precision (the 7-digit textbook values are
/// only good to ~1e-7, too coarse for the fine-mesh checks), bracketed near `guess`.
/// Each equation is divided by cosh(x) so that it stays O(1).
inline double CantileverBetaL(double guess) {  // cos x cosh x + 1 = 0
  return Bisect([](double x) { return std::cos(x) + 1.0 / std::cosh(x); }, guess - 0.05,
                guess + 0.05);
}
inline double FreeFreeBetaL(double guess) {  // cos x cosh x - 1 = 0
  return Bisect([](double x) { return std::cos(x) - 1.0 / std::cosh(x); }, guess - 0.05,
                guess + 0.05);
}
inline double ClampedPinnedBetaL(double guess) {  // tan x = tanh x
  return Bisect([](double x) { return std::sin(x) - std::cos(x) * std::tanh(x); },
                guess - 0.05, guess + 0.05);
}

inline double RelErr(double actual, double expected) {
  return std::abs(actual - expected) / std::abs(expected);
}

/// EXPECT |actual/expected - 1| <= tol, printing the measured error for the report.
inline void ExpectRel(double actual, double expected, double tol, const std::string& what) {
  const double e = RelErr(actual, expected);
  std::printf("[ measured ] %-46s rel err %.3e  (tol %.1e)\n", what.c_str(), e, tol);
  EXPECT_LE(e, tol) << what << ": actual " << actual << ", expected " << expected;
}

/// EXPECT |value| <= tol for a quantity that should vanish, printing it.
inline void ExpectSmall(double value, double tol, const std::string& what) {
  std::printf("[ measured ] %-46s |value| %.3e  (tol %.1e)\n", what.c_str(), std::abs(value), tol);
  EXPECT_LE(std::abs(value), tol) << what;
}

/// Six rigid-body modes of a free mesh about the origin, columns [t_x t_y t_z r_x r_y r_z]:
/// translation t: u = t, theta = 0; rotation r: u = r x x_node, theta = r.
inline Mat RigidModes(const Mesh& mesh) {
  Mat R = Mat::Zero(mesh.num_node_dofs(), 6);
  for (int i = 0; i < mesh.num_nodes(); ++i)
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = Vec3::Unit(k);
      R.block<3, 1>(6 * i, k) = e;
      R.block<3, 1>(6 * i, 3 + k) = e.cross(mesh.nodes[i]);
      R.block<3, 1>(6 * i + 3, 3 + k) = e;
    }
  return R;
}

}  // namespace scole::fe::test

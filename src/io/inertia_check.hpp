#pragma once
// The test for a physical inertia matrix, shared by the YAML and URDF readers (private to src/io).
#include <Eigen/Eigenvalues>
#include <string>

#include "scole/core/types.hpp"

namespace scole::io::detail {

inline constexpr const char* kPhysicalInertia = "a positive semi-definite inertia with I1 + I2 >= I3";

/// Empty if the symmetric `I` is a physical inertia matrix, else "principal moments a, b, c".
/// Physical: positive semi-definite, and the triangle inequality I1 + I2 >= I3 of a real mass
/// distribution. Fitted data (the SCOLE plate: 10.917 + 39.747 = 50.664 < 50.685) can break the
/// latter by rounding; a shortfall up to 0.1 % of I3 is accepted (the mass matrix stays positive
/// definite either way), more is a typing error.
inline std::string InertiaProblem(const Mat3& I) {
  const Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  const Vec3 p = es.eigenvalues();
  const double tol = 1e-12 * p.cwiseAbs().maxCoeff();
  if (I.allFinite() && p.minCoeff() >= -tol && p[0] + p[1] >= p[2] * (1 - 1e-3)) return {};
  return "principal moments " + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]);
}

}  // namespace scole::io::detail

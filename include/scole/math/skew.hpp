#pragma once
/// @file skew.hpp
/// Skew-symmetric matrices. The paper's tilde (Eq. 10) is the NEGATIVE of the usual
/// cross-product matrix: tilde(v) w = -(v x w) = w x v. Code uses Cross() everywhere and
/// Tilde() only where a formula is transcribed from the paper (see docs/theory.md).
#include "scole/core/types.hpp"

namespace scole::math {

/// [v x]: Cross(v) * w == v.cross(w).
inline Mat3 Cross(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// The paper's tilde of Eq. 10: Tilde(v) = -Cross(v).
inline Mat3 Tilde(const Vec3& v) { return -Cross(v); }

}  // namespace scole::math

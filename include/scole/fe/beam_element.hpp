#pragma once
/// @file beam_element.hpp
/// The 3-D beam element of Sec. VIII: Hermite-cubic bending in two planes, linear axial and
/// torsion, consistent mass (with torsional inertia), and the geometric stiffness of an axial
/// preload. Twelve DOFs, node by node: [u v w thx thy thz] at node 1, then node 2.
#include <Eigen/Core>

#include "scole/core/types.hpp"

namespace scole::fe {

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

/// Cross-section properties (Table 1), in the model's units.
struct BeamSection {
  double EA = 0;               ///< axial stiffness [force]
  double EI_y = 0;             ///< bending stiffness about local y (w, thy plane) [force length^2]
  double EI_z = 0;             ///< bending stiffness about local z (v, thz plane) [force length^2]
  double GJ = 0;               ///< torsional stiffness [force length^2]
  double mass_per_length = 0;  ///< m/h [mass/length]
  double polar_gyration_sq = 0;  ///< I_xx/m: polar mass moment per unit mass [length^2]
};

/// One straight element between two positions, with its local frame.
/// Local x runs node 1 -> node 2; local y is the reference vector made normal to x; z = x * y.
class BeamElement {
 public:
  /// @param x1,x2 end positions; @param reference a vector not parallel to x2 - x1.
  BeamElement(const Vec3& x1, const Vec3& x2, const BeamSection& section, const Vec3& reference);

  double length() const { return length_; }
  /// Rows are the local axes expressed in the global frame (v_local = R * v_global).
  const Mat3& rotation() const { return R_; }
  const BeamSection& section() const { return section_; }

  Mat12 LocalStiffness() const;
  Mat12 LocalMass() const;
  /// Initial-stress stiffness for the axial force N (tension positive), local frame.
  Mat12 LocalGeometricStiffness(double N) const;

  Mat12 Stiffness() const { return ToGlobal(LocalStiffness()); }
  Mat12 Mass() const { return ToGlobal(LocalMass()); }
  Mat12 GeometricStiffness(double N) const { return ToGlobal(LocalGeometricStiffness(N)); }

  /// Translation interpolation at xi = s/L in [0, 1], global frame: u(xi) = N(xi) d_e for the
  /// 12 global element DOFs d_e (linear axial, Hermite-cubic bending).
  Eigen::Matrix<double, 3, 12> Shape(double xi) const;
  /// The part of Mass() that is not translation: the torsional inertia of the section.
  /// Mass() == RotaryMass() + rho * integral of Shape^T Shape ds.
  Mat12 RotaryMass() const { return ToGlobal(LocalRotaryMass()); }

  /// Axial force (tension positive) from the global nodal displacements: EA (u2 - u1) / L.
  double AxialForce(const Vec12& u_global) const;

 private:
  Mat12 ToGlobal(const Mat12& local) const;
  Mat12 LocalRotaryMass() const;
  double length_;
  Mat3 R_;
  BeamSection section_;
};

/// 6x6 mass matrix of a rigid body about a reference point P, for the DOFs [u_P, theta]
/// (small rotation theta): translation of a body point x is u_P + theta x (x - P).
/// @param mass body mass; @param c centre of mass minus P; @param inertia_com about the centre.
Eigen::Matrix<double, 6, 6> RigidBodyMass(double mass, const Vec3& c, const Mat3& inertia_com);

}  // namespace scole::fe

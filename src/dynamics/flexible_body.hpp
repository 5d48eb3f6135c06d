#pragma once
// The reference body and its appendage as one free flexible body about the pivot (O in free
// flight, the joint B in the laboratory): the q-dependent inertia and the velocity-dependent
// inertial forces of the Boltzmann-Hamel equations in the body frame (docs/theory.md, Sec. 7).
// Shared by the free, orbit and laboratory equations. Private to the dynamics module.
#include <array>

#include "scole/dynamics/inertia_integrals.hpp"

namespace scole::dynamics {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

class FlexibleBody {
 public:
  explicit FlexibleBody(const InertiaIntegrals& ii);
  const InertiaIntegrals& integrals() const { return I_; }

  /// Fills the q-dependent quantities: S = S0 + Phi_bar q, J(q), I(q), B = [Phi_bar; Phi_tilde + Psi(q)].
  void Configure(const Eigen::Ref<const Vec>& q);
  /// Adds the velocity-dependent inertial forces to the right sides of
  ///   [A B; B^T M_A] [V'; w'; q''] = [f6; fq]   (V' the body-frame rate of V).
  /// Configure(q) first.
  void AddInertialForces(const Vec3& V, const Vec3& w, const Eigen::Ref<const Vec>& qd, Vec6& f6,
                         Eigen::Ref<Vec> fq);
  /// A = [m 1, -[S x]; [S x], I(q)] and B (6 x n). Configure(q) first.
  Mat6 RigidMass() const;
  const Mat& B() const { return B_; }
  const Vec3& S() const { return S_; }   ///< first moment about the pivot, deformed
  const Mat3& J() const { return J_; }   ///< int r r^T dm, deformed
  const std::array<Vec, 9>& Mq() const { return Mq_; }  ///< M_kl q
  /// Momenta in the body frame: linear p and angular h about the pivot.
  Vec3 LinearMomentum(const Vec3& V, const Vec3& w, const Eigen::Ref<const Vec>& qd) const;
  Vec3 AngularMomentum(const Vec3& V, const Vec3& w, const Eigen::Ref<const Vec>& qd) const;
  double KineticEnergy(const Vec3& V, const Vec3& w, const Eigen::Ref<const Vec>& qd) const;

 private:
  const InertiaIntegrals& I_;
  int n_;
  std::array<Vec, 9> Mq_;
  Vec Wqd_[3];
  Mat B_;
  Vec3 S_ = Vec3::Zero();
  Mat3 Iq_ = Mat3::Zero(), J_ = Mat3::Zero();
};

}  // namespace scole::dynamics

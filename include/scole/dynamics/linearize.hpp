#pragma once
/// @file linearize.hpp
/// The first-order perturbation equations in the form of Eq. 50,
///   M x'' + G(t) x' + (K_S(t) + K_NS(t)) x = F*(t),
/// of the nonlinear free/orbit equations (Eq. 18, x = [R_1 | beta | q]) and of the nonlinear
/// laboratory equations (Eq. 32, x = [eta | beta | q] about the hanging state), about a rigid
/// reference motion, by exact linearisation: central differences of the nonlinear accelerations
/// in the perturbation coordinates (Eqs. 37-42: R = R_0 + C_0^T R_1, C = exp(-[beta x]) C_0,
/// w = w_0 + beta' + w_0 x beta). The reference is made an exact solution of the rigid rows by the
/// zero-order resultants it needs (Eqs. 44, 47: returned), so F* is the maneuver's load on the
/// flexible coordinates (Q_0 of Eq. 46c, gravity's change, the cable's share of the joint force).
///
/// In free space this reproduces FirstOrderFree::Assemble (tests/dynamics/linearize_test.cpp);
/// in orbit it adds the gravity-gradient terms (H-bar of Eq. 46a), in the laboratory the cable
/// and gravity terms of Eq. 52. Accuracy: ~1e-8 relative (differencing), stated by the tests.
/// The systems must be built without a loads callback (the resultants are computed here).
#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <vector>

#include "scole/dynamics/nonlinear_free.hpp"
#include "scole/dynamics/nonlinear_lab.hpp"

namespace scole::dynamics {

/// The rigid (zero-order) motion at one instant.
struct RigidReference {
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< body -> inertial
  Vec3 R = Vec3::Zero();   ///< free/orbit: inertial position of O (orbit: from the Earth's centre)
  Vec3 V = Vec3::Zero();   ///< velocity of the pivot, body frame (laboratory: 0, B is fixed)
  Vec3 dV = Vec3::Zero();  ///< its body-frame rate
  Vec3 w = Vec3::Zero(), dw = Vec3::Zero();  ///< angular velocity and acceleration, body frame
};

struct LinearizedMatrices {
  Mat M, G, K_S, K_NS;  ///< K_S = (K + K^T)/2, K_NS = (K - K^T)/2 of the whole stiffness K
  Vec F;                ///< F*: the maneuver's forcing
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();  ///< zero-order resultants on the body
};

LinearizedMatrices Linearize(NonlinearFree& sys, const RigidReference& ref);
LinearizedMatrices Linearize(NonlinearLab& sys, const RigidReference& ref);

}  // namespace scole::dynamics

namespace scole::dynamics {

/// The linearised equations tabulated along the maneuver and integrated as a linear
/// time-varying system, M(t) x'' + G(t) x' + K(t) x = F*(t), matrices interpolated linearly
/// between the knots (M varies in the laboratory: the cable's coordinates are inertial). y = [x | x'].
class TabulatedLinear : public integrate::OdeSystem {
 public:
  TabulatedLinear(std::vector<double> times, const std::vector<LinearizedMatrices>& knots);
  int size() const override { return 2 * n_; }
  bool Rhs(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> ydot) override;

 private:
  int n_;
  std::vector<double> t_;
  std::vector<Mat> M_, G_, K_;
  std::vector<Vec> F_;
  Mat Mi_, Gi_, Ki_;  // workspace
  Vec Fi_;
  Eigen::LLT<Mat> llt_;
};

}  // namespace scole::dynamics

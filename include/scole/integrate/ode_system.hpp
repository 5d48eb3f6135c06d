#pragma once
/// @file ode_system.hpp
/// The interface of an ODE y' = f(t, y) for the integrators (cvode_integrator.hpp): what a set
/// of equations implements to be integrated. Only Eigen and std types: a module that writes
/// equations (dynamics) includes this header, never the CVODE wrapper's.
#include "scole/core/types.hpp"

namespace scole::integrate {

/// The system to integrate. Rhs must not allocate (it is called thousands of times per run);
/// it may return false to report a recoverable failure (CVODE retries with a smaller step).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  /// The state's size, the length of y and ydot.
  virtual int size() const = 0;
  /// ydot = f(t, y) (both of size()).
  virtual bool Rhs(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> ydot) = 0;
  /// Optional dense Jacobian df/dy (BDF only). Systems that have one return true from
  /// HasJacobian(); CVODE then uses it instead of difference quotients.
  virtual bool HasJacobian() const { return false; }
  /// J = df/dy at (t, y), size() x size().
  virtual bool Jacobian(double /*t*/, const Eigen::Ref<const Vec>& /*y*/, Eigen::Ref<Mat> /*J*/) { return false; }
  /// Optional: the system solves BDF's Newton systems (I - gamma J) x = b itself, exploiting
  /// its structure (a second-order system needs an N x N factorisation, not 2N x 2N). When
  /// HasNewtonSolver(), CVODE calls NewtonSetup when it would refactor its matrix and
  /// NewtonSolve for each Newton iteration (b in, x out, in place). Both must not allocate.
  virtual bool HasNewtonSolver() const { return false; }
  /// Prepares the solves of (I - gamma J(t, y)) x = b.
  virtual bool NewtonSetup(double /*t*/, const Eigen::Ref<const Vec>& /*y*/, double /*gamma*/) { return false; }
  /// bx: b in, x out (size()).
  virtual bool NewtonSolve(Eigen::Ref<Vec> /*bx*/) { return false; }
};

}  // namespace scole::integrate

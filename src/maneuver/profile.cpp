#include "scole/maneuver/profile.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "scole/core/error.hpp"

namespace scole::maneuver {
namespace {

// One phase of constant command c from (theta, w, M) over tau, actuator rate lambda.
AxisState Phase(const AxisState& s, double c, double tau, double I, double lambda) {
  AxisState o;
  if (lambda <= 0) {  // ideal actuator: the moment is the command
    o.moment = c;
    o.rate = s.rate + c * tau / I;
    o.angle = s.angle + s.rate * tau + 0.5 * c * tau * tau / I;
  } else {
    const double e = std::exp(-lambda * tau), d = s.moment - c;
    o.moment = c + d * e;
    o.rate = s.rate + (c * tau + d * (1 - e) / lambda) / I;
    o.angle = s.angle + s.rate * tau + (0.5 * c * tau * tau + d * (tau / lambda - (1 - e) / (lambda * lambda))) / I;
  }
  o.accel = o.moment / I;
  return o;
}

}  // namespace

BangBang::BangBang(double inertia, double angle, double max_moment, double lambda)
    : I_(inertia), angle_(std::abs(angle)), Mmax_(max_moment), lambda_(lambda), sign_(angle < 0 ? -1.0 : 1.0) {
  if (!(inertia > 0 && max_moment > 0 && lambda >= 0 && angle != 0))
    throw InputError({}, "maneuver", "bang-bang needs inertia > 0, max_moment > 0, lambda >= 0, angle != 0");
  const double T = 2 * std::sqrt(angle_ * I_ / Mmax_);  // ideal rest-to-rest time
  if (lambda_ <= 0) {
    t1_ = 0.5 * T;
    t2_ = tf_ = T;
    return;
  }
  // Newton on (theta(tf) - angle, theta'(tf), M(tf)) in (t1, t2, tf); the lag delays every
  // switch by about 1/lambda, and the moment needs ln 2 / lambda to come from -M to 0.
  Eigen::Vector3d x(0.5 * T + 1.0 / lambda_, T + 1.0 / lambda_, T + 1.0 / lambda_ + std::log(2.0) / lambda_);
  auto residual = [&](const Eigen::Vector3d& v) {
    const AxisState f = Propagate(v[2], v[0], v[1], v[2]);
    return Eigen::Vector3d(f.angle - angle_, f.rate * T, f.moment * T * T / I_);  // scaled to rad
  };
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d r = residual(x);
    if (r.norm() < 1e-14 * angle_) break;
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d xp = x;
      const double h = 1e-7 * T;
      xp[k] += h;
      J.col(k) = (residual(xp) - r) / h;
    }
    x -= J.fullPivLu().solve(r);
  }
  if (!(x[0] > 0 && x[1] > x[0] && x[2] > x[1]) || residual(x).norm() > 1e-10 * angle_)
    throw NumericalError("bang-bang switch times did not converge", "PLANNER_NO_CONVERGENCE");
  t1_ = x[0];
  t2_ = x[1];
  tf_ = x[2];
}

AxisState BangBang::Propagate(double t, double t1, double t2, double tf) const {
  AxisState s;
  const double c[3] = {Mmax_, -Mmax_, Mmax_};
  const double edges[4] = {0, t1, t2, tf};
  for (int p = 0; p < 3; ++p) {
    if (t <= edges[p + 1]) return Phase(s, c[p], t - edges[p], I_, lambda_);
    s = Phase(s, c[p], edges[p + 1] - edges[p], I_, lambda_);
  }
  // After tf: at rest (M(tf) = 0 and the command is off).
  AxisState rest = s;
  rest.angle += rest.rate * (t - tf);
  rest.accel = rest.moment / I_;
  return rest;
}

AxisState BangBang::At(double t) const {
  AxisState s = Propagate(std::max(t, 0.0), t1_, t2_, tf_);
  if (t >= tf_) {  // exactly at rest at the target: clear the Newton residue
    s.angle = angle_;
    s.rate = s.accel = s.moment = 0;
  }
  s.angle *= sign_;
  s.rate *= sign_;
  s.accel *= sign_;
  s.moment *= sign_;
  return s;
}

AxisState Cycloid::At(double t) const {
  AxisState s;
  const double a = 2 * std::numbers::pi / T_;
  if (t >= T_) {
    s.angle = angle_;
    return s;
  }
  t = std::max(t, 0.0);
  s.angle = angle_ * (t / T_ - std::sin(a * t) / (2 * std::numbers::pi));
  s.rate = angle_ / T_ * (1 - std::cos(a * t));
  s.accel = angle_ / T_ * a * std::sin(a * t);
  s.moment = I_ * s.accel;
  return s;
}

}  // namespace scole::maneuver

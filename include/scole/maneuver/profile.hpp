#pragma once
/// @file profile.hpp
/// Single-axis rotation histories theta(t) for the zero-order maneuver (Sec. VI, VIII):
/// the minimum-time bang-bang with a first-order actuator (Ref. 28 of the paper) and a smooth
/// cycloidal rest-to-rest profile for comparison.
#include <memory>
#include <vector>

namespace scole::maneuver {

/// theta, theta', theta'' and the applied moment at time t [rad, rad/s, rad/s^2, moment].
struct AxisState {
  double angle = 0, rate = 0, accel = 0, moment = 0;
};

class RotationProfile {
 public:
  virtual ~RotationProfile() = default;
  virtual AxisState At(double t) const = 0;
  virtual double final_time() const = 0;
  virtual std::vector<double> switch_times() const { return {}; }
};

/// Rest-to-rest minimum-time rotation by `angle` about one axis of inertia `inertia`, moment
/// limited to `max_moment`, through the actuator dM/dt = lambda (M_cmd - M) (Sec. VIII:
/// lambda = 10 1/s). Commands +M, -M, +M with switches t1, t2; the command ends at t_f, where
/// the moment crosses zero; t1, t2, t_f are solved (Newton on the closed-form phase
/// solutions) so that theta(t_f) = angle, theta'(t_f) = 0 and M(t_f) = 0: at rest, exactly.
/// With lambda = inf (0 given) the ideal bang-bang t1 = t_f/2.
///
/// Discrete-time switching (sample_period T_s > 0, Fig. 4a): the command changes only at the
/// sampling instants k T_s of a sampled controller, each switch of the continuous plan at the
/// first instant at or after it (late by less than T_s). The maneuver then overshoots: the
/// command goes off after the moment has crossed zero, the body ends past the target with a
/// residual rate and keeps it (final_error()). The same for a translation (inertia = mass).
class BangBang : public RotationProfile {
 public:
  BangBang(double inertia, double angle, double max_moment, double lambda, double sample_period = 0);
  AxisState At(double t) const override;
  double final_time() const override { return tf_; }
  std::vector<double> switch_times() const override { return {t1_, t2_}; }
  /// The state at final_time() minus the target (angle, rate; zero for continuous switching).
  AxisState final_error() const;
  /// The rate the body keeps once the moment left at final_time() has decayed (zero for
  /// continuous switching): (M_max / I)(2 t1 - 2 t2 + t_f), the actuator conserving the impulse.
  double residual_rate() const;

 private:
  AxisState Propagate(double t, double t1, double t2, double tf) const;
  void Sample();  // discrete-time switching: the switches moved onto the sampling instants
  double I_, angle_, Mmax_, lambda_, sign_, Ts_;
  double t1_ = 0, t2_ = 0, tf_ = 0;
};

/// theta = angle (t/T - sin(2 pi t/T)/(2 pi)): rate and acceleration zero at both ends.
class Cycloid : public RotationProfile {
 public:
  Cycloid(double inertia, double angle, double duration) : I_(inertia), angle_(angle), T_(duration) {}
  AxisState At(double t) const override;
  double final_time() const override { return T_; }

 private:
  double I_, angle_, T_;
};

/// A prescribed rotation from a table of (t, theta), t strictly increasing, interpolated by a
/// clamped cubic spline (rate zero at both ends, so rest-to-rest tables start and stop
/// smoothly); theta'' is piecewise linear. Held at the last value after the table. The moment
/// is I theta''.
class TableProfile : public RotationProfile {
 public:
  TableProfile(double inertia, std::vector<double> t, std::vector<double> theta);
  AxisState At(double t) const override;
  double final_time() const override { return t_.back(); }

 private:
  double I_;
  std::vector<double> t_, y_, m2_;  // knots, values, second derivatives
};

}  // namespace scole::maneuver

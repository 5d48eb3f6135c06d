#pragma once
/// @file profile.hpp
/// Single-axis rotation histories theta(t) for the zero-order maneuver (Sec. VI, VIII):
/// the minimum-time bang-bang with a first-order actuator (Ref. 28 of the paper), a smooth
/// cycloidal rest-to-rest profile for comparison, a tabulated angle, and the motions that do
/// not end at rest: the Kane-Ryan-Banerjee spin-up to a rate and a constant rate.
#include <memory>
#include <vector>

namespace scole::maneuver {

/// theta, theta', theta'' and the applied moment at time t [rad, rad/s, rad/s^2, moment].
struct AxisState {
  double angle = 0, rate = 0, accel = 0, moment = 0;
};

/// A single-axis motion theta(t), from rest at t = 0.
class RotationProfile {
 public:
  virtual ~RotationProfile() = default;
  /// The state at t (t < 0: the state at 0).
  virtual AxisState At(double t) const = 0;
  /// Rest-to-rest profiles: when the motion ends at rest. The others: when the last change
  /// of rate ends (the spin-up's ramp, the table's last row; 0 for a constant rate).
  virtual double final_time() const = 0;
  /// Whether the body is at rest from final_time() on (false: it keeps a rate).
  virtual bool ends_at_rest() const { return true; }
  /// Bang-bang: the command's switches.
  virtual std::vector<double> switch_times() const { return {}; }
  /// The instants (ascending, > 0) where theta'' changes form: switches, table rows, the end
  /// of a ramp or of the maneuver. An integrator stops at each (no step straddles one).
  virtual std::vector<double> breakpoints() const { return {final_time()}; }
  /// The shortest time over which theta'' changes appreciably while it changes [s]: a phase,
  /// the actuator's lag 1/lambda, a sampling period, a table's row spacing, T / (2 pi) of a
  /// harmonic ramp. An integrator's steps are bounded by a fraction of it until forcing_end().
  virtual double time_scale() const = 0;
  /// From when on theta'' no longer changes (zero, or a constant rate kept) [s].
  virtual double forcing_end() const { return final_time(); }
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
  /// t1, t2, t_f (and forcing_end() when the moment left at t_f decays through the actuator).
  std::vector<double> breakpoints() const override;
  /// The shortest of the three phases, 1/lambda and the sampling period.
  double time_scale() const override;
  /// t_f; with discrete-time switching and an actuator lag, t_f + kLagDecays / lambda (the
  /// moment left at t_f decays as exp(-lambda (t - t_f)): e^-20 = 2e-9 of it is left).
  double forcing_end() const override;
  /// Lag constants after t_f that the moment left there takes to decay (forcing_end()).
  static constexpr double kLagDecays = 20;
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
  double time_scale() const override;  ///< T / (2 pi)

 private:
  double I_, angle_, T_;
};

/// What a table profile does after its last row.
enum class TableEnd {
  kRest,      ///< clamped end (rate zero at the last row), then held at the last angle
  kContinue,  ///< natural end (theta'' zero at the last row, slope free), then the final rate kept
};

/// A prescribed rotation from a table of (t, theta), t strictly increasing, interpolated by a
/// cubic spline; theta'' is piecewise linear. The start is clamped (rate zero at the first
/// row: the body starts from rest). The end by `end`: kRest clamps the rate to zero at the last
/// row and holds the last angle after it (rest-to-rest tables stop smoothly); kContinue leaves
/// the end slope free with theta'' = 0 there (the natural condition) and continues after the
/// last row at that slope, theta = theta_n + theta'_n (t - t_n), theta'' = 0 (continuous
/// through t_n). The moment is I theta''.
class TableProfile : public RotationProfile {
 public:
  TableProfile(double inertia, std::vector<double> t, std::vector<double> theta, TableEnd end = TableEnd::kRest);
  AxisState At(double t) const override;
  double final_time() const override { return t_.back(); }
  bool ends_at_rest() const override { return end_ == TableEnd::kRest; }
  std::vector<double> breakpoints() const override;  ///< the rows' times after 0
  double time_scale() const override;                ///< the shortest row spacing

 private:
  AxisState Spline(double t) const;  // on [t_0, t_n]
  double I_;
  std::vector<double> t_, y_, m2_;  // knots, values, second derivatives
  TableEnd end_;
};

/// The spin-up of Kane, Ryan and Banerjee (J. Guidance 10(2), 1987): from rest,
/// the rate ramps smoothly to Omega_s over T and is held,
///   theta'(t) = (Omega_s / T) (t - (T / 2 pi) sin(2 pi t / T))    t < T,   Omega_s after;
///   theta(t)  = (Omega_s / T) (t^2 / 2 + (T / 2 pi)^2 (cos(2 pi t / T) - 1)),   Omega_s (t - T/2);
///   theta''(t) = (Omega_s / T) (1 - cos(2 pi t / T)), zero after T (continuous: zero at 0 and T).
/// final_time() is T, the end of the ramp. The moment is I theta''.
class SpinUp : public RotationProfile {
 public:
  /// @param ramp_time T > 0 [s]; @param final_rate Omega_s != 0 [rad/s]
  SpinUp(double inertia, double ramp_time, double final_rate);
  AxisState At(double t) const override;
  double final_time() const override { return T_; }
  bool ends_at_rest() const override { return false; }
  double time_scale() const override;  ///< T / (2 pi)

 private:
  double I_, T_, W_;
};

/// A constant rate from t = 0 on: theta = rate t, theta'' = 0 (a body already spinning; the
/// appendage starts undeformed, at rest in the turning frame). final_time() is 0.
class ConstantRate : public RotationProfile {
 public:
  explicit ConstantRate(double rate) : w_(rate) {}
  AxisState At(double t) const override;
  double final_time() const override { return 0; }
  bool ends_at_rest() const override { return false; }
  std::vector<double> breakpoints() const override { return {}; }
  double time_scale() const override;  ///< infinite: theta'' never changes

 private:
  double w_;
};

}  // namespace scole::maneuver

#include "scole/maneuver/profile.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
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

BangBang::BangBang(double inertia, double angle, double max_moment, double lambda, double sample_period)
    : I_(inertia), angle_(std::abs(angle)), Mmax_(max_moment), lambda_(lambda), sign_(angle < 0 ? -1.0 : 1.0),
      Ts_(sample_period) {
  if (!(inertia > 0 && max_moment > 0 && lambda >= 0 && angle != 0 && sample_period >= 0))
    throw InputError({}, "",
                     "bang-bang needs inertia > 0, max_moment > 0, lambda >= 0, angle != 0, sample_period >= 0");
  const double T = 2 * std::sqrt(angle_ * I_ / Mmax_);  // ideal rest-to-rest time
  if (lambda_ <= 0) {
    t1_ = 0.5 * T;
    t2_ = tf_ = T;
    Sample();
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
  Sample();
}

void BangBang::Sample() {
  if (Ts_ <= 0) return;
  // A sampled controller: the state is read and the command changed only at t_k = k T_s.
  //  +M -> -M: at the first sample at or after the continuous switch t1 (along the +M arc the
  //            state meets the switching surface exactly there);
  //  -M -> +M: at the first sample where switching now would stop the body (the rate when the
  //            moment, driven to +M, comes back to zero is <= 0; ideal actuator: the rate is <= 0);
  //  +M -> 0:  at the first sample where the moment has come back to >= 0.
  const double t1 = t1_;
  const double c[3] = {Mmax_, -Mmax_, Mmax_};
  double t = 0, sw[3] = {0, 0, 0};
  AxisState st;
  int phase = 0;
  for (int k = 0; phase < 3 && k < 10000000; ++k) {
    bool next = false;
    if (phase == 0) {
      next = t >= t1 - 1e-9 * Ts_;
    } else if (phase == 1) {
      double rate_stop = st.rate;
      if (lambda_ > 0) {
        const double tau0 = std::log((Mmax_ - st.moment) / Mmax_) / lambda_;  // +M brings M back to 0
        rate_stop = Phase(st, Mmax_, tau0, I_, lambda_).rate;
      }
      next = rate_stop <= 0;
    } else {
      next = st.moment >= 0;
    }
    if (next) {
      sw[phase] = t;
      if (phase == 1 && lambda_ <= 0) sw[2] = t, phase = 2;  // no braking phase: the command goes off
      if (++phase == 3) break;
      continue;  // re-test the new phase at the same sample (never true twice in a row)
    }
    st = Phase(st, c[phase], Ts_, I_, lambda_);
    t += Ts_;
  }
  if (phase < 3) throw NumericalError("discrete-time switching did not end", "PLANNER_NO_CONVERGENCE");
  t1_ = sw[0];
  t2_ = sw[1];
  tf_ = sw[2];
}

double BangBang::residual_rate() const {
  if (Ts_ <= 0) return 0.0;
  const AxisState e = final_error();
  return e.rate + (lambda_ > 0 ? e.moment / (lambda_ * I_) : 0.0);
}

AxisState BangBang::final_error() const {
  AxisState s = Propagate(tf_, t1_, t2_, tf_);
  if (Ts_ <= 0) return AxisState{};  // exact by construction (Newton residue below 1e-10)
  s.angle = sign_ * (s.angle - angle_);
  s.rate *= sign_;
  s.accel *= sign_;
  s.moment *= sign_;
  return s;
}

AxisState BangBang::Propagate(double t, double t1, double t2, double tf) const {
  AxisState s;
  const double c[3] = {Mmax_, -Mmax_, Mmax_};
  const double edges[4] = {0, t1, t2, tf};
  for (int p = 0; p < 3; ++p) {
    if (t <= edges[p + 1]) return Phase(s, c[p], t - edges[p], I_, lambda_);
    s = Phase(s, c[p], edges[p + 1] - edges[p], I_, lambda_);
  }
  // After tf the command is off: at rest for continuous switching (M(tf) = 0); with
  // discrete-time switching the moment left at tf decays through the actuator.
  return Phase(s, 0.0, t - tf, I_, lambda_);
}

std::vector<double> BangBang::breakpoints() const {
  std::vector<double> b{t1_, t2_};
  if (tf_ > t2_) b.push_back(tf_);
  if (forcing_end() > tf_) b.push_back(forcing_end());
  return b;
}

double BangBang::time_scale() const {
  double s = t1_;  // the phases (an ideal actuator has no braking phase: t2 = t_f)
  for (double phase : {t2_ - t1_, tf_ - t2_})
    if (phase > 0) s = std::min(s, phase);
  if (lambda_ > 0) s = std::min(s, 1 / lambda_);
  if (Ts_ > 0) s = std::min(s, Ts_);
  return s;
}

double BangBang::forcing_end() const { return Ts_ > 0 && lambda_ > 0 ? tf_ + kLagDecays / lambda_ : tf_; }

AxisState BangBang::At(double t) const {
  AxisState s = Propagate(std::max(t, 0.0), t1_, t2_, tf_);
  if (t >= tf_ && Ts_ <= 0) {  // exactly at rest at the target: clear the Newton residue
    s.angle = angle_;
    s.rate = s.accel = s.moment = 0;
  }
  s.angle *= sign_;
  s.rate *= sign_;
  s.accel *= sign_;
  s.moment *= sign_;
  return s;
}

double Cycloid::time_scale() const { return T_ / (2 * std::numbers::pi); }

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

TableProfile::TableProfile(double inertia, std::vector<double> t, std::vector<double> theta, TableEnd end)
    : I_(inertia), t_(std::move(t)), y_(std::move(theta)), end_(end) {
  const int n = static_cast<int>(t_.size());
  if (n < 2 || y_.size() != t_.size())
    throw InputError({}, "table", "a table needs at least two rows of [time, angle]");
  for (int i = 1; i < n; ++i)
    if (!(t_[i] > t_[i - 1]))
      throw InputError({}, "table", "times must increase strictly", std::to_string(t_[i]));
  // Tridiagonal system for the second derivatives: clamped ends (zero end slopes: the rows
  // at 0 and n-1 say s'(t) = 0 there), or at the end the natural condition m2 = 0.
  std::vector<double> a(n), b(n), c(n), d(n);
  for (int i = 0; i < n; ++i) {
    const double hl = i > 0 ? t_[i] - t_[i - 1] : 0, hr = i + 1 < n ? t_[i + 1] - t_[i] : 0;
    a[i] = hl / 6;
    b[i] = (hl + hr) / 3;
    c[i] = hr / 6;
    const double sl = i > 0 ? (y_[i] - y_[i - 1]) / hl : 0, sr = i + 1 < n ? (y_[i + 1] - y_[i]) / hr : 0;
    d[i] = sr - sl;
  }
  if (end_ == TableEnd::kContinue) {
    a[n - 1] = 0;
    b[n - 1] = 1;
    d[n - 1] = 0;
  }
  for (int i = 1; i < n; ++i) {  // Thomas algorithm
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    d[i] -= w * d[i - 1];
  }
  m2_.assign(n, 0);
  m2_[n - 1] = d[n - 1] / b[n - 1];
  for (int i = n - 2; i >= 0; --i) m2_[i] = (d[i] - c[i] * m2_[i + 1]) / b[i];
}

AxisState TableProfile::Spline(double t) const {
  AxisState s;
  t = std::clamp(t, t_.front(), t_.back());
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const int i = std::min(std::max(0, static_cast<int>(it - t_.begin()) - 1), static_cast<int>(t_.size()) - 2);
  const double h = t_[i + 1] - t_[i], A = (t_[i + 1] - t) / h, B = (t - t_[i]) / h;
  s.angle = A * y_[i] + B * y_[i + 1] + ((A * A * A - A) * m2_[i] + (B * B * B - B) * m2_[i + 1]) * h * h / 6;
  s.rate = (y_[i + 1] - y_[i]) / h - (3 * A * A - 1) / 6 * h * m2_[i] + (3 * B * B - 1) / 6 * h * m2_[i + 1];
  s.accel = A * m2_[i] + B * m2_[i + 1];
  s.moment = I_ * s.accel;
  return s;
}

std::vector<double> TableProfile::breakpoints() const {
  std::vector<double> b;
  for (double t : t_)
    if (t > 0) b.push_back(t);
  return b;
}

double TableProfile::time_scale() const {
  double s = t_[1] - t_[0];
  for (std::size_t i = 2; i < t_.size(); ++i) s = std::min(s, t_[i] - t_[i - 1]);
  return s;
}

AxisState TableProfile::At(double t) const {
  if (t < t_.back()) return Spline(t);
  if (end_ == TableEnd::kRest) {
    AxisState s;
    s.angle = y_.back();
    return s;
  }
  AxisState s = Spline(t_.back());  // theta'' = 0 there (natural end)
  s.angle += s.rate * (t - t_.back());
  s.accel = s.moment = 0;
  return s;
}

SpinUp::SpinUp(double inertia, double ramp_time, double final_rate) : I_(inertia), T_(ramp_time), W_(final_rate) {
  if (!(ramp_time > 0) || final_rate == 0 || !std::isfinite(final_rate))
    throw InputError({}, "", "a spin-up needs ramp_time > 0 and a non-zero final_rate");
}

double SpinUp::time_scale() const { return T_ / (2 * std::numbers::pi); }

AxisState SpinUp::At(double t) const {
  AxisState s;
  t = std::max(t, 0.0);
  if (t >= T_) {
    s.angle = W_ * (t - 0.5 * T_);
    s.rate = W_;
    return s;
  }
  const double k = 2 * std::numbers::pi / T_, c = W_ / T_;
  s.angle = c * (0.5 * t * t + (std::cos(k * t) - 1) / (k * k));
  s.rate = c * (t - std::sin(k * t) / k);
  s.accel = c * (1 - std::cos(k * t));
  s.moment = I_ * s.accel;
  return s;
}

double ConstantRate::time_scale() const { return std::numeric_limits<double>::infinity(); }

AxisState ConstantRate::At(double t) const {
  AxisState s;
  s.angle = w_ * std::max(t, 0.0);
  s.rate = w_;
  return s;
}

}  // namespace scole::maneuver

// The maneuver planner against the reconstruction in docs/scole-geometry.md and
// against direct integration of the rigid equation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "scole/core/error.hpp"
#include "scole/maneuver/profile.hpp"

namespace scole::maneuver {
namespace {

constexpr double kIxx = 65.9409;  // I_B xx of the paper, slug ft^2

TEST(BangBang, Scole180DegreeRollTimes) {
  const BangBang p(kIxx, std::numbers::pi, 60.0, 10.0);
  const auto sw = p.switch_times();
  // The reconstruction: switches 1.859 s and 3.788 s, end 3.857 s (3 decimals printed).
  EXPECT_NEAR(sw[0], 1.859, 5e-4);
  EXPECT_NEAR(sw[1], 3.788, 5e-4);
  EXPECT_NEAR(p.final_time(), 3.857, 5e-3);  // the band
  // The moment needs ln 2 / lambda to come from -M to 0 (to round-off of the Newton solve).
  EXPECT_NEAR(p.final_time() - sw[1], std::log(2.0) / 10.0, 1e-9);
  // Peak rate 1.629 rad/s: 27 % of the first flexible frequency (0.9563 Hz, Table 4).
  double peak = 0;
  for (int i = 0; i <= 4000; ++i) peak = std::max(peak, p.At(p.final_time() * i / 4000).rate);
  EXPECT_NEAR(peak, 1.629, 1e-3);
  EXPECT_NEAR(peak / (2 * std::numbers::pi * 0.9563), 0.27, 0.005);
}

TEST(BangBang, Scole30DegreeRoll) {
  const BangBang p(kIxx, 30 * std::numbers::pi / 180, 20.0, 10.0);
  EXPECT_NEAR(p.switch_times()[0], 1.316, 5e-4);
  EXPECT_NEAR(p.switch_times()[1], 2.701, 5e-4);
  EXPECT_NEAR(p.final_time(), 2.770, 5e-4);
}

TEST(BangBang, EndsAtRestAtTheTargetWhenIntegrated) {
  // Integrate I theta'' = M, M' = lambda (M_cmd - M) with RK4 phase by phase (each phase
  // 20 000 steps, so no step straddles a switch; error ~h^4 ~ 1e-17), using only the switch
  // times: the end state is the target at rest.
  const double angle = std::numbers::pi, lambda = 10.0;
  const BangBang p(kIxx, angle, 60.0, lambda);
  const auto sw = p.switch_times();
  const double edges[4] = {0, sw[0], sw[1], p.final_time()};
  const double cmds[3] = {60.0, -60.0, 60.0};
  double th = 0, w = 0, M = 0;
  for (int ph = 0; ph < 3; ++ph) {
    const int n = 20000;
    const double h = (edges[ph + 1] - edges[ph]) / n, c = cmds[ph];
    auto dw = [&](double M_) { return M_ / kIxx; };
    auto dM = [&](double M_) { return lambda * (c - M_); };
    for (int i = 0; i < n; ++i) {
      const double a1 = w, b1 = dw(M), c1 = dM(M);
      const double a2 = w + h / 2 * b1, b2 = dw(M + h / 2 * c1), c2 = dM(M + h / 2 * c1);
      const double a3 = w + h / 2 * b2, b3 = dw(M + h / 2 * c2), c3 = dM(M + h / 2 * c2);
      const double a4 = w + h * b3, b4 = dw(M + h * c3), c4 = dM(M + h * c3);
      th += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      w += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
      M += h / 6 * (c1 + 2 * c2 + 2 * c3 + c4);
    }
  }
  // The test: angle error below 1e-6 rad, rate below 1e-6 rad/s, at t_f.
  EXPECT_NEAR(th, angle, 1e-6);
  EXPECT_NEAR(w, 0.0, 1e-6);
  EXPECT_NEAR(M, 0.0, 1e-6);
  std::printf("integrated end state: angle error %.2e rad, rate %.2e rad/s, moment %.2e\n", th - angle, w, M);
  // And the closed form itself is at rest at t_f.
  const AxisState end = p.At(p.final_time() - 1e-12);
  EXPECT_NEAR(end.angle, angle, 1e-9);
  EXPECT_NEAR(end.rate, 0.0, 1e-9);
}

TEST(BangBang, IdealActuatorIsSymmetric) {
  const BangBang p(2.0, -1.0, 3.0, 0.0);
  const double T = 2 * std::sqrt(1.0 * 2.0 / 3.0);
  EXPECT_NEAR(p.final_time(), T, 1e-15);
  EXPECT_NEAR(p.At(T / 2).rate, -3.0 / 2.0 * T / 2, 1e-14);  // negative angle: mirrored
  EXPECT_NEAR(p.At(T).angle, -1.0, 1e-15);
}

TEST(Cycloid, RestToRest) {
  const Cycloid c(5.0, 2.0, 4.0);
  EXPECT_NEAR(c.At(0).rate, 0.0, 1e-15);
  EXPECT_NEAR(c.At(4.0).angle, 2.0, 1e-15);
  EXPECT_NEAR(c.At(2.0).rate, 1.0, 1e-14);  // peak 2 angle / T
  EXPECT_NEAR(c.At(1.0).moment, 5.0 * c.At(1.0).accel, 1e-14);
}

TEST(TableProfile, ReproducesACubicWithZeroEndSlopes) {
  // theta = 3 t^2 - 2 t^3 on [0, 1] has zero end slopes and is a cubic: the clamped spline
  // reproduces it exactly (round-off), with rate 6 t - 6 t^2 and acceleration 6 - 12 t.
  std::vector<double> t, y;
  for (int i = 0; i <= 7; ++i) {
    const double x = i / 7.0;
    t.push_back(x);
    y.push_back(3 * x * x - 2 * x * x * x);
  }
  const TableProfile p(2.0, t, y);
  for (double x : {0.05, 0.31, 0.5, 0.77, 0.99}) {
    const AxisState s = p.At(x);
    EXPECT_NEAR(s.angle, 3 * x * x - 2 * x * x * x, 1e-13);
    EXPECT_NEAR(s.rate, 6 * x - 6 * x * x, 1e-12);
    EXPECT_NEAR(s.accel, 6 - 12 * x, 1e-11);
    EXPECT_NEAR(s.moment, 2.0 * s.accel, 1e-12);
  }
  EXPECT_EQ(p.At(2.0).angle, 1.0);
  EXPECT_THROW(TableProfile(1.0, {0.0, 0.0}, {0.0, 1.0}), InputError);
}

TEST(SpinUp, RampIsContinuousAndHoldsTheRate) {
  // Kane-Ryan-Banerjee: Omega_s = 6 rad/s over T = 15 s. theta, theta' and theta'' are
  // continuous at T (the closed forms meet: theta(T) = Omega_s T / 2, theta''(T) = 0).
  const double T = 15, W = 6, I = 2.5;
  const SpinUp p(I, T, W);
  const AxisState a = p.At(0);
  EXPECT_EQ(a.angle, 0.0);
  EXPECT_EQ(a.rate, 0.0);
  EXPECT_EQ(a.accel, 0.0);
  const double eps = 1e-9;
  const AxisState l = p.At(T - eps), r = p.At(T + eps);
  // Across 2 eps the angle moves by W 2 eps = 1.2e-8; the rate by about theta'' 2 eps ~ 0.
  EXPECT_NEAR(l.angle, W * T / 2, 1e-8);
  EXPECT_NEAR(r.angle, W * T / 2, 1e-8);
  EXPECT_NEAR(l.rate, W, 1e-12);
  EXPECT_EQ(r.rate, W);
  EXPECT_NEAR(l.accel, 0.0, 1e-12);
  EXPECT_EQ(r.accel, 0.0);
  EXPECT_EQ(p.At(20).angle, W * (20 - T / 2));
  EXPECT_FALSE(p.ends_at_rest());
  EXPECT_EQ(p.final_time(), T);
  // The rate and acceleration are the derivatives of the angle and the rate (central
  // differences, step 1e-4 s: truncation h^2 |theta'''| / 6 ~ 1e-10, round-off
  // 1e-16 |theta| / h ~ 1e-10).
  const double h = 1e-4;
  for (double t : {0.7, 3.0, 7.5, 11.2, 14.9}) {
    const AxisState s = p.At(t);
    EXPECT_NEAR((p.At(t + h).angle - p.At(t - h).angle) / (2 * h), s.rate, 1e-8) << t;
    EXPECT_NEAR((p.At(t + h).rate - p.At(t - h).rate) / (2 * h), s.accel, 1e-8) << t;
    EXPECT_NEAR(s.moment, I * s.accel, 1e-14) << t;
    EXPECT_NEAR(s.rate, W / T * (t - T / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi * t / T)), 1e-14);
  }
  EXPECT_THROW(SpinUp(I, 0.0, W), InputError);
  EXPECT_THROW(SpinUp(I, T, 0.0), InputError);
}

TEST(ConstantRate, TurnsAtTheRateFromTheStart) {
  const ConstantRate p(-0.5);
  EXPECT_EQ(p.At(4).angle, -2.0);
  EXPECT_EQ(p.At(0).rate, -0.5);
  EXPECT_EQ(p.At(3).accel, 0.0);
  EXPECT_EQ(p.final_time(), 0.0);
  EXPECT_FALSE(p.ends_at_rest());
}

TEST(TableProfile, EndConditions) {
  // The spin-up's ramp tabulated every 0.25 s: it starts at rest (the clamped start) and ends
  // with theta'' = 0 (the natural end), so `continue` reproduces it and then keeps its final
  // rate (spline error ~ h^4 |theta''''| / 384 in the angle, ~ h^3 |theta''''| / 24 in the
  // rate: 1e-6 and 5e-5 here; 1e-4 allowed); `rest` clamps the end rate to zero and stops.
  const double T = 15, W = 6;
  const SpinUp ramp(1.0, T, W);
  std::vector<double> t, y;
  for (int i = 0; i <= 60; ++i) {
    t.push_back(T * i / 60);
    y.push_back(ramp.At(t.back()).angle);
  }
  const TableProfile cont(1.0, t, y, TableEnd::kContinue), rest(1.0, t, y, TableEnd::kRest);
  EXPECT_FALSE(cont.ends_at_rest());
  EXPECT_TRUE(rest.ends_at_rest());
  for (double x : {2.1, 7.4, 13.3}) {
    EXPECT_NEAR(cont.At(x).angle, ramp.At(x).angle, 1e-4) << x;
    EXPECT_NEAR(cont.At(x).rate, ramp.At(x).rate, 1e-4) << x;
  }
  // Continuous through the last row, then theta = theta_n + theta'_n (t - t_n).
  const AxisState l = cont.At(T - 1e-9), r = cont.At(T + 1e-9), end = cont.At(T);
  EXPECT_NEAR(l.angle, r.angle, 1e-7);
  EXPECT_NEAR(l.rate, r.rate, 1e-9);
  EXPECT_NEAR(l.accel, 0.0, 1e-8);  // the natural end condition
  EXPECT_EQ(r.accel, 0.0);
  EXPECT_NEAR(end.rate, W, 1e-4);
  EXPECT_NEAR(cont.At(T + 5).angle, end.angle + end.rate * 5, 1e-12);
  EXPECT_NEAR(cont.At(T + 5).angle, ramp.At(T + 5).angle, 1e-3);
  // `rest`: the rate is clamped to zero at the last row, and the angle is held after it.
  EXPECT_NEAR(rest.At(T - 1e-9).rate, 0.0, 1e-6);
  EXPECT_EQ(rest.At(T + 5).angle, y.back());
  EXPECT_EQ(rest.At(T + 5).rate, 0.0);
  // Over the last interval `rest` must brake from ~W to 0: far from the ramp there.
  EXPECT_GT(std::abs(rest.At(T - 0.125).rate - ramp.At(T - 0.125).rate), 1.0);
}

}  // namespace

TEST(BangBang, DiscreteTimeSwitchingIsLateAndOvershoots) {
  // Fig. 4a: the 30-degree roll, M_max = 20 lb-ft, a sampled controller: the commands change
  // only at sampling instants, each switch at or after the continuous one, so the maneuver ends
  // past the target and the moment has overshot zero at the last switch.
  const double angle = 30 * std::numbers::pi / 180, Ts = 0.1;
  const BangBang cont(kIxx, angle, 20.0, 10.0), disc(kIxx, angle, 20.0, 10.0, Ts);
  const auto sc = cont.switch_times(), sd = disc.switch_times();
  EXPECT_GE(sd[0], sc[0]);
  EXPECT_LT(sd[0] - sc[0], Ts + 1e-12);
  EXPECT_GE(sd[1], sc[1]);  // the late first switch leaves more rate to take out
  EXPECT_GT(disc.final_time(), sd[1]);  // the braking phase is kept (at least one sample)
  for (double t : {sd[0], sd[1], disc.final_time()}) EXPECT_NEAR(std::remainder(t, Ts), 0.0, 1e-9);
  const AxisState err = disc.final_error();
  EXPECT_GT(err.angle, 0.0);                          // past the target
  EXPECT_GT(disc.At(disc.final_time()).moment, 0.0);  // the acceleration overshoots zero
  // After the end the command is off: the moment decays through the actuator, then the body
  // coasts. The lag conserves the impulse (the integral of M equals that of the command), so
  // the residual rate is (M_max / I)(2 t1 - 2 t2 + t_f) exactly: a multiple of M_max T_s / I,
  // which the stopping rule keeps at the one nearest zero (zero on these grids).
  const double t_late = disc.final_time() + 5.0;  // 50 actuator time constants: e^-50
  EXPECT_NEAR(disc.At(t_late).rate, disc.At(t_late + 1).rate, 1e-12);
  EXPECT_NEAR(disc.At(t_late).rate, 20.0 / kIxx * (2 * sd[0] - 2 * sd[1] + disc.final_time()), 1e-12);
  EXPECT_NEAR(disc.residual_rate(), disc.At(t_late).rate, 1e-12);
  const BangBang other(kIxx, angle, 20.0, 10.0, 0.07);
  const double r_other = 20.0 / kIxx * (2 * other.switch_times()[0] - 2 * other.switch_times()[1] + other.final_time());
  EXPECT_NEAR(other.At(other.final_time() + 5.0).rate, r_other, 1e-12);
  // A period much shorter than the maneuver gives back the continuous plan.
  // (A period of 1e-5 s: each of the three switches late by < 1e-5 s, errors ~ rate x 1e-5.)
  const BangBang fine(kIxx, angle, 20.0, 10.0, 1e-5);
  EXPECT_NEAR(fine.final_time(), cont.final_time(), 3e-5);
  EXPECT_LT(std::abs(fine.final_error().angle), 1e-5);
  EXPECT_EQ(cont.final_error().angle, 0.0);
  std::printf("Ts = %.2f s: switches %.3f %.3f end %.3f s, overshoot %.3e rad, residual rate %.3e rad/s\n", Ts,
              sd[0], sd[1], disc.final_time(), err.angle, disc.At(t_late).rate);
}

TEST(BangBang, TranslationIsTheSameProfileInForceAndMass) {
  // Eq. 61: a rest-to-rest translation of distance d with force F_max on mass m is the same
  // problem (m x'' = F): the profile with inertia = m ends at d at rest.
  const BangBang p(4.7, 2.0, 3.0, 10.0);
  const AxisState end = p.At(p.final_time());
  EXPECT_NEAR(end.angle, 2.0, 1e-12);
  EXPECT_EQ(end.rate, 0.0);
}

}  // namespace scole::maneuver

namespace scole::maneuver {
namespace {

// The time scales an integrator bounds its steps by (RotationProfile::time_scale,
// breakpoints, forcing_end; issue 15: a coarse output step must not let it skip the maneuver).
TEST(TimeScales, BangBangPhasesLagAndBreakpoints) {
  const BangBang p(kIxx, 30 * std::numbers::pi / 180, 20.0, 10.0);
  const auto b = p.breakpoints();
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0], p.switch_times()[0]);
  EXPECT_EQ(b[1], p.switch_times()[1]);
  EXPECT_EQ(b[2], p.final_time());
  // The shortest phase is the last, about ln 2 / lambda = 0.069 s (the moment at t2 is nearly
  // -M_max: within 1e-6 s here), shorter than the lag 0.1 s.
  EXPECT_EQ(p.time_scale(), p.final_time() - p.switch_times()[1]);
  EXPECT_NEAR(p.time_scale(), std::log(2.0) / 10.0, 1e-6);
  EXPECT_EQ(p.forcing_end(), p.final_time());
  // An ideal actuator has no braking phase (t2 = t_f): the scale is a phase, never zero.
  const BangBang ideal(kIxx, 1.0, 20.0, 0.0);
  EXPECT_NEAR(ideal.time_scale(), ideal.final_time() / 2, 1e-12);
  EXPECT_EQ(ideal.breakpoints().size(), 2u);
}

TEST(TimeScales, SampledSwitchingDecaysBeforeTheForcingEnds) {
  const BangBang p(kIxx, 30 * std::numbers::pi / 180, 20.0, 10.0, 0.05);
  EXPECT_LE(p.time_scale(), 0.05);
  EXPECT_NEAR(p.forcing_end(), p.final_time() + BangBang::kLagDecays / 10.0, 1e-12);
  EXPECT_EQ(p.breakpoints().back(), p.forcing_end());
  // At forcing_end the moment left at t_f has decayed to e^-20 of itself (2e-9): below any
  // solver tolerance the runs use (rtol >= 1e-11 of a moment of order M_max).
  EXPECT_LE(std::abs(p.At(p.forcing_end()).moment), 2.1e-9 * std::abs(p.At(p.final_time()).moment));
}

TEST(TimeScales, TableCycloidSpinUpConstantRate) {
  const TableProfile t(kIxx, {0, 1, 1.25, 3}, {0, 0.1, 0.2, 0.5});
  EXPECT_EQ(t.time_scale(), 0.25);
  EXPECT_EQ(t.breakpoints(), (std::vector<double>{1, 1.25, 3}));
  EXPECT_NEAR(Cycloid(kIxx, 1.0, 4.0).time_scale(), 4 / (2 * std::numbers::pi), 1e-15);
  EXPECT_NEAR(SpinUp(kIxx, 15.0, 4.0).time_scale(), 15 / (2 * std::numbers::pi), 1e-15);
  EXPECT_EQ(SpinUp(kIxx, 15.0, 4.0).forcing_end(), 15.0);
  const ConstantRate c(2.0);
  EXPECT_TRUE(std::isinf(c.time_scale()));
  EXPECT_TRUE(c.breakpoints().empty());
}

}  // namespace
}  // namespace scole::maneuver

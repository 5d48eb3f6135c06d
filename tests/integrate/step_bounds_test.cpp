// CvodeIntegrator's StepBounds: a forcing that CVODE cannot see from its first step (zero at
// t = 0, a short pulse later, outputs far apart) is integrated only because the step bounds
// stop at its breakpoints and cap the step while it acts.
#include <gtest/gtest.h>

#include <cmath>

#include "scole/integrate/cvode_integrator.hpp"

namespace scole::integrate {
namespace {

// y0' = p(t), y1' = y0: a rectangular pulse of height 1 on [t_on, t_on + width]; after it
// y0 = width and y1 grows by width per second. Exactly integrable by any method of order >= 1
// between the pulse's edges, so the only error is stepping over the pulse.
class Pulse : public OdeSystem {
 public:
  Pulse(double t_on, double width) : on_(t_on), width_(width) {}
  int size() const override { return 2; }
  bool Rhs(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> ydot) override {
    ydot[0] = (t >= on_ && t < on_ + width_) ? 1.0 : 0.0;
    ydot[1] = y[0];
    return true;
  }

 private:
  double on_, width_;
};

struct Final {
  IntegrationResult result;
  Vec y;
};

Final Integrated(Method method, const StepBounds& bounds) {
  const double t_on = 3.0, width = 1e-3;
  Pulse sys(t_on, width);
  CvodeOptions o;
  o.method = method;
  o.rtol = 1e-8;
  o.atol = 1e-12;
  CvodeIntegrator cv(sys, o);
  Final f;
  f.result = cv.Integrate(0, Vec::Zero(2), {100.0, 200.0}, [&](double, const Vec& y) { f.y = y; }, bounds);
  return f;
}

TEST(StepBounds, UnboundedSolverStepsOverAPulse) {
  // The failure the bounds exist for (issue 15): from a zero right side CVODE's first steps
  // grow geometrically and pass t = 3 without sampling the pulse. If this ever integrates the
  // pulse, the test below no longer shows that the bounds are what makes it work.
  const Final f = Integrated(Method::kAdams, {});
  ASSERT_TRUE(f.result.ok);
  EXPECT_EQ(f.y[0], 0.0);
}

TEST(StepBounds, PulseIntegratedWithBreakpointsAndForcedStep) {
  const double t_on = 3.0, width = 1e-3;
  for (Method m : {Method::kAdams, Method::kBdf}) {
    StepBounds b;
    b.breakpoints = {t_on, t_on + width};
    b.forcing_end = t_on + width;
    b.max_step_forced = 0.1 * width;  // kForcedStepFraction of the pulse's width
    const Final f = Integrated(m, b);
    ASSERT_TRUE(f.result.ok) << f.result.flag;
    // The pulse's edges are stop times, so no step straddles one; the implicit corrector of the
    // step that ends on the falling edge sees the right side there already 0, an error its
    // error test holds to about rtol of y0. y1(200) = width (200 - t_on - width/2). Both held
    // to 10 rtol (1e-7) relative; stepping over the pulse would be an error of 100 %.
    EXPECT_NEAR(f.y[0], width, 1e-7 * width) << static_cast<int>(m);
    EXPECT_NEAR(f.y[1], width * (200 - t_on - width / 2), 1e-7 * width * 200) << static_cast<int>(m);
  }
}

TEST(StepBounds, FreeStepBoundAndStopAtLastOutput) {
  // Without forcing (breakpoints only past the end, no forced bound) the solver still ends
  // exactly on the last output and never integrates past it.
  StepBounds b;
  b.breakpoints = {500.0};
  b.max_step_free = 10;
  const Final f = Integrated(Method::kAdams, b);
  ASSERT_TRUE(f.result.ok);
  EXPECT_EQ(f.result.last_good_time, 200.0);
}

}  // namespace
}  // namespace scole::integrate

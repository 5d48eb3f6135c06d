#pragma once
/// @file cvode_integrator.hpp
/// SUNDIALS CVODE behind a small interface: an ODE y' = f(t, y) (ode_system.hpp) written into
/// preallocated storage, tolerances and method from a config struct, every CVODE flag turned
/// into a named result. CVODE's types never appear here.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scole/core/enum_names.hpp"
#include "scole/core/name_value.hpp"
#include "scole/core/types.hpp"
#include "scole/integrate/ode_system.hpp"

namespace scole::integrate {

enum class Method { kBdf, kAdams };
/// The names of Method in config files ("bdf", "adams").
constexpr std::array<EnumName<Method>, 2> EnumNameTable(Method) {
  return {{{Method::kBdf, "bdf"}, {Method::kAdams, "adams"}}};
}

/// Options (the `solver` section of a scenario: method, rtol, atol, max_order).
struct CvodeOptions {
  Method method = Method::kBdf;  ///< BDF + dense Newton for stiff FE models; Adams + fixed point otherwise
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 1000000;      ///< per output interval
  double max_step = 0;           ///< 0: no limit [s]
  /// Order limit (0: CVODE's default, 5 for BDF, 12 for Adams). Undamped stiff structural
  /// modes put eigenvalues on the imaginary axis, where BDF of order > 2 is not stable; when
  /// they are excited and the tolerance is moderate, order 2 is far faster (a spun-up
  /// cantilever at rtol 1e-8: 300 000 steps at order 5, 7 500 at order 2); at tight
  /// tolerances on smooth motion the default is (a tumble at rtol 1e-11: 25 times faster).
  /// kAuto (`auto` in a file) is for the caller to resolve before integrating (a scenario
  /// resolves it by its equations: sim::ResolvedMaxOrder); the integrator does not take it.
  int max_order = 0;
  bool stability_limit_detection = false;  ///< BDF: CVodeSetStabLimDet
  /// The keys of a scenario's `solver` section (max_steps, max_step and the stability limit
  /// detection are set by code, not by config files).
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(SCOLE_NVP(method));
    a.Visit(Key("rtol", &rtol, {.form = Form::kPositive}));
    a.Visit(Key("atol", &atol, {.form = Form::kPositive}));
    a.Visit(Key("max_order", &max_order, {.form = Form::kIntOrAuto}));
  }
  /// Throws InputError whose key is the option's name (`rtol`; the config reader prefixes
  /// the section's path and adds the file's line).
  void Validate() const;
};

/// CVODE's counters after a run (CVodeGetNum*).
struct CvodeStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, lin_setups = 0, error_test_fails = 0,
       nonlin_iters = 0, nonlin_conv_fails = 0;
  double last_step = 0;
};

/// The outcome of Integrate: ok, or the CVODE flag's name and the last time reached.
struct IntegrationResult {
  bool ok = true;
  std::string flag;        ///< e.g. "CV_TOO_MUCH_WORK"; empty when ok
  std::string message;     ///< CVODE's own message, if any
  double last_good_time = 0;
};

/// What the integrator must never step over (Integrate): the instants where a forcing input
/// changes form (a bang-bang switch, a table knot, the end of the maneuver) and the longest
/// step while the forcing acts. Without them CVODE's first step on a quiet start (zero forcing
/// at t = 0) can jump over a whole maneuver; with them no step straddles a breakpoint (each
/// is a CVodeSetStopTime) and none is longer than max_step_forced before forcing_end.
struct StepBounds {
  std::vector<double> breakpoints;  ///< ascending [s]; those after t0 are stop times
  double forcing_end = 0;           ///< [s]; the forcing is constant (or zero) from here on
  double max_step_forced = 0;       ///< CVodeSetMaxStep before forcing_end [s]; 0: no bound
  double max_step_free = 0;         ///< ... from forcing_end on [s]; 0: no bound
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(OdeSystem& system, const CvodeOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Integrates from (t0, y0) through each time in `outputs` (ascending, > t0), calling
  /// `on_output(t, y)` at each, within `bounds` (never past the last output: it is a stop
  /// time too; CvodeOptions::max_step, when set, bounds every step as well). Stops at the
  /// first failure and says why.
  IntegrationResult Integrate(double t0, const Vec& y0, const std::vector<double>& outputs,
                              const std::function<void(double, const Vec&)>& on_output,
                              const StepBounds& bounds = {});
  CvodeStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scole::integrate

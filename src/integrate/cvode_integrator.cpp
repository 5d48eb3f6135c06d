#include "scole/integrate/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <string>

#include "compiled_dense_ops.hpp"
#include "compiled_vector_ops.hpp"
#include "scole/core/error.hpp"

namespace scole::integrate {

namespace {
/// CVODE's name of a return flag. CVodeGetReturnFlagName mallocs the string; the caller frees it.
std::string FlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : "?";
  std::free(name);
  return s;
}
}  // namespace

void CvodeOptions::Validate() const {
  auto bad = [](const char* key, const std::string& v, const char* allowed) {
    throw InputError({}, key, "out of range", v, allowed);
  };
  if (!(rtol > 0 && rtol < 1)) bad("rtol", std::to_string(rtol), "0 < rtol < 1");
  if (!(atol > 0)) bad("atol", std::to_string(atol), "atol > 0");
  if (max_steps < 1) bad("max_steps", std::to_string(max_steps), "an integer >= 1");
  if (max_step < 0) bad("max_step", std::to_string(max_step), "0 (no limit) or a positive time");
  if (max_order != kAuto && (max_order < 0 || max_order > 12))
    bad("max_order", std::to_string(max_order), "auto, 0 (CVODE's default: 5 for bdf, 12 for adams) or 1 to 12");
  if (method == Method::kBdf && max_order > 5)
    throw InputError({}, "max_order", "BDF is stable up to order 5", std::to_string(max_order),
                     "auto, 0 or 1 to 5 with method: bdf (adams: up to 12)");
}

struct CvodeIntegrator::Impl {
  OdeSystem& system;
  CvodeOptions options;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  std::string last_message;
  int n;
  long newton_setups = 0;

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    const Eigen::Map<const Vec> ym(N_VGetArrayPointer(y), self->n);
    Eigen::Map<Vec> dm(N_VGetArrayPointer(ydot), self->n);
    if (!self->system.Rhs(t, ym, dm)) return 1;  // recoverable
    for (int i = 0; i < self->n; ++i)
      if (!std::isfinite(dm[i])) return 1;
    return 0;
  }
  static int Jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    const Eigen::Map<const Vec> ym(N_VGetArrayPointer(y), self->n);
    Eigen::Map<Mat> Jm(SUNDenseMatrix_Data(J), self->n, self->n);  // column-major, as Eigen
    return self->system.Jacobian(t, ym, Jm) ? 0 : 1;
  }
  // A matrix-embedded SUNLinearSolver that hands the Newton systems to the OdeSystem. CVODE
  // 6.4 does not call the setup of such a solver, so it is done here with CVODE's own rules
  // for its matrix: refactor at the first solve, when gamma has moved by more than 30 % or
  // 20 steps have passed; in between, scale the correction by 2 / (1 + gamma/gamma_setup) as
  // CVODE does for a stale BDF matrix (cvLsSolve).
  double gamma_setup = 0;
  long steps_setup = -1;
  static SUNLinearSolver_Type EmbeddedType(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }
  static int EmbeddedSolve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
    auto* self = static_cast<Impl*>(S->content);
    sunrealtype gamma = 0;
    long nst = 0;
    if (CVodeGetCurrentGamma(self->mem, &gamma) != CV_SUCCESS || CVodeGetNumSteps(self->mem, &nst) != CV_SUCCESS)
      return SUNLS_MEM_FAIL;
    if (self->steps_setup < 0 || std::abs(gamma / self->gamma_setup - 1) > 0.3 || nst > self->steps_setup + 20) {
      sunrealtype t = 0;
      N_Vector ycur = nullptr;
      if (CVodeGetCurrentTime(self->mem, &t) != CV_SUCCESS || CVodeGetCurrentState(self->mem, &ycur) != CV_SUCCESS)
        return SUNLS_MEM_FAIL;
      const Eigen::Map<const Vec> ym(N_VGetArrayPointer(ycur), self->n);
      if (!self->system.NewtonSetup(t, ym, gamma)) return SUNLS_PSET_FAIL_REC;
      self->gamma_setup = gamma;
      self->steps_setup = nst;
      ++self->newton_setups;
    }
    Eigen::Map<Vec> xm(N_VGetArrayPointer(x), self->n);
    xm = Eigen::Map<const Vec>(N_VGetArrayPointer(b), self->n);
    if (!self->system.NewtonSolve(xm)) return SUNLS_PSOLVE_FAIL_REC;
    if (gamma != self->gamma_setup) xm *= 2.0 / (1.0 + gamma / self->gamma_setup);
    return SUNLS_SUCCESS;
  }
  static int EmbeddedFree(SUNLinearSolver S) {
    S->content = nullptr;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
  }

  static void ErrHandler(int, const char*, const char*, char* msg, void* user) {
    static_cast<Impl*>(user)->last_message = msg;
  }

  Impl(OdeSystem& s, const CvodeOptions& o) : system(s), options(o), n(s.size()) {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw NumericalError("SUNContext_Create failed");
    y = N_VNew_Serial(n, ctx);
    // Fused operations: fewer passes over small vectors per step; the arithmetic compiled here
    // (Debian's library is built unoptimised; compiled_vector_ops.hpp). Clones inherit both.
    if (y) {
      N_VEnableFusedOps_Serial(y, SUNTRUE);
      detail::InstallCompiledVectorOps(y);
    }
    mem = CVodeCreate(o.method == Method::kBdf ? CV_BDF : CV_ADAMS, ctx);
    if (!y || !mem) throw NumericalError("CVODE allocation failed", "CV_MEM_FAIL");
    CVodeSetErrHandlerFn(mem, &ErrHandler, this);
    N_VConst(0.0, y);
    Check(CVodeInit(mem, &Rhs, 0.0, y), "CVodeInit");
    Check(CVodeSetUserData(mem, this), "CVodeSetUserData");
    Check(CVodeSStolerances(mem, o.rtol, o.atol), "CVodeSStolerances");
    Check(CVodeSetMaxNumSteps(mem, o.max_steps), "CVodeSetMaxNumSteps");
    if (o.max_step > 0) Check(CVodeSetMaxStep(mem, o.max_step), "CVodeSetMaxStep");
    assert(o.max_order != kAuto && "max_order: auto is resolved by the caller");
    if (o.max_order > 0) Check(CVodeSetMaxOrd(mem, o.max_order), "CVodeSetMaxOrd");
    if (o.method == Method::kBdf && o.stability_limit_detection)
      Check(CVodeSetStabLimDet(mem, SUNTRUE), "CVodeSetStabLimDet");
    if (o.method == Method::kBdf && s.HasNewtonSolver()) {
      LS = SUNLinSolNewEmpty(ctx);
      if (!LS) throw NumericalError("CVODE allocation failed", "CV_MEM_FAIL");
      LS->content = this;
      LS->ops->gettype = &EmbeddedType;
      LS->ops->solve = &EmbeddedSolve;
      LS->ops->free = &EmbeddedFree;
      Check(CVodeSetLinearSolver(mem, LS, nullptr), "CVodeSetLinearSolver");
    } else if (o.method == Method::kBdf) {
      A = SUNDenseMatrix(n, n, ctx);
      LS = SUNLinSol_Dense(y, A, ctx);
      if (!A || !LS) throw NumericalError("CVODE allocation failed", "CV_MEM_FAIL");
      detail::InstallCompiledDenseOps(A);  // the library's dense LU, compiled here
      detail::InstallCompiledDenseSolver(LS);
      Check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");
      if (s.HasJacobian()) Check(CVodeSetJacFn(mem, &Jac), "CVodeSetJacFn");
    } else {
      NLS = SUNNonlinSol_FixedPoint(y, 0, ctx);
      Check(CVodeSetNonlinearSolver(mem, NLS), "CVodeSetNonlinearSolver");
    }
  }
  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (NLS) SUNNonlinSolFree(NLS);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
  void Check(int flag, const char* what) {
    if (flag < 0)
      throw NumericalError(std::string(what) + " failed: " + last_message, FlagName(flag));
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const CvodeOptions& options)
    : impl_(std::make_unique<Impl>(system, options)) {}
CvodeIntegrator::~CvodeIntegrator() = default;

namespace {
// The tighter of two step bounds, 0 meaning none.
double TighterStep(double a, double b) { return a > 0 && b > 0 ? std::min(a, b) : std::max(a, b); }
}  // namespace

IntegrationResult CvodeIntegrator::Integrate(double t0, const Vec& y0, const std::vector<double>& outputs,
                                             const std::function<void(double, const Vec&)>& on_output,
                                             const StepBounds& bounds) {
  Impl& m = *impl_;
  Eigen::Map<Vec>(N_VGetArrayPointer(m.y), m.n) = y0;
  m.Check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
  m.steps_setup = -1;  // the step counter restarts
  IntegrationResult r;
  r.last_good_time = t0;
  if (outputs.empty()) return r;
  const double t_end = outputs.back();
  // The stop times: the breakpoints inside (t0, t_end), then t_end itself.
  std::vector<double> stops;
  for (double b : bounds.breakpoints)
    if (b > t0 && b < t_end && (stops.empty() || b > stops.back())) stops.push_back(b);
  stops.push_back(t_end);
  std::size_t next_stop = 0;
  double reached = t0;   // how far CVODE has integrated (a stop time, or past the last output)
  double max_step = -1;  // the bound set now
  auto fail = [&](int flag) {
    r.ok = false;
    r.flag = FlagName(flag);
    r.message = m.last_message;
    sunrealtype tcur = reached;
    CVodeGetCurrentTime(m.mem, &tcur);
    r.last_good_time = tcur;
    return r;
  };
  // Sets the stop time and the step bound of the stretch from `reached` to the next stop.
  auto enter_stretch = [&] {
    while (stops[next_stop] <= reached && next_stop + 1 < stops.size()) ++next_stop;
    const double h = TighterStep(m.options.max_step,
                                 reached < bounds.forcing_end ? bounds.max_step_forced : bounds.max_step_free);
    if (h != max_step) m.Check(CVodeSetMaxStep(m.mem, h), "CVodeSetMaxStep");
    max_step = h;
    m.Check(CVodeSetStopTime(m.mem, stops[next_stop]), "CVodeSetStopTime");
  };
  Vec out(m.n);
  for (double tout : outputs) {
    sunrealtype t = reached;
    for (;;) {
      enter_stretch();
      const double target = std::min(tout, stops[next_stop]);
      const int flag = CVode(m.mem, target, m.y, &t, CV_NORMAL);
      if (flag < 0) return fail(flag);
      sunrealtype tcur = t;
      CVodeGetCurrentTime(m.mem, &tcur);
      reached = flag == CV_TSTOP_RETURN ? stops[next_stop] : std::max(reached, static_cast<double>(tcur));
      if (target >= tout) break;
    }
    r.last_good_time = t;
    out = Eigen::Map<const Vec>(N_VGetArrayPointer(m.y), m.n);
    if (on_output) on_output(t, out);
  }
  return r;
}

CvodeStats CvodeIntegrator::stats() const {
  CvodeStats s;
  void* mem = impl_->mem;
  CVodeGetNumSteps(mem, &s.steps);
  CVodeGetNumRhsEvals(mem, &s.rhs_evals);
  CVodeGetNumLinSolvSetups(mem, &s.lin_setups);
  CVodeGetNumErrTestFails(mem, &s.error_test_fails);
  CVodeGetNumNonlinSolvIters(mem, &s.nonlin_iters);
  CVodeGetNumNonlinSolvConvFails(mem, &s.nonlin_conv_fails);
  if (impl_->A) CVodeGetNumJacEvals(mem, &s.jac_evals);
  if (impl_->system.HasNewtonSolver() && impl_->options.method == Method::kBdf) s.lin_setups = impl_->newton_setups;
  CVodeGetLastStep(mem, &s.last_step);
  return s;
}

}  // namespace scole::integrate

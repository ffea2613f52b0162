#include "cvode_integrator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <cvode/cvode_proj.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include "integrator_support.h"

namespace slung::sundials::internal {

void CvodeIntegrator::CvodeMemoryDeleter::operator()(void* memory) const { CVodeFree(&memory); }

CvodeIntegrator::CvodeIntegrator(const Options& options) : options_(options) {
  if (options.method != Method::kCvodeBdf && options.method != Method::kCvodeAdams) {
    throw std::invalid_argument("CvodeIntegrator: Options.method = " + MethodName(options.method) +
                                " is not a CVODE method; use cvode_bdf or cvode_adams");
  }
  context_ = MakeContext();
}

CvodeIntegrator::~CvodeIntegrator() = default;

bool CvodeIntegrator::uses_projection() const {
  return options_.method == Method::kCvodeBdf && static_cast<bool>(problem_.projection);
}

void CvodeIntegrator::Check(int flag, const char* call) const {
  CheckFlag(flag, call, &CVodeGetReturnFlagName);
}

void CvodeIntegrator::Reset(const Problem& problem, double t0, const double* x0) {
  ValidateProblem(problem);
  const bool same_structure = cvode_ != nullptr && problem.num_states == problem_.num_states &&
                              problem.num_roots == problem_.num_roots &&
                              static_cast<bool>(problem.projection) ==
                                  static_cast<bool>(problem_.projection);
  problem_ = problem;
  if (same_structure) {
    // The trampolines call through problem_, so new callbacks of the same
    // shape only need a restart.
    Restart(t0, x0);
  } else {
    try {
      Build(t0, x0);
    } catch (...) {
      // A half-configured memory must not be restarted by a later Reset.
      cvode_.reset();
      throw;
    }
  }
}

void CvodeIntegrator::Reinitialize(double t0, const double* x0) {
  if (cvode_ == nullptr) {
    throw std::logic_error("CvodeIntegrator::Reinitialize called before Reset; call Reset first");
  }
  Restart(t0, x0);
}

void CvodeIntegrator::Build(double t0, const double* x0) {
  if (cvode_ != nullptr) {
    accumulated_ = Sum(Sum(accumulated_, ReadCounters()), ReadLazilyResetCounters());
    ++reinitializations_;
  }
  lazy_counters_stale_ = false;
  cvode_.reset();
  nonlinear_solver_.reset();
  linear_solver_.reset();
  jacobian_.reset();
  projected_.reset();
  x_.reset();

  SUNContext context = context_.get();
  const int n = problem_.num_states;
  x_.reset(CheckNotNull(N_VNew_Serial(n, context), "N_VNew_Serial"));
  std::copy(x0, x0 + n, N_VGetArrayPointer(x_.get()));
  t_ = t0;
  roots_found_.assign(problem_.num_roots, 0);

  const int lmm = options_.method == Method::kCvodeBdf ? CV_BDF : CV_ADAMS;
  cvode_.reset(CheckNotNull(CVodeCreate(lmm, context), "CVodeCreate"));
  void* mem = cvode_.get();
  Check(CVodeSetErrHandlerFn(mem, &CallbackGuard::ErrorHandler, &guard_), "CVodeSetErrHandlerFn");
  Check(CVodeInit(mem, &CvodeIntegrator::RhsTrampoline, t0, x_.get()), "CVodeInit");
  Check(CVodeSetUserData(mem, this), "CVodeSetUserData");
  Check(CVodeSStolerances(mem, options_.relative_tolerance, options_.absolute_tolerance),
        "CVodeSStolerances");
  Check(CVodeSetMaxNumSteps(mem, options_.max_num_steps), "CVodeSetMaxNumSteps");
  if (options_.max_step_size_s > 0.0) {
    Check(CVodeSetMaxStep(mem, options_.max_step_size_s), "CVodeSetMaxStep");
  }
  // Warnings go to the error handler (kept, not printed); silence the
  // repeated "t + h = t" warnings beyond the first.
  Check(CVodeSetMaxHnilWarns(mem, 1), "CVodeSetMaxHnilWarns");

  if (options_.method == Method::kCvodeBdf) {
    jacobian_.reset(CheckNotNull(SUNDenseMatrix(n, n, context), "SUNDenseMatrix"));
    linear_solver_.reset(
        CheckNotNull(SUNLinSol_Dense(x_.get(), jacobian_.get(), context), "SUNLinSol_Dense"));
    nonlinear_solver_.reset(CheckNotNull(SUNNonlinSol_Newton(x_.get(), context), "SUNNonlinSol_Newton"));
    Check(CVodeSetNonlinearSolver(mem, nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
    Check(CVodeSetLinearSolver(mem, linear_solver_.get(), jacobian_.get()), "CVodeSetLinearSolver");
  } else {
    nonlinear_solver_.reset(
        CheckNotNull(SUNNonlinSol_FixedPoint(x_.get(), 0, context), "SUNNonlinSol_FixedPoint"));
    Check(CVodeSetNonlinearSolver(mem, nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
  }

  if (problem_.num_roots > 0) {
    Check(CVodeRootInit(mem, problem_.num_roots, &CvodeIntegrator::RootTrampoline), "CVodeRootInit");
    // A root function may legitimately start at zero (e.g. an event that just
    // fired); do not warn about it.
    Check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
  }
  if (uses_projection()) {
    projected_.reset(CheckNotNull(N_VNew_Serial(n, context), "N_VNew_Serial"));
    Check(CVodeSetProjFn(mem, &CvodeIntegrator::ProjectionTrampoline), "CVodeSetProjFn");
  }
}

void CvodeIntegrator::Restart(double t0, const double* x0) {
  // CVodeReInit zeroes the integrator counters at once, but those of the
  // linear solver (Jacobian and its rhs calls) and of the projection only
  // when the next CVode call initializes them. Both kinds are banked here;
  // the latter are ignored until that call.
  const Statistics before = ReadCounters();
  accumulated_ = Sum(accumulated_, ReadLazilyResetCounters());
  lazy_counters_stale_ = options_.method == Method::kCvodeBdf;
  std::copy(x0, x0 + problem_.num_states, N_VGetArrayPointer(x_.get()));
  Check(CVodeReInit(cvode_.get(), t0, x_.get()), "CVodeReInit");
  accumulated_ = Sum(accumulated_, Difference(before, ReadCounters()));
  ++reinitializations_;
  t_ = t0;
  roots_found_.assign(problem_.num_roots, 0);
}

Statistics CvodeIntegrator::ReadCounters() const {
  Statistics s;
  if (cvode_ == nullptr) return s;
  void* mem = cvode_.get();
  Check(CVodeGetNumSteps(mem, &s.steps), "CVodeGetNumSteps");
  Check(CVodeGetNumRhsEvals(mem, &s.rhs_evaluations), "CVodeGetNumRhsEvals");
  Check(CVodeGetNumErrTestFails(mem, &s.error_test_failures), "CVodeGetNumErrTestFails");
  Check(CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_convergence_failures),
        "CVodeGetNumNonlinSolvConvFails");
  if (problem_.num_roots > 0) {
    Check(CVodeGetNumGEvals(mem, &s.root_evaluations), "CVodeGetNumGEvals");
  }
  return s;
}

Statistics CvodeIntegrator::ReadLazilyResetCounters() const {
  Statistics s;
  if (cvode_ == nullptr || options_.method != Method::kCvodeBdf || lazy_counters_stale_) {
    return s;
  }
  void* mem = cvode_.get();
  Check(CVodeGetNumJacEvals(mem, &s.jacobian_evaluations), "CVodeGetNumJacEvals");
  // Right-hand-side calls of the difference-quotient Jacobian.
  Check(CVodeGetNumLinRhsEvals(mem, &s.rhs_evaluations), "CVodeGetNumLinRhsEvals");
  if (uses_projection()) {
    Check(CVodeGetNumProjEvals(mem, &s.projections), "CVodeGetNumProjEvals");
  }
  return s;
}

Statistics CvodeIntegrator::statistics() const {
  Statistics s = Sum(Sum(accumulated_, ReadCounters()), ReadLazilyResetCounters());
  s.reinitializations = reinitializations_;
  return s;
}

StepOutcome CvodeIntegrator::Advance(double t_stop, bool one_step, double* t, double* x) {
  if (cvode_ == nullptr) {
    throw std::logic_error("CvodeIntegrator::Advance called before Reset; call Reset first");
  }
  if (!(t_stop >= t_)) {
    throw std::invalid_argument("OdeIntegrator::Advance: t_stop = " + std::to_string(t_stop) +
                                " s is before the current time " + std::to_string(t_) +
                                " s; pass t_stop >= the current time");
  }
  const int n = problem_.num_states;
  roots_found_.assign(problem_.num_roots, 0);
  double* state = N_VGetArrayPointer(x_.get());
  // CVODE refuses intervals within roundoff of the current time
  // (CV_TOO_CLOSE). Over such an interval the state changes by |f| * O(eps t),
  // far below any tolerance, so it is held and the clock restarted at t_stop.
  if (WithinRoundoff(t_, t_stop)) {
    if (t_stop != t_) Restart(t_stop, state);
    *t = t_;
    std::copy(state, state + n, x);
    return StepOutcome::kReachedStopTime;
  }

  void* mem = cvode_.get();
  guard_.Clear();
  // After a root return CVODE's internal time is the end of the step that
  // contained the root and may lie beyond t_stop. Then t_stop is reached by
  // interpolation within that step (CV_NORMAL, no new stop time: CVODE
  // rejects a stop time behind its internal time).
  double t_internal = t_;
  Check(CVodeGetCurrentTime(mem, &t_internal), "CVodeGetCurrentTime");
  const bool interpolate = t_stop <= t_internal;
  if (!interpolate) Check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime");
  const int task = one_step && !interpolate ? CV_ONE_STEP : CV_NORMAL;
  double t_reached = t_;
  const int flag = CVode(mem, t_stop, x_.get(), &t_reached, task);
  lazy_counters_stale_ = false;
  guard_.RethrowIfCaught();
  t_ = t_reached;
  *t = t_reached;
  std::copy(state, state + n, x);

  switch (flag) {
    case CV_SUCCESS:
    case CV_TSTOP_RETURN:
      return t_reached == t_stop ? StepOutcome::kReachedStopTime : StepOutcome::kStepTaken;
    case CV_ROOT_RETURN:
      Check(CVodeGetRootInfo(mem, roots_found_.data()), "CVodeGetRootInfo");
      return StepOutcome::kRootFound;
    default:
      last_error_.flag = flag;
      last_error_.flag_name = FlagName(&CVodeGetReturnFlagName, flag);
      last_error_.message = guard_.last_error_message();
      last_error_.time_s = t_reached;
      return StepOutcome::kFailure;
  }
}

int CvodeIntegrator::RhsTrampoline(double t, N_Vector x, N_Vector xdot, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  return self->guard_.Invoke(
      [&] { return self->problem_.rhs(t, N_VGetArrayPointer(x), N_VGetArrayPointer(xdot)); });
}

int CvodeIntegrator::RootTrampoline(double t, N_Vector x, double* g, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  return self->guard_.Invoke([&] { return self->problem_.roots(t, N_VGetArrayPointer(x), g); });
}

// CVProjFn contract: given the step's state x, return the correction
// (projected x − x) and, when `error` is non-null, overwrite the local error
// estimate with its projection. ProjectionFunction projects in place, so x is
// copied to scratch first.
int CvodeIntegrator::ProjectionTrampoline(double t, N_Vector x, N_Vector correction,
                                          double /*epsilon*/, N_Vector error, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  return self->guard_.Invoke([&] {
    N_Vector projected = self->projected_.get();
    N_VScale(1.0, x, projected);
    const int result = self->problem_.projection(
        t, N_VGetArrayPointer(projected), error != nullptr ? N_VGetArrayPointer(error) : nullptr);
    if (result != 0) return result;
    N_VLinearSum(1.0, projected, -1.0, x, correction);
    return 0;
  });
}

}  // namespace slung::sundials::internal

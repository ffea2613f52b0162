#include "cvode_integrator.h"

#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <cvode/cvode_proj.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

namespace slung::sundials::internal {
namespace {

// Validated before the base creates the SUNDIALS context.
const Options& RequireCvodeMethod(const Options& options) {
  if (options.method != Method::kCvodeBdf && options.method != Method::kCvodeAdams) {
    throw std::invalid_argument("CvodeIntegrator: Options.method = " + MethodName(options.method) +
                                " is not a CVODE method; use cvode_bdf or cvode_adams");
  }
  return options;
}

}  // namespace

void CvodeIntegrator::CvodeMemoryDeleter::operator()(void* memory) const { CVodeFree(&memory); }

CvodeIntegrator::CvodeIntegrator(const Options& options)
    : SundialsIntegratorBase(RequireCvodeMethod(options), "CvodeIntegrator",
                             &CVodeGetReturnFlagName) {}

CvodeIntegrator::~CvodeIntegrator() = default;

bool CvodeIntegrator::uses_projection() const {
  return options_.method == Method::kCvodeBdf && static_cast<bool>(problem_.projection);
}

bool CvodeIntegrator::HasSameStructure(const Problem& problem) const {
  return static_cast<bool>(problem.projection) == static_cast<bool>(problem_.projection);
}

void CvodeIntegrator::FreeMemory() {
  cvode_.reset();
  nonlinear_solver_.reset();
  linear_solver_.reset();
  jacobian_.reset();
  projected_.reset();
}

void CvodeIntegrator::BuildMemory(double t0) {
  SUNContext context = context_.get();
  const int n = problem_.num_states;
  const int lmm = options_.method == Method::kCvodeBdf ? CV_BDF : CV_ADAMS;
  cvode_.reset(CheckNotNull(CVodeCreate(lmm, context), "CVodeCreate"));
  void* mem = cvode_.get();
  Check(CVodeSetErrHandlerFn(mem, &CallbackGuard::ErrorHandler, &guard_), "CVodeSetErrHandlerFn");
  Check(CVodeInit(mem, &SundialsIntegratorBase::RhsTrampoline, t0, x_.get()), "CVodeInit");
  Check(CVodeSetUserData(mem, user_data()), "CVodeSetUserData");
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
    Check(CVodeRootInit(mem, problem_.num_roots, &SundialsIntegratorBase::RootTrampoline),
          "CVodeRootInit");
    // A root function may legitimately start at zero (e.g. an event that just
    // fired); do not warn about it.
    Check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
  }
  if (uses_projection()) {
    projected_.reset(CheckNotNull(N_VNew_Serial(n, context), "N_VNew_Serial"));
    Check(CVodeSetProjFn(mem, &CvodeIntegrator::ProjectionTrampoline), "CVodeSetProjFn");
  }
}

// CVodeReInit zeroes the integrator counters at once, but those of the linear
// solver (Jacobian and its rhs calls) and of the projection only when the next
// CVode call initializes them (see ReadLazilyResetCounters).
void CvodeIntegrator::RestartMemory(double t0) {
  Check(CVodeReInit(cvode_.get(), t0, x_.get()), "CVodeReInit");
}

Statistics CvodeIntegrator::ReadCounters() const {
  Statistics s;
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
  if (options_.method != Method::kCvodeBdf) return s;
  void* mem = cvode_.get();
  Check(CVodeGetNumJacEvals(mem, &s.jacobian_evaluations), "CVodeGetNumJacEvals");
  // Right-hand-side calls of the difference-quotient Jacobian.
  Check(CVodeGetNumLinRhsEvals(mem, &s.rhs_evaluations), "CVodeGetNumLinRhsEvals");
  if (uses_projection()) {
    Check(CVodeGetNumProjEvals(mem, &s.projections), "CVodeGetNumProjEvals");
  }
  return s;
}

double CvodeIntegrator::ReadCurrentTime() const {
  double t_internal = t_;
  Check(CVodeGetCurrentTime(cvode_.get(), &t_internal), "CVodeGetCurrentTime");
  return t_internal;
}

void CvodeIntegrator::SetStopTime(double t_stop) {
  Check(CVodeSetStopTime(cvode_.get(), t_stop), "CVodeSetStopTime");
}

int CvodeIntegrator::Evolve(double t_stop, bool one_step, double* t_reached) {
  return CVode(cvode_.get(), t_stop, x_.get(), t_reached, one_step ? CV_ONE_STEP : CV_NORMAL);
}

SundialsIntegratorBase::EvolveReturn CvodeIntegrator::Classify(int flag) const {
  switch (flag) {
    case CV_SUCCESS:
    case CV_TSTOP_RETURN:
      return EvolveReturn::kStopped;
    case CV_ROOT_RETURN:
      return EvolveReturn::kRootFound;
    default:
      return EvolveReturn::kFailed;
  }
}

void CvodeIntegrator::ReadRootInfo(int* roots_found) const {
  Check(CVodeGetRootInfo(cvode_.get(), roots_found), "CVodeGetRootInfo");
}

// CVProjFn contract: given the step's state x, return the correction
// (projected x − x) and, when `error` is non-null, overwrite the local error
// estimate with its projection. ProjectionFunction projects in place, so x is
// copied to scratch first.
int CvodeIntegrator::ProjectionTrampoline(double t, N_Vector x, N_Vector correction,
                                          double /*epsilon*/, N_Vector error, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(static_cast<SundialsIntegratorBase*>(user_data));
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

#pragma once

#include <vector>

#include "callback_guard.h"
#include "ode_integrator.h"
#include "sundials_handles.h"

namespace slung::sundials::internal {

/// CVODE (SUNDIALS 6.4.1) behind the OdeIntegrator interface.
///
/// Solves ẋ = f(t, x), x ∈ ℝⁿ, with
///  - kCvodeBdf: variable-order BDF (orders 1-5), Newton iteration with a dense
///    direct linear solver and a difference-quotient Jacobian. When
///    Problem::projection is set it is installed with CVodeSetProjFn, so after
///    every accepted nonlinear solve CVODE projects the state (and its local
///    error estimate) onto the constraint manifold.
///  - kCvodeAdams: variable-order Adams-Moulton (orders 1-12), fixed-point
///    iteration. Problem::projection is ignored (supports_projection() false).
///
/// Error control: weighted RMS norm with scalar tolerances
/// w_i = 1 / (rtol |x_i| + atol). Advance sets CVodeSetStopTime(t_stop), so
/// the integrator never steps past t_stop and lands on it exactly.
/// Roots g_i(t, x) = 0 are located with CVODE's rootfinder (CVodeRootInit).
///
/// A C++ exception thrown by a callback is caught in the C trampoline, CVODE
/// is told the callback failed unrecoverably, and the exception is rethrown
/// from Advance after CVode returns. After a failure or exception the caller
/// must Reset or Reinitialize before advancing again.
class CvodeIntegrator final : public OdeIntegrator {
 public:
  /// `options.method` must be kCvodeBdf or kCvodeAdams.
  explicit CvodeIntegrator(const Options& options);
  ~CvodeIntegrator() override;

  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void Reset(const Problem& problem, double t0, const double* x0) override;
  void Reinitialize(double t0, const double* x0) override;
  StepOutcome Advance(double t_stop, bool one_step, double* t, double* x) override;
  std::vector<int> roots_found() const override { return roots_found_; }
  const ErrorInfo& last_error() const override { return last_error_; }
  Statistics statistics() const override;
  bool supports_projection() const override { return options_.method == Method::kCvodeBdf; }
  Method method() const override { return options_.method; }

 private:
  struct CvodeMemoryDeleter {
    void operator()(void* memory) const;
  };
  using CvodeMemoryPtr = std::unique_ptr<void, CvodeMemoryDeleter>;

  bool uses_projection() const;
  // Frees and recreates every SUNDIALS object for `problem_`.
  void Build(double t0, const double* x0);
  // Restarts the existing CVODE memory at (t0, x0) (CVodeReInit).
  void Restart(double t0, const double* x0);
  // Integrator counters since the last (re)initialization, read from CVODE.
  Statistics ReadCounters() const;
  // BDF counters CVODE resets only at the first CVode call after a restart:
  // Jacobian evaluations, their rhs calls and projections. Zero while
  // lazy_counters_stale_.
  Statistics ReadLazilyResetCounters() const;
  void Check(int flag, const char* call) const;

  static int RhsTrampoline(double t, N_Vector x, N_Vector xdot, void* user_data);
  static int RootTrampoline(double t, N_Vector x, double* g, void* user_data);
  static int ProjectionTrampoline(double t, N_Vector x, N_Vector correction, double epsilon,
                                  N_Vector error, void* user_data);

  Options options_;
  Problem problem_;
  CallbackGuard guard_;
  // Declaration order = reverse destruction order: CVODE memory is freed
  // before the solvers, matrix and vectors it refers to, and those before the
  // context.
  ContextPtr context_;
  VectorPtr x_;          // State at t_ (CVODE's y0 and yout).
  VectorPtr projected_;  // Scratch for the projection trampoline.
  MatrixPtr jacobian_;
  LinearSolverPtr linear_solver_;
  NonlinearSolverPtr nonlinear_solver_;
  CvodeMemoryPtr cvode_;

  double t_ = 0.0;
  std::vector<int> roots_found_;
  ErrorInfo last_error_;
  Statistics accumulated_;  // Counts from before CVODE's counter resets.
  // Between CVodeReInit and the next CVode call the lazily reset counters
  // still report counts already banked in accumulated_.
  bool lazy_counters_stale_ = false;
  long reinitializations_ = 0;
};

}  // namespace slung::sundials::internal

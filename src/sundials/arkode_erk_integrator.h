#pragma once

#include <vector>

#include "callback_guard.h"
#include "ode_integrator.h"
#include "sundials_handles.h"

namespace slung::sundials::internal {

/// ARKODE ERKStep (SUNDIALS 6.4.1) behind the OdeIntegrator interface.
///
/// Solves ẋ = f(t, x), x ∈ ℝⁿ, with ARKODE's default 4th-order explicit
/// Runge-Kutta table (Zonneveld 5-3-4, embedded 3rd order) and
///  - use_error_control = true: adaptive steps, weighted RMS error norm with
///    w_i = 1 / (rtol |x_i| + atol), steps at most max_step_size_s;
///  - use_error_control = false: fixed steps h = max_step_size_s
///    (ERKStepSetFixedStep), global error O(h⁴). A step that would pass
///    t_stop is shortened to land on it.
/// Advance sets ERKStepSetStopTime(t_stop), so the integrator never steps
/// past t_stop and lands on it exactly. Roots g_i(t, x) = 0 are located with
/// ARKODE's rootfinder (ERKStepRootInit).
///
/// No projection hook: supports_projection() is false and
/// Problem::projection is ignored (the Simulator projects between steps).
/// Exceptions from callbacks are rethrown from Advance, as in CvodeIntegrator.
class ArkodeErkIntegrator final : public OdeIntegrator {
 public:
  /// `options.method` must be kArkodeErk.
  explicit ArkodeErkIntegrator(const Options& options);
  ~ArkodeErkIntegrator() override;

  ArkodeErkIntegrator(const ArkodeErkIntegrator&) = delete;
  ArkodeErkIntegrator& operator=(const ArkodeErkIntegrator&) = delete;

  void Reset(const Problem& problem, double t0, const double* x0) override;
  void Reinitialize(double t0, const double* x0) override;
  StepOutcome Advance(double t_stop, bool one_step, double* t, double* x) override;
  std::vector<int> roots_found() const override { return roots_found_; }
  const ErrorInfo& last_error() const override { return last_error_; }
  Statistics statistics() const override;
  bool supports_projection() const override { return false; }
  Method method() const override { return Method::kArkodeErk; }

 private:
  struct ArkodeMemoryDeleter {
    void operator()(void* memory) const;
  };
  using ArkodeMemoryPtr = std::unique_ptr<void, ArkodeMemoryDeleter>;

  // Frees and recreates every SUNDIALS object for problem_.
  void Build(double t0, const double* x0);
  // Restarts the existing ERKStep memory at (t0, x0) (ERKStepReset).
  void Restart(double t0, const double* x0);
  // Step counters as ERKStep reports them.
  Statistics ReadCounters() const;
  // Root-function evaluations, which ERKStep zeroes only at the first
  // ERKStepEvolve after a reset; zero while lazy_counters_stale_.
  Statistics ReadLazilyResetCounters() const;
  void Check(int flag, const char* call) const;

  static int RhsTrampoline(double t, N_Vector x, N_Vector xdot, void* user_data);
  static int RootTrampoline(double t, N_Vector x, double* g, void* user_data);
  // ERKStep post-step hook: records each accepted step's (t, x).
  static int AcceptedStepTrampoline(double t, N_Vector x, void* user_data);

  Options options_;
  Problem problem_;
  CallbackGuard guard_;
  // Declaration order = reverse destruction order (memory, vector, context).
  ContextPtr context_;
  VectorPtr x_;  // State at t_ (ERKStep's y0 and yout).
  // Last accepted step. After a failure inside a step ERKStep's yout holds a
  // stage value, not a solution, so this is what a failure reports.
  VectorPtr last_accepted_x_;
  double last_accepted_t_ = 0.0;
  ArkodeMemoryPtr arkode_;

  double t_ = 0.0;
  std::vector<int> roots_found_;
  ErrorInfo last_error_;
  Statistics accumulated_;  // Counts ERKStep no longer reports (freed or zeroed).
  // Between ERKStepReset and the next ERKStepEvolve the root count still
  // includes evaluations already banked in accumulated_.
  bool lazy_counters_stale_ = false;
  long reinitializations_ = 0;
};

}  // namespace slung::sundials::internal

#pragma once

#include <memory>
#include <vector>

#include "ode_integrator.h"
#include "sundials_handles.h"
#include "sundials_integrator_base.h"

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
/// ERKStep evaluates f at the end of every step (its Hermite dense output and
/// the next step's first stage). When Problem::restarts_after_step says a
/// restart follows, that evaluation is skipped unless a root function changes
/// sign in the step; the results are bitwise the same (the interpolant at the
/// stop time weights that derivative by 0) and statistics() counts the
/// skipped evaluations apart.
///
/// No projection hook: supports_projection() is false and
/// Problem::projection is ignored (the Simulator projects between steps).
/// Exceptions from callbacks are rethrown from Advance, as in CvodeIntegrator.
class ArkodeErkIntegrator final : public SundialsIntegratorBase {
 public:
  /// `options.method` must be kArkodeErk.
  explicit ArkodeErkIntegrator(const Options& options);
  ~ArkodeErkIntegrator() override;

  bool supports_projection() const override { return false; }

 private:
  struct ArkodeMemoryDeleter {
    void operator()(void* memory) const;
  };
  using ArkodeMemoryPtr = std::unique_ptr<void, ArkodeMemoryDeleter>;

  bool has_memory() const override { return arkode_ != nullptr; }
  // num_states and num_roots are the whole structure.
  bool HasSameStructure(const Problem& problem) const override;
  void FreeMemory() override;
  void BuildMemory(double t0) override;
  // ERKStepReset.
  void RestartMemory(double t0) override;
  // Step counters as ERKStep reports them.
  Statistics ReadCounters() const override;
  // Root-function evaluations, which ERKStep zeroes only at the first
  // ERKStepEvolve after a reset.
  Statistics ReadLazilyResetCounters() const override;
  double ReadCurrentTime() const override;
  void SetStopTime(double t_stop) override;
  int Evolve(double t_stop, bool one_step, double* t_reached) override;
  EvolveReturn Classify(int flag) const override;
  void ReadRootInfo(int* roots_found) const override;
  bool RestoreLastAcceptedStep(double* t) override;

  // ERKStep post-step hook: records each accepted step's (t, x). ERKStep
  // evaluates f at the step's end right after it.
  static int AcceptedStepTrampoline(double t, N_Vector x, void* user_data);
  // f, skipping the end-of-step evaluation where Problem::restarts_after_step
  // allows it.
  static int ErkRhsTrampoline(double t, N_Vector x, N_Vector xdot, void* user_data);
  // g, recording each value, and answering ERKStep's root check at the end of
  // a step from the values CanSkipEndOfStepRhs computed there.
  static int ErkRootTrampoline(double t, N_Vector x, double* g, void* user_data);
  // At the end-of-step evaluation (t, x): whether it may be skipped.
  bool CanSkipEndOfStepRhs(double t, N_Vector x);
  // After BuildMemory and RestartMemory.
  void MarkRestarted();

  // Declaration order = reverse destruction order (memory, this vector, then
  // the base's x_ and context).
  // Last accepted step. After a failure inside a step ERKStep's yout holds a
  // stage value, not a solution, so this is what a failure reports.
  VectorPtr last_accepted_x_;
  double last_accepted_t_ = 0.0;

  // The end-of-step evaluation of f (Problem::restarts_after_step).
  bool end_of_step_pending_ = false;   // the post-step hook ran; f is called next
  bool first_step_since_restart_ = true;
  bool end_step_is_first_ = false;     // the pending step is the first since a restart
  bool restart_owed_ = false;          // an evaluation was skipped: restart before advancing
  long rhs_skipped_ = 0;               // since the memory was built
  long root_calls_since_restart_ = 0;
  std::vector<double> last_roots_;     // g of the last root call
  // g at the end of the step, computed by CanSkipEndOfStepRhs, for ERKStep's
  // root check at the same (t, x).
  bool end_roots_valid_ = false;
  double end_t_ = 0.0;
  std::vector<double> end_x_;
  std::vector<double> end_roots_;
  ArkodeMemoryPtr arkode_;
};

}  // namespace slung::sundials::internal

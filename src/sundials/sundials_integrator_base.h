#pragma once

#include <string>
#include <vector>

#include "callback_guard.h"
#include "ode_integrator.h"
#include "sundials_handles.h"

namespace slung::sundials::internal {

/// What CVODE and ARKODE ERKStep have in common behind the OdeIntegrator
/// interface: the problem, the SUNDIALS context and state vector x_ at t_, the
/// callback guard, the rhs and root trampolines, Advance's control flow and
/// the statistics banked across restarts. A subclass owns the solver memory
/// and supplies the solver-specific C calls through the private hooks below.
///
/// Advance(t_stop) integrates ẋ = f(t, x) towards t_stop with the solver's
/// stop time set to t_stop, so it never steps past t_stop and lands on it
/// exactly; g_i(t, x) = 0 roots stop it early. An interval within roundoff of
/// t_ is not integrated: x is held and the clock moved to t_stop.
///
/// statistics() = counts banked in accumulated_ + what the solver reports
/// now. Each restart banks what the solver is about to zero: counters its
/// restart zeroes at once (banked through the difference before/after) and
/// "lazily reset" counters it zeroes only in the next integrating call
/// (banked at the restart and ignored until that call, lazy_counters_stale_).
class SundialsIntegratorBase : public OdeIntegrator {
 public:
  ~SundialsIntegratorBase() override;

  SundialsIntegratorBase(const SundialsIntegratorBase&) = delete;
  SundialsIntegratorBase& operator=(const SundialsIntegratorBase&) = delete;

  void Reset(const Problem& problem, double t0, const double* x0) final;
  void Reinitialize(double t0, const double* x0) final;
  StepOutcome Advance(double t_stop, bool one_step, double* t, double* x) final;
  std::vector<int> roots_found() const final { return roots_found_; }
  const ErrorInfo& last_error() const final { return last_error_; }
  Statistics statistics() const final;
  Method method() const final { return options_.method; }

 protected:
  /// How the solver's integrating call (CVode, ERKStepEvolve) returned.
  enum class EvolveReturn {
    kStopped,    ///< Success or stop time reached: at t_stop or after one step.
    kRootFound,  ///< Stopped at a root.
    kFailed,     ///< Any other flag.
  };

  /// `class_name` prefixes the logic_error messages; `flag_name` is the
  /// solver's *GetReturnFlagName. Creates the SUNDIALS context.
  SundialsIntegratorBase(const Options& options, const char* class_name,
                         FlagNameFunction flag_name);

  /// Throws std::runtime_error naming `call` when `flag` is an error.
  void Check(int flag, const char* call) const;
  /// What the solver memory's user_data must be for the trampolines.
  void* user_data() { return static_cast<SundialsIntegratorBase*>(this); }

  static int RhsTrampoline(double t, N_Vector x, N_Vector xdot, void* user_data);
  static int RootTrampoline(double t, N_Vector x, double* g, void* user_data);

  const Options options_;
  Problem problem_;
  CallbackGuard guard_;
  // Declaration order = reverse destruction order: the subclass's solver
  // memory and solver objects (destroyed first) refer to x_ and context_.
  ContextPtr context_;
  VectorPtr x_;  // State at t_ (the solver's y0 and yout).
  double t_ = 0.0;

 private:
  // Hooks for the solver-specific C calls.
  virtual bool has_memory() const = 0;
  // Beyond num_states and num_roots: may the memory built for problem_ be
  // restarted for `problem`?
  virtual bool HasSameStructure(const Problem& problem) const = 0;
  // Frees the solver memory and the solver objects built around x_.
  virtual void FreeMemory() = 0;
  // Creates and configures the solver memory for problem_ at (t0, x_).
  virtual void BuildMemory(double t0) = 0;
  // Restarts the existing memory at (t0, x_).
  virtual void RestartMemory(double t0) = 0;
  // Counters since the last restart that the restart itself may zero. Only
  // called with a memory.
  virtual Statistics ReadCounters() const = 0;
  // Counters the solver zeroes only in its first integrating call after a
  // restart. Only called with a memory and not lazy_counters_stale_.
  virtual Statistics ReadLazilyResetCounters() const = 0;
  virtual double ReadCurrentTime() const = 0;
  virtual void SetStopTime(double t_stop) = 0;
  // The integrating call in normal or one-step mode; returns its flag.
  virtual int Evolve(double t_stop, bool one_step, double* t_reached) = 0;
  virtual EvolveReturn Classify(int flag) const = 0;
  virtual void ReadRootInfo(int* roots_found) const = 0;
  // After a failed (flag < 0) integrating call: a solver whose yout then holds
  // a stage value restores the last accepted step into x_ and *t, returning
  // true; false leaves x_ and *t as the call left them.
  virtual bool RestoreLastAcceptedStep(double* t);

  // Creates every SUNDIALS object for problem_; the memory is already freed.
  void Build(double t0, const double* x0);
  // Restarts the existing memory at (t0, x0), banking what it zeroes.
  void Restart(double t0, const double* x0);
  // ReadCounters(), zero without a memory.
  Statistics Counters() const;
  // ReadLazilyResetCounters(), zero without a memory or while stale.
  Statistics LazilyResetCounters() const;

  const char* const class_name_;
  const FlagNameFunction flag_name_;
  std::vector<int> roots_found_;
  ErrorInfo last_error_;
  Statistics accumulated_;  // Counts the solver no longer reports (freed or zeroed).
  // Between a restart and the next integrating call the lazily reset
  // counters still include counts already banked in accumulated_.
  bool lazy_counters_stale_ = false;
  long reinitializations_ = 0;
};

}  // namespace slung::sundials::internal

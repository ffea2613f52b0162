#include "arkode_erk_integrator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <arkode/arkode_erkstep.h>

#include "integrator_support.h"

namespace slung::sundials::internal {

void ArkodeErkIntegrator::ArkodeMemoryDeleter::operator()(void* memory) const {
  ERKStepFree(&memory);
}

ArkodeErkIntegrator::ArkodeErkIntegrator(const Options& options) : options_(options) {
  if (options.method != Method::kArkodeErk) {
    throw std::invalid_argument("ArkodeErkIntegrator: Options.method = " +
                                MethodName(options.method) + " is not arkode_erk");
  }
  context_ = MakeContext();
}

ArkodeErkIntegrator::~ArkodeErkIntegrator() = default;

void ArkodeErkIntegrator::Check(int flag, const char* call) const {
  CheckFlag(flag, call, &ERKStepGetReturnFlagName);
}

void ArkodeErkIntegrator::Reset(const Problem& problem, double t0, const double* x0) {
  ValidateProblem(problem);
  const bool same_structure = arkode_ != nullptr && problem.num_states == problem_.num_states &&
                              problem.num_roots == problem_.num_roots;
  problem_ = problem;
  if (same_structure) {
    // The trampolines call through problem_; a restart suffices.
    Restart(t0, x0);
  } else {
    try {
      Build(t0, x0);
    } catch (...) {
      // A half-configured memory must not be restarted by a later Reset.
      arkode_.reset();
      throw;
    }
  }
}

void ArkodeErkIntegrator::Reinitialize(double t0, const double* x0) {
  if (arkode_ == nullptr) {
    throw std::logic_error("ArkodeErkIntegrator::Reinitialize called before Reset; call Reset first");
  }
  Restart(t0, x0);
}

void ArkodeErkIntegrator::Build(double t0, const double* x0) {
  if (arkode_ != nullptr) {
    accumulated_ = Sum(Sum(accumulated_, ReadCounters()), ReadLazilyResetCounters());
    ++reinitializations_;
  }
  lazy_counters_stale_ = false;
  arkode_.reset();
  last_accepted_x_.reset();
  x_.reset();

  SUNContext context = context_.get();
  const int n = problem_.num_states;
  x_.reset(CheckNotNull(N_VNew_Serial(n, context), "N_VNew_Serial"));
  std::copy(x0, x0 + n, N_VGetArrayPointer(x_.get()));
  last_accepted_x_.reset(CheckNotNull(N_VClone(x_.get()), "N_VClone"));
  N_VScale(1.0, x_.get(), last_accepted_x_.get());
  t_ = t0;
  last_accepted_t_ = t0;
  roots_found_.assign(problem_.num_roots, 0);

  arkode_.reset(CheckNotNull(
      ERKStepCreate(&ArkodeErkIntegrator::RhsTrampoline, t0, x_.get(), context), "ERKStepCreate"));
  void* mem = arkode_.get();
  Check(ERKStepSetErrHandlerFn(mem, &CallbackGuard::ErrorHandler, &guard_),
        "ERKStepSetErrHandlerFn");
  Check(ERKStepSetUserData(mem, this), "ERKStepSetUserData");
  Check(ERKStepSetOrder(mem, 4), "ERKStepSetOrder");
  Check(ERKStepSetPostprocessStepFn(mem, &ArkodeErkIntegrator::AcceptedStepTrampoline),
        "ERKStepSetPostprocessStepFn");
  Check(ERKStepSStolerances(mem, options_.relative_tolerance, options_.absolute_tolerance),
        "ERKStepSStolerances");
  Check(ERKStepSetMaxNumSteps(mem, options_.max_num_steps), "ERKStepSetMaxNumSteps");
  Check(ERKStepSetMaxHnilWarns(mem, 1), "ERKStepSetMaxHnilWarns");
  if (options_.use_error_control) {
    if (options_.max_step_size_s > 0.0) {
      Check(ERKStepSetMaxStep(mem, options_.max_step_size_s), "ERKStepSetMaxStep");
    }
  } else {
    Check(ERKStepSetFixedStep(mem, options_.max_step_size_s), "ERKStepSetFixedStep");
  }
  if (problem_.num_roots > 0) {
    Check(ERKStepRootInit(mem, problem_.num_roots, &ArkodeErkIntegrator::RootTrampoline),
          "ERKStepRootInit");
    Check(ERKStepSetNoInactiveRootWarn(mem), "ERKStepSetNoInactiveRootWarn");
  }
}

void ArkodeErkIntegrator::Restart(double t0, const double* x0) {
  // ERKStepReset keeps the step counters, but the rootfinder zeroes its
  // evaluation count when the next ERKStepEvolve call initializes it. That
  // count is banked here and ignored until that call; any counter the reset
  // itself zeroes is banked through the difference.
  const Statistics before = ReadCounters();
  accumulated_ = Sum(accumulated_, ReadLazilyResetCounters());
  lazy_counters_stale_ = true;
  std::copy(x0, x0 + problem_.num_states, N_VGetArrayPointer(x_.get()));
  Check(ERKStepReset(arkode_.get(), t0, x_.get()), "ERKStepReset");
  accumulated_ = Sum(accumulated_, Difference(before, ReadCounters()));
  ++reinitializations_;
  N_VScale(1.0, x_.get(), last_accepted_x_.get());
  last_accepted_t_ = t0;
  t_ = t0;
  roots_found_.assign(problem_.num_roots, 0);
}

Statistics ArkodeErkIntegrator::ReadCounters() const {
  Statistics s;
  if (arkode_ == nullptr) return s;
  void* mem = arkode_.get();
  Check(ERKStepGetNumSteps(mem, &s.steps), "ERKStepGetNumSteps");
  Check(ERKStepGetNumRhsEvals(mem, &s.rhs_evaluations), "ERKStepGetNumRhsEvals");
  Check(ERKStepGetNumErrTestFails(mem, &s.error_test_failures), "ERKStepGetNumErrTestFails");
  return s;
}

Statistics ArkodeErkIntegrator::ReadLazilyResetCounters() const {
  Statistics s;
  if (arkode_ == nullptr || problem_.num_roots == 0 || lazy_counters_stale_) return s;
  Check(ERKStepGetNumGEvals(arkode_.get(), &s.root_evaluations), "ERKStepGetNumGEvals");
  return s;
}

Statistics ArkodeErkIntegrator::statistics() const {
  Statistics s = Sum(Sum(accumulated_, ReadCounters()), ReadLazilyResetCounters());
  s.reinitializations = reinitializations_;
  return s;
}

StepOutcome ArkodeErkIntegrator::Advance(double t_stop, bool one_step, double* t, double* x) {
  if (arkode_ == nullptr) {
    throw std::logic_error("ArkodeErkIntegrator::Advance called before Reset; call Reset first");
  }
  if (!(t_stop >= t_)) {
    throw std::invalid_argument("OdeIntegrator::Advance: t_stop = " + std::to_string(t_stop) +
                                " s is before the current time " + std::to_string(t_) +
                                " s; pass t_stop >= the current time");
  }
  const int n = problem_.num_states;
  roots_found_.assign(problem_.num_roots, 0);
  double* state = N_VGetArrayPointer(x_.get());
  // ARKODE refuses intervals within roundoff of the current time
  // (ARK_TOO_CLOSE). Over such an interval the state changes by |f| O(eps t),
  // far below any tolerance, so it is held and the clock restarted at t_stop.
  if (WithinRoundoff(t_, t_stop)) {
    if (t_stop != t_) Restart(t_stop, state);
    *t = t_;
    std::copy(state, state + n, x);
    return StepOutcome::kReachedStopTime;
  }

  void* mem = arkode_.get();
  guard_.Clear();
  // After a root return ERKStep's internal time is the end of the step that
  // contained the root and may lie beyond t_stop. Then t_stop is reached by
  // interpolation within that step (ARK_NORMAL, no new stop time: ARKODE
  // rejects a stop time behind its internal time).
  double t_internal = t_;
  Check(ERKStepGetCurrentTime(mem, &t_internal), "ERKStepGetCurrentTime");
  const bool interpolate = t_stop <= t_internal;
  if (!interpolate) Check(ERKStepSetStopTime(mem, t_stop), "ERKStepSetStopTime");
  const int task = one_step && !interpolate ? ARK_ONE_STEP : ARK_NORMAL;
  double t_reached = t_;
  const int flag = ERKStepEvolve(mem, t_stop, x_.get(), &t_reached, task);
  lazy_counters_stale_ = false;
  if (flag < 0) {
    // Report the last accepted step, not the stage value left in yout.
    N_VScale(1.0, last_accepted_x_.get(), x_.get());
    t_ = last_accepted_t_;
    guard_.RethrowIfCaught();
    last_error_.flag = flag;
    last_error_.flag_name = FlagName(&ERKStepGetReturnFlagName, flag);
    last_error_.message = guard_.last_error_message();
    last_error_.time_s = t_;
    *t = t_;
    std::copy(state, state + n, x);
    return StepOutcome::kFailure;
  }
  guard_.RethrowIfCaught();
  t_ = t_reached;
  *t = t_reached;
  std::copy(state, state + n, x);

  switch (flag) {
    case ARK_SUCCESS:
    case ARK_TSTOP_RETURN:
      return t_reached == t_stop ? StepOutcome::kReachedStopTime : StepOutcome::kStepTaken;
    case ARK_ROOT_RETURN:
      Check(ERKStepGetRootInfo(mem, roots_found_.data()), "ERKStepGetRootInfo");
      return StepOutcome::kRootFound;
    default:  // A non-negative flag ERKStepEvolve does not document.
      last_error_.flag = flag;
      last_error_.flag_name = FlagName(&ERKStepGetReturnFlagName, flag);
      last_error_.message = guard_.last_error_message();
      last_error_.time_s = t_reached;
      return StepOutcome::kFailure;
  }
}

int ArkodeErkIntegrator::RhsTrampoline(double t, N_Vector x, N_Vector xdot, void* user_data) {
  auto* self = static_cast<ArkodeErkIntegrator*>(user_data);
  return self->guard_.Invoke(
      [&] { return self->problem_.rhs(t, N_VGetArrayPointer(x), N_VGetArrayPointer(xdot)); });
}

int ArkodeErkIntegrator::AcceptedStepTrampoline(double t, N_Vector x, void* user_data) {
  auto* self = static_cast<ArkodeErkIntegrator*>(user_data);
  N_VScale(1.0, x, self->last_accepted_x_.get());
  self->last_accepted_t_ = t;
  return 0;
}

int ArkodeErkIntegrator::RootTrampoline(double t, N_Vector x, double* g, void* user_data) {
  auto* self = static_cast<ArkodeErkIntegrator*>(user_data);
  return self->guard_.Invoke([&] { return self->problem_.roots(t, N_VGetArrayPointer(x), g); });
}

}  // namespace slung::sundials::internal

#include "arkode_erk_integrator.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include <arkode/arkode_erkstep.h>

namespace slung::sundials::internal {
namespace {

// Validated before the base creates the SUNDIALS context.
const Options& RequireArkodeErkMethod(const Options& options) {
  if (options.method != Method::kArkodeErk) {
    throw std::invalid_argument("ArkodeErkIntegrator: Options.method = " +
                                MethodName(options.method) + " is not arkode_erk");
  }
  return options;
}

}  // namespace

void ArkodeErkIntegrator::ArkodeMemoryDeleter::operator()(void* memory) const {
  ERKStepFree(&memory);
}

ArkodeErkIntegrator::ArkodeErkIntegrator(const Options& options)
    : SundialsIntegratorBase(RequireArkodeErkMethod(options), "ArkodeErkIntegrator",
                             &ERKStepGetReturnFlagName) {}

ArkodeErkIntegrator::~ArkodeErkIntegrator() = default;

bool ArkodeErkIntegrator::HasSameStructure(const Problem& /*problem*/) const { return true; }

void ArkodeErkIntegrator::FreeMemory() {
  arkode_.reset();
  last_accepted_x_.reset();
}

namespace {

ArkodeErkIntegrator* Self(void* user_data) {
  return static_cast<ArkodeErkIntegrator*>(static_cast<SundialsIntegratorBase*>(user_data));
}

}  // namespace

void ArkodeErkIntegrator::BuildMemory(double t0) {
  last_accepted_x_.reset(CheckNotNull(N_VClone(x_.get()), "N_VClone"));
  N_VScale(1.0, x_.get(), last_accepted_x_.get());
  last_accepted_t_ = t0;
  rhs_skipped_ = 0;
  MarkRestarted();

  arkode_.reset(CheckNotNull(
      ERKStepCreate(&ArkodeErkIntegrator::ErkRhsTrampoline, t0, x_.get(), context_.get()),
      "ERKStepCreate"));
  void* mem = arkode_.get();
  Check(ERKStepSetErrHandlerFn(mem, &CallbackGuard::ErrorHandler, &guard_),
        "ERKStepSetErrHandlerFn");
  Check(ERKStepSetUserData(mem, user_data()), "ERKStepSetUserData");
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
    Check(ERKStepRootInit(mem, problem_.num_roots, &ArkodeErkIntegrator::ErkRootTrampoline),
          "ERKStepRootInit");
    Check(ERKStepSetNoInactiveRootWarn(mem), "ERKStepSetNoInactiveRootWarn");
  }
}

// ERKStepReset keeps the step counters, but the rootfinder zeroes its
// evaluation count when the next ERKStepEvolve call initializes it (see
// ReadLazilyResetCounters).
void ArkodeErkIntegrator::RestartMemory(double t0) {
  Check(ERKStepReset(arkode_.get(), t0, x_.get()), "ERKStepReset");
  N_VScale(1.0, x_.get(), last_accepted_x_.get());
  last_accepted_t_ = t0;
  MarkRestarted();
}

void ArkodeErkIntegrator::MarkRestarted() {
  end_of_step_pending_ = false;
  first_step_since_restart_ = true;
  restart_owed_ = false;
  root_calls_since_restart_ = 0;
  end_roots_valid_ = false;
}

Statistics ArkodeErkIntegrator::ReadCounters() const {
  Statistics s;
  void* mem = arkode_.get();
  Check(ERKStepGetNumSteps(mem, &s.steps), "ERKStepGetNumSteps");
  Check(ERKStepGetNumRhsEvals(mem, &s.rhs_evaluations), "ERKStepGetNumRhsEvals");
  s.rhs_evaluations -= rhs_skipped_;  // ERKStep counts the skipped ones too
  s.rhs_evaluations_skipped = rhs_skipped_;
  Check(ERKStepGetNumErrTestFails(mem, &s.error_test_failures), "ERKStepGetNumErrTestFails");
  return s;
}

Statistics ArkodeErkIntegrator::ReadLazilyResetCounters() const {
  Statistics s;
  if (problem_.num_roots == 0) return s;
  Check(ERKStepGetNumGEvals(arkode_.get(), &s.root_evaluations), "ERKStepGetNumGEvals");
  return s;
}

double ArkodeErkIntegrator::ReadCurrentTime() const {
  double t_internal = t_;
  Check(ERKStepGetCurrentTime(arkode_.get(), &t_internal), "ERKStepGetCurrentTime");
  return t_internal;
}

void ArkodeErkIntegrator::SetStopTime(double t_stop) {
  Check(ERKStepSetStopTime(arkode_.get(), t_stop), "ERKStepSetStopTime");
}

int ArkodeErkIntegrator::Evolve(double t_stop, bool one_step, double* t_reached) {
  if (restart_owed_) {
    // ERKStep would start the next step from a stale f(t, x).
    throw std::logic_error(
        "ArkodeErkIntegrator::Advance: Problem::restarts_after_step promised a restart after the "
        "step to t = " + std::to_string(last_accepted_t_) + " s; call Reset or Reinitialize first");
  }
  end_roots_valid_ = false;
  return ERKStepEvolve(arkode_.get(), t_stop, x_.get(), t_reached,
                       one_step ? ARK_ONE_STEP : ARK_NORMAL);
}

SundialsIntegratorBase::EvolveReturn ArkodeErkIntegrator::Classify(int flag) const {
  switch (flag) {
    case ARK_SUCCESS:
    case ARK_TSTOP_RETURN:
      return EvolveReturn::kStopped;
    case ARK_ROOT_RETURN:
      return EvolveReturn::kRootFound;
    default:  // Failures, and a non-negative flag ERKStepEvolve does not document.
      return EvolveReturn::kFailed;
  }
}

void ArkodeErkIntegrator::ReadRootInfo(int* roots_found) const {
  Check(ERKStepGetRootInfo(arkode_.get(), roots_found), "ERKStepGetRootInfo");
}

bool ArkodeErkIntegrator::RestoreLastAcceptedStep(double* t) {
  // Report the last accepted step, not the stage value left in yout.
  N_VScale(1.0, last_accepted_x_.get(), x_.get());
  *t = last_accepted_t_;
  return true;
}

int ArkodeErkIntegrator::AcceptedStepTrampoline(double t, N_Vector x, void* user_data) {
  auto* self = static_cast<ArkodeErkIntegrator*>(static_cast<SundialsIntegratorBase*>(user_data));
  N_VScale(1.0, x, self->last_accepted_x_.get());
  self->last_accepted_t_ = t;
  self->end_of_step_pending_ = true;
  self->end_step_is_first_ = self->first_step_since_restart_;
  self->first_step_since_restart_ = false;
  return 0;
}

int ArkodeErkIntegrator::ErkRhsTrampoline(double t, N_Vector x, N_Vector xdot, void* user_data) {
  ArkodeErkIntegrator* self = Self(user_data);
  if (self->end_of_step_pending_) {
    self->end_of_step_pending_ = false;
    bool skip = false;
    const int flag = self->guard_.Invoke([&] {
      skip = self->CanSkipEndOfStepRhs(t, x);
      return 0;
    });
    if (flag != 0) return flag;
    if (skip) {
      // xdot is ERKStep's F[0], still f at the start of the step. Before the
      // restart ERKStep reads it only as the derivative of its Hermite
      // interpolant at the step's end, which at the stop time enters with
      // weight 0 and otherwise only the root search (ruled out) evaluates.
      ++self->rhs_skipped_;
      self->restart_owed_ = true;
      return 0;
    }
  }
  return SundialsIntegratorBase::RhsTrampoline(t, x, xdot, user_data);
}

bool ArkodeErkIntegrator::CanSkipEndOfStepRhs(double t, N_Vector x) {
  if (!problem_.restarts_after_step || !problem_.restarts_after_step(t)) return false;
  const int m = problem_.num_roots;
  if (m == 0) return true;
  // The root check after this step compares g here with g at the step's
  // start and searches inside the step only on a sign change. g at the start
  // is known when the step follows a restart whose root check evaluated g
  // once (no g_i was zero there, so ERKStep took no second look).
  if (!end_step_is_first_ || root_calls_since_restart_ != 1) return false;
  const int n = problem_.num_states;
  const double* state = N_VGetArrayPointer(x);
  end_roots_.resize(m);
  if (problem_.roots(t, state, end_roots_.data()) != 0) return false;
  end_t_ = t;
  end_x_.assign(state, state + n);
  end_roots_valid_ = true;
  for (int i = 0; i < m; ++i) {
    if (!(last_roots_[i] * end_roots_[i] > 0.0)) return false;
  }
  return true;
}

int ArkodeErkIntegrator::ErkRootTrampoline(double t, N_Vector x, double* g, void* user_data) {
  ArkodeErkIntegrator* self = Self(user_data);
  const int m = self->problem_.num_roots;
  const double* state = N_VGetArrayPointer(x);
  if (self->end_roots_valid_ && t == self->end_t_ &&
      std::memcmp(state, self->end_x_.data(), self->end_x_.size() * sizeof(double)) == 0) {
    // g is a function of (t, x) and of the discrete state, which cannot
    // change inside ERKStepEvolve.
    self->end_roots_valid_ = false;
    std::copy(self->end_roots_.begin(), self->end_roots_.end(), g);
    return 0;
  }
  const int flag = SundialsIntegratorBase::RootTrampoline(t, x, g, user_data);
  ++self->root_calls_since_restart_;
  self->last_roots_.assign(g, g + m);
  return flag;
}

}  // namespace slung::sundials::internal

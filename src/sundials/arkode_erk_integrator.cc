#include "arkode_erk_integrator.h"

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

void ArkodeErkIntegrator::BuildMemory(double t0) {
  last_accepted_x_.reset(CheckNotNull(N_VClone(x_.get()), "N_VClone"));
  N_VScale(1.0, x_.get(), last_accepted_x_.get());
  last_accepted_t_ = t0;

  arkode_.reset(CheckNotNull(
      ERKStepCreate(&SundialsIntegratorBase::RhsTrampoline, t0, x_.get(), context_.get()),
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
    Check(ERKStepRootInit(mem, problem_.num_roots, &SundialsIntegratorBase::RootTrampoline),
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
}

Statistics ArkodeErkIntegrator::ReadCounters() const {
  Statistics s;
  void* mem = arkode_.get();
  Check(ERKStepGetNumSteps(mem, &s.steps), "ERKStepGetNumSteps");
  Check(ERKStepGetNumRhsEvals(mem, &s.rhs_evaluations), "ERKStepGetNumRhsEvals");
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
  return 0;
}

}  // namespace slung::sundials::internal

#include "sundials_integrator_base.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "integrator_support.h"
#include "serial_vector_ops.h"
#include "text_format.h"

namespace slung::sundials::internal {

SundialsIntegratorBase::SundialsIntegratorBase(const Options& options, const char* class_name,
                                               FlagNameFunction flag_name)
    : options_(options), context_(MakeContext()), class_name_(class_name), flag_name_(flag_name) {}

SundialsIntegratorBase::~SundialsIntegratorBase() = default;

void SundialsIntegratorBase::Check(int flag, const char* call) const {
  CheckFlag(flag, call, flag_name_);
}

bool SundialsIntegratorBase::RestoreLastAcceptedStep(double* /*t*/) { return false; }

void SundialsIntegratorBase::Reset(const Problem& problem, double t0, const double* x0) {
  ValidateProblem(problem);
  const bool same_structure = has_memory() && problem.num_states == problem_.num_states &&
                              problem.num_roots == problem_.num_roots &&
                              HasSameStructure(problem);
  if (!same_structure && has_memory()) {
    // Banked while problem_ is still the one the memory was built for: its
    // roots and projection decide which counters the memory can report.
    accumulated_ = Sum(Sum(accumulated_, Counters()), LazilyResetCounters());
    ++reinitializations_;
    FreeMemory();
  }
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
      FreeMemory();
      throw;
    }
  }
}

void SundialsIntegratorBase::Reinitialize(double t0, const double* x0) {
  if (!has_memory()) {
    throw std::logic_error(std::string(class_name_) +
                           "::Reinitialize called before Reset; call Reset first");
  }
  Restart(t0, x0);
}

void SundialsIntegratorBase::Build(double t0, const double* x0) {
  lazy_counters_stale_ = false;
  x_.reset();

  const int n = problem_.num_states;
  x_.reset(CheckNotNull(N_VNew_Serial(n, context_.get()), "N_VNew_Serial"));
  InstallOptimizedSerialOps(x_.get());
  std::copy(x0, x0 + n, N_VGetArrayPointer(x_.get()));
  t_ = t0;
  roots_found_.assign(problem_.num_roots, 0);
  BuildMemory(t0);
}

void SundialsIntegratorBase::Restart(double t0, const double* x0) {
  // The lazily reset counters are banked now and ignored until the next
  // integrating call zeroes them; whatever the restart itself zeroes is
  // banked through the difference.
  const Statistics before = Counters();
  accumulated_ = Sum(accumulated_, LazilyResetCounters());
  lazy_counters_stale_ = true;
  std::copy(x0, x0 + problem_.num_states, N_VGetArrayPointer(x_.get()));
  RestartMemory(t0);
  accumulated_ = Sum(accumulated_, Difference(before, Counters()));
  ++reinitializations_;
  t_ = t0;
  roots_found_.assign(problem_.num_roots, 0);
}

Statistics SundialsIntegratorBase::Counters() const {
  return has_memory() ? ReadCounters() : Statistics{};
}

Statistics SundialsIntegratorBase::LazilyResetCounters() const {
  return has_memory() && !lazy_counters_stale_ ? ReadLazilyResetCounters() : Statistics{};
}

Statistics SundialsIntegratorBase::statistics() const {
  Statistics s = Sum(Sum(accumulated_, Counters()), LazilyResetCounters());
  s.reinitializations = reinitializations_;
  return s;
}

StepOutcome SundialsIntegratorBase::Advance(double t_stop, bool one_step, double* t, double* x) {
  if (!has_memory()) {
    throw std::logic_error(std::string(class_name_) +
                           "::Advance called before Reset; call Reset first");
  }
  if (!(t_stop >= t_)) {
    throw std::invalid_argument("OdeIntegrator::Advance: t_stop = " + FormatNumber(t_stop) +
                                " s is before the current time " + FormatNumber(t_) +
                                " s; pass t_stop >= the current time");
  }
  const int n = problem_.num_states;
  roots_found_.assign(problem_.num_roots, 0);
  double* state = N_VGetArrayPointer(x_.get());
  // CVODE and ARKODE refuse intervals within roundoff of the current time
  // (CV_TOO_CLOSE, ARK_TOO_CLOSE). Over such an interval the state changes by
  // |f| O(eps t), far below any tolerance, so it is held and the clock
  // restarted at t_stop.
  if (WithinRoundoff(t_, t_stop)) {
    if (t_stop != t_) Restart(t_stop, state);
    *t = t_;
    std::copy(state, state + n, x);
    return StepOutcome::kReachedStopTime;
  }

  guard_.Clear();
  // After a root return the solver's internal time is the end of the step
  // that contained the root and may lie beyond t_stop. Then t_stop is reached
  // by interpolation within that step (normal mode, no new stop time: CVODE
  // and ARKODE reject a stop time behind their internal time).
  const bool interpolate = t_stop <= ReadCurrentTime();
  if (!interpolate) SetStopTime(t_stop);
  double t_reached = t_;
  const int flag = Evolve(t_stop, one_step && !interpolate, &t_reached);
  lazy_counters_stale_ = false;
  // Before a callback's exception is rethrown, so x_ and t_ agree then too.
  if (flag < 0 && RestoreLastAcceptedStep(&t_reached)) t_ = t_reached;
  guard_.RethrowIfCaught();
  t_ = t_reached;
  *t = t_reached;
  std::copy(state, state + n, x);

  switch (Classify(flag)) {
    case EvolveReturn::kStopped:
      return t_reached == t_stop ? StepOutcome::kReachedStopTime : StepOutcome::kStepTaken;
    case EvolveReturn::kRootFound:
      ReadRootInfo(roots_found_.data());
      return StepOutcome::kRootFound;
    case EvolveReturn::kFailed:
      break;
  }
  last_error_.flag = flag;
  last_error_.flag_name = FlagName(flag_name_, flag);
  last_error_.message = guard_.last_error_message();
  last_error_.time_s = t_reached;
  return StepOutcome::kFailure;
}

int SundialsIntegratorBase::RhsTrampoline(double t, N_Vector x, N_Vector xdot, void* user_data) {
  auto* self = static_cast<SundialsIntegratorBase*>(user_data);
  return self->guard_.Invoke(
      [&] { return self->problem_.rhs(t, N_VGetArrayPointer(x), N_VGetArrayPointer(xdot)); });
}

int SundialsIntegratorBase::RootTrampoline(double t, N_Vector x, double* g, void* user_data) {
  auto* self = static_cast<SundialsIntegratorBase*>(user_data);
  return self->guard_.Invoke([&] { return self->problem_.roots(t, N_VGetArrayPointer(x), g); });
}

}  // namespace slung::sundials::internal

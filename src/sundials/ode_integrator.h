#pragma once

// The project's only view of SUNDIALS. This header includes no SUNDIALS
// header: the implementation lives in libslung_sundials.so, linked against
// SUNDIALS' static archives with -Wl,--exclude-libs,ALL so that none of
// SUNDIALS' N_V* symbols are exported. libSimTKmath.so exports an older copy
// of those symbols; without the isolation one library would call the other's
// functions in the same process.

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#define SLUNG_SUNDIALS_API __attribute__((visibility("default")))

namespace slung::sundials {

/// The integration schemes Slung offers, all from SUNDIALS 6.
enum class Method {
  kCvodeBdf,    ///< CVODE, BDF orders 1-5, Newton with dense direct linear solver; supports projection.
  kCvodeAdams,  ///< CVODE, Adams-Moulton orders 1-12, fixed-point iteration (non-stiff); no projection hook.
  kArkodeErk,   ///< ARKODE ERKStep, adaptive explicit Runge-Kutta (default table); no projection hook.
};

/// Every Method with its name (SimulatorConfig::integration_scheme), in the
/// order messages list them. The one list of the integrator names.
inline constexpr std::pair<Method, const char*> kMethodNames[] = {
    {Method::kCvodeBdf, "cvode_bdf"},
    {Method::kCvodeAdams, "cvode_adams"},
    {Method::kArkodeErk, "arkode_erk"},
};

/// Parses a kMethodNames name; throws std::invalid_argument otherwise.
SLUNG_SUNDIALS_API Method ParseMethod(const std::string& name);
SLUNG_SUNDIALS_API std::string MethodName(Method method);

struct Options {
  Method method = Method::kCvodeBdf;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  double max_step_size_s = 0.0;  ///< 0 = unlimited.
  /// false: fixed steps of max_step_size_s (ERK only; CVODE ignores it).
  bool use_error_control = true;
  long max_num_steps = 500000;   ///< per call of Advance.
};

/// ẋ = f(t, x). Returns 0 on success, > 0 for a recoverable failure (the
/// integrator retries with a smaller step), < 0 for an unrecoverable one.
using RhsFunction = std::function<int(double t, const double* x, double* xdot)>;
/// g_i(t, x), i < num_roots.
using RootFunction = std::function<int(double t, const double* x, double* g)>;
/// Projects x (in place) onto the constraint manifold; when `error` is non-null
/// it is the local error estimate, projected in place too. Returns 0 on success.
using ProjectionFunction = std::function<int(double t, double* x, double* error)>;

struct Problem {
  int num_states = 0;
  RhsFunction rhs;
  int num_roots = 0;
  RootFunction roots;
  /// Optional. Used inside CVODE BDF (CVodeSetProjFn); for the other methods
  /// the Simulator projects at step or event boundaries itself.
  ProjectionFunction projection;
  /// Optional, used by ARKODE ERK. Returns true when the caller restarts the
  /// integrator (Reset or Reinitialize) after an accepted step that ends at
  /// time t, before it advances again. ERK evaluates f at the end of every step
  /// only to start the next step and for the dense output of that step; after
  /// such a step it then skips that evaluation, unless a root function changes
  /// sign in the step (the root search interpolates with it). The results are
  /// bitwise those with the evaluation. Advancing without the promised restart
  /// throws std::logic_error.
  std::function<bool(double t)> restarts_after_step;
};

struct Statistics {
  long steps = 0;
  long rhs_evaluations = 0;  ///< evaluations of f made (skipped ones not counted).
  /// ERK end-of-step evaluations skipped (Problem::restarts_after_step).
  long rhs_evaluations_skipped = 0;
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_convergence_failures = 0;
  long root_evaluations = 0;
  long projections = 0;
  long reinitializations = 0;
};

enum class StepOutcome {
  kReachedStopTime,  ///< t == t_stop exactly.
  kRootFound,        ///< stopped at a root; see roots_found().
  kStepTaken,        ///< one-step mode: one internal step taken (t < t_stop).
  kFailure,          ///< see last_error().
};

struct ErrorInfo {
  int flag = 0;
  std::string flag_name;  ///< e.g. "CV_TOO_MUCH_WORK" (from *GetReturnFlagName).
  std::string message;    ///< SUNDIALS' own error message when it gave one.
  double time_s = 0.0;
};

/// RAII owner of one SUNDIALS integrator, its context, vectors, matrix and
/// linear solver. Not copyable.
class SLUNG_SUNDIALS_API OdeIntegrator {
 public:
  static std::unique_ptr<OdeIntegrator> Create(const Options& options);
  virtual ~OdeIntegrator() = default;

  /// (Re)starts integration at (t0, x0): used at the start and after every
  /// discrete update or witness handler, since x or f may jump there.
  virtual void Reset(const Problem& problem, double t0, const double* x0) = 0;
  /// Restarts at (t0, x0) with the same problem (cheaper than Reset).
  virtual void Reinitialize(double t0, const double* x0) = 0;
  /// Integrates towards t_stop without stepping past it. In one-step mode it
  /// returns after one internal step. On return *t and x hold the reached state.
  /// An exception thrown by a Problem callback is rethrown from here (it never
  /// crosses SUNDIALS' C frames). After kFailure or an exception, call Reset
  /// or Reinitialize before advancing again. Throws std::invalid_argument if
  /// t_stop is before the current time.
  virtual StepOutcome Advance(double t_stop, bool one_step, double* t, double* x) = 0;
  /// After kRootFound: for each root, +1 rising, -1 falling, 0 not found.
  virtual std::vector<int> roots_found() const = 0;
  virtual const ErrorInfo& last_error() const = 0;
  /// Totals since Create, summed over every Reset and Reinitialize (whose
  /// number is `reinitializations`); not reset by them.
  virtual Statistics statistics() const = 0;
  virtual bool supports_projection() const = 0;
  virtual Method method() const = 0;
};

}  // namespace slung::sundials

#pragma once

#include <memory>

#include "ode_integrator.h"
#include "sundials_handles.h"
#include "sundials_integrator_base.h"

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
class CvodeIntegrator final : public SundialsIntegratorBase {
 public:
  /// `options.method` must be kCvodeBdf or kCvodeAdams.
  explicit CvodeIntegrator(const Options& options);
  ~CvodeIntegrator() override;

  bool supports_projection() const override { return options_.method == Method::kCvodeBdf; }

 private:
  struct CvodeMemoryDeleter {
    void operator()(void* memory) const;
  };
  using CvodeMemoryPtr = std::unique_ptr<void, CvodeMemoryDeleter>;

  bool uses_projection() const;

  bool has_memory() const override { return cvode_ != nullptr; }
  // Whether a projection is installed is part of the structure.
  bool HasSameStructure(const Problem& problem) const override;
  void FreeMemory() override;
  void BuildMemory(double t0) override;
  // CVodeReInit.
  void RestartMemory(double t0) override;
  // Integrator counters, which CVodeReInit zeroes at once.
  Statistics ReadCounters() const override;
  // BDF counters CVODE resets only at the first CVode call after a restart:
  // Jacobian evaluations, their rhs calls and projections.
  Statistics ReadLazilyResetCounters() const override;
  double ReadCurrentTime() const override;
  void SetStopTime(double t_stop) override;
  int Evolve(double t_stop, bool one_step, double* t_reached) override;
  EvolveReturn Classify(int flag) const override;
  void ReadRootInfo(int* roots_found) const override;

  static int ProjectionTrampoline(double t, N_Vector x, N_Vector correction, double epsilon,
                                  N_Vector error, void* user_data);

  // Declaration order = reverse destruction order: CVODE memory is freed
  // before the solvers, matrix and vectors it refers to (those of the base,
  // x_ and the context, last).
  VectorPtr projected_;  // Scratch for the projection trampoline.
  MatrixPtr jacobian_;
  LinearSolverPtr linear_solver_;
  NonlinearSolverPtr nonlinear_solver_;
  CvodeMemoryPtr cvode_;
};

}  // namespace slung::sundials::internal

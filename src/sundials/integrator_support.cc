#include "integrator_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace slung::sundials::internal {

void ValidateProblem(const Problem& problem) {
  if (problem.num_states <= 0) {
    throw std::invalid_argument("Problem.num_states = " + std::to_string(problem.num_states) +
                                " must be positive; give the length of the state vector");
  }
  if (!problem.rhs) {
    throw std::invalid_argument("Problem.rhs is empty; set the right-hand side function");
  }
  if (problem.num_roots < 0) {
    throw std::invalid_argument("Problem.num_roots = " + std::to_string(problem.num_roots) +
                                " must be >= 0");
  }
  if (problem.num_roots > 0 && !problem.roots) {
    throw std::invalid_argument("Problem.num_roots = " + std::to_string(problem.num_roots) +
                                " but Problem.roots is empty; set the root function or use 0 roots");
  }
}

Statistics Sum(const Statistics& a, const Statistics& b) {
  Statistics s;
  s.steps = a.steps + b.steps;
  s.rhs_evaluations = a.rhs_evaluations + b.rhs_evaluations;
  s.rhs_evaluations_skipped = a.rhs_evaluations_skipped + b.rhs_evaluations_skipped;
  s.jacobian_evaluations = a.jacobian_evaluations + b.jacobian_evaluations;
  s.error_test_failures = a.error_test_failures + b.error_test_failures;
  s.nonlinear_convergence_failures =
      a.nonlinear_convergence_failures + b.nonlinear_convergence_failures;
  s.root_evaluations = a.root_evaluations + b.root_evaluations;
  s.projections = a.projections + b.projections;
  s.reinitializations = a.reinitializations + b.reinitializations;
  return s;
}

Statistics Difference(const Statistics& a, const Statistics& b) {
  Statistics s;
  s.steps = a.steps - b.steps;
  s.rhs_evaluations = a.rhs_evaluations - b.rhs_evaluations;
  s.rhs_evaluations_skipped = a.rhs_evaluations_skipped - b.rhs_evaluations_skipped;
  s.jacobian_evaluations = a.jacobian_evaluations - b.jacobian_evaluations;
  s.error_test_failures = a.error_test_failures - b.error_test_failures;
  s.nonlinear_convergence_failures =
      a.nonlinear_convergence_failures - b.nonlinear_convergence_failures;
  s.root_evaluations = a.root_evaluations - b.root_evaluations;
  s.projections = a.projections - b.projections;
  s.reinitializations = a.reinitializations - b.reinitializations;
  return s;
}

bool WithinRoundoff(double t, double t_stop) {
  // Twice SUNDIALS' own threshold, so the integrator is never asked to start
  // on an interval it would reject.
  return std::abs(t_stop - t) <=
         4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t), std::abs(t_stop));
}

}  // namespace slung::sundials::internal

#pragma once

// Internal helpers shared by the CVODE and ARKODE integrators.

#include "ode_integrator.h"

namespace slung::sundials::internal {

/// Throws std::invalid_argument naming the bad Problem field.
void ValidateProblem(const Problem& problem);

/// Field-wise a + b.
Statistics Sum(const Statistics& a, const Statistics& b);

/// Field-wise a − b.
Statistics Difference(const Statistics& a, const Statistics& b);

/// True when CVODE/ARKODE would reject [t, t_stop] as too short to start
/// integrating (their *_TOO_CLOSE test is |Δt| < 2 eps max(|t|, |t_stop|)).
bool WithinRoundoff(double t, double t_stop);

}  // namespace slung::sundials::internal

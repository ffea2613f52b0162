// Tests of the SUNDIALS wrapper (src/sundials/ode_integrator.h) on problems
// with known solutions, for each of CVODE BDF, CVODE Adams and ARKODE ERK.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ode_integrator.h"

namespace slung::sundials {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Harmonic oscillator ẋ = v, v̇ = −x; x(0) = 1, v(0) = 0 → x = cos t, v = −sin t.
Problem Oscillator() {
  Problem problem;
  problem.num_states = 2;
  problem.rhs = [](double, const double* x, double* xdot) {
    xdot[0] = x[1];
    xdot[1] = -x[0];
    return 0;
  };
  return problem;
}

Options MakeOptions(Method method, double tolerance) {
  Options options;
  options.method = method;
  options.relative_tolerance = tolerance;
  options.absolute_tolerance = tolerance;
  return options;
}

// Max-norm error against (cos t, −sin t) after integrating to t_final_s.
double OscillatorError(const Options& options, double t_final_s) {
  auto integrator = OdeIntegrator::Create(options);
  const std::array<double, 2> x0{1.0, 0.0};
  integrator->Reset(Oscillator(), 0.0, x0.data());
  std::array<double, 2> x{};
  double t = 0.0;
  const StepOutcome outcome = integrator->Advance(t_final_s, false, &t, x.data());
  EXPECT_EQ(outcome, StepOutcome::kReachedStopTime);
  EXPECT_EQ(t, t_final_s);
  return std::max(std::abs(x[0] - std::cos(t_final_s)), std::abs(x[1] + std::sin(t_final_s)));
}

// Formats a measured value for RecordProperty (shown in the XML report).
std::string Sci(double value) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(3) << value;
  return out.str();
}

class OdeIntegratorTest : public ::testing::TestWithParam<Method> {};

// The global error at t = 10 s is bounded by a multiple of the tolerance and
// falls as the tolerance is tightened 1e-4 → 1e-6 → 1e-8.
TEST_P(OdeIntegratorTest, ErrorScalesWithTolerance) {
  const std::array<double, 3> tolerances{1e-4, 1e-6, 1e-8};
  std::array<double, 3> errors{};
  for (size_t i = 0; i < tolerances.size(); ++i) {
    errors[i] = OscillatorError(MakeOptions(GetParam(), tolerances[i]), 10.0);
    RecordProperty("error_tol_" + std::to_string(i), Sci(errors[i]));
    EXPECT_LT(errors[i], 300.0 * tolerances[i]) << "tolerance " << tolerances[i];
  }
  EXPECT_LT(errors[1], errors[0] / 10.0);
  EXPECT_LT(errors[2], errors[1] / 10.0);
}

// The forced linear ODE ẋ = −x + sin t, x(0) = 1 matches
// x(t) = (sin t − cos t)/2 + 1.5 e^{−t} at t = 10 s.
TEST_P(OdeIntegratorTest, ForcedLinearOdeMatchesAnalyticSolution) {
  Problem problem;
  problem.num_states = 1;
  problem.rhs = [](double t, const double* x, double* xdot) {
    xdot[0] = -x[0] + std::sin(t);
    return 0;
  };
  auto integrator = OdeIntegrator::Create(MakeOptions(GetParam(), 1e-9));
  const double x0 = 1.0;
  integrator->Reset(problem, 0.0, &x0);
  double x = 0.0;
  double t = 0.0;
  ASSERT_EQ(integrator->Advance(10.0, false, &t, &x), StepOutcome::kReachedStopTime);
  const double exact = 0.5 * (std::sin(10.0) - std::cos(10.0)) + 1.5 * std::exp(-10.0);
  EXPECT_NEAR(x, exact, 1e-7);
}

// In one-step mode every step ends at or before t_stop, the last lands on it
// exactly, and the right-hand side is never evaluated beyond it.
TEST_P(OdeIntegratorTest, NeverPassesStopTime) {
  const double t_stop = 1.2345678;
  double max_rhs_time = -1.0;
  Problem problem = Oscillator();
  problem.rhs = [&max_rhs_time](double t, const double* x, double* xdot) {
    max_rhs_time = std::max(max_rhs_time, t);
    xdot[0] = x[1];
    xdot[1] = -x[0];
    return 0;
  };
  auto integrator = OdeIntegrator::Create(MakeOptions(GetParam(), 1e-8));
  const std::array<double, 2> x0{1.0, 0.0};
  integrator->Reset(problem, 0.0, x0.data());
  std::array<double, 2> x{};
  double t = 0.0;
  double previous_t = 0.0;
  int steps = 0;
  StepOutcome outcome = StepOutcome::kStepTaken;
  while (outcome == StepOutcome::kStepTaken) {
    outcome = integrator->Advance(t_stop, true, &t, x.data());
    ASSERT_LE(t, t_stop);
    ASSERT_GT(t, previous_t);
    previous_t = t;
    ASSERT_LT(++steps, 10000);
  }
  EXPECT_EQ(outcome, StepOutcome::kReachedStopTime);
  EXPECT_EQ(t, t_stop);
  EXPECT_GT(steps, 5);
  EXPECT_LE(max_rhs_time, t_stop);
  EXPECT_NEAR(x[0], std::cos(t_stop), 1e-6);
  // A second interval continues from t_stop and again lands on its end.
  ASSERT_EQ(integrator->Advance(2.5, false, &t, x.data()), StepOutcome::kReachedStopTime);
  EXPECT_EQ(t, 2.5);
  EXPECT_LE(max_rhs_time, 2.5);
  // Advancing to the current time is a no-op that reports the stop time.
  EXPECT_EQ(integrator->Advance(2.5, false, &t, x.data()), StepOutcome::kReachedStopTime);
  EXPECT_EQ(t, 2.5);
  EXPECT_THAT([&] { integrator->Advance(2.0, false, &t, x.data()); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("t_stop = 2 s is before the current time 2.5 s")));
}

// The root of g = x = cos t at π/2 is found to 1e-8 s as falling, and the
// next one at 3π/2 as rising.
TEST_P(OdeIntegratorTest, FindsRootsWithDirection) {
  Problem problem = Oscillator();
  problem.num_roots = 1;
  problem.roots = [](double, const double* x, double* g) {
    g[0] = x[0];
    return 0;
  };
  Options options = MakeOptions(GetParam(), 1e-11);
  options.absolute_tolerance = 1e-13;
  auto integrator = OdeIntegrator::Create(options);
  const std::array<double, 2> x0{1.0, 0.0};
  integrator->Reset(problem, 0.0, x0.data());
  std::array<double, 2> x{};
  double t = 0.0;
  ASSERT_EQ(integrator->Advance(10.0, false, &t, x.data()), StepOutcome::kRootFound);
  EXPECT_NEAR(t, kPi / 2.0, 1e-8);
  EXPECT_EQ(integrator->roots_found(), std::vector<int>{-1});
  ASSERT_EQ(integrator->Advance(10.0, false, &t, x.data()), StepOutcome::kRootFound);
  EXPECT_NEAR(t, 1.5 * kPi, 1e-8);
  EXPECT_EQ(integrator->roots_found(), std::vector<int>{+1});
  EXPECT_GT(integrator->statistics().root_evaluations, 0);
}

// After a root, a stop time inside the integrator's last internal step (the
// root lies before the step's end) is reached exactly, in both modes.
TEST_P(OdeIntegratorTest, StopTimeJustAfterRootIsReached) {
  Problem problem = Oscillator();
  problem.num_roots = 1;
  problem.roots = [](double, const double* x, double* g) {
    g[0] = x[0];
    return 0;
  };
  auto integrator = OdeIntegrator::Create(MakeOptions(GetParam(), 1e-8));
  const std::array<double, 2> x0{1.0, 0.0};
  std::array<double, 2> x{};
  double t = 0.0;
  for (bool one_step : {false, true}) {
    integrator->Reset(problem, 0.0, x0.data());
    ASSERT_EQ(integrator->Advance(10.0, false, &t, x.data()), StepOutcome::kRootFound);
    const double t_root = t;
    const double t_stop = t_root + 1e-6;
    ASSERT_EQ(integrator->Advance(t_stop, one_step, &t, x.data()), StepOutcome::kReachedStopTime);
    EXPECT_EQ(t, t_stop);
    EXPECT_NEAR(x[0], std::cos(t_stop), 1e-6);
    ASSERT_EQ(integrator->Advance(t_stop + 1e-6, one_step, &t, x.data()),
              StepOutcome::kReachedStopTime);
    EXPECT_EQ(t, t_stop + 1e-6);
    ASSERT_EQ(integrator->Advance(3.0, false, &t, x.data()), StepOutcome::kReachedStopTime);
    EXPECT_NEAR(x[0], std::cos(3.0), 1e-6);
  }
}

// Too small a step budget is reported as *_TOO_MUCH_WORK with SUNDIALS'
// message and the time reached.
TEST_P(OdeIntegratorTest, ReportsFailureWithFlagNameAndTime) {
  Options options = MakeOptions(GetParam(), 1e-10);
  options.max_num_steps = 5;
  auto integrator = OdeIntegrator::Create(options);
  const std::array<double, 2> x0{1.0, 0.0};
  integrator->Reset(Oscillator(), 0.0, x0.data());
  std::array<double, 2> x{};
  double t = 0.0;
  ASSERT_EQ(integrator->Advance(10.0, false, &t, x.data()), StepOutcome::kFailure);
  const ErrorInfo& error = integrator->last_error();
  const std::string expected = GetParam() == Method::kArkodeErk ? "ARK_TOO_MUCH_WORK" : "CV_TOO_MUCH_WORK";
  EXPECT_EQ(error.flag, -1);
  EXPECT_EQ(error.flag_name, expected);
  EXPECT_NE(error.message.find("mxstep"), std::string::npos) << error.message;
  EXPECT_EQ(error.time_s, t);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 10.0);
  // The reported state is the solution at the reported time.
  EXPECT_NEAR(x[0], std::cos(t), 1e-8);
}

// A right-hand side that fails for good at t > 0.5 s is reported as a
// failure, with a state that is the solution at the reported time (not a
// trial or stage value).
TEST_P(OdeIntegratorTest, RhsFailureReportsLastGoodState) {
  Problem problem = Oscillator();
  problem.rhs = [](double t, const double* x, double* xdot) {
    if (t > 0.5) return -1;
    xdot[0] = x[1];
    xdot[1] = -x[0];
    return 0;
  };
  Options options = MakeOptions(GetParam(), 1e-9);
  // CVODE Adams (fixed-point iteration) retries failed rhs calls with ever
  // smaller steps; bound the work it spends before giving up.
  options.max_num_steps = 5000;
  auto integrator = OdeIntegrator::Create(options);
  const std::array<double, 2> x0{1.0, 0.0};
  integrator->Reset(problem, 0.0, x0.data());
  std::array<double, 2> x{};
  double t = 0.0;
  ASSERT_EQ(integrator->Advance(1.0, false, &t, x.data()), StepOutcome::kFailure);
  const ErrorInfo& error = integrator->last_error();
  RecordProperty("flag_name", error.flag_name);
  if (GetParam() == Method::kArkodeErk) {
    EXPECT_EQ(error.flag_name, "ARK_RHSFUNC_FAIL");
  } else if (GetParam() == Method::kCvodeBdf) {
    EXPECT_EQ(error.flag_name, "CV_RHSFUNC_FAIL");
  }
  EXPECT_LT(error.flag, 0);
  EXPECT_FALSE(error.flag_name.empty());
  EXPECT_FALSE(error.message.empty());
  EXPECT_EQ(error.time_s, t);
  EXPECT_GT(t, 0.3);
  EXPECT_LE(t, 0.5);
  EXPECT_NEAR(x[0], std::cos(t), 1e-7);
  EXPECT_NEAR(x[1], -std::sin(t), 1e-7);
}

// An exception thrown by the right-hand side leaves Advance unchanged and the
// integrator usable after Reset.
// Statistics stay exact across Resets that change the number of roots and
// whether a projection is installed (counters are banked before the switch).
TEST_P(OdeIntegratorTest, StatisticsExactAcrossResetsThatChangeStructure) {
  long rhs_calls = 0, root_calls = 0;
  auto make = [&](int roots, bool projection) {
    Problem p;
    p.num_states = 2;
    p.rhs = [&](double, const double* x, double* xd) {
      ++rhs_calls;
      xd[0] = x[1];
      xd[1] = -x[0];
      return 0;
    };
    p.num_roots = roots;
    if (roots > 0) {
      p.roots = [&](double, const double* x, double* g) {
        ++root_calls;
        g[0] = x[0] + 2.0;  // never zero: only the evaluations are counted
        return 0;
      };
    }
    if (projection) p.projection = [](double, double*, double*) { return 0; };
    return p;
  };
  Options options;
  options.method = GetParam();
  auto integrator = OdeIntegrator::Create(options);
  const double x0[2] = {1.0, 0.0};
  double x[2], t = 0.0;
  long resets = 0;
  for (const auto& [roots, projection] :
       {std::pair{1, true}, {0, false}, {0, true}, {1, false}, {1, true}}) {
    integrator->Reset(make(roots, projection), 0.0, x0);
    ASSERT_EQ(integrator->Advance(2.0, false, &t, x), StepOutcome::kReachedStopTime);
    const Statistics s = integrator->statistics();
    EXPECT_EQ(s.rhs_evaluations, rhs_calls) << "after reset " << resets;
    EXPECT_EQ(s.root_evaluations, root_calls) << "after reset " << resets;
    EXPECT_EQ(s.reinitializations, resets) << "after reset " << resets;
    ++resets;
  }
}

TEST_P(OdeIntegratorTest, RhsExceptionPropagatesThroughAdvance) {
  Problem problem = Oscillator();
  problem.rhs = [](double t, const double* x, double* xdot) {
    if (t > 0.5) throw std::domain_error("rhs refuses t > 0.5");
    xdot[0] = x[1];
    xdot[1] = -x[0];
    return 0;
  };
  auto integrator = OdeIntegrator::Create(MakeOptions(GetParam(), 1e-8));
  const std::array<double, 2> x0{1.0, 0.0};
  integrator->Reset(problem, 0.0, x0.data());
  std::array<double, 2> x{};
  double t = 0.0;
  try {
    integrator->Advance(1.0, false, &t, x.data());
    FAIL() << "Advance did not throw";
  } catch (const std::domain_error& e) {
    EXPECT_STREQ(e.what(), "rhs refuses t > 0.5");
  }
  integrator->Reset(Oscillator(), 0.0, x0.data());
  ASSERT_EQ(integrator->Advance(1.0, false, &t, x.data()), StepOutcome::kReachedStopTime);
  EXPECT_NEAR(x[0], std::cos(1.0), 1e-6);
}

// The statistics count every rhs call, root-function call and step exactly, accumulated
// over Reinitialize and Reset (whose restarts are counted too).
TEST_P(OdeIntegratorTest, StatisticsCountWorkAcrossRestarts) {
  long rhs_calls = 0;
  long root_calls = 0;
  Problem problem = Oscillator();
  problem.rhs = [&rhs_calls](double, const double* x, double* xdot) {
    ++rhs_calls;
    xdot[0] = x[1];
    xdot[1] = -x[0];
    return 0;
  };
  problem.num_roots = 1;
  problem.roots = [&root_calls](double, const double* x, double* g) {
    ++root_calls;
    g[0] = x[0] + 2.0;  // Never zero: only the evaluations are counted.
    return 0;
  };
  auto integrator = OdeIntegrator::Create(MakeOptions(GetParam(), 1e-8));
  const std::array<double, 2> x0{1.0, 0.0};
  std::array<double, 2> x{};
  double t = 0.0;
  long advances = 0;
  // One-step mode: each Advance is one internal step.
  auto run_to = [&](double t_stop) {
    StepOutcome outcome = StepOutcome::kStepTaken;
    while (outcome == StepOutcome::kStepTaken) {
      outcome = integrator->Advance(t_stop, true, &t, x.data());
      ++advances;
    }
    EXPECT_EQ(outcome, StepOutcome::kReachedStopTime);
  };
  integrator->Reset(problem, 0.0, x0.data());
  run_to(5.0);
  const Statistics first = integrator->statistics();
  EXPECT_EQ(first.steps, advances);
  EXPECT_EQ(first.rhs_evaluations, rhs_calls);
  EXPECT_EQ(first.root_evaluations, root_calls);
  EXPECT_EQ(first.reinitializations, 0);
  if (GetParam() == Method::kCvodeBdf) {
    EXPECT_GT(first.jacobian_evaluations, 0);
  }

  integrator->Reinitialize(0.0, x0.data());
  EXPECT_EQ(integrator->statistics().rhs_evaluations, rhs_calls);
  run_to(5.0);
  EXPECT_NEAR(x[0], std::cos(5.0), 1e-6);
  const Statistics second = integrator->statistics();
  EXPECT_EQ(second.steps, advances);
  EXPECT_EQ(second.rhs_evaluations, rhs_calls);
  EXPECT_EQ(second.root_evaluations, root_calls);
  EXPECT_GE(second.jacobian_evaluations, first.jacobian_evaluations);
  EXPECT_EQ(second.reinitializations, 1);
  if (GetParam() != Method::kArkodeErk) {
    // CVODE restarts from scratch, so the second run repeats the first.
    EXPECT_EQ(second.steps, 2 * first.steps);
    EXPECT_EQ(second.jacobian_evaluations, 2 * first.jacobian_evaluations);
  }

  integrator->Reset(problem, 0.0, x0.data());
  run_to(5.0);
  EXPECT_EQ(integrator->statistics().steps, advances);
  EXPECT_EQ(integrator->statistics().rhs_evaluations, rhs_calls);
  EXPECT_EQ(integrator->statistics().root_evaluations, root_calls);
  EXPECT_EQ(integrator->statistics().reinitializations, 2);
}

// A stop time within roundoff of the current time is reached without error.
TEST_P(OdeIntegratorTest, StopTimeWithinRoundoffIsReached) {
  auto integrator = OdeIntegrator::Create(MakeOptions(GetParam(), 1e-8));
  const std::array<double, 2> x0{1.0, 0.0};
  integrator->Reset(Oscillator(), 1.0, x0.data());
  std::array<double, 2> x{};
  double t = 0.0;
  const double t_stop = std::nextafter(1.0, 2.0);
  ASSERT_EQ(integrator->Advance(t_stop, false, &t, x.data()), StepOutcome::kReachedStopTime);
  EXPECT_EQ(t, t_stop);
  EXPECT_EQ(x[0], 1.0);
  ASSERT_EQ(integrator->Advance(2.0, false, &t, x.data()), StepOutcome::kReachedStopTime);
  EXPECT_NEAR(x[0], std::cos(1.0), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, OdeIntegratorTest,
                         ::testing::Values(Method::kCvodeBdf, Method::kCvodeAdams,
                                           Method::kArkodeErk),
                         [](const ::testing::TestParamInfo<Method>& param_info) {
                           return MethodName(param_info.param);
                         });

// Planar unit pendulum in Cartesian coordinates (x, y, vx, vy), gravity
// g = 9.81 m/s² along −y, with the multiplier that keeps x² + y² = 1 to
// second order: λ = (vx² + vy² − g y) / (x² + y²), ẍ = −λ x, ÿ = −g − λ y.
// The constraints drift unless the state is projected.
Problem CartesianPendulum() {
  Problem problem;
  problem.num_states = 4;
  problem.rhs = [](double, const double* s, double* sdot) {
    constexpr double kG = 9.81;
    const double lambda = (s[2] * s[2] + s[3] * s[3] - kG * s[1]) / (s[0] * s[0] + s[1] * s[1]);
    sdot[0] = s[2];
    sdot[1] = s[3];
    sdot[2] = -lambda * s[0];
    sdot[3] = -kG - lambda * s[1];
    return 0;
  };
  return problem;
}

// Projects onto x² + y² = 1 and x vx + y vy = 0; the error estimate onto the
// tangent space of both constraints (orthogonal projection I − Jᵀ(JJᵀ)⁻¹J).
int ProjectPendulum(double, double* s, double* error) {
  if (error != nullptr) {
    const double j[2][4] = {{2 * s[0], 2 * s[1], 0, 0}, {s[2], s[3], s[0], s[1]}};
    double jjt[2][2] = {};
    double je[2] = {};
    for (int r = 0; r < 2; ++r) {
      for (int k = 0; k < 4; ++k) je[r] += j[r][k] * error[k];
      for (int c = 0; c < 2; ++c) {
        for (int k = 0; k < 4; ++k) jjt[r][c] += j[r][k] * j[c][k];
      }
    }
    const double det = jjt[0][0] * jjt[1][1] - jjt[0][1] * jjt[1][0];
    const double mu0 = (jjt[1][1] * je[0] - jjt[0][1] * je[1]) / det;
    const double mu1 = (jjt[0][0] * je[1] - jjt[1][0] * je[0]) / det;
    for (int k = 0; k < 4; ++k) error[k] -= j[0][k] * mu0 + j[1][k] * mu1;
  }
  const double r = std::hypot(s[0], s[1]);
  s[0] /= r;
  s[1] /= r;
  const double radial_speed = s[0] * s[2] + s[1] * s[3];
  s[2] -= radial_speed * s[0];
  s[3] -= radial_speed * s[1];
  return 0;
}

// Position-constraint drift |x² + y² − 1| after 20 s of pendulum swing,
// released at rest 1 rad from the downward vertical.
double PendulumDrift(bool project, long* projections) {
  Problem problem = CartesianPendulum();
  if (project) problem.projection = &ProjectPendulum;
  Options options = MakeOptions(Method::kCvodeBdf, 1e-6);
  options.absolute_tolerance = 1e-8;
  auto integrator = OdeIntegrator::Create(options);
  EXPECT_TRUE(integrator->supports_projection());
  const double angle = 1.0;  // From the downward vertical, released at rest.
  const std::array<double, 4> s0{std::sin(angle), -std::cos(angle), 0.0, 0.0};
  integrator->Reset(problem, 0.0, s0.data());
  std::array<double, 4> s{};
  double t = 0.0;
  // Two 10 s legs with a restart between them: the projection hook must
  // survive CVodeReInit.
  EXPECT_EQ(integrator->Advance(10.0, false, &t, s.data()), StepOutcome::kReachedStopTime);
  const long first_leg_projections = integrator->statistics().projections;
  integrator->Reinitialize(t, s.data());
  EXPECT_EQ(integrator->Advance(20.0, false, &t, s.data()), StepOutcome::kReachedStopTime);
  *projections = integrator->statistics().projections;
  if (project) EXPECT_GT(*projections, first_leg_projections + 50);
  return std::abs(s[0] * s[0] + s[1] * s[1] - 1.0);
}

// CVODE BDF with the projection hook keeps the pendulum on its constraint to
// 1e-9 over 20 s, while the unprojected run drifts far more.
TEST(CvodeBdfProjectionTest, ProjectionRemovesConstraintDrift) {
  long projections = 0;
  const double drift_projected = PendulumDrift(true, &projections);
  EXPECT_GT(projections, 100);
  long no_projections = 0;
  const double drift_free = PendulumDrift(false, &no_projections);
  EXPECT_EQ(no_projections, 0);
  RecordProperty("drift_projected", Sci(drift_projected));
  RecordProperty("drift_free", Sci(drift_free));
  EXPECT_LT(drift_projected, 1e-9);
  EXPECT_GT(drift_free, 1e3 * drift_projected);
  EXPECT_GT(drift_free, 1e-7);
}

// Only CVODE BDF offers the projection hook.
TEST(OdeIntegratorProjectionSupportTest, OnlyBdfSupportsProjection) {
  EXPECT_TRUE(OdeIntegrator::Create(MakeOptions(Method::kCvodeBdf, 1e-6))->supports_projection());
  EXPECT_FALSE(OdeIntegrator::Create(MakeOptions(Method::kCvodeAdams, 1e-6))->supports_projection());
  EXPECT_FALSE(OdeIntegrator::Create(MakeOptions(Method::kArkodeErk, 1e-6))->supports_projection());
}

// Fixed-step ERK (4th order): halving h cuts the global error at t = 10 s by
// more than 8x, and takes exactly t/h steps.
TEST(ArkodeErkFixedStepTest, GlobalErrorConvergesAtFourthOrder) {
  auto run = [](double h, long* steps) {
    Options options;
    options.method = Method::kArkodeErk;
    options.use_error_control = false;
    options.max_step_size_s = h;
    auto integrator = OdeIntegrator::Create(options);
    const std::array<double, 2> x0{1.0, 0.0};
    integrator->Reset(Oscillator(), 0.0, x0.data());
    std::array<double, 2> x{};
    double t = 0.0;
    EXPECT_EQ(integrator->Advance(10.0, false, &t, x.data()), StepOutcome::kReachedStopTime);
    EXPECT_EQ(t, 10.0);
    *steps = integrator->statistics().steps;
    return std::max(std::abs(x[0] - std::cos(10.0)), std::abs(x[1] + std::sin(10.0)));
  };
  long steps_coarse = 0;
  long steps_fine = 0;
  const double error_coarse = run(0.1, &steps_coarse);
  const double error_fine = run(0.05, &steps_fine);
  RecordProperty("error_h_0.1", Sci(error_coarse));
  RecordProperty("error_h_0.05", Sci(error_fine));
  EXPECT_NEAR(static_cast<double>(steps_coarse), 100.0, 1.0);
  EXPECT_NEAR(static_cast<double>(steps_fine), 200.0, 1.0);
  EXPECT_GT(error_coarse, 1e-9);  // Far above roundoff, so the ratio measures truncation.
  EXPECT_GT(error_coarse / error_fine, 8.0);
}

// Method names round-trip and unknown names are rejected.
TEST(MethodNameTest, ParseRoundTripsAndRejectsUnknown) {
  for (Method m : {Method::kCvodeBdf, Method::kCvodeAdams, Method::kArkodeErk}) {
    EXPECT_EQ(ParseMethod(MethodName(m)), m);
  }
  EXPECT_THAT([] { ParseMethod("rk45"); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("integrator method \"rk45\" is unknown; use cvode_bdf")));
}

// Invalid options and problems are rejected with std::invalid_argument.
TEST(OdeIntegratorValidationTest, RejectsBadOptionsAndProblems) {
  Options negative_tolerance;
  negative_tolerance.relative_tolerance = -1.0;
  EXPECT_THAT([&] { OdeIntegrator::Create(negative_tolerance); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("Options.relative_tolerance = -1 must be >= 0")));
  Options fixed_without_step;
  fixed_without_step.method = Method::kArkodeErk;
  fixed_without_step.use_error_control = false;
  EXPECT_THAT([&] { OdeIntegrator::Create(fixed_without_step); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("needs the fixed step in Options.max_step_size_s")));
  Options no_steps;
  no_steps.max_num_steps = 0;
  EXPECT_THAT([&] { OdeIntegrator::Create(no_steps); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("Options.max_num_steps = 0 must be positive")));

  auto integrator = OdeIntegrator::Create(Options{});
  const double x0 = 0.0;
  Problem empty;
  empty.num_states = 1;
  EXPECT_THAT([&] { integrator->Reset(empty, 0.0, &x0); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("Problem.rhs is empty")));
  Problem missing_roots = Oscillator();
  missing_roots.num_roots = 1;
  EXPECT_THAT([&] { integrator->Reset(missing_roots, 0.0, &x0); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("Problem.num_roots = 1 but Problem.roots is empty")));
  double t = 0.0;
  double x = 0.0;
  EXPECT_THAT([&] { integrator->Advance(1.0, false, &t, &x); },
              ::testing::ThrowsMessage<std::logic_error>(::testing::HasSubstr("::Advance called before Reset; call Reset first")));
}

}  // namespace
}  // namespace slung::sundials

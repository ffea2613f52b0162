// SimulatorConfig::max_step_size is an upper bound: inf is no cap, 0 and
// negatives are refused naming the key, the value and the fix, and the fixed
// step (use_error_control = false) must be finite.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "leaf_system.h"
#include "simulator.h"

namespace slung {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ẋ = −x, x(0) = 1 (dimensionless).
class Decay final : public LeafSystem {
 public:
  Decay() : LeafSystem("decay") { DeclareContinuousState(Eigen::VectorXd::Ones(1)); }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    *xdot = -context.get_continuous_state();
  }
};

std::string ConstructionError(const SimulatorConfig& config) {
  Decay decay;
  try {
    Simulator simulator(decay, config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

// Over 5 s a 10 ms cap forces at least 500 steps; with inf the adaptive step
// grows past it (fewer steps: about 340 for arkode_erk, far fewer for the
// multistep methods) and x(5) stays within the tolerance of e^-5.
TEST(SimulatorOptionsTest, InfiniteMaxStepSizeIsNoCap) {
  for (const char* scheme : {"cvode_bdf", "cvode_adams", "arkode_erk"}) {
    long steps[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
      Decay decay;
      SimulatorConfig config;
      config.integration_scheme = scheme;
      config.max_step_size = i == 0 ? 1e-2 : kInf;
      Simulator simulator(decay, config);
      ASSERT_TRUE(simulator.AdvanceTo(5.0).succeeded()) << scheme;
      EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], std::exp(-5.0), 1e-6) << scheme;
      steps[i] = simulator.statistics().steps;
    }
    EXPECT_GE(steps[0], 500) << scheme;
    EXPECT_LT(steps[1], steps[0]) << scheme;
  }
}

TEST(SimulatorOptionsTest, ZeroOrNegativeMaxStepSizeIsRefusedNamingTheFix) {
  SimulatorConfig config;
  config.max_step_size = 0.0;
  EXPECT_EQ(ConstructionError(config), "simulator.max_step_size = 0 s; it must be > 0; use inf for no cap");
  config.max_step_size = -1e-3;
  EXPECT_EQ(ConstructionError(config), "simulator.max_step_size = -0.001 s; it must be > 0; use inf for no cap");
  config.max_step_size = std::nan("");
  EXPECT_EQ(ConstructionError(config), "simulator.max_step_size = nan s; it must be > 0; use inf for no cap");
}

TEST(SimulatorOptionsTest, FixedStepNeedsAFiniteMaxStepSize) {
  SimulatorConfig config;
  config.integration_scheme = "arkode_erk";
  config.use_error_control = false;
  config.max_step_size = kInf;
  EXPECT_EQ(ConstructionError(config),
            "simulator.use_error_control = false needs a finite simulator.max_step_size (the fixed step), "
            "not inf; give the step, e.g. 0.002");
  config.max_step_size = 2e-3;
  EXPECT_EQ(ConstructionError(config), "(accepted)");
}

}  // namespace
}  // namespace slung

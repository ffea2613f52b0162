// controller.switch_guard in closed loop on the Kane plant: two configs that
// the paper's controller loses at the P3 switch (docs/switch-robustness.md)
// are carried through it by the "blend" guard; bad guard parameters are refused.

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "hdf5_test_util.h"

namespace slung::experiments {
namespace {

using slung::testing::RunCommand;
using slung::testing::TempDir;

// Sample 3 of data/campaigns/sec5-robustness.toml (the draws of its runs/00003.toml).
constexpr const char* kRobustnessSample3 = R"(plant = "kane"
seed = 1625825742
[controller_model]
payload_mass_kg = 1.3
[payload]
mass_kg = 1.0883574230013655
inertia_kgm2 = [ 0.5636412795385726, 0.5636412795385726, 0.5636412795385726 ]
[disturbance]
gust_force_N = [ -0.5099895461983995, 0.39122461174605677, 0.0 ]
payload_force_N = [ -0.03402880540467561, -0.06870174112387324, -0.10096844983008632 ]
payload_torque_Nm = [ -0.44108594818600516, 0.5300672000346851, 0.06168465650929286 ]
quad_force_N = [ [ 0.2716231568260333, -0.11837790524161432, 0.36455821657004533 ], [ -0.5227964866089474, 0.03880831943372534, -0.09272834256910487 ], [ -0.39896798000860306, 0.4137266821000539, -0.5731124935800928 ] ]
)";

// Runs sec5 through the P3 switch (58.7 s) to 63 s; returns the output, the exit code in *code.
std::string RunSec5(const std::string& config, const std::string& guard, const std::string& out,
                    int* code) {
  return RunCommand(std::string(SLUNG_EXECUTABLE) + " run sec5 --config " + config +
                        " --set plant=kane --set 'controller.switch_guard=\"" + guard +
                        "\"' --set 'log.keep=[\"plant/payload_position\"]' --t-final 63 --force --out " + out,
                    code);
}

void ExpectBlendCarriesThrough(const std::string& config, const std::string& out) {
  int code = -1;
  const std::string none = RunSec5(config, "none", out, &code);
  EXPECT_EQ(code, 3) << none;  // the paper's controller: the tension monitor stops the run
  EXPECT_NE(none.find("DIVERGED: cable"), std::string::npos) << none;
  const std::string blend = RunSec5(config, "blend", out, &code);
  EXPECT_EQ(code, 0) << blend;
  EXPECT_NE(blend.find("status: ok"), std::string::npos) << blend;
}

TEST(SwitchGuardCli, BlendCarriesRobustnessSample3ThroughP3) {
  TempDir dir("switch_guard_sample3");
  const std::string config = dir.File("sample3.toml");
  std::ofstream(config) << kRobustnessSample3;
  ExpectBlendCarriesThrough(config, dir.File("run.h5"));
}

TEST(SwitchGuardCli, BlendCarriesTheSixQuadFleetThroughP3) {
  TempDir dir("switch_guard_fleet6");
  ExpectBlendCarriesThrough(std::string(SLUNG_SOURCE_DIR) + "/data/switch/fleet6.toml",
                            dir.File("run.h5"));
}

TEST(SwitchGuardCli, RefusesBadGuardParameters) {
  int code = -1;
  std::string out = RunCommand(std::string(SLUNG_EXECUTABLE) +
                                   " config sec5 --set controller.switch_blend_time_s=0", &code);
  EXPECT_EQ(code, 65) << out;
  EXPECT_NE(out.find("switch_blend_time_s"), std::string::npos) << out;
  EXPECT_NE(out.find("must be > 0"), std::string::npos) << out;
  out = RunCommand(std::string(SLUNG_EXECUTABLE) +
                       " config sec5 --set 'controller.switch_guard=\"smooth\"'", &code);
  EXPECT_EQ(code, 65) << out;
  EXPECT_NE(out.find("switch_guard"), std::string::npos) << out;
  EXPECT_NE(out.find("blend"), std::string::npos) << out;
}

}  // namespace
}  // namespace slung::experiments

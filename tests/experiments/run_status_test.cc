// RunStatusOf: the status a run's file and slung.env's StepResult get for a
// simulator result. Linked against slung_runtime alone.
#include <string>

#include <gtest/gtest.h>

#include "run_context.h"

namespace slung::experiments {
namespace {

SimulatorStatus Failed(const std::string& flag, const std::string& message) {
  SimulatorStatus s;
  s.outcome = SimulatorStatus::Outcome::kFailed;
  s.time_s = 1.25;
  s.flag_name = flag;
  s.message = message;
  return s;
}

TEST(RunStatusTest, EndsOfARun) {
  SimulatorStatus s;
  EXPECT_EQ(RunStatusOf(s), "ok");
  s.outcome = SimulatorStatus::Outcome::kStopRequested;
  EXPECT_EQ(RunStatusOf(s), "interrupted");
}

TEST(RunStatusTest, MonitorDivergenceIsNamedAlone) {
  EXPECT_EQ(RunStatusOf(Failed("MONITOR", "DIVERGED: payload speed 9 m/s")),
            "failed: DIVERGED: payload speed 9 m/s");
}

TEST(RunStatusTest, OtherFailuresKeepFlagAndTime) {
  EXPECT_EQ(RunStatusOf(Failed("MONITOR", "cable slack")), "failed: MONITOR at t = 1.25 s: cable slack");
  // Only a monitor's divergence is shortened: another flag keeps its name.
  EXPECT_EQ(RunStatusOf(Failed("CV_TOO_MUCH_WORK", "DIVERGED: x")),
            "failed: CV_TOO_MUCH_WORK at t = 1.25 s: DIVERGED: x");
  EXPECT_EQ(RunStatusOf(Failed("", "no step")), "failed: error at t = 1.25 s: no step");
}

}  // namespace
}  // namespace slung::experiments

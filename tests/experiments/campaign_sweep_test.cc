// A seeded fault-injection sweep of the campaign driver: 52 short Kane
// campaigns (3 runs, -j 2), each sent SIGTERM, SIGINT, SIGHUP or SIGKILL (13
// of each) at a random moment within the first 0.8 of a clean campaign's wall
// time. Every outcome must be a complete campaign (exit 0,
// the clean summary), or a non-zero exit (never 134) after which one plain
// resume exits 0 with the clean summary (wall times aside).
//
// The moments are random on purpose, and every outcome is accepted as long as
// the campaign is whole or resumable: the test does not race the driver, it
// samples where the signal lands (planning, running, summarizing, exiting).
#include <csignal>
#include <chrono>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "campaign_test_util.h"

namespace slung::experiments::campaign {
namespace {

namespace fs = std::filesystem;
using slung::testing::TempDir;

constexpr int kTries = 52;
constexpr unsigned kSeed = 26;

const char* SignalName(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    default: return "SIGKILL";
  }
}

TEST(CampaignSweepTest, RandomStopSignalsLeaveACompleteOrResumableCampaign) {
  TempDir dir("campaign_sweep");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 3, 0.3), clean = dir.File("clean");
  const auto start = std::chrono::steady_clock::now();
  int code = 0;
  std::string out = Campaign({"run", spec, "--out", clean, "-j", "2"}, &code);
  const auto clean_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
  ASSERT_EQ(code, 0) << out;
  const std::vector<std::string> expected = SummaryWithoutWallTime(clean);
  ASSERT_EQ(expected.size(), 4u);

  std::mt19937 rng(kSeed);
  // The clean time includes the shell around it: 0.8 of it lands most signals inside the driver.
  std::uniform_int_distribution<long long> moment_us(0, clean_us.count() * 4 / 5);
  const int signals[] = {SIGTERM, SIGINT, SIGHUP, SIGKILL};
  std::map<std::string, int> outcomes;
  for (int t = 0; t < kTries; ++t) {
    const int signal = signals[t % 4];
    const long long delay_us = moment_us(rng);
    const std::string c = dir.File("c" + std::to_string(t)), log = dir.File("log" + std::to_string(t));
    const std::string what = std::string(SignalName(signal)) + " after " + std::to_string(delay_us) + " us (try " +
                             std::to_string(t) + ")";
    const pid_t pid = SpawnCampaign({"run", spec, "--out", c, "-j", "2"}, log);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
    ::kill(pid, signal);
    code = slung::testing::WaitChild(pid);
    if (code == 0) {
      ++outcomes["complete"];
      EXPECT_EQ(SummaryWithoutWallTime(c), expected) << what << "\n" << ReadText(log);
    } else {
      ++outcomes["exit " + std::to_string(code)];
      EXPECT_TRUE(code == 128 + signal || code == 74 || code == 75) << what << ": exit " << code << "\n"
                                                                    << ReadText(log);
      out = Campaign({"run", spec, "--out", c, "-j", "2"}, &code);
      EXPECT_EQ(code, 0) << what << ": the resume\n" << out << "\nthe interrupted driver:\n" << ReadText(log);
      EXPECT_EQ(SummaryWithoutWallTime(c), expected) << what << "\n" << out;
    }
    std::error_code ec;
    fs::remove_all(c, ec);
  }
  std::string tally;
  for (const auto& [outcome, n] : outcomes) tally += outcome + ": " + std::to_string(n) + "; ";
  RecordProperty("outcomes", tally);
  std::cout << "clean campaign " << clean_us.count() / 1000 << " ms; outcomes of " << kTries << " tries: " << tally
            << "\n";
}

}  // namespace
}  // namespace slung::experiments::campaign

// The plan of `slung campaign run` is bounded and interruptible: runs × grid
// points over the limit (exit 65) and a plan its file system has no room for
// (exit 74) are refused before anything is written; --dry-run writes nothing,
// --plan-only writes only the configs; planning stops at SIGTERM, SIGINT and
// SIGHUP (exit 128 + signal) with every file it wrote whole.
#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "campaign_test_util.h"

namespace slung::experiments::campaign {
namespace {

namespace fs = std::filesystem;
using slung::testing::TempDir;

bool Has(const std::string& text, const std::string& fragment) { return text.find(fragment) != std::string::npos; }

// A grid axis of `n` values of a float key: [start, start + step, ...].
std::string GridAxis(const std::string& key, int n, double start, double step) {
  std::string text = "[[vary]]\nkey = \"" + key + "\"\ngrid = [";
  for (int i = 0; i < n; ++i) text += (i ? ", " : "") + std::to_string(start + i * step);
  return text + "]\n";
}

std::string WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// Four 1000-value grid axes: 10^12 runs, refused by the default limit and,
// with the limit raised, by the free space; neither writes anything.
TEST(CampaignPlanTest, HugeGridIsRefusedBeforeWriting) {
  TempDir dir("campaign_plan_grid");
  const std::string spec = WriteText(
      dir.File("spec.toml"), "experiment = \"sec5\"\nruns = 1\n[base]\nplant = \"kane\"\n" +
                                 GridAxis("payload.mass_kg", 1000, 1.0, 0.001) +
                                 GridAxis("t_final_s", 1000, 1.0, 0.01) +
                                 GridAxis("simulator.accuracy", 1000, 1e-6, 1e-9) +
                                 GridAxis("log.period_s", 1000, 0.1, 0.001));
  const std::string c = dir.File("c");
  int code = 0;
  std::string out = Campaign({"run", spec, "--out", c}, &code);
  EXPECT_EQ(code, 65) << out;
  EXPECT_TRUE(Has(out, "the spec plans 1000000000000 runs (runs = 1 x 1000000000000 grid points), more than the "
                       "limit of 1000000; lower `runs` or the grid, or raise the limit with --max-runs N"))
      << out;
  out = Campaign({"run", spec, "--out", c, "--dry-run", "--max-runs", "1000000000000"}, &code);
  EXPECT_EQ(code, 74) << out;
  EXPECT_TRUE(Has(out, "the plan of 1000000000000 runs needs at least ")) << out;
  EXPECT_TRUE(Has(out, " files in '" + c + "', but its file system ('")) << out;
  EXPECT_TRUE(Has(out, "free; free space, choose another --out, lower `runs`, or pass --no-space-check")) << out;
  EXPECT_LT(out.size(), 600u) << out;
  EXPECT_FALSE(fs::exists(c));
}

// --max-runs raises (or lowers) the limit; a bad value is a usage error.
TEST(CampaignPlanTest, MaxRunsSetsTheLimit) {
  TempDir dir("campaign_plan_max");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 3, 0.1), c = dir.File("c");
  int code = 0;
  std::string out = Campaign({"run", spec, "--out", c, "--max-runs", "2"}, &code);
  EXPECT_EQ(code, 65) << out;
  EXPECT_TRUE(Has(out, "the spec plans 3 runs (runs = 3 x 1 grid point), more than the limit of 2;")) << out;
  for (const std::string bad : {"0", "-1", "1e3", "1000000000001", "nan"}) {
    out = Campaign({"run", spec, "--out", c, "--max-runs", bad}, &code);
    EXPECT_EQ(code, 64) << out;
    EXPECT_TRUE(Has(out, "--max-runs " + bad + ": give the largest number of runs to plan, a whole number from 1 to "
                                              "1000000000000 (default: 1000000)"))
        << out;
  }
  EXPECT_FALSE(fs::exists(c));
  out = Campaign({"run", spec, "--out", c, "--max-runs", "3", "--dry-run"}, &code);
  EXPECT_EQ(code, 0) << out;
}

// --dry-run prints one command per pending run and writes nothing, on a new
// DIR and on a planned one; --plan-only writes the configs and runs nothing.
TEST(CampaignPlanTest, DryRunWritesNothingPlanOnlyWritesConfigs) {
  TempDir dir("campaign_plan_dry");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 5, 0.1), c = dir.File("c");
  int code = 0;
  std::string out = Campaign({"run", spec, "--out", c, "--dry-run"}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(Has(out, "5 runs, 0 done, 5 to run")) << out;
  EXPECT_TRUE(Has(out, "dry run: nothing written (0 invalid)")) << out;
  EXPECT_TRUE(Has(out, " run sec5 --config " + RunPath(c, 4, ".toml") + " --out " + RunPath(c, 4, ".h5"))) << out;
  EXPECT_FALSE(fs::exists(c)) << out;
  out = Campaign({"run", spec, "--out", c, "--plan-only", "--dry-run"}, &code);
  EXPECT_EQ(code, 64) << out;
  EXPECT_TRUE(Has(out, "excludes")) << out;
  out = Campaign({"run", spec, "--out", c, "--plan-only"}, &code);
  EXPECT_EQ(code, 0) << out;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(c + "/runs")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"00000.toml", "00001.toml", "00002.toml", "00003.toml", "00004.toml"}));
  EXPECT_FALSE(fs::exists(c + "/summary.csv"));
  const Stamp before = StampOf(RunPath(c, 2, ".toml"));
  out = Campaign({"run", spec, "--out", c, "--dry-run"}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(StampOf(RunPath(c, 2, ".toml")) == before);
  EXPECT_EQ(std::distance(fs::directory_iterator(c + "/runs"), fs::directory_iterator()), 5);
}

// Planning a million runs stops at each stop signal: exit 128 + signal, the
// message, and every config written is whole (no .tmp; the last one written
// is a valid config).
TEST(CampaignPlanTest, PlanningHearsStopSignals) {
  TempDir dir("campaign_plan_signal");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 1000000, 0.1);
  int i = 0;
  for (const int signal : {SIGTERM, SIGINT, SIGHUP}) {
    const std::string c = dir.File("c" + std::to_string(i)), log = dir.File("log" + std::to_string(i++));
    const pid_t pid =
        SpawnCampaign({"run", spec, "--out", c, "--plan-only", "--no-space-check", "-j", "1"}, log);
    ASSERT_TRUE(slung::testing::WaitUntil([&] { return fs::exists(RunPath(c, 20, ".toml")); }, pid))
        << ReadText(log);
    ::kill(pid, signal);
    EXPECT_EQ(slung::testing::WaitChild(pid), 128 + signal) << ReadText(log);
    EXPECT_TRUE(Has(ReadText(log), "slung campaign: interrupted while planning (signal " + std::to_string(signal) +
                                       "); every file written is whole: run the same command again to resume"))
        << ReadText(log);
    std::int64_t tomls = 0;
    for (const auto& e : fs::directory_iterator(c + "/runs")) {
      EXPECT_EQ(e.path().extension(), ".toml") << e.path();
      ++tomls;
    }
    EXPECT_GE(tomls, 21);
    EXPECT_LT(tomls, 1000000);
    const std::string last = RunPath(c, static_cast<int>(tomls - 1), ".toml");
    int code = 0;
    const std::string config = slung::testing::RunCommand(std::string(SLUNG_BINARY) + " config sec5 --config " +
                                                              Quote(last) + " >/dev/null", &code);
    EXPECT_EQ(code, 0) << last << "\n" << config;
  }
}

bool HasRawControlByte(const std::string& text) {
  for (char c : text) {
    if (c != '\n' && static_cast<unsigned char>(c) < 0x20) return true;
  }
  return false;
}

// A varied value with control bytes (TOML \u escapes) makes the run invalid;
// its .invalid file and the summary show the bytes as \xNN.
TEST(CampaignPlanTest, ControlBytesOfAVariedValueAreEscaped) {
  TempDir dir("campaign_plan_control");
  const std::string spec = WriteText(dir.File("spec.toml"),
                                     "experiment = \"sec5\"\nruns = 1\n[[vary]]\nkey = \"plant\"\n"
                                     "grid = [\"\\u001b[2J\\u009b\"]\n");
  const std::string c = dir.File("c");
  int code = 0;
  const std::string out = Campaign({"run", spec, "--out", c}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(Has(out, "invalid: 1\n")) << out;
  const std::string invalid = ReadText(RunPath(c, 0, ".invalid")), summary = ReadText(c + "/summary.csv");
  EXPECT_TRUE(Has(invalid, "plant: = \"\\x1B[2J\\x9B\" is not one of")) << invalid;
  EXPECT_FALSE(HasRawControlByte(invalid)) << invalid;
  EXPECT_FALSE(HasRawControlByte(summary)) << summary;
  EXPECT_FALSE(HasRawControlByte(out)) << out;
}

}  // namespace
}  // namespace slung::experiments::campaign

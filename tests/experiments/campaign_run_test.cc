// `slung campaign run` end to end on tiny sec5 campaigns (Kane plant, a few
// seconds each): the local and GNU parallel engines give the same files, a
// run reproduces alone from its toml, growing `runs` keeps earlier runs, and
// an interrupted driver (SIGINT, SIGKILL) resumes without losing or repeating
// a run.
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "campaign_test_util.h"

namespace slung::experiments::campaign {
namespace {

namespace fs = std::filesystem;
using slung::testing::RunCommand;
using slung::testing::HolderOutput;
using slung::testing::kHoldSawStop;
using slung::testing::TempDir;
using slung::testing::WaitChild;
using slung::testing::WaitForHold;
using slung::testing::WaitForLog;
using slung::testing::WaitUntil;

int CountOk(const std::string& dir, int runs) {
  int ok = 0;
  for (int run = 0; run < runs; ++run) ok += RunStatusText(dir, run) == "ok" ? 1 : 0;
  return ok;
}

TEST(CampaignRunTest, LocalRunWritesLayoutAndSummary) {
  TempDir dir("campaign_local");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 6, 2.0);
  int code = 0;
  const std::string out = Campaign({"run", spec, "--out", dir.File("c"), "-j", "2"}, &code);
  ASSERT_EQ(code, 0) << out;
  for (int run = 0; run < 6; ++run) {
    EXPECT_EQ(RunStatusText(dir.File("c"), run), "ok") << run;
    EXPECT_TRUE(fs::exists(RunPath(dir.File("c"), run, ".toml")));
  }
  const std::vector<std::string> rows = Lines(dir.File("c/summary.csv"));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0].rfind("run,status,message,seed,payload.mass_kg,disturbance.gust_force_N[1],", 0), 0u)
      << rows[0];
  EXPECT_NE(rows[0].find(",mean_path_error_last5s_run_m,"), std::string::npos) << rows[0];
  EXPECT_EQ(rows[3].rfind("2,ok,,", 0), 0u) << rows[3];
  // Campaign runs stay small: /summary, /config and the decimated payload path.
  EXPECT_LT(fs::file_size(RunPath(dir.File("c"), 0, ".h5")), 200u * 1024u);
  const std::string status = Campaign({"status", dir.File("c")}, &code);
  EXPECT_EQ(code, 0);
  EXPECT_NE(status.find("ok: 6\nfailed: 0\ninvalid: 0\nmissing: 0\ntotal: 6"), std::string::npos) << status;
}

// Rerunning one run alone from DIR/runs/NNNNN.toml gives bitwise-equal datasets.
TEST(CampaignRunTest, RunReproducesFromItsToml) {
  TempDir dir("campaign_repro");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 3, 2.0);
  int code = 0;
  ASSERT_EQ((Campaign({"run", spec, "--out", dir.File("c")}, &code), code), 0);
  for (int run = 0; run < 3; ++run) {
    const std::string again = dir.File("again" + std::to_string(run) + ".h5");
    const std::string out = RunCommand(std::string(SLUNG_BINARY) + " run sec5 --config '" +
                                           RunPath(dir.File("c"), run, ".toml") + "' --out '" + again + "'",
                                       &code);
    ASSERT_EQ(code, 0) << out;
    ExpectSameDatasets(RunPath(dir.File("c"), run, ".h5"), again);
  }
}

// One run of a campaign can log everything: the same trajectory (the kept
// payload path matches bitwise at its decimated times) and the same metrics.
TEST(CampaignRunTest, RunCanLogEverything) {
  TempDir dir("campaign_full_log");
  int code = 0;
  ASSERT_EQ((Campaign({"run", WriteSpec(dir.File("spec.toml"), 1, 2.0), "--out", dir.File("c")}, &code), code), 0);
  const std::string small = RunPath(dir.File("c"), 0, ".h5");
  const std::string full = dir.File("full.h5");
  const std::string out = RunCommand(std::string(SLUNG_BINARY) + " run sec5 --config '" +
                                         RunPath(dir.File("c"), 0, ".toml") + "' --set 'log.keep=[\"*\"]'" +
                                         " --set log.period_s=0 --out '" + full + "'",
                                     &code);
  ASSERT_EQ(code, 0) << out;
  const Hdf5Reader rs(small), rf(full);
  EXPECT_FALSE(rs.Exists("/controller"));
  EXPECT_TRUE(rf.Exists("/controller/position_error"));
  EXPECT_TRUE(rf.Exists("/estimator/delta_T_hat"));
  const std::vector<double> ts = rs.ReadDoubles("/plant/t"), tf = rf.ReadDoubles("/plant/t");
  const std::vector<double> xs = rs.ReadDoubles("/plant/payload_position"), xf = rf.ReadDoubles("/plant/payload_position");
  ASSERT_EQ(ts.size(), 21u);  // 2 s at 0.1 s
  ASSERT_EQ(tf.size(), 201u);  // at log_period_s = 0.01 s
  for (std::size_t k = 0; k < ts.size(); ++k) {
    EXPECT_EQ(ts[k], tf[10 * k]) << k;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(xs[3 * k + i], xf[30 * k + i]) << k;
  }
  for (const auto& o : rs.ListObjects()) {
    if (!o.is_dataset || o.path.rfind("/summary/", 0) != 0 || IsNonReproducible(o.path)) continue;
    const double a = rs.ReadDoubles(o.path)[0], b = rf.ReadDoubles(o.path)[0];
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << o.path << ": " << a << " vs " << b;
  }
}

// 4 → 6 runs: runs 0-3 keep their files untouched; only 4 and 5 run.
TEST(CampaignRunTest, GrowingRunsKeepsEarlierRuns) {
  TempDir dir("campaign_grow");
  int code = 0;
  ASSERT_EQ((Campaign({"run", WriteSpec(dir.File("spec.toml"), 4, 2.0), "--out", dir.File("c")}, &code), code), 0);
  const auto before = Stamps(dir.File("c"), 4);
  const std::string toml0 = ReadText(RunPath(dir.File("c"), 0, ".toml"));
  const std::string out = Campaign({"run", WriteSpec(dir.File("spec.toml"), 6, 2.0), "--out", dir.File("c")}, &code);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("6 runs, 4 done, 2 to run"), std::string::npos) << out;
  EXPECT_EQ(Stamps(dir.File("c"), 4), before);
  EXPECT_EQ(ReadText(RunPath(dir.File("c"), 0, ".toml")), toml0);
  EXPECT_EQ(Lines(dir.File("c/summary.csv")).size(), 7u);
}

// A different spec in an existing DIR is refused with 73; --force starts over.
TEST(CampaignRunTest, DifferentSpecRefusedWithoutForce) {
  TempDir dir("campaign_other");
  int code = 0;
  ASSERT_EQ((Campaign({"run", WriteSpec(dir.File("a.toml"), 2, 1.0), "--out", dir.File("c")}, &code), code), 0);
  const std::string out = Campaign({"run", WriteSpec(dir.File("b.toml"), 2, 1.5), "--out", dir.File("c")}, &code);
  EXPECT_EQ(code, 73) << out;
  EXPECT_NE(out.find("holds a different campaign"), std::string::npos) << out;
  Campaign({"run", dir.File("b.toml"), "--out", dir.File("c"), "--force"}, &code);
  EXPECT_EQ(code, 0);
  EXPECT_NE(ReadText(RunPath(dir.File("c"), 0, ".toml")).find("t_final_s = 1.5"), std::string::npos);
}

// A sampled config the experiment refuses is a result: status invalid, with
// the message in the summary; the other runs go on.
TEST(CampaignRunTest, InvalidSampleBecomesInvalidRun) {
  TempDir dir("campaign_invalid");
  const std::string spec = dir.File("spec.toml");
  std::ofstream(spec) << "experiment = \"sec5\"\nruns = 2\nseed = 1\n[base]\nplant = \"kane\"\nt_final_s = 1.0\n"
                         "[[vary]]\nkey = \"payload.mass_kg\"\ngrid = [1.3, -1.0]\n";
  int code = 0;
  const std::string out = Campaign({"run", spec, "--out", dir.File("c")}, &code);
  ASSERT_EQ(code, 0) << out;
  const std::vector<std::string> rows = Lines(dir.File("c/summary.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[1].rfind("0,ok,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("1,invalid,invalid: payload.mass_kg = -1 kg; it must be finite and > 0,", 0), 0u) << rows[2];
}

// A run the sanity monitors stop, and one over its wall-time limit, are
// `failed` results whose summary row names why.
TEST(CampaignRunTest, DivergedAndWallLimitRunsAreNamedInTheSummary) {
  TempDir dir("campaign_monitors");
  const std::string spec = dir.File("spec.toml");
  std::ofstream(spec) << "experiment = \"sec5\"\nruns = 1\nseed = 1\n[base]\nplant = \"kane\"\nt_final_s = 4.0\n"
                         "[[vary]]\nkey = \"monitors.max_payload_speed_mps\"\ngrid = [0.2, 50.0]\n";
  int code = 0;
  std::string out = Campaign({"run", spec, "--out", dir.File("c")}, &code);
  ASSERT_EQ(code, 0) << out;
  std::vector<std::string> rows = Lines(dir.File("c/summary.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].rfind("0,failed,", 0), 0u) << rows[1];
  EXPECT_NE(rows[1].find("failed: DIVERGED: "), std::string::npos) << rows[1];
  EXPECT_NE(rows[1].find("monitors.max_payload_speed_mps"), std::string::npos) << rows[1];
  EXPECT_EQ(rows[2].rfind("1,ok,,", 0), 0u) << rows[2];

  const std::string slow = dir.File("slow.toml"), hold = dir.File("hold");
  std::ofstream(slow) << "experiment = \"sec5\"\nruns = 1\nseed = 1\n[base]\nplant = \"kane\"\nt_final_s = 100.0\n";
  const pid_t driver =
      SpawnCampaign({"run", slow, "--out", dir.File("w"), "--time-limit", "0.002"}, dir.File("w.log"), "0:" + hold);
  ASSERT_TRUE(WaitForHold(hold, driver)) << ReadText(dir.File("w.log"));
  // Held at its first step (before the wall limit is checked) past its 0.12 s
  // limit, the run ends there, however fast or slow it is.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  fs::remove(hold);
  ASSERT_EQ(WaitChild(driver), 0) << ReadText(dir.File("w.log"));
  rows = Lines(dir.File("w/summary.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].rfind("0,failed,failed: WALL_LIMIT,", 0), 0u) << rows[1];
}

// GNU parallel gives the same files as the local engine.
TEST(CampaignRunTest, ParallelEngineMatchesLocal) {
  TempDir dir("campaign_parallel");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 6, 2.0);
  int code = 0;
  ASSERT_EQ((Campaign({"run", spec, "--out", dir.File("local")}, &code), code), 0);
  const std::string out = Campaign({"run", spec, "--out", dir.File("par"), "--engine", "parallel", "-j", "2"}, &code);
  ASSERT_EQ(code, 0) << out;
  EXPECT_EQ(Lines(dir.File("par/joblog")).size(), 7u);  // header + 6 jobs
  for (int run = 0; run < 6; ++run) {
    ExpectSameDatasets(RunPath(dir.File("local"), run, ".h5"), RunPath(dir.File("par"), run, ".h5"));
  }
}

// Interrupts the driver mid-campaign with `signal`, then resumes: every run
// that had finished keeps its file (none runs twice), every run ends ok (none
// is lost), and the summary has every row.
void InterruptAndResume(int signal, const std::string& tag, const std::vector<std::string>& engine_args = {}) {
  TempDir dir(tag);
  const std::string spec = WriteSpec(dir.File("spec.toml"), 12, 15.0);
  const std::string c = dir.File("c"), hold = dir.File("hold"), log = dir.File("driver.log");
  std::vector<std::string> args = {"run", spec, "--out", c, "-j", "2"};
  args.insert(args.end(), engine_args.begin(), engine_args.end());
  // One run holds at t = 1 s (the others pass the hold by) until a run has finished.
  const pid_t driver = SpawnCampaign(args, log, "1:" + hold);
  ASSERT_TRUE(WaitForHold(hold, driver)) << ReadText(log);
  ASSERT_TRUE(WaitUntil([&] { return CountOk(c, 12) > 0; }, driver)) << ReadText(log);
  const std::string held_log = HolderOutput(hold).substr(0, HolderOutput(hold).size() - 3) + ".log";
  ASSERT_EQ(kill(driver, signal), 0);
  if (signal == SIGINT) {
    ASSERT_TRUE(WaitForLog(held_log, kHoldSawStop, driver)) << ReadText(held_log);  // forwarded
    fs::remove(hold);
    EXPECT_EQ(WaitChild(driver), 130) << ReadText(log);
  } else {
    EXPECT_EQ(WaitChild(driver), 128 + SIGKILL);  // its children have been sent SIGTERM
    fs::remove(hold);
  }
  // The children stop too (SIGINT forwarded, or SIGTERM on the driver's death).
  ASSERT_TRUE(WaitUntilNoPartial(c, 12)) << "children still running";
  std::map<int, Stamp> finished;
  for (int run = 0; run < 12; ++run) {
    if (RunStatusText(c, run) == "ok") finished[run] = StampOf(RunPath(c, run, ".h5"));
  }
  ASSERT_GE(finished.size(), 1u);
  ASSERT_LT(finished.size(), 12u);
  int code = 0;
  const std::string out = Campaign({"run", spec, "--out", c, "-j", "2"}, &code);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find(std::to_string(12 - finished.size()) + " to run"), std::string::npos) << out;
  for (int run = 0; run < 12; ++run) EXPECT_EQ(RunStatusText(c, run), "ok") << run;
  for (const auto& [run, stamp] : finished) EXPECT_EQ(StampOf(RunPath(c, run, ".h5")), stamp) << run;
  const std::vector<std::string> rows = Lines(c + "/summary.csv");
  ASSERT_EQ(rows.size(), 13u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].rfind(std::to_string(i - 1) + ",ok,", 0), 0u) << rows[i];
  }
}

TEST(CampaignRunTest, SigintThenResume) { InterruptAndResume(SIGINT, "campaign_sigint"); }
TEST(CampaignRunTest, SigkillThenResume) { InterruptAndResume(SIGKILL, "campaign_sigkill"); }
TEST(CampaignRunTest, SigkillThenResumeProcessPerRun) {
  InterruptAndResume(SIGKILL, "campaign_sigkill_ppr", {"--process-per-run"});
}

}  // namespace
}  // namespace slung::experiments::campaign

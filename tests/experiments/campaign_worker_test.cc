// The local engine's worker mode (several runs per process) against one
// process per run: the same files bit for bit, on both plants interleaved in
// one worker; a worker killed mid-run loses only that run, which resumes.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

// Three samples, each on both plants (a grid), so every worker runs Kane and
// Simbody runs in turn.
std::string WriteTwoPlantSpec(const std::string& path) {
  std::ofstream(path) << "experiment = \"sec5\"\nruns = 3\nseed = 5\n[base]\nt_final_s = 1.0\n"
                      << "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1.1, 1.5]\n"
                      << "[[vary]]\nkey = \"disturbance.payload_force_N\"\ndirection = { scale = [0, 2] }\n"
                      << "[[vary]]\nkey = \"plant\"\ngrid = [\"kane\", \"simbody\"]\n";
  return path;
}

std::string CommandLineIn(const std::string& dir, int run) {
  std::string text = Hdf5Reader(RunPath(dir, run, ".h5")).Attribute("/", "command_line").value_or("");
  for (std::size_t at; (at = text.find(dir)) != std::string::npos;) text.replace(at, dir.size(), "DIR");
  return text;
}

TEST(CampaignWorkerTest, WorkersWriteTheFilesOfOneProcessPerRun) {
  TempDir dir("campaign_worker");
  const std::string spec = WriteTwoPlantSpec(dir.File("spec.toml"));
  int code = 0;
  const std::string w = Campaign({"run", spec, "--out", dir.File("w"), "-j", "2"}, &code);
  ASSERT_EQ(code, 0) << w;
  const std::string p = Campaign({"run", spec, "--out", dir.File("p"), "-j", "2", "--process-per-run"}, &code);
  ASSERT_EQ(code, 0) << p;
  for (int run = 0; run < 6; ++run) {
    EXPECT_EQ(RunStatusText(dir.File("w"), run), "ok") << run;
    ExpectSameDatasets(RunPath(dir.File("w"), run, ".h5"), RunPath(dir.File("p"), run, ".h5"));
    // The same `slung run` command line, and each run's own log.
    EXPECT_EQ(CommandLineIn(dir.File("w"), run), CommandLineIn(dir.File("p"), run)) << run;
    EXPECT_NE(ReadText(RunPath(dir.File("w"), run, ".log")).find("slung: wrote " + RunPath(dir.File("w"), run, ".h5")),
              std::string::npos)
        << run;
  }
}

// The pids of the workers of campaign directory `dir` (their command line
// names it).
std::vector<pid_t> WorkersOf(const std::string& dir) {
  std::vector<pid_t> pids;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = ReadText(entry.path().string() + "/cmdline");
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    if (cmdline.find(" campaign worker " + dir + " ") != std::string::npos) pids.push_back(std::stoi(name));
  }
  return pids;
}

TEST(CampaignWorkerTest, KilledWorkerLosesOnlyItsRun) {
  TempDir dir("campaign_worker_kill");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 8, 15.0);
  const std::string c = dir.File("c");
  const std::string hold = dir.File("hold");
  // One run holds at t = 1 s; its worker is killed there. The hold file
  // stays, so no other run holds.
  const pid_t driver = SpawnCampaign({"run", spec, "--out", c, "-j", "2"}, dir.File("driver.log"), "1:" + hold);
  ASSERT_TRUE(slung::testing::WaitForHold(hold, driver)) << ReadText(dir.File("driver.log"));
  const pid_t worker = slung::testing::HolderPid(hold);
  using slung::testing::HolderOutput;
  const std::vector<pid_t> workers = WorkersOf(c);
  ASSERT_NE(std::find(workers.begin(), workers.end(), worker), workers.end()) << worker;
  ASSERT_EQ(kill(worker, SIGKILL), 0);
  const int driver_code = slung::testing::WaitChild(driver);
  const std::string log = ReadText(dir.File("driver.log"));
  // A replacement worker ran the rest: exactly the killed run is missing,
  // and the campaign is incomplete.
  EXPECT_EQ(driver_code, 75) << log;
  EXPECT_NE(log.find("ok: 7\nfailed: 0\ninvalid: 0\nmissing: 1\n"), std::string::npos) << log;
  EXPECT_NE(log.find("the worker of run " + HolderOutput(hold).substr(c.size() + 6, 5) +
                     " ended during the run; it stays pending"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("incomplete: 1 of 8 runs have no result"), std::string::npos) << log;
  const std::vector<Stamp> before = Stamps(c, 8);
  int code = 0;
  const std::string out = Campaign({"run", spec, "--out", c, "-j", "2"}, &code);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("8 runs, 7 done, 1 to run"), std::string::npos) << out;
  const std::vector<Stamp> after = Stamps(c, 8);
  int rerun = 0;
  for (int run = 0; run < 8; ++run) {
    EXPECT_EQ(RunStatusText(c, run), "ok") << run;
    rerun += before[run] == after[run] ? 0 : 1;
  }
  EXPECT_EQ(rerun, 1);
}

}  // namespace
}  // namespace slung::experiments::campaign

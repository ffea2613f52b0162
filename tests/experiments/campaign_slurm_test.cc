// A 20-run campaign on a real one-node Slurm cluster, started and stopped by
// the project's scripts (munged, slurmctld, slurmd as plain processes, all
// state in a temp dir): the slurm engine's run files equal the local engine's.
#include <csignal>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "campaign_test_util.h"

namespace slung::experiments::campaign {
namespace {

using slung::testing::RunCommand;
using slung::testing::TempDir;

const std::string kScripts = SLUNG_SCRIPTS;

bool PidAlive(const std::string& pidfile) {
  const std::string text = ReadText(pidfile);
  return !text.empty() && ::kill(std::stoi(text), 0) == 0;
}

TEST(CampaignSlurmTest, SlurmEngineMatchesLocal) {
  TempDir dir("campaign_slurm");
  const std::string cluster = dir.File("cluster");
  int code = 0;
  const std::string up = RunCommand(kScripts + "/slurm-up " + Quote(cluster), &code);
  ASSERT_EQ(code, 0) << up;
  ::setenv("SLURM_CONF", (cluster + "/slurm.conf").c_str(), 1);
  const std::string spec = WriteSpec(dir.File("spec.toml"), 20, 1.0);

  std::string out = Campaign({"run", spec, "--out", dir.File("slurm"), "--engine", "slurm", "-j", "20"}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(ReadText(dir.File("slurm/slurm/array.sbatch")).find("#SBATCH --array=0-19%20"), std::string::npos);
  out += Campaign({"run", spec, "--out", dir.File("local")}, &code);
  EXPECT_EQ(code, 0) << out;

  const std::string down = RunCommand(kScripts + "/slurm-down " + Quote(cluster), &code);
  EXPECT_EQ(code, 0) << down;
  EXPECT_FALSE(PidAlive(cluster + "/run/slurmctld.pid"));
  EXPECT_FALSE(PidAlive(cluster + "/run/slurmd.pid"));

  for (int run = 0; run < 20; ++run) {
    ASSERT_EQ(RunStatusText(dir.File("slurm"), run), "ok") << run << "\n" << out;
    ExpectSameDatasets(RunPath(dir.File("local"), run, ".h5"), RunPath(dir.File("slurm"), run, ".h5"));
  }
  EXPECT_EQ(Lines(dir.File("slurm/summary.csv")).size(), 21u);
}

// --plan-only writes the configs and the script (one array over the pending
// runs) and submits nothing; --dry-run prints the same script and writes nothing.
TEST(CampaignSlurmTest, PlanOnlyWritesTheScriptDryRunPrintsIt) {
  TempDir dir("campaign_slurm_dry");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 5, 1.0), c = dir.File("c");
  const std::vector<std::string> engine = {"--engine", "slurm", "--partition", "short", "--time-limit", "2.5"};
  std::vector<std::string> args = {"run", spec, "--out", c, "--dry-run"};
  args.insert(args.end(), engine.begin(), engine.end());
  int code = 0;
  const std::string printed = Campaign(args, &code);
  ASSERT_EQ(code, 0) << printed;
  EXPECT_FALSE(std::filesystem::exists(c));
  args[4] = "--plan-only";
  const std::string out = Campaign(args, &code);
  ASSERT_EQ(code, 0) << out;
  const std::string script = ReadText(dir.File("c/slurm/array.sbatch"));
  EXPECT_NE(printed.find(script), std::string::npos) << printed << "\n---\n" << script;
  EXPECT_NE(script.find("#SBATCH --array=0-4%100\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=2:30\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --output=" + dir.File("c") + "/slurm/task-%a.log\n"), std::string::npos);
  EXPECT_EQ(Lines(dir.File("c/slurm/pending.txt")).size(), 5u);
  EXPECT_TRUE(std::filesystem::exists(RunPath(c, 4, ".toml")));
  EXPECT_FALSE(std::filesystem::exists(RunPath(c, 0, ".h5")));
  EXPECT_FALSE(std::filesystem::exists(dir.File("c/summary.csv")));
}

}  // namespace
}  // namespace slung::experiments::campaign

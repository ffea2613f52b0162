// Campaigns that cannot finish, bad engine options and a second driver:
// an incomplete campaign exits 75 (and the same command resumes it), -j 0 is
// refused, and a directory has one driver at a time.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "campaign_test_util.h"

namespace slung::experiments::campaign {
namespace {

namespace fs = std::filesystem;
using slung::testing::RunCommand;
using slung::testing::TempDir;

bool Has(const std::string& text, const std::string& fragment) { return text.find(fragment) != std::string::npos; }

// `slung campaign ARGS` with `dir` first on PATH (a failing sbatch).
std::string CampaignWithPath(const std::string& dir, const std::vector<std::string>& args, int* code) {
  std::string command = "PATH=" + Quote(dir) + ":\"$PATH\" " + std::string(SLUNG_BINARY) + " campaign";
  for (const auto& a : args) command += " " + Quote(a);
  return RunCommand(command, code);
}

void ExpectIncompleteThenResume(const std::string& out, int code, const std::string& spec, const std::string& c) {
  EXPECT_EQ(code, 75) << out;
  EXPECT_TRUE(Has(out, "missing: 2\n")) << out;
  EXPECT_TRUE(Has(out, "slung campaign: incomplete: 2 of 2 runs have no result")) << out;
  EXPECT_TRUE(Has(out, "run the same command again to resume")) << out;
  const std::string again = Campaign({"run", spec, "--out", c}, &code);
  EXPECT_EQ(code, 0) << again;
  EXPECT_TRUE(Has(again, "2 runs, 0 done, 2 to run")) << again;
  EXPECT_TRUE(Has(again, "ok: 2\nfailed: 0\ninvalid: 0\nmissing: 0\n")) << again;
}

TEST(CampaignFaultTest, FailedSbatchIsIncomplete) {
  TempDir dir("campaign_sbatch");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 2, 1.0);
  fs::create_directory(dir.File("bin"));
  std::ofstream(dir.File("bin/sbatch")) << "#!/bin/sh\necho 'sbatch: error: Batch job submission failed' >&2\nexit 1\n";
  fs::permissions(dir.File("bin/sbatch"), fs::perms::owner_all);
  int code = 0;
  const std::string out = CampaignWithPath(dir.File("bin"), {"run", spec, "--out", dir.File("c"), "--engine", "slurm"}, &code);
  EXPECT_TRUE(Has(out, "slung campaign: sbatch exited 1")) << out;
  ExpectIncompleteThenResume(out, code, spec, dir.File("c"));
}

TEST(CampaignFaultTest, UnreadableSshloginfileIsIncomplete) {
  TempDir dir("campaign_sshlogin");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 2, 1.0);
  int code = 0;
  const std::string out = Campaign({"run", spec, "--out", dir.File("c"), "--engine", "parallel", "--sshloginfile",
                                    dir.File("no-such-hosts")}, &code);
  EXPECT_TRUE(Has(out, "GNU parallel failed (exit 255")) << out;
  ExpectIncompleteThenResume(out, code, spec, dir.File("c"));
}

TEST(CampaignFaultTest, UnreachableHostIsIncomplete) {
  TempDir dir("campaign_host");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 2, 1.0);
  std::ofstream(dir.File("hosts")) << "no-such-host.invalid\n";
  int code = 0;
  const std::string out = Campaign(
      {"run", spec, "--out", dir.File("c"), "--engine", "parallel", "--sshloginfile", dir.File("hosts")}, &code);
  EXPECT_TRUE(Has(out, "GNU parallel counts 2 job(s) that ended non-zero")) << out;
  ExpectIncompleteThenResume(out, code, spec, dir.File("c"));
}

// -j and --time-limit: a short message naming the value, exit 64, nothing written.
TEST(CampaignFaultTest, BadJobsAndTimeLimitAreRefused) {
  TempDir dir("campaign_jobs");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 2, 1.0);
  struct Row { std::vector<std::string> args; std::string message; };
  const std::vector<Row> rows = {
      {{"-j", "0"}, "-j 0: give the number of concurrent runs, a whole number from 1 to 10000"},
      {{"-j", "-3"}, "-j -3: give the number of concurrent runs"},
      {{"-j", "1e400"}, "-j 1e400: give the number of concurrent runs"},
      {{"-j", "99999999999999999999"}, "-j 99999999999999999999: give the number of concurrent runs"},
      {{"--time-limit", "nan"}, "--time-limit nan: give the per-run wall limit in minutes"},
      {{"--time-limit", "0"}, "--time-limit 0: give the per-run wall limit in minutes"},
  };
  for (const Row& row : rows) {
    std::vector<std::string> args = {"run", spec, "--out", dir.File("c")};
    args.insert(args.end(), row.args.begin(), row.args.end());
    int code = 0;
    const std::string out = Campaign(args, &code);
    EXPECT_EQ(code, 64) << out;
    EXPECT_TRUE(Has(out, row.message)) << out;
    EXPECT_LT(out.size(), 400u) << out;
    EXPECT_FALSE(fs::exists(dir.File("c")));
  }
}

// A second driver on a directory exits 73 naming the first; the first goes on.
TEST(CampaignFaultTest, SecondDriverIsRefused) {
  TempDir dir("campaign_lock");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 2, 1.0);
  const std::string c = dir.File("c"), hold = dir.File("hold"), log = dir.File("first.log");
  const pid_t first = SpawnCampaign({"run", spec, "--out", c, "-j", "1"}, log, "0.5:" + hold);
  ASSERT_TRUE(slung::testing::WaitForHold(hold, first)) << ReadText(log);
  int code = 0;
  for (const std::vector<std::string>& extra : {std::vector<std::string>{}, {"--force"}}) {
    std::vector<std::string> args = {"run", spec, "--out", c};
    args.insert(args.end(), extra.begin(), extra.end());
    const std::string out = Campaign(args, &code);
    EXPECT_EQ(code, 73) << out;
    EXPECT_TRUE(Has(out, "'" + c + "' is in use by another campaign driver (pid " + std::to_string(first) + " on "))
        << out;
    EXPECT_FALSE(Has(out, "to run")) << out;  // refused before planning
  }
  fs::remove(hold);
  EXPECT_EQ(slung::testing::WaitChild(first), 0) << ReadText(log);
  EXPECT_EQ(RunStatusText(c, 0), "ok");
  EXPECT_EQ(RunStatusText(c, 1), "ok");
  // The lock ends with its driver.
  const std::string again = Campaign({"run", spec, "--out", c}, &code);
  EXPECT_EQ(code, 0) << again;
}

// A run file whose object headers are damaged, or a FIFO in its place, is no
// result: status counts it missing without blocking, and a resume reruns the
// damaged one (the FIFO is never replaced: that run stays pending).
TEST(CampaignFaultTest, DamagedOrSpecialRunFilesAreNoResult) {
  TempDir dir("campaign_damaged");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 3, 1.0), c = dir.File("c");
  int code = 0;
  ASSERT_EQ((Campaign({"run", spec, "--out", c}, &code), code), 0);
  const std::string damaged = RunPath(c, 0, ".h5");
  const auto size = static_cast<std::size_t>(fs::file_size(damaged));
  {
    std::fstream f(damaged, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 4));
    f << std::string(size / 2, '\xAA');  // the root header (status "ok") before it stays
  }
  ASSERT_EQ(RunStatusText(c, 0), "ok");
  fs::remove(RunPath(c, 1, ".h5"));
  ASSERT_EQ(::mkfifo(RunPath(c, 1, ".h5").c_str(), 0644), 0);
  std::string out = Campaign({"status", c}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(Has(out, "ok: 1\nfailed: 0\ninvalid: 0\nmissing: 2\n")) << out;
  out = Campaign({"run", spec, "--out", c}, &code);
  EXPECT_EQ(code, 75) << out;
  EXPECT_TRUE(Has(out, "3 runs, 1 done, 2 to run")) << out;
  EXPECT_EQ(RunStatusText(c, 0), "ok");
  EXPECT_TRUE(Has(ReadText(RunPath(c, 1, ".log")), "is a FIFO")) << ReadText(RunPath(c, 1, ".log"));
  const std::vector<std::string> rows = Lines(c + "/summary.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2].rfind("1,missing,not a regular file: ", 0), 0u) << rows[2];
  fs::remove(RunPath(c, 1, ".h5"));
  out = Campaign({"run", spec, "--out", c}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(Has(out, "ok: 3\n")) << out;
}

}  // namespace
}  // namespace slung::experiments::campaign

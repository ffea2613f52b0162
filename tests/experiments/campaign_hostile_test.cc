// `slung campaign` on hostile directories and specs: special files where a
// spec, a config or a summary belongs, specs that would overflow toml++'s
// stack. Each row expects an exit code and a message, within a time limit
// (`timeout`: a hang fails the row), and never an abort or a crash.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "campaign_test_util.h"

namespace slung::experiments::campaign {
namespace {

namespace fs = std::filesystem;
using slung::testing::TempDir;

struct Row {
  const char* name;
  std::function<void(const std::string& dir)> setup;  // on a planned 1-run campaign in DIR/c
  std::string command;                                // "{SPEC}", "{C}" and "{DIR}" are replaced
  int exit_code;
  std::string fragment;
};

void PrintTo(const Row& row, std::ostream* os) { *os << row.name; }

std::string Dotted(int parts) {
  std::string key = "a";
  for (int i = 1; i < parts; ++i) key += ".a";
  return "experiment = \"sec5\"\nruns = 1\n" + key + " = 1\n";
}

void Fifo(const std::string& path) {
  fs::remove_all(path);
  ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0) << path;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

class CampaignHostileTest : public ::testing::TestWithParam<Row> {};

TEST_P(CampaignHostileTest, RefusedWithoutHangOrCrash) {
  const Row& row = GetParam();
  TempDir dir(std::string("campaign_hostile_") + row.name);
  const std::string spec = WriteSpec(dir.File("spec.toml"), 1, 0.1), c = dir.File("c");
  int code = 0;
  ASSERT_EQ((Campaign({"run", spec, "--out", c, "--plan-only"}, &code), code), 0);
  row.setup(dir.File(""));
  std::string command = Replace(Replace(Replace(row.command, "{SPEC}", Quote(spec)), "{C}", Quote(c)), "{DIR}",
                                Quote(dir.File("")));
  command = "bash -c " + Quote("timeout 60 " + std::string(SLUNG_BINARY) + " campaign " + command);
  const std::string out = slung::testing::RunCommand(command, &code);
  EXPECT_EQ(code, row.exit_code) << command << "\n" << out;
  EXPECT_NE(out.find(Replace(row.fragment, "{C}", c)), std::string::npos) << command << "\n" << out;
}

INSTANTIATE_TEST_SUITE_P(
    Rows, CampaignHostileTest,
    ::testing::Values(
        Row{"SpecInDirIsAFifo", [](const std::string& d) { Fifo(d + "c/spec.toml"); }, "status {C}", 66,
            "spec '{C}/spec.toml' does not exist, cannot be read, or is not a regular file"},
        Row{"SpecInDirIsAFifoSummarize", [](const std::string& d) { Fifo(d + "c/spec.toml"); }, "summarize {C}", 66,
            "is not a regular file"},
        Row{"SpecInDirIsAFifoRun", [](const std::string& d) { Fifo(d + "c/spec.toml"); },
            "run {SPEC} --out {C}", 73, "exists and is not a campaign directory (no spec.toml)"},
        Row{"SpecInDirIsADirectory",
            [](const std::string& d) {
              fs::remove(d + "c/spec.toml");
              fs::create_directory(d + "c/spec.toml");
            },
            "status {C}", 66, "is not a regular file"},
        Row{"SpecInDirTooDeep", [](const std::string& d) { std::ofstream(d + "c/spec.toml") << Dotted(300000); },
            "status {C}", 65, "spec.toml:3:"},
        Row{"SpecInDirHugeRuns",
            [](const std::string& d) {
              std::ofstream(d + "c/spec.toml") << "experiment = \"sec5\"\nruns = 9000000000000000000\n";
            },
            "status {C}", 65, "{C}/spec.toml: the spec plans 9000000000000000000 runs"},
        Row{"SpecArgumentTooDeep", [](const std::string& d) { std::ofstream(d + "deep.toml") << Dotted(300000); },
            "run {DIR}/deep.toml --out {DIR}/d", 65, "deep.toml:3:"},
        Row{"SpecArgumentTooLarge",
            [](const std::string& d) {
              std::ofstream(d + "big.toml") << "experiment = \"sec5\"\nruns = 1\n#" << std::string(2 << 20, 'x') << "\n";
            },
            "run {DIR}/big.toml --out {DIR}/d", 65, "big.toml:"},
        Row{"SpecArgumentIsADirectory", [](const std::string& d) { fs::create_directory(d + "specdir"); },
            "run {DIR}/specdir --out {DIR}/d", 66, "is not a regular file or a FIFO"},
        Row{"SpecArgumentIsAFifoWithAWriter", [](const std::string&) {},
            "run <(cat {SPEC}) --out {DIR}/d --dry-run", 0, "1 runs, 0 done, 1 to run"},
        Row{"RunConfigIsAFifo", [](const std::string& d) { Fifo(d + "c/runs/00000.toml"); },
            "run {SPEC} --out {C} --plan-only", 0, "1 runs, 0 done, 1 to run"},
        Row{"InvalidFileIsAFifo", [](const std::string& d) { Fifo(d + "c/runs/00000.invalid"); }, "status {C}", 0,
            "missing: 1\n"},
        Row{"SummaryIsADirectory", [](const std::string& d) { fs::create_directories(d + "c/summary.csv"); },
            "summarize {C}", 74, "cannot write '{C}/summary.csv': Is a directory (errno 21)"},
        Row{"RunsIsAFile",
            [](const std::string& d) {
              fs::remove_all(d + "c/runs");
              std::ofstream(d + "c/runs") << "x";
            },
            "run {SPEC} --out {C}", 74, "cannot create '{C}/runs': Not a directory"}),
    [](const ::testing::TestParamInfo<Row>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace slung::experiments::campaign

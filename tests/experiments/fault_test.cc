// Fault tests of the `slung` executable: one table per fault class. Each row
// checks the exit code, the message and the files left afterwards: a final
// file that opens with the right status, or none, and never a corrupt one.
// Signals and concurrent writers are in fault_signal_test.cc.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/mount.h>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include "fault_test_util.h"
#include "run_context.h"

namespace slung::experiments {
namespace {

namespace fs = std::filesystem;
using slung::testing::RunCommand;
using slung::testing::TempDir;
using namespace slung::experiments::fault;

// 1. --force never turns a special file into a regular one; refused before running.
TEST(FaultTest, SpecialFilesAreNeverReplaced) {
  TempDir dir("fault_special");
  ASSERT_EQ(::mkfifo(dir.File("fifo").c_str(), 0644), 0);
  fs::create_directory(dir.File("dir"));
  struct Row { std::string out, kind; };
  for (const Row& row : {Row{"/dev/null", "a character device"}, Row{dir.File("fifo"), "a FIFO"},
                         Row{dir.File("dir"), "a directory"}}) {
    int code = 0;
    const std::string text =
        Slung(Cat({"run", "sec5", "--out", row.out, "--force", "--t-final", "0.1"}, kKane), &code);
    EXPECT_EQ(code, 73) << row.out << "\n" << text;
    EXPECT_TRUE(Contains(text, "'" + row.out + "' is " + row.kind + "; slung replaces only regular files"))
        << text;
    EXPECT_FALSE(Contains(text, "wrote")) << text;  // refused before the run
    struct stat st {};
    ASSERT_EQ(::stat(row.out.c_str(), &st), 0);
    EXPECT_FALSE(S_ISREG(st.st_mode)) << row.out;
    EXPECT_FALSE(fs::exists(row.out + ".partial")) << row.out;
  }
}

// 2, 3. Write failures (file-size limit with SIGXFSZ ignored or delivered,
// a full file system): exit 74, the file and errno named, and a readable file.
void ExpectWriteFailure(const std::string& shell, const std::string& out, const std::string& errno_text,
                        bool skeleton_fits = true) {
  int code = 0;
  const std::string text = RunCommand("bash -c " + Quote(shell), &code);
  EXPECT_EQ(code, 74) << shell << "\n" << text;
  EXPECT_TRUE(Contains(text, "cannot write '" + out + ".partial': " + errno_text)) << text;
  EXPECT_FALSE(Contains(text, "Segmentation")) << text;
  if (!fs::exists(out)) {  // not even the status fitted: the skeleton stays readable
    EXPECT_TRUE(Contains(text, "are in '" + out + ".partial' (no room for a status)")) << text;
    EXPECT_EQ(StatusOf(out + ".partial"), "<none>");
    return;
  }
  EXPECT_TRUE(Contains(text, "the data written so far are in '" + out + "' (status: failed: I/O error)")) << text;
  EXPECT_EQ(StatusOf(out).rfind("failed: I/O error: cannot write", 0), 0u) << StatusOf(out);
  Hdf5Reader reader(out);
  EXPECT_EQ(reader.IsDataset("/config"), skeleton_fits);
  EXPECT_EQ(reader.IsDataset("/plant/payload_position"), skeleton_fits);
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

TEST(FaultTest, FileSizeLimitGivesIoErrorAndReadableFile) {
  TempDir dir("fault_fsize");
  const std::string run = Command(Cat({"run", "sec5", "--t-final", "2"}, kKane));
  struct Row { std::string prefix; int blocks; };
  int i = 0;
  for (const Row& row : {Row{"trap '' XFSZ; ", 200}, Row{"", 200}, Row{"", 400}, Row{"", 60}}) {
    const std::string out = dir.File("f" + std::to_string(i++) + ".h5");
    ExpectWriteFailure("ulimit -f " + std::to_string(row.blocks) + "; " + row.prefix + "exec " + run +
                           " --out " + Quote(out),
                       out, "File too large (errno 27)", row.blocks >= 200);
  }
}

TEST(FaultTest, FullFileSystemGivesIoErrorAndReadableFile) {
  TempDir dir("fault_tmpfs");
  const std::string mount_point = dir.File("small");
  fs::create_directory(mount_point);
  if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=320k") != 0) {
    GTEST_SKIP() << "mount -t tmpfs refused (" << std::strerror(errno)
                 << "): needs root or CAP_SYS_ADMIN; the ulimit -f test covers the code path";
  }
  const std::string out = mount_point + "/full.h5";
  ExpectWriteFailure("exec " + Command(Cat({"run", "sec5", "--t-final", "3", "--out", out}, kKane)), out,
                     "No space left on device (errno 28)");
  ::umount2(mount_point.c_str(), MNT_DETACH);
}

// 5. Sanity monitors and the wall limit end runaway runs with a named status.
TEST(FaultTest, MonitorsEndRunawayRuns) {
  TempDir dir("fault_monitors");
  struct Row { std::vector<std::string> args; std::string status; int held_ms = 0; };
  const std::vector<Row> rows = {
      {{"--set", "monitors.tension_weight_multiple=0.01"}, "failed: DIVERGED: cable 1 tension"},
      {{"--set", "monitors.max_payload_speed_mps=0.01"}, "failed: DIVERGED: payload speed"},
      {{"--set", "monitors.max_payload_spin_radps=0.001"}, "failed: DIVERGED: payload spin"},
      {{"--set", "monitors.max_energy_excess_J=1e-9"}, "failed: DIVERGED: energy grew by"},
      {{"--set", "monitors.min_mean_step_s=1", "--set", "monitors.stall_window_s=10"},
       "failed: DIVERGED: stall: the mean step"},
      {{"--set", "monitors.min_realtime_factor=1e9", "--set", "monitors.realtime_window_s=0.1", "--t-final", "200"},
       "failed: DIVERGED: stall: "},
      {{"--max-wall-s", "0.2", "--t-final", "200"}, "failed: WALL_LIMIT", 300},
      {{"--set", "plant=simbody", "--set",
        "quadrotor=[{initial_cable_tip_m=[0.9, 0], initial_cable_tip_velocity_mps=[6, 0]}, {}, {}]"},
       "failed: DIVERGED: cable 1 has been below the horizontal"},
  };
  int i = 0;
  for (const Row& row : rows) {
    const std::string out = dir.File("m" + std::to_string(i++) + ".h5");
    int code = 0;
    const auto args = Cat(Cat({"run", "hover-perturbed", "--out", out, "--t-final", "4"}, kKane), row.args);
    const std::string text = row.held_ms > 0 ? SlungHeld(args, row.held_ms, out + ".log", &code) : Slung(args, &code);
    EXPECT_EQ(code, 3) << text;
    const std::string status = StatusOf(out);
    EXPECT_EQ(status.rfind(row.status, 0), 0u) << status << "\n" << text;
    if (row.status == "failed: WALL_LIMIT") EXPECT_EQ(status, "failed: WALL_LIMIT");
  }
}

// 6. Size bounds at validation, the large-file warning, out of memory.
TEST(FaultTest, SizeBoundsAndOutOfMemory) {
  TempDir dir("fault_size");
  std::string quads = "quadrotor=[";
  for (int j = 0; j < 65; ++j) quads += std::string(j ? ", " : "") + "{}";
  int code = 0;
  std::string text = Slung({"run", "hover-perturbed", "--out", dir.File("n.h5"), "--set", quads + "]"}, &code);
  EXPECT_EQ(code, 65) << text;
  EXPECT_TRUE(Contains(text, "65 [[quadrotor]] tables; at most 64 are supported")) << text;
  EXPECT_TRUE(Contains(text, "MB of memory")) << text;
  text = Slung({"run", "sec5", "--out", dir.File("r.h5"), "--set", "log_period_s=1e-6", "--t-final", "1e4"}, &code);
  EXPECT_EQ(code, 65) << text;
  EXPECT_TRUE(Contains(text, "log_period_s: = 1e-06 s with t_final_s = 10000 s logs")) << text;
  EXPECT_TRUE(Contains(text, "values are allowed: raise log_period_s")) << text;
  EXPECT_FALSE(fs::exists(dir.File("r.h5.partial")));

  const std::string warn = dir.File("w.h5");
  text = SlungHeld(Cat({"run", "hover-perturbed", "--out", warn, "--set", "log_period_s=1e-4", "--t-final", "100",
                        "--max-wall-s", "0.3"}, kKane), 400, warn + ".log", &code);
  EXPECT_EQ(code, 3) << text;
  EXPECT_TRUE(Contains(text, "slung: warning: this run logs 1000001 rows x 133 values (about 1064 MB")) << text;
  EXPECT_EQ(StatusOf(warn), "failed: WALL_LIMIT");
}

// Out of memory anywhere in a run (the Simulator lets std::bad_alloc through)
// is reported as such, not as a numerical failure.
TEST(FaultTest, OutOfMemoryIsNamed) {
  RunContext::Options options;
  options.progress = nullptr;
  RunContext context(nullptr, options);
  EXPECT_EQ(context.RunGuarded([]() -> int { throw std::bad_alloc(); }), 71);
  EXPECT_EQ(context.status(), "failed: OUT_OF_MEMORY");
  EXPECT_EQ(context.RunGuarded([]() -> int { throw std::runtime_error("boom"); }), 70);
  EXPECT_EQ(context.status(), "failed: internal error: boom");
}

// 7. Hostile TOML structure is refused before toml++ sees it.
TEST(FaultTest, HostileTomlIsRefusedBeforeParsing) {
  TempDir dir("fault_toml");
  struct Row { std::string text, message; };
  const std::vector<Row> rows = {
      {"a = " + std::string(100000, '[') + std::string(100000, ']'), "nesting deeper than 32 levels"},
      {[] { std::string s = "a = "; for (int i = 0; i < 50000; ++i) s += "{b="; return s + "1" + std::string(50000, '}'); }(),
       "nesting deeper than 32 levels"},
      {[] { std::string s = "a"; for (int i = 0; i < 50000; ++i) s += ".a"; return s + " = 1"; }(),
       "dotted parts"},
      {"[" + [] { std::string s = "a"; for (int i = 0; i < 50000; ++i) s += ".a"; return s; }() + "]", "dotted parts"},
      {"# " + std::string(2 << 20, 'x'), "bytes; at most 1048576 are accepted"},
  };
  int i = 0;
  for (const Row& row : rows) {
    const std::string config = dir.File("c" + std::to_string(i++) + ".toml");
    std::ofstream(config) << row.text;
    int code = 0;
    const std::string text = Slung({"run", "sec5", "--config", config, "--out", dir.File("x.h5")}, &code);
    EXPECT_EQ(code, 65) << text.substr(0, 400);
    EXPECT_TRUE(Contains(text, row.message)) << text.substr(0, 400);
    EXPECT_LT(text.size(), 2000u);
  }
}

// 10. Errors that came late or misled.
TEST(FaultTest, EarlyAndPreciseErrors) {
  TempDir dir("fault_late");
  int code = 0;
  const std::string long_name = dir.File(std::string(250, 'a') + ".h5");  // 253 characters
  std::string text = Slung(Cat({"run", "sec5", "--out", long_name, "--t-final", "0.1"}, kKane), &code);
  EXPECT_EQ(code, 0) << text;
  EXPECT_EQ(StatusOf(long_name), "ok");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.File("")), fs::directory_iterator{}), 1);

  fs::create_directory(dir.File("cfg"));
  text = Slung({"run", "sec5", "--config", dir.File("cfg"), "--out", dir.File("x.h5")}, &code);
  EXPECT_EQ(code, 66) << text;
  EXPECT_TRUE(Contains(text, "is a directory; give a TOML file")) << text;

  const std::string piped = dir.File("piped.h5");
  text = RunCommand("bash -c " + Quote(Command({"run", "sec5", "--out", piped}) +
                                       " --config <(printf 't_final_s = 0.1\\nplant = \"kane\"\\n')"),
                    &code);
  EXPECT_EQ(code, 0) << text;
  EXPECT_EQ(StatusOf(piped), "ok");

  text = Slung({"run", "sec5", "--seed", "9223372036854775808", "--out", dir.File("x.h5")}, &code);
  EXPECT_EQ(code, 65) << text;
  EXPECT_TRUE(Contains(text, "9223372036854775808 is outside the 64-bit integer range")) << text;

  text = Slung({"run", "sec5", "--set", "controller.K0_Nspm=[" + std::string(20000, '1') + "]", "--out",
                dir.File("x.h5")}, &code);
  EXPECT_EQ(code, 65) << text.substr(0, 400);
  EXPECT_LT(text.size(), 2000u);

  // A choice value is quoted in at most 40 characters, control bytes escaped.
  const std::string choice = dir.File("choice.toml");
  std::ofstream(choice) << "plant = \"\\u001b[2J\\u0085" << std::string(2000, 'k') << "\"\n";
  text = Slung({"run", "sec5", "--config", choice, "--out", dir.File("x.h5")}, &code);
  EXPECT_EQ(code, 65) << text;
  EXPECT_TRUE(Contains(text, "plant: = \"\\x1B[2J\\x85kkkk")) << text;
  EXPECT_TRUE(Contains(text, "... (2006 bytes)\" is not one of")) << text;
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << text;
  EXPECT_LT(text.find('\n'), 190u) << text;  // the quote, then the four plant names

  const std::string evil = dir.File("evil\x1b]0;owned\x07\x1b[2J.h5");
  text = Slung(Cat({"run", "sec5", "--out", evil, "--t-final", "0.1"}, kKane), &code);
  ASSERT_EQ(code, 0) << text;
  text = Slung({"inspect", evil}, &code);
  EXPECT_EQ(code, 0) << text;
  EXPECT_EQ(text.find('\x1b'), std::string::npos);
  EXPECT_EQ(text.find('\x07'), std::string::npos);
  EXPECT_TRUE(Contains(text, "evil\\x1B]0;owned\\x07\\x1B[2J.h5")) << text;
}

// 11. Inputs that are not what they seem: a --config read error (EIO), a FIFO
// to inspect (it would block), a NaN wall limit (it would turn the limit off).
TEST(FaultTest, UnreadableAndSpecialInputsAreRefused) {
  TempDir dir("fault_inputs");
  int code = 0;
  std::string text = Slung({"run", "sec5", "--config", "/proc/self/mem", "--out", dir.File("x.h5")}, &code);
  EXPECT_EQ(code, 66) << text;
  EXPECT_TRUE(Contains(text, "config file '/proc/self/mem' could not be read (an I/O error after 0 bytes)")) << text;
  EXPECT_FALSE(fs::exists(dir.File("x.h5")));
  ASSERT_EQ(::mkfifo(dir.File("f.h5").c_str(), 0644), 0);
  text = Slung({"inspect", dir.File("f.h5")}, &code);
  EXPECT_EQ(code, 66) << text;
  EXPECT_TRUE(Contains(text, "'" + dir.File("f.h5") + "' is a FIFO; give an HDF5 file")) << text;
  text = Slung({"run", "sec5", "--out", dir.File("x.h5"), "--max-wall-s", "nan"}, &code);
  EXPECT_EQ(code, 64) << text;
  EXPECT_TRUE(Contains(text, "--max-wall-s nan: give a wall time in seconds from 0.001 to 1e9")) << text;
}

}  // namespace
}  // namespace slung::experiments

// Fault tests of the `slung` executable: one table per fault class. Each row
// checks the exit code, the message and the files left afterwards: a final
// file that opens with the right status, or none, and never a corrupt one.
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "hdf5_reader.h"
#include "hdf5_test_util.h"
#include "run_context.h"

namespace slung::experiments {
namespace {

namespace fs = std::filesystem;
using slung::testing::RunCommand;
using slung::testing::TempDir;

const std::string kSlung = SLUNG_EXECUTABLE;
const std::vector<std::string> kKane = {"--set", "plant=kane"};

std::string Quote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Command(const std::vector<std::string>& args) {
  std::string command = kSlung;
  for (const auto& a : args) command += " " + Quote(a);
  return command;
}

std::string Slung(const std::vector<std::string>& args, int* code) { return RunCommand(Command(args), code); }

std::vector<std::string> Cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

// The status of a file that must open, or "<unreadable: …>".
std::string StatusOf(const std::string& path) {
  try {
    Hdf5Reader reader(path);
    return reader.Attribute("/", "status").value_or("<none>");
  } catch (const std::exception& e) {
    return std::string("<unreadable: ") + e.what() + ">";
  }
}

pid_t Spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(kSlung.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kSlung.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool WaitForFile(const std::string& path) {
  for (int i = 0; i < 2000 && !fs::exists(path); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return fs::exists(path);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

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

// 4. Seeded random signals at set-up, mid-run and closing, single and double:
// every outcome is a final file with a status, or no file at all.
TEST(FaultTest, RandomSignalsLeaveAFileWithStatusOrNothing) {
  TempDir dir("fault_signals");
  std::mt19937 rng(20261216);
  const int signals[] = {SIGTERM, SIGINT, SIGHUP};
  int interrupted = 0, finished = 0, none = 0;
  for (int trial = 0; trial < 54; ++trial) {
    const std::string out = dir.File("s" + std::to_string(trial) + ".h5");
    const int sig = signals[trial % 3];
    const bool twice = (trial / 3) % 2 == 1;
    // Trials 0-17: 0-40 ms after the start, in set-up. The others: 0-400 ms after
    // the .partial appears, mid-run or closing (the run takes ~0.3 s), so a slow,
    // loaded machine shifts the start but not which phase the signal hits.
    const bool setup = trial < 18;
    const int delay_ms = std::uniform_int_distribution<int>(0, setup ? 40 : 400)(rng);
    const pid_t pid = Spawn({"run", "hover-perturbed", "--out", out, "--t-final", "12", "--set", "plant=kane"},
                            out + ".log");
    if (!setup) WaitForFile(out + ".partial");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, sig);
    if (twice) {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 30)(rng)));
      ::kill(pid, sig);
    }
    const int code = Wait(pid);
    const std::string log = ReadFile(out + ".log");
    SCOPED_TRACE("trial " + std::to_string(trial) + " signal " + std::to_string(sig) +
                 (twice ? " twice" : " once") + " after " + std::to_string(delay_ms) + " ms\n" + log);
    EXPECT_FALSE(fs::exists(out + ".partial"));
    if (!fs::exists(out)) {
      EXPECT_EQ(code, 128 + sig);
      ++none;
      continue;
    }
    const std::string status = StatusOf(out);
    if (status == "interrupted") {
      EXPECT_EQ(code, 128 + sig);
      ++interrupted;
    } else {
      EXPECT_EQ(status, "ok");
      EXPECT_EQ(code, 0);
      ++finished;
    }
  }
  // The seed covers every outcome.
  EXPECT_GT(interrupted, 0);
  EXPECT_GT(none + finished, 0);
}

// A third signal escalates to an immediate exit; the skeleton keeps the .partial readable.
TEST(FaultTest, ThirdSignalExitsAndLeavesReadablePartial) {
  TempDir dir("fault_third");
  const std::string out = dir.File("t.h5");
  const pid_t pid = Spawn(Cat({"run", "hover-perturbed", "--out", out, "--t-final", "200"}, kKane), out + ".log");
  ASSERT_TRUE(WaitForFile(out + ".partial"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (int i = 0; i < 3; ++i) {
    ::kill(pid, SIGTERM);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const int code = Wait(pid);
  const std::string log = ReadFile(out + ".log");
  if (fs::exists(out)) GTEST_SKIP() << "the run closed before the third signal";
  EXPECT_EQ(code, 143) << log;
  EXPECT_TRUE(Contains(log, "repeated stop signal: exiting now")) << log;
  Hdf5Reader reader(out + ".partial");
  EXPECT_TRUE(reader.IsDataset("/config"));
  EXPECT_TRUE(reader.IsDataset("/plant/payload_position"));
}

// 5. Sanity monitors and the wall limit end runaway runs with a named status.
TEST(FaultTest, MonitorsEndRunawayRuns) {
  TempDir dir("fault_monitors");
  struct Row { std::vector<std::string> args; std::string status; };
  const std::vector<Row> rows = {
      {{"--set", "monitors.tension_weight_multiple=0.01"}, "failed: DIVERGED: cable 1 tension"},
      {{"--set", "monitors.max_payload_speed_mps=0.01"}, "failed: DIVERGED: payload speed"},
      {{"--set", "monitors.max_payload_spin_radps=0.001"}, "failed: DIVERGED: payload spin"},
      {{"--set", "monitors.max_energy_excess_J=1e-9"}, "failed: DIVERGED: energy grew by"},
      {{"--set", "monitors.min_mean_step_s=1", "--set", "monitors.stall_window_s=10"},
       "failed: DIVERGED: stall: the mean step"},
      {{"--set", "monitors.min_realtime_factor=1e9", "--set", "monitors.realtime_window_s=0.1", "--t-final", "200"},
       "failed: DIVERGED: stall: "},
      {{"--max-wall-s", "0.2", "--t-final", "200"}, "failed: WALL_LIMIT"},
      {{"--set", "plant=simbody", "--set",
        "quadrotor=[{initial_cable_tip_m=[0.9, 0], initial_cable_tip_velocity_mps=[6, 0]}, {}, {}]"},
       "failed: DIVERGED: cable 1 has been below the horizontal"},
  };
  int i = 0;
  for (const Row& row : rows) {
    const std::string out = dir.File("m" + std::to_string(i++) + ".h5");
    int code = 0;
    const std::string text = Slung(Cat(Cat({"run", "hover-perturbed", "--out", out, "--t-final", "4"}, kKane), row.args), &code);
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
  text = Slung(Cat({"run", "hover-perturbed", "--out", warn, "--set", "log_period_s=1e-4", "--t-final", "100",
                    "--max-wall-s", "0.3"}, kKane), &code);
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

// 9. Two writers of one output: the second is refused; a vanished .partial fails the first.
TEST(FaultTest, ConcurrentWritersNeverLoseARunSilently) {
  TempDir dir("fault_concurrent");
  const std::string out = dir.File("c.h5");
  const pid_t first = Spawn(Cat({"run", "hover-perturbed", "--out", out, "--t-final", "100"}, kKane), out + ".log");
  ASSERT_TRUE(WaitForFile(out + ".partial"));
  int code = 0;
  const std::string text = Slung(Cat({"run", "hover-perturbed", "--out", out, "--force", "--t-final", "1"}, kKane), &code);
  EXPECT_EQ(code, 73) << text;
  EXPECT_TRUE(Contains(text, "is being written by another slung run")) << text;
  EXPECT_EQ(Wait(first), 0) << ReadFile(out + ".log");
  EXPECT_EQ(StatusOf(out), "ok");

  const std::string gone = dir.File("g.h5");
  const pid_t victim = Spawn(Cat({"run", "hover-perturbed", "--out", gone, "--t-final", "100"}, kKane), gone + ".log");
  ASSERT_TRUE(WaitForFile(gone + ".partial"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  fs::remove(gone + ".partial");
  EXPECT_EQ(Wait(victim), 74);
  EXPECT_TRUE(Contains(ReadFile(gone + ".log"), "was removed or replaced by another process")) << ReadFile(gone + ".log");
  EXPECT_FALSE(fs::exists(gone));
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

  const std::string evil = dir.File("evil\x1b]0;owned\x07\x1b[2J.h5");
  text = Slung(Cat({"run", "sec5", "--out", evil, "--t-final", "0.1"}, kKane), &code);
  ASSERT_EQ(code, 0) << text;
  text = Slung({"inspect", evil}, &code);
  EXPECT_EQ(code, 0) << text;
  EXPECT_EQ(text.find('\x1b'), std::string::npos);
  EXPECT_EQ(text.find('\x07'), std::string::npos);
  EXPECT_TRUE(Contains(text, "evil\\x1B]0;owned\\x07\\x1B[2J.h5")) << text;
}

}  // namespace
}  // namespace slung::experiments

// Fault tests of the `slung` executable under signals and concurrent writers.
// Every signal reaches the run at a known point: set-up blocked on its config
// (a FIFO), or the run held at a simulated time (SLUNG_TEST_HOLD); the random
// moments of the last trials may end any way the fault model allows.
#include <csignal>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "fault_test_util.h"

namespace slung::experiments {
namespace {

namespace fs = std::filesystem;
using namespace slung::experiments::fault;
using slung::testing::ChildEnded;
using slung::testing::kHoldSawStop;
using slung::testing::ReadAll;
using slung::testing::TempDir;
using slung::testing::WaitChild;
using slung::testing::WaitForHold;
using slung::testing::WaitForLog;
using slung::testing::WaitUntil;

enum class Phase { kSetUp, kHeld, kAnyTime };

// Opens the write end of `fifo` once the child reads it (so it is blocked in set-up).
int OpenWhenRead(const std::string& fifo, pid_t pid) {
  int fd = -1;
  WaitUntil([&] { return (fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK)) >= 0; }, pid);
  return fd;
}

// One trial: the outcome a held trial must have, any allowed one otherwise.
struct Trial {
  Phase phase;
  int signal;
  bool twice;
  double hold_s;    // kHeld: the simulated time of the hold
  int delay_ms;     // kAnyTime: after the .partial appears
  int between_ms;   // kAnyTime, twice: between the two signals
};

// Runs `trial`; returns "none", "interrupted" or "ok" (after checking the exit code).
std::string RunTrial(const Trial& trial, const std::string& out) {
  std::vector<std::string> args = Cat({"run", "hover-perturbed", "--out", out, "--t-final", "12"}, kKane);
  const std::string fifo = out + ".toml", hold = out + ".hold";
  if (trial.phase == Phase::kSetUp) {
    EXPECT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    args = Cat(args, {"--config", fifo});
  }
  const pid_t pid = Spawn(args, out + ".log",
                          trial.phase == Phase::kHeld ? std::to_string(trial.hold_s) + ":" + hold : "");
  const int config_fd = trial.phase == Phase::kSetUp ? OpenWhenRead(fifo, pid) : -1;
  if (trial.phase == Phase::kHeld) EXPECT_TRUE(WaitForHold(hold, pid));
  if (trial.phase == Phase::kAnyTime) {
    WaitUntil([&] { return fs::exists(out + ".partial") || fs::exists(out); }, pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(trial.delay_ms));
  }
  ::kill(pid, trial.signal);
  if (trial.twice) {
    std::this_thread::sleep_for(std::chrono::milliseconds(trial.between_ms));
    ::kill(pid, trial.signal);
  }
  if (config_fd >= 0) ::close(config_fd);  // an empty config: set-up goes on and sees the stop
  if (trial.phase == Phase::kHeld) {
    EXPECT_TRUE(WaitForLog(out + ".log", kHoldSawStop, pid));
    fs::remove(hold);
  }
  const int code = WaitChild(pid);
  EXPECT_FALSE(fs::exists(out + ".partial"));
  if (!fs::exists(out)) {
    EXPECT_EQ(code, 128 + trial.signal);
    return "none";
  }
  const std::string status = StatusOf(out);
  if (status == "interrupted") {
    EXPECT_EQ(code, 128 + trial.signal);
  } else {
    EXPECT_EQ(status, "ok");
    EXPECT_EQ(code, 0);
  }
  return status;
}

// 4. Seeded signals (TERM, INT, HUP; once or twice): blocked in set-up (no
// file), held mid-run (status interrupted), and at a random moment after the
// .partial appears: every outcome is a final file with a status, or no file.
TEST(FaultTest, RandomSignalsLeaveAFileWithStatusOrNothing) {
  TempDir dir("fault_signals");
  std::mt19937 rng(20261216);
  const int signals[] = {SIGTERM, SIGINT, SIGHUP};
  int none = 0, interrupted = 0;
  for (int i = 0; i < 54; ++i) {
    const Phase phase = i < 18 ? Phase::kSetUp : i < 36 ? Phase::kHeld : Phase::kAnyTime;
    const Trial trial{phase,
                      signals[i % 3],
                      (i / 3) % 2 == 1,
                      std::uniform_real_distribution<double>(0.0, 11.0)(rng),
                      std::uniform_int_distribution<int>(0, 400)(rng),
                      std::uniform_int_distribution<int>(0, 30)(rng)};
    const std::string out = dir.File("s" + std::to_string(i) + ".h5");
    SCOPED_TRACE("trial " + std::to_string(i) + " signal " + std::to_string(trial.signal) +
                 (trial.twice ? " twice" : " once") + "\n" + ReadAll(out + ".log"));
    const std::string outcome = RunTrial(trial, out);
    if (phase == Phase::kSetUp) EXPECT_EQ(outcome, "none");
    if (phase == Phase::kHeld) EXPECT_EQ(outcome, "interrupted");
    none += outcome == "none" ? 1 : 0;
    interrupted += outcome == "interrupted" ? 1 : 0;
  }
  EXPECT_GE(none, 18);
  EXPECT_GE(interrupted, 18);
}

// A third signal escalates to an immediate exit; the .partial stays readable
// with every row up to the hold (the hold flushed it).
TEST(FaultTest, ThirdSignalExitsAndLeavesReadablePartial) {
  TempDir dir("fault_third");
  const std::string out = dir.File("t.h5"), log = out + ".log", hold = dir.File("hold");
  const pid_t pid = Spawn(Cat({"run", "hover-perturbed", "--out", out, "--t-final", "20"}, kKane), log, "5:" + hold);
  ASSERT_TRUE(WaitForHold(hold, pid)) << ReadAll(log);
  // Each signal once the last was handled: two pending signals of one kind merge.
  ::kill(pid, SIGTERM);
  ASSERT_TRUE(WaitForLog(log, kHoldSawStop, pid)) << ReadAll(log);
  ::kill(pid, SIGTERM);
  // Within the 5 s grace period the second is only noted; later it exits at once.
  WaitForLog(log, "stop already requested", pid);
  if (!ChildEnded(pid)) ::kill(pid, SIGTERM);
  EXPECT_EQ(WaitChild(pid), 143) << ReadAll(log);
  EXPECT_TRUE(Contains(ReadAll(log), "repeated stop signal: exiting now")) << ReadAll(log);
  EXPECT_FALSE(fs::exists(out));
  Hdf5Reader reader(out + ".partial");
  EXPECT_FALSE(reader.Attribute("/", "status").has_value());
  EXPECT_TRUE(reader.IsDataset("/config"));
  EXPECT_TRUE(reader.IsDataset("/plant/payload_position"));
  const std::vector<double> t = reader.ReadDoubles("/plant/t");
  ASSERT_FALSE(t.empty());
  EXPECT_GE(t.back(), 4.9);
  EXPECT_LE(t.back(), 5.1);
}

// 9. Two writers of one output: the second is refused; a vanished .partial fails the first.
TEST(FaultTest, ConcurrentWritersNeverLoseARunSilently) {
  TempDir dir("fault_concurrent");
  const std::string out = dir.File("c.h5"), hold = dir.File("hold");
  const pid_t first = Spawn(Cat({"run", "hover-perturbed", "--out", out, "--t-final", "10"}, kKane), out + ".log",
                            "1:" + hold);
  ASSERT_TRUE(WaitForHold(hold, first)) << ReadAll(out + ".log");
  int code = 0;
  const std::string text = Slung(Cat({"run", "hover-perturbed", "--out", out, "--force", "--t-final", "1"}, kKane), &code);
  EXPECT_EQ(code, 73) << text;
  EXPECT_TRUE(Contains(text, "is being written by another slung run")) << text;
  fs::remove(hold);
  EXPECT_EQ(WaitChild(first), 0) << ReadAll(out + ".log");
  EXPECT_EQ(StatusOf(out), "ok");

  const std::string gone = dir.File("g.h5"), hold2 = dir.File("hold2");
  const pid_t victim = Spawn(Cat({"run", "hover-perturbed", "--out", gone, "--t-final", "10"}, kKane), gone + ".log",
                             "1:" + hold2);
  ASSERT_TRUE(WaitForHold(hold2, victim)) << ReadAll(gone + ".log");
  fs::remove(gone + ".partial");
  fs::remove(hold2);
  EXPECT_EQ(WaitChild(victim), 74);
  EXPECT_TRUE(Contains(ReadAll(gone + ".log"), "was removed or replaced by another process")) << ReadAll(gone + ".log");
  EXPECT_FALSE(fs::exists(gone));
}

}  // namespace
}  // namespace slung::experiments

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "exit_codes.h"
#include "hdf5_reader.h"
#include "child_test_util.h"
#include "hdf5_test_util.h"

namespace slung::experiments {
namespace {

namespace fs = std::filesystem;
using slung::testing::RunCommand;
using slung::testing::TempDir;
using slung::testing::WaitChild;
using slung::testing::WaitForHold;
using slung::testing::WaitForLog;

const std::string kSlung = SLUNG_EXECUTABLE;

std::string Quote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs slung with `args`; returns stdout+stderr and the exit code.
std::string Slung(const std::vector<std::string>& args, int* code) {
  std::string command = kSlung;
  for (const auto& a : args) command += " " + Quote(a);
  return RunCommand(command, code);
}

// Starts slung with `args` (stdout/stderr to `log`), held at `hold` ("T:PATH") if given.
pid_t Spawn(const std::vector<std::string>& args, const std::string& log, const std::string& hold = "") {
  return slung::testing::SpawnChild(kSlung, args, log, hold);
}

bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

// An existing output is refused with 73 and left untouched; --force replaces it.
TEST(SlungCliTest, ExistingOutputRefusedWithoutForce) {
  TempDir dir("cli_exists");
  const std::string out = dir.File("run.h5");
  std::ofstream(out) << "precious";
  int code = 0;
  const std::string text = Slung({"run", "demo", "--out", out, "--t-final", "0.1"}, &code);
  EXPECT_EQ(code, 73) << text;
  EXPECT_TRUE(Contains(text, "already exists; pass --force")) << text;
  std::ifstream in(out);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "precious");
  Slung({"run", "demo", "--out", out, "--t-final", "0.1", "--force"}, &code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(Hdf5Reader(out).Attribute("/", "status").value(), "ok");
}

// `slung --help` names every exit code of exit_codes.h with its meaning.
TEST(SlungCliTest, HelpListsEveryExitCode) {
  int code = -1;
  const std::string text = Slung({"--help"}, &code);
  EXPECT_EQ(code, 0) << text;
  for (const exit_code::Meaning& m : exit_code::kMeanings) {
    EXPECT_TRUE(Contains(text, std::to_string(m.code) + " " + m.text)) << m.code << "\n" << text;
  }
}

// An unknown key exits 65 naming the key and listing the valid ones; nothing is written.
TEST(SlungCliTest, UnknownKeyIsDataError) {
  TempDir dir("cli_unknown");
  const std::string out = dir.File("run.h5");
  int code = 0;
  const std::string text = Slung({"run", "demo", "--out", out, "--set", "pendulum.lenght_m=2"}, &code);
  EXPECT_EQ(code, 65) << text;
  EXPECT_TRUE(Contains(text, "unknown key 'pendulum.lenght_m'")) << text;
  EXPECT_TRUE(Contains(text, "pendulum.length_m")) << text;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

// NaN values exit 65 naming the key, from --set and from --t-final.
TEST(SlungCliTest, NanIsDataError) {
  TempDir dir("cli_nan");
  const std::string out = dir.File("run.h5");
  int code = 0;
  std::string text = Slung({"run", "demo", "--out", out, "--set", "controller.kp=nan"}, &code);
  EXPECT_EQ(code, 65) << text;
  EXPECT_TRUE(Contains(text, "'controller.kp' = nan is not a finite number")) << text;
  text = Slung({"run", "demo", "--out", out, "--t-final", "nan"}, &code);
  EXPECT_EQ(code, 65) << text;
  EXPECT_TRUE(Contains(text, "'t_final_s' = nan")) << text;
}

// A missing --config file exits 66.
TEST(SlungCliTest, MissingConfigFileIsNoInput) {
  TempDir dir("cli_noconfig");
  int code = 0;
  const std::string text =
      Slung({"run", "demo", "--out", dir.File("run.h5"), "--config", dir.File("none.toml")}, &code);
  EXPECT_EQ(code, 66) << text;
  EXPECT_TRUE(Contains(text, "none.toml' does not exist")) << text;
}

// A missing output directory exits 74; usage mistakes exit 64.
TEST(SlungCliTest, IoAndUsageErrors) {
  TempDir dir("cli_io");
  int code = 0;
  std::string text = Slung({"run", "demo", "--out", dir.File("missing/run.h5")}, &code);
  EXPECT_EQ(code, 74) << text;
  text = Slung({"run", "nosuch", "--out", dir.File("run.h5")}, &code);
  EXPECT_EQ(code, 64) << text;
  EXPECT_TRUE(Contains(text, "available: ")) << text;
  text = Slung({"run", "demo", "--out", dir.File("run.h5"), "--set", "oops"}, &code);
  EXPECT_EQ(code, 64) << text;
  text = Slung({"run", "demo"}, &code);
  EXPECT_EQ(code, 64) << text;
}

// SIGINT ends the run: exit 130, a readable file under the final name with status "interrupted".
TEST(SlungCliTest, SigintClosesFileAsInterrupted) {
  TempDir dir("cli_sigint");
  const std::string out = dir.File("run.h5");
  const std::string hold = dir.File("hold");
  const pid_t pid = Spawn({"run", "demo", "--out", out, "--t-final", "1000"}, dir.File("log"), "3:" + hold);
  ASSERT_TRUE(WaitForHold(hold, pid));
  ::kill(pid, SIGINT);
  ASSERT_TRUE(WaitForLog(dir.File("log"), slung::testing::kHoldSawStop, pid));
  fs::remove(hold);
  EXPECT_EQ(WaitChild(pid), 130);
  ASSERT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".partial"));
  Hdf5Reader reader(out);
  EXPECT_EQ(reader.Attribute("/", "status").value(), "interrupted");
  const auto rows = reader.Shape("/pendulum/t")[0];
  EXPECT_GT(rows, 1u);
  EXPECT_EQ(reader.Shape("/pendulum/angle")[0], rows);
  EXPECT_LT(reader.ReadDoubles("/pendulum/t").back(), 1000.0);
}

// SIGTERM is handled like SIGINT, with exit 143.
TEST(SlungCliTest, SigtermClosesFileAsInterrupted) {
  TempDir dir("cli_sigterm");
  const std::string out = dir.File("run.h5");
  const std::string hold = dir.File("hold");
  const pid_t pid = Spawn({"run", "demo", "--out", out, "--t-final", "1000"}, dir.File("log"), "3:" + hold);
  ASSERT_TRUE(WaitForHold(hold, pid));
  ::kill(pid, SIGTERM);
  ASSERT_TRUE(WaitForLog(dir.File("log"), slung::testing::kHoldSawStop, pid));
  fs::remove(hold);
  EXPECT_EQ(WaitChild(pid), 143);
  EXPECT_EQ(Hdf5Reader(out).Attribute("/", "status").value(), "interrupted");
}

// SIGKILL never leaves a file under the final name; the .partial holds the flushed rows.
TEST(SlungCliTest, SigkillLeavesOnlyRecoverablePartial) {
  TempDir dir("cli_sigkill");
  const std::string out = dir.File("run.h5");
  const std::string hold = dir.File("hold");
  const pid_t pid = Spawn({"run", "demo", "--out", out, "--t-final", "1000"}, dir.File("log"), "3:" + hold);
  ASSERT_TRUE(WaitForHold(hold, pid));  // the hold flushed every row up to t = 3 s
  ::kill(pid, SIGKILL);
  EXPECT_EQ(WaitChild(pid), 128 + SIGKILL);
  EXPECT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(out + ".partial"));
  Hdf5Reader reader(out + ".partial");
  EXPECT_FALSE(reader.Attribute("/", "status").has_value());
  EXPECT_GT(reader.Shape("/pendulum/t")[0], 100u);
  int code = 0;
  std::string text = Slung({"inspect", out + ".partial"}, &code);
  EXPECT_EQ(code, 0) << text;
  EXPECT_TRUE(Contains(text, "INCOMPLETE RUN")) << text;
  EXPECT_TRUE(Contains(text, "/pendulum: ")) << text;
  EXPECT_TRUE(Contains(text, " complete rows, t = 0 .. ")) << text;
  text = Slung({"inspect", out}, &code);
  EXPECT_EQ(code, 66) << text;
  EXPECT_TRUE(Contains(text, ".partial' exists")) << text;
}

// The /config of a run, saved and passed back with --config, reproduces the run exactly.
TEST(SlungCliTest, SavedConfigReproducesRun) {
  TempDir dir("cli_repro");
  const std::string first = dir.File("first.h5");
  const std::string second = dir.File("second.h5");
  int code = 0;
  std::string text = Slung({"run", "demo", "--out", first, "--t-final", "3", "--seed", "7", "--set",
                            "pendulum.initial_angle_noise_rad=0.2", "--set", "controller.kp=35"},
                           &code);
  ASSERT_EQ(code, 0) << text;
  const std::string config = Hdf5Reader(first).ReadText("/config");
  const std::string config_path = dir.File("saved.toml");
  std::ofstream(config_path) << config;
  text = Slung({"run", "demo", "--out", second, "--config", config_path}, &code);
  ASSERT_EQ(code, 0) << text;
  Hdf5Reader a(first), b(second);
  EXPECT_EQ(b.ReadText("/config"), config);
  EXPECT_EQ(a.Attribute("/", "seed").value(), "7");
  EXPECT_EQ(b.Attribute("/", "seed").value(), "7");
  EXPECT_EQ(a.Shape("/pendulum/angle"), (std::vector<std::uint64_t>{301, 1}));
  EXPECT_EQ(a.ReadDoubles("/pendulum/angle"), b.ReadDoubles("/pendulum/angle"));
  EXPECT_EQ(a.ReadDoubles("/controller/torque_Nm"), b.ReadDoubles("/controller/torque_Nm"));
  // The seed matters: another seed draws another initial angle.
  const std::string third = dir.File("third.h5");
  Slung({"run", "demo", "--out", third, "--config", config_path, "--seed", "8"}, &code);
  ASSERT_EQ(code, 0);
  EXPECT_NE(Hdf5Reader(third).ReadDoubles("/pendulum/angle")[0], a.ReadDoubles("/pendulum/angle")[0]);
}

// inspect lists status, attributes and dataset shapes; h5py reads the same file.
TEST(SlungCliTest, InspectAndH5pyReadDemoOutput) {
  TempDir dir("cli_inspect");
  const std::string out = dir.File("run.h5");
  int code = 0;
  Slung({"run", "demo", "--out", out, "--t-final", "2", "--set", "logging.period_s=0.02"}, &code);
  ASSERT_EQ(code, 0);
  std::string text = Slung({"inspect", out}, &code);
  EXPECT_EQ(code, 0) << text;
  EXPECT_TRUE(Contains(text, "status: ok")) << text;
  EXPECT_TRUE(Contains(text, "experiment: demo")) << text;
  EXPECT_TRUE(Contains(text, "/pendulum/angle: float64 (101, 1)  units: rad")) << text;
  EXPECT_TRUE(Contains(text, "/controller/torque_Nm: float64 (201, 1)  units: N*m")) << text;
  EXPECT_FALSE(Contains(text, "INCOMPLETE")) << text;
  text = RunCommand("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + out +
                        "', 'r'); print(f.attrs['status'], f['pendulum/angle'].shape, "
                        "f['pendulum/t'][100], f['pendulum/angle'].attrs['units'])\"",
                    &code);
  EXPECT_EQ(code, 0) << text;
  EXPECT_EQ(text, "ok (101, 1) 2.0 rad\n");
}

// An integrator failure exits 3 and closes the file with status "failed: <flag> at t = …".
TEST(SlungCliTest, NumericalFailureIsExit3WithFailedStatus) {
  TempDir dir("cli_failure");
  const std::string out = dir.File("run.h5");
  int code = 0;
  const std::string text =
      Slung({"run", "demo", "--out", out, "--set", "simulator.accuracy=1e-18"}, &code);
  EXPECT_EQ(code, 3) << text;
  ASSERT_TRUE(fs::exists(out)) << text;
  const std::string status = Hdf5Reader(out).Attribute("/", "status").value();
  EXPECT_EQ(status.rfind("failed: CV_TOO_MUCH_ACC at t = 0 s", 0), 0u) << status;
  EXPECT_TRUE(Contains(text, status)) << text;
}

// --timing prints simulator statistics as key: value lines.
TEST(SlungCliTest, TimingPrintsStatistics) {
  TempDir dir("cli_timing");
  int code = 0;
  const std::string text =
      Slung({"run", "demo", "--out", dir.File("run.h5"), "--t-final", "1", "--timing"}, &code);
  EXPECT_EQ(code, 0) << text;
  for (const char* key : {"\nsteps: ", "\nrhs_evaluations: ", "\nwall_time_s: ",
                          "\nrealtime_factor: ", "\ndiscrete_updates: 101\n"}) {
    EXPECT_TRUE(Contains("\n" + text, key)) << key << " missing in\n" << text;
  }
}

}  // namespace
}  // namespace slung::experiments

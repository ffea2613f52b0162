// A run whose integration fails exits with 3 and leaves a complete, readable
// file under its final name: status "failed: FLAG at t = T s: reason" and
// every logged row up to T.
//
// Provocations (hover-perturbed, existing keys only):
//  - Kane plant, open_loop.thrust_factor = 0.01: the quads fall onto the
//    payload, cable 1 swings to the horizontal and the reduced model's
//    validity limit |r_j| < l_j stops CVODE at t ≈ 2.71 s.
//  - Simbody plant, open_loop.thrust_factor = 1e6: the state blows up and
//    Simbody throws on a NaN inertia at t ≈ 0.11 s.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hdf5_reader.h"
#include "hdf5_test_util.h"

namespace slung::experiments {
namespace {

namespace fs = std::filesystem;
using slung::testing::RunCommand;
using slung::testing::TempDir;

const std::string kSlung = SLUNG_BINARY;
constexpr double kLogPeriod_s = 0.01;  // hover-perturbed's default log_period_s

struct Failure {
  int exit_code = 0;
  std::string log;
  std::string status;
  double t_fail_s = NAN;
};

// Runs hover-perturbed with `sets` into `out` and reads the status back.
Failure RunFailing(const std::string& out, const std::string& sets) {
  Failure f;
  f.log = RunCommand(kSlung + " run hover-perturbed --out '" + out + "' --t-final 5 " + sets,
                     &f.exit_code);
  if (!fs::exists(out)) return f;
  f.status = Hdf5Reader(out).Attribute("/", "status").value_or("");
  const size_t at = f.status.find(" at t = ");
  if (at != std::string::npos) f.t_fail_s = std::strtod(f.status.c_str() + at + 8, nullptr);
  return f;
}

// Every dataset of /plant and /disturbance has one row per entry of its
// group's time vector, and that vector ends within one log period before t_fail.
void ExpectRowsUpToFailure(const std::string& out, double t_fail_s) {
  const Hdf5Reader reader(out);
  for (const std::string group : {"/plant", "/disturbance"}) {
    const std::vector<double> t = reader.ReadDoubles(group + "/t");
    ASSERT_GE(t.size(), 2u) << group;
    EXPECT_EQ(t.front(), 0.0) << group;
    EXPECT_LE(t.back(), t_fail_s) << group;
    EXPECT_GT(t.back(), t_fail_s - kLogPeriod_s - 1e-9) << group;
    for (const auto& object : reader.ListObjects()) {
      if (!object.is_dataset || object.path.rfind(group + "/", 0) != 0) continue;
      EXPECT_EQ(reader.Shape(object.path).at(0), t.size()) << object.path;
    }
  }
}

// h5py (the analysis side) opens the file and sees the same status and rows.
void ExpectH5pyReads(const std::string& out, const std::string& status) {
  int code = 0;
  const std::string printed = RunCommand(
      "/usr/bin/python3 -c \"import h5py, sys; f = h5py.File(sys.argv[1], 'r'); "
      "s = f.attrs['status']; s = s.decode() if isinstance(s, bytes) else s; "
      "print(s.split(' at t = ')[0]); print(f['/plant/payload_position'].shape[0] == "
      "f['/plant/t'].shape[0])\" '" + out + "'",
      &code, /*merge_stderr=*/false);
  ASSERT_EQ(code, 0) << printed;
  EXPECT_EQ(printed, status.substr(0, status.find(" at t = ")) + "\nTrue\n");
}

// The Kane model stops at its validity limit |r_j| >= l_j: CVODE fails, the
// status names the flag, the time and the cable, and the rows reach the failure.
TEST(IntegratorFailureTest, KaneCableAtHorizontalFailsWithStatus) {
  TempDir dir("integrator_failure_kane");
  const std::string out = dir.File("kane.h5");
  const Failure f = RunFailing(out, "--set plant=kane --set open_loop.thrust_factor=0.01");
  EXPECT_EQ(f.exit_code, 3) << f.log;
  ASSERT_TRUE(fs::exists(out)) << f.log;
  EXPECT_FALSE(fs::exists(out + ".partial"));
  EXPECT_EQ(f.status.rfind("failed: CV_", 0), 0u) << f.status;
  EXPECT_NE(f.status.find("cable 1: |r_j| = "), std::string::npos) << f.status;
  EXPECT_NE(f.status.find(">= l_j = 0.98 m"), std::string::npos) << f.status;
  ASSERT_TRUE(std::isfinite(f.t_fail_s)) << f.status;
  EXPECT_GT(f.t_fail_s, 1.0);
  EXPECT_LT(f.t_fail_s, 5.0);
  EXPECT_NE(f.log.find("slung: failed: CV_"), std::string::npos) << f.log;
  ExpectRowsUpToFailure(out, f.t_fail_s);
  // The last logged cable tip of quad 1 is near the horizontal (|r_1| close to l_1 = 0.98 m).
  const std::vector<double> tip = Hdf5Reader(out).ReadDoubles("/plant/cable_tip");
  const size_t last = tip.size() - 6;  // rows of 3 quads × (x, y)
  EXPECT_GT(std::hypot(tip[last], tip[last + 1]), 0.95);
  ExpectH5pyReads(out, f.status);
}

// A Simbody constraint-formulation state that blows up under a huge thrust
// ends the run with 3 and a "failed: … at t = …" status; the file keeps the
// rows before the blow-up. (The tree formulation, without a constraint to
// violate, integrates the same thrust to t_final.)
TEST(IntegratorFailureTest, SimbodyBlowUpFailsWithStatus) {
  TempDir dir("integrator_failure_simbody");
  const std::string out = dir.File("simbody.h5");
  const Failure f = RunFailing(out, "--set plant=simbody-constraint --set open_loop.thrust_factor=1e6"
                                   // the sanity monitors would stop it first (FaultTest)
                                   " --set monitors.tension_weight_multiple=0 --set monitors.max_payload_speed_mps=0"
                                   " --set monitors.max_payload_spin_radps=0 --set monitors.max_energy_excess_J=0");
  EXPECT_EQ(f.exit_code, 3) << f.log;
  ASSERT_TRUE(fs::exists(out)) << f.log;
  EXPECT_FALSE(fs::exists(out + ".partial"));
  EXPECT_EQ(f.status.rfind("failed: ", 0), 0u) << f.status;
  ASSERT_TRUE(std::isfinite(f.t_fail_s)) << f.status;
  EXPECT_GT(f.t_fail_s, 0.0);
  EXPECT_LT(f.t_fail_s, 1.0);
  ExpectRowsUpToFailure(out, f.t_fail_s);
  // The logged payload rows are finite (the failure is caught before a NaN row is written).
  for (double v : Hdf5Reader(out).ReadDoubles("/plant/payload_position")) {
    ASSERT_TRUE(std::isfinite(v));
  }
  ExpectH5pyReads(out, f.status);
}

}  // namespace
}  // namespace slung::experiments

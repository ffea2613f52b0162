#include "check_gains_command.h"

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "config_builder.h"
#include "experiment_registry.h"
#include "hdf5_test_util.h"

namespace slung::experiments {
namespace {

using control::stability::Theorem1Report;
using slung::testing::TempDir;

// The hand case of tests/control/theorem1_test.cc as a sec5 configuration:
// every condition holds; max |b_j| = 0.1 + 2·0.02 = 0.14 N.
const char* kHandCase = R"(
[payload]
mass_kg = 1.2
inertia_kgm2 = [0.4, 0.4, 0.4]
[[quadrotor]]
mass_kg = 1.5
anchor_m = [1.0, 0.0, 0.0]
cable_length_m = 0.5
[[quadrotor]]
mass_kg = 1.5
anchor_m = [-0.5, 0.8660254037844386, 0.0]
cable_length_m = 0.5
[[quadrotor]]
mass_kg = 1.5
anchor_m = [-0.5, -0.8660254037844386, 0.0]
cable_length_m = 0.5
[controller]
K0_Nspm = [0.05, 0.05, 0.05]
k_L_per_s = 1.0
k_v_per_s = [0.01, 0.01, 0.01]
k_p_per_s = 0.025
k_r1 = 0.15
k_Omega = 0.04
k_r_per_s = [0.01, 0.01, 0.01]
k_r2 = 0.4
lambda_1_per_s = 0.2
lambda_2_per_s = 0.7
[estimator]
lambda_T_per_s = 1.0
lambda_R_per_s = 1.0
kappa_per_s = 2.0
[stability]
k_F1 = 0.8
k_F2 = 1.25
c_T = 1e4
c_R = 1e4
c_j = 1e4
delta_r = 1.05
delta_omega_radps = 0.05
theta_d_deg = 2.0
disturbance = "given"
delta_T_bound_N = 0.1
delta_R_bound_Nm = 0.02
)";

struct CliResult {
  int code = 0;
  std::string out, err;
};

CliResult CheckGainsCli(CheckGainsOptions o) {
  std::ostringstream out, err;
  CliResult r;
  r.code = RunCheckGains(o, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

CheckGainsOptions HandOptions(const TempDir& dir) {
  const std::string file = dir.File("hand.toml");
  std::ofstream(file) << kHandCase;
  CheckGainsOptions o;
  o.experiment = "sec5";
  o.config_file = file;
  return o;
}

Theorem1Report Evaluate(const std::string& experiment, const std::vector<std::string>& sets) {
  ConfigBuilder b(ExperimentRegistry::Global().Find(experiment)->DefaultConfig());
  for (const auto& s : sets) b.Set(s);
  EXPECT_TRUE(b.Errors().empty());
  std::vector<std::string> problems;
  const Theorem1Report r = CheckGains(b.config(), &problems);
  EXPECT_TRUE(problems.empty()) << problems.front();
  return r;
}

std::map<std::string, double> Values(const Theorem1Report& r) {
  std::map<std::string, double> m;
  for (const auto& c : r.conditions) m[c.name] = c.value;
  for (const auto& q : r.quantities) m[q.name] = q.value;
  return m;
}

TEST(FindFeasibleIntervalsTest, BracketsKnownBoundaries) {
  std::vector<double> grid;
  for (int i = 0; i <= 100; ++i) grid.push_back(1e-2 * std::pow(1e5, i / 100.0));
  int calls = 0;
  auto in = [&calls](double x) { ++calls; return (x >= 2.0 && x <= 5.0) || x >= 300.0; };
  const auto found = FindFeasibleIntervals(in, grid, /*log_scale=*/true, 1e-6);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_GE(found[0].lower, 2.0);
  EXPECT_LE(found[0].lower, 2.0 * (1 + 1e-6));
  EXPECT_LE(found[0].upper, 5.0);
  EXPECT_GE(found[0].upper, 5.0 * (1 - 1e-6));
  EXPECT_FALSE(found[0].lower_at_search_limit || found[0].upper_at_search_limit);
  EXPECT_NEAR(found[1].lower, 300.0, 300.0 * 1e-6);
  EXPECT_TRUE(found[1].upper_at_search_limit);
  EXPECT_EQ(found[1].upper, 1e3);
  EXPECT_LT(calls, 101 + 3 * 30);  // bisection, not a finer scan
}

TEST(CheckGainsTest, FindBracketsEpsilonBoundOfHandCase) {
  // Eq. (58) row: max |b_j| <= eps m_p g, so eps >= 0.14/(1.2 g) exactly.
  TempDir dir("gains_find");
  CheckGainsOptions o = HandOptions(dir);
  o.find_key = "stability.epsilon";
  o.json = true;
  const CliResult r = CheckGainsCli(o);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("\"lower\": ([0-9.e+-]+), \"upper\": ([0-9.e+-]+)"))) << r.out;
  const double lower = std::stod(m[1]);
  const double expected = 0.14 / (1.2 * 9.81);
  EXPECT_GE(lower, expected);
  EXPECT_LE(lower, expected * (1 + 1e-6));
  EXPECT_LT(std::stod(m[2]), 1.0);  // the Eq. (57) block fails before the config's eps < 1
}

TEST(CheckGainsTest, HandCaseHoldsExitZero) {
  TempDir dir("gains_hand");
  const CliResult r = CheckGainsCli(HandOptions(dir));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("all 29 conditions hold"), std::string::npos) << r.out;
}

TEST(CheckGainsTest, Tables1And2FailOnlyHKjWhateverTheBounds) {
  const auto v = Values(Evaluate("sec5", {}));
  // docs/equations.md §10: Eq. (26) left sides for Table 4's constant disturbances, and the minima.
  EXPECT_NEAR(v.at("Eq. (26) j = 1"), 6.8847, 1e-4);
  EXPECT_NEAR(v.at("Eq. (26) j = 2"), 7.4072, 1e-4);
  EXPECT_NEAR(v.at("Eq. (26) j = 3"), 6.3041, 1e-4);
  EXPECT_NEAR(v.at("Eq. (26) min 4 lambda_1 k_r1 m_p j = 1"), 0.416, 1e-12);
  EXPECT_NEAR(v.at("Eq. (26) min 4 lambda_2 k_r2 sigma_j^2 j = 2"), 0.5437, 1e-4);
  EXPECT_LT(v.at("H_K,j > 0 (Eq. 57) j = 1"), 0.0);
  // The minor that contains no analysis constant: 1.69 (0.1·0.2 − 0.34²/4) < 0.
  EXPECT_NEAR(v.at("H_P minor on (e_v, R_1) = m_p^2 (k_p k_r1 - (k_v + k_p)^2/4)"), 1.69 * (0.02 - 0.0289), 1e-12);
  // No analysis constant changes it: H_K,j still fails at extreme bounds.
  const auto w = Values(Evaluate("sec5", {"stability.k_F1=1000", "stability.delta_omega_radps=1e-6",
                                          "stability.delta_r=1.000001", "stability.theta_d_deg=1e-3",
                                          "stability.c_T=1e9", "stability.c_R=1e9", "stability.c_j=1e9"}));
  EXPECT_LT(w.at("H_K,j > 0 (Eq. 57) j = 1"), 0.0);
}

TEST(CheckGainsTest, PerAxisGainsFailScalarRow) {
  const Theorem1Report r = Evaluate("sec6-position", {});
  EXPECT_EQ(r.conditions.front().name, "Theorem 1 scalar gains: K_0, k_v, k_r axis spread");
  EXPECT_FALSE(r.conditions.front().holds);
  // The largest relative spread: k_v = diag(0.24, 0.24, 0.7).
  EXPECT_NEAR(r.conditions.front().value, (0.7 - 0.24) / 0.7, 1e-12);
  EXPECT_TRUE(Evaluate("sec5", {}).conditions.front().holds);
}

TEST(CheckGainsTest, CollinearAnchorsAreAFailedRowExitOne) {
  TempDir dir("gains_collinear");
  CheckGainsOptions o = HandOptions(dir);
  o.sets = {"quadrotor=[{anchor_m=[1.0,0.0,0.0]},{anchor_m=[-1.0,0.0,0.0]},{anchor_m=[0.0,0.0,0.0]}]"};
  const CliResult r = CheckGainsCli(o);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(Eq\. \(11\) rank\(D\) = 3 +2 += 3 +NO)"))) << r.out;
  EXPECT_NE(r.out.find("H_K,j > 0 (Eq. 57) j = 3"), std::string::npos) << r.out;
}

TEST(CheckGainsTest, MalformedStabilityTableIsExit65NamingKeyValueAndFix) {
  TempDir dir("gains_bad");
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"stability.delta_r=0.9",
       "stability.delta_r: = 0.9; it must be > 1 (Remark 1: theta_max = arccos(1/delta_r)); e.g. 1.2"},
      {"stability.theta_d_deg=95",
       "stability.theta_d_deg: = 95 deg; the equilibrium cable angle bound must be in (0, 90) deg"},
      {"stability.epsilon=1",
       "stability.epsilon: = 1; it must be in (0, 1) (Eq. 58: |b_hat_j| <= epsilon m_p g, below the payload weight)"},
      {"stability.k_F1=-2", "stability.k_F1: = -2 (dimensionless); it must be > 0"},
      {"stability.delta_T_bound_N=-1", "stability.delta_T_bound_N: = -1 N; it must be >= 0"},
      {"stability.disturbance=table4", "stability.disturbance: = \"table4\" is not one of \"scenario\", \"given\""},
      {"stability.nope=1", "stability.nope"},
  };
  for (const auto& [set, message] : rows) {
    CheckGainsOptions o = HandOptions(dir);
    o.sets = {set};
    const CliResult r = CheckGainsCli(o);
    EXPECT_EQ(r.code, 65) << set << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << set << "\n" << r.err;
  }
}

TEST(CheckGainsTest, UsageErrors) {
  CheckGainsOptions o;
  o.experiment = "demo";
  CliResult r = CheckGainsCli(o);
  EXPECT_EQ(r.code, 64);
  EXPECT_NE(r.err.find("experiment 'demo' has no path-following controller"), std::string::npos) << r.err;
  o.experiment = "sec5";
  o.find_key = "stability.no_such_key";
  r = CheckGainsCli(o);
  EXPECT_EQ(r.code, 64);
  EXPECT_NE(r.err.find("--find stability.no_such_key: not a numeric key of sec5"), std::string::npos) << r.err;
  o.find_key = "stability.disturbance";
  EXPECT_EQ(CheckGainsCli(o).code, 64);
  o.find_key.clear();
  o.config_file = "/nonexistent/x.toml";
  EXPECT_EQ(CheckGainsCli(o).code, 66);
}

TEST(CheckGainsTest, SimulationValidationChecksStabilityTable) {
  const Experiment* sec5 = ExperimentRegistry::Global().Find("sec5");
  ConfigBuilder b(sec5->DefaultConfig());
  b.Set("stability.delta_r=1.0");
  const auto problems = sec5->Validate(b.config());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("stability.delta_r"), std::string::npos);
}

}  // namespace
}  // namespace slung::experiments

// The campaign's [fleet] distribution: every written config validates, its
// N-sized keys agree with the drawn N, Eq. (11) holds (or the run is reported
// invalid with the condition), and the same seed gives the same plan.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "campaign_sampler.h"
#include "campaign_spec.h"
#include "config_builder.h"
#include "control_configuration.h"
#include "hdf5_test_util.h"

namespace slung::experiments::campaign {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kShipped = std::string(SLUNG_SOURCE_DIR) + "/data/campaigns/fleets.toml";

CampaignSpec Parse(const std::string& text) {
  std::vector<std::string> problems;
  CampaignSpec spec = ParseCampaignSpec(text, "spec", &problems);
  EXPECT_TRUE(problems.empty()) << problems.front();
  return spec;
}

std::vector<Eigen::Vector3d> Anchors(const toml::table& config) {
  std::vector<Eigen::Vector3d> t;
  for (const auto& q : *config["quadrotor"].as_array()) {
    const toml::array& a = *(*q.as_table())["anchor_m"].as_array();
    t.emplace_back(*a[0].value<double>(), *a[1].value<double>(), *a[2].value<double>());
  }
  return t;
}

std::vector<double> Doubles(const toml::node_view<const toml::node>& node) {
  std::vector<double> v;
  for (const auto& e : *node.as_array()) v.push_back(*e.value<double>());
  return v;
}

// The shipped campaign: 8 runs per grid point, G = 2 guards x 4 N. Every run's
// config passes the experiment's validation; [[quadrotor]], quad_force_N and
// weights all have the drawn N; the draws stay in their ranges; Eq. (11) holds.
TEST(CampaignFleetTest, ShippedFleetsWriteConsistentValidConfigs) {
  const CampaignSpec spec = Parse(ReadText(kShipped));
  ASSERT_EQ(spec.grid_points, 8);
  const toml::table base = spec.BaseConfig();
  const std::vector<std::int64_t> quads = {3, 4, 6, 8};
  for (std::int64_t run = 0; run < spec.total_runs(); ++run) {
    std::vector<std::string> problems;
    const RunSample sample = SampleRun(spec, run);
    const toml::table config = RunConfig(spec, base, sample, &problems);
    EXPECT_TRUE(problems.empty()) << run << ": " << problems.front();
    const std::size_t n = static_cast<std::size_t>(quads[static_cast<std::size_t>((run / 2) % 4)]);
    EXPECT_EQ(*config["controller"]["switch_guard"].value<std::string>(), run % 2 ? "blend" : "none");
    ASSERT_EQ(config["quadrotor"].as_array()->size(), n) << run;
    EXPECT_EQ(config["disturbance"]["quad_force_N"].as_array()->size(), n) << run;
    const std::vector<double> a = Doubles(config["controller"]["weights"]);
    ASSERT_EQ(a.size(), n) << run;
    const std::vector<Eigen::Vector3d> t = Anchors(config);
    EXPECT_TRUE(control::ControlConfiguration::Check(t, a).empty()) << run;
    Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
    double sum_a = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const toml::table& q = *config["quadrotor"][j].as_table();
      EXPECT_GE(*q["mass_kg"].value<double>(), 1.4);
      EXPECT_LT(*q["mass_kg"].value<double>(), 1.9);
      EXPECT_GE(*q["cable_length_m"].value<double>(), 1.0);
      EXPECT_LT(*q["cable_length_m"].value<double>(), 1.25);
      EXPECT_GT(a[j], 0.0);
      centroid_m += a[j] * t[j];
      sum_a += a[j];
      // Anchor j sits within the jitter of 360 j / N on the ring, in the CM plane.
      const double nominal = 2.0 * M_PI * static_cast<double>(j) / static_cast<double>(n);
      const double off = std::remainder(std::atan2(t[j].y(), t[j].x()) - nominal, 2.0 * M_PI);
      EXPECT_LE(std::abs(off), 10.0 * M_PI / 180.0 + 1e-12) << run << " quad " << j + 1;
      EXPECT_EQ(t[j].z(), 0.0);
      EXPECT_NEAR(t[j].norm(), t[0].norm(), 1e-12);
    }
    EXPECT_GE(t[0].norm(), 1.0);
    EXPECT_LT(t[0].norm(), 1.4);
    EXPECT_NEAR(sum_a, 1.0, 1e-12);
    EXPECT_LT(centroid_m.norm(), 1e-12) << run;
  }
}

// Same seed, same plan; another seed, another plan. A pair of runs (none,
// blend) shares its fleet, and quad 1's draws are those of every N.
TEST(CampaignFleetTest, SameSeedSamePlanAndPairedDraws) {
  const std::string text = ReadText(kShipped);
  const CampaignSpec a = Parse(text), b = Parse(text);
  std::string reseeded = text;
  reseeded.replace(reseeded.find("seed = 1"), 8, "seed = 2");
  const CampaignSpec c = Parse(reseeded);
  for (std::int64_t run = 0; run < a.total_runs(); ++run) {
    EXPECT_EQ(ToTomlText(SampleRun(a, run).overrides), ToTomlText(SampleRun(b, run).overrides)) << run;
    EXPECT_NE(ToTomlText(SampleRun(a, run).overrides), ToTomlText(SampleRun(c, run).overrides)) << run;
  }
  toml::table none = SampleRun(a, 2).overrides, blend = SampleRun(a, 3).overrides;
  EXPECT_EQ(ToTomlText(toml::table{{"q", *none["quadrotor"].as_array()}}),
            ToTomlText(toml::table{{"q", *blend["quadrotor"].as_array()}}));
  const toml::table n3 = SampleRun(a, 0).overrides, n8 = SampleRun(a, 6).overrides;
  EXPECT_EQ(ToTomlText(*n3["quadrotor"][0].as_table()), ToTomlText(*n8["quadrotor"][0].as_table()));
}

constexpr const char* kRegular =
    "experiment = \"sec5\"\nruns = 3\nseed = 5\n"
    "[fleet]\nquads = 6\nring_radius_m = [1.2, 1.2]\nquad_mass_kg = [1.5, 1.5]\ncable_length_m = [1.1, 1.1]\n";

// Without jitter the ring is regular, a_j = 1/N exactly, and Table 4's three
// quad forces repeat over the six quads; the inertia is base quadrotor[j mod 3]'s.
TEST(CampaignFleetTest, RegularRingRepeatsTheBaseQuads) {
  const CampaignSpec spec = Parse(kRegular);
  std::vector<std::string> problems;
  const toml::table config = RunConfig(spec, spec.BaseConfig(), SampleRun(spec, 0), &problems);
  ASSERT_TRUE(problems.empty()) << problems.front();
  const toml::array& f = *config["disturbance"]["quad_force_N"].as_array();
  ASSERT_EQ(f.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_EQ(ToTomlText(toml::table{{"f", f[j]}}), ToTomlText(toml::table{{"f", f[j % 3]}}));
    EXPECT_EQ(*config["controller"]["weights"][j].value<double>(), 1.0 / 6.0);
    EXPECT_EQ(*config["quadrotor"][j]["mass_kg"].value<double>(), 1.5);
    EXPECT_NEAR(Anchors(config)[j].norm(), 1.2, 1e-15);
  }
  EXPECT_EQ(*SampleRun(spec, 0).overrides["disturbance"]["quad_force_N"][3][2].value<double>(), 0.3);
}

// A [[vary]] on quad_force_N draws N forces under the fleet (direction: each
// of norm <= 2 x its base force's).
TEST(CampaignFleetTest, SizedVaryFollowsTheDrawnN) {
  const CampaignSpec spec = Parse(std::string(kRegular) +
                                  "[[vary]]\nkey = \"disturbance.quad_force_N\"\ndirection = { scale = [0, 2] }\n");
  for (std::int64_t run = 0; run < 3; ++run) {
    std::vector<std::string> problems;
    const RunSample s = SampleRun(spec, run);
    RunConfig(spec, spec.BaseConfig(), s, &problems);
    EXPECT_TRUE(problems.empty()) << problems.front();
    const auto f = s.overrides["disturbance"]["quad_force_N"];
    ASSERT_EQ(f.as_array()->size(), 6u);
    const double f1 = Eigen::Vector3d(0.1, 0.2, 0.3).norm();
    EXPECT_LE(Eigen::Vector3d(*f[3][0].value<double>(), *f[3][1].value<double>(), *f[3][2].value<double>()).norm(),
              2.0 * f1 + 1e-12);
  }
}

// Jitter wide enough to move the payload CM out of the anchors' hull: those
// draws are reported, not redrawn (status `invalid` naming Eq. (11) and the
// fix); the others validate.
TEST(CampaignFleetTest, DrawsViolatingEq11AreReported) {
  const CampaignSpec spec = Parse(
      "experiment = \"sec5\"\nruns = 40\nseed = 1\n[fleet]\nquads = 3\nring_radius_m = [1.0, 1.2]\n"
      "quad_mass_kg = [1.5, 1.6]\ncable_length_m = [1.0, 1.1]\nangle_jitter_deg = [-90, 90]\n");
  int reported = 0, valid = 0;
  for (std::int64_t run = 0; run < 40; ++run) {
    std::vector<std::string> problems;
    const RunSample s = SampleRun(spec, run);
    RunConfig(spec, spec.BaseConfig(), s, &problems);
    if (problems.empty()) {
      ++valid;
      continue;
    }
    ++reported;
    EXPECT_NE(problems[0].find("fleet: Eq. (11) fails for the drawn fleet (N = 3"), std::string::npos) << problems[0];
    EXPECT_NE(problems[0].find("every weight must be finite and > 0 (Eq. 11); narrow fleet.angle_jitter_deg"),
              std::string::npos)
        << problems[0];
  }
  EXPECT_GT(reported, 0);
  EXPECT_GT(valid, 0);
}

struct BadFleet {
  const char* name;
  const char* body;
  const char* fragment;
};

void PrintTo(const BadFleet& bad, std::ostream* os) { *os << bad.name; }

class BadFleetTest : public ::testing::TestWithParam<BadFleet> {};

TEST_P(BadFleetTest, RefusedNamingTheField) {
  std::vector<std::string> problems;
  ParseCampaignSpec(std::string("experiment = \"sec5\"\nruns = 2\n") + GetParam().body, "spec", &problems);
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  EXPECT_NE(all.find(GetParam().fragment), std::string::npos) << all;
}

#define FLEET_OK "quad_mass_kg = [1.5, 1.6]\ncable_length_m = [1.0, 1.1]\nring_radius_m = [1, 1.2]\n"

INSTANTIATE_TEST_SUITE_P(
    Specs, BadFleetTest,
    ::testing::Values(
        BadFleet{"TwoQuads", "[fleet]\nquads = [2, 4]\n" FLEET_OK,
                 "fleet.quads: = [ 2, 4 ]; give N or an array of distinct N, integers from 3 to 64 (Eq. (11) needs"},
        BadFleet{"RepeatedN", "[fleet]\nquads = [4, 4]\n" FLEET_OK, "fleet.quads: = [ 4, 4 ]; give N or an array of distinct N"},
        BadFleet{"RadiusReversed", "[fleet]\nquads = 4\nring_radius_m = [1.4, 1.0]\nquad_mass_kg = [1.5, 1.6]\n"
                                   "cable_length_m = [1.0, 1.1]\n",
                 "fleet.ring_radius_m: = [ 1.4, 1.0 ]; give 0 < low <= high, in m"},
        BadFleet{"MissingMass", "[fleet]\nquads = 4\nring_radius_m = [1, 1.2]\ncable_length_m = [1.0, 1.1]\n",
                 "fleet.quad_mass_kg: is missing; give [low, high] in kg"},
        BadFleet{"UnknownField", "[fleet]\nquads = 4\nradius = 1\n" FLEET_OK, "fleet.radius: is not a fleet field"},
        BadFleet{"WideJitter", "[fleet]\nquads = 4\nangle_jitter_deg = [-200, 10]\n" FLEET_OK,
                 "fleet.angle_jitter_deg: = [ -200, 10 ]; give bounds within (-180, 180) deg"},
        BadFleet{"BaseWeights", "[base]\ncontroller.weights = [0.5, 0.25, 0.25]\n[fleet]\nquads = 4\n" FLEET_OK,
                 "base: controller.weights is set, but the [fleet] writes one a_j per quadrotor"},
        BadFleet{"VaryQuadrotor", "[fleet]\nquads = 4\n" FLEET_OK "[[vary]]\nkey = \"quadrotor\"\nchoice = [[]]\n",
                 "vary[1] (quadrotor).key: the [fleet] writes 'quadrotor'; remove this entry or the [fleet]"},
        BadFleet{"GridOnSizedKey",
                 "[fleet]\nquads = 4\n" FLEET_OK "[[vary]]\nkey = \"disturbance.quad_force_N\"\n"
                 "grid = [[[0, 0, 0], [0, 0, 0], [0, 0, 0]]]\n",
                 "vary[1] (disturbance.quad_force_N).grid: 'disturbance.quad_force_N' has N elements under a "
                 "[fleet], N drawn; give scalar parameters"},
        BadFleet{"PerElementUniformOnSizedKey",
                 "[fleet]\nquads = 4\n" FLEET_OK "[[vary]]\nkey = \"disturbance.quad_force_N\"\n"
                 "uniform = [[0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1, 1, 1, 1]]\n",
                 "vary[1] (disturbance.quad_force_N).uniform: 'disturbance.quad_force_N' has N elements"},
        BadFleet{"NotATable", "fleet = 4\n", "fleet: is not a table; write [fleet] with quads, ring_radius_m"}),
    [](const ::testing::TestParamInfo<BadFleet>& info) { return std::string(info.param.name); });

// `slung campaign run --plan-only` writes the fleets' configs; one is read back.
TEST(CampaignFleetTest, PlanOnlyWritesTheFleets) {
  slung::testing::TempDir dir("campaign_fleet_plan");
  int code = 0;
  const std::string out = slung::testing::RunCommand(
      std::string(SLUNG_BINARY) + " campaign run '" + kShipped + "' --out '" + dir.File("c") + "' --plan-only", &code);
  ASSERT_EQ(code, 0) << out;
  const toml::table run7 = toml::parse(ReadText(dir.File("c/runs/00007.toml")));
  EXPECT_EQ(run7["quadrotor"].as_array()->size(), 8u);
  EXPECT_EQ(*run7["controller"]["switch_guard"].value<std::string>(), "blend");
}

}  // namespace
}  // namespace slung::experiments::campaign

// The config schema: each struct's single field list gives its defaults
// table, its reader (problems named by key, value and fix) and its key list;
// optional keys are absent unless set, and a wrong value names the fix.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "closed_loop_config.h"
#include "config_builder.h"
#include "config_schema.h"
#include "disturbance_source.h"
#include "lab_config.h"
#include "monitor_limits.h"
#include "path_following_controller.h"
#include "scenario_config.h"
#include "stability_config.h"

namespace slung::experiments {
namespace {

std::string Joined(const std::vector<std::string>& problems) {
  std::string out;
  for (const auto& p : problems) out += p + "\n";
  return out;
}

// The scenario and closed-loop defaults of sec5's layout.
toml::table Sec5Defaults() {
  toml::table defaults = DefaultScenarioTable(true);
  for (auto&& [k, v] : DefaultClosedLoopTable()) defaults.insert(k, v);
  return defaults;
}

ClosedLoopConfig Parse(const toml::table& config, std::vector<std::string>* problems) {
  return ParseClosedLoop(config, ParseScenario(config, problems), problems);
}

// Sec5Defaults with `assignment` merged through ConfigBuilder (the CLI's
// path), then parsed.
std::vector<std::string> ClosedLoopProblems(const std::string& assignment) {
  ConfigBuilder builder(Sec5Defaults(), OptionalClosedLoopTable());
  builder.Set(assignment);
  std::vector<std::string> problems = builder.Errors();
  Parse(builder.config(), &problems);
  return problems;
}

// The problems of ClosedLoopProblems(assignment) include `fragment`.
void ExpectProblem(const std::string& assignment, const std::string& fragment) {
  const std::string problems = Joined(ClosedLoopProblems(assignment));
  EXPECT_NE(problems.find(fragment), std::string::npos) << problems;
}

TEST(ConfigSchemaTest, DefaultsTableReadsBackToTheDefaults) {
  std::vector<std::string> problems;
  const toml::table t = schema::DefaultsTable<StabilityConfig>();
  StabilityConfig changed;
  changed.delta_r = 3.0;
  changed.disturbance_from_scenario = false;
  const StabilityConfig s = schema::ReadConfig(ConfigReader(t, "stability", &problems), changed);
  EXPECT_TRUE(problems.empty()) << Joined(problems);
  EXPECT_EQ(s.delta_r, StabilityConfig{}.delta_r);
  EXPECT_TRUE(s.disturbance_from_scenario);
  EXPECT_EQ(t["disturbance"].value<std::string>(), "scenario");
  EXPECT_EQ(t.size(), schema::ConfigKeys<StabilityConfig>().size());
}

TEST(ConfigSchemaTest, KeyListNamesEveryFieldWithItsTable) {
  // In declaration order; the table's own order is by key.
  std::vector<std::string> keys = schema::ConfigKeys<MonitorLimits>("monitors.");
  EXPECT_EQ(keys.front(), "monitors.tension_weight_multiple");
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, LeafKeyPaths(toml::table{{"monitors", schema::DefaultsTable<MonitorLimits>()}}));
}

TEST(ConfigSchemaTest, IntervalCheckNamesKeyValueUnitsAndFixAndKeepsTheDefault) {
  std::vector<std::string> problems;
  const toml::table t{{"theta_d_deg", 95.0}};
  const StabilityConfig s = schema::ReadConfig<StabilityConfig>(ConfigReader(t, "stability", &problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "stability.theta_d_deg: = 95 deg; the equilibrium cable angle bound must be in (0, 90) deg");
  EXPECT_EQ(s.theta_d_deg, StabilityConfig{}.theta_d_deg);
}

TEST(ConfigSchemaTest, ChoiceRefusesAnUnknownName) {
  std::vector<std::string> problems;
  const toml::table t{{"mode", "loud"}};
  const NoiseConfig n = schema::ReadConfig<NoiseConfig>(ConfigReader(t, "noise", &problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "noise.mode: = \"loud\" is not one of \"off\", \"force\", \"simulink\"");
  EXPECT_EQ(n.mode, NoiseMode::kOff);
}

TEST(ConfigSchemaTest, OptionalKeyIsAbsentUntilSetAndTypedLikeItsPrototype) {
  ConfigBuilder builder(toml::table{{"a", toml::table{{"x", 1.0}}}},
                        toml::table{{"a", toml::table{{"m", 1.0}}}});
  EXPECT_FALSE(builder.config().at_path("a.m").node());
  builder.Set("a.m=\"heavy\"");
  ASSERT_EQ(builder.Errors().size(), 1u);
  EXPECT_EQ(builder.Errors()[0],
            "--set a.m: key 'a.m' = \"heavy\" is a string; expected a float like the default a.m = 1.0");
  EXPECT_FALSE(builder.config().at_path("a.m").node());
  builder.Set("a.m=2");
  EXPECT_EQ(builder.config().at_path("a.m").value<double>(), 2.0);
}

TEST(ConfigSchemaTest, UnknownKeyMessageListsTheOptionalKeys) {
  ConfigBuilder builder(toml::table{{"a", toml::table{{"x", 1.0}}}},
                        toml::table{{"a", toml::table{{"m", 1.0}}}});
  builder.Set("a.y=1");
  ASSERT_EQ(builder.Errors().size(), 1u);
  EXPECT_EQ(builder.Errors()[0], "--set a.y: unknown key 'a.y'; valid keys in [a]: a.x, a.m");
}

TEST(ConfigSchemaTest, ModelPayloadMassZeroIsAnErrorWithTheFix) {
  ExpectProblem("controller_model.payload_mass_kg=0",
                "controller_model.payload_mass_kg: = 0 kg; the controller's payload mass must be > 0 "
                "(remove the key for the true payload.mass_kg)");
}

TEST(ConfigSchemaTest, ModelPayloadMassAbsentIsTheTrueMass) {
  toml::table config = Sec5Defaults();
  config.at_path("payload").as_table()->insert_or_assign("mass_kg", 1.7);
  std::vector<std::string> problems;
  const ClosedLoopConfig c = Parse(config, &problems);
  EXPECT_TRUE(problems.empty()) << Joined(problems);
  EXPECT_EQ(c.model.payload_mass_kg, 1.7);
  EXPECT_TRUE(c.controller.weights.empty());
}

TEST(ConfigSchemaTest, EmptyWeightsAreAnErrorWithTheFix) {
  ExpectProblem("controller.weights=[]",
                "controller.weights: = [] gives no a_j; give one per quadrotor (summing to 1), or remove "
                "the key for a_j = 1/N");
}

TEST(ConfigSchemaTest, QuadYawDefaultsToZeroInCodeAndConfig) {
  EXPECT_EQ(control::PathFollowingControllerConfig{}.quad_yaw,
            control::PathFollowingControllerConfig::QuadYaw::kZero);
  EXPECT_EQ(DefaultClosedLoopTable().at_path("controller.quad_yaw").value<std::string>(), "zero");
}

TEST(ConfigSchemaTest, DisturbanceWindowRuleIsTheProfilesAndTheBlocks) {
  plant::DisturbanceProfile p = plant::DisturbanceProfile::None(3);
  p.gust_on_s = 5.0;
  p.gust_off_s = 2.0;
  ASSERT_EQ(p.Validate().size(), 1u);
  EXPECT_EQ(p.Validate()[0], "gust_off_s: = 2 s is before gust_on_s = 5 s");
  try {
    plant::DisturbanceSource source("disturbance", p);
    FAIL() << "DisturbanceSource accepted a gust that ends before it starts";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "DisturbanceSource: gust_off_s: = 2 s is before gust_on_s = 5 s");
  }
}

TEST(ConfigSchemaTest, ArrayOfTablesChecksEachElementsKeysValuesAndRules) {
  std::vector<std::string> problems;
  const toml::table t = *toml::parse(
      "[[quadrotor]]\nmass_kg = 2.0\nbogus = 1\ninitial_cable_tip_m = [1.0, 0.0]\n"
      "[[quadrotor]]\ncable_length_m = \"long\"\n").as_table();
  const PlantTables p = schema::ReadConfig<PlantTables>(ConfigReader(t, "", &problems));
  ASSERT_EQ(problems.size(), 3u) << Joined(problems);
  EXPECT_EQ(problems[0],
            "quadrotor[1].bogus: unknown key; valid keys here: mass_kg, inertia_kgm2, anchor_m, "
            "attachment_m, cable_length_m, initial_cable_tip_m, initial_cable_tip_velocity_mps, "
            "initial_euler_deg, initial_angular_velocity_radps");
  EXPECT_EQ(problems[1],
            "quadrotor[1].initial_cable_tip_m: |r_j| = 1 m must be < cable_length_m = 0.98 m (the cable "
            "cannot reach above horizontal)");
  EXPECT_EQ(problems[2], "quadrotor[2].cable_length_m: expected a number, got a string");
  ASSERT_EQ(p.quadrotor.size(), 2u);
  EXPECT_EQ(p.quadrotor[0].description.mass_kg, 2.0);
  // A key an element leaves out takes the element's default, not the default table's.
  EXPECT_EQ(p.quadrotor[1].description.anchor_P_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(schema::ConfigKeys<PlantTables>().back(), "quadrotor");
}

TEST(ConfigSchemaTest, ArrayOfTablesNeedsOneElement) {
  std::vector<std::string> problems;
  schema::ReadConfig<PlantTables>(ConfigReader(toml::table{}, "", &problems));
  ASSERT_EQ(problems.size(), 1u) << Joined(problems);
  EXPECT_EQ(problems[0], "quadrotor: no [[quadrotor]] tables; give at least one");
}

TEST(ConfigSchemaTest, ThrustLimitIsAbsentByDefaultAndZeroIsAnErrorWithTheFix) {
  EXPECT_FALSE(DefaultClosedLoopTable().at_path("attitude.max_thrust_N").node());
  EXPECT_TRUE(OptionalClosedLoopTable().at_path("attitude.max_thrust_N").is_floating_point());
  for (const std::string value : {"0", "-5"}) {
    ExpectProblem("attitude.max_thrust_N=" + value,
                  "attitude.max_thrust_N: = " + value + " N; a thrust limit must be > 0; remove the key for no limit");
  }
}

TEST(ConfigSchemaTest, ThrustLimitAbsentIsNoLimitAndGivenIsTheLimit) {
  toml::table config = Sec5Defaults();
  std::vector<std::string> problems;
  EXPECT_TRUE(std::isinf(Parse(config, &problems).attitude.max_thrust_N));
  config.at_path("attitude").as_table()->insert("max_thrust_N", 30.0);
  const ClosedLoopConfig limited = Parse(config, &problems);
  EXPECT_TRUE(problems.empty()) << Joined(problems);
  EXPECT_EQ(limited.attitude.max_thrust_N, 30.0);
  EXPECT_EQ(limited.lab.px4_config.max_thrust_N, 30.0);
}

TEST(ConfigSchemaTest, VectorCheckNamesEachBadElement) {
  ExpectProblem("px4.rate_i_Nm_per_rad=[1, -1, -2]",
                "px4.rate_i_Nm_per_rad[2]: = -1 must be >= 0\npx4.rate_i_Nm_per_rad[3]: = -2 must be >= 0");
}

TEST(ConfigSchemaTest, LabDefaultsComeFromTheBlocksConfigs) {
  const toml::table t = DefaultLabTables();
  EXPECT_EQ(t.at_path("mocap.latency_samples").value<std::int64_t>(),
            plant::sensors::MotionCaptureConfig{}.latency_samples);
  EXPECT_EQ(t.at_path("px4.enabled").value<bool>(), false);
  // Every key but the optional attachment.below_cm_m, which has no default.
  EXPECT_FALSE(t.at_path("attachment.below_cm_m"));
  EXPECT_EQ(LeafKeyPaths(t).size() + 1, schema::ConfigKeys<LabConfig>().size());
}

// [payload] is visited twice (the description's mass and inertia, the
// scenario's initial state): the archives merge the two into one table.
TEST(ConfigSchemaTest, PayloadTableMergesTheDescriptionAndTheInitialState) {
  const toml::table t = DefaultScenarioTable(false);
  const toml::table* payload = t["payload"].as_table();
  ASSERT_NE(payload, nullptr);
  EXPECT_EQ((*payload)["mass_kg"].value<double>(), plant::SlungLoadDescription{}.payload_mass_kg);
  EXPECT_TRUE(payload->contains("inertia_kgm2"));
  EXPECT_TRUE(payload->contains("initial_position_m"));
  EXPECT_EQ(payload->size(), 6u);
}

// A check marked InValidate is not the reader's: the description's Validate
// reports it once, with its own message.
TEST(ConfigSchemaTest, ACheckLeftToValidateIsReportedOnceByValidate) {
  toml::table t = DefaultScenarioTable(false);
  t["payload"].as_table()->insert_or_assign("mass_kg", 0.0);
  std::vector<std::string> problems;
  ParseScenario(t, &problems);
  ASSERT_EQ(problems.size(), 1u) << Joined(problems);
  EXPECT_NE(problems[0].find("payload.mass_kg = 0 kg; it must be finite and > 0"), std::string::npos) << problems[0];
}

}  // namespace
}  // namespace slung::experiments

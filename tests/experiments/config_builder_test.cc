#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config_builder.h"
#include "demo_experiment.h"
#include "hdf5_test_util.h"

namespace slung::experiments {
namespace {

using slung::testing::TempDir;

bool AnyContains(const std::vector<std::string>& messages, const std::string& fragment) {
  for (const auto& m : messages) {
    if (m.find(fragment) != std::string::npos) return true;
  }
  return false;
}

std::string Joined(const std::vector<std::string>& messages) {
  std::string all;
  for (const auto& m : messages) all += m + "\n";
  return all;
}

double At(const toml::table& t, const std::string& path) { return *t.at_path(path).value<double>(); }

// The defaults alone form a valid configuration, unchanged by the builder.
TEST(ConfigBuilderTest, DefaultsPassThroughUnchanged) {
  const DemoExperiment demo;
  ConfigBuilder builder(demo.DefaultConfig());
  EXPECT_TRUE(builder.Errors().empty()) << Joined(builder.Errors());
  EXPECT_EQ(builder.config(), demo.DefaultConfig());
  EXPECT_TRUE(demo.Validate(builder.config()).empty());
}

// File overrides defaults, --set overrides the file, and integers become floats where a float is expected.
TEST(ConfigBuilderTest, LayersApplyInOrder) {
  TempDir dir("config_layers");
  const std::string path = dir.File("run.toml");
  std::ofstream(path) << "t_final_s = 4\n[pendulum]\nlength_m = 2.0\nmass_kg = 3.0\n";
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  builder.MergeFile(path);
  builder.Set("pendulum.length_m=2.5");
  builder.Set("t_final_s=7", "--t-final");
  ASSERT_TRUE(builder.Errors().empty()) << Joined(builder.Errors());
  EXPECT_EQ(At(builder.config(), "pendulum.length_m"), 2.5);
  EXPECT_EQ(At(builder.config(), "pendulum.mass_kg"), 3.0);
  EXPECT_EQ(At(builder.config(), "pendulum.gravity_m_per_s2"), 9.81);
  ASSERT_TRUE(builder.config()["t_final_s"].is_floating_point());
  EXPECT_EQ(At(builder.config(), "t_final_s"), 7.0);
}

// An unknown key is an error that names it, its source line and the valid keys of its table.
TEST(ConfigBuilderTest, UnknownKeyNamesKeyAndValidKeys) {
  TempDir dir("config_unknown");
  const std::string path = dir.File("run.toml");
  std::ofstream(path) << "[controller]\nkp = 1.0\nkpp = 2.0\n";
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  builder.MergeFile(path);
  builder.Set("pendulum.lenght_m=2");
  const auto errors = builder.Errors();
  ASSERT_EQ(errors.size(), 2u) << Joined(errors);
  EXPECT_TRUE(AnyContains(errors, path + ":3: unknown key 'controller.kpp'")) << Joined(errors);
  EXPECT_TRUE(AnyContains(errors, "controller.kd, controller.kp, controller.period_s")) << Joined(errors);
  EXPECT_TRUE(AnyContains(errors, "unknown key 'pendulum.lenght_m'")) << Joined(errors);
  EXPECT_TRUE(AnyContains(errors, "pendulum.length_m")) << Joined(errors);
}

// A value of the wrong type is rejected with the expected type and the default.
TEST(ConfigBuilderTest, TypeMismatchRejected) {
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  builder.Set("pendulum.length_m=long");
  builder.Set("seed=1.5");
  builder.Set("simulator.integration_scheme=3");
  const auto errors = builder.Errors();
  ASSERT_EQ(errors.size(), 3u) << Joined(errors);
  EXPECT_TRUE(AnyContains(errors, "'pendulum.length_m' = \"long\" is a string; expected a float"));
  EXPECT_TRUE(AnyContains(errors, "'seed' = 1.5 is a float; expected an integer"));
  EXPECT_TRUE(AnyContains(errors, "'simulator.integration_scheme' = 3 is an integer; expected a string"));
  EXPECT_EQ(At(builder.config(), "pendulum.length_m"), 1.0);
}

// An array where the default is a scalar float is a type error, not a matrix
// row (rows are elements of float arrays).
TEST(ConfigBuilderTest, ArrayForAScalarFloatRejected) {
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  builder.Set("pendulum.length_m=[0.0, 1.0, 0.0]");
  const auto errors = builder.Errors();
  ASSERT_EQ(errors.size(), 1u) << Joined(errors);
  EXPECT_TRUE(AnyContains(errors, "'pendulum.length_m' = [ 0.0, 1.0, 0.0 ] is an array; expected a float like the default"))
      << Joined(errors);
  EXPECT_EQ(At(builder.config(), "pendulum.length_m"), 1.0);
}

// NaN and infinities (valid TOML) are rejected, naming the key, from a file and from --set.
TEST(ConfigBuilderTest, NonFiniteNumbersRejectedNamingKey) {
  TempDir dir("config_nan");
  const std::string path = dir.File("run.toml");
  std::ofstream(path) << "[controller]\nkp = nan\n";
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  builder.MergeFile(path);
  builder.Set("pendulum.length_m=inf");
  builder.SetNumber("t_final_s", -std::numeric_limits<double>::infinity(), "--t-final");
  const auto errors = builder.Errors();
  ASSERT_EQ(errors.size(), 3u) << Joined(errors);
  EXPECT_TRUE(AnyContains(errors, "'controller.kp' = nan is not a finite number"));
  EXPECT_TRUE(AnyContains(errors, "'pendulum.length_m' = inf is not a finite number"));
  EXPECT_TRUE(AnyContains(errors, "'t_final_s' = -inf is not a finite number"));
}

// A duplicated key is a TOML syntax error reported as FILE:LINE:COLUMN.
TEST(ConfigBuilderTest, DuplicatedKeyReportsFileAndLine) {
  TempDir dir("config_dup");
  const std::string path = dir.File("run.toml");
  std::ofstream(path) << "[pendulum]\nlength_m = 2.0\nlength_m = 3.0\n";
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  builder.MergeFile(path);
  const auto errors = builder.Errors();
  ASSERT_EQ(errors.size(), 1u) << Joined(errors);
  EXPECT_EQ(errors[0].rfind(path + ":3:", 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find("length_m"), std::string::npos) << errors[0];
}

// A missing --config file throws ConfigFileNotFound (exit 66), not a data error.
TEST(ConfigBuilderTest, MissingFileThrowsNotFound) {
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  EXPECT_THROW(builder.MergeFile("/nonexistent/run.toml"), ConfigFileNotFound);
}

// An assignment without '=' or with an empty key is a usage error.
TEST(ConfigBuilderTest, MalformedAssignmentThrows) {
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  EXPECT_THROW(builder.Set("pendulum.length_m"), std::invalid_argument);
  EXPECT_THROW(builder.Set("=3"), std::invalid_argument);
  EXPECT_THROW(builder.Set("pendulum..length_m=3"), std::invalid_argument);
}

// Bare words are strings; quoted TOML strings work too.
TEST(ConfigBuilderTest, BareWordsAreStrings) {
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  builder.Set("simulator.integration_scheme=arkode_erk");
  EXPECT_EQ(*builder.config().at_path("simulator.integration_scheme").value<std::string>(),
            "arkode_erk");
  builder.Set("simulator.integration_scheme=\"cvode_adams\"");
  EXPECT_EQ(*builder.config().at_path("simulator.integration_scheme").value<std::string>(),
            "cvode_adams");
  EXPECT_TRUE(builder.Errors().empty());
}

// The printed effective config, read back as --config, reproduces every value bit for bit.
TEST(ConfigBuilderTest, PrintedConfigReproducesConfig) {
  TempDir dir("config_repro");
  ConfigBuilder first(DemoExperiment().DefaultConfig());
  first.SetNumber("pendulum.length_m", 0.1 + 0.2, "test");
  first.SetNumber("pendulum.mass_kg", 1e-300, "test");
  first.SetNumber("controller.kp", 1.2345678901234567e10, "test");
  first.SetNumber("controller.target_angle_rad", -M_PI / 3, "test");
  first.SetInteger("seed", 9007199254740993, "test");
  ASSERT_TRUE(first.Errors().empty()) << Joined(first.Errors());
  const std::string path = dir.File("effective.toml");
  std::ofstream(path) << ToTomlText(first.config());
  ConfigBuilder second(DemoExperiment().DefaultConfig());
  second.MergeFile(path);
  ASSERT_TRUE(second.Errors().empty()) << Joined(second.Errors());
  EXPECT_EQ(second.config(), first.config());
  EXPECT_EQ(At(second.config(), "pendulum.length_m"), 0.1 + 0.2);
  EXPECT_EQ(*second.config()["seed"].value<std::int64_t>(), 9007199254740993);
}

// Validate reports every out-of-range value, each naming key and value.
TEST(ConfigBuilderTest, DemoValidateReportsAllProblems) {
  ConfigBuilder builder(DemoExperiment().DefaultConfig());
  builder.Set("pendulum.length_m=-1");
  builder.Set("controller.period_s=0");
  builder.Set("simulator.integration_scheme=rk4");
  builder.Set("simulator.accuracy=2");
  ASSERT_TRUE(builder.Errors().empty());
  const auto problems = DemoExperiment().Validate(builder.config());
  ASSERT_EQ(problems.size(), 4u) << Joined(problems);
  EXPECT_TRUE(AnyContains(problems, "pendulum.length_m: = -1 m; it must be > 0"));
  EXPECT_TRUE(AnyContains(problems, "controller.period_s: = 0 s; it must be > 0"));
  EXPECT_TRUE(AnyContains(problems, "simulator.integration_scheme: = \"rk4\" is not one of \"cvode_bdf\""));
  EXPECT_TRUE(AnyContains(problems, "simulator.accuracy: = 2; it must be in (0, 1); e.g. 1e-8"));
}

}  // namespace
}  // namespace slung::experiments

// Campaign specs: each bad spec is refused by `slung campaign run` with exit 65
// and a message naming the key; the sampler's streams are stable per
// (seed, run, entry), so growing `runs` keeps the earlier samples.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "campaign_sampler.h"
#include "campaign_spec.h"
#include "closed_loop_config.h"
#include "config_builder.h"
#include "lab_config.h"
#include "scenario_config.h"
#include "sec5_experiment.h"
#include "stability_config.h"
#include "hdf5_test_util.h"

namespace slung::experiments::campaign {
namespace {

using slung::testing::RunCommand;
using slung::testing::TempDir;

struct BadSpec {
  const char* name;
  const char* body;      // appended to a valid header unless it starts with '!'
  const char* fragment;  // must appear in the output
};

void PrintTo(const BadSpec& bad, std::ostream* os) { *os << bad.name; }

constexpr const char* kHeader = "experiment = \"sec5\"\nruns = 2\nseed = 1\n";

class BadSpecTest : public ::testing::TestWithParam<BadSpec> {};

TEST_P(BadSpecTest, RefusedWithExit65NamingTheKey) {
  const BadSpec& bad = GetParam();
  TempDir dir(std::string("campaign_bad_") + bad.name);
  const std::string spec = dir.File("spec.toml");
  std::ofstream(spec) << (bad.body[0] == '!' ? std::string(bad.body + 1) : kHeader + std::string(bad.body));
  int code = 0;
  const std::string out = RunCommand(std::string(SLUNG_BINARY) + " campaign run '" + spec + "' --out '" +
                                         dir.File("c") + "'",
                                     &code);
  EXPECT_EQ(code, 65) << out;
  EXPECT_NE(out.find(bad.fragment), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir.File("c"))) << "nothing is written for a bad spec";
  for (char c : out) EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << "a raw control byte:\n" << out;
}

INSTANTIATE_TEST_SUITE_P(
    Specs, BadSpecTest,
    ::testing::Values(
        BadSpec{"UnknownTopLevelKey", "runz = 3\n", "runz: is not a campaign key; keys: experiment, runs"},
        BadSpec{"MissingExperiment", "!runs = 2\n", "experiment: is missing or not a string"},
        BadSpec{"UnknownExperiment", "!experiment = \"sec9\"\nruns = 2\n", "experiment: 'sec9' is not an experiment"},
        BadSpec{"ZeroRuns", "!experiment = \"sec5\"\nruns = 0\n", "runs: = 0; give the number of runs"},
        BadSpec{"FractionalRuns", "!experiment = \"sec5\"\nruns = 2.5\n", "runs: = 2.5; give the number of runs"},
        BadSpec{"NegativeSeed", "!experiment = \"sec5\"\nruns = 2\nseed = -1\n", "seed: = -1; give an integer >= 0"},
        BadSpec{"UnknownVaryKey", "[[vary]]\nkey = \"payload.mass\"\nuniform = [1, 2]\n",
                "vary[1] (payload.mass).key: 'payload.mass' is not a key of experiment 'sec5'"},
        BadSpec{"VaryOptionalKeyNotInBase",
         "[[vary]]\nkey = \"controller_model.payload_mass_kg\"\nuniform = [0.9, 1.1]\n",
         "vary[1] (controller_model.payload_mass_kg).key: 'controller_model.payload_mass_kg' has no "
         "default; set it in [base] to vary it"},
        BadSpec{"LowAboveHigh", "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1.5, 1.1]\n",
                "vary[1] (payload.mass_kg).uniform: low 1.5 > high 1.1; give low <= high"},
        BadSpec{"NegativeStd", "[[vary]]\nkey = \"payload.mass_kg\"\nnormal = { mean = 1.3, std = -0.1 }\n",
                "vary[1] (payload.mass_kg).normal.std: = -0.1; a standard deviation must be >= 0"},
        BadSpec{"WrongShape",
                "[[vary]]\nkey = \"disturbance.gust_force_N\"\nnormal = { mean = [0, 5], std = [1, 1] }\n",
                "vary[1] (disturbance.gust_force_N).normal.mean: has 2 elements; the key has 3"},
        BadSpec{"NumericDistributionOnString", "[[vary]]\nkey = \"plant\"\nuniform = [0, 1]\n",
                "vary[1] (plant).uniform: needs a numeric key, but the key is a string"},
        BadSpec{"NoDistribution", "[[vary]]\nkey = \"payload.mass_kg\"\n",
                "vary[1] (payload.mass_kg): has no distribution"},
        BadSpec{"TwoDistributions", "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1, 2]\nscale = [1, 2]\n",
                "vary[1] (payload.mass_kg): has 2 distributions"},
        BadSpec{"VariedTwice",
                "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1, 2]\n[[vary]]\nkey = \"payload.mass_kg\"\n"
                "scale = [1, 2]\n",
                "vary[2] (payload.mass_kg).key: 'payload.mass_kg' is varied twice"},
        BadSpec{"UnknownBaseKey", "[base]\npayload.mas = 1.0\n", "unknown key 'payload.mas'"},
        BadSpec{"ChoiceOfWrongType", "[[vary]]\nkey = \"payload.mass_kg\"\nchoice = [\"heavy\"]\n",
                "vary[1] (payload.mass_kg).choice[1]: = \"heavy\" does not match the key's value"},
        BadSpec{"GridScalarForArrayKey", "[[vary]]\nkey = \"disturbance.gust_force_N\"\ngrid = [1.0]\n",
                "vary[1] (disturbance.gust_force_N).grid[1]: = 1.0 does not match the key's value"},
        BadSpec{"DirectionOnScalar", "[[vary]]\nkey = \"payload.mass_kg\"\ndirection = { scale = [0, 2] }\n",
                "vary[1] (payload.mass_kg).direction: needs a 3-vector key"},
        BadSpec{"UniformNotAPair", "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1]\n",
                "vary[1] (payload.mass_kg).uniform: = [ 1 ] is not [low, high]"},
        BadSpec{"UnknownVaryField", "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1, 2]\nsigma = 1\n",
                "vary[1] (payload.mass_kg).sigma: is not a [[vary]] field"},
        BadSpec{"SyntaxError", "!experiment = \n", "TOML syntax error"},
        // Runs x grid points over the default limit: exit 65 naming the count, the limit and the flag.
        BadSpec{"RunsOverLimit", "!experiment = \"sec5\"\nruns = 1000000000\n",
                "the spec plans 1000000000 runs (runs = 1000000000 x 1 grid point), more than the limit of "
                "1000000; lower `runs` or the grid, or raise the limit with --max-runs N"},
        BadSpec{"RunsTimesGridOverflow",
                "!experiment = \"sec5\"\nruns = 9223372036854775807\n[[vary]]\nkey = \"plant\"\n"
                "grid = [\"kane\", \"simbody\"]\n",
                "the spec plans 9223372036854775807 or more runs (runs = 9223372036854775807 x 2 grid points)"},
        // Control bytes (TOML \u escapes) in names and values are echoed as \xNN.
        BadSpec{"ControlBytesInUnknownKey", "\"\\u001b[31m\" = 1\n", "\\x1B[31m: is not a campaign key"},
        BadSpec{"ControlBytesInExperiment", "!experiment = \"\\u001b]0;x\\u0007\"\nruns = 2\n",
                "experiment: '\\x1B]0;x\\x07' is not an experiment"},
        BadSpec{"ControlBytesInVaryKey", "[[vary]]\nkey = \"\\u001b[2J\"\nuniform = [1, 2]\n",
                "vary[1] (\\x1B[2J).key: '\\x1B[2J' is not a key of experiment 'sec5'"},
        BadSpec{"ControlBytesInVaryField", "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1, 2]\n\"\\u009b\" = 1\n",
                "vary[1] (payload.mass_kg).\\x9B: is not a [[vary]] field"},
        BadSpec{"ControlBytesInBaseKey", "[base]\n\"\\u0008x\" = 1\n", "unknown key '\\x08x'"}),
    [](const ::testing::TestParamInfo<BadSpec>& info) { return std::string(info.param.name); });

// SplitMix64's published first outputs for state 0 (Vigna's reference code).
TEST(CampaignSamplerTest, SplitMix64MatchesTheReference) {
  SplitMix64 g(0);
  EXPECT_EQ(g.Next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(g.Next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(g.Next(), 0x06C45D188009454FULL);
}

CampaignSpec Parse(const std::string& text) {
  std::vector<std::string> problems;
  CampaignSpec spec = ParseCampaignSpec(text, "spec", &problems);
  EXPECT_TRUE(problems.empty()) << problems.front();
  return spec;
}

constexpr const char* kVaried =
    "[base]\nplant = \"kane\"\n"
    "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1.1, 1.5]\n"
    "[[vary]]\nkey = \"disturbance.gust_force_N\"\nnormal = { mean = [0.0, 5.0, 0.0], std = [0.5, 1.0, 0.5] }\n"
    "[[vary]]\nkey = \"disturbance.payload_force_N\"\ndirection = { scale = [0, 2] }\n";

// Run i's parameters depend on (seed, i) only: 20 → 30 runs keeps runs 0-19.
TEST(CampaignSamplerTest, GrowingRunsKeepsEarlierSamples) {
  const CampaignSpec small = Parse(std::string("experiment = \"sec5\"\nruns = 20\nseed = 7\n") + kVaried);
  const CampaignSpec large = Parse(std::string("experiment = \"sec5\"\nruns = 30\nseed = 7\n") + kVaried);
  for (int run = 0; run < 20; ++run) {
    EXPECT_EQ(ToTomlText(SampleRun(small, run).overrides), ToTomlText(SampleRun(large, run).overrides)) << run;
  }
  EXPECT_NE(ToTomlText(SampleRun(large, 0).overrides), ToTomlText(SampleRun(large, 1).overrides));
}

// Draws respect their bounds; `direction` keeps |x| = base norm × U(0, 2).
TEST(CampaignSamplerTest, DrawsRespectTheirDistributions) {
  const CampaignSpec spec = Parse(std::string("experiment = \"sec5\"\nruns = 200\nseed = 3\n") + kVaried);
  const toml::table base = spec.BaseConfig();
  const double f0 = Eigen::Vector3d(*base["disturbance"]["payload_force_N"][0].value<double>(),
                                    *base["disturbance"]["payload_force_N"][1].value<double>(),
                                    *base["disturbance"]["payload_force_N"][2].value<double>())
                        .norm();
  double gust_y_sum = 0.0;
  for (int run = 0; run < 200; ++run) {
    const RunSample s = SampleRun(spec, run);
    const double m = *s.overrides["payload"]["mass_kg"].value<double>();
    EXPECT_GE(m, 1.1);
    EXPECT_LT(m, 1.5);
    Eigen::Vector3d f;
    for (int i = 0; i < 3; ++i) f(i) = *s.overrides["disturbance"]["payload_force_N"][i].value<double>();
    EXPECT_LE(f.norm(), 2.0 * f0 + 1e-12);
    gust_y_sum += *s.overrides["disturbance"]["gust_force_N"][1].value<double>();
    EXPECT_TRUE(s.overrides["seed"].is_integer());
  }
  EXPECT_NEAR(gust_y_sum / 200.0, 5.0, 4.0 * 1.0 / std::sqrt(200.0));
}

// Grid values form a cartesian product; run i is sample i / G of point i % G.
TEST(CampaignSamplerTest, GridsFormACartesianProduct) {
  const CampaignSpec spec = Parse(
      "experiment = \"sec5\"\nruns = 2\n[[vary]]\nkey = \"plant\"\ngrid = [\"kane\", \"simbody\"]\n"
      "[[vary]]\nkey = \"payload.mass_kg\"\ngrid = [1.2, 1.3, 1.4]\n");
  ASSERT_EQ(spec.total_runs(), 12);
  EXPECT_EQ(*SampleRun(spec, 0).overrides["plant"].value<std::string>(), "kane");
  EXPECT_EQ(*SampleRun(spec, 1).overrides["plant"].value<std::string>(), "simbody");
  EXPECT_EQ(*SampleRun(spec, 2).overrides["payload"]["mass_kg"].value<double>(), 1.3);
  EXPECT_EQ(*SampleRun(spec, 5).overrides["payload"]["mass_kg"].value<double>(), 1.4);
  // Grid points share samples: runs 0 and 1 differ only in the plant.
  EXPECT_EQ(*SampleRun(spec, 0).overrides["seed"].value<std::int64_t>(),
            *SampleRun(spec, 1).overrides["seed"].value<std::int64_t>());
  // Run 7 is the second sample of run 1's grid point.
  EXPECT_EQ(*SampleRun(spec, 7).overrides["plant"].value<std::string>(), "simbody");
  EXPECT_EQ(*SampleRun(spec, 7).overrides["payload"]["mass_kg"].value<double>(), 1.2);
  EXPECT_NE(*SampleRun(spec, 7).overrides["seed"].value<std::int64_t>(),
            *SampleRun(spec, 1).overrides["seed"].value<std::int64_t>());
}

// Every key of sec5's field lists can be varied: tables' keys, optional keys
// (once [base] sets them) and arrays of tables (whole, e.g. `quadrotor`).
TEST(CampaignSpecTest, EverySchemaKeyOfSec5CanBeVaried) {
  std::vector<std::string> keys = schema::ConfigKeys<ScenarioTables>();
  for (const auto& more : {schema::ConfigKeys<ClosedLoopConfig>(), schema::ConfigKeys<LabConfig>(),
                           schema::ConfigKeys<StabilityConfig>("stability.")}) {
    keys.insert(keys.end(), more.begin(), more.end());
  }
  for (const char* key : {"quadrotor", "path.segment", "controller.weights", "px4.attitude_p_per_s"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
  const toml::table optional = OptionalClosedLoopTable();
  ASSERT_TRUE(optional.at_path("attitude.max_thrust_N").node());
  const toml::table defaults = Sec5Experiment().DefaultConfig();
  for (const std::string& key : keys) {
    const toml::node* optional_value = optional.at_path(key).node();
    const std::string value = optional_value == nullptr ? TomlValueText(*defaults.at_path(key).node())
                              : optional_value->is_array() ? "[0.5, 0.25, 0.25]"
                                                           : "30.0";
    const std::string base = optional_value == nullptr ? "" : "[base]\n" + key + " = " + value + "\n";
    std::vector<std::string> problems;
    ParseCampaignSpec("experiment = \"sec5\"\nruns = 1\n" + base + "[[vary]]\nkey = \"" + key +
                          "\"\nchoice = [" + value + "]\n",
                      "spec", &problems);
    EXPECT_TRUE(problems.empty()) << key << ": " << problems.front();
  }
}

}  // namespace
}  // namespace slung::experiments::campaign

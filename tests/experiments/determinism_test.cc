// Reproducibility of `slung run hover-perturbed`: the same seed and
// configuration give bit-identical datasets on each plant; the seed changes
// only what the noise drives, and nothing when the noise is off.
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hdf5_reader.h"
#include "hdf5_test_util.h"

namespace slung::experiments {
namespace {

using slung::testing::RunCommand;
using slung::testing::TempDir;

const std::string kSlung = SLUNG_BINARY;
const std::string kH5diff = SLUNG_H5DIFF;

// Runs a 2 s hover-perturbed on `plant` into `out`; returns the exit code.
int RunHover(const std::string& out, const std::string& plant, int seed,
             const std::string& noise_mode, std::string* log) {
  int code = 0;
  *log = RunCommand(kSlung + " run hover-perturbed --out '" + out + "' --t-final 2 --seed " +
                        std::to_string(seed) + " --set plant=" + plant + " --set noise.mode=" +
                        noise_mode,
                    &code);
  return code;
}

std::vector<std::string> Datasets(const std::string& path) {
  std::vector<std::string> names;
  for (const auto& object : Hdf5Reader(path).ListObjects()) {
    if (object.is_dataset) names.push_back(object.path);
  }
  return names;
}

// Whether `dataset` holds the same bytes in both files (as float64; /config as text).
bool BitIdentical(const std::string& a, const std::string& b, const std::string& dataset) {
  const Hdf5Reader ra(a);
  const Hdf5Reader rb(b);
  if (ra.Shape(dataset) != rb.Shape(dataset)) return false;
  if (ra.TypeName(dataset) == "string") return ra.ReadText(dataset) == rb.ReadText(dataset);
  const std::vector<double> va = ra.ReadDoubles(dataset);
  const std::vector<double> vb = rb.ReadDoubles(dataset);
  if (va.size() != vb.size()) return false;
  // memcmp's pointers must be non-null even for zero bytes (empty datasets have none).
  return va.empty() || std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0;
}

// h5diff's verdict on one dataset: 0 identical, 1 different.
int H5diff(const std::string& a, const std::string& b, const std::string& dataset) {
  int code = 0;
  RunCommand(kH5diff + " -q '" + a + "' '" + b + "' '" + dataset + "'", &code);
  return code;
}

class DeterminismTest : public ::testing::TestWithParam<std::string> {};

// Two runs with the same seed and configuration (noise on) give bit-identical
// datasets: same list, same bytes, and h5diff finds no difference.
TEST_P(DeterminismTest, SameSeedGivesBitIdenticalDatasets) {
  TempDir dir("determinism_same_" + GetParam());
  const std::string a = dir.File("a.h5");
  const std::string b = dir.File("b.h5");
  std::string log;
  ASSERT_EQ(RunHover(a, GetParam(), 42, "force", &log), 0) << log;
  ASSERT_EQ(RunHover(b, GetParam(), 42, "force", &log), 0) << log;
  const std::vector<std::string> datasets = Datasets(a);
  ASSERT_EQ(datasets, Datasets(b));
  ASSERT_GT(datasets.size(), 20u);
  for (const std::string& d : datasets) {
    EXPECT_TRUE(BitIdentical(a, b, d)) << d;
    EXPECT_EQ(H5diff(a, b, d), 0) << d;
  }
  // Root attributes agree too, except the command line (it names the --out file).
  const Hdf5Reader ra(a);
  const Hdf5Reader rb(b);
  ASSERT_EQ(ra.AttributeNames("/"), rb.AttributeNames("/"));
  for (const std::string& name : ra.AttributeNames("/")) {
    if (name != "command_line") EXPECT_EQ(ra.Attribute("/", name), rb.Attribute("/", name)) << name;
  }
  EXPECT_EQ(ra.Attribute("/", "status"), "ok");
}

// With noise on, another seed changes the noise and the trajectory it drives,
// but not the time grids nor the (noise-free) payload torque.
TEST_P(DeterminismTest, OtherSeedChangesOnlyNoiseDrivenDatasets) {
  TempDir dir("determinism_seed_" + GetParam());
  const std::string a = dir.File("a.h5");
  const std::string b = dir.File("b.h5");
  std::string log;
  ASSERT_EQ(RunHover(a, GetParam(), 1, "force", &log), 0) << log;
  ASSERT_EQ(RunHover(b, GetParam(), 2, "force", &log), 0) << log;
  const std::vector<std::string> datasets = Datasets(a);
  ASSERT_EQ(datasets, Datasets(b));
  const std::set<std::string> unchanged = {"/plant/t", "/noise/t", "/disturbance/t",
                                           "/disturbance/payload_torque"};
  const std::set<std::string> must_change = {
      "/noise/force_N",         "/disturbance/payload_force", "/disturbance/quad_force",
      "/plant/payload_position", "/plant/payload_velocity",   "/plant/quad_position",
      "/plant/cable_tip"};
  for (const std::string& d : datasets) {
    const bool same = BitIdentical(a, b, d);
    if (unchanged.count(d)) {
      EXPECT_TRUE(same) << d << " changed with the seed";
      EXPECT_EQ(H5diff(a, b, d), 0) << d;
    }
    if (must_change.count(d)) {
      EXPECT_FALSE(same) << d << " did not change with the seed";
      EXPECT_EQ(H5diff(a, b, d), 1) << d;
    }
  }
  for (const std::string& d : must_change) {
    EXPECT_TRUE(Hdf5Reader(a).IsDataset(d)) << d;
  }
  // The saved configurations differ exactly in the seed.
  EXPECT_FALSE(BitIdentical(a, b, "/config"));
  EXPECT_EQ(Hdf5Reader(b).Attribute("/", "seed"), "2");
}

// With noise off the seed is irrelevant: every dataset but /config is bit-identical.
TEST_P(DeterminismTest, SeedIsIrrelevantWithoutNoise) {
  TempDir dir("determinism_off_" + GetParam());
  const std::string a = dir.File("a.h5");
  const std::string b = dir.File("b.h5");
  std::string log;
  ASSERT_EQ(RunHover(a, GetParam(), 1, "off", &log), 0) << log;
  ASSERT_EQ(RunHover(b, GetParam(), 7, "off", &log), 0) << log;
  const std::vector<std::string> datasets = Datasets(a);
  ASSERT_EQ(datasets, Datasets(b));
  EXPECT_FALSE(Hdf5Reader(a).Exists("/noise")) << "noise off should log no noise";
  for (const std::string& d : datasets) {
    if (d == "/config") continue;
    EXPECT_TRUE(BitIdentical(a, b, d)) << d;
    EXPECT_EQ(H5diff(a, b, d), 0) << d;
  }
}

INSTANTIATE_TEST_SUITE_P(Plants, DeterminismTest, ::testing::Values("simbody", "kane"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace slung::experiments

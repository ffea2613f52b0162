// `slung compare`: both plants are run, the deviations are printed as
// `key: value` lines and written to HDF5, and a tolerance makes it fail.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hdf5_reader.h"

namespace {

struct Result {
  int exit_code;
  std::string out;
};

// stdout of `slung ARGS`, and with `with_stderr` its stderr too.
Result Slung(const std::string& args, bool with_stderr = false) {
  const std::string command =
      std::string(SLUNG_EXECUTABLE) + " " + args + (with_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

double Value(const std::string& out, const std::string& key) {
  const auto pos = out.find(key + ": ");
  EXPECT_NE(pos, std::string::npos) << key << " missing in:\n" << out;
  return pos == std::string::npos ? -1.0 : std::stod(out.substr(pos + key.size() + 2));
}

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("slung_compare_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// hover-perturbed, 5 s: the plants agree to 1e-6 and the file holds both runs.
TEST(CompareCliTest, PlantsAgreeOnHoverPerturbed) {
  const std::string out = TempPath("agree.h5");
  const Result r = Slung("compare hover-perturbed --t-final 5 --out " + out + " --force --tol-position 1e-6 --tol-attitude 1e-5");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_LT(Value(r.out, "max_position_deviation_m"), 1e-6);
  EXPECT_LT(Value(r.out, "max_attitude_deviation_rad"), 1e-5);
  EXPECT_LT(Value(r.out, "max_cable_tip_deviation_m"), 1e-5);
  EXPECT_LT(Value(r.out, "max_tension_deviation_N"), 1e-5);
  const slung::Hdf5Reader file(out);
  for (const char* path : {"/simbody/plant/payload_position", "/kane/plant/payload_position",
                           "/deviation/payload_position", "/deviation/cable_tension"}) {
    EXPECT_TRUE(file.IsDataset(path)) << path;
  }
  EXPECT_EQ(file.Shape("/deviation/t").at(0), 501u);
  EXPECT_FALSE(std::filesystem::exists(out + ".simbody.run.h5"));
}

// A tolerance below the measured deviation gives exit code 1.
TEST(CompareCliTest, ExceededToleranceFails) {
  const std::string out = TempPath("strict.h5");
  const Result r = Slung("compare hover-perturbed --t-final 1 --out " + out + " --force --tol-position 1e-300");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_GT(Value(r.out, "max_position_deviation_m"), 0.0);
}

// The runs' accuracy is compare's own option (--accuracy, default 1e-9); a
// --set of it is refused with a pointer to the option, and the option is used.
TEST(CompareCliTest, AccuracyIsTheCompareOption) {
  const std::string out = TempPath("accuracy.h5");
  const Result refused =
      Slung("compare hover-perturbed --t-final 1 --out " + out + " --set simulator.accuracy=1e-8", true);
  EXPECT_EQ(refused.exit_code, 64) << refused.out;
  EXPECT_NE(refused.out.find("use --accuracy instead of --set simulator.accuracy=1e-8"),
            std::string::npos) << refused.out;
  const Result loose = Slung("compare hover-perturbed --t-final 1 --out " + out + " --force --accuracy 1e-5");
  const Result tight = Slung("compare hover-perturbed --t-final 1 --out " + out + " --force");
  ASSERT_EQ(loose.exit_code, 0) << loose.out;
  ASSERT_EQ(tight.exit_code, 0) << tight.out;
  EXPECT_LT(Value(tight.out, "max_position_deviation_m"),
            0.1 * Value(loose.out, "max_position_deviation_m"));
}

}  // namespace

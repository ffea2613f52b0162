// SlungMain as the entry point of a program built on Slung: the built-in
// experiment table and experiments added through `extra_experiments`.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "exit_codes.h"
#include "experiment_registry.h"
#include "slung_main.h"

namespace slung::experiments {
namespace {

class NamedExperiment final : public Experiment {
 public:
  explicit NamedExperiment(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  std::string description() const override { return "test experiment"; }
  toml::table DefaultConfig() const override { return toml::table{{"t_final_s", 1.0}}; }
  std::vector<std::string> Validate(const toml::table&) const override { return {}; }
  int Run(const toml::table&, RunContext&) const override { return exit_code::kOk; }

 private:
  std::string name_;
};

int Main(std::vector<std::string> args, std::vector<std::unique_ptr<Experiment>> extra) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return SlungMain(static_cast<int>(argv.size()), argv.data(), std::move(extra));
}

TEST(SlungMainExtensionTest, BuiltinTableHoldsEveryShippedExperiment) {
  EXPECT_EQ(ExperimentRegistry::Global().Names(),
            "demo, hover-perturbed, sec5, sec6-attitude, sec6-position, sec6-uncertain-attitude, "
            "sec6-uncertain-position");
}

TEST(SlungMainExtensionTest, ExtraExperimentGetsTheSubcommands) {
  std::vector<std::unique_ptr<Experiment>> extra;
  extra.push_back(std::make_unique<NamedExperiment>("my-controller"));
  testing::internal::CaptureStdout();
  EXPECT_EQ(Main({"my_app", "config", "my-controller", "--set", "t_final_s=2.5"}, std::move(extra)),
            exit_code::kOk);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "t_final_s = 2.5\n");
  testing::internal::CaptureStdout();
  EXPECT_EQ(Main({"my_app", "list"}, {}), exit_code::kOk);
  EXPECT_NE(testing::internal::GetCapturedStdout().find("my-controller  test experiment\n"), std::string::npos);
}

TEST(SlungMainExtensionTest, ListControllersShowsEveryRegisteredOuterLoopType) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(Main({"my_app", "list", "--controllers"}, {}), exit_code::kOk);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(out.rfind("path-following  the paper's virtual control force", 0), 0u) << out;
  EXPECT_EQ(out.find("sec5"), std::string::npos) << out;  // experiments are not outer loops
}

TEST(SlungMainExtensionTest, ExtraExperimentWithATakenNameIsRefused) {
  std::vector<std::unique_ptr<Experiment>> extra;
  extra.push_back(std::make_unique<NamedExperiment>("sec5"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(Main({"my_app", "list"}, std::move(extra)), exit_code::kSoftware);
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "slung: ExperimentRegistry: experiment 'sec5' is registered twice; give the new one "
            "another name\n");
}

}  // namespace
}  // namespace slung::experiments

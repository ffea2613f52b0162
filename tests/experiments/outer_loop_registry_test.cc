// The controller hook: `controller.type` selects an OuterLoopRegistry type in
// every closed-loop experiment. A registered type that builds the paper's
// controller must fly the same run, bit for bit, as the default.
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "closed_loop_config.h"
#include "config_builder.h"
#include "exit_codes.h"
#include "experiment_registry.h"
#include "memory_record.h"
#include "outer_loop_registry.h"
#include "path_following_controller.h"
#include "run_command.h"

namespace slung::experiments {
namespace {

// One key, to exercise the type's own table; the loop is the paper's.
struct CopyParams {
  double scale = 1.0;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Field("scale", &scale, "1", schema::Positive()));
  }
};

OuterLoopType PaperCopy(const std::string& name, const std::string& block = "controller") {
  return MakeOuterLoopType<CopyParams>(
      name, "the paper's controller, registered again",
      [block](const OuterLoopSetup& s, const CopyParams&, DiagramBuilder* b) -> control::OuterLoop& {
        const ClosedLoopConfig& c = s.closed_loop;
        return b->AddSystem<control::PathFollowingController>(
            block, c.model, control::Path(c.segments, c.path_options), c.controller);
      });
}

// sec5 on Kane for `t_final_s`, with `sets` on top, into memory.
struct Outcome {
  std::vector<std::string> problems;
  RunOutcome run;
  std::unique_ptr<MemoryRecord> record = std::make_unique<MemoryRecord>();
};
Outcome Sec5(const std::vector<std::string>& sets, double t_final_s = 1.0) {
  const Experiment& sec5 = *ExperimentRegistry::Global().Find("sec5");
  ConfigBuilder builder(sec5.DefaultConfig(), sec5.OptionalConfig());
  builder.Set("plant=\"kane\"");
  builder.SetNumber("t_final_s", t_final_s, "test");
  for (const auto& s : sets) builder.Set(s);
  Outcome out;
  out.problems = builder.Errors();
  if (!out.problems.empty()) return out;
  out.problems = sec5.Validate(builder.config());
  if (!out.problems.empty()) return out;
  RunRequest request;
  out.run = RunToMemory(sec5, builder.config(), out.record.get(), request);
  return out;
}

std::string Joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

TEST(OuterLoopRegistryTest, DefaultIsThePapersControllerAndUnknownTypesAreNamed) {
  EXPECT_NE(OuterLoopRegistry::Global().Find("path-following"), nullptr);
  const toml::table defaults = ExperimentRegistry::Global().Find("sec5")->DefaultConfig();
  EXPECT_EQ(defaults["controller"]["type"].value<std::string>(), "path-following");
  const Outcome bad = Sec5({"controller.type=\"nope\""});
  ASSERT_EQ(bad.problems.size(), 1u) << Joined(bad.problems);
  EXPECT_NE(bad.problems[0].find("controller.type: = \"nope\" is not an outer-loop type"), std::string::npos);
  EXPECT_NE(bad.problems[0].find("use one of: path-following"), std::string::npos) << bad.problems[0];
}

TEST(OuterLoopRegistryTest, ARegisteredTypeFliesTheSameRunBitForBit) {
  OuterLoopRegistry::Global().Register(PaperCopy("paper-copy"));
  const toml::table defaults = ExperimentRegistry::Global().Find("sec6-position")->DefaultConfig();
  EXPECT_EQ(defaults["controller"]["paper-copy"]["scale"].value<double>(), 1.0);  // its table, in every closed loop

  const Outcome a = Sec5({});
  const Outcome b = Sec5({"controller.type=\"paper-copy\""});
  ASSERT_TRUE(a.problems.empty() && b.problems.empty()) << Joined(a.problems) << Joined(b.problems);
  EXPECT_EQ(a.run.status, "ok");
  EXPECT_EQ(b.run.status, "ok");
  int compared = 0;
  for (const auto& [path, dataset] : a.record->datasets()) {
    if (path == "/config" || path == "/summary/wall_time_s") continue;
    const MemoryRecord::Dataset* other = b.record->Find(path);
    ASSERT_NE(other, nullptr) << path;
    // Bit for bit, NaN included (a metric of a segment not reached is NaN).
    ASSERT_EQ(dataset.values.size(), other->values.size()) << path;
    if (!dataset.values.empty()) {  // memcmp takes no null pointer, even for 0 bytes
      EXPECT_EQ(std::memcmp(dataset.values.data(), other->values.data(), dataset.values.size() * sizeof(double)), 0)
          << path;
    }
    EXPECT_EQ(dataset.text, other->text) << path;
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<int>(b.record->datasets().size()) - 2);
  EXPECT_GT(compared, 60);
  ASSERT_NE(a.record->Find("/summary/max_tension_N"), nullptr);

  // The type's keys go through the schema's checks.
  const Outcome bad = Sec5({"controller.type=\"paper-copy\"", "controller.paper-copy.scale=-1"});
  ASSERT_EQ(bad.problems.size(), 1u) << Joined(bad.problems);
  EXPECT_NE(bad.problems[0].find("controller.paper-copy.scale"), std::string::npos) << bad.problems[0];
  OuterLoopRegistry::Global().Unregister("paper-copy");
  EXPECT_EQ(OuterLoopRegistry::Global().Find("paper-copy"), nullptr);
}

TEST(OuterLoopRegistryTest, RefusesBadNamesTwiceRegisteredTypesAndBrokenFactories) {
  EXPECT_THROW(OuterLoopRegistry::Global().Register(PaperCopy("path-following")), std::logic_error);
  EXPECT_THROW(OuterLoopRegistry::Global().Register(PaperCopy("has space")), std::logic_error);
  EXPECT_THROW(OuterLoopRegistry::Global().Register(PaperCopy("")), std::logic_error);
  // A factory that breaks the contract fails the run, naming the type.
  OuterLoopRegistry::Global().Register(PaperCopy("misnamed", "outer"));
  const Outcome misnamed = Sec5({"controller.type=\"misnamed\""});
  EXPECT_NE(misnamed.run.code, exit_code::kOk);
  EXPECT_NE(misnamed.run.status.find("outer-loop type \"misnamed\" named its block \"outer\""), std::string::npos)
      << misnamed.run.status;
  OuterLoopRegistry::Global().Unregister("misnamed");
}

}  // namespace
}  // namespace slung::experiments

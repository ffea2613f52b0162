// Values that mean "none" without a sentinel: simulator.max_step_size = inf
// (no cap; 0 is refused naming the fix), the optional attachment.below_cm_m
// (unset keeps each quad's attachment, 0 puts every cable at the quad CM),
// and `slung config`'s commented line for each unset optional key, which
// reads back to the same configuration.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config_builder.h"
#include "config_text.h"
#include "experiment_registry.h"
#include "lab_config.h"
#include "scenario_config.h"

namespace slung::experiments {
namespace {

const Experiment& Find(const std::string& name) {
  const Experiment* e = ExperimentRegistry::Global().Find(name);
  if (e == nullptr) throw std::runtime_error("no experiment " + name);
  return *e;
}

// The builder's and the experiment's problems with `sets` applied.
std::vector<std::string> Problems(const std::string& experiment, const std::vector<std::string>& sets,
                                  toml::table* config = nullptr) {
  const Experiment& e = Find(experiment);
  ConfigBuilder builder(e.DefaultConfig(), e.OptionalConfig());
  for (const std::string& s : sets) builder.Set(s);
  std::vector<std::string> problems = builder.Errors();
  if (problems.empty()) problems = e.Validate(builder.config());
  if (config != nullptr) *config = builder.config();
  return problems;
}

using Lines = std::vector<std::string>;

TEST(ConfigOptionalTest, MaxStepSizeInfIsNoCapAndZeroIsRefusedWithTheFix) {
  for (const char* experiment : {"demo", "sec5", "hover-perturbed"}) {
    toml::table config;
    EXPECT_EQ(Problems(experiment, {"simulator.max_step_size=inf"}, &config), Lines{}) << experiment;
    EXPECT_TRUE(std::isinf(config.at_path("simulator.max_step_size").value_or(0.0))) << experiment;
    EXPECT_EQ(Problems(experiment, {"simulator.max_step_size=0"}),
              Lines{"simulator.max_step_size: = 0 s; it must be > 0; use inf for no cap"})
        << experiment;
  }
  EXPECT_EQ(Problems("sec5", {"simulator.max_step_size=-inf"}),
            Lines{"key 'simulator.max_step_size' = -inf is not a finite number; use a finite value"});
  // Elsewhere inf is still refused.
  EXPECT_EQ(Problems("sec5", {"payload.mass_kg=inf"}),
            Lines{"key 'payload.mass_kg' = inf is not a finite number; use a finite value"});
}

TEST(ConfigOptionalTest, FixedStepNeedsAFiniteMaxStepSize) {
  const Lines fixed = {"simulator.integration_scheme=\"arkode_erk\"", "simulator.use_error_control=false"};
  Lines with_inf = fixed;
  with_inf.push_back("simulator.max_step_size=inf");
  EXPECT_EQ(Problems("sec5", with_inf),
            Lines{"simulator.max_step_size: = inf s: use_error_control = false needs a finite step (the "
                  "fixed step), e.g. 0.002"});
  EXPECT_EQ(Problems("sec5", fixed), Lines{});
}

// The true plant's d_j (F_j, m) after the lab tables, with quad 2 given its own d_j.
std::vector<Eigen::Vector3d> Attachments(const Lines& sets, LabConfig* lab) {
  toml::table config;
  const Lines problems = Problems("sec6-position", sets, &config);
  EXPECT_EQ(problems, Lines{});
  Lines parse_problems;
  ScenarioConfig scenario = ParseScenario(config, &parse_problems);
  scenario.description.quads[1].attachment_B_m = Eigen::Vector3d(0.01, -0.02, 0.03);
  *lab = ParseLab(config, scenario, 0.02, &parse_problems);
  EXPECT_EQ(parse_problems, Lines{});
  std::vector<Eigen::Vector3d> d;
  for (const auto& q : WithLabAttachment(scenario, *lab).description.quads) d.push_back(q.attachment_B_m);
  return d;
}

TEST(ConfigOptionalTest, AttachmentBelowCmUnsetKeepsEachQuadsAttachment) {
  LabConfig lab;
  const auto unset = Attachments({}, &lab);
  EXPECT_FALSE(lab.attachment_below_cm_m.has_value());
  ASSERT_EQ(unset.size(), 3u);
  EXPECT_EQ(unset[0], Eigen::Vector3d::Zero());
  EXPECT_EQ(unset[1], Eigen::Vector3d(0.01, -0.02, 0.03));

  const auto at_cm = Attachments({"attachment.below_cm_m=0"}, &lab);
  EXPECT_EQ(lab.attachment_below_cm_m, 0.0);
  for (const auto& d : at_cm) EXPECT_EQ(d, Eigen::Vector3d::Zero());

  const auto below = Attachments({"attachment.below_cm_m=0.05"}, &lab);
  EXPECT_EQ(lab.attachment_below_cm_m, 0.05);
  for (const auto& d : below) EXPECT_EQ(d, Eigen::Vector3d(0.0, 0.0, 0.05));
}

Lines SplitLines(const std::string& text) {
  Lines lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The lines of `text` after the line `header`, up to the next header.
Lines Section(const std::string& text, const std::string& header) {
  const Lines all = SplitLines(text);
  auto it = std::find(all.begin(), all.end(), header);
  Lines out;
  for (++it; it < all.end() && (it->empty() || (*it)[0] != '['); ++it) {
    if (!it->empty()) out.push_back(*it);
  }
  return out;
}

TEST(ConfigTextTest, EveryUnsetOptionalKeyIsACommentedLineInItsTable) {
  const Experiment& e = Find("sec5");
  const std::string text = ConfigText(e.DefaultConfig(), e.OptionalConfig());
  EXPECT_EQ(Section(text, "[attachment]"),
            Lines{"# below_cm_m = <m>  (optional; unset: each quad keeps its own attachment_m)"});
  EXPECT_EQ(Section(text, "[controller_model]"),
            Lines{"# payload_mass_kg = <kg>  (optional; unset: the true payload.mass_kg)"});
  const Lines controller = Section(text, "[controller]");
  EXPECT_EQ(controller.back(), "# weights = <array>  (optional; unset: a_j = 1/N)");
  EXPECT_EQ(Section(text, "[attitude]").back(), "# max_thrust_N = <N>  (optional; unset: no thrust limit)");
  EXPECT_EQ(Section(text, "[[path.segment]]").back(),
            "# leave_time_s = <s>  (optional; unset: left by the plane-crossing rule)");
}

TEST(ConfigTextTest, SetKeysPrintAsToTomlTextAndTheTextReadsBack) {
  for (const char* name : {"sec5", "sec6-uncertain-position", "demo"}) {
    const Experiment& e = Find(name);
    toml::table config;
    ASSERT_EQ(Problems(name, {}, &config), Lines{}) << name;
    const std::string text = ConfigText(config, e.OptionalConfig());
    Lines kept;
    for (const std::string& line : SplitLines(text)) {
      if (line.rfind("# ", 0) != 0) kept.push_back(line);
    }
    Lines plain = SplitLines(ToTomlText(config));
    while (!kept.empty() && kept.back().empty() && kept.size() > plain.size()) kept.pop_back();
    EXPECT_EQ(kept, plain) << name;
    ConfigBuilder back(e.DefaultConfig(), e.OptionalConfig());
    back.MergeText(text, "printed");
    ASSERT_EQ(back.Errors(), Lines{}) << name;
    EXPECT_EQ(back.config(), config) << name;
  }
  // A set optional key prints as a value, not as a comment.
  const Experiment& uncertain = Find("sec6-uncertain-position");
  toml::table config;
  ASSERT_EQ(Problems("sec6-uncertain-position", {"attachment.below_cm_m=0.05"}, &config), Lines{});
  const std::string text = ConfigText(config, uncertain.OptionalConfig());
  EXPECT_EQ(Section(text, "[attachment]"), Lines{"below_cm_m = 0.05"});
  EXPECT_EQ(Section(text, "[controller_model]"), Lines{"payload_mass_kg = 1.3"});
  const Lines first_segment = Section(text, "[[path.segment]]");
  EXPECT_NE(std::find(first_segment.begin(), first_segment.end(), "leave_time_s = 10.0"), first_segment.end());
  for (const std::string& line : first_segment) EXPECT_EQ(line.find("# leave_time_s"), std::string::npos);
}

}  // namespace
}  // namespace slung::experiments

#include "sec6_experiment.h"

#include <memory>

#include "closed_loop_config.h"
#include "path_following_gains.h"
#include "scenario_config.h"

namespace slung::experiments {

namespace {
constexpr double kStepTime_s = 10.0;
constexpr double kHeight_m = -1.0;  // payload CM z in F_I (NED): 1 m above the origin.
constexpr double kUnmodelledObject_kg = 0.2;

bool IsAttitude(Sec6Experiment::Scenario s) {
  return s == Sec6Experiment::Scenario::kAttitude ||
         s == Sec6Experiment::Scenario::kUncertainAttitude;
}
bool IsUncertain(Sec6Experiment::Scenario s) {
  return s == Sec6Experiment::Scenario::kUncertainPosition ||
         s == Sec6Experiment::Scenario::kUncertainAttitude;
}

toml::table PointSegment(const Eigen::Vector3d& target_I_m, double yaw_deg) {
  // A point has no direction, radius or speed; they keep their defaults so
  // that a user's [[path.segment]] may turn it into a line.
  return toml::table{{"type", "point"},
                     {"point_m", TomlArray(target_I_m)},
                     {"direction", TomlArray(Eigen::Vector3d::UnitX())},
                     {"radius_m", 1.0},
                     {"speed_mps", 0.0},
                     {"payload_yaw_deg", yaw_deg}};
}
}  // namespace

std::string Sec6Experiment::name() const {
  switch (scenario_) {
    case Scenario::kPosition: return "sec6-position";
    case Scenario::kAttitude: return "sec6-attitude";
    case Scenario::kUncertainPosition: return "sec6-uncertain-position";
    case Scenario::kUncertainAttitude: return "sec6-uncertain-attitude";
  }
  return "";
}

std::string Sec6Experiment::description() const {
  const std::string what = IsAttitude(scenario_) ? "payload yaw step -20 -> +20 deg"
                                                 : "payload position step x -0.3 -> 0.6 m";
  return "the paper's Sec. VI flight test " +
         std::string(IsUncertain(scenario_) ? "C (unmodelled 200 g object): " : "") + what +
         " at t = 10 s, 50 Hz outer loop, flight-test gains";
}

toml::table Sec6Experiment::DefaultConfig() const {
  toml::table t = DefaultScenarioTable(/*with_disturbances=*/false);
  for (auto&& [k, v] : DefaultClosedLoopTable()) t.insert(k, v);
  t.insert_or_assign("t_final_s", 40.0);

  const bool attitude = IsAttitude(scenario_);
  const Eigen::Vector3d first_I_m(attitude ? 0.0 : -0.3, 0.0, kHeight_m);
  const Eigen::Vector3d second_I_m(attitude ? 0.0 : 0.6, 0.0, kHeight_m);
  const double first_yaw_deg = attitude ? -20.0 : 0.0;
  const double second_yaw_deg = attitude ? 20.0 : 0.0;

  toml::table& payload = *t["payload"].as_table();
  payload.insert_or_assign("initial_position_m", TomlArray(first_I_m));
  payload.insert_or_assign("initial_euler_deg", TomlArray(Eigen::Vector3d(0.0, 0.0, first_yaw_deg)));
  if (IsUncertain(scenario_)) {
    const double model_kg = payload["mass_kg"].value<double>().value_or(0.0);
    payload.insert_or_assign("mass_kg", model_kg + kUnmodelledObject_kg);
    (*t["controller_model"].as_table()).insert_or_assign("payload_mass_kg", model_kg);
  }

  toml::table& ctl = *t["controller"].as_table();
  const control::PathFollowingGains g = control::PathFollowingGains::FlightTest();
  ctl.insert_or_assign("period_s", 0.02);
  ctl.insert_or_assign("k_v_per_s", TomlArray(g.k_v_per_s));
  ctl.insert_or_assign("K0_Nspm", TomlArray(g.K0_Nspm));
  ctl.insert_or_assign("k_r_per_s", TomlArray(g.k_r_per_s));
  ctl.insert_or_assign("quad_yaw", "zero");
  (*t["estimator"].as_table()).insert_or_assign("period_s", 0.02);

  toml::table first = PointSegment(first_I_m, first_yaw_deg);
  first.insert("leave_time_s", kStepTime_s);
  toml::array segments;
  segments.push_back(std::move(first));
  segments.push_back(PointSegment(second_I_m, second_yaw_deg));
  (*t["path"].as_table()).insert_or_assign("segment", std::move(segments));

  toml::table& sim = *t["simulator"].as_table();
  sim.insert_or_assign("integration_scheme", "arkode_erk");
  sim.insert_or_assign("max_step_size", 0.001);
  sim.insert_or_assign("accuracy", 1e-6);
  return t;
}

}  // namespace slung::experiments

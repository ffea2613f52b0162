#include "sec6_experiment.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// A point has no direction, radius or speed; they keep their defaults
// (speed 0) so that a user's [[path.segment]] may turn it into a line.
SegmentTable PointSegment(const Eigen::Vector3d& target_I_m, double yaw_deg) {
  SegmentTable s;
  s.type = "point";
  s.point_m = target_I_m;
  s.speed_mps = 0.0;
  s.payload_yaw_deg = yaw_deg;
  return s;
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
  ScenarioTables scenario(/*with_disturbances=*/false);
  ClosedLoopConfig loop;
  scenario.config.t_final_s = 40.0;

  const bool attitude = IsAttitude(scenario_);
  const Eigen::Vector3d first_I_m(attitude ? 0.0 : -0.3, 0.0, kHeight_m);
  const Eigen::Vector3d second_I_m(attitude ? 0.0 : 0.6, 0.0, kHeight_m);
  const double first_yaw_deg = attitude ? -20.0 : 0.0;
  const double second_yaw_deg = attitude ? 20.0 : 0.0;

  PayloadTable& payload = scenario.plant_tables.payload;
  payload.initial_position_m = first_I_m;
  payload.initial_euler_deg = Eigen::Vector3d(0.0, 0.0, first_yaw_deg);
  if (IsUncertain(scenario_)) {
    double& mass_kg = scenario.plant_tables.description.payload_mass_kg;
    loop.keys.payload_mass_kg = mass_kg;
    mass_kg += kUnmodelledObject_kg;
  }

  loop.controller.period_s = 0.02;
  loop.controller.gains = control::PathFollowingGains::FlightTest();
  loop.estimator.period_s = 0.02;
  loop.keys.segments = {PointSegment(first_I_m, first_yaw_deg), PointSegment(second_I_m, second_yaw_deg)};
  loop.keys.segments[0].leave_time_s = kStepTime_s;

  SimulatorConfig& sim = scenario.config.simulator;
  sim.integration_scheme = "arkode_erk";
  sim.max_step_size = 0.001;
  sim.accuracy = 1e-6;
  return DefaultClosedLoopExperimentTable(scenario, loop);
}

namespace {
// First time after t_from from which |err| stays within band, measured from
// t_from; NaN when it is still outside at the last sample.
double SettlingTime(const std::vector<double>& t, const std::vector<double>& err, double band,
                    double t_from) {
  long last_outside = -1;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] >= t_from && std::abs(err[k]) > band) last_outside = static_cast<long>(k);
  }
  if (last_outside < 0) return 0.0;
  if (last_outside + 1 >= static_cast<long>(t.size())) return std::numeric_limits<double>::quiet_NaN();
  return t[last_outside + 1] - t_from;
}

// Mean of row `row` (or of the column norms when row < 0) over t >= t_end − 5 s.
double MeanLast5s(const Trace& trace, int row) {
  if (trace.samples() == 0) return std::numeric_limits<double>::quiet_NaN();
  if (row < 0) return MeanNormOver(trace, trace.t_s.back() - 5.0, std::numeric_limits<double>::infinity());
  double sum = 0.0;
  long count = 0;
  for (int k = 0; k < trace.samples(); ++k) {
    if (trace.t_s[k] < trace.t_s.back() - 5.0) continue;
    sum += trace.values(row, k);
    ++count;
  }
  return sum / static_cast<double>(count);
}
}  // namespace

std::vector<Metric> Sec6Experiment::ExperimentMetrics(const std::map<std::string, Trace>& traces,
                                                      const toml::table& config) const {
  const Trace& ep = traces.at("position_error");
  const Trace& dT = traces.at("delta_T_hat");
  std::vector<Metric> m = {
      {"mean_path_error_last5s_m", MeanLast5s(ep, -1), "m", "mean |e_p| over the last 5 s"},
      {"mean_attitude_error_last5s", MeanLast5s(traces.at("attitude_error"), -1), "1",
       "mean |e_r| over the last 5 s"},
      {"mean_delta_T_hat_last5s_x_N", MeanLast5s(dT, 0), "N", "mean Delta_T_hat,x over the last 5 s, F_I"},
      {"mean_delta_T_hat_last5s_y_N", MeanLast5s(dT, 1), "N", "mean Delta_T_hat,y over the last 5 s, F_I"},
      {"mean_delta_T_hat_last5s_z_N", MeanLast5s(dT, 2), "N", "mean Delta_T_hat,z over the last 5 s, F_I"},
      {"mean_delta_R_hat_norm_last5s_Nm", MeanLast5s(traces.at("delta_R_hat"), -1), "N m",
       "mean |Delta_R_hat| over the last 5 s, F_P"}};
  const toml::array* segments = config["path"]["segment"].as_array();
  if (segments == nullptr || segments->size() < 2) return m;
  const toml::node_view<const toml::node> first{(*segments)[0]}, second{(*segments)[1]};
  const double t_step = first["leave_time_s"].value<double>().value_or(kStepTime_s);
  if (IsAttitude(scenario_)) {
    const Trace& cmd = traces.at("payload_yaw_command");
    const Trace& euler = traces.at("payload_euler_deg");
    if (cmd.samples() == 0 || euler.samples() == 0) return m;
    const double to_deg = 180.0 / M_PI;
    const double final_deg = cmd.values(0, cmd.samples() - 1) * to_deg;
    const double step_deg = std::abs(final_deg - cmd.values(0, 0) * to_deg);
    double peak = 0.0;
    std::vector<double> err(euler.samples());
    for (int k = 0; k < euler.samples(); ++k) {
      err[k] = euler.values(2, k) - final_deg;
      if (euler.t_s[k] >= t_step) peak = std::max(peak, err[k]);
    }
    m.push_back({"yaw_overshoot_pct", 100.0 * peak / step_deg, "%", "payload yaw overshoot past the final command"});
    m.push_back({"yaw_settling_after_step_s", SettlingTime(euler.t_s, err, 0.02 * step_deg, t_step), "s",
                 "2 % settling time of the payload yaw after the step"});
  } else {
    const double step_m = std::abs(second["point_m"][0].value<double>().value_or(0.0) -
                                   first["point_m"][0].value<double>().value_or(0.0));
    double peak = 0.0;
    std::vector<double> err(ep.samples());
    for (int k = 0; k < ep.samples(); ++k) {
      err[k] = ep.values(0, k);
      if (ep.t_s[k] >= t_step) peak = std::max(peak, err[k]);
    }
    m.push_back({"x_overshoot_pct", 100.0 * peak / step_m, "%", "x overshoot past the final set point"});
    m.push_back({"x_settling_after_step_s", SettlingTime(ep.t_s, err, 0.02 * step_m, t_step), "s",
                 "2 % settling time of e_p,x after the step"});
  }
  return m;
}

}  // namespace slung::experiments

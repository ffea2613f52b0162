#include "sec5_experiment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "closed_loop_config.h"
#include "scenario_config.h"

namespace slung::experiments {

std::string Sec5Experiment::description() const {
  return "the paper's Sec. V path-following simulation (Tables 1-4): virtual force + UDE + "
         "attitude tracker, Simbody or Kane plant";
}

toml::table Sec5Experiment::DefaultConfig() const {
  ScenarioTables scenario(/*with_disturbances=*/true);
  // The discrete loops restart the integrator every 2 ms: a one-step method
  // restarts for free, where BDF falls back to order 1 (10x the cost here).
  // Steps of at most the attitude loop's 2 ms period: its updates restart the
  // integrator every 2 ms anyway, so this is one step per period, and error
  // control still splits a step that misses the accuracy. A 1 ms cap doubles
  // the steps and moves the payload by ~1e-7 m (docs/performance.md).
  SimulatorConfig& sim = scenario.config.simulator;
  sim.integration_scheme = "arkode_erk";
  sim.max_step_size = 0.002;
  sim.accuracy = 1e-6;
  return DefaultClosedLoopExperimentTable(scenario, ClosedLoopConfig{});
}

std::vector<Metric> Sec5Experiment::ExperimentMetrics(const std::map<std::string, Trace>& traces,
                                                      const toml::table& config) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // The L2 window ends before P3 and at the latest 58 s: the end of the quiet
  // stretch after the sinusoids in the default scenario.
  constexpr double kL2WindowEnd_s = 58.0;
  const Trace& ep = traces.at("position_error");
  const std::vector<double> sw = ChangeTimes(traces.at("segment_index"));
  const auto switch_time = [&](std::size_t i) { return i < sw.size() ? sw[i] : kNaN; };
  const double t_arc = switch_time(0), t_l2 = switch_time(1), t_p3 = switch_time(2);
  const double t_end = ep.samples() > 0 ? ep.t_s.back() : kNaN;
  const double sd_on = config["disturbance"]["sinusoid_on_s"].value<double>().value_or(kNaN);
  const double sd_off = config["disturbance"]["sinusoid_off_s"].value<double>().value_or(kNaN);
  const double gd_on = config["disturbance"]["gust_on_s"].value<double>().value_or(kNaN);
  const double gd_off = config["disturbance"]["gust_off_s"].value<double>().value_or(kNaN);
  const double l2_end = std::min(t_p3, kL2WindowEnd_s);
  const bool gust_seen = !std::isnan(MaxNormOver(ep, gd_on, gd_off));
  const bool sd_seen = !std::isnan(MaxNormOver(ep, sd_on, sd_off));
  return {
      {"switch_time_arc_s", t_arc, "s", "L1 -> arc"},
      {"switch_time_L2_s", t_l2, "s", "arc -> L2"},
      {"switch_time_P3_s", t_p3, "s", "L2 -> L3 (P3)"},
      {"mean_path_error_last5s_L1_m", MeanNormOver(ep, t_arc - 5.0, t_arc), "m",
       "mean |e_p| over the last 5 s of L1"},
      {"mean_path_error_last5s_L2_m", t_p3 > sd_off ? MeanNormOver(ep, l2_end - 5.0, l2_end) : kNaN,
       "m", "mean |e_p| over the 5 s before min(P3, 58 s) on L2 (after the sinusoids)"},
      {"mean_path_error_last5s_run_m", MeanNormOver(ep, t_end - 5.0, kInf), "m",
       "mean |e_p| over the last 5 s of the run"},
      {"max_path_error_arc_m", MaxNormOver(ep, t_arc, std::isnan(t_l2) ? kInf : t_l2), "m",
       "max |e_p| on the arc"},
      {"max_path_error_gust_m", gust_seen ? MaxNormOver(ep, gd_on, gd_off + 5.0) : kNaN, "m",
       "max |e_p| from the gust onset to 5 s after it ends"},
      {"max_path_error_after_P3_m", MaxNormOver(ep, t_p3, kInf), "m", "max |e_p| after the P3 switch"},
      {"max_path_error_sinusoids_m", sd_seen ? MaxNormOver(ep, sd_on, sd_off + 5.0) : kNaN, "m",
       "max |e_p| from the sinusoids' onset to 5 s after they end"},
  };
}

}  // namespace slung::experiments

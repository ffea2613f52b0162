#include "monitor_limits.h"

namespace slung::experiments {

toml::table DefaultMonitorsTable() {
  const MonitorLimits m;
  return toml::table{{"tension_weight_multiple", m.tension_weight_multiple},
                     {"max_payload_speed_mps", m.max_payload_speed_mps},
                     {"max_payload_spin_radps", m.max_payload_spin_radps},
                     {"max_energy_excess_J", m.max_energy_excess_J},
                     {"below_horizontal_grace_s", m.below_horizontal_grace_s},
                     {"stall_window_s", m.stall_window_s},
                     {"min_mean_step_s", m.min_mean_step_s},
                     {"realtime_window_s", m.realtime_window_s},
                     {"min_realtime_factor", m.min_realtime_factor}};
}

MonitorLimits ParseMonitors(const ConfigReader& r) {
  MonitorLimits m;
  m.tension_weight_multiple = r.NonNegative("tension_weight_multiple", m.tension_weight_multiple, "");
  m.max_payload_speed_mps = r.NonNegative("max_payload_speed_mps", m.max_payload_speed_mps, "m/s");
  m.max_payload_spin_radps = r.NonNegative("max_payload_spin_radps", m.max_payload_spin_radps, "rad/s");
  m.max_energy_excess_J = r.NonNegative("max_energy_excess_J", m.max_energy_excess_J, "J");
  m.below_horizontal_grace_s = r.NonNegative("below_horizontal_grace_s", m.below_horizontal_grace_s, "s");
  m.stall_window_s = r.NonNegative("stall_window_s", m.stall_window_s, "s");
  m.min_mean_step_s = r.NonNegative("min_mean_step_s", m.min_mean_step_s, "s");
  m.realtime_window_s = r.NonNegative("realtime_window_s", m.realtime_window_s, "s");
  m.min_realtime_factor = r.NonNegative("min_realtime_factor", m.min_realtime_factor, "");
  return m;
}

}  // namespace slung::experiments

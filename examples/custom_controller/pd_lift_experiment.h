#pragma once

#include <string>
#include <vector>

#include "slung/experiments/experiment.h"

namespace custom {

/// `pd-lift`: the scenario of `sec5` (Table 1 plant, Table 3 path, Table 4
/// disturbances, the same initial state, either plant) flown by
/// PdLiftController instead of the paper's virtual control and UDE, with the
/// same Eq. (20) attitude trackers at 500 Hz.
///
/// Keys: sec5's scenario keys, [path], [attitude] and [controller_model], plus
/// [pd]: `period_s` and the PdLiftGains (`k_p_per_s2`, `k_d_per_s`,
/// `max_acceleration_mps2`, `k_R_per_s2`, `k_W_per_s`, `k_tip_per_s2`,
/// `k_tip_rate_per_s`), all finite and > 0.
///
/// Logged like sec5 where the quantity exists: /plant/*, /disturbance/*,
/// /attitude_tracker/*, and /controller/{position_error, velocity_error,
/// attitude_error, segment_index, virtual_force, equilibrium_lift,
/// cable_tip_command, thrust, torque} plus `desired_acceleration`.
class PdLiftExperiment final : public slung::experiments::Experiment {
 public:
  std::string name() const override { return "pd-lift"; }
  std::string description() const override;
  toml::table DefaultConfig() const override;
  /// sec5's optional controller_model.payload_mass_kg (absent: the true mass).
  toml::table OptionalConfig() const override;
  std::vector<std::string> Validate(const toml::table& config) const override;
  int Run(const toml::table& config, slung::experiments::RunContext& context) const override;
};

}  // namespace custom

#pragma once

#include <string>

#include "closed_loop_experiment.h"

namespace slung::experiments {

/// The flight tests of the paper's Sec. VI, simulated (docs/equations.md §12):
/// point stabilization, e_p = x_p − x_t with v_d = 0, of the Table 1 payload
/// carried by three quadrotors at 1 m height (payload CM at z = −1 m, NED).
/// The outer loop and the UDE run at 50 Hz with the flight-test gains
/// k_v = diag(0.24, 0.24, 0.7), K_0 = diag(6, 6, 9), k_r = diag(0.055, 0.055,
/// 0.15). The command steps at t = 10 s (the paper gives no step times); the
/// runs end at 40 s. No disturbances and no noise by default.
///
/// Scenarios (one registered experiment each):
///  - kPosition (A, `sec6-position`): x_t steps from [−0.3, 0, −1] to
///    [0.6, 0, −1] m, payload yaw held at 0.
///  - kAttitude (B, `sec6-attitude`): payload yaw command steps from −20° to
///    +20° at x_t = [0, 0, −1] m.
///  - kUncertainPosition, kUncertainAttitude (C I/II, `sec6-uncertain-position`,
///    `sec6-uncertain-attitude`): A and B with an unmodelled 200 g object,
///    centred on the payload: true m_p = 1.5 kg, controller and UDE model 1.3 kg.
///
/// Substitution: the paper's quadrotors track their attitude with PX4; here
/// the Eq. (20) tracker at 500 Hz does, as in Sec. V. Quad yaw ψ_j = 0, as in
/// `sec5` (docs/sec5.md, "Findings").
///
/// The lab's motion capture, IMU, rotor actuators, PX4-like inner loop and
/// cable attachment below the quad CM are available as the off-by-default
/// [mocap], [imu], [actuators], [px4] and [attachment] tables (LabConfig).
class Sec6Experiment final : public ClosedLoopExperiment {
 public:
  enum class Scenario { kPosition, kAttitude, kUncertainPosition, kUncertainAttitude };

  explicit Sec6Experiment(Scenario scenario) : scenario_(scenario) {}

  std::string name() const override;
  std::string description() const override;
  toml::table DefaultConfig() const override;

 protected:
  /// The figures of the Sec. VI table in docs/sec6.md: means over the last 5 s, and
  /// the overshoot and 2 % settling time of the stepped quantity (x for A and
  /// C-I, payload yaw for B and C-II).
  std::vector<Metric> ExperimentMetrics(const std::map<std::string, Trace>& traces,
                                        const toml::table& config) const override;

 private:
  Scenario scenario_;
};

}  // namespace slung::experiments

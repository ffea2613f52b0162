#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiment.h"

namespace slung::experiments {

/// `slung run demo`: a Simbody pendulum (SimbodyPendulum) held at a target
/// angle by a PD controller sampled at controller.period_s (PdController
/// followed by a ZeroOrderHold, so the torque is piecewise constant):
///
///   pendulum.angle, pendulum.rate → pd → controller (ZOH) → pendulum.torque
///
/// The initial angle is pendulum.initial_angle_rad plus a N(0, σ²) draw with
/// σ = pendulum.initial_angle_noise_rad from std::mt19937_64(seed).
///
/// Logged: /pendulum/{t, angle, rate} every logging.period_s and
/// /controller/{t, torque_Nm} every controller.period_s.
class DemoExperiment final : public Experiment {
 public:
  std::string name() const override { return "demo"; }
  std::string description() const override;
  toml::table DefaultConfig() const override;
  std::vector<std::string> Validate(const toml::table& config) const override;
  int Run(const toml::table& config, RunContext& context) const override;
};

}  // namespace slung::experiments

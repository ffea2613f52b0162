#pragma once

#include "closed_loop_experiment.h"

namespace slung::experiments {

/// `sec5`: the paper's Sec. V simulation. Three quadrotors (Table 1, J_j per
/// docs/equations.md erratum 17), Table 2 gains, the Table 3 path (L1, arc, L2, L3 with a 90° yaw
/// step at P3), Table 4 disturbances (constants, sinusoids 38-48 s, 5 N gust
/// 68-73 s, band-limited white noise), payload starting at [5, 5, −3] m with
/// 10° roll. 100 Hz outer loop and estimator, 500 Hz attitude loop, Simbody
/// plant by default. Every interpretation of docs/equations.md is a config key.
class Sec5Experiment final : public ClosedLoopExperiment {
 public:
  std::string name() const override { return "sec5"; }
  std::string description() const override;
  toml::table DefaultConfig() const override;

 protected:
  /// The figures of the Sec. V table in docs/sec5.md (mean ‖e_p‖ over the quiet
  /// windows, maxima on the arc, under the gust and after P3) and the segment
  /// switch times.
  std::vector<Metric> ExperimentMetrics(const std::map<std::string, Trace>& traces,
                                        const toml::table& config) const override;
};

}  // namespace slung::experiments

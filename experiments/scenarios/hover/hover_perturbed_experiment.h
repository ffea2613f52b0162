#pragma once

#include "experiment.h"

namespace slung::experiments {

/// `hover-perturbed`: open loop. Each quadrotor's thrust is
/// (m_j + m_p/N)·g·thrust_factor (default 1.001) along its body −z; the
/// payload starts tilted 10° about x, quad 1 with 0.5 m/s along x (as a cable
/// tip rate v_1), Table 1 parameters, no disturbances, 100 s. Runs on either
/// plant (`--set plant=simbody|simbody-tree|simbody-constraint|kane`); used
/// by `slung compare` to measure the agreement of the two plants.
class HoverPerturbedExperiment final : public Experiment {
 public:
  std::string name() const override { return "hover-perturbed"; }
  std::string description() const override;
  toml::table DefaultConfig() const override;
  std::vector<std::string> Validate(const toml::table& config) const override;
  int Run(const toml::table& config, RunContext& context) const override;
};

}  // namespace slung::experiments

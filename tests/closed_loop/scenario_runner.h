#pragma once

// Test helpers: build an experiment's effective configuration from its
// defaults plus overrides, and run its closed loop in memory (no HDF5),
// sampling outputs every `sample_period_s`.

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "closed_loop_diagram.h"
#include "config_builder.h"
#include "experiment_registry.h"
#include "run_diagnostics.h"
#include "simulator.h"

namespace slung::experiments::testing {

/// The experiment's defaults with `sets` ("key=value") applied; fails the test on problems.
inline toml::table Config(const std::string& experiment, const std::vector<std::string>& sets) {
  const Experiment* e = ExperimentRegistry::Global().Find(experiment);
  EXPECT_NE(e, nullptr) << experiment;
  ConfigBuilder builder(e->DefaultConfig());
  for (const auto& s : sets) builder.Set(s);
  std::vector<std::string> problems = builder.Errors();
  if (problems.empty()) problems = e->Validate(builder.config());
  for (const auto& p : problems) ADD_FAILURE() << p;
  return builder.config();
}

struct ClosedLoopRun {
  SimulatorStatus status;
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> e_p_m;        ///< controller position_error.
  std::vector<Eigen::Vector3d> e_r;          ///< controller attitude_error.
  std::vector<int> segment;
  std::vector<double> min_tension_N;
  std::vector<Eigen::Vector3d> delta_T_hat_N;    ///< UDE estimate Δ̂_T.
  std::vector<Eigen::Vector3d> delta_R_hat_Nm;   ///< UDE estimate Δ̂_R.
  std::vector<Eigen::Vector3d> delta_T_error_N;  ///< Δ̂_T − Δ_T.
  std::vector<Eigen::Vector3d> delta_R_error_Nm;
  /// RunDiagnostics onsets per condition name.
  std::map<std::string, int> diagnostics;
};

/// Runs a closed-loop configuration to its t_final_s.
inline ClosedLoopRun RunClosedLoop(const toml::table& config, double sample_period_s = 0.1) {
  std::vector<std::string> problems;
  const ScenarioConfig scenario = ParseScenario(config, &problems);
  const ClosedLoopConfig closed_loop = ParseClosedLoop(config, scenario, &problems);
  for (const auto& p : problems) ADD_FAILURE() << p;
  ClosedLoopDiagram loop = BuildClosedLoopDiagram(scenario, closed_loop, nullptr);
  Simulator simulator(*loop.diagram, scenario.simulator);
  SetInitialState(scenario, *loop.diagram, *loop.plant, &simulator.get_mutable_context());
  RunDiagnostics diagnostics(*loop.diagram, *loop.plant, loop.tracker, nullptr);
  simulator.set_monitor([&](const Context& c, std::string* reason) { return diagnostics.Check(c, reason); });
  const Diagram& d = *loop.diagram;
  ClosedLoopRun run;
  const long samples = std::lround(scenario.t_final_s / sample_period_s);
  for (long k = 1; k <= samples; ++k) {
    run.status = simulator.AdvanceTo(k * sample_period_s);
    if (!run.status.succeeded()) break;
    const Context& root = simulator.get_context();
    const Context& cc = d.GetSubsystemContext(*loop.controller, root);
    const Context& pc = d.GetSubsystemContext(*loop.plant, root);
    const Context& ec = d.GetSubsystemContext(*loop.estimator, root);
    const Context& tc = d.GetSubsystemContext(*loop.truth, root);
    run.t_s.push_back(root.get_time());
    run.e_p_m.push_back(loop.controller->GetOutputPort("position_error").Eval(cc));
    run.e_r.push_back(loop.controller->GetOutputPort("attitude_error").Eval(cc));
    run.segment.push_back(static_cast<int>(loop.controller->GetOutputPort("segment_index").Eval(cc)(0)));
    run.min_tension_N.push_back(loop.plant->GetOutputPort("cable_tension").Eval(pc).minCoeff());
    run.delta_T_hat_N.push_back(loop.estimator->GetOutputPort("delta_T_hat").Eval(ec));
    run.delta_R_hat_Nm.push_back(loop.estimator->GetOutputPort("delta_R_hat").Eval(ec));
    run.delta_T_error_N.push_back(loop.estimator->GetOutputPort("delta_T_hat").Eval(ec) -
                                  loop.truth->GetOutputPort("delta_T_true").Eval(tc));
    run.delta_R_error_Nm.push_back(loop.estimator->GetOutputPort("delta_R_hat").Eval(ec) -
                                   loop.truth->GetOutputPort("delta_R_true").Eval(tc));
  }
  for (const char* name : {"quaternion_drift", "constraint_violation", "cable_near_horizontal",
                           "negative_tension", "thrust_saturation"}) {
    run.diagnostics[name] = diagnostics.onsets(name);
  }
  return run;
}

/// Mean of f(sample) over samples with t0 ≤ t < t1.
template <typename F>
double MeanOver(const ClosedLoopRun& run, double t0, double t1, F f) {
  double sum = 0.0;
  int n = 0;
  for (size_t k = 0; k < run.t_s.size(); ++k) {
    if (run.t_s[k] >= t0 && run.t_s[k] < t1) {
      sum += f(k);
      ++n;
    }
  }
  EXPECT_GT(n, 0) << "no samples in [" << t0 << ", " << t1 << ")";
  return n ? sum / n : 0.0;
}

/// Maximum of f(sample) (>= 0) over samples with t0 ≤ t < t1; 0 when none.
template <typename F>
double MaxOver(const ClosedLoopRun& run, double t0, double t1, F f) {
  double m = 0.0;
  for (size_t k = 0; k < run.t_s.size(); ++k) {
    if (run.t_s[k] >= t0 && run.t_s[k] < t1) m = std::max(m, f(k));
  }
  return m;
}

/// Index of the first sample at or after t (the last sample when none).
inline size_t SampleAt(const ClosedLoopRun& run, double t_s) {
  size_t k = 0;
  while (k + 1 < run.t_s.size() && run.t_s[k] < t_s - 1e-9) ++k;
  return k;
}

/// First sample time at which the active segment is `segment`.
inline double SwitchTime(const ClosedLoopRun& run, int segment) {
  for (size_t k = 0; k < run.t_s.size(); ++k) {
    if (run.segment[k] >= segment) return run.t_s[k];
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace slung::experiments::testing

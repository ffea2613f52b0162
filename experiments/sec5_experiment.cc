#include "sec5_experiment.h"

#include "closed_loop_config.h"
#include "experiment_registry.h"
#include "scenario_config.h"

namespace slung::experiments {

std::string Sec5Experiment::description() const {
  return "the paper's Sec. V path-following simulation (Tables 1-4): virtual force + UDE + "
         "attitude tracker, Simbody or Kane plant";
}

toml::table Sec5Experiment::DefaultConfig() const {
  toml::table t = DefaultScenarioTable(/*with_disturbances=*/true);
  for (auto&& [k, v] : DefaultClosedLoopTable()) t.insert(k, v);
  t.insert_or_assign("t_final_s", 100.0);
  // NOTES.md §11 suggests ψ_j = ψ_d; with the paper's raw numerical
  // derivatives the 90° step at P3 then commands ω_d = (π/2)/T_s = 157 rad/s
  // and a ~3000 N·m torque spike, and the run diverges (a cable passes the
  // horizontal at t ≈ 59 s). ψ_j = 0 keeps every quad's yaw constant; the
  // payload is unaffected (cables at the quad CMs). README: "Findings".
  (*t["controller"].as_table()).insert_or_assign("quad_yaw", "zero");
  // The discrete loops restart the integrator every 2 ms: a one-step method
  // restarts for free, where BDF falls back to order 1 (10x the cost here).
  // Steps of at most the attitude loop's 2 ms period: its updates restart the
  // integrator every 2 ms anyway, so this is one step per period, and error
  // control still splits a step that misses the accuracy. A 1 ms cap doubles
  // the steps and moves the payload by ~1e-7 m (README "Performance").
  (*t["simulator"].as_table()).insert_or_assign("integration_scheme", "arkode_erk");
  (*t["simulator"].as_table()).insert_or_assign("max_step_size", 0.002);
  (*t["simulator"].as_table()).insert_or_assign("accuracy", 1e-6);
  return t;
}

SLUNG_REGISTER_EXPERIMENT(Sec5Experiment);

}  // namespace slung::experiments

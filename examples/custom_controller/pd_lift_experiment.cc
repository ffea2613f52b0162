#include "pd_lift_experiment.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "pd_lift_controller.h"
#include "slung/control/attitude_tracker.h"
#include "slung/experiments/closed_loop_config.h"
#include "slung/experiments/run_context.h"
#include "slung/experiments/run_diagnostics.h"
#include "slung/experiments/scenario_config.h"
#include "slung/experiments/sec5_experiment.h"
#include "slung/experiments/slung_load_diagram.h"
#include "slung/hdf5/hdf5_logger_builder.h"
#include "slung/systems/diagram_builder.h"
#include "slung/systems/simulator.h"
#include "slung/systems/text_format.h"

namespace custom {

namespace ex = slung::experiments;

namespace {
// The sec5 tables pd-lift does not use.
constexpr const char* kUnused[] = {"controller", "estimator"};

// The [pd] keys with their defaults.
std::vector<std::pair<const char*, double>> PdDefaults() {
  const PdLiftGains g;
  return {{"period_s", 0.01},
          {"k_p_per_s2", g.k_p_per_s2},
          {"k_d_per_s", g.k_d_per_s},
          {"max_acceleration_mps2", g.max_acceleration_mps2},
          {"k_R_per_s2", g.k_R_per_s2},
          {"k_W_per_s", g.k_W_per_s},
          {"k_tip_per_s2", g.k_tip_per_s2},
          {"k_tip_rate_per_s", g.k_tip_rate_per_s}};
}

// sec5's full table with `config` on top, for ParseClosedLoop (which also
// reads the [controller] and [estimator] tables pd-lift leaves out).
toml::table WithSec5Tables(const toml::table& config) {
  toml::table full = ex::Sec5Experiment().DefaultConfig();
  for (auto&& [key, value] : config) {
    if (key.str() != "pd") full.insert_or_assign(key, value);
  }
  return full;
}

double Pd(const toml::table& config, const char* key) {
  return config["pd"][key].value<double>().value_or(NAN);
}

PdLiftGains ParseGains(const toml::table& config) {
  PdLiftGains g;
  g.k_p_per_s2 = Pd(config, "k_p_per_s2");
  g.k_d_per_s = Pd(config, "k_d_per_s");
  g.max_acceleration_mps2 = Pd(config, "max_acceleration_mps2");
  g.k_R_per_s2 = Pd(config, "k_R_per_s2");
  g.k_W_per_s = Pd(config, "k_W_per_s");
  g.k_tip_per_s2 = Pd(config, "k_tip_per_s2");
  g.k_tip_rate_per_s = Pd(config, "k_tip_rate_per_s");
  return g;
}
}  // namespace

std::string PdLiftExperiment::description() const {
  return "example: sec5's scenario flown by a PD on the payload pose + Eq. (18) lift allocation "
         "(no UDE), same attitude trackers";
}

toml::table PdLiftExperiment::DefaultConfig() const {
  toml::table t = ex::Sec5Experiment().DefaultConfig();
  for (const char* key : kUnused) t.erase(key);
  toml::table pd;
  for (const auto& [key, value] : PdDefaults()) pd.insert(key, value);
  t.insert("pd", std::move(pd));
  return t;
}

toml::table PdLiftExperiment::OptionalConfig() const {
  toml::table t = ex::OptionalClosedLoopTable();
  for (const char* key : kUnused) t.erase(key);
  return t;
}

std::vector<std::string> PdLiftExperiment::Validate(const toml::table& config) const {
  std::vector<std::string> problems;
  const ex::ScenarioConfig scenario = ex::ParseScenario(config, &problems);
  ex::ParseClosedLoop(WithSec5Tables(config), scenario, &problems);
  for (const auto& [key, unused] : PdDefaults()) {
    const double v = Pd(config, key);
    if (!(std::isfinite(v) && v > 0.0)) {
      problems.push_back(std::string("pd.") + key + " = " + slung::FormatNumber(v) +
                         " must be a finite number > 0; set it with --set pd." + key + "=VALUE");
    }
  }
  return problems;
}

int PdLiftExperiment::Run(const toml::table& config, ex::RunContext& context) const {
  std::vector<std::string> problems;
  const ex::ScenarioConfig scenario = ex::ParseScenario(config, &problems);
  const ex::ClosedLoopConfig loop = ex::ParseClosedLoop(WithSec5Tables(config), scenario, &problems);
  if (!problems.empty()) throw std::invalid_argument(problems.front());
  const double period_s = Pd(config, "period_s");

  slung::DiagramBuilder builder;
  slung::Hdf5LoggerBuilder logs(context.file());
  const ex::SlungLoadParts parts = ex::AddSlungLoadParts(scenario, &builder, &logs);
  auto& plant = *parts.plant;
  auto& controller = builder.AddSystem<PdLiftController>(
      "controller", loop.model, slung::control::Path(loop.segments, loop.path_options),
      ParseGains(config), period_s);
  auto& tracker =
      builder.AddSystem<slung::control::AttitudeTracker>("attitude_tracker", loop.model, loop.attitude);

  // Every input named like a plant output is fed by it.
  for (const slung::System* block : {static_cast<const slung::System*>(&controller),
                                     static_cast<const slung::System*>(&tracker)}) {
    for (int i = 0; i < block->num_input_ports(); ++i) {
      const slung::InputPort& in = block->get_input_port(i);
      if (plant.HasOutputPort(in.name())) builder.Connect(plant.GetOutputPort(in.name()), in);
    }
  }
  for (const char* port : {"virtual_force", "quad_yaw_command"}) {
    builder.Connect(controller.GetOutputPort(port), tracker.GetInputPort(port));
  }
  builder.Connect(controller.GetOutputPort("sample_time"), tracker.GetInputPort("reference_sample_time"));
  builder.Connect(tracker.GetOutputPort("thrust"), plant.GetInputPort("thrust"));
  builder.Connect(tracker.GetOutputPort("torque"), plant.GetInputPort("torque"));

  // sec5's dataset names, so that the two files compare directly.
  for (const char* port : {"segment_index", "position_error", "velocity_error", "attitude_error",
                           "virtual_force", "desired_acceleration", "equilibrium_lift",
                           "cable_tip_command"}) {
    logs.Log(controller.GetOutputPort(port), period_s, "controller", port);
  }
  logs.Log(tracker.GetOutputPort("thrust"), period_s, "controller", "thrust");
  logs.Log(tracker.GetOutputPort("torque"), period_s, "controller", "torque");
  for (int i = 0; i < tracker.num_output_ports(); ++i) {
    logs.Log(tracker.get_output_port(i), loop.attitude.period_s);
  }
  logs.AddTo(&builder);
  const auto diagram = builder.Build("pd_lift");

  slung::Simulator simulator(*diagram, scenario.simulator);
  ex::SetInitialState(scenario, *diagram, plant, &simulator.get_mutable_context());
  ex::RunDiagnostics diagnostics(*diagram, plant, &tracker, context.file());
  context.AddMonitor([&](const slung::Context& c, std::string* reason) { return diagnostics.Check(c, reason); });
  return context.Simulate(&simulator, scenario.t_final_s);
}

}  // namespace custom

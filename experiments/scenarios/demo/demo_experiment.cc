#include "demo_experiment.h"

#include <cmath>
#include <random>
#include <sstream>

#include "config_builder.h"
#include "diagram_builder.h"
#include "hdf5_logger_builder.h"
#include "pd_controller.h"
#include "run_context.h"
#include "simbody_pendulum.h"
#include "simulator.h"
#include "zero_order_hold.h"

namespace slung::experiments {

namespace {

double Number(const toml::table& config, const std::string& path) {
  return *config.at_path(path).value<double>();
}

std::string Text(const toml::table& config, const std::string& path) {
  return *config.at_path(path).value<std::string>();
}

std::string Format(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

std::string DemoExperiment::description() const {
  return "Simbody pendulum held at a target angle by a 100 Hz PD controller (framework demo)";
}

toml::table DemoExperiment::DefaultConfig() const {
  return toml::table{
      {"t_final_s", 10.0},
      {"seed", 1},
      {"pendulum", toml::table{{"length_m", 1.0},
                               {"mass_kg", 1.0},
                               {"gravity_m_per_s2", 9.81},
                               {"initial_angle_rad", 0.5},
                               {"initial_rate_rad_per_s", 0.0},
                               {"initial_angle_noise_rad", 0.0}}},
      {"controller", toml::table{{"kp", 20.0},
                                 {"kd", 5.0},
                                 {"period_s", 0.01},
                                 {"target_angle_rad", 1.0}}},
      {"simulator", toml::table{{"integration_scheme", "cvode_bdf"},
                                {"accuracy", 1e-8},
                                {"max_step_size", 0.01}}},
      {"logging", toml::table{{"period_s", 0.01}}},
  };
}

std::vector<std::string> DemoExperiment::Validate(const toml::table& config) const {
  std::vector<std::string> problems;
  auto positive = [&](const std::string& key, const std::string& unit) {
    const double v = Number(config, key);
    if (!(v > 0.0)) {
      problems.push_back("key '" + key + "' = " + Format(v) + " must be > 0 " + unit +
                         "; set a positive value");
    }
  };
  auto non_negative = [&](const std::string& key) {
    const double v = Number(config, key);
    if (!(v >= 0.0)) {
      problems.push_back("key '" + key + "' = " + Format(v) + " must be >= 0; set a value >= 0");
    }
  };
  positive("t_final_s", "s");
  if (*config["seed"].value<std::int64_t>() < 0) {
    problems.push_back("key 'seed' = " + std::to_string(*config["seed"].value<std::int64_t>()) +
                       " must be >= 0; use a non-negative integer");
  }
  positive("pendulum.length_m", "m");
  positive("pendulum.mass_kg", "kg");
  positive("pendulum.gravity_m_per_s2", "m/s^2");
  non_negative("pendulum.initial_angle_noise_rad");
  non_negative("controller.kp");
  non_negative("controller.kd");
  positive("controller.period_s", "s");
  positive("logging.period_s", "s");
  const std::string scheme = Text(config, "simulator.integration_scheme");
  if (scheme != "cvode_bdf" && scheme != "cvode_adams" && scheme != "arkode_erk") {
    problems.push_back("key 'simulator.integration_scheme' = \"" + scheme +
                       "\" is unknown; use one of cvode_bdf, cvode_adams, arkode_erk");
  }
  const double accuracy = Number(config, "simulator.accuracy");
  if (!(accuracy > 0.0 && accuracy < 1.0)) {
    problems.push_back("key 'simulator.accuracy' = " + Format(accuracy) +
                       " must be in (0, 1); e.g. 1e-8");
  }
  non_negative("simulator.max_step_size");
  return problems;
}

int DemoExperiment::Run(const toml::table& config, RunContext& context) const {
  SimbodyPendulum::Parameters parameters;
  parameters.length_m = Number(config, "pendulum.length_m");
  parameters.mass_kg = Number(config, "pendulum.mass_kg");
  parameters.gravity_m_per_s2 = Number(config, "pendulum.gravity_m_per_s2");
  const double controller_period_s = Number(config, "controller.period_s");

  DiagramBuilder builder;
  auto& pendulum = builder.AddSystem<SimbodyPendulum>("pendulum", parameters);
  auto& pd = builder.AddSystem<PdController>("pd", Number(config, "controller.kp"),
                                             Number(config, "controller.kd"),
                                             Number(config, "controller.target_angle_rad"));
  auto& hold = builder.AddSystem<ZeroOrderHold>(
      "controller", SignalInfo{{1}, "N*m", "about +z_W (pin axis)", "held PD torque command"},
      controller_period_s);
  builder.Connect(pendulum.GetOutputPort("angle"), pd.GetInputPort("angle"));
  builder.Connect(pendulum.GetOutputPort("rate"), pd.GetInputPort("rate"));
  builder.Connect(pd.GetOutputPort("torque"), hold.GetInputPort("u"));
  builder.Connect(hold.GetOutputPort("y"), pendulum.GetInputPort("torque"));

  Hdf5LoggerBuilder logs(context.file());
  const double log_period_s = Number(config, "logging.period_s");
  logs.Log(pendulum.GetOutputPort("angle"), log_period_s);
  logs.Log(pendulum.GetOutputPort("rate"), log_period_s);
  logs.Log(hold.GetOutputPort("y"), controller_period_s, "controller", "torque_Nm");
  logs.AddTo(&builder);
  auto diagram = builder.Build("demo");

  SimulatorConfig simulator_config;
  simulator_config.integration_scheme = Text(config, "simulator.integration_scheme");
  simulator_config.accuracy = Number(config, "simulator.accuracy");
  simulator_config.max_step_size = Number(config, "simulator.max_step_size");
  Simulator simulator(*diagram, simulator_config);

  std::mt19937_64 rng(static_cast<std::uint64_t>(*config["seed"].value<std::int64_t>()));
  std::normal_distribution<double> noise(0.0, 1.0);
  const double angle_rad = Number(config, "pendulum.initial_angle_rad") +
                           Number(config, "pendulum.initial_angle_noise_rad") * noise(rng);
  pendulum.SetAngleAndRate(
      &diagram->GetMutableSubsystemContext(pendulum, &simulator.get_mutable_context()), angle_rad,
      Number(config, "pendulum.initial_rate_rad_per_s"));
  return context.Simulate(&simulator, Number(config, "t_final_s"));
}

}  // namespace slung::experiments

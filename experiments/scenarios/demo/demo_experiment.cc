#include "demo_experiment.h"

#include <cmath>
#include <random>

#include "demo_config.h"
#include "diagram_builder.h"
#include "hdf5_logger_builder.h"
#include "pd_controller.h"
#include "run_context.h"
#include "simbody_pendulum.h"
#include "simulator.h"
#include "zero_order_hold.h"

namespace slung::experiments {

namespace {

DemoConfig ReadDemo(const toml::table& config, std::vector<std::string>* problems) {
  const DemoConfig c = schema::ReadConfig<DemoConfig>(ConfigReader(config, "", problems));
  for (const std::string& p : c.Validate()) problems->push_back(p);
  return c;
}

}  // namespace

std::string DemoExperiment::description() const {
  return "Simbody pendulum held at a target angle by a 100 Hz PD controller (framework demo)";
}

toml::table DemoExperiment::DefaultConfig() const { return schema::DefaultsTable<DemoConfig>(); }

std::vector<std::string> DemoExperiment::Validate(const toml::table& config) const {
  std::vector<std::string> problems;
  ReadDemo(config, &problems);
  return problems;
}

int DemoExperiment::Run(const toml::table& config, RunContext& context) const {
  std::vector<std::string> problems;
  const DemoConfig c = ReadDemo(config, &problems);
  SimbodyPendulum::Parameters parameters;
  parameters.length_m = c.pendulum.length_m;
  parameters.mass_kg = c.pendulum.mass_kg;
  parameters.gravity_m_per_s2 = c.pendulum.gravity_m_per_s2;
  const double controller_period_s = c.controller.period_s;

  DiagramBuilder builder;
  auto& pendulum = builder.AddSystem<SimbodyPendulum>("pendulum", parameters);
  auto& pd = builder.AddSystem<PdController>("pd", c.controller.kp, c.controller.kd,
                                             c.controller.target_angle_rad);
  auto& hold = builder.AddSystem<ZeroOrderHold>(
      "controller", SignalInfo{{1}, "N*m", "about +z_W (pin axis)", "held PD torque command"},
      controller_period_s);
  builder.Connect(pendulum.GetOutputPort("angle"), pd.GetInputPort("angle"));
  builder.Connect(pendulum.GetOutputPort("rate"), pd.GetInputPort("rate"));
  builder.Connect(pd.GetOutputPort("torque"), hold.GetInputPort("u"));
  builder.Connect(hold.GetOutputPort("y"), pendulum.GetInputPort("torque"));

  Hdf5LoggerBuilder logs(context.file());
  const double log_period_s = c.logging.period_s;
  logs.Log(pendulum.GetOutputPort("angle"), log_period_s);
  logs.Log(pendulum.GetOutputPort("rate"), log_period_s);
  logs.Log(hold.GetOutputPort("y"), controller_period_s, "controller", "torque_Nm");
  logs.AddTo(&builder);
  auto diagram = builder.Build("demo");

  Simulator simulator(*diagram, c.simulator);

  std::mt19937_64 rng(static_cast<std::uint64_t>(c.seed));
  std::normal_distribution<double> noise(0.0, 1.0);
  const double angle_rad =
      c.pendulum.initial_angle_rad + c.pendulum.initial_angle_noise_rad * noise(rng);
  pendulum.SetAngleAndRate(
      &diagram->GetMutableSubsystemContext(pendulum, &simulator.get_mutable_context()), angle_rad,
      c.pendulum.initial_rate_rad_per_s);
  return context.Simulate(&simulator, c.t_final_s);
}

}  // namespace slung::experiments

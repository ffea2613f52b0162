#include "hover_perturbed_experiment.h"

#include "constant_vector_source.h"
#include "run_context.h"
#include "run_diagnostics.h"
#include "sanity_monitor.h"
#include "simulator.h"
#include "slung_load_diagram.h"
#include "slung_load_signals.h"

namespace slung::experiments {

std::string HoverPerturbedExperiment::description() const {
  return "open-loop hover (thrust 1.001 x weight share), payload tilted 10 deg, quad 1 pushed "
         "0.5 m/s; Simbody or Kane plant";
}

namespace {
// `[open_loop]`: each thrust is thrust_factor times the quad's hover share.
struct OpenLoopTable {
  double thrust_factor = 1.001;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Field("thrust_factor", &thrust_factor, "", schema::Positive()));
  }
};

double ReadThrustFactor(const toml::table& config, std::vector<std::string>* problems) {
  return schema::ReadConfig<OpenLoopTable>(ConfigReader(config, "", problems).Table("open_loop")).thrust_factor;
}
}  // namespace

toml::table HoverPerturbedExperiment::DefaultConfig() const {
  ScenarioTables scenario(/*with_disturbances=*/false);
  scenario.plant_tables.payload.initial_position_m = Eigen::Vector3d(0.0, 0.0, -10.0);
  scenario.plant_tables.quadrotor[0].initial_cable_tip_velocity_mps = Eigen::Vector2d(0.5, 0.0);
  toml::table t = schema::DefaultsTable(scenario);
  t.insert("open_loop", schema::DefaultsTable<OpenLoopTable>());
  return t;
}

std::vector<std::string> HoverPerturbedExperiment::Validate(const toml::table& config) const {
  std::vector<std::string> problems;
  ParseScenario(config, &problems);
  ReadThrustFactor(config, &problems);
  return problems;
}

int HoverPerturbedExperiment::Run(const toml::table& config, RunContext& context) const {
  std::vector<std::string> problems;
  const ScenarioConfig scenario = ParseScenario(config, &problems);
  const double factor = ReadThrustFactor(config, &problems);
  const auto& d = scenario.description;
  const int n = d.num_quads();

  WarnIfLargeOutput(scenario, std::cerr);
  DiagramBuilder builder;
  Hdf5LoggerBuilder logs(context.file());
  logs.set_selection(scenario.log);
  const SlungLoadParts parts = AddSlungLoadParts(scenario, &builder, &logs);
  if (context.file()) context.file()->SetAttribute("plant_formulation", parts.formulation);
  Eigen::VectorXd thrust_N(n);
  for (int j = 0; j < n; ++j) {
    thrust_N(j) = d.HoverThrust(j) * factor;
  }
  auto& thrust = builder.AddSystem<ConstantVectorSource>(
      "thrust", thrust_N, plant::signals::Thrust(n));
  auto& torque = builder.AddSystem<ConstantVectorSource>(
      "torque", Eigen::VectorXd::Zero(3 * n), plant::signals::Torque(n));
  builder.Connect(thrust.get_output_port(0), parts.plant->GetInputPort("thrust"));
  builder.Connect(torque.get_output_port(0), parts.plant->GetInputPort("torque"));
  logs.AddTo(&builder);
  auto diagram = builder.Build("hover-perturbed");

  Simulator simulator(*diagram, scenario.simulator);
  SetInitialState(scenario, *diagram, *parts.plant, &simulator.get_mutable_context());
  RunDiagnostics diagnostics(*diagram, *parts.plant, nullptr, context.file());
  context.AddMonitor([&](const Context& c, std::string* reason) { return diagnostics.Check(c, reason); });
  SanityMonitor sanity(*diagram, *parts.plant, scenario.monitors, &simulator);
  context.AddMonitor([&](const Context& c, std::string* reason) { return sanity.Check(c, reason); });
  return context.Simulate(&simulator, scenario.t_final_s);
}

}  // namespace slung::experiments

#include "slung_load_diagram.h"

#include "band_limited_white_noise.h"
#include "constant_vector_source.h"
#include "plant_factory.h"

namespace slung::experiments {

SlungLoadParts AddSlungLoadParts(const ScenarioConfig& scenario, DiagramBuilder* builder,
                                 Hdf5LoggerBuilder* logs) {
  SlungLoadParts parts;
  const int n = scenario.description.num_quads();
  parts.formulation = plant::ResolvePlantKind(scenario.plant, scenario.description).name;
  parts.plant = &builder->AddSystem(MakePlant(parts.formulation, scenario.description, "plant"));
  parts.disturbance = &builder->AddSystem<DisturbanceSource>("disturbance", scenario.disturbances);
  const SignalInfo noise_info{{3 + 3 * n}, "N", "F_I (NED)",
                              "force noise: payload (3) then each quad (3)"};
  const OutputPort* noise = nullptr;
  if (scenario.noise.mode == NoiseMode::kOff) {
    noise = &builder->AddSystem<ConstantVectorSource>("noise", Eigen::VectorXd::Zero(3 + 3 * n),
                                                      noise_info)
                 .get_output_port(0);
  } else {
    auto& source = builder->AddSystem<BandLimitedWhiteNoise>(
        "noise", 3 + 3 * n, scenario.noise.sample_period_s, scenario.NoiseStdDev(), scenario.seed);
    noise = &source.get_output_port(0);
    if (logs) logs->Log(*noise, scenario.noise.sample_period_s, "noise", "force_N");
  }
  builder->Connect(*noise, parts.disturbance->GetInputPort("noise"));
  builder->Connect(parts.disturbance->GetOutputPort("payload_force"),
                   parts.plant->GetInputPort("disturbance_payload_force"));
  builder->Connect(parts.disturbance->GetOutputPort("payload_torque"),
                   parts.plant->GetInputPort("disturbance_payload_torque"));
  builder->Connect(parts.disturbance->GetOutputPort("quad_force"),
                   parts.plant->GetInputPort("disturbance_quad_force"));
  if (!logs) return parts;
  for (int i = 0; i < parts.plant->num_output_ports(); ++i) {
    logs->Log(parts.plant->get_output_port(i), scenario.log_period_s);
  }
  for (int i = 0; i < parts.disturbance->num_output_ports(); ++i) {
    logs->Log(parts.disturbance->get_output_port(i), scenario.log_period_s);
  }
  return parts;
}

void SetInitialState(const ScenarioConfig& scenario, const Diagram& diagram,
                     const plant::SlungLoadPlantBase& plant, Context* root) {
  plant.SetState(&diagram.GetMutableSubsystemContext(plant, root), scenario.initial_state);
}

}  // namespace slung::experiments

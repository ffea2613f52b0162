#include "scenario_config.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace slung::experiments {

RunSizeEstimate EstimateRunSize(int num_quads, double t_final_s, double log_period_s) {
  RunSizeEstimate e;
  e.rows = std::floor(t_final_s / log_period_s) + 1.0;
  e.values_per_row = 37.0 + 32.0 * num_quads;  // /plant + /disturbance + time axes
  e.file_bytes = e.rows * e.values_per_row * 8.0;
  e.memory_bytes = 50e6 + 0.35e6 * num_quads;
  return e;
}

std::string RunSizeEstimate::Describe() const {
  return FormatNumber(rows) + " rows x " + FormatNumber(values_per_row) + " values (about " +
         FormatNumber(std::round(file_bytes / 1e6)) + " MB uncompressed, " +
         FormatNumber(std::round(memory_bytes / 1e6)) + " MB of memory)";
}

void WarnIfLargeOutput(const ScenarioConfig& scenario, std::ostream& out) {
  const RunSizeEstimate e = EstimateRunSize(scenario.description.num_quads(), scenario.t_final_s,
                                            scenario.log_period_s);
  if (e.file_bytes > kWarnLoggedBytes) {
    out << "slung: warning: this run logs " << e.Describe()
        << "; raise log_period_s for a smaller file\n";
  }
}

namespace {

Eigen::Quaterniond FromEulerZyxDeg(const Eigen::Vector3d& rpy_deg) {
  const Eigen::Vector3d r = rpy_deg * M_PI / 180.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()));
}
}  // namespace

Eigen::VectorXd ScenarioConfig::NoiseStdDev() const {
  const int n = description.num_quads();
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(3 + 3 * n);
  if (noise.mode == NoiseMode::kForce) {
    sigma.setConstant(noise.force_std_N);
  } else if (noise.mode == NoiseMode::kSimulink) {
    const double sigma_a = std::sqrt(noise.power_m2ps4_per_Hz / noise.sample_period_s);
    sigma.head<3>().setConstant(sigma_a * description.payload_mass_kg);
    for (int j = 0; j < n; ++j) {
      sigma.segment<3>(3 + 3 * j).setConstant(sigma_a * description.quads[j].mass_kg);
    }
  }
  return sigma;
}

PlantTables::PlantTables() {
  for (const auto& q : description.quads) quadrotor.push_back(QuadrotorTable{q});
}

plant::SlungLoadDescription PlantTables::Description() const {
  plant::SlungLoadDescription d = description;
  d.quads.clear();
  for (const QuadrotorTable& q : quadrotor) d.quads.push_back(q.description);
  return d;
}

plant::SlungLoadState PlantTables::InitialState() const {
  plant::SlungLoadState s;
  s.p_IP_I_m = payload.initial_position_m;
  s.q_IP = FromEulerZyxDeg(payload.initial_euler_deg);
  s.v_IP_I_mps = payload.initial_velocity_mps;
  s.w_IP_P_radps = payload.initial_angular_velocity_radps;
  for (const QuadrotorTable& q : quadrotor) {
    s.cable_tip_I_m.push_back(q.initial_cable_tip_m);
    s.cable_tip_velocity_I_mps.push_back(q.initial_cable_tip_velocity_mps);
    s.q_Ij.push_back(FromEulerZyxDeg(q.initial_euler_deg));
    s.w_Ij_B_radps.push_back(q.initial_angular_velocity_radps);
  }
  return s;
}

void QuadrotorTable::CheckRules(const ConfigReader& in) const {
  const double r = initial_cable_tip_m.norm(), l = description.cable_length_m;
  if (l > 0.0 && !(r < l)) {
    in.Problem("initial_cable_tip_m", "|r_j| = " + FormatNumber(r) + " m must be < cable_length_m = " +
                                          FormatNumber(l) + " m (the cable cannot reach above horizontal)");
  }
}

ScenarioTables::ScenarioTables(bool with_disturbances) {
  const int n = plant_tables.description.num_quads();
  config.disturbances = with_disturbances ? DisturbanceProfile::Table4(n) : DisturbanceProfile::None(n);
  config.noise.mode = with_disturbances ? NoiseMode::kForce : NoiseMode::kOff;
}

toml::table DefaultScenarioTable(bool with_disturbances) {
  return schema::DefaultsTable(ScenarioTables(with_disturbances));
}

namespace {
// The groups Hdf5Logger can write for a slung-load experiment.
const std::vector<std::string> kLogGroups = {"plant",      "disturbance",      "noise",
                                             "controller", "attitude_tracker", "estimator"};

// [log] keep: each entry is "*", a group or "group/signal".
void CheckLogSelection(const ConfigReader& log, const Hdf5LoggerBuilder::Selection& selection) {
  for (std::size_t i = 0; i < selection.keep.size(); ++i) {
    const std::string& entry = selection.keep[i];
    const std::string group = entry.substr(0, entry.find('/'));
    const bool known = std::find(kLogGroups.begin(), kLogGroups.end(), group) != kLogGroups.end();
    if (entry != "*" && (!known || entry.back() == '/')) {
      std::string groups;
      for (const auto& g : kLogGroups) groups += (groups.empty() ? "" : ", ") + g;
      log.Problem("keep[" + std::to_string(i + 1) + "]",
                  "= \"" + entry + "\" is not \"*\", a group or \"group/signal\"; groups: " + groups);
    }
  }
}

// The rules between [simulator]'s fields.
void CheckSimulator(const ConfigReader& sim, const SimulatorConfig& c) {
  if (!c.use_error_control && c.integration_scheme != "arkode_erk") {
    sim.Problem("use_error_control", "= false is supported only with integration_scheme = \"arkode_erk\"");
  }
  if (!c.use_error_control && !std::isfinite(c.max_step_size)) {
    sim.Problem("max_step_size", "= inf s: use_error_control = false needs a finite step (the fixed step), "
                                 "e.g. 0.002");
  }
}

// What the chosen plant formulation cannot represent (plant::PlantKind).
void CheckPlantLimits(const plant::PlantKind& kind, const plant::SlungLoadDescription& d,
                      std::vector<std::string>* problems) {
  for (int j = 0; j < d.num_quads() && kind.cable_at_quad_cm; ++j) {
    if (d.quads[j].attachment_B_m.norm() > 0.0) {
      problems->push_back("quadrotor[" + std::to_string(j + 1) +
                          "].attachment_m must be [0, 0, 0] with plant = \"" + kind.name + "\" (the " +
                          kind.model + " ties each cable to the quad CM); use plant = \"simbody\"");
    }
  }
  if (kind.inextensible_cables && d.cable_model == plant::CableModel::kElastic) {
    problems->push_back("cable.model = \"elastic\" needs plant = \"simbody\" (the " + kind.model +
                        " has inextensible cables)");
  }
}

// [disturbance] for n quadrotors: one quad force each, and the profile's rules.
void CheckDisturbances(const ConfigReader& dist, const DisturbanceProfile& p, int n,
                       std::vector<std::string>* problems) {
  if (static_cast<int>(p.quad_force_I_N.size()) != n) {
    dist.Problem("quad_force_N", "expected " + std::to_string(n) + " 3-vectors (one per [[quadrotor]])");
  }
  for (const std::string& problem : p.Validate()) problems->push_back(dist.Path("") + "." + problem);
}

// The size bounds: quadrotor count and logged values.
void CheckRunSize(const ConfigReader& root, const ScenarioConfig& c) {
  const int n = c.description.num_quads();
  const RunSizeEstimate size = EstimateRunSize(n, c.t_final_s, c.log_period_s);
  if (n > kMaxQuadrotors) {
    root.Problem("quadrotor", std::to_string(n) + " [[quadrotor]] tables; at most " +
                                  std::to_string(kMaxQuadrotors) + " are supported (this run would need " +
                                  size.Describe() + ")");
  }
  if (size.rows * size.values_per_row > kMaxLoggedValues) {
    root.Problem("log_period_s", "= " + FormatNumber(c.log_period_s) + " s with t_final_s = " +
                                     FormatNumber(c.t_final_s) + " s logs " + size.Describe() +
                                     "; at most " + FormatNumber(kMaxLoggedValues) +
                                     " values are allowed: raise log_period_s or shorten t_final_s");
  }
}
}  // namespace

ScenarioConfig ParseScenario(const toml::table& table, std::vector<std::string>* problems) {
  const ConfigReader root(table, "", problems);
  const ScenarioTables tables = schema::ReadConfig(root, ScenarioTables());
  ScenarioConfig c = tables.config;
  c.description = tables.plant_tables.Description();
  c.initial_state = tables.plant_tables.InitialState();
  CheckLogSelection(root.Table("log"), c.log);
  CheckSimulator(root.Table("simulator"), c.simulator);
  for (const std::string& p : c.description.Validate()) problems->push_back(p);
  if (const plant::PlantKind* kind = plant::FindPlantKind(c.plant)) {
    CheckPlantLimits(*kind, c.description, problems);
  }
  CheckDisturbances(root.Table("disturbance"), c.disturbances, c.description.num_quads(), problems);
  CheckRunSize(root, c);
  return c;
}

}  // namespace slung::experiments

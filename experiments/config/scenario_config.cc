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

toml::array TomlArray(const Eigen::VectorXd& v) {
  toml::array a;
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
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

namespace {
// The initial payload pose of docs/equations.md §11: x_p(0) = [5, 5, -3] m
// (NED, 3 m up), rolled by 10 deg.
const Eigen::Vector3d kInitialPayloadPosition_m(5.0, 5.0, -3.0);
const Eigen::Vector3d kInitialPayloadEuler_deg(10.0, 0.0, 0.0);

// `[cable]`: the cable fields of a plant::SlungLoadDescription.
struct CableFields {
  plant::SlungLoadDescription d;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Choice("model", &d.cable_model,
                            {{"inextensible", plant::CableModel::kInextensible},
                             {"elastic", plant::CableModel::kElastic}}));
    a->Visit(schema::Field("stiffness_N_per_m", &d.cable_stiffness_N_per_m, "N/m"));
    a->Visit(schema::Field("damping_Ns_per_m", &d.cable_damping_Ns_per_m, "N*s/m"));
  }
};
}  // namespace

toml::table DefaultScenarioTable(bool with_disturbances) {
  const plant::SlungLoadDescription d = plant::Table1Description();
  const DisturbanceProfile p = with_disturbances ? DisturbanceProfile::Table4(d.num_quads())
                                                 : DisturbanceProfile::None(d.num_quads());
  toml::table t;
  t.insert("t_final_s", 100.0);
  t.insert("seed", 1);
  t.insert("plant", "simbody");
  t.insert("log_period_s", 0.01);
  t.insert("log", toml::table{{"keep", toml::array{"*"}}, {"period_s", 0.0}});
  t.insert("simulator", schema::DefaultsTable(SimulatorConfig{}));
  t.insert("gravity_mps2", d.gravity_mps2);
  t.insert("payload",
           toml::table{{"mass_kg", d.payload_mass_kg},
                       {"inertia_kgm2", TomlArray(d.payload_inertia_P_kgm2.diagonal())},
                       {"initial_position_m", TomlArray(kInitialPayloadPosition_m)},
                       {"initial_euler_deg", TomlArray(kInitialPayloadEuler_deg)},
                       {"initial_velocity_mps", TomlArray(Eigen::Vector3d::Zero())},
                       {"initial_angular_velocity_radps", TomlArray(Eigen::Vector3d::Zero())}});
  CableFields cable{d};
  t.insert("cable", schema::DefaultsTable(cable));
  toml::array quads;
  for (const auto& q : d.quads) {
    quads.push_back(toml::table{{"mass_kg", q.mass_kg},
                                {"inertia_kgm2", TomlArray(q.inertia_B_kgm2.diagonal())},
                                {"anchor_m", TomlArray(q.anchor_P_m)},
                                {"attachment_m", TomlArray(q.attachment_B_m)},
                                {"cable_length_m", q.cable_length_m},
                                {"initial_cable_tip_m", TomlArray(Eigen::Vector2d::Zero())},
                                {"initial_cable_tip_velocity_mps", TomlArray(Eigen::Vector2d::Zero())},
                                {"initial_euler_deg", TomlArray(Eigen::Vector3d::Zero())},
                                {"initial_angular_velocity_radps", TomlArray(Eigen::Vector3d::Zero())}});
  }
  t.insert("quadrotor", quads);
  toml::table disturbance = schema::DefaultsTable(p);
  toml::array quad_forces;
  for (const auto& f : p.quad_force_I_N) quad_forces.push_back(TomlArray(f));
  disturbance.insert("quad_force_N", std::move(quad_forces));
  t.insert("disturbance", std::move(disturbance));
  t.insert("monitors", schema::DefaultsTable<MonitorLimits>());
  NoiseConfig noise;
  noise.mode = with_disturbances ? NoiseMode::kForce : NoiseMode::kOff;
  t.insert("noise", schema::DefaultsTable(noise));
  return t;
}

namespace {
// The groups Hdf5Logger can write for a slung-load experiment.
const std::vector<std::string> kLogGroups = {"plant",      "disturbance",      "noise",
                                             "controller", "attitude_tracker", "estimator"};

Hdf5LoggerBuilder::Selection ParseLogSelection(const ConfigReader& log, const toml::table& root) {
  Hdf5LoggerBuilder::Selection selection;
  selection.period_s = log.NonNegative("period_s", 0.0, "s");
  selection.keep.clear();
  const toml::array* keep = root["log"]["keep"].as_array();
  for (std::size_t i = 0; keep != nullptr && i < keep->size(); ++i) {
    const std::string entry = (*keep)[i].value<std::string>().value_or("");
    const std::string group = entry.substr(0, entry.find('/'));
    const bool known = std::find(kLogGroups.begin(), kLogGroups.end(), group) != kLogGroups.end();
    if (entry != "*" && (!known || entry.back() == '/')) {
      std::string groups;
      for (const auto& g : kLogGroups) groups += (groups.empty() ? "" : ", ") + g;
      log.Problem("keep[" + std::to_string(i + 1) + "]",
                  "= \"" + entry + "\" is not \"*\", a group or \"group/signal\"; groups: " + groups);
    }
    selection.keep.push_back(entry);
  }
  return selection;
}

// [simulator], and the rules between its fields.
SimulatorConfig ReadSimulator(const ConfigReader& sim) {
  const SimulatorConfig c = schema::ReadConfig<SimulatorConfig>(sim);
  if (!c.use_error_control && c.integration_scheme != "arkode_erk") {
    sim.Problem("use_error_control", "= false is supported only with integration_scheme = \"arkode_erk\"");
  }
  if (!c.use_error_control && !(c.max_step_size > 0.0)) {
    sim.Problem("max_step_size", "must be > 0 (the fixed step) when use_error_control = false");
  }
  return c;
}

// gravity, [payload] and [cable]: the payload's description and initial state.
void ReadPayload(const ConfigReader& root, ScenarioConfig* c) {
  plant::SlungLoadDescription& d = c->description;
  d.gravity_mps2 = root.Positive("gravity_mps2", d.gravity_mps2, "m/s^2");
  const ConfigReader payload = root.Table("payload");
  d.payload_mass_kg = payload.Number("mass_kg", d.payload_mass_kg);
  d.payload_inertia_P_kgm2 = payload.Inertia("inertia_kgm2", d.payload_inertia_P_kgm2);
  plant::SlungLoadState& s = c->initial_state;
  s.p_IP_I_m = payload.Vector3("initial_position_m", kInitialPayloadPosition_m);
  s.q_IP = FromEulerZyxDeg(payload.Vector3("initial_euler_deg", kInitialPayloadEuler_deg));
  s.v_IP_I_mps = payload.Vector3("initial_velocity_mps", Eigen::Vector3d::Zero());
  s.w_IP_P_radps = payload.Vector3("initial_angular_velocity_radps", Eigen::Vector3d::Zero());
  d = schema::ReadConfig(root.Table("cable"), CableFields{d}).d;
}

// [[quadrotor]]: each quadrotor's description and initial state.
void ReadQuadrotors(const ConfigReader& root, ScenarioConfig* c) {
  plant::SlungLoadDescription& d = c->description;
  plant::SlungLoadState& s = c->initial_state;
  d.quads.clear();
  const std::vector<ConfigReader> quads = root.TableArray("quadrotor");
  if (quads.empty()) root.Problem("quadrotor", "no [[quadrotor]] tables; give at least one");
  for (const ConfigReader& q : quads) {
    q.CheckKnownKeys({"mass_kg", "inertia_kgm2", "anchor_m", "attachment_m", "cable_length_m",
                      "initial_cable_tip_m", "initial_cable_tip_velocity_mps", "initial_euler_deg",
                      "initial_angular_velocity_radps"});
    plant::QuadrotorDescription qd;
    qd.mass_kg = q.Number("mass_kg", qd.mass_kg);
    qd.inertia_B_kgm2 = q.Inertia("inertia_kgm2", qd.inertia_B_kgm2);
    qd.anchor_P_m = q.Vector3("anchor_m", qd.anchor_P_m);
    qd.attachment_B_m = q.Vector3("attachment_m", qd.attachment_B_m);
    qd.cable_length_m = q.Number("cable_length_m", qd.cable_length_m);
    d.quads.push_back(qd);
    const Eigen::Vector2d r = q.Vector2("initial_cable_tip_m", Eigen::Vector2d::Zero());
    if (qd.cable_length_m > 0.0 && !(r.norm() < qd.cable_length_m)) {
      q.Problem("initial_cable_tip_m", "|r_j| = " + FormatNumber(r.norm()) +
                                           " m must be < cable_length_m = " +
                                           FormatNumber(qd.cable_length_m) +
                                           " m (the cable cannot reach above horizontal)");
    }
    s.cable_tip_I_m.push_back(r);
    s.cable_tip_velocity_I_mps.push_back(q.Vector2("initial_cable_tip_velocity_mps", Eigen::Vector2d::Zero()));
    s.q_Ij.push_back(FromEulerZyxDeg(q.Vector3("initial_euler_deg", Eigen::Vector3d::Zero())));
    s.w_Ij_B_radps.push_back(q.Vector3("initial_angular_velocity_radps", Eigen::Vector3d::Zero()));
  }
}

// The limits of the plants that tie each cable to the quad CM and keep it
// inextensible: the reduced (Kane) model and the Simbody tree formulation.
void CheckCmTiedPlantLimits(const std::string& plant, const plant::SlungLoadDescription& d,
                            std::vector<std::string>* problems) {
  const std::string model = plant == "kane" ? "reduced model" : "tree formulation";
  for (int j = 0; j < d.num_quads(); ++j) {
    if (d.quads[j].attachment_B_m.norm() > 0.0) {
      problems->push_back("quadrotor[" + std::to_string(j + 1) +
                          "].attachment_m must be [0, 0, 0] with plant = \"" + plant + "\" (the " +
                          model + " ties each cable to the quad CM); use plant = \"simbody\"");
    }
  }
  if (d.cable_model == plant::CableModel::kElastic) {
    problems->push_back("cable.model = \"elastic\" needs plant = \"simbody\" (the " + model +
                        " has inextensible cables)");
  }
}

// [disturbance] for n quadrotors.
DisturbanceProfile ReadDisturbances(const ConfigReader& dist, const toml::table& table, int n,
                                    std::vector<std::string>* problems) {
  DisturbanceProfile p = schema::ReadConfig(dist, DisturbanceProfile::None(n));
  if (const toml::node* qf = table.at_path("disturbance.quad_force_N").node()) {
    const toml::array* arr = qf->as_array();
    if (!arr || static_cast<int>(arr->size()) != n) {
      dist.Problem("quad_force_N", "expected " + std::to_string(n) +
                                       " 3-vectors (one per [[quadrotor]])");
    } else {
      for (int j = 0; j < n; ++j) {
        toml::table holder;
        holder.insert("v", *arr->get(j));
        const std::string key = dist.Path("quad_force_N[" + std::to_string(j + 1) + "]");
        p.quad_force_I_N[j] = ConfigReader(holder, key, problems).Vector3("v", Eigen::Vector3d::Zero());
      }
    }
  }
  for (const std::string& problem : p.Validate()) problems->push_back(dist.Path("") + "." + problem);
  return p;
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
  ScenarioConfig c;
  const ConfigReader root(table, "", problems);
  c.t_final_s = root.Positive("t_final_s", c.t_final_s, "s");
  const std::int64_t seed = root.Integer("seed", 1);
  if (seed < 0) root.Problem("seed", "= " + std::to_string(seed) + "; give a seed >= 0");
  c.seed = static_cast<std::uint64_t>(seed < 0 ? 1 : seed);
  c.plant = root.String("plant", c.plant, {"simbody", "kane", "simbody-tree"});
  c.log_period_s = root.Period("log_period_s", c.log_period_s);
  c.log = ParseLogSelection(root.Table("log"), table);
  c.simulator = ReadSimulator(root.Table("simulator"));
  ReadPayload(root, &c);
  ReadQuadrotors(root, &c);
  for (const std::string& p : c.description.Validate()) problems->push_back(p);
  if (c.plant == "kane" || c.plant == "simbody-tree") {
    CheckCmTiedPlantLimits(c.plant, c.description, problems);
  }
  c.disturbances = ReadDisturbances(root.Table("disturbance"), table, c.description.num_quads(), problems);
  c.noise = schema::ReadConfig<NoiseConfig>(root.Table("noise"));
  c.monitors = schema::ReadConfig<MonitorLimits>(root.Table("monitors"));
  CheckRunSize(root, c);
  return c;
}

}  // namespace slung::experiments

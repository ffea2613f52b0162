#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "config_schema.h"
#include "disturbance_source.h"
#include "hdf5_logger_builder.h"
#include "monitor_limits.h"
#include "plant_registry.h"
#include "simulator_config.h"
#include "slung_load_description.h"

namespace slung::experiments {

using plant::DisturbanceProfile;
using plant::DisturbanceSource;

/// How the band-limited white-noise disturbance is scaled (docs/equations.md §11).
enum class NoiseMode {
  kOff,
  kForce,     ///< σ_F per axis in N on Δ_t and every Δ_j (default σ_F = 0.1 N: the paper's 3σ ≈ 0.3 N).
  kSimulink,  ///< Simulink's convention σ = sqrt(P/Ts) in m/s², times each body's mass.
};

/// `[noise]`: the band-limited white-noise disturbance.
struct NoiseConfig {
  NoiseMode mode = NoiseMode::kOff;
  double force_std_N = 0.1;              ///< kForce: σ_F per axis, N.
  double power_m2ps4_per_Hz = 1e-6;      ///< kSimulink: noise power P, (m/s²)²/Hz.
  double sample_period_s = 0.01;         ///< Ts of the noise samples, s.

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Choice("mode", &mode,
                            {{"off", NoiseMode::kOff}, {"force", NoiseMode::kForce},
                             {"simulink", NoiseMode::kSimulink}}));
    a->Visit(schema::Field("force_std_N", &force_std_N, "N", schema::NonNegative()));
    a->Visit(schema::Field("power_m2ps4_per_Hz", &power_m2ps4_per_Hz, "(m/s^2)^2/Hz",
                           schema::NonNegative()));
    a->Visit(schema::Field("sample_period_s", &sample_period_s, "s", schema::Period()));
  }
};

/// The initial state of `[payload]` (its mass and inertia are the
/// description's). docs/equations.md §11's pose: x_p(0) = [5, 5, -3] m (NED,
/// 3 m up), rolled by 10 deg.
struct PayloadTable {
  Eigen::Vector3d initial_position_m{5.0, 5.0, -3.0};                        ///< F_I
  Eigen::Vector3d initial_euler_deg{10.0, 0.0, 0.0};                         ///< ZYX roll, pitch, yaw
  Eigen::Vector3d initial_velocity_mps = Eigen::Vector3d::Zero();            ///< F_I
  Eigen::Vector3d initial_angular_velocity_radps = Eigen::Vector3d::Zero();  ///< F_P

  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    a->Visit(Field("initial_position_m", &initial_position_m, "m"));
    a->Visit(Field("initial_euler_deg", &initial_euler_deg, "deg"));
    a->Visit(Field("initial_velocity_mps", &initial_velocity_mps, "m/s"));
    a->Visit(Field("initial_angular_velocity_radps", &initial_angular_velocity_radps, "rad/s"));
  }
};

/// One `[[quadrotor]]`: its description and initial state (cable tip r_j,
/// v_j in F_I x,y; ZYX attitude; body rate in F_j).
struct QuadrotorTable {
  plant::QuadrotorDescription description;
  Eigen::Vector2d initial_cable_tip_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d initial_cable_tip_velocity_mps = Eigen::Vector2d::Zero();
  Eigen::Vector3d initial_euler_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_angular_velocity_radps = Eigen::Vector3d::Zero();

  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    schema::SerializeFields(a, &description, 0);
    a->Visit(Field("initial_cable_tip_m", &initial_cable_tip_m, "m"));
    a->Visit(Field("initial_cable_tip_velocity_mps", &initial_cable_tip_velocity_mps, "m/s"));
    a->Visit(Field("initial_euler_deg", &initial_euler_deg, "deg"));
    a->Visit(Field("initial_angular_velocity_radps", &initial_angular_velocity_radps, "rad/s"));
  }
  /// |r_j| < l_j: the cable cannot reach above horizontal.
  void CheckRules(const ConfigReader& in) const;
};

/// `gravity_mps2`, `[payload]`, `[cable]` and `[[quadrotor]]`: the plant and
/// its initial state. Defaults: Table 1 with three quadrotors.
struct PlantTables {
  /// gravity, [payload] mass and inertia, [cable]; its quads come from `quadrotor`.
  plant::SlungLoadDescription description = plant::Table1Description();
  PayloadTable payload;  ///< the rest of [payload]: the initial state.
  std::vector<QuadrotorTable> quadrotor;

  PlantTables();
  template <typename Archive>
  void Serialize(Archive* a) {
    // Both visit [payload]: the archives merge a table's fields.
    description.SerializePayloadAndCable(a);
    a->Visit(schema::Table("payload", &payload));
    a->Visit(schema::ArrayOfTables("quadrotor", &quadrotor));
  }
  /// The description with the quadrotor tables applied.
  plant::SlungLoadDescription Description() const;
  plant::SlungLoadState InitialState() const;
};

/// Everything a slung-load experiment needs besides its controller: the plant,
/// the initial state, the disturbances, the simulator options and the logging.
struct ScenarioConfig {
  std::string plant = "simbody";  ///< a plant::PlantKinds() name
  plant::SlungLoadDescription description;
  plant::SlungLoadState initial_state;
  DisturbanceProfile disturbances;
  NoiseConfig noise;
  std::uint64_t seed = 1;
  double t_final_s = 100.0;
  double log_period_s = 0.01;
  Hdf5LoggerBuilder::Selection log;  ///< [log]
  SimulatorConfig simulator;
  MonitorLimits monitors;

  /// Per-channel noise σ (3 payload + 3 per quad), N, for the chosen mode.
  Eigen::VectorXd NoiseStdDev() const;
};

/// Every key of a scenario: the root keys, `[log]`, `[simulator]`, the plant
/// tables, `[disturbance]`, `[noise]` and `[monitors]`. Defaults: Table 1,
/// and Table 4 disturbances with force noise when `with_disturbances`.
struct ScenarioTables {
  ScenarioConfig config;  ///< its description and initial state come from `plant_tables`.
  PlantTables plant_tables;

  explicit ScenarioTables(bool with_disturbances = false);
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::Table;
    ScenarioConfig& c = config;
    a->Visit(Field("t_final_s", &c.t_final_s, "s", schema::Positive()));
    a->Visit(Field("seed", &c.seed));
    std::vector<std::pair<std::string, std::string>> plants;
    for (const plant::PlantKind& k : plant::PlantKinds()) plants.emplace_back(k.name, k.name);
    a->Visit(schema::Choice<std::string>("plant", &c.plant, std::move(plants)));
    a->Visit(Field("log_period_s", &c.log_period_s, "s", schema::Period()));
    a->Visit(Table("log", &c.log));
    a->Visit(Table("simulator", &c.simulator));
    schema::SerializeFields(a, &plant_tables, 0);
    a->Visit(Table("disturbance", &c.disturbances));
    a->Visit(Table("noise", &c.noise));
    a->Visit(Table("monitors", &c.monitors));
  }
};

/// Size bounds, refused at validation: runs beyond them would exhaust
/// memory or disk long before they produced anything useful.
constexpr int kMaxQuadrotors = 64;
constexpr double kMaxLoggedValues = 1e9;        ///< rows x values per row of /plant (8 GB raw).
constexpr double kWarnLoggedBytes = 256e6;      ///< a warning on stderr above this raw size.

/// Rough output size of a scenario: /plant and /disturbance rows x values.
struct RunSizeEstimate {
  double rows = 0.0;
  double values_per_row = 0.0;
  double file_bytes = 0.0;    ///< uncompressed float64 (the file is usually 2-5x smaller).
  double memory_bytes = 0.0;  ///< about 50 MB plus 0.35 MB per quadrotor (Simbody plant).
  std::string Describe() const;
};
RunSizeEstimate EstimateRunSize(int num_quads, double t_final_s, double log_period_s);

/// Prints a warning on `out` when the scenario will write more than kWarnLoggedBytes.
void WarnIfLargeOutput(const ScenarioConfig& scenario, std::ostream& out);

/// The default TOML of a scenario: Table 1 plant, three quadrotors, Table 4
/// disturbances (when `with_disturbances`), docs/equations.md §11 initial state.
toml::table DefaultScenarioTable(bool with_disturbances);

/// Parses and validates a scenario table (defaults already merged). Appends
/// every problem found to `problems`, each naming the key, the value and the fix.
ScenarioConfig ParseScenario(const toml::table& table, std::vector<std::string>* problems);

}  // namespace slung::experiments

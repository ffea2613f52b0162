#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "config_schema.h"
#include "disturbance_source.h"
#include "hdf5_logger_builder.h"
#include "monitor_limits.h"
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

/// `[payload]`: mass, inertia and initial state. The initial pose is
/// docs/equations.md §11's: x_p(0) = [5, 5, -3] m (NED, 3 m up), rolled by 10 deg.
struct PayloadTable {
  double mass_kg = plant::SlungLoadDescription{}.payload_mass_kg;
  Eigen::Matrix3d inertia_kgm2 = plant::SlungLoadDescription{}.payload_inertia_P_kgm2;  ///< F_P
  Eigen::Vector3d initial_position_m{5.0, 5.0, -3.0};                        ///< F_I
  Eigen::Vector3d initial_euler_deg{10.0, 0.0, 0.0};                         ///< ZYX roll, pitch, yaw
  Eigen::Vector3d initial_velocity_mps = Eigen::Vector3d::Zero();            ///< F_I
  Eigen::Vector3d initial_angular_velocity_radps = Eigen::Vector3d::Zero();  ///< F_P

  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    a->Visit(Field("mass_kg", &mass_kg, "kg"));
    a->Visit(Field("inertia_kgm2", &inertia_kgm2, "kg*m^2"));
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
    plant::QuadrotorDescription& q = description;
    a->Visit(Field("mass_kg", &q.mass_kg, "kg"));
    a->Visit(Field("inertia_kgm2", &q.inertia_B_kgm2, "kg*m^2"));
    a->Visit(Field("anchor_m", &q.anchor_P_m, "m"));
    a->Visit(Field("attachment_m", &q.attachment_B_m, "m"));
    a->Visit(Field("cable_length_m", &q.cable_length_m, "m"));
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
  plant::SlungLoadDescription description = plant::Table1Description();  ///< gravity, [cable]
  PayloadTable payload;
  std::vector<QuadrotorTable> quadrotor;

  PlantTables();
  template <typename Archive>
  void Serialize(Archive* a) {
    plant::SlungLoadDescription& d = description;
    a->Visit(schema::Field("gravity_mps2", &d.gravity_mps2, "m/s^2", schema::Positive()));
    a->Visit(schema::Table("payload", &payload));
    auto cable = schema::Group([&d](auto* t) {
      t->Visit(schema::Choice("model", &d.cable_model,
                              {{"inextensible", plant::CableModel::kInextensible},
                               {"elastic", plant::CableModel::kElastic}}));
      t->Visit(schema::Field("stiffness_N_per_m", &d.cable_stiffness_N_per_m, "N/m"));
      t->Visit(schema::Field("damping_Ns_per_m", &d.cable_damping_Ns_per_m, "N*s/m"));
    });
    a->Visit(schema::Table("cable", &cable));
    a->Visit(schema::ArrayOfTables("quadrotor", &quadrotor));
  }
  /// The description with the payload and quadrotor tables applied.
  plant::SlungLoadDescription Description() const;
  plant::SlungLoadState InitialState() const;
};

/// Everything a slung-load experiment needs besides its controller: the plant,
/// the initial state, the disturbances, the simulator options and the logging.
struct ScenarioConfig {
  std::string plant = "simbody";  ///< "simbody" | "kane" | "simbody-tree"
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
  std::int64_t seed = static_cast<std::int64_t>(ScenarioConfig{}.seed);
  PlantTables plant_tables;

  explicit ScenarioTables(bool with_disturbances = false);
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    using schema::Table;
    ScenarioConfig& c = config;
    a->Visit(Field("t_final_s", &c.t_final_s, "s", schema::Positive()));
    a->Visit(Field("seed", &seed));
    a->Visit(schema::Choice<std::string>(
        "plant", &c.plant, {{"simbody", "simbody"}, {"kane", "kane"}, {"simbody-tree", "simbody-tree"}}));
    a->Visit(Field("log_period_s", &c.log_period_s, "s", schema::Period()));
    a->Visit(Table("log", &c.log));
    a->Visit(Table("simulator", &c.simulator));
    schema::SerializeFields(a, &plant_tables, 0);
    a->Visit(Table("disturbance", &c.disturbances));
    a->Visit(Table("noise", &c.noise));
    a->Visit(Table("monitors", &c.monitors));
  }
  /// `seed` >= 0.
  void CheckRules(const ConfigReader& in) const;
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

namespace slung::experiments::schema {

/// `[simulator]`: the fields of slung::SimulatorConfig. The rules between
/// them are ValidateSimulator's.
template <typename Archive>
void Serialize(Archive* a, SimulatorConfig* c) {
  a->Visit(Choice<std::string>("integration_scheme", &c->integration_scheme,
                               {{"cvode_bdf", "cvode_bdf"},
                                {"cvode_adams", "cvode_adams"},
                                {"arkode_erk", "arkode_erk"}}));
  a->Visit(Field("accuracy", &c->accuracy, "(relative)", Positive()));
  a->Visit(Field("max_step_size", &c->max_step_size, "s", NonNegative()));
  a->Visit(Field("use_error_control", &c->use_error_control));
  a->Visit(Field("target_realtime_rate", &c->target_realtime_rate, "", NonNegative()));
  a->Visit(Field("projection_tolerance", &c->projection_tolerance, "(relative)", Positive()));
}

/// `[log]`: `keep` (entries "*", "group" or "group/signal") and `period_s`
/// (0: each group at its own period; > 0: decimated to it). /config, /diag
/// and /summary are always written.
template <typename Archive>
void Serialize(Archive* a, Hdf5LoggerBuilder::Selection* s) {
  a->Visit(Field("keep", &s->keep));
  a->Visit(Field("period_s", &s->period_s, "s", NonNegative()));
}

/// `[disturbance]`: the fields of plant::DisturbanceProfile; `quad_force_N`
/// holds one 3-vector per [[quadrotor]].
template <typename Archive>
void Serialize(Archive* a, plant::DisturbanceProfile* p) {
  a->Visit(Field("quad_force_N", &p->quad_force_I_N, "N"));
  a->Visit(Field("payload_force_N", &p->payload_force_I_N, "N"));
  a->Visit(Field("payload_torque_Nm", &p->payload_torque_P_Nm, "N*m"));
  a->Visit(Field("sinusoid_on_s", &p->sinusoid_on_s, "s", NonNegative()));
  a->Visit(Field("sinusoid_off_s", &p->sinusoid_off_s, "s", NonNegative()));
  a->Visit(Field("payload_force_amplitude_N", &p->payload_force_amplitude_N, "N"));
  a->Visit(Field("payload_force_frequency_radps", &p->payload_force_frequency_radps, "rad/s"));
  a->Visit(Field("payload_torque_amplitude_Nm", &p->payload_torque_amplitude_Nm, "N*m"));
  a->Visit(Field("payload_torque_frequency_radps", &p->payload_torque_frequency_radps, "rad/s"));
  a->Visit(Field("quad_force_amplitude_N", &p->quad_force_amplitude_N, "N"));
  a->Visit(Field("quad_force_frequency_radps", &p->quad_force_frequency_radps, "rad/s"));
  a->Visit(Field("gust_force_N", &p->gust_force_I_N, "N"));
  a->Visit(Field("gust_on_s", &p->gust_on_s, "s", NonNegative()));
  a->Visit(Field("gust_off_s", &p->gust_off_s, "s", NonNegative()));
}

}  // namespace slung::experiments::schema

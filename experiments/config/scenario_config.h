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
  /// [log]: `keep` (entries "*", "group" or "group/signal") and `period_s`
  /// (0: each group at its own period; > 0: decimated to it). /config, /diag
  /// and /summary are always written.
  Hdf5LoggerBuilder::Selection log;
  SimulatorConfig simulator;
  MonitorLimits monitors;

  /// Per-channel noise σ (3 payload + 3 per quad), N, for the chosen mode.
  Eigen::VectorXd NoiseStdDev() const;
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

/// A TOML array of the vector's components (for default tables).
toml::array TomlArray(const Eigen::VectorXd& v);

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

/// `[disturbance]`: the fields of plant::DisturbanceProfile except the
/// per-quadrotor `quad_force_N` (an array of N 3-vectors, read on its own).
template <typename Archive>
void Serialize(Archive* a, plant::DisturbanceProfile* p) {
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

#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "toml_config.h"

#include "config_reader.h"
#include "disturbance_source.h"
#include "hdf5_logger_builder.h"
#include "monitor_limits.h"
#include "simulator_config.h"
#include "slung_load_description.h"

namespace slung::experiments {

/// How the band-limited white-noise disturbance is scaled (docs/equations.md §11).
enum class NoiseMode {
  kOff,
  kForce,     ///< σ_F per axis in N on Δ_t and every Δ_j (default σ_F = 0.1 N: the paper's 3σ ≈ 0.3 N).
  kSimulink,  ///< Simulink's convention σ = sqrt(P/Ts) in m/s², times each body's mass.
};

/// Everything a slung-load experiment needs besides its controller: the plant,
/// the initial state, the disturbances, the simulator options and the logging.
struct ScenarioConfig {
  std::string plant = "simbody";  ///< "simbody" | "kane" | "simbody-tree"
  plant::SlungLoadDescription description;
  plant::SlungLoadState initial_state;
  DisturbanceProfile disturbances;
  NoiseMode noise_mode = NoiseMode::kOff;
  double noise_force_std_N = 0.1;
  double noise_power_m2ps4_per_Hz = 1e-6;
  double noise_sample_period_s = 0.01;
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

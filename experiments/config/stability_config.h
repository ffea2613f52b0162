#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "stability/analysis_constants.h"
#include "config_schema.h"

namespace slung::experiments {

/// The `[stability]` table: the analysis-only constants of Theorem 1 (see
/// control::stability::AnalysisConstants for the keys, defaults and checks)
/// and `disturbance`. Only `slung check-gains` reads them; the simulation
/// ignores this table (it is validated with the rest).
///
/// `disturbance` = "scenario" (default) or "given". "scenario": the centre is
/// the constant part of `[disturbance]`, as the effective disturbances of
/// Eq. (7) with vertical cables and a level payload: Δ_T,0 = Δ_t + Σ (e3ᵀΔ_j) e3
/// and Δ_R,0 = Δ_r + Σ t_j × (e3ᵀΔ_j) e3. The sinusoids, the gust and the noise
/// are not in the centre: cover them with the radii. "given": `delta_T_N` and
/// `delta_R_Nm`.
struct StabilityConfig : control::stability::AnalysisConstants {
  bool disturbance_from_scenario = true;

  template <typename Archive>
  void Serialize(Archive* a) {
    AnalysisConstants::Serialize(a);
    a->Visit(schema::Choice("disturbance", &disturbance_from_scenario, {{"scenario", true}, {"given", false}}));
  }
};

/// Reads `table`'s `[stability]`, appending every problem (key, value, fix).
StabilityConfig ParseStability(const toml::table& table, std::vector<std::string>* problems);

}  // namespace slung::experiments

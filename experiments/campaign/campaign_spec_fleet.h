#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "toml_config.h"

namespace slung::experiments::campaign {

class SplitMix64;

/// The [fleet] table of a campaign spec: a distribution over whole fleets.
///   quads = 4 | [3, 4, 6, 8]          N; an array is a grid (every N, after the [[vary]] grids)
///   ring_radius_m = [lo, hi]          anchor ring radius, m, U(lo, hi), one per fleet
///   quad_mass_kg = [lo, hi]           m_j, kg, U(lo, hi), each quad
///   cable_length_m = [lo, hi]         l_j, m, U(lo, hi), each quad
///   angle_jitter_deg = [lo, hi]       optional: anchor j at 360 j / N + U(lo, hi) deg
/// Anchors t_j (F_P, m) lie in the payload's centre-of-mass plane. Every other
/// [[quadrotor]] field is that of the base config's quadrotor[j mod k], and
/// disturbance.quad_force_N is its k forces repeated over the N quads.
/// Weights a_j: 1/N on the regular ring; with jitter, the a_j nearest 1/N
/// (least squares) with Σ a_j = 1 and Σ a_j t_j = 0. Eq. (11) is then checked
/// per run: a draw that violates it is reported (the run is `invalid` with the
/// condition), not redrawn, so the campaign shows how much of the distribution
/// the controller cannot fly and run i stays one draw of (seed, i).
struct FleetSpec {
  std::vector<std::int64_t> quads;
  double radius_low_m = 0, radius_high_m = 0;
  double mass_low_kg = 0, mass_high_kg = 0;
  double length_low_m = 0, length_high_m = 0;
  bool jitter = false;
  double jitter_low_deg = 0, jitter_high_deg = 0;
  toml::array quad_template;   ///< the base config's [[quadrotor]] array
  toml::array force_template;  ///< its disturbance.quad_force_N (empty: the experiment has none)
  bool has_weights = false;    ///< the experiment has controller.weights: Eq. (11) applies
};

/// Parses [fleet] against the experiment's config (`base_config`: defaults +
/// [base]; `optional_config`: its optional keys; `base`: the spec's [base]).
/// Problems name the field ("fleet.FIELD: ...") and the fix.
std::optional<FleetSpec> ParseFleet(const toml::node& node, const toml::table& base_config,
                                    const toml::table& optional_config, const toml::table& base,
                                    std::vector<std::string>* problems);

/// The [[vary]] entry on `key` (with its distribution `kind`, a Vary::Kind name,
/// and its largest parameter size) against the fleet: the fleet's own keys
/// cannot be varied, and an N-sized key only with a distribution that fits any N.
void CheckVaryAgainstFleet(const std::string& key, const std::string& kind, std::size_t parameter_size,
                           const std::string& where, std::vector<std::string>* problems);

/// True for the keys whose size is N (disturbance.quad_force_N, controller.weights).
bool IsFleetSizedKey(const std::string& key);

/// One drawn fleet.
struct FleetDraw {
  std::int64_t quads = 0;
  double ring_radius_m = 0;
  toml::array quadrotor;      ///< the [[quadrotor]] array
  toml::array quad_force_N;   ///< disturbance.quad_force_N (empty if the experiment has none)
  toml::array weights;        ///< controller.weights (empty if the experiment has none)
  std::vector<std::string> problems;  ///< Eq. (11) violations, "fleet: ..."
};

/// Draws the fleet of `quads` quadrotors from `rng` (radius, then per quad:
/// jitter, mass, cable length): quad j's draws are the same for every N > j.
FleetDraw DrawFleet(const FleetSpec& fleet, std::int64_t quads, SplitMix64* rng);

}  // namespace slung::experiments::campaign

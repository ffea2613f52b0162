#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "campaign_spec_fleet.h"
#include "experiment.h"
#include "toml_config.h"

namespace slung::experiments::campaign {

/// One [[vary]] entry: how one config key is drawn per run.
///
/// Distributions (exactly one per entry); arrays are drawn element-wise:
///   uniform = [low, high]                 U(low, high); low/high scalars or arrays
///   normal = { mean = m, std = s }        N(m, s²); m, s scalars or arrays, s >= 0
///   scale = [low, high]                   the base value × one factor U(low, high)
///   direction = { scale = [lo, hi] }      a 3-vector (or each 3-vector of an array of
///            or { norm = [lo, hi] }       them) of norm base-norm × U(lo, hi) or U(lo, hi)
///               horizontal = true|false   along a uniform random direction (in the x-y
///                                         plane when horizontal)
///   choice = [v1, v2, …]                  one of the values, equally likely
///   grid = [v1, v2, …]                    every value: a cartesian product with the other grids
struct Vary {
  enum class Kind { kUniform, kNormal, kScale, kDirection, kChoice, kGrid };
  std::string key;
  Kind kind = Kind::kUniform;
  std::vector<double> low, high;   ///< uniform (per element), scale and direction (size 1)
  std::vector<double> mean, std;   ///< normal (per element)
  bool relative = false;           ///< direction: `scale` (relative) or `norm` (absolute)
  bool horizontal = false;         ///< direction in the x-y plane
  toml::array values;              ///< choice, grid
  toml::array base_value;          ///< the key's value in defaults + [base], as a 1-array
  bool integer = false;            ///< the key's type is integer (rounded draws)
};

/// A campaign spec file (TOML):
///   experiment = "sec5"; runs = N (per grid point); seed = S (per-run seeds
///   derive from it); [base] config keys for every run; [[vary]] entries;
///   optionally [fleet], a distribution over fleets (campaign_spec_fleet.h).
/// The number of runs is runs × (product of the grid sizes); run i is sample
/// i / G of grid point i % G, so growing `runs` appends runs and keeps the
/// earlier ones.
struct CampaignSpec {
  std::string experiment;
  std::int64_t runs = 0;
  std::uint64_t seed = 1;
  toml::table base;
  std::vector<Vary> vary;
  std::optional<FleetSpec> fleet;
  std::int64_t grid_points = 1;  ///< the [[vary]] grids' product × the fleet's N count
  const Experiment* model = nullptr;  ///< the registered experiment

  /// runs × grid_points, saturating at INT64_MAX (a spec may ask for more
  /// than an int64 holds; the driver refuses it by its run limit).
  std::int64_t total_runs() const { return SaturatingProduct(runs, grid_points); }
  static std::int64_t SaturatingProduct(std::int64_t a, std::int64_t b);
  /// The config every run starts from: the experiment's defaults, the
  /// campaign's [log] default (keeps /summary, /config and a decimated payload
  /// path), then [base].
  toml::table BaseConfig() const;
};

/// Parses and validates a spec; every problem is appended to `problems` as
/// "key: message", naming the key (vary entries as vary[k] (KEY).field,
/// counted from 1). `source` names the spec in syntax errors.
CampaignSpec ParseCampaignSpec(const std::string& text, const std::string& source,
                               std::vector<std::string>* problems);

/// The spec as a canonical TOML string without `runs`: two specs that differ
/// only in `runs` describe the same campaign (growing it keeps earlier runs).
std::string CampaignIdentity(const std::string& text);

}  // namespace slung::experiments::campaign

#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "campaign_spec.h"

namespace slung::experiments::campaign {

/// SplitMix64 (Steele, Lea and Flood, 2014; the seeding generator of
/// xoshiro): 64-bit state, x += 0x9E3779B97F4A7C15 then a fixed mix. It is
/// defined by integer arithmetic alone, so every platform draws the same bits.
/// Uniform01 uses the top 53 bits; Normal uses Box-Muller (std::log, std::sqrt,
/// std::cos: correctly rounded or within an ulp on glibc, so a draw may differ
/// in its last bit on another libm).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t Next();
  /// In [0, 1).
  double Uniform01();
  double Normal();

 private:
  std::uint64_t state_;
};

/// The generator of stream `stream` of sample `sample`: one SplitMix64 seeded
/// by mixing (seed, sample, stream). Stream 0 draws the run's `seed` key,
/// stream k the k-th [[vary]] entry, stream kFleetStream the [fleet]. Run i is sample i / G at grid point
/// i % G (G grid points), so every grid point gets the same samples (e.g. the
/// same draws on both plants), and a run's draws depend only on (seed, i / G,
/// entry): growing `runs` keeps every earlier run's parameters.
SplitMix64 RunStream(std::uint64_t seed, std::int64_t sample, std::uint64_t stream);

/// The [fleet]'s stream: apart from the [[vary]] streams, so adding a [fleet]
/// keeps every entry's draws (an N-sized key's draws then depend on N).
constexpr std::uint64_t kFleetStream = 0x666C656574ULL;  // "fleet"

/// One varied value, flattened: `name` is the key or key[i] (i from 1).
struct Column {
  std::string name;
  std::string text;  ///< the value as TOML text (numbers in shortest round-trip form)
};

/// The parameters of one run.
struct RunSample {
  toml::table overrides;      ///< nested table of the varied keys (and `seed`)
  std::vector<Column> columns;  ///< "seed" first, then each varied key (the fleet's first)
  std::vector<std::string> problems;  ///< the drawn fleet's Eq. (11) violations
};

RunSample SampleRun(const CampaignSpec& spec, std::int64_t run);

/// The run's full config: spec.BaseConfig() with the sample merged. Every
/// problem (the pipeline's and the experiment's own validation, or the
/// fleet's Eq. (11) violations instead of the latter) goes into `problems`; a
/// run with problems has status `invalid`.
toml::table RunConfig(const CampaignSpec& spec, const toml::table& base_config, const RunSample& sample,
                      std::vector<std::string>* problems);

}  // namespace slung::experiments::campaign

#include "campaign_sampler.h"

#include <cmath>

#include "config_builder.h"
#include "message_text.h"

namespace slung::experiments::campaign {

std::uint64_t SplitMix64::Next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double SplitMix64::Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

double SplitMix64::Normal() {
  const double u1 = 1.0 - Uniform01();  // (0, 1]: log(u1) is finite
  const double u2 = Uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

SplitMix64 RunStream(std::uint64_t seed, std::int64_t sample, std::uint64_t stream) {
  SplitMix64 a(seed);
  SplitMix64 b(a.Next() ^ static_cast<std::uint64_t>(sample));
  SplitMix64 c(b.Next() ^ (stream * 0xD1B54A32D192ED03ULL));
  return SplitMix64(c.Next());
}

namespace {

// Inserts `value` at the dotted `path` of `table`, creating sub-tables.
void InsertPath(toml::table* table, const std::string& path, toml::node&& value) {
  const auto dot = path.find('.');
  if (dot == std::string::npos) {
    table->insert_or_assign(path, std::move(value));
    return;
  }
  const std::string head = path.substr(0, dot);
  if (!table->contains(head)) table->insert(head, toml::table{});
  InsertPath((*table)[head].as_table(), path.substr(dot + 1), std::move(value));
}

void Flatten(const toml::node& node, std::vector<double>* out) {
  if (const auto* a = node.as_array()) {
    for (const auto& e : *a) Flatten(e, out);
  } else {
    out->push_back(node.value<double>().value_or(0.0));
  }
}

// A node shaped like `shape` holding `flat[*pos...]`.
toml::array Rebuild(const toml::array& shape, const std::vector<double>& flat, std::size_t* pos, bool integer) {
  toml::array out;
  for (const auto& e : shape) {
    if (const auto* a = e.as_array()) {
      out.push_back(Rebuild(*a, flat, pos, integer));
    } else if (integer) {
      out.push_back(static_cast<std::int64_t>(std::llround(flat[(*pos)++])));
    } else {
      out.push_back(flat[(*pos)++]);
    }
  }
  return out;
}

std::vector<double> Draw(const Vary& v, const std::vector<double>& base, SplitMix64* rng) {
  std::vector<double> x(base.size());
  auto pick = [](const std::vector<double>& p, std::size_t i) { return p.size() == 1 ? p[0] : p[i]; };
  switch (v.kind) {
    case Vary::Kind::kUniform:
      for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = pick(v.low, i) + (pick(v.high, i) - pick(v.low, i)) * rng->Uniform01();
      }
      break;
    case Vary::Kind::kNormal:
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = pick(v.mean, i) + pick(v.std, i) * rng->Normal();
      break;
    case Vary::Kind::kScale: {
      const double factor = v.low[0] + (v.high[0] - v.low[0]) * rng->Uniform01();
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = base[i] * factor;
      break;
    }
    case Vary::Kind::kDirection:
      for (std::size_t j = 0; j + 3 <= x.size(); j += 3) {
        const double base_norm = std::sqrt(base[j] * base[j] + base[j + 1] * base[j + 1] + base[j + 2] * base[j + 2]);
        const double r = (v.low[0] + (v.high[0] - v.low[0]) * rng->Uniform01()) * (v.relative ? base_norm : 1.0);
        const double phi = 2.0 * M_PI * rng->Uniform01();
        const double z = v.horizontal ? 0.0 : 2.0 * rng->Uniform01() - 1.0;
        const double rho = std::sqrt(1.0 - z * z);
        x[j] = r * rho * std::cos(phi);
        x[j + 1] = r * rho * std::sin(phi);
        x[j + 2] = r * z;
      }
      break;
    default:
      break;
  }
  return x;
}

void AddColumns(const std::string& key, const toml::node& value, std::vector<Column>* columns) {
  if (const auto* a = value.as_array()) {
    std::vector<double> flat;
    Flatten(*a, &flat);
    bool numeric = true;
    for (const auto& e : *a) numeric = numeric && (e.is_number() || e.is_array());
    if (numeric) {
      for (std::size_t i = 0; i < flat.size(); ++i) {
        columns->push_back({key + "[" + std::to_string(i + 1) + "]", TomlValueText(toml::value<double>(flat[i]))});
      }
      return;
    }
  }
  columns->push_back({key, TomlValueText(value)});
}

// The fleet of the run at `grid_index` (its N is the grid digit after the
// [[vary]] grids'): its keys go into the sample, and the N-sized ones into
// `sized` as the base values of the [[vary]] entries on them.
void AddFleet(const CampaignSpec& spec, std::int64_t sample_index, std::int64_t grid_index, RunSample* sample,
              toml::table* sized) {
  std::int64_t vary_points = 1;
  for (const Vary& v : spec.vary) {
    if (v.kind == Vary::Kind::kGrid) vary_points *= static_cast<std::int64_t>(v.values.size());
  }
  const auto n_points = static_cast<std::int64_t>(spec.fleet->quads.size());
  const std::int64_t quads = spec.fleet->quads[static_cast<std::size_t>((grid_index / vary_points) % n_points)];
  SplitMix64 rng = RunStream(spec.seed, sample_index, kFleetStream);
  FleetDraw d = DrawFleet(*spec.fleet, quads, &rng);
  sample->columns.push_back({"fleet.quads", std::to_string(quads)});
  sample->columns.push_back({"fleet.ring_radius_m", TomlValueText(toml::value<double>(d.ring_radius_m))});
  for (std::int64_t j = 0; j < quads; ++j) {
    const toml::table& q = *d.quadrotor.get(static_cast<std::size_t>(j))->as_table();
    const std::string name = "quadrotor[" + std::to_string(j + 1) + "].";
    for (const char* field : {"anchor_m", "mass_kg", "cable_length_m"}) {
      AddColumns(name + field, *q.get(field), &sample->columns);
    }
  }
  if (!d.weights.empty()) AddColumns("controller.weights", d.weights, &sample->columns);
  const std::pair<const char*, toml::array*> sized_keys[] = {{"disturbance.quad_force_N", &d.quad_force_N},
                                                             {"controller.weights", &d.weights}};
  for (const auto& [key, value] : sized_keys) {
    if (value->empty()) continue;
    sized->insert(key, *value);
    InsertPath(&sample->overrides, key, std::move(*value));
  }
  InsertPath(&sample->overrides, "quadrotor", std::move(d.quadrotor));
  sample->problems = std::move(d.problems);
}

}  // namespace

RunSample SampleRun(const CampaignSpec& spec, std::int64_t run) {
  RunSample sample;
  bool seed_varied = false;
  std::int64_t grid_index = run % spec.grid_points;
  const std::int64_t sample_index = run / spec.grid_points;
  toml::table sized;  // the fleet's N-sized keys, flat
  if (spec.fleet) AddFleet(spec, sample_index, grid_index, &sample, &sized);
  for (std::size_t k = 0; k < spec.vary.size(); ++k) {
    const Vary& v = spec.vary[k];
    seed_varied = seed_varied || v.key == "seed";
    SplitMix64 rng = RunStream(spec.seed, sample_index, k + 1);
    toml::array holder;
    if (v.kind == Vary::Kind::kChoice) {
      const auto i = static_cast<std::size_t>(rng.Next() % v.values.size());
      holder.push_back(*v.values.get(i));
    } else if (v.kind == Vary::Kind::kGrid) {
      const auto n = static_cast<std::int64_t>(v.values.size());
      holder.push_back(*v.values.get(static_cast<std::size_t>(grid_index % n)));
      grid_index /= n;
    } else {
      toml::array shape = v.base_value;
      if (const toml::array* resized = sized[v.key].as_array()) {
        shape.clear();
        shape.push_back(*resized);
      }
      std::vector<double> base;
      Flatten(shape, &base);
      const std::vector<double> x = Draw(v, base, &rng);
      std::size_t pos = 0;
      holder = Rebuild(shape, x, &pos, v.integer);
    }
    AddColumns(v.key, *holder.get(0), &sample.columns);
    InsertPath(&sample.overrides, v.key, std::move(*holder.get(0)));
  }
  if (!seed_varied) {
    const auto seed = static_cast<std::int64_t>(RunStream(spec.seed, sample_index, 0).Next() >> 33);
    sample.overrides.insert_or_assign("seed", seed);
    sample.columns.insert(sample.columns.begin(), Column{"seed", std::to_string(seed)});
  }
  return sample;
}

toml::table RunConfig(const CampaignSpec& spec, const toml::table& base_config, const RunSample& sample,
                      std::vector<std::string>* problems) {
  ConfigBuilder builder(base_config, spec.model->OptionalConfig());
  builder.MergeTable(sample.overrides, "[[vary]]");
  *problems = builder.Errors();
  // A fleet that fails Eq. (11) is reported as drawn; the experiment's own
  // check would repeat it without the draw.
  problems->insert(problems->end(), sample.problems.begin(), sample.problems.end());
  if (problems->empty()) *problems = spec.model->Validate(builder.config());
  for (std::string& p : *problems) p = EscapeControlBytes(p);  // .invalid and the summary echo values
  return builder.config();
}

}  // namespace slung::experiments::campaign

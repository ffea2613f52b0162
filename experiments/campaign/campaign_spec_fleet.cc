#include "campaign_spec_fleet.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "campaign_sampler.h"
#include "config_builder.h"
#include "control_configuration.h"
#include "scenario_config.h"
#include "text_format.h"

namespace slung::experiments::campaign {

namespace {

const std::vector<std::string> kFleetFields = {"quads", "ring_radius_m", "quad_mass_kg", "cable_length_m",
                                               "angle_jitter_deg"};

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// fleet.FIELD = [lo, hi] with lo <= hi (and lo > 0 when `positive`).
bool ReadRange(const toml::table& t, const std::string& field, bool positive, const std::string& unit,
               double* lo, double* hi, std::vector<std::string>* problems) {
  const toml::node* node = t.get(field);
  const toml::array* a = node ? node->as_array() : nullptr;
  const auto lo_v = a && a->size() == 2 ? (*a)[0].value<double>() : std::nullopt;
  const auto hi_v = a && a->size() == 2 ? (*a)[1].value<double>() : std::nullopt;
  const std::string given = node ? "= " + TomlValueText(*node) : std::string("is missing");
  if (!lo_v || !hi_v || (*a)[0].is_boolean() || (*a)[1].is_boolean() || !std::isfinite(*lo_v) ||
      !std::isfinite(*hi_v)) {
    problems->push_back("fleet." + field + ": " + given + "; give [low, high] in " + unit);
    return false;
  }
  if (!(*lo_v <= *hi_v) || (positive && !(*lo_v > 0.0))) {
    problems->push_back("fleet." + field + ": " + given + "; give " + (positive ? "0 < " : "") +
                        "low <= high, in " + unit);
    return false;
  }
  *lo = *lo_v;
  *hi = *hi_v;
  return true;
}

// fleet.quads: an integer or a non-empty array of distinct integers in [1, kMaxQuadrotors]
// (at least 3 when the experiment's controller needs Eq. (11)).
void ReadQuads(const toml::table& t, bool needs_three, FleetSpec* fleet, std::vector<std::string>* problems) {
  const toml::node* node = t.get("quads");
  toml::array values;
  if (node != nullptr && node->is_array()) {
    values = *node->as_array();
  } else if (node != nullptr) {
    values.push_back(*node);
  }
  const int low = needs_three ? 3 : 1;
  for (const auto& v : values) {
    const auto n = v.value<std::int64_t>();
    if (!v.is_integer() || *n < low || *n > kMaxQuadrotors ||
        std::find(fleet->quads.begin(), fleet->quads.end(), *n) != fleet->quads.end()) {
      fleet->quads.clear();
      break;
    }
    fleet->quads.push_back(*n);
  }
  if (fleet->quads.empty()) {
    problems->push_back("fleet.quads: " + (node ? "= " + TomlValueText(*node) : std::string("is missing")) +
                        "; give N or an array of distinct N, integers from " + std::to_string(low) + " to " +
                        std::to_string(kMaxQuadrotors) +
                        (needs_three ? " (Eq. (11) needs N >= 3 for the controller)" : ""));
  }
}

}  // namespace

bool IsFleetSizedKey(const std::string& key) {
  return key == "disturbance.quad_force_N" || key == "controller.weights";
}

std::optional<FleetSpec> ParseFleet(const toml::node& node, const toml::table& base_config,
                                    const toml::table& optional_config, const toml::table& base,
                                    std::vector<std::string>* problems) {
  const toml::table* t = node.as_table();
  const toml::array* quadrotor = base_config["quadrotor"].as_array();
  if (t == nullptr || quadrotor == nullptr || quadrotor->empty()) {
    problems->push_back(t == nullptr ? "fleet: is not a table; write [fleet] with " + Join(kFleetFields)
                                     : "fleet: the experiment has no [[quadrotor]] array to draw");
    return std::nullopt;
  }
  const std::size_t before = problems->size();
  for (auto&& [k, v] : *t) {
    const std::string key(k.str());
    if (std::find(kFleetFields.begin(), kFleetFields.end(), key) == kFleetFields.end()) {
      problems->push_back("fleet." + key + ": is not a fleet field; fields: " + Join(kFleetFields));
    }
  }
  FleetSpec fleet;
  fleet.quad_template = *quadrotor;
  if (const toml::array* f = base_config.at_path("disturbance.quad_force_N").as_array()) fleet.force_template = *f;
  fleet.has_weights = optional_config.at_path("controller.weights").node() != nullptr;
  ReadQuads(*t, fleet.has_weights, &fleet, problems);
  ReadRange(*t, "ring_radius_m", true, "m", &fleet.radius_low_m, &fleet.radius_high_m, problems);
  ReadRange(*t, "quad_mass_kg", true, "kg", &fleet.mass_low_kg, &fleet.mass_high_kg, problems);
  ReadRange(*t, "cable_length_m", true, "m", &fleet.length_low_m, &fleet.length_high_m, problems);
  if (t->contains("angle_jitter_deg")) {
    fleet.jitter = ReadRange(*t, "angle_jitter_deg", false, "deg", &fleet.jitter_low_deg, &fleet.jitter_high_deg,
                             problems);
    if (fleet.jitter && !(std::max(-fleet.jitter_low_deg, fleet.jitter_high_deg) < 180.0)) {
      problems->push_back("fleet.angle_jitter_deg: = " + TomlValueText(*t->get("angle_jitter_deg")) +
                          "; give bounds within (-180, 180) deg");
    }
  }
  if (base.at_path("controller.weights").node() != nullptr) {
    problems->push_back("base: controller.weights is set, but the [fleet] writes one a_j per quadrotor; "
                        "remove it from [base]");
  }
  if (problems->size() != before) return std::nullopt;
  return fleet;
}

void CheckVaryAgainstFleet(const std::string& key, const std::string& kind, std::size_t parameter_size,
                           const std::string& where, std::vector<std::string>* problems) {
  if (key == "quadrotor" || key == "controller.weights") {
    problems->push_back(where + ".key: the [fleet] writes '" + key + "'; remove this entry or the [fleet]");
  } else if (IsFleetSizedKey(key) && (kind == "choice" || kind == "grid" || parameter_size > 1)) {
    problems->push_back(where + "." + kind + ": '" + key + "' has N elements under a [fleet], N drawn; " +
                        "give scalar parameters (uniform, normal, scale or direction)");
  }
}

namespace {

double Uniform(double lo, double hi, SplitMix64* rng) { return lo + (hi - lo) * rng->Uniform01(); }

toml::array Vector3(const Eigen::Vector3d& v) { return toml::array{v.x(), v.y(), v.z()}; }

// The a_j nearest 1/N with Σ a_j = 1 and Σ a_j t_j = 0 (anchors in the x-y plane):
// a = a0 - Aᵀ (A Aᵀ)⁻¹ (A a0 - b), A = [x; y; 1], b = [0; 0; 1].
std::vector<double> CentroidWeights(const std::vector<Eigen::Vector3d>& anchors) {
  const auto n = static_cast<Eigen::Index>(anchors.size());
  Eigen::MatrixXd A(3, n);
  for (Eigen::Index j = 0; j < n; ++j) A.col(j) << anchors[j].x(), anchors[j].y(), 1.0;
  const Eigen::VectorXd a0 = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
  const Eigen::Vector3d b(0.0, 0.0, 1.0);
  const Eigen::VectorXd a = a0 - A.transpose() * (A * A.transpose()).ldlt().solve(A * a0 - b);
  return std::vector<double>(a.data(), a.data() + n);
}

}  // namespace

FleetDraw DrawFleet(const FleetSpec& fleet, std::int64_t quads, SplitMix64* rng) {
  FleetDraw d;
  d.quads = quads;
  d.ring_radius_m = Uniform(fleet.radius_low_m, fleet.radius_high_m, rng);
  std::vector<Eigen::Vector3d> anchors;
  const auto k = static_cast<std::int64_t>(fleet.quad_template.size());
  for (std::int64_t j = 0; j < quads; ++j) {
    const double jitter_deg = fleet.jitter ? Uniform(fleet.jitter_low_deg, fleet.jitter_high_deg, rng) : 0.0;
    const double angle_rad = 2.0 * M_PI * static_cast<double>(j) / static_cast<double>(quads) +
                             jitter_deg * M_PI / 180.0;
    anchors.emplace_back(d.ring_radius_m * std::cos(angle_rad), d.ring_radius_m * std::sin(angle_rad), 0.0);
    toml::table q = *fleet.quad_template.get(static_cast<std::size_t>(j % k))->as_table();
    q.insert_or_assign("anchor_m", Vector3(anchors.back()));
    q.insert_or_assign("mass_kg", Uniform(fleet.mass_low_kg, fleet.mass_high_kg, rng));
    q.insert_or_assign("cable_length_m", Uniform(fleet.length_low_m, fleet.length_high_m, rng));
    d.quadrotor.push_back(std::move(q));
    if (!fleet.force_template.empty()) {
      const auto m = static_cast<std::int64_t>(fleet.force_template.size());
      d.quad_force_N.push_back(*fleet.force_template.get(static_cast<std::size_t>(j % m)));
    }
  }
  if (!fleet.has_weights) return d;
  const std::vector<double> weights =
      fleet.jitter ? CentroidWeights(anchors) : std::vector<double>(anchors.size(), 1.0 / static_cast<double>(quads));
  for (double a : weights) d.weights.push_back(a);
  for (const std::string& p : control::ControlConfiguration::Check(anchors, weights)) {
    d.problems.push_back("fleet: Eq. (11) fails for the drawn fleet (N = " + std::to_string(quads) +
                         ", ring radius " + FormatNumber(d.ring_radius_m) + " m): " + p +
                         (fleet.jitter ? "; narrow fleet.angle_jitter_deg" : ""));
  }
  return d;
}

}  // namespace slung::experiments::campaign

#include "check_gains_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>

#include "closed_loop_config.h"
#include "config_builder.h"
#include "exit_codes.h"
#include "experiment_registry.h"
#include "scenario_config.h"
#include "stability_config.h"

namespace slung::experiments {

namespace {

namespace st = control::stability;

// ParseClosedLoop reports Eq. (11) failures with this prefix; check-gains
// reports them as failed conditions instead.
const std::string kEq11Prefix = "configuration requirement (Eq. 11-13): ";

// Δ_T,0 and Δ_R,0 of the [disturbance] constants, vertical cables, level payload.
void ScenarioDisturbance(const ScenarioConfig& s, Eigen::Vector3d* dT, Eigen::Vector3d* dR) {
  *dT = s.disturbances.payload_force_I_N;
  *dR = s.disturbances.payload_torque_P_Nm;
  for (int j = 0; j < s.description.num_quads() && j < static_cast<int>(s.disturbances.quad_force_I_N.size()); ++j) {
    const Eigen::Vector3d parallel = s.disturbances.quad_force_I_N[j].z() * Eigen::Vector3d::UnitZ();
    *dT += parallel;
    *dR += s.description.quads[j].anchor_P_m.cross(parallel);
  }
}

st::Theorem1Inputs MakeInputs(const ScenarioConfig& s, const ClosedLoopConfig& c, const StabilityConfig& k,
                              int axis) {
  st::Theorem1Inputs in;
  const plant::SlungLoadDescription& m = c.model;
  const int n = m.num_quads();
  in.payload_mass_kg = m.payload_mass_kg;
  in.payload_inertia_kgm2 = m.payload_inertia_P_kgm2;
  in.gravity_mps2 = m.gravity_mps2;
  for (const auto& q : m.quads) {
    in.anchors_P_m.push_back(q.anchor_P_m);
    in.quad_mass_kg.push_back(q.mass_kg);
    in.cable_length_m.push_back(q.cable_length_m);
  }
  in.weights = c.controller.weights;
  if (in.weights.empty()) in.weights.assign(n, n > 0 ? 1.0 / n : 0.0);
  in.SetGains(c.controller.gains, axis);
  in.lambda_T = c.estimator.gains.lambda_T_per_s;
  in.lambda_R = c.estimator.gains.lambda_R_per_s;
  in.kappa = c.estimator.gains.kappa_per_s;
  static_cast<st::AnalysisConstants&>(in) = k;
  if (k.disturbance_from_scenario) ScenarioDisturbance(s, &in.delta_T_N, &in.delta_R_Nm);
  return in;
}

double AxisSpread(const Eigen::Vector3d& v) {
  return (v.maxCoeff() - v.minCoeff()) / std::max(std::abs(v.maxCoeff()), 1e-300);
}

std::string Num(double v, int digits) {
  if (!std::isfinite(v)) return std::isnan(v) ? "n/a" : (v > 0 ? "inf" : "-inf");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string JsonNumber(double v) { return std::isfinite(v) ? Num(v, 17) : "null"; }

std::string JsonString(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

void PrintReport(const st::Theorem1Report& r, bool json, std::ostream& out) {
  if (json) {
    out << "{\"conditions\": [";
    for (size_t i = 0; i < r.conditions.size(); ++i) {
      const st::Condition& c = r.conditions[i];
      out << (i ? ",\n  " : "\n  ") << "{\"name\": " << JsonString(c.name) << ", \"value\": " << JsonNumber(c.value)
          << ", \"relation\": " << JsonString(st::RelationText(c.relation))
          << ", \"required\": " << JsonNumber(c.required) << ", \"holds\": " << (c.holds ? "true" : "false") << "}";
    }
    out << "],\n \"quantities\": [";
    for (size_t i = 0; i < r.quantities.size(); ++i) {
      const st::Quantity& q = r.quantities[i];
      out << (i ? ",\n  " : "\n  ") << "{\"name\": " << JsonString(q.name) << ", \"value\": " << JsonNumber(q.value)
          << ", \"unit\": " << JsonString(q.unit) << "}";
    }
    out << "],\n \"all_hold\": " << (r.AllHold() ? "true" : "false") << "}\n";
    return;
  }
  size_t w = 9;
  for (const auto& c : r.conditions) w = std::max(w, c.name.size());
  for (const auto& q : r.quantities) w = std::max(w, q.name.size());
  auto pad = [](std::string s, size_t width) { return s.size() < width ? s + std::string(width - s.size(), ' ') : s; };
  out << pad("condition", w) << "  " << pad("value", 14) << "  " << pad("required", 16) << "  holds\n";
  for (const auto& c : r.conditions) {
    out << pad(c.name, w) << "  " << pad(Num(c.value, 8), 14) << "  "
        << pad(st::RelationText(c.relation) + " " + Num(c.required, 8), 16) << "  " << (c.holds ? "yes" : "NO") << "\n";
  }
  out << "\n" << pad("quantity", w) << "  value\n";
  for (const auto& q : r.quantities) out << pad(q.name, w) << "  " << Num(q.value, 8) << " " << q.unit << "\n";
  int failed = 0;
  for (const auto& c : r.conditions) failed += c.holds ? 0 : 1;
  out << "\n" << (failed == 0 ? "all " + std::to_string(r.conditions.size()) + " conditions hold"
                              : std::to_string(failed) + " of " + std::to_string(r.conditions.size()) +
                                    " conditions fail")
      << "\n";
}

// The effective configuration, or an exit code with the problems printed.
int BuildGainsConfig(const CheckGainsOptions& o, toml::table* config, std::ostream& err) {
  const Experiment* e = ExperimentRegistry::Global().Find(o.experiment);
  if (e == nullptr) {
    err << "slung: unknown experiment '" << o.experiment << "'; available: " << ExperimentRegistry::Global().Names()
        << "\n";
    return exit_code::kUsage;
  }
  toml::table defaults = e->DefaultConfig();
  if (!defaults.contains("stability")) {
    err << "slung: experiment '" << o.experiment
        << "' has no path-following controller (no [stability] table); check-gains works on sec5 and sec6-*\n";
    return exit_code::kUsage;
  }
  ConfigBuilder builder(std::move(defaults), e->OptionalConfig());
  try {
    if (!o.config_file.empty()) builder.MergeFile(o.config_file);
    for (const std::string& set : o.sets) builder.Set(set, "--set");
  } catch (const ConfigFileNotFound& ex) {
    err << "slung: " << ex.what() << "\n";
    return exit_code::kNoInput;
  } catch (const std::invalid_argument& ex) {
    err << "slung: " << ex.what() << "\n";
    return exit_code::kUsage;
  }
  std::vector<std::string> problems = builder.Errors();
  if (problems.empty()) CheckGains(builder.config(), &problems);
  if (!problems.empty()) {
    for (const auto& p : problems) err << "slung: config error: " << p << "\n";
    err << "slung: " << problems.size() << " configuration problem" << (problems.size() == 1 ? "" : "s")
        << "; see `slung config " << o.experiment << "` for every key and its default\n";
    return exit_code::kDataError;
  }
  *config = builder.config();
  return exit_code::kOk;
}

// Sets every number at `key` (dotted path) to x; false when it is not numeric.
bool SetNumeric(toml::table* config, const std::string& key, double x) {
  toml::node* node = config->at_path(key).node();
  if (node == nullptr) return false;
  if (node->is_number()) {
    if (!node->is_floating_point()) return false;
    node->as_floating_point()->get() = x;
    return true;
  }
  toml::array* a = node->as_array();
  if (a == nullptr || a->empty()) return false;
  for (auto& element : *a) {
    if (!element.is_floating_point()) return false;
    element.as_floating_point()->get() = x;
  }
  return true;
}

double CurrentValue(const toml::table& config, const std::string& key) {
  const toml::node* node = config.at_path(key).node();
  if (const toml::array* a = node ? node->as_array() : nullptr) node = a->get(0);
  return node ? node->value<double>().value_or(0.0) : 0.0;
}

int Find(const toml::table& config, const CheckGainsOptions& o, std::ostream& out, std::ostream& err) {
  toml::table probe = config;
  const toml::node* node = config.at_path(o.find_key).node();
  if (node == nullptr || !SetNumeric(&probe, o.find_key, CurrentValue(config, o.find_key))) {
    err << "slung: --find " << o.find_key << ": not a numeric key of " << o.experiment
        << " (floats or arrays of floats); e.g. --find stability.delta_r or --find controller.k_r1\n";
    return exit_code::kUsage;
  }
  const double x0 = CurrentValue(config, o.find_key);
  const bool angle = o.find_key.size() > 4 && o.find_key.compare(o.find_key.size() - 4, 4, "_deg") == 0;
  const double lo = angle ? 90.0 / (kFindGridPoints + 1) : x0 > 0 ? x0 * 1e-4 : 1e-6;
  const double hi = angle ? 90.0 - 90.0 / (kFindGridPoints + 1) : x0 > 0 ? x0 * 1e4 : 1e6;
  std::vector<double> grid(kFindGridPoints);
  for (int i = 0; i < kFindGridPoints; ++i) {
    const double f = static_cast<double>(i) / (kFindGridPoints - 1);
    grid[i] = angle ? lo + f * (hi - lo) : lo * std::pow(hi / lo, f);
  }
  auto holds = [&](double x) {
    toml::table c = config;
    SetNumeric(&c, o.find_key, x);
    std::vector<std::string> problems;
    const st::Theorem1Report r = CheckGains(c, &problems);
    return problems.empty() && r.AllHold();
  };
  const std::vector<FeasibleInterval> found = FindFeasibleIntervals(holds, grid, !angle, kFindRelativeTolerance);
  if (o.json) {
    out << "{\"key\": " << JsonString(o.find_key) << ", \"current\": " << JsonNumber(x0)
        << ", \"search_range\": [" << JsonNumber(lo) << ", " << JsonNumber(hi)
        << "], \"relative_tolerance\": " << JsonNumber(kFindRelativeTolerance) << ", \"intervals\": [";
    for (size_t i = 0; i < found.size(); ++i) {
      const FeasibleInterval& f = found[i];
      out << (i ? ", " : "") << "{\"lower\": " << JsonNumber(f.lower) << ", \"upper\": " << JsonNumber(f.upper)
          << ", \"lower_at_search_limit\": " << (f.lower_at_search_limit ? "true" : "false")
          << ", \"upper_at_search_limit\": " << (f.upper_at_search_limit ? "true" : "false") << "}";
    }
    out << "]}\n";
  } else {
    out << o.find_key << " = " << Num(x0, 8) << " now; searched " << Num(lo, 6) << " .. " << Num(hi, 6)
        << " (" << kFindGridPoints << (angle ? " linear" : " log-spaced") << " points, bisection to "
        << Num(kFindRelativeTolerance, 2) << " relative)\n";
    if (found.empty()) out << "no value in the search range satisfies every condition\n";
    for (const FeasibleInterval& f : found) {
      out << "all conditions hold for " << (f.lower_at_search_limit ? "(search limit) " : "") << Num(f.lower, 8)
          << " <= " << o.find_key << " <= " << Num(f.upper, 8) << (f.upper_at_search_limit ? " (search limit)" : "")
          << "\n";
    }
  }
  return found.empty() ? exit_code::kToleranceExceeded : exit_code::kOk;
}

}  // namespace

st::Theorem1Report CheckGains(const toml::table& config, std::vector<std::string>* problems) {
  std::vector<std::string> all;
  const ScenarioConfig scenario = ParseScenario(config, &all);
  const ClosedLoopConfig closed_loop = ParseClosedLoop(config, scenario, &all);
  const StabilityConfig stability = ParseStability(config, &all);
  for (const auto& p : all) {
    if (p.compare(0, kEq11Prefix.size(), kEq11Prefix) != 0) problems->push_back(p);
  }
  if (!problems->empty()) return {};  // a refused configuration is not evaluated
  const auto& g = closed_loop.controller.gains;
  const double spread = std::max({AxisSpread(g.K0_Nspm), AxisSpread(g.k_v_per_s), AxisSpread(g.k_r_per_s)});
  st::Theorem1Report report = st::EvaluateTheorem1(MakeInputs(scenario, closed_loop, stability, 0));
  for (int axis = 1; axis < 3 && spread > 0.0; ++axis) {
    const st::Theorem1Report other = st::EvaluateTheorem1(MakeInputs(scenario, closed_loop, stability, axis));
    for (size_t i = 0; i < report.conditions.size() && i < other.conditions.size(); ++i) {
      if (other.conditions[i].Margin() < report.conditions[i].Margin()) report.conditions[i] = other.conditions[i];
    }
  }
  report.conditions.insert(report.conditions.begin(),
                           st::MakeCondition("Theorem 1 scalar gains: K_0, k_v, k_r axis spread", spread,
                                             st::Condition::Relation::kEqual, 0.0));
  return report;
}

std::vector<FeasibleInterval> FindFeasibleIntervals(const std::function<bool(double)>& holds,
                                                    const std::vector<double>& grid, bool log_scale,
                                                    double relative_tolerance) {
  // Bisects between a holding point `in` and a failing point `out`; returns the last holding point.
  auto refine = [&](double in, double out) {
    while (std::abs(out - in) > relative_tolerance * std::abs(in)) {
      const double mid = log_scale ? std::sqrt(in * out) : 0.5 * (in + out);
      (holds(mid) ? in : out) = mid;
    }
    return in;
  };
  std::vector<FeasibleInterval> found;
  const size_t n = grid.size();
  std::vector<bool> h(n);
  for (size_t i = 0; i < n; ++i) h[i] = holds(grid[i]);
  for (size_t i = 0; i < n;) {
    if (!h[i]) {
      ++i;
      continue;
    }
    size_t k = i;
    while (k + 1 < n && h[k + 1]) ++k;
    FeasibleInterval f;
    f.lower_at_search_limit = i == 0;
    f.upper_at_search_limit = k == n - 1;
    f.lower = f.lower_at_search_limit ? grid[i] : refine(grid[i], grid[i - 1]);
    f.upper = f.upper_at_search_limit ? grid[k] : refine(grid[k], grid[k + 1]);
    found.push_back(f);
    i = k + 1;
  }
  return found;
}

void CheckGainsCommand::Add(CLI::App* app) {
  CheckGainsOptions* o = &options_;
  CLI::App* c = app->add_subcommand(
      "check-gains", "Evaluate Theorem 1's stability conditions for an experiment's gains and [stability] bounds");
  c->add_option("experiment", o->experiment, "Experiment name (sec5, sec6-*)")->required();
  c->add_option("--config,-c", o->config_file, "TOML file overriding the defaults")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  c->add_option("--set", o->sets, "Override one key: key.path=value (TOML value). Repeatable")
      ->allow_extra_args(false);
  c->add_flag("--json", o->json, "Print JSON instead of a table");
  c->add_option("--find", o->find_key,
                "Report the range of this numeric key (e.g. stability.delta_r) in which all conditions hold");
}

int CheckGainsCommand::Run() { return RunCheckGains(options_, std::cout, std::cerr); }

int RunCheckGains(const CheckGainsOptions& o, std::ostream& out, std::ostream& err) {
  toml::table config;
  if (int code = BuildGainsConfig(o, &config, err); code != exit_code::kOk) return code;
  if (!o.find_key.empty()) return Find(config, o, out, err);
  std::vector<std::string> problems;
  const st::Theorem1Report report = CheckGains(config, &problems);
  PrintReport(report, o.json, out);
  return report.AllHold() ? exit_code::kOk : exit_code::kToleranceExceeded;
}

}  // namespace slung::experiments

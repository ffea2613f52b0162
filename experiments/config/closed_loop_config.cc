#include "closed_loop_config.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "config_builder.h"
#include "control_configuration.h"
#include "outer_loop_registry.h"
#include "stability_config.h"

namespace slung::experiments {

namespace {
constexpr double kDegToRad = M_PI / 180.0;

SegmentTable Segment(const std::string& type, const Eigen::Vector3d& point_m,
                     const Eigen::Vector3d& direction, double radius_m, double yaw_deg) {
  SegmentTable s;
  s.type = type;
  s.point_m = point_m;
  s.direction = direction;
  s.radius_m = radius_m;
  s.payload_yaw_deg = yaw_deg;
  return s;
}
}  // namespace

std::vector<SegmentTable> ClosedLoopKeys::Sec5Segments() {
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  return {Segment("line", {0, 3, -10}, {1, 0, 0}, 0.0, 0.0),
          Segment("arc", {85, 23, -10}, none, 20.0, 0.0),
          Segment("line", {105, 23, -10}, {0, 1, 0}, 0.0, 0.0),
          Segment("line", {105, 83, -10}, {-0.98, -0.20, -0.10}, 0.0, 90.0)};
}

void ClosedLoopConfig::CheckControllerRules(const ConfigReader& in) const {
  for (const auto& p : controller.gains.Validate()) in.Problem("", p);
  if (const auto& weights = keys.weights; weights && weights->empty()) {
    in.Problem("weights", "= [] gives no a_j; give one per quadrotor (summing to 1), or remove "
                          "the key for a_j = 1/N");
  }
}

void ClosedLoopConfig::CheckAttitudeRules(const ConfigReader& in) const {
  if (keys.max_tilt_deg >= 90.0) {
    in.Problem("max_tilt_deg", "= " + FormatNumber(keys.max_tilt_deg) + " deg must be < 90");
  }
}

control::PathSegment SegmentTable::ToSegment() const {
  const double yaw = payload_yaw_deg * kDegToRad;
  if (type == "line") return control::PathSegment::Line(point_m, direction, speed_mps, yaw);
  if (type == "arc") return control::PathSegment::Arc(point_m, radius_m, speed_mps, yaw);
  return control::PathSegment::Point(point_m, yaw);
}

toml::table DefaultClosedLoopTable(ClosedLoopConfig closed_loop) {
  toml::table t = schema::DefaultsTable(std::move(closed_loop));
  t.insert("stability", schema::DefaultsTable<StabilityConfig>());  // read by `slung check-gains` only
  for (const auto& type : OuterLoopRegistry::Global().List()) {
    if (!type->defaults.empty()) t["controller"].as_table()->insert(type->name, type->defaults);
  }
  for (auto&& [k, v] : DefaultLabTables()) t.insert(k, v);
  return t;
}

toml::table DefaultClosedLoopExperimentTable(const ScenarioTables& scenario, const ClosedLoopConfig& closed_loop) {
  toml::table t = schema::DefaultsTable(scenario);
  for (auto&& [k, v] : DefaultClosedLoopTable(closed_loop)) t.insert(k, v);
  return t;
}

toml::table OptionalClosedLoopTable() {
  toml::table t = schema::OptionalTable<ClosedLoopConfig>();
  for (auto&& [k, v] : schema::OptionalTable<LabConfig>()) schema::Merge(&t, k.str().data(), *v.as_table());
  return t;
}

namespace {

// The rules between [attitude] and the rest: the thrust limit against each
// quad's hover share, and the rate rule between the two loops.
void CheckAttitude(const ConfigReader& att, const ScenarioConfig& scenario, const ClosedLoopConfig& c) {
  const int n = scenario.description.num_quads();
  const double f_max = c.attitude.max_thrust_N;
  for (int j = 0; j < n && std::isfinite(f_max); ++j) {
    const double hover_N = scenario.description.HoverThrust(j);
    if (f_max < hover_N) {
      att.Problem("max_thrust_N", "= " + FormatNumber(f_max) + " N is below quadrotor " +
                                      std::to_string(j + 1) + "'s hover share " + FormatNumber(hover_N) +
                                      " N; raise it, or remove the key for no limit");
      break;
    }
  }
  // The attitude loop must be at least as fast as the outer loop, and the
  // discrete systems share one clock, so the outer period must be an integer
  // multiple of the inner one (else the tracker's numerical derivatives see
  // uneven sample spacing).
  const double outer = c.controller.period_s, inner = c.attitude.period_s;
  const double k = std::round(outer / inner);
  if (outer > 0 && inner > 0 && !(k >= 1.0 && std::abs(outer - k * inner) <= 1e-9 * outer)) {
    att.Problem("period_s", "= " + FormatNumber(inner) + " s must divide controller.period_s = " +
                                FormatNumber(outer) + " s (e.g. 0.002 for 0.01)");
  }
}

// [[path.segment]]: the segments, the rule between their leave times, and the
// path's own checks.
void BuildPath(const ConfigReader& path, const std::vector<SegmentTable>& segments, ClosedLoopConfig* c) {
  std::vector<double> leave_times_s;
  double previous_leave_s = 0.0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const SegmentTable& s = segments[i];
    const std::string where = "segment[" + std::to_string(i + 1) + "]";
    if (s.leave_time_s && *s.leave_time_s <= previous_leave_s) {
      path.Problem(where + ".leave_time_s", "= " + FormatNumber(*s.leave_time_s) +
                                                " s is not after the previous segment's leave time " +
                                                FormatNumber(previous_leave_s) +
                                                " s; leave times must increase along the path");
    }
    if (s.leave_time_s) previous_leave_s = *s.leave_time_s;
    leave_times_s.push_back(s.leave_time_s.value_or(std::numeric_limits<double>::infinity()));
    try {
      c->segments.push_back(s.ToSegment());
    } catch (const std::invalid_argument& e) {
      path.Problem(where, e.what());
    }
  }
  if (std::any_of(leave_times_s.begin(), leave_times_s.end(), [](double t) { return std::isfinite(t); })) {
    c->path_options.leave_time_s = leave_times_s;
  }
  if (!segments.empty() && c->segments.size() == segments.size()) {
    try {
      control::Path check(c->segments, c->path_options);
    } catch (const std::invalid_argument& e) {
      path.Problem("segment", e.what());
    }
  }
}

// `controller.type`'s `[controller.<type>]` table.
void ReadOuterLoopType(const ConfigReader& controller, ClosedLoopConfig* c) {
  const std::string& name = c->controller_type;
  const auto type = OuterLoopRegistry::Global().Find(name);
  if (!type) {
    controller.Problem("type", "= \"" + name + "\" is not an outer-loop type of this program; use one of: " +
                                   OuterLoopRegistry::Global().Names() + " (--set controller.type=NAME)");
    return;
  }
  c->controller_params = type->read(controller.Table(name));
}

}  // namespace

ClosedLoopConfig ParseClosedLoop(const toml::table& table, const ScenarioConfig& scenario,
                                 std::vector<std::string>* problems) {
  const ConfigReader root(table, "", problems);
  ClosedLoopConfig c = schema::ReadConfig<ClosedLoopConfig>(root);
  const int n = scenario.description.num_quads();
  ReadOuterLoopType(root.Table("controller"), &c);
  if (const auto& w = c.keys.weights; w && !w->empty() && static_cast<int>(w->size()) != n) {
    root.Table("controller").Problem("weights", "has " + std::to_string(w->size()) + " entries for " +
                                                    std::to_string(n) + " quadrotors; give one a_j per " +
                                                    "quadrotor, or remove the key for a_j = 1/N");
  } else if (w) {
    c.controller.weights = *w;
  }
  c.attitude.max_tilt_rad = c.keys.max_tilt_deg * kDegToRad;
  c.attitude.max_thrust_N = c.keys.max_thrust_N.value_or(std::numeric_limits<double>::infinity());
  const ConfigReader att = root.Table("attitude");
  CheckAttitude(att, scenario, c);
  c.lab = ParseLab(table, scenario, c.controller.period_s, problems);
  if (c.continuous_attitude && c.lab.px4) {
    att.Problem("continuous", "= true replaces the AGAS tracker, but px4.enabled = true selects the "
                              "PX4 attitude loop, which has no continuous form; set one of them to false");
  }
  c.lab.px4_config.max_tilt_rad = c.attitude.max_tilt_rad;
  c.lab.px4_config.max_thrust_N = c.attitude.max_thrust_N;
  c.model = scenario.description;
  c.model.payload_mass_kg = c.keys.payload_mass_kg.value_or(c.model.payload_mass_kg);

  std::vector<Eigen::Vector3d> anchors;
  for (const auto& q : scenario.description.quads) anchors.push_back(q.anchor_P_m);
  for (const auto& p : control::ControlConfiguration::Check(anchors, c.controller.weights)) {
    problems->push_back("configuration requirement (Eq. 11-13): " + p);
  }
  BuildPath(root.Table("path"), c.keys.segments, &c);
  return c;
}

}  // namespace slung::experiments

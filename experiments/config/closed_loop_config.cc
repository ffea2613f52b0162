#include "closed_loop_config.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "config_builder.h"
#include "control_configuration.h"
#include "stability_config.h"

namespace slung::experiments {

namespace {
toml::array Array3(double x, double y, double z) { return toml::array{x, y, z}; }

constexpr double kDegToRad = M_PI / 180.0;

toml::table Segment(const std::string& type, toml::array point, toml::array direction,
                    double radius_m, double yaw_deg) {
  return toml::table{{"type", type},           {"point_m", std::move(point)},
                     {"direction", std::move(direction)}, {"radius_m", radius_m},
                     {"speed_mps", 3.0},       {"payload_yaw_deg", yaw_deg}};
}
}  // namespace

toml::table DefaultClosedLoopTable() {
  const control::AttitudeTrackerConfig a;
  toml::table t;
  toml::table controller = schema::DefaultsTable(control::PathFollowingGains::Table2());
  controller.insert("period_s", 0.01);
  // ψ_j = 0: docs/equations.md §11's ψ_j = ψ_d, with the paper's raw numerical
  // derivatives, commands ω_d = (π/2)/T_s = 157 rad/s at Sec. V's 90° yaw step
  // and the run diverges (README: "Findings").
  controller.insert("quad_yaw", "zero");
  controller.insert("include_arc_acceleration", true);
  t.insert("controller", std::move(controller));
  t.insert("estimator", schema::DefaultsTable(estimation::UdeEstimatorConfig{}));
  t.insert("attitude", toml::table{{"period_s", a.period_s},
                                   {"b_r", a.b_r},
                                   {"b_omega", a.b_omega},
                                   {"max_tilt_deg", 60.0},
                                   {"max_thrust_N", 0.0},
                                   {"continuous", false}});
  t.insert("controller_model", toml::table{});
  toml::array segments;
  segments.push_back(Segment("line", Array3(0, 3, -10), Array3(1, 0, 0), 0.0, 0.0));
  segments.push_back(Segment("arc", Array3(85, 23, -10), Array3(0, 0, 0), 20.0, 0.0));
  segments.push_back(Segment("line", Array3(105, 23, -10), Array3(0, 1, 0), 0.0, 0.0));
  segments.push_back(Segment("line", Array3(105, 83, -10), Array3(-0.98, -0.20, -0.10), 0.0, 90.0));
  t.insert("path", toml::table{{"segment", segments}});
  t.insert("stability", schema::DefaultsTable<StabilityConfig>());  // read by `slung check-gains` only
  for (auto&& [k, v] : DefaultLabTables()) t.insert(k, v);
  return t;
}

toml::table OptionalClosedLoopTable() {
  return toml::table{{"controller", toml::table{{"weights", toml::array{}}}},
                     {"controller_model", toml::table{{"payload_mass_kg", 1.0}}}};
}

namespace {

// [controller]: the outer loop's period, gains, weights and yaw rule.
void ReadController(const ConfigReader& ctl, const toml::table& table, int n, ClosedLoopConfig* c,
                    std::vector<std::string>* problems) {
  auto& cc = c->controller;
  cc.period_s = ctl.Period("period_s", cc.period_s);
  cc.gains = schema::ReadConfig(ctl, cc.gains);
  for (const auto& p : cc.gains.Validate()) problems->push_back("controller: " + p);
  if (const toml::node* w = table.at_path("controller.weights").node()) {
    const toml::array* arr = w->as_array();
    if (arr && arr->empty()) {
      ctl.Problem("weights", "= [] gives no a_j; give one per quadrotor (summing to 1), or remove "
                             "the key for a_j = 1/N");
    } else if (arr) {
      if (static_cast<int>(arr->size()) != n) {
        ctl.Problem("weights", "has " + std::to_string(arr->size()) + " entries for " +
                                   std::to_string(n) + " quadrotors; give one a_j per quadrotor, " +
                                   "or remove the key for a_j = 1/N");
      } else {
        for (size_t j = 0; j < arr->size(); ++j) {
          const toml::node& w_j = *arr->get(j);
          if (!w_j.is_number()) {
            ctl.Problem("weights[" + std::to_string(j + 1) + "]", "expected a number (a_j), got " +
                                                               TomlValueText(w_j));
            cc.weights.clear();
            break;
          }
          cc.weights.push_back(w_j.value<double>().value_or(0.0));
        }
      }
    }
  }
  using QuadYaw = control::PathFollowingControllerConfig::QuadYaw;
  schema::TableReader(ctl).Visit(schema::Choice(
      "quad_yaw", &cc.quad_yaw, {{"payload", QuadYaw::kPayloadYaw}, {"zero", QuadYaw::kZero}}));
  c->path_options.include_arc_acceleration = ctl.Boolean("include_arc_acceleration", true);
}

// [attitude], and the rate rule between the two loops.
void ReadAttitude(const ConfigReader& att, const ScenarioConfig& scenario, ClosedLoopConfig* c) {
  const int n = scenario.description.num_quads();
  c->attitude.period_s = att.Period("period_s", c->attitude.period_s);
  c->attitude.b_r = att.Positive("b_r", c->attitude.b_r, "N*m");
  c->attitude.b_omega = att.Positive("b_omega", c->attitude.b_omega, "N*m*s/rad");
  const double tilt_deg = att.Positive("max_tilt_deg", 60.0, "deg");
  if (tilt_deg >= 90.0) att.Problem("max_tilt_deg", "= " + FormatNumber(tilt_deg) + " deg must be < 90");
  c->attitude.max_tilt_rad = tilt_deg * kDegToRad;
  const double f_max = att.NonNegative("max_thrust_N", 0.0, "N (0 = no limit)");
  c->attitude.max_thrust_N = f_max > 0.0 ? f_max : std::numeric_limits<double>::infinity();
  for (int j = 0; j < n && f_max > 0.0; ++j) {
    const auto& q = scenario.description.quads[j];
    const double hover_N = (q.mass_kg + scenario.description.payload_mass_kg / n) *
                           scenario.description.gravity_mps2;
    if (f_max < hover_N) {
      att.Problem("max_thrust_N", "= " + FormatNumber(f_max) + " N is below quadrotor " +
                                      std::to_string(j + 1) + "'s hover share " +
                                      FormatNumber(hover_N) + " N; raise it or use 0 (no limit)");
      break;
    }
  }

  // Rates: the attitude loop must be at least as fast as the outer loop, and
  // the discrete systems share one clock, so the outer period must be an
  // integer multiple of the inner one (else the tracker's numerical
  // derivatives see uneven sample spacing).
  auto multiple = [](double a, double b) {
    const double k = std::round(a / b);
    return k >= 1.0 && std::abs(a - k * b) <= 1e-9 * a;
  };
  if (c->controller.period_s > 0 && c->attitude.period_s > 0 &&
      !multiple(c->controller.period_s, c->attitude.period_s)) {
    att.Problem("period_s", "= " + FormatNumber(c->attitude.period_s) +
                                " s must divide controller.period_s = " +
                                FormatNumber(c->controller.period_s) + " s (e.g. 0.002 for 0.01)");
  }
}

// [[path.segment]]: the segments, their optional leave times, and the path's
// own checks. Returns the leave times (infinite: the plane-crossing rule).
std::vector<double> ReadPath(const ConfigReader& path, ClosedLoopConfig* c) {
  const std::vector<ConfigReader> segs = path.TableArray("segment");
  if (segs.empty()) path.Problem("segment", "no [[path.segment]] tables; give at least one");
  std::vector<double> leave_times_s;
  double previous_leave_s = 0.0;
  for (const ConfigReader& s : segs) {
    s.CheckKnownKeys({"type", "point_m", "direction", "radius_m", "speed_mps", "payload_yaw_deg",
                      "leave_time_s"});
    // Absent: the plane-crossing rule. Given: leave at that time (needed by
    // point segments that are not last, docs/equations.md §12).
    double leave_s = std::numeric_limits<double>::infinity();
    if (s.Has("leave_time_s")) {
      leave_s = s.Positive("leave_time_s", leave_s, "s");
      if (std::isfinite(leave_s) && leave_s <= previous_leave_s) {
        s.Problem("leave_time_s", "= " + FormatNumber(leave_s) +
                                      " s is not after the previous segment's leave time " +
                                      FormatNumber(previous_leave_s) +
                                      " s; leave times must increase along the path");
      }
      if (std::isfinite(leave_s)) previous_leave_s = leave_s;
    }
    leave_times_s.push_back(leave_s);
    const std::string type = s.String("type", "line", {"line", "arc", "point"});
    const Eigen::Vector3d point = s.Vector3("point_m", Eigen::Vector3d::Zero());
    const double speed = s.Number("speed_mps", 3.0);
    const double yaw = s.Number("payload_yaw_deg", 0.0) * kDegToRad;
    try {
      if (type == "line") {
        c->segments.push_back(control::PathSegment::Line(
            point, s.Vector3("direction", Eigen::Vector3d::UnitX()), speed, yaw));
      } else if (type == "arc") {
        c->segments.push_back(control::PathSegment::Arc(point, s.Number("radius_m", 1.0), speed, yaw));
      } else {
        c->segments.push_back(control::PathSegment::Point(point, yaw));
      }
    } catch (const std::invalid_argument& e) {
      s.Problem("", e.what());
    }
  }
  return leave_times_s;
}

}  // namespace

ClosedLoopConfig ParseClosedLoop(const toml::table& table, const ScenarioConfig& scenario,
                                 std::vector<std::string>* problems) {
  ClosedLoopConfig c;
  const ConfigReader root(table, "", problems);
  ReadController(root.Table("controller"), table, scenario.description.num_quads(), &c, problems);
  c.estimator = schema::ReadConfig<estimation::UdeEstimatorConfig>(root.Table("estimator"));
  ReadAttitude(root.Table("attitude"), scenario, &c);
  c.lab = ParseLab(table, scenario, c.controller.period_s, problems);
  const ConfigReader att = root.Table("attitude");
  c.continuous_attitude = att.Boolean("continuous", c.continuous_attitude);
  if (c.continuous_attitude && c.lab.px4) {
    att.Problem("continuous", "= true replaces the AGAS tracker, but px4.enabled = true selects the "
                              "PX4 attitude loop, which has no continuous form; set one of them to false");
  }
  c.lab.px4_config.max_tilt_rad = c.attitude.max_tilt_rad;
  c.lab.px4_config.max_thrust_N = c.attitude.max_thrust_N;

  c.model = scenario.description;
  const ConfigReader model = root.Table("controller_model");
  if (model.Has("payload_mass_kg")) {
    const double m = model.Number("payload_mass_kg", c.model.payload_mass_kg);
    if (m > 0.0) {
      c.model.payload_mass_kg = m;
    } else {
      model.Problem("payload_mass_kg", "= " + FormatNumber(m) +
                                           " kg; the controller's payload mass must be > 0 (remove "
                                           "the key for the true payload.mass_kg)");
    }
  }

  std::vector<Eigen::Vector3d> anchors;
  for (const auto& q : scenario.description.quads) anchors.push_back(q.anchor_P_m);
  for (const auto& p : control::ControlConfiguration::Check(anchors, c.controller.weights)) {
    problems->push_back("configuration requirement (Eq. 11-13): " + p);
  }

  const ConfigReader path = root.Table("path");
  const std::vector<double> leave_times_s = ReadPath(path, &c);
  const std::size_t segs = leave_times_s.size();
  if (std::any_of(leave_times_s.begin(), leave_times_s.end(),
                  [](double t) { return std::isfinite(t); })) {
    c.path_options.leave_time_s = leave_times_s;
  }
  if (segs > 0 && c.segments.size() == segs) {
    try {
      control::Path check(c.segments, c.path_options);
    } catch (const std::invalid_argument& e) {
      path.Problem("segment", e.what());
    }
  }
  return c;
}

}  // namespace slung::experiments

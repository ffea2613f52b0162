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
  const control::PathFollowingGains g = control::PathFollowingGains::Table2();
  const control::AttitudeTrackerConfig a;
  const estimation::UdeEstimatorConfig e;
  toml::table t;
  t.insert("controller",
           toml::table{{"period_s", 0.01},
                       {"K0_Nspm", Array3(g.K0_Nspm.x(), g.K0_Nspm.y(), g.K0_Nspm.z())},
                       {"k_L_per_s", g.k_L_per_s},
                       {"k_v_per_s", Array3(g.k_v_per_s.x(), g.k_v_per_s.y(), g.k_v_per_s.z())},
                       {"k_p_per_s", g.k_p_per_s},
                       {"k_r1", g.k_r1},
                       {"k_Omega", g.k_Omega},
                       {"k_r_per_s", Array3(g.k_r_per_s.x(), g.k_r_per_s.y(), g.k_r_per_s.z())},
                       {"k_r2", g.k_r2},
                       {"lambda_1_per_s", g.lambda_1_per_s},
                       {"lambda_2_per_s", g.lambda_2_per_s},
                       {"weights", toml::array{}},
                       {"quad_yaw", "payload"},
                       {"include_arc_acceleration", true}});
  t.insert("estimator", toml::table{{"period_s", e.period_s},
                                    {"lambda_T_per_s", e.gains.lambda_T_per_s},
                                    {"lambda_R_per_s", e.gains.lambda_R_per_s},
                                    {"kappa_per_s", e.gains.kappa_per_s},
                                    {"use_imu", e.use_imu}});
  t.insert("attitude", toml::table{{"period_s", a.period_s},
                                   {"b_r", a.b_r},
                                   {"b_omega", a.b_omega},
                                   {"max_tilt_deg", 60.0},
                                   {"max_thrust_N", 0.0},
                                   {"continuous", false}});
  t.insert("controller_model", toml::table{{"payload_mass_kg", 0.0}});
  toml::array segments;
  segments.push_back(Segment("line", Array3(0, 3, -10), Array3(1, 0, 0), 0.0, 0.0));
  segments.push_back(Segment("arc", Array3(85, 23, -10), Array3(0, 0, 0), 20.0, 0.0));
  segments.push_back(Segment("line", Array3(105, 23, -10), Array3(0, 1, 0), 0.0, 0.0));
  segments.push_back(Segment("line", Array3(105, 83, -10), Array3(-0.98, -0.20, -0.10), 0.0, 90.0));
  t.insert("path", toml::table{{"segment", segments}});
  t.insert("stability", DefaultStabilityTable());  // read by `slung check-gains` only
  for (auto&& [k, v] : DefaultLabTables()) t.insert(k, v);
  return t;
}

ClosedLoopConfig ParseClosedLoop(const toml::table& table, const ScenarioConfig& scenario,
                                 std::vector<std::string>* problems) {
  ClosedLoopConfig c;
  const ConfigReader root(table, "", problems);
  const int n = scenario.description.num_quads();

  const ConfigReader ctl = root.Table("controller");
  auto& cc = c.controller;
  cc.period_s = ctl.Period("period_s", cc.period_s);
  auto& g = cc.gains;
  g.K0_Nspm = ctl.Vector3("K0_Nspm", g.K0_Nspm);
  g.k_L_per_s = ctl.Number("k_L_per_s", g.k_L_per_s);
  g.k_v_per_s = ctl.Vector3("k_v_per_s", g.k_v_per_s);
  g.k_p_per_s = ctl.Number("k_p_per_s", g.k_p_per_s);
  g.k_r1 = ctl.Number("k_r1", g.k_r1);
  g.k_Omega = ctl.Number("k_Omega", g.k_Omega);
  g.k_r_per_s = ctl.Vector3("k_r_per_s", g.k_r_per_s);
  g.k_r2 = ctl.Number("k_r2", g.k_r2);
  g.lambda_1_per_s = ctl.Number("lambda_1_per_s", g.lambda_1_per_s);
  g.lambda_2_per_s = ctl.Number("lambda_2_per_s", g.lambda_2_per_s);
  for (const auto& p : g.Validate()) problems->push_back("controller: " + p);
  if (const toml::node* w = table.at_path("controller.weights").node()) {
    const toml::array* arr = w->as_array();
    if (arr && !arr->empty()) {
      if (static_cast<int>(arr->size()) != n) {
        ctl.Problem("weights", "has " + std::to_string(arr->size()) + " entries for " +
                                   std::to_string(n) + " quadrotors; give one a_j per quadrotor or []");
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
  const std::string yaw = ctl.String("quad_yaw", "payload", {"payload", "zero"});
  cc.quad_yaw = yaw == "zero" ? control::PathFollowingControllerConfig::QuadYaw::kZero
                              : control::PathFollowingControllerConfig::QuadYaw::kPayloadYaw;
  c.path_options.include_arc_acceleration = ctl.Boolean("include_arc_acceleration", true);

  const ConfigReader est = root.Table("estimator");
  c.estimator.period_s = est.Period("period_s", c.estimator.period_s);
  c.estimator.gains.lambda_T_per_s = est.Positive("lambda_T_per_s", c.estimator.gains.lambda_T_per_s, "1/s");
  c.estimator.gains.lambda_R_per_s = est.Positive("lambda_R_per_s", c.estimator.gains.lambda_R_per_s, "1/s");
  c.estimator.gains.kappa_per_s = est.Positive("kappa_per_s", c.estimator.gains.kappa_per_s, "1/s");
  c.estimator.use_imu = est.Boolean("use_imu", c.estimator.use_imu);

  const ConfigReader att = root.Table("attitude");
  c.attitude.period_s = att.Period("period_s", c.attitude.period_s);
  c.attitude.b_r = att.Positive("b_r", c.attitude.b_r, "N*m");
  c.attitude.b_omega = att.Positive("b_omega", c.attitude.b_omega, "N*m*s/rad");
  const double tilt_deg = att.Positive("max_tilt_deg", 60.0, "deg");
  if (tilt_deg >= 90.0) att.Problem("max_tilt_deg", "= " + FormatNumber(tilt_deg) + " deg must be < 90");
  c.attitude.max_tilt_rad = tilt_deg * kDegToRad;
  const double f_max = att.NonNegative("max_thrust_N", 0.0, "N (0 = no limit)");
  c.attitude.max_thrust_N = f_max > 0.0 ? f_max : std::numeric_limits<double>::infinity();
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
  if (c.controller.period_s > 0 && c.attitude.period_s > 0 &&
      !multiple(c.controller.period_s, c.attitude.period_s)) {
    att.Problem("period_s", "= " + FormatNumber(c.attitude.period_s) +
                                " s must divide controller.period_s = " +
                                FormatNumber(c.controller.period_s) + " s (e.g. 0.002 for 0.01)");
  }

  c.lab = ParseLab(table, scenario, c.controller.period_s, problems);
  c.continuous_attitude = att.Boolean("continuous", c.continuous_attitude);
  if (c.continuous_attitude && c.lab.px4) {
    att.Problem("continuous", "= true replaces the AGAS tracker, but px4.enabled = true selects the "
                              "PX4 attitude loop, which has no continuous form; set one of them to false");
  }
  c.lab.px4_config.max_tilt_rad = c.attitude.max_tilt_rad;
  c.lab.px4_config.max_thrust_N = c.attitude.max_thrust_N;

  c.model = scenario.description;
  const double model_mass = root.Table("controller_model").NonNegative("payload_mass_kg", 0.0, "kg (0 = true mass)");
  if (model_mass > 0.0) c.model.payload_mass_kg = model_mass;

  std::vector<Eigen::Vector3d> anchors;
  for (const auto& q : scenario.description.quads) anchors.push_back(q.anchor_P_m);
  for (const auto& p : control::ControlConfiguration::Check(anchors, cc.weights)) {
    problems->push_back("configuration requirement (Eq. 11-13): " + p);
  }

  const ConfigReader path = root.Table("path");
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
        c.segments.push_back(control::PathSegment::Line(
            point, s.Vector3("direction", Eigen::Vector3d::UnitX()), speed, yaw));
      } else if (type == "arc") {
        c.segments.push_back(control::PathSegment::Arc(point, s.Number("radius_m", 1.0), speed, yaw));
      } else {
        c.segments.push_back(control::PathSegment::Point(point, yaw));
      }
    } catch (const std::invalid_argument& e) {
      s.Problem("", e.what());
    }
  }
  if (std::any_of(leave_times_s.begin(), leave_times_s.end(),
                  [](double t) { return std::isfinite(t); })) {
    c.path_options.leave_time_s = leave_times_s;
  }
  if (!segs.empty() && static_cast<int>(c.segments.size()) == static_cast<int>(segs.size())) {
    try {
      control::Path check(c.segments, c.path_options);
    } catch (const std::invalid_argument& e) {
      path.Problem("segment", e.what());
    }
  }
  return c;
}

}  // namespace slung::experiments

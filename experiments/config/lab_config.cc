#include "lab_config.h"

#include <cmath>

#include "config_builder.h"
#include "config_reader.h"
#include "text_format.h"

namespace slung::experiments {

namespace {
toml::array Array3(const Eigen::Vector3d& v) { return toml::array{v.x(), v.y(), v.z()}; }

// Each key below has a unit in its name; 0 disables a noise term.
toml::table MocapTable(const plant::sensors::MotionCaptureConfig& m) {
  return toml::table{{"enabled", false},
                     {"period_s", m.period_s},
                     {"latency_samples", m.latency_samples},
                     {"position_std_m", m.position_std_m},
                     {"attitude_std_rad", m.attitude_std_rad},
                     {"velocity_std_mps", m.velocity_std_mps},
                     {"rate_std_radps", m.rate_std_radps},
                     {"dropout_probability", m.dropout_probability}};
}
toml::table ImuTable(const plant::sensors::ImuConfig& i) {
  return toml::table{{"enabled", false},
                     {"period_s", i.period_s},
                     {"gyro_std_radps", i.gyro_std_radps},
                     {"gyro_bias_walk_radps_per_sqrt_s", i.gyro_bias_walk_radps_per_sqrt_s},
                     {"accel_std_mps2", i.accel_std_mps2},
                     {"accel_bias_walk_mps2_per_sqrt_s", i.accel_bias_walk_mps2_per_sqrt_s}};
}
toml::table ActuatorsTable(const plant::actuators::RotorActuatorsConfig& a) {
  return toml::table{{"enabled", false},
                     {"min_thrust_N", a.min_thrust_N},
                     {"max_thrust_N", a.max_thrust_N},
                     {"max_torque_xy_Nm", a.max_torque_xy_Nm},
                     {"max_torque_z_Nm", a.max_torque_z_Nm},
                     {"time_constant_s", a.time_constant_s},
                     {"thrust_loss_per_s", a.thrust_loss_per_s}};
}
toml::table Px4Table(const control::Px4AttitudeConfig& p) {
  return toml::table{{"enabled", false},
                     {"period_s", p.period_s},
                     {"attitude_p_per_s", Array3(p.attitude_p_per_s)},
                     {"max_rate_radps", Array3(p.max_rate_radps)},
                     {"rate_p_Nms_per_rad", Array3(p.rate_p_Nms_per_rad)},
                     {"rate_i_Nm_per_rad", Array3(p.rate_i_Nm_per_rad)},
                     {"rate_d_Nms2_per_rad", Array3(p.rate_d_Nms2_per_rad)},
                     {"rate_integral_limit_Nm", p.rate_integral_limit_Nm}};
}

void ParseMocap(const ConfigReader& r, LabConfig* lab) {
  auto& m = lab->mocap_config;
  lab->mocap = r.Boolean("enabled", false);
  m.period_s = r.Period("period_s", m.period_s);
  const std::int64_t latency = r.Integer("latency_samples", m.latency_samples);
  if (latency < 0 || latency > 1000) {
    r.Problem("latency_samples", "= " + std::to_string(latency) +
                                     " must be in [0, 1000] (whole samples of period_s)");
  } else {
    m.latency_samples = static_cast<int>(latency);
  }
  m.position_std_m = r.NonNegative("position_std_m", m.position_std_m, "m");
  m.attitude_std_rad = r.NonNegative("attitude_std_rad", m.attitude_std_rad, "rad");
  m.velocity_std_mps = r.NonNegative("velocity_std_mps", m.velocity_std_mps, "m/s");
  m.rate_std_radps = r.NonNegative("rate_std_radps", m.rate_std_radps, "rad/s");
  m.dropout_probability = r.NonNegative("dropout_probability", m.dropout_probability, "1");
  if (!(m.dropout_probability < 1.0)) {
    r.Problem("dropout_probability", "= " + FormatNumber(m.dropout_probability) +
                                         " must be < 1 (a probability per sample)");
    m.dropout_probability = 0.0;
  }
}

void ParseImu(const ConfigReader& r, LabConfig* lab) {
  auto& i = lab->imu_config;
  lab->imu = r.Boolean("enabled", false);
  i.period_s = r.Period("period_s", i.period_s);
  i.gyro_std_radps = r.NonNegative("gyro_std_radps", i.gyro_std_radps, "rad/s");
  i.gyro_bias_walk_radps_per_sqrt_s =
      r.NonNegative("gyro_bias_walk_radps_per_sqrt_s", i.gyro_bias_walk_radps_per_sqrt_s, "rad/s/sqrt(s)");
  i.accel_std_mps2 = r.NonNegative("accel_std_mps2", i.accel_std_mps2, "m/s^2");
  i.accel_bias_walk_mps2_per_sqrt_s =
      r.NonNegative("accel_bias_walk_mps2_per_sqrt_s", i.accel_bias_walk_mps2_per_sqrt_s, "m/s^2/sqrt(s)");
}

void ParseActuators(const ConfigReader& r, const ScenarioConfig& scenario, LabConfig* lab) {
  auto& a = lab->actuators_config;
  lab->actuators = r.Boolean("enabled", false);
  a.min_thrust_N = r.NonNegative("min_thrust_N", a.min_thrust_N, "N");
  a.max_thrust_N = r.Positive("max_thrust_N", a.max_thrust_N, "N");
  a.max_torque_xy_Nm = r.Positive("max_torque_xy_Nm", a.max_torque_xy_Nm, "N*m");
  a.max_torque_z_Nm = r.Positive("max_torque_z_Nm", a.max_torque_z_Nm, "N*m");
  a.time_constant_s = r.NonNegative("time_constant_s", a.time_constant_s, "s (0 = no lag)");
  a.thrust_loss_per_s = r.NonNegative("thrust_loss_per_s", a.thrust_loss_per_s, "1/s (0 = off)");
  const auto& d = scenario.description;
  for (int j = 0; j < d.num_quads() && lab->actuators; ++j) {
    const double hover_N = (d.quads[j].mass_kg + d.payload_mass_kg / d.num_quads()) * d.gravity_mps2;
    if (a.max_thrust_N < hover_N || a.min_thrust_N > hover_N) {
      r.Problem("max_thrust_N", "= " + FormatNumber(a.max_thrust_N) + " N with min_thrust_N = " +
                                    FormatNumber(a.min_thrust_N) + " N excludes quadrotor " +
                                    std::to_string(j + 1) + "'s hover share " + FormatNumber(hover_N) +
                                    " N; give min_thrust_N < hover share < max_thrust_N");
      break;
    }
  }
}

void ParsePx4(const ConfigReader& r, double controller_period_s, LabConfig* lab) {
  auto& p = lab->px4_config;
  lab->px4 = r.Boolean("enabled", false);
  p.period_s = r.Period("period_s", p.period_s);
  auto gains = [&](const char* key, Eigen::Vector3d* v, bool allow_zero) {
    *v = r.Vector3(key, *v);
    for (int i = 0; i < 3; ++i) {
      if (!(allow_zero ? (*v)(i) >= 0.0 : (*v)(i) > 0.0)) {
        r.Problem(std::string(key) + "[" + std::to_string(i + 1) + "]",
                  "= " + FormatNumber((*v)(i)) + " must be " + (allow_zero ? ">= 0" : "> 0"));
      }
    }
  };
  gains("attitude_p_per_s", &p.attitude_p_per_s, false);
  gains("max_rate_radps", &p.max_rate_radps, false);
  gains("rate_p_Nms_per_rad", &p.rate_p_Nms_per_rad, false);
  gains("rate_i_Nm_per_rad", &p.rate_i_Nm_per_rad, true);
  gains("rate_d_Nms2_per_rad", &p.rate_d_Nms2_per_rad, true);
  p.rate_integral_limit_Nm = r.NonNegative("rate_integral_limit_Nm", p.rate_integral_limit_Nm, "N*m");
  const double k = std::round(controller_period_s / p.period_s);
  if (lab->px4 && !(k >= 1.0 && std::abs(controller_period_s - k * p.period_s) <= 1e-9 * controller_period_s)) {
    r.Problem("period_s", "= " + FormatNumber(p.period_s) + " s must divide controller.period_s = " +
                              FormatNumber(controller_period_s) + " s (e.g. 0.004 for 0.02)");
  }
}
}  // namespace

toml::table DefaultLabTables() {
  const LabConfig lab;
  return toml::table{{"mocap", MocapTable(lab.mocap_config)},
                     {"imu", ImuTable(lab.imu_config)},
                     {"actuators", ActuatorsTable(lab.actuators_config)},
                     {"px4", Px4Table(lab.px4_config)},
                     {"attachment", toml::table{{"below_cm_m", 0.0}}}};
}

LabConfig ParseLab(const toml::table& table, const ScenarioConfig& scenario,
                   double controller_period_s, std::vector<std::string>* problems) {
  LabConfig lab;
  const ConfigReader root(table, "", problems);
  ParseMocap(root.Table("mocap"), &lab);
  ParseImu(root.Table("imu"), &lab);
  ParseActuators(root.Table("actuators"), scenario, &lab);
  ParsePx4(root.Table("px4"), controller_period_s, &lab);
  const ConfigReader att = root.Table("attachment");
  lab.attachment_below_cm_m = att.Number("below_cm_m", 0.0);
  if (lab.attachment_below_cm_m != 0.0 && (scenario.plant == "kane" || scenario.plant == "simbody-tree")) {
    att.Problem("below_cm_m", "= " + FormatNumber(lab.attachment_below_cm_m) + " m needs plant = \"simbody\": the " +
                                  (scenario.plant == "kane" ? "reduced (Kane) model" : "simbody-tree formulation") +
                                  " ties each cable to the quad CM and cannot represent d_j != 0");
  }
  const auto seed = static_cast<std::uint64_t>(scenario.seed);
  lab.mocap_config.seed = seed;
  lab.imu_config.seed = seed;
  return lab;
}

ScenarioConfig WithLabAttachment(const ScenarioConfig& scenario, const LabConfig& lab) {
  ScenarioConfig s = scenario;
  if (lab.attachment_below_cm_m != 0.0) {
    for (auto& q : s.description.quads) q.attachment_B_m = Eigen::Vector3d(0.0, 0.0, lab.attachment_below_cm_m);
  }
  return s;
}

}  // namespace slung::experiments

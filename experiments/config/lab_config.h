#pragma once

#include <string>
#include <vector>

#include "config_schema.h"
#include "toml_config.h"

#include "imu.h"
#include "motion_capture.h"
#include "px4_attitude_controller.h"
#include "rotor_actuators.h"
#include "scenario_config.h"

namespace slung::experiments {

/// What the Sec. VI lab had and the ideal loop leaves out, each off by
/// default: motion capture for the outer loop and the UDE, an IMU on each
/// quadrotor, rotor actuators (limits, lag, battery thrust loss), the PX4-like
/// inner loop in place of Eq. (20), and the cable attached below the quad CM.
struct LabConfig {
  bool mocap = false;
  plant::sensors::MotionCaptureConfig mocap_config;
  bool imu = false;
  plant::sensors::ImuConfig imu_config;
  bool actuators = false;
  plant::actuators::RotorActuatorsConfig actuators_config;
  bool px4 = false;
  control::Px4AttitudeConfig px4_config;
  /// d_j = [0, 0, below_cm_m] in F_j (FRD: +z is down) for every quad; 0 keeps
  /// each [[quadrotor]].attachment_m.
  double attachment_below_cm_m = 0.0;

  template <typename Archive>
  void Serialize(Archive* a) {
    VisitSwitchable(a, "mocap", &mocap, &mocap_config);
    VisitSwitchable(a, "imu", &imu, &imu_config);
    VisitSwitchable(a, "actuators", &actuators, &actuators_config);
    VisitSwitchable(a, "px4", &px4, &px4_config);
    auto attachment = schema::Group([this](auto* t) {
      t->Visit(schema::Field("below_cm_m", &attachment_below_cm_m, "m"));
    });
    a->Visit(schema::Table("attachment", &attachment));
  }

 private:
  // The table `[key]`: `enabled`, then the fields of `config`.
  template <typename Archive, typename T>
  static void VisitSwitchable(Archive* a, const char* key, bool* enabled, T* config) {
    auto table = schema::Group([&](auto* t) {
      t->Visit(schema::Field("enabled", enabled));
      schema::SerializeFields(t, config, 0);
    });
    a->Visit(schema::Table(key, &table));
  }
};

/// [mocap], [imu], [actuators], [px4] and [attachment], all off.
inline toml::table DefaultLabTables() { return schema::DefaultsTable<LabConfig>(); }

/// Parses the lab tables. `scenario` gives the plant (d_j ≠ 0 is refused on
/// the Kane model), `controller_period_s` the rate the PX4 period must divide.
/// Appends every problem to `problems`.
LabConfig ParseLab(const toml::table& table, const ScenarioConfig& scenario,
                   double controller_period_s, std::vector<std::string>* problems);

/// The scenario with the lab's cable attachment applied to the true plant.
ScenarioConfig WithLabAttachment(const ScenarioConfig& scenario, const LabConfig& lab);

}  // namespace slung::experiments

namespace slung::experiments::schema {

// Each key has a unit in its name; 0 disables a noise term.
template <typename Archive>
void Serialize(Archive* a, plant::sensors::MotionCaptureConfig* m) {
  a->Visit(Field("period_s", &m->period_s, "s", Period()));
  a->Visit(Field("latency_samples", &m->latency_samples, "", InRange(0, 1000, "(whole samples of period_s)")));
  a->Visit(Field("position_std_m", &m->position_std_m, "m", NonNegative()));
  a->Visit(Field("attitude_std_rad", &m->attitude_std_rad, "rad", NonNegative()));
  a->Visit(Field("velocity_std_mps", &m->velocity_std_mps, "m/s", NonNegative()));
  a->Visit(Field("rate_std_radps", &m->rate_std_radps, "rad/s", NonNegative()));
  a->Visit(Field("dropout_probability", &m->dropout_probability, "1", NonNegative()));
}

template <typename Archive>
void Serialize(Archive* a, plant::sensors::ImuConfig* i) {
  a->Visit(Field("period_s", &i->period_s, "s", Period()));
  a->Visit(Field("gyro_std_radps", &i->gyro_std_radps, "rad/s", NonNegative()));
  a->Visit(Field("gyro_bias_walk_radps_per_sqrt_s", &i->gyro_bias_walk_radps_per_sqrt_s, "rad/s/sqrt(s)",
                 NonNegative()));
  a->Visit(Field("accel_std_mps2", &i->accel_std_mps2, "m/s^2", NonNegative()));
  a->Visit(Field("accel_bias_walk_mps2_per_sqrt_s", &i->accel_bias_walk_mps2_per_sqrt_s, "m/s^2/sqrt(s)",
                 NonNegative()));
}

template <typename Archive>
void Serialize(Archive* a, plant::actuators::RotorActuatorsConfig* c) {
  a->Visit(Field("min_thrust_N", &c->min_thrust_N, "N", NonNegative()));
  a->Visit(Field("max_thrust_N", &c->max_thrust_N, "N", Positive()));
  a->Visit(Field("max_torque_xy_Nm", &c->max_torque_xy_Nm, "N*m", Positive()));
  a->Visit(Field("max_torque_z_Nm", &c->max_torque_z_Nm, "N*m", Positive()));
  a->Visit(Field("time_constant_s", &c->time_constant_s, "s (0 = no lag)", NonNegative()));
  a->Visit(Field("thrust_loss_per_s", &c->thrust_loss_per_s, "1/s (0 = off)", NonNegative()));
}

/// The gains of the PX4 cascade; its tilt and thrust limits are [attitude]'s.
template <typename Archive>
void Serialize(Archive* a, control::Px4AttitudeConfig* p) {
  a->Visit(Field("period_s", &p->period_s, "s", Period()));
  a->Visit(Field("attitude_p_per_s", &p->attitude_p_per_s, "1/s", Positive()));
  a->Visit(Field("max_rate_radps", &p->max_rate_radps, "rad/s", Positive()));
  a->Visit(Field("rate_p_Nms_per_rad", &p->rate_p_Nms_per_rad, "N*m*s/rad", Positive()));
  a->Visit(Field("rate_i_Nm_per_rad", &p->rate_i_Nm_per_rad, "N*m/rad", NonNegative()));
  a->Visit(Field("rate_d_Nms2_per_rad", &p->rate_d_Nms2_per_rad, "N*m*s^2/rad", NonNegative()));
  a->Visit(Field("rate_integral_limit_Nm", &p->rate_integral_limit_Nm, "N*m", NonNegative()));
}

}  // namespace slung::experiments::schema

#pragma once

#include <optional>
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
  /// When set, d_j = [0, 0, below_cm_m] in F_j (FRD: +z is down), m, for
  /// every quad (0: the cable at the quad CM); unset, each quad keeps its
  /// [[quadrotor]].attachment_m.
  std::optional<double> attachment_below_cm_m;

  template <typename Archive>
  void Serialize(Archive* a) {
    VisitSwitchable(a, "mocap", &mocap, &mocap_config);
    VisitSwitchable(a, "imu", &imu, &imu_config);
    VisitSwitchable(a, "actuators", &actuators, &actuators_config);
    VisitSwitchable(a, "px4", &px4, &px4_config);
    auto attachment = schema::Group([this](auto* t) {
      t->Visit(schema::Optional("below_cm_m", &attachment_below_cm_m, "m", schema::Finite(),
                                "each quad keeps its own attachment_m"));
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

/// Parses the lab tables. `scenario` gives the plant (below_cm_m ≠ 0 is
/// refused where the plant kind ties each cable to the quad CM), `controller_period_s` the rate the PX4 period must divide.
/// Appends every problem to `problems`.
LabConfig ParseLab(const toml::table& table, const ScenarioConfig& scenario,
                   double controller_period_s, std::vector<std::string>* problems);

/// The scenario with the lab's cable attachment applied to the true plant.
ScenarioConfig WithLabAttachment(const ScenarioConfig& scenario, const LabConfig& lab);

}  // namespace slung::experiments

#pragma once

#include <any>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "config_schema.h"
#include "attitude_tracker.h"
#include "lab_config.h"
#include "path.h"
#include "path_following_controller.h"
#include "scenario_config.h"
#include "ude_estimator.h"

namespace slung::experiments {

/// One `[[path.segment]]`: a line, an arc or a point, with an optional leave time.
struct SegmentTable {
  std::string type = "line";
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();      ///< F_I
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();   ///< line only (normalized)
  double radius_m = 1.0;                                  ///< arc only
  double speed_mps = 3.0;                                 ///< line and arc
  double payload_yaw_deg = 0.0;
  /// Absolute time at which the segment is left; absent: the plane-crossing
  /// rule (a point that is not last needs one, docs/equations.md §12).
  std::optional<double> leave_time_s;

  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    a->Visit(schema::Choice<std::string>("type", &type,
                                         {{"line", "line"}, {"arc", "arc"}, {"point", "point"}}));
    a->Visit(Field("point_m", &point_m, "m"));
    a->Visit(Field("direction", &direction));
    a->Visit(Field("radius_m", &radius_m, "m"));
    a->Visit(Field("speed_mps", &speed_mps, "m/s"));
    a->Visit(Field("payload_yaw_deg", &payload_yaw_deg, "deg"));
    a->Visit(schema::Optional("leave_time_s", &leave_time_s, "s", schema::Positive(),
                              "left by the plane-crossing rule"));
  }
  /// The path segment; throws std::invalid_argument (from PathSegment) when invalid.
  control::PathSegment ToSegment() const;
};

/// The closed-loop keys that are not a library struct's field as it stands:
/// the tilt limit in degrees, the keys without a default (each an override
/// of what ParseClosedLoop derives), and the path's segments (degrees, and
/// checked by PathSegment).
struct ClosedLoopKeys {
  std::optional<std::vector<double>> weights;  ///< `controller.weights`, a_j; absent: a_j = 1/N.
  double max_tilt_deg = control::kDefaultMaxTiltDeg;  ///< `attitude.max_tilt_deg`
  std::optional<double> max_thrust_N;  ///< `attitude.max_thrust_N`, f_max; absent: no limit.
  /// `controller_model.payload_mass_kg`; absent: the true payload.mass_kg.
  std::optional<double> payload_mass_kg;
  /// `[[path.segment]]`: L1, the arc, L2 and L3 of Sec. V (docs/equations.md §11).
  std::vector<SegmentTable> segments = Sec5Segments();
  static std::vector<SegmentTable> Sec5Segments();
};

/// The controller side of a closed-loop experiment: the path, the outer loop
/// (virtual control force + equilibrium lift), the UDE estimator, the inner
/// attitude loop, and the controller's model of the plant (which may differ
/// from the true plant, e.g. Sec. VI scenario C's unmodelled 200 g).
///
/// Its Serialize is `[controller]`, `[estimator]`, `[attitude]`,
/// `[controller_model]` and `[path]` with Sec. V defaults (Table 2 gains,
/// Table 3 path per docs/equations.md §11); ParseClosedLoop reads them and
/// derives the fields below `keys` from the rest of the file.
struct ClosedLoopConfig {
  /// `controller.type`: a type of OuterLoopRegistry, whose parameters are
  /// read from `[controller.TYPE]` by the type's reader.
  std::string controller_type = "path-following";
  /// `[controller]`: the paper's gains, and the period, offset and weights
  /// that every outer-loop type shares (`weights` from keys.weights).
  control::PathFollowingControllerConfig controller;
  /// `controller.include_arc_acceleration`; the leave times come from the segments.
  control::PathOptions path_options;
  estimation::UdeEstimatorConfig estimator;
  /// `[attitude]`: period and gains; the limits from keys.max_tilt_deg and keys.max_thrust_N.
  control::AttitudeTrackerConfig attitude;
  /// `attitude.continuous`: Eq. (20) as a continuous block
  /// (ContinuousAttitudeTracker, its reference updated at the outer-loop
  /// period) instead of the sampled AttitudeTracker at attitude.period_s.
  bool continuous_attitude = false;
  ClosedLoopKeys keys;

  // Derived by ParseClosedLoop.
  std::vector<control::PathSegment> segments;
  std::any controller_params;  ///< read from `[controller.TYPE]`
  plant::SlungLoadDescription model;
  LabConfig lab;  ///< sensors, actuators, PX4 loop, attachment (all off by default).

  template <typename Archive>
  void Serialize(Archive* a) {
    auto controller_table = schema::CheckedGroup(
        [this](auto* t) {
          t->Visit(schema::Field("type", &controller_type));
          schema::SerializeFields(t, &controller, 0);
          t->Visit(schema::Optional("weights", &keys.weights, "", {}, "a_j = 1/N"));
          t->Visit(schema::Field("include_arc_acceleration", &path_options.include_arc_acceleration));
        },
        [this](const ConfigReader& in) { CheckControllerRules(in); });
    a->Visit(schema::Table("controller", &controller_table));
    a->Visit(schema::Table("estimator", &estimator));
    auto attitude_table = schema::CheckedGroup(
        [this](auto* t) {
          schema::SerializeFields(t, &attitude, 0);
          t->Visit(schema::Field("max_tilt_deg", &keys.max_tilt_deg, "deg", schema::Positive()));
          t->Visit(schema::Optional("max_thrust_N", &keys.max_thrust_N, "N",
                                    schema::Between(0.0, std::numeric_limits<double>::infinity(),
                                                    "a thrust limit must be > 0; remove the key for no limit"),
                                    "no thrust limit"));
          t->Visit(schema::Field("continuous", &continuous_attitude));
        },
        [this](const ConfigReader& in) { CheckAttitudeRules(in); });
    a->Visit(schema::Table("attitude", &attitude_table));
    auto model_table = schema::Group([this](auto* t) {
      t->Visit(schema::Optional("payload_mass_kg", &keys.payload_mass_kg, "kg",
                                schema::Between(0.0, std::numeric_limits<double>::infinity(),
                                                "the controller's payload mass must be > 0 (remove the key "
                                                "for the true payload.mass_kg)"),
                                "the true payload.mass_kg"));
    });
    a->Visit(schema::Table("controller_model", &model_table));
    auto path = schema::Group([this](auto* t) { t->Visit(schema::ArrayOfTables("segment", &keys.segments)); });
    a->Visit(schema::Table("path", &path));
  }

 private:
  /// The gains' Validate, and `weights = []`.
  void CheckControllerRules(const ConfigReader& in) const;
  /// max_tilt_deg < 90.
  void CheckAttitudeRules(const ConfigReader& in) const;
};

/// The tables of `closed_loop`, `[stability]`, the lab tables of
/// DefaultLabTables (all off), and `[controller.TYPE]` for every registered
/// outer-loop type that has keys.
toml::table DefaultClosedLoopTable(ClosedLoopConfig closed_loop = ClosedLoopConfig{});

/// A closed-loop experiment's default config: `scenario`'s tables and
/// DefaultClosedLoopTable(`closed_loop`).
toml::table DefaultClosedLoopExperimentTable(const ScenarioTables& scenario, const ClosedLoopConfig& closed_loop);

/// The closed-loop keys without a default (the optional keys of ClosedLoopConfig
/// and LabConfig): `controller.weights`, `attitude.max_thrust_N`,
/// `controller_model.payload_mass_kg`, `attachment.below_cm_m`.
/// See Experiment::OptionalConfig.
toml::table OptionalClosedLoopTable();

/// Parses the closed-loop tables of `table`; `scenario` supplies the true plant
/// (the default controller model). Appends every problem to `problems`.
ClosedLoopConfig ParseClosedLoop(const toml::table& table, const ScenarioConfig& scenario,
                                 std::vector<std::string>* problems);

}  // namespace slung::experiments

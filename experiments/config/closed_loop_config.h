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

/// The controller side of a closed-loop experiment: the path, the outer loop
/// (virtual control force + equilibrium lift), the UDE estimator, the inner
/// attitude loop, and the controller's model of the plant (which may differ
/// from the true plant, e.g. Sec. VI scenario C's unmodelled 200 g).
struct ClosedLoopConfig {
  std::vector<control::PathSegment> segments;
  control::PathOptions path_options;
  /// The outer loop: a type of OuterLoopRegistry (`controller.type`) and its
  /// parameters, read from `[controller.TYPE]` by the type's reader.
  std::string controller_type = "path-following";
  std::any controller_params;
  /// `[controller]`: the paper's gains, and the period, offset and weights
  /// that every outer-loop type shares.
  control::PathFollowingControllerConfig controller;
  control::AttitudeTrackerConfig attitude;
  /// [attitude] continuous: Eq. (20) as a continuous block
  /// (ContinuousAttitudeTracker, its reference updated at the outer-loop
  /// period) instead of the sampled AttitudeTracker at attitude.period_s.
  bool continuous_attitude = false;
  estimation::UdeEstimatorConfig estimator;
  plant::SlungLoadDescription model;
  LabConfig lab;  ///< sensors, actuators, PX4 loop, attachment (all off by default).
};

/// `[controller]`: the outer loop's type, period, Table 2 gains, weights and
/// yaw rule; a registered type's own keys sit in `[controller.TYPE]`.
struct ControllerTable {
  std::string type = "path-following";            ///< an OuterLoopRegistry name.
  control::PathFollowingControllerConfig config;  ///< its `weights` come from the key below.
  std::optional<std::vector<double>> weights;     ///< a_j; absent: a_j = 1/N.
  bool include_arc_acceleration = control::PathOptions{}.include_arc_acceleration;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Field("type", &type));
    schema::SerializeFields(a, &config, 0);
    a->Visit(schema::Optional("weights", &weights, "", {}, "a_j = 1/N"));
    a->Visit(schema::Field("include_arc_acceleration", &include_arc_acceleration));
  }
  /// The gains' Validate, and `weights = []`.
  void CheckRules(const ConfigReader& in) const;
};

/// `[attitude]`: the inner loop. The tilt limit is given in degrees.
struct AttitudeTable {
  control::AttitudeTrackerConfig tracker;  ///< period and gains; the limits come from below.
  double max_tilt_deg = control::kDefaultMaxTiltDeg;
  std::optional<double> max_thrust_N;  ///< f_max; absent: no limit.
  bool continuous = false;             ///< see ClosedLoopConfig::continuous_attitude.

  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    schema::SerializeFields(a, &tracker, 0);
    a->Visit(Field("max_tilt_deg", &max_tilt_deg, "deg", schema::Positive()));
    a->Visit(schema::Optional("max_thrust_N", &max_thrust_N, "N",
                              schema::Between(0.0, std::numeric_limits<double>::infinity(),
                                              "a thrust limit must be > 0; remove the key for no limit"),
                              "no thrust limit"));
    a->Visit(Field("continuous", &continuous));
  }
  /// max_tilt_deg < 90.
  void CheckRules(const ConfigReader& in) const;
  /// The tracker's config with the tilt in rad and the thrust limit (+inf when absent).
  control::AttitudeTrackerConfig Config() const;
};

/// `[controller_model]`: what the controller believes of the plant.
struct ControllerModelTable {
  std::optional<double> payload_mass_kg;  ///< absent: the true payload.mass_kg.

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Optional("payload_mass_kg", &payload_mass_kg, "kg",
                              schema::Between(0.0, std::numeric_limits<double>::infinity(),
                                              "the controller's payload mass must be > 0 (remove the key "
                                              "for the true payload.mass_kg)"),
                              "the true payload.mass_kg"));
  }
};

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

/// `[controller]`, `[estimator]`, `[attitude]`, `[controller_model]` and
/// `[path]` with Sec. V defaults (Table 2 gains, Table 3 path per
/// docs/equations.md §11).
struct ClosedLoopTables {
  ControllerTable controller;
  estimation::UdeEstimatorConfig estimator;
  AttitudeTable attitude;
  ControllerModelTable controller_model;
  std::vector<SegmentTable> segments = Sec5Segments();

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Table("controller", &controller));
    a->Visit(schema::Table("estimator", &estimator));
    a->Visit(schema::Table("attitude", &attitude));
    a->Visit(schema::Table("controller_model", &controller_model));
    auto path = schema::Group([this](auto* t) { t->Visit(schema::ArrayOfTables("segment", &segments)); });
    a->Visit(schema::Table("path", &path));
  }
  /// L1, the arc, L2 and L3 of Sec. V (docs/equations.md §11).
  static std::vector<SegmentTable> Sec5Segments();
};

/// The tables of `tables`, `[stability]`, the lab tables of DefaultLabTables
/// (all off), and `[controller.TYPE]` for every registered outer-loop type
/// that has keys.
toml::table DefaultClosedLoopTable(ClosedLoopTables tables = ClosedLoopTables{});

/// A closed-loop experiment's default config: `scenario`'s tables and
/// DefaultClosedLoopTable(`closed_loop`).
toml::table DefaultClosedLoopExperimentTable(const ScenarioTables& scenario, const ClosedLoopTables& closed_loop);

/// The closed-loop keys without a default (the optional keys of ClosedLoopTables
/// and LabConfig): `controller.weights`, `attitude.max_thrust_N`,
/// `controller_model.payload_mass_kg`, `attachment.below_cm_m`.
/// See Experiment::OptionalConfig.
toml::table OptionalClosedLoopTable();

/// Parses the closed-loop tables of `table`; `scenario` supplies the true plant
/// (the default controller model). Appends every problem to `problems`.
ClosedLoopConfig ParseClosedLoop(const toml::table& table, const ScenarioConfig& scenario,
                                 std::vector<std::string>* problems);

}  // namespace slung::experiments

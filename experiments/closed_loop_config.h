#pragma once

#include <string>
#include <vector>

#include "toml_config.h"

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

/// [controller], [estimator], [attitude], [controller_model] and [path] with
/// Sec. V defaults (Table 2 gains, Table 3 path per docs/equations.md §11), and the lab
/// tables of DefaultLabTables (all off).
toml::table DefaultClosedLoopTable();

/// Parses the closed-loop tables of `table`; `scenario` supplies the true plant
/// (the default controller model). Appends every problem to `problems`.
ClosedLoopConfig ParseClosedLoop(const toml::table& table, const ScenarioConfig& scenario,
                                 std::vector<std::string>* problems);

}  // namespace slung::experiments

#pragma once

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

/// The closed-loop keys without a default: `controller.weights` (absent:
/// a_j = 1/N) and `controller_model.payload_mass_kg` (absent: the true
/// payload.mass_kg). See Experiment::OptionalConfig.
toml::table OptionalClosedLoopTable();

/// Parses the closed-loop tables of `table`; `scenario` supplies the true plant
/// (the default controller model). Appends every problem to `problems`.
ClosedLoopConfig ParseClosedLoop(const toml::table& table, const ScenarioConfig& scenario,
                                 std::vector<std::string>* problems);

}  // namespace slung::experiments

namespace slung::experiments::schema {

/// The gains of `[controller]` (Table 2); PathFollowingGains::Validate
/// holds the rules between them.
template <typename Archive>
void Serialize(Archive* a, control::PathFollowingGains* g) {
  a->Visit(Field("K0_Nspm", &g->K0_Nspm, "N*s/m"));
  a->Visit(Field("k_L_per_s", &g->k_L_per_s, "1/s"));
  a->Visit(Field("k_v_per_s", &g->k_v_per_s, "1/s"));
  a->Visit(Field("k_p_per_s", &g->k_p_per_s, "1/s"));
  a->Visit(Field("k_r1", &g->k_r1, "1/s"));
  a->Visit(Field("k_Omega", &g->k_Omega, "N*m*s/rad"));
  a->Visit(Field("k_r_per_s", &g->k_r_per_s, "1/s"));
  a->Visit(Field("k_r2", &g->k_r2, "1/(m*s)"));
  a->Visit(Field("lambda_1_per_s", &g->lambda_1_per_s, "1/s"));
  a->Visit(Field("lambda_2_per_s", &g->lambda_2_per_s, "1/s"));
}

/// `[estimator]`: the fields of estimation::UdeEstimatorConfig.
template <typename Archive>
void Serialize(Archive* a, estimation::UdeEstimatorConfig* c) {
  a->Visit(Field("period_s", &c->period_s, "s", Period()));
  a->Visit(Field("lambda_T_per_s", &c->gains.lambda_T_per_s, "1/s", Positive()));
  a->Visit(Field("lambda_R_per_s", &c->gains.lambda_R_per_s, "1/s", Positive()));
  a->Visit(Field("kappa_per_s", &c->gains.kappa_per_s, "1/s", Positive()));
  a->Visit(Field("use_imu", &c->use_imu));
}

}  // namespace slung::experiments::schema

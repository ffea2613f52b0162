#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "toml_config.h"

#include "stability/theorem1.h"
#include "subcommand.h"

namespace slung::experiments {

/// `slung check-gains EXPERIMENT [--config FILE] [--set key=value]... [--json] [--find KEY]`
///
/// Evaluates Theorem 1 (control/stability/theorem1.h) for a path-following
/// experiment's configuration: plant (the controller's model of it), gains
/// ([controller], [estimator]) and the analysis constants of [stability].
/// Prints one row per condition (name, value, required, holds) and the
/// derived quantities; `--json` prints
/// {"conditions": [{"name", "value", "relation", "required", "holds"}, …],
///  "quantities": [{"name", "value", "unit"}, …], "all_hold"}.
/// Exit: 0 all hold, 1 any fails, 64 usage, 65 malformed configuration, 66
/// missing --config file. A failed Eq. (11) condition (e.g. collinear
/// anchors) is a failed row (exit 1), not a configuration error.
///
/// Per-axis gains (Sec. VI's diagonal K_0, k_v, k_r): the theorem has scalar
/// gains, so the row "Theorem 1 scalar gains" fails, and every other row is
/// the worst over the three axes' scalar gains.
///
/// `--find KEY` (a numeric key; an array key is set to the same value in every
/// element) reports the intervals of KEY in which every condition holds, the
/// other keys fixed: a grid of kFindGridPoints values (log-spaced over
/// [x0·1e-4, x0·1e4] for a current value x0 > 0, else over [1e-6, 1e6];
/// linear over (0, 90) for keys ending in `_deg`), then bisection of each
/// interval end to a relative tolerance of kFindRelativeTolerance. Values the
/// configuration refuses count as failing. Exit 0 when an interval is found.
struct CheckGainsOptions {
  std::string experiment;
  std::string config_file;
  std::vector<std::string> sets;
  bool json = false;
  std::string find_key;
};

constexpr int kFindGridPoints = 161;
constexpr double kFindRelativeTolerance = 1e-6;

/// Runs it; returns the exit code.
int RunCheckGains(const CheckGainsOptions& options, std::ostream& out, std::ostream& err);

/// The subcommand: RunCheckGains on stdout and stderr.
class CheckGainsCommand : public Subcommand {
 public:
  std::string name() const override { return "check-gains"; }
  void Add(CLI::App* app) override;
  int Run() override;

 private:
  CheckGainsOptions options_;
};

/// Theorem 1 for an effective configuration. Configuration problems (other
/// than Eq. (11), which become rows) are appended to `problems`; when there
/// are any, nothing is evaluated and the report is empty.
control::stability::Theorem1Report CheckGains(const toml::table& config,
                                              std::vector<std::string>* problems);

/// One interval of the search.
struct FeasibleInterval {
  double lower = 0.0, upper = 0.0;
  bool lower_at_search_limit = false, upper_at_search_limit = false;
};

/// The search of --find on a predicate: `grid` (increasing) is scanned, each
/// maximal run of holding points is one interval, and each end that is not a
/// grid end is bisected (geometrically when `log_scale`) between the last
/// holding and the first failing point until their ratio (or difference,
/// relative to the point) is below `relative_tolerance`. The ends returned
/// are holding points.
std::vector<FeasibleInterval> FindFeasibleIntervals(const std::function<bool(double)>& holds,
                                                    const std::vector<double>& grid, bool log_scale,
                                                    double relative_tolerance);

}  // namespace slung::experiments

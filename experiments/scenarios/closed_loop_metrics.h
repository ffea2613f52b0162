#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagram.h"
#include "diagram_builder.h"
#include "hdf5_file.h"
#include "simulator.h"
#include "vector_log_sink.h"

namespace slung::experiments {

/// One /summary metric: a scalar with units, written by the run itself so that
/// scripts and campaigns read it instead of recomputing it from the logs.
struct Metric {
  std::string name;
  double value;
  std::string units;
  std::string description;
};

/// A recorded signal: sample times and one column per sample.
struct Trace {
  std::vector<double> t_s;
  Eigen::MatrixXd values;
  int samples() const { return static_cast<int>(t_s.size()); }
};

/// In-memory recorders of the signals the /summary metrics need, keyed by
/// name. They do not depend on the [log] selection, so a campaign run that
/// keeps almost nothing in its file still gets every metric. Each sink samples
/// at a period the closed loop already has events at, so it adds no
/// integrator stop.
class MetricSinks {
 public:
  /// Adds a sink named `name` recording `port` every `period_s`.
  void Add(const std::string& name, const OutputPort& port, double period_s, DiagramBuilder* builder);
  /// The recorded traces of a finished run, keyed by name.
  std::map<std::string, Trace> Read(const Diagram& diagram, const Context& root) const;

 private:
  std::map<std::string, const VectorLogSink*> sinks_;
};

/// Mean of ‖column‖ over samples with t0 <= t < t1 (NaN when none).
double MeanNormOver(const Trace& trace, double t0_s, double t1_s);
/// Max of ‖column‖ over samples with t0 <= t < t1 (NaN when none).
double MaxNormOver(const Trace& trace, double t0_s, double t1_s);
/// ‖mean over samples with t >= t_end − window of (a − b)‖ (NaN when none).
double FinalMeanErrorNorm(const Trace& a, const Trace& b, int row0, int rows, double window_s);
/// The times at which a 1-row trace (e.g. the active segment) changed value.
std::vector<double> ChangeTimes(const Trace& trace);

/// Metrics every closed-loop run has, from the traces "delta_T_hat",
/// "delta_T_true", "delta_R_hat", "delta_R_true", "delta_perp_hat",
/// "delta_perp_true", "cable_tension", "cable_tip", "torque",
/// "tilt_saturated", "thrust_saturated": final estimation errors (norm of the
/// mean error over the last 5 s; Δ_⊥ the worst quad), tension extremes and
/// the time with a slack cable, cable-tip maxima, the time with a saturated
/// quad, the torque peak, and the integrator's cost.
std::vector<Metric> CommonClosedLoopMetrics(const std::map<std::string, Trace>& traces, int num_quads,
                                            const SimulatorStatistics& statistics);

/// Writes every metric as the scalar dataset /summary/<name> (attributes
/// `units`, `description`).
void WriteSummary(const std::vector<Metric>& metrics, RecordSink* file);

}  // namespace slung::experiments

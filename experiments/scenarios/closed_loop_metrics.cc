#include "closed_loop_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slung::experiments {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kFinalWindow_s = 5.0;
constexpr double kAll = -std::numeric_limits<double>::infinity();

const Trace& Get(const std::map<std::string, Trace>& traces, const std::string& name) {
  static const Trace kEmpty;
  const auto it = traces.find(name);
  return it == traces.end() ? kEmpty : it->second;
}

double SamplePeriod(const Trace& trace) {
  return trace.samples() >= 2 ? trace.t_s[1] - trace.t_s[0] : 0.0;
}

// Time during which any of the trace's rows satisfies `active`, as samples × period.
template <typename Pred>
double ActiveTime(const Trace& trace, Pred active) {
  long count = 0;
  for (int k = 0; k < trace.samples(); ++k) {
    bool any = false;
    for (int i = 0; i < trace.values.rows(); ++i) any = any || active(trace.values(i, k));
    count += any ? 1 : 0;
  }
  return static_cast<double>(count) * SamplePeriod(trace);
}

// Max over samples and over groups of `width` rows of the group's norm.
double MaxBlockNorm(const Trace& trace, int width, double t0_s) {
  double worst = kNaN;
  for (int k = 0; k < trace.samples(); ++k) {
    if (trace.t_s[k] < t0_s) continue;
    for (int j = 0; j + width <= trace.values.rows(); j += width) {
      const double v = trace.values.col(k).segment(j, width).norm();
      worst = std::isnan(worst) ? v : std::max(worst, v);
    }
  }
  return worst;
}
}  // namespace

void MetricSinks::Add(const std::string& name, const OutputPort& port, double period_s,
                      DiagramBuilder* builder) {
  auto& sink = builder->AddSystem<VectorLogSink>("metrics_" + name, port.size(), period_s);
  builder->Connect(port, sink.get_input_port(0));
  sinks_[name] = &sink;
}

std::map<std::string, Trace> MetricSinks::Read(const Diagram& diagram, const Context& root) const {
  std::map<std::string, Trace> traces;
  for (const auto& [name, sink] : sinks_) {
    const VectorLog& log = sink->GetLog(diagram.GetSubsystemContext(*sink, root));
    traces[name] = Trace{log.times_s(), log.data()};
  }
  return traces;
}

double MeanNormOver(const Trace& trace, double t0_s, double t1_s) {
  double sum = 0.0;
  long count = 0;
  for (int k = 0; k < trace.samples(); ++k) {
    if (trace.t_s[k] >= t0_s && trace.t_s[k] < t1_s) {
      sum += trace.values.col(k).norm();
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : kNaN;
}

double MaxNormOver(const Trace& trace, double t0_s, double t1_s) {
  double worst = kNaN;
  for (int k = 0; k < trace.samples(); ++k) {
    if (trace.t_s[k] >= t0_s && trace.t_s[k] < t1_s) {
      const double v = trace.values.col(k).norm();
      worst = std::isnan(worst) ? v : std::max(worst, v);
    }
  }
  return worst;
}

double FinalMeanErrorNorm(const Trace& a, const Trace& b, int row0, int rows, double window_s) {
  const int n = std::min(a.samples(), b.samples());
  if (n == 0) return kNaN;
  const double t_from = a.t_s[n - 1] - window_s;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(rows);
  long count = 0;
  for (int k = 0; k < n; ++k) {
    if (a.t_s[k] < t_from) continue;
    sum += a.values.col(k).segment(row0, rows) - b.values.col(k).segment(row0, rows);
    ++count;
  }
  return (sum / static_cast<double>(count)).norm();
}

std::vector<double> ChangeTimes(const Trace& trace) {
  std::vector<double> times;
  for (int k = 1; k < trace.samples(); ++k) {
    if (trace.values(0, k) != trace.values(0, k - 1)) times.push_back(trace.t_s[k]);
  }
  return times;
}

std::vector<Metric> CommonClosedLoopMetrics(const std::map<std::string, Trace>& traces, int num_quads,
                                            const SimulatorStatistics& statistics) {
  std::vector<Metric> m;
  const Trace& dT = Get(traces, "delta_T_hat");
  const Trace& dR = Get(traces, "delta_R_hat");
  const Trace& dP = Get(traces, "delta_perp_hat");
  m.push_back({"final_delta_T_error_N",
               FinalMeanErrorNorm(dT, Get(traces, "delta_T_true"), 0, 3, kFinalWindow_s), "N",
               "norm of the mean of (Delta_T_hat - Delta_T) over the last 5 s, F_I"});
  m.push_back({"final_delta_R_error_Nm",
               FinalMeanErrorNorm(dR, Get(traces, "delta_R_true"), 0, 3, kFinalWindow_s), "N m",
               "norm of the mean of (Delta_R_hat - Delta_R) over the last 5 s, F_P"});
  double worst_perp = kNaN;
  for (int j = 0; j < num_quads; ++j) {
    const double e = FinalMeanErrorNorm(dP, Get(traces, "delta_perp_true"), 3 * j, 3, kFinalWindow_s);
    worst_perp = std::isnan(worst_perp) ? e : std::max(worst_perp, e);
  }
  m.push_back({"final_delta_perp_error_N", worst_perp, "N",
               "largest over quads of the norm of the mean of (Delta_perp_j_hat - Delta_perp_j) over the last 5 s, F_I"});

  const Trace& tension = Get(traces, "cable_tension");
  const bool has_tension = tension.samples() > 0;
  m.push_back({"min_tension_N", has_tension ? tension.values.minCoeff() : kNaN, "N",
               "smallest cable tension over the run and the cables"});
  m.push_back({"max_tension_N", has_tension ? tension.values.maxCoeff() : kNaN, "N",
               "largest cable tension over the run and the cables"});
  m.push_back({"time_slack_s", ActiveTime(tension, [](double v) { return v <= 0.0; }), "s",
               "time with at least one slack cable (tension 0), plant log samples x period"});
  const Trace& tip = Get(traces, "cable_tip");
  m.push_back({"max_cable_tip_m", MaxBlockNorm(tip, 2, kAll), "m", "largest |r_j| over the run"});
  const double t_end = tip.samples() > 0 ? tip.t_s.back() : kNaN;
  m.push_back({"max_cable_tip_last10s_m", MaxBlockNorm(tip, 2, t_end - 10.0), "m",
               "largest |r_j| over the last 10 s"});
  m.push_back({"max_torque_Nm", MaxBlockNorm(Get(traces, "torque"), 3, kAll), "N m",
               "largest |tau_j| at the controller samples"});
  const Trace& tilt = Get(traces, "tilt_saturated");
  const Trace& thrust = Get(traces, "thrust_saturated");
  Trace either = tilt;
  if (thrust.samples() == tilt.samples() && tilt.samples() > 0) either.values += thrust.values;
  m.push_back({"time_saturated_s", ActiveTime(either, [](double v) { return v > 0.0; }), "s",
               "time with a quad at its tilt or thrust limit, inner-loop samples x period"});
  m.push_back({"rhs_evaluations", static_cast<double>(statistics.rhs_evaluations), "1",
               "right-hand-side evaluations of the integrator"});
  m.push_back({"steps", static_cast<double>(statistics.steps), "1", "integrator steps"});
  m.push_back({"wall_time_s", statistics.wall_time_s, "s",
               "wall time of the simulation (not reproducible: differs between runs)"});
  return m;
}

void WriteSummary(const std::vector<Metric>& metrics, RecordSink* file) {
  for (const Metric& metric : metrics) {
    file->WriteScalar("/summary/" + metric.name, metric.value, metric.units, metric.description);
  }
}

}  // namespace slung::experiments

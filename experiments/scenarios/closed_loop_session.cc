#include "closed_loop_session.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "outer_loop_registry.h"
#include "run_command.h"

namespace slung::experiments {

namespace {
Eigen::VectorXd Flat(const control::OuterLoop::Command& c, bool yaw) {
  const int n = static_cast<int>(c.f_v_I_N.size());
  Eigen::VectorXd v(yaw ? 4 * n : 3 * n);
  for (int j = 0; j < n; ++j) v.segment<3>(3 * j) = c.f_v_I_N[j];
  if (yaw) v.tail(n) = c.quad_yaw_rad;
  return v;
}
}  // namespace

ClosedLoopSession::ClosedLoopSession(const Experiment& experiment, const toml::table& config,
                                     SessionOptions options)
    : experiment_(dynamic_cast<const ClosedLoopExperiment*>(&experiment)), config_(config),
      options_(std::move(options)) {
  if (experiment_ == nullptr) {
    throw std::invalid_argument("slung.env steps a closed-loop experiment (sec5, sec6-*); '" + experiment.name() +
                                "' is not one");
  }
  const std::string type = config_["controller"]["type"].value_or(std::string(OuterLoopRegistry::kDefaultType));
  if (type != OuterLoopRegistry::kDefaultType) {
    throw std::invalid_argument("controller.type = \"" + type + "\": slung.env acts on the paper's outer loop; "
                                "use controller.type = \"path-following\"");
  }
  RegisterActionOuterLoop();
  if (!options_.out.empty()) {
    file_ = std::make_shared<Hdf5File>(options_.out, options_.force);
    WriteRunHeader(*file_, experiment, config_, options_.command_line);
  }
  ActionOuterLoopParams params;
  params.mode = options_.mode;
  params.yaw = options_.yaw;
  run_ = experiment_->Prepare(config_, file_, "env-action", params);
  loop_ = dynamic_cast<ActionOuterLoop*>(run_->loop.controller);
  if (loop_ == nullptr) throw std::logic_error("ClosedLoopSession: the outer loop is not env-action's");
  num_quads_ = loop_->num_quads();
  ClosedLoopRun* r = run_.get();
  run_->simulator->set_monitor([r](const Context& c, std::string* reason) { return r->Check(c, reason); });
  if (file_) file_->Flush();  // the skeleton, as `slung run` writes it
  last_.applied_command = Eigen::VectorXd::Zero(action_size());
  Sample(run_->simulator->AdvanceToBeforeEvents(std::min(UpdateTime(0), t_final_s())), false);
}

ClosedLoopSession::~ClosedLoopSession() {
  if (!file_ || finished_) return;
  try {
    file_->Close("interrupted");  // the episode was left before its end
  } catch (const std::exception&) {
  }
}

double ClosedLoopSession::UpdateTime(long k) const {
  // As the Simulator schedules periodic events: offset + k·period, never accumulated.
  return run_->closed_loop.controller.offset_s + static_cast<double>(k) * loop_->period_s();
}

double ClosedLoopSession::hover_force_N() const {
  const plant::SlungLoadDescription& d = run_->scenario.description;
  double f = 0.0;
  for (int j = 0; j < d.num_quads(); ++j) f = std::max(f, d.HoverThrust(j));
  return f;
}

const StepResult& ClosedLoopSession::Step(const Eigen::VectorXd& action) {
  if (done()) throw std::logic_error("the episode has ended (status: " + last_.status + "); call reset()");
  if (!action.allFinite()) throw std::invalid_argument("the action has a NaN or infinite value");
  Context& root = run_->simulator->get_mutable_context();
  loop_->FixAction(&run_->loop.diagram->GetMutableSubsystemContext(*loop_, &root), action);
  last_.reward = 0.0;
  last_.terms.clear();
  last_.applied_command = Flat(loop_->Applied(paper_, action), options_.yaw);
  const double t_next = UpdateTime(k_ + 1);
  const double t_final = t_final_s();
  if (t_next < t_final * (1.0 - 1e-12)) {
    ++k_;
    Sample(run_->simulator->AdvanceToBeforeEvents(t_next), false);
  } else {
    Sample(run_->simulator->AdvanceTo(t_final), t_next <= t_final * (1.0 + 1e-12));
  }
  if (!last_.terminated) Reward(action);
  return last_;
}

void ClosedLoopSession::Sample(const SimulatorStatus& result, bool updated) {
  const Context& root = run_->simulator->get_context();
  last_.time_s = root.get_time();
  last_.status = RunStatusOf(result);
  last_.terminated = result.outcome != SimulatorStatus::Outcome::kReachedBoundaryTime;
  last_.truncated = !last_.terminated && last_.time_s >= t_final_s();
  if (!last_.terminated) {
    try {
      const Context& c = run_->loop.diagram->GetSubsystemContext(*loop_, root);
      if (updated) {
        Observe(loop_->sample(c));  // t_final_s is an update time: its events ran
      } else {
        // The update at this instant, computed on the pre-update context it will see.
        DiscreteValues next = c.CopyDiscreteValues();
        loop_->periodic_events().front().update(c, &next);
        Observe(next.get_mutable(loop_->sample_index()));
      }
    } catch (const std::exception& e) {
      last_.terminated = true;
      last_.truncated = false;
      last_.status = std::string("failed: ") + e.what();
    }
  }
  if (done()) Finish();
}

void ClosedLoopSession::Observe(const ActionOuterLoop::Sample& s) {
  const int m = static_cast<int>(s.measurement.size());
  Eigen::VectorXd& o = last_.observation;
  o.resize(observation_size());
  o.head(m) = s.measurement;
  const control::OuterLoop::Report& r = s.report;
  o.segment<3>(m) = s.measurement.segment<3>(0) - r.e_p_I_m;
  o.segment<3>(m + 3) = s.measurement.segment<3>(3) - r.e_v_I_mps;
  o(m + 6) = r.payload_yaw_command_rad;
  o.segment<3>(m + 7) = r.e_p_I_m;
  o.segment<3>(m + 10) = r.e_v_I_mps;
  o.segment<3>(m + 13) = r.e_r;
  last_.segment_index = r.segment_index;
  paper_ = s.paper;
  last_.paper_command = Flat(s.paper, options_.yaw);
}

void ClosedLoopSession::Reward(const Eigen::VectorXd& action) {
  const Context& root = run_->simulator->get_context();
  const System& plant = *run_->loop.plant;
  const Context& pc = run_->loop.diagram->GetSubsystemContext(plant, root);
  const Eigen::VectorXd& tension = plant.GetOutputPort("cable_tension").Eval(pc);
  const Eigen::VectorXd& taut = plant.GetOutputPort("cable_taut").Eval(pc);
  const Eigen::VectorXd& o = last_.observation;
  const int m = 18 + 4 * num_quads_;
  const RewardWeights& w = options_.reward;
  std::map<std::string, double>& t = last_.terms;
  t["position"] = o.segment<3>(m + 7).squaredNorm();
  t["velocity"] = o.segment<3>(m + 10).squaredNorm();
  t["attitude"] = o.segment<3>(m + 13).squaredNorm();
  t["effort"] = action.squaredNorm();
  t["slack"] = static_cast<double>((taut.array() < 0.5).count()) / num_quads_;
  t["tension"] = std::isfinite(w.tension_limit_N) ? std::max(0.0, tension.maxCoeff() - w.tension_limit_N) : 0.0;
  last_.reward = -(w.position * t["position"] + w.velocity * t["velocity"] + w.attitude * t["attitude"] +
                   w.effort * t["effort"] + w.slack * t["slack"] + w.tension * t["tension"]);
}

void ClosedLoopSession::Finish() {
  if (finished_) return;
  finished_ = true;
  if (!file_) return;
  if (file_->write_error().empty()) experiment_->WriteRunSummary(*run_, config_, file_.get());
  file_->Close(last_.status);
}

}  // namespace slung::experiments

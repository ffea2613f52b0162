#include "run_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slung::experiments {

namespace {
constexpr double kQuaternionTolerance = 1e-6;
constexpr double kConstraintTolerance_m = 1e-6;
constexpr double kConstraintFatal_m = 1e-3;
constexpr double kNearHorizontalRatio = 0.95;
constexpr double kSaturationDuration_s = 0.5;
enum Index { kQuaternion, kConstraint, kHorizontal, kTension, kSaturation };
}  // namespace

struct RunDiagnostics::Condition {
  std::string name;
  bool active = false;
  double worst = 0.0;
  int onsets = 0;
  TimeSeriesSink* t = nullptr;
  TimeSeriesSink* value = nullptr;
  TimeSeriesSink* flag = nullptr;
};

RunDiagnostics::RunDiagnostics(const Diagram& diagram, const plant::SlungLoadPlantBase& plant,
                               const System* tracker, std::shared_ptr<RecordSink> file)
    : diagram_(diagram),
      plant_(plant),
      tracker_(tracker),
      file_(std::move(file)),
      cable_vector_port_(plant.GetOutputPort("cable_vector")),
      cable_taut_port_(plant.GetOutputPort("cable_taut")),
      tension_signed_port_(plant.HasOutputPort("cable_tension_signed")
                               ? &plant.GetOutputPort("cable_tension_signed")
                               : nullptr),
      saturated_port_(tracker && tracker->HasOutputPort("thrust_saturated")
                          ? &tracker->GetOutputPort("thrust_saturated")
                          : nullptr) {
  const std::pair<const char*, SignalInfo> specs[] = {
      {"quaternion_drift", SignalInfo{{}, "1", "", "max |norm(q) - 1| over payload and quads"}},
      {"constraint_violation", SignalInfo{{}, "m", "", "max ||L_j| - l_j| over taut cables"}},
      {"cable_near_horizontal", SignalInfo{{}, "1", "", "max |r_j| / l_j"}},
      {"negative_tension", SignalInfo{{}, "N", "", "min signed cable tension (reduced model)"}},
      {"thrust_saturation", SignalInfo{{}, "s", "", "time the thrust limit has been active"}}};
  for (const auto& [name, info] : specs) {
    auto c = std::make_unique<Condition>();
    c->name = name;
    if (file_) {
      const std::string g = std::string("/diag/") + name;
      c->t = &file_->CreateTimeSeries(g + "/t", SignalInfo{{}, "s", "", "time of onset or clear"}, g + "/t");
      c->value = &file_->CreateTimeSeries(g + "/value", info, g + "/t");
      c->flag = &file_->CreateTimeSeries(
          g + "/active", SignalInfo{{}, "1", "", "1 at onset, 0 when cleared (value = worst)"}, g + "/t");
    }
    conditions_.push_back(std::move(c));
  }
}

RunDiagnostics::~RunDiagnostics() = default;

int RunDiagnostics::onsets(const std::string& name) const {
  for (const auto& c : conditions_) {
    if (c->name == name) return c->onsets;
  }
  return 0;
}

void RunDiagnostics::Update(Condition* c, bool now, double t, double value) {
  if (now) c->worst = c->active ? std::max(c->worst, value) : value;
  if (now == c->active) return;
  c->active = now;
  if (now) ++c->onsets;
  if (c->t) {
    c->t->Append(t);
    c->value->Append(now ? value : c->worst);
    c->flag->Append(now ? 1.0 : 0.0);
  }
}

bool RunDiagnostics::Check(const Context& root, std::string* reason) {
  const double t = root.get_time();
  const Context& pc = diagram_.GetSubsystemContext(plant_, root);
  // The state-only conditions repeat exactly at an unchanged state (a check
  // after the discrete updates of the instant just checked), and Update is
  // idempotent for a repeated (t, value): skip them.
  if (!snapshot_.Unchanged(pc)) CheckStateConditions(pc, t);

  if (tension_signed_port_ != nullptr) {
    const double min_tension = tension_signed_port_->Eval(pc).minCoeff();
    Update(conditions_[kTension].get(), min_tension < 0.0, t, -min_tension);
  }

  if (saturated_port_ != nullptr) {
    const Context& tc = diagram_.GetSubsystemContext(*tracker_, root);
    const bool saturated = saturated_port_->Eval(tc).maxCoeff() > 0.5;
    if (!saturated) saturated_since_s_ = -1.0;
    if (saturated && saturated_since_s_ < 0.0) saturated_since_s_ = t;
    const double duration = saturated ? t - saturated_since_s_ : 0.0;
    Update(conditions_[kSaturation].get(), duration > kSaturationDuration_s, t, duration);
  }

  if (violation_m_ > kConstraintFatal_m) {
    *reason = "the rope constraint of cable " + std::to_string(worst_cable_ + 1) +
              " is violated by " + std::to_string(violation_m_) + " m (tolerance " +
              std::to_string(kConstraintFatal_m) + " m)";
    return false;
  }
  return true;
}

void RunDiagnostics::CheckStateConditions(const Context& pc, double t) {
  const plant::SlungLoadState& s = plant_.EvalState(pc);
  const int n = plant_.num_quads();

  double drift = std::abs(s.q_IP.norm() - 1.0);
  for (const auto& q : s.q_Ij) drift = std::max(drift, std::abs(q.norm() - 1.0));
  Update(conditions_[kQuaternion].get(), drift > kQuaternionTolerance, t, drift);

  const Eigen::VectorXd& L = cable_vector_port_.Eval(pc);
  const Eigen::VectorXd& taut = cable_taut_port_.Eval(pc);
  double violation = 0.0, ratio = 0.0;
  int worst_cable = 0;
  for (int j = 0; j < n; ++j) {
    const double l = plant_.description().quads[j].cable_length_m;
    if (taut(j) > 0.5 && plant_.description().cable_model == plant::CableModel::kInextensible) {
      const double v = std::abs(L.segment<3>(3 * j).norm() - l);
      if (v > violation) {
        violation = v;
        worst_cable = j;
      }
    }
    ratio = std::max(ratio, s.cable_tip_I_m[j].norm() / l);
  }
  Update(conditions_[kConstraint].get(), violation > kConstraintTolerance_m, t, violation);
  Update(conditions_[kHorizontal].get(), ratio > kNearHorizontalRatio, t, ratio);
  violation_m_ = violation;
  worst_cable_ = worst_cable;
}

}  // namespace slung::experiments

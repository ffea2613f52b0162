#include "disturbance_source.h"

#include <cmath>
#include <stdexcept>

#include "slung_load_signals.h"
#include "text_format.h"

namespace slung::plant {

DisturbanceProfile DisturbanceProfile::Table4(int num_quads) {
  DisturbanceProfile p;
  p.payload_force_I_N = {0.2, -0.1, 0.3};  // docs/equations.md erratum 16: N, not m.
  p.payload_torque_P_Nm = {-0.3, 0.25, 0.2};
  const Eigen::Vector3d quad[3] = {{0.1, 0.2, 0.3}, {-0.1, -0.1, 0.25}, {-0.3, 0.3, -0.15}};
  for (int j = 0; j < num_quads; ++j) {
    p.quad_force_I_N.push_back(j < 3 ? quad[j] : Eigen::Vector3d::Zero());
  }
  p.sinusoid_on_s = 38.0;
  p.sinusoid_off_s = 48.0;
  p.payload_force_amplitude_N = 0.2;
  p.payload_force_frequency_radps = 0.4;
  p.payload_torque_amplitude_Nm = 0.1;
  p.payload_torque_frequency_radps = 0.2;
  p.quad_force_amplitude_N = 0.2;
  p.quad_force_frequency_radps = 0.4;
  p.gust_force_I_N = {0.0, 5.0, 0.0};
  p.gust_on_s = 68.0;
  p.gust_off_s = 73.0;
  return p;
}

DisturbanceProfile DisturbanceProfile::None(int num_quads) {
  DisturbanceProfile p;
  p.quad_force_I_N.assign(num_quads, Eigen::Vector3d::Zero());
  return p;
}

std::vector<std::string> DisturbanceProfile::Validate() const {
  std::vector<std::string> problems;
  if (sinusoid_off_s < sinusoid_on_s) {
    problems.push_back("sinusoid_off_s: = " + FormatNumber(sinusoid_off_s) +
                       " s is before sinusoid_on_s = " + FormatNumber(sinusoid_on_s) + " s");
  }
  if (gust_off_s < gust_on_s) {
    problems.push_back("gust_off_s: = " + FormatNumber(gust_off_s) + " s is before gust_on_s = " +
                       FormatNumber(gust_on_s) + " s");
  }
  return problems;
}

namespace {
DisturbanceProfile Checked(DisturbanceProfile profile) {
  const std::vector<std::string> problems = profile.Validate();
  if (!problems.empty()) throw std::invalid_argument("DisturbanceSource: " + problems.front());
  return profile;
}
}  // namespace

DisturbanceSource::DisturbanceSource(std::string name, DisturbanceProfile profile)
    : LeafSystem(std::move(name)),
      profile_(Checked(std::move(profile))),
      num_quads_(static_cast<int>(profile_.quad_force_I_N.size())) {
  const int n = num_quads_;
  DeclareInputPort("noise", SignalInfo{{3 + 3 * n}, "N", plant::signals::kInertialFrame,
                                       "payload force noise, then per-quad force noise"});
  // The three outputs share one evaluation of the deterministic part.
  deterministic_ = DeclareCacheEntry(
      "deterministic disturbance",
      Deterministic{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                    std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero())},
      [this](const Context& c, Deterministic* d) {
        CalcDeterministic(c, &d->payload_force_I_N, &d->payload_torque_P_Nm, &d->quad_force_I_N);
      });
  DeclareOutputPort(
      "payload_force", plant::signals::PayloadDisturbanceForce(),
      [this](const Context& c, Eigen::VectorXd* y) {
        *y = deterministic_.Eval(c).payload_force_I_N + EvalInput(c, 0).head<3>();
      });
  DeclareOutputPort(
      "payload_torque", plant::signals::PayloadDisturbanceTorque(),
      [this](const Context& c, Eigen::VectorXd* y) { *y = deterministic_.Eval(c).payload_torque_P_Nm; },
      Feedthrough::kStateOnly);
  DeclareOutputPort(
      "quad_force", plant::signals::QuadDisturbanceForce(n),
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const std::vector<Eigen::Vector3d>& q = deterministic_.Eval(c).quad_force_I_N;
        const Eigen::VectorXd& noise = EvalInput(c, 0);
        for (int j = 0; j < n; ++j) y->segment<3>(3 * j) = q[j] + noise.segment<3>(3 + 3 * j);
      });
  // The windows' state, switched by the witness handlers at the window edges
  // (default: their state at t = 0).
  auto active = [](double on, double off) { return 0.0 >= on && 0.0 < off; };
  windows_ = DeclareAbstractState(Windows{active(profile_.sinusoid_on_s, profile_.sinusoid_off_s),
                                          active(profile_.gust_on_s, profile_.gust_off_s)});
  const std::pair<bool Windows::*, std::pair<double, double>> windows[] = {
      {&Windows::sinusoids_on, {profile_.sinusoid_on_s, profile_.sinusoid_off_s}},
      {&Windows::gust_on, {profile_.gust_on_s, profile_.gust_off_s}}};
  for (const auto& [field, edges] : windows) {
    if (!(edges.second > edges.first)) continue;  // empty window
    for (const double edge : {edges.first, edges.second}) {
      if (!(edge > 0.0)) continue;
      const bool open = edge == edges.first;
      DeclareWitnessFunction(WitnessFunction{
          "disturbance window edge at t = " + FormatNumber(edge) + " s",
          WitnessDirection::kNegativeThenNonNegative,
          [edge](const Context& c) { return c.get_time() - edge; },
          [this, f = field, open](Context* c) { c->get_mutable_abstract_state(windows_).*f = open; }});
    }
  }
}

void DisturbanceSource::CalcDeterministic(const Context& context, Eigen::Vector3d* payload_force_I_N,
                                          Eigen::Vector3d* payload_torque_P_Nm,
                                          std::vector<Eigen::Vector3d>* quad_force_I_N) const {
  const DisturbanceProfile& p = profile_;
  const double t = context.get_time();
  const Windows& window = context.get_abstract_state(windows_);
  const Eigen::Vector3d ones = Eigen::Vector3d::Ones();
  *payload_force_I_N = p.payload_force_I_N;
  *payload_torque_P_Nm = p.payload_torque_P_Nm;
  *quad_force_I_N = p.quad_force_I_N;
  if (window.sinusoids_on) {
    *payload_force_I_N += p.payload_force_amplitude_N * std::sin(p.payload_force_frequency_radps * t) * ones;
    *payload_torque_P_Nm +=
        p.payload_torque_amplitude_Nm * std::sin(p.payload_torque_frequency_radps * t) * ones;
    for (int j = 0; j < num_quads_; ++j) {
      const double phase = 2.0 * M_PI * j / num_quads_;
      (*quad_force_I_N)[j] +=
          p.quad_force_amplitude_N * std::sin(p.quad_force_frequency_radps * t + phase) * ones;
    }
  }
  if (window.gust_on) *payload_force_I_N += p.gust_force_I_N;
}

}  // namespace slung::plant

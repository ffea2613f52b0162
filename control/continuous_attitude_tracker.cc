#include "continuous_attitude_tracker.h"

#include "attitude_reference.h"
#include "slung_load_signals.h"
#include "so3.h"

namespace slung::control {

using math::MatrixToRowMajor;
using math::RotationFromWxyz;

ContinuousAttitudeTracker::ContinuousAttitudeTracker(std::string name,
                                                     plant::SlungLoadDescription model,
                                                     AttitudeTrackerConfig config)
    : AttitudeTrackerBase(std::move(name), std::move(model), std::move(config)) {
  const int n = num_quads();
  quads_ = DeclareCacheEntry("reference and law per quad", std::vector<Quad>(n),
                             [this](const Context& c, std::vector<Quad>* q) { Calc(c, q); });

  using Fill = std::function<void(const Quad&, Eigen::VectorXd*, int j)>;
  auto out = [&](const std::string& port, SignalInfo info, Fill fill) {
    DeclareOutputPort(port, std::move(info), [this, fill](const Context& c, Eigen::VectorXd* y) {
      const std::vector<Quad>& quads = quads_.Eval(c);
      for (int j = 0; j < num_quads(); ++j) fill(quads[j], y, j);
    });
  };
  out("thrust", plant::signals::Thrust(n),
      [](const Quad& q, Eigen::VectorXd* y, int j) { (*y)(j) = q.thrust_N; });
  out("torque", plant::signals::Torque(n),
      [](const Quad& q, Eigen::VectorXd* y, int j) { y->segment<3>(3 * j) = q.torque; });
  out("attitude_error",
      SignalInfo{{n, 3}, "1", plant::signals::kQuadFrame, "attitude error e_r,j = vee(R~ - R~^T)"},
      [](const Quad& q, Eigen::VectorXd* y, int j) { y->segment<3>(3 * j) = q.e_r; });
  out("desired_angular_velocity",
      SignalInfo{{n, 3}, "rad/s", "F_j,d", "numerically differentiated omega_d,j"},
      [](const Quad& q, Eigen::VectorXd* y, int j) { y->segment<3>(3 * j) = q.w_d; });
  out("desired_attitude",
      SignalInfo{{n, 3, 3}, "1", "F_j,d -> F_I", "desired attitude R_Ij,d, row-major"},
      [](const Quad& q, Eigen::VectorXd* y, int j) { MatrixToRowMajor(q.R_d, y, 9 * j); });
  out("tilt_saturated", SignalInfo{{n}, "1", "", "1 when the tilt limit is active"},
      [](const Quad& q, Eigen::VectorXd* y, int j) { (*y)(j) = q.tilt_saturated ? 1.0 : 0.0; });
  out("thrust_saturated", SignalInfo{{n}, "1", "", "1 when the thrust limit is active"},
      [](const Quad& q, Eigen::VectorXd* y, int j) { (*y)(j) = q.thrust_saturated ? 1.0 : 0.0; });

  previous_ = DeclareAbstractState(Reference{std::vector<Reference::Quad>(n), std::nullopt});
  DeclarePeriodicDiscreteUpdate(this->config().period_s, this->config().offset_s,
                                &ContinuousAttitudeTracker::Update,
                                "stores the outer-loop sample behind the attitude reference");
}

void ContinuousAttitudeTracker::Calc(const Context& context, std::vector<Quad>* quads) const {
  const int n = num_quads();
  const AttitudeLoopInputs::Values u = inputs().Eval(context);
  const Reference& prev = context.get_abstract_state(previous_);
  // AttitudeTracker's cases: no sample yet / first sample (ω_d = ω̇_d = 0), the
  // stored sample itself, a new sample differenced against the stored one.
  const bool no_rate = !u.sample_time.has_value() || !prev.last_sample_time_s.has_value();
  const bool stored = !no_rate && *u.sample_time == *prev.last_sample_time_s;
  const double dt = no_rate ? 0.0 : *u.sample_time - *prev.last_sample_time_s;
  quads->resize(n);
  for (int j = 0; j < n; ++j) {
    Quad& out = (*quads)[j];
    const AttitudeReference a =
        CalcAttitudeReference(u.f_v.segment<3>(3 * j), u.yaw(j), config().max_tilt_rad);
    const Reference::Quad& p = prev.quads[j];
    if (no_rate) {
      out.R_d = a.R_Ij_d;
      out.w_d.setZero();
      out.w_d_dot.setZero();
    } else if (stored) {
      out.R_d = p.R_Ij_d;
      out.w_d = p.w_d_radps;
      out.w_d_dot = p.w_d_dot_radps2;
    } else {
      const Eigen::Vector3d w_new =
          DifferenceDesiredRate(p.R_Ij_d, a.R_Ij_d, dt, config().max_desired_rate_radps);
      out.R_d = a.R_Ij_d;
      out.w_d_dot = (w_new - p.w_d_radps) / dt;
      out.w_d = w_new;
    }
    out.torque = AttitudeTracker::CalcTorque(model().quads[j].inertia_B_kgm2, config().b_r,
                                             config().b_omega, RotationFromWxyz(u.q, 4 * j),
                                             u.w.segment<3>(3 * j), out.R_d, out.w_d, out.w_d_dot,
                                             &out.e_r);
    out.thrust_saturated = a.thrust_N > config().max_thrust_N;
    out.thrust_N = out.thrust_saturated ? config().max_thrust_N : a.thrust_N;
    out.tilt_saturated = a.tilt_saturated;
  }
}

void ContinuousAttitudeTracker::Update(const Context& context, DiscreteValues* next) const {
  const int n = num_quads();
  const std::optional<double> sample_time = inputs().Eval(context).sample_time;
  Reference& prev = next->get_mutable(previous_);
  if (!sample_time || (prev.last_sample_time_s && *sample_time == *prev.last_sample_time_s)) return;
  const std::vector<Quad>& quads = quads_.Eval(context);
  for (int j = 0; j < n; ++j) {
    prev.quads[j] = Reference::Quad{quads[j].R_d, quads[j].w_d, quads[j].w_d_dot};
  }
  prev.last_sample_time_s = *sample_time;
}

}  // namespace slung::control

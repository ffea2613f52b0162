#include "px4_attitude_controller.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "attitude_reference.h"
#include "slung_load_signals.h"
#include "so3.h"
#include "text_format.h"

namespace slung::control {

using math::RotationFromWxyz;

Eigen::Vector3d Px4AttitudeLaw::RateSetpoint(const Eigen::Matrix3d& R_Ij, const Eigen::Matrix3d& R_Ij_d,
                                             Eigen::Vector3d* attitude_error) const {
  Eigen::Quaterniond q_e(Eigen::Matrix3d(R_Ij.transpose() * R_Ij_d));
  if (q_e.w() < 0.0) q_e.coeffs() = -q_e.coeffs();
  const Eigen::Vector3d e = 2.0 * q_e.vec();
  if (attitude_error != nullptr) *attitude_error = e;
  const Eigen::Vector3d w = config.attitude_p_per_s.cwiseProduct(e);
  return w.cwiseMax(-config.max_rate_radps).cwiseMin(config.max_rate_radps);
}

Eigen::Vector3d Px4AttitudeLaw::RateTorque(const Eigen::Vector3d& omega_sp, const Eigen::Vector3d& omega,
                                           const Eigen::Vector3d& omega_prev,
                                           Eigen::Vector3d* integral_Nm) const {
  const Eigen::Vector3d e = omega_sp - omega;
  const Eigen::Vector3d limit = Eigen::Vector3d::Constant(config.rate_integral_limit_Nm);
  *integral_Nm = (*integral_Nm + config.rate_i_Nm_per_rad.cwiseProduct(e) * config.period_s)
                     .cwiseMax(-limit)
                     .cwiseMin(limit);
  return config.rate_p_Nms_per_rad.cwiseProduct(e) + *integral_Nm -
         config.rate_d_Nms2_per_rad.cwiseProduct(omega - omega_prev) / config.period_s;
}

Px4AttitudeController::Px4AttitudeController(std::string name, plant::SlungLoadDescription model,
                                             Px4AttitudeConfig config)
    : LeafSystem(std::move(name)), n_(model.num_quads()), law_{config} {
  const auto& c = law_.config;
  for (const std::string& p : schema::CheckFields(c)) throw std::invalid_argument("Px4AttitudeController: " + p);
  if (!(c.max_tilt_rad > 0.0 && c.max_tilt_rad < 0.5 * M_PI)) {
    throw std::invalid_argument("Px4AttitudeController: max_tilt_rad = " + FormatNumber(c.max_tilt_rad) +
                                "; give a tilt limit in (0, pi/2)");
  }
  if (!(c.max_thrust_N > 0.0)) {
    throw std::invalid_argument("Px4AttitudeController: max_thrust_N = " + FormatNumber(c.max_thrust_N) +
                                "; give a limit > 0 or +inf for none");
  }
  DeclarePorts(model);
  DeclarePeriodicDiscreteUpdate(c.period_s, 0.0, &Px4AttitudeController::Update,
                                "PX4-like attitude P and rate PID");
}

void Px4AttitudeController::DeclarePorts(const plant::SlungLoadDescription& model) {
  const int n = n_;
  namespace s = plant::signals;
  in_ = AttitudeLoopInputs(n, input_port_declarer());

  pid_ = DeclareAbstractState(RatePidState{std::vector<RatePidState::Quad>(n), false});
  Eigen::VectorXd hover(n);
  for (int j = 0; j < n; ++j) {
    hover(j) = model.HoverThrust(j);
  }
  out_.thrust = DeclareStateOutputPort("thrust", s::Thrust(n), hover);
  out_.torque = DeclareStateOutputPort("torque", s::Torque(n));
  out_.attitude_error = DeclareStateOutputPort(
      "attitude_error", SignalInfo{{n, 3}, "rad", s::kQuadFrame, "2 vec(q_e), q_e = q(R^T R_d)"});
  out_.rate_setpoint = DeclareStateOutputPort(
      "rate_setpoint", SignalInfo{{n, 3}, "rad/s", s::kQuadFrame, "rate setpoint omega_sp,j"});
  out_.rate_integral = DeclareStateOutputPort(
      "rate_integral", SignalInfo{{n, 3}, "N*m", s::kQuadFrame, "rate-PID integral I_j"});
  out_.tilt_saturated = DeclareStateOutputPort(
      "tilt_saturated", SignalInfo{{n}, "1", "", "1 when the tilt limit was active"});
  out_.thrust_saturated = DeclareStateOutputPort(
      "thrust_saturated", SignalInfo{{n}, "1", "", "1 when the thrust limit was active"});
}

void Px4AttitudeController::Update(const Context& context, DiscreteValues* next) const {
  const AttitudeLoopInputs::Values u = in_.Eval(context);
  RatePidState& pid = next->get_mutable(pid_);
  DiscreteValues& y = *next;
  const bool first = !pid.started;
  for (int j = 0; j < n_; ++j) {
    const AttitudeReference a =
        CalcAttitudeReference(u.f_v.segment<3>(3 * j), u.yaw(j), law_.config.max_tilt_rad);
    const Eigen::Vector3d omega = u.w.segment<3>(3 * j);
    RatePidState::Quad& q = pid.quads[j];
    const Eigen::Vector3d omega_prev = first ? omega : q.omega_prev_radps;
    Eigen::Vector3d e, integral = q.integral_Nm;
    const Eigen::Vector3d w_sp = law_.RateSetpoint(RotationFromWxyz(u.q, 4 * j), a.R_Ij_d, &e);
    const Eigen::Vector3d tau = law_.RateTorque(w_sp, omega, omega_prev, &integral);
    q.integral_Nm = integral;
    q.omega_prev_radps = omega;
    const bool limited = a.thrust_N > law_.config.max_thrust_N;
    y[out_.thrust](j) = limited ? law_.config.max_thrust_N : a.thrust_N;
    y[out_.torque].segment<3>(3 * j) = tau;
    y[out_.attitude_error].segment<3>(3 * j) = e;
    y[out_.rate_setpoint].segment<3>(3 * j) = w_sp;
    y[out_.rate_integral].segment<3>(3 * j) = integral;
    y[out_.tilt_saturated](j) = a.tilt_saturated ? 1.0 : 0.0;
    y[out_.thrust_saturated](j) = limited ? 1.0 : 0.0;
  }
  pid.started = true;
}

}  // namespace slung::control

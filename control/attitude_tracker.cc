#include "attitude_tracker.h"

#include <cmath>
#include <stdexcept>

#include "attitude_reference.h"
#include "slung_load_signals.h"
#include "so3.h"
#include "text_format.h"

namespace slung::control {

using math::MatrixToRowMajor;
using math::RotationFromWxyz;
using math::Vee;

namespace {

void CheckConfig(const AttitudeTrackerConfig& config, int n) {
  for (const std::string& p : schema::CheckFields(config)) throw std::invalid_argument("AttitudeTracker: " + p);
  if (!(config.max_tilt_rad > 0.0 && config.max_tilt_rad < 0.5 * M_PI)) {
    throw std::invalid_argument("AttitudeTracker: max_tilt_rad = " +
                                FormatNumber(config.max_tilt_rad) +
                                "; give a tilt limit in (0, pi/2)");
  }
  if (!(config.max_thrust_N > 0.0)) {
    throw std::invalid_argument("AttitudeTracker: max_thrust_N = " +
                                FormatNumber(config.max_thrust_N) +
                                "; give a limit > 0 or +inf for none");
  }
  if (!(config.max_desired_rate_radps > 0.0)) {
    throw std::invalid_argument("AttitudeTracker: max_desired_rate_radps = " +
                                FormatNumber(config.max_desired_rate_radps) +
                                "; give a limit > 0 or +inf for none");
  }
  if (!config.initial_thrust_N.empty() && static_cast<int>(config.initial_thrust_N.size()) != n) {
    throw std::invalid_argument("AttitudeTracker: initial_thrust_N has " +
                                std::to_string(config.initial_thrust_N.size()) +
                                " entries for " + std::to_string(n) +
                                " quadrotors; give one per quadrotor or none");
  }
}
}  // namespace

AttitudeTrackerBase::AttitudeTrackerBase(std::string name, plant::SlungLoadDescription model,
                                         AttitudeTrackerConfig config)
    : LeafSystem(std::move(name)),
      n_(model.num_quads()),
      model_(std::move(model)),
      config_(std::move(config)) {
  CheckConfig(config_, n_);
  in_ = AttitudeLoopInputs(n_, input_port_declarer());
}

AttitudeTracker::AttitudeTracker(std::string name, plant::SlungLoadDescription model,
                                 AttitudeTrackerConfig config)
    : AttitudeTrackerBase(std::move(name), std::move(model), std::move(config)) {
  reference_ = DeclareAbstractState(Reference{std::vector<Reference::Quad>(num_quads()), std::nullopt});
  DeclareOutputs();
  DeclarePeriodicDiscreteUpdate(this->config().period_s, this->config().offset_s, &AttitudeTracker::Update,
                                "attitude reference (Eq. 19) and tracker (Eq. 20)");
}

void AttitudeTracker::DeclareOutputs() {
  const int n = num_quads();
  // Before the first update: the configured (or hover) thrust and R_d = I.
  Eigen::VectorXd thrust(n), attitude = Eigen::VectorXd::Zero(9 * n);
  for (int j = 0; j < n; ++j) {
    thrust(j) = config().initial_thrust_N.empty()
                    ? model().HoverThrust(j)
                    : config().initial_thrust_N[j];
    MatrixToRowMajor(Eigen::Matrix3d::Identity(), &attitude, 9 * j);
  }
  namespace sig = plant::signals;
  out_.thrust = DeclareStateOutputPort("thrust", sig::Thrust(n), thrust);
  out_.torque = DeclareStateOutputPort("torque", sig::Torque(n));
  out_.attitude_error = DeclareStateOutputPort(
      "attitude_error",
      SignalInfo{{n, 3}, "1", sig::kQuadFrame, "attitude error e_r,j = vee(R~ - R~^T)"});
  out_.desired_angular_velocity = DeclareStateOutputPort(
      "desired_angular_velocity",
      SignalInfo{{n, 3}, "rad/s", "F_j,d", "numerically differentiated omega_d,j"});
  out_.desired_attitude = DeclareStateOutputPort(
      "desired_attitude",
      SignalInfo{{n, 3, 3}, "1", "F_j,d -> F_I", "desired attitude R_Ij,d, row-major"}, attitude);
  out_.tilt_saturated = DeclareStateOutputPort(
      "tilt_saturated", SignalInfo{{n}, "1", "", "1 when the tilt limit was active"});
  out_.thrust_saturated = DeclareStateOutputPort(
      "thrust_saturated", SignalInfo{{n}, "1", "", "1 when the thrust limit was active"});
}

Eigen::Vector3d AttitudeTracker::CalcTorque(const Eigen::Matrix3d& J, double b_r, double b_omega,
                                            const Eigen::Matrix3d& R, const Eigen::Vector3d& w,
                                            const Eigen::Matrix3d& R_d, const Eigen::Vector3d& w_d,
                                            const Eigen::Vector3d& w_d_dot, Eigen::Vector3d* e_r) {
  const Eigen::Matrix3d Rt = R_d.transpose() * R;
  const Eigen::Vector3d err = Vee(Rt - Rt.transpose());
  const Eigen::Vector3d w_d_body = Rt.transpose() * w_d;
  const Eigen::Vector3d w_tilde = w - w_d_body;
  if (e_r != nullptr) *e_r = err;
  return -b_omega * w_tilde - b_r * err - w_tilde.cross(J * w_tilde) + w.cross(J * w) -
         J * (w_tilde.cross(w_d_body) - Rt.transpose() * w_d_dot);
}

void AttitudeTracker::Update(const Context& context, DiscreteValues* next) const {
  const int n = num_quads();
  const AttitudeLoopInputs::Values u = inputs().Eval(context);

  Reference& ref = next->get_mutable(reference_);
  const bool no_sample_yet = !u.sample_time.has_value();
  const bool first_sample = !ref.last_sample_time_s.has_value();
  const bool new_sample = !no_sample_yet && (first_sample || *u.sample_time != *ref.last_sample_time_s);
  const double dt = first_sample || no_sample_yet ? 0.0 : *u.sample_time - *ref.last_sample_time_s;

  DiscreteValues& y = *next;
  for (int j = 0; j < n; ++j) {
    const AttitudeReference a =
        CalcAttitudeReference(u.f_v.segment<3>(3 * j), u.yaw(j), config().max_tilt_rad);
    Reference::Quad& r = ref.quads[j];
    if (no_sample_yet) {
      r.R_Ij_d = a.R_Ij_d;
      r.w_d_radps.setZero();
      r.w_d_dot_radps2.setZero();
    } else if (new_sample) {
      if (first_sample) {
        r.w_d_radps.setZero();
        r.w_d_dot_radps2.setZero();
      } else {
        const Eigen::Vector3d w_prev = r.w_d_radps;
        r.w_d_radps = DifferenceDesiredRate(r.R_Ij_d, a.R_Ij_d, dt, config().max_desired_rate_radps);
        r.w_d_dot_radps2 = (r.w_d_radps - w_prev) / dt;
      }
      r.R_Ij_d = a.R_Ij_d;
    }
    const Eigen::Matrix3d& R_d = r.R_Ij_d;
    const Eigen::Vector3d& w_d = r.w_d_radps;
    const Eigen::Vector3d& w_d_dot = r.w_d_dot_radps2;
    Eigen::Vector3d e_r;
    const Eigen::Vector3d tau =
        CalcTorque(model().quads[j].inertia_B_kgm2, config().b_r, config().b_omega,
                   RotationFromWxyz(u.q, 4 * j), u.w.segment<3>(3 * j), R_d, w_d, w_d_dot, &e_r);
    const bool thrust_limited = a.thrust_N > config().max_thrust_N;
    y[out_.thrust](j) = thrust_limited ? config().max_thrust_N : a.thrust_N;
    y[out_.torque].segment<3>(3 * j) = tau;
    y[out_.attitude_error].segment<3>(3 * j) = e_r;
    y[out_.desired_angular_velocity].segment<3>(3 * j) = w_d;
    MatrixToRowMajor(R_d, &y[out_.desired_attitude], 9 * j);
    y[out_.tilt_saturated](j) = a.tilt_saturated ? 1.0 : 0.0;
    y[out_.thrust_saturated](j) = thrust_limited ? 1.0 : 0.0;
  }
  if (new_sample) ref.last_sample_time_s = *u.sample_time;
}

}  // namespace slung::control

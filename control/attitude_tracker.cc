#include "attitude_tracker.h"

#include <cmath>
#include <stdexcept>

#include "attitude_reference.h"
#include "slung_load_signals.h"
#include "so3.h"
#include "text_format.h"

namespace slung::control {

using math::LogSO3;
using math::MatrixFromRowMajor;
using math::MatrixToRowMajor;
using math::RotationFromWxyz;
using math::Vee;

namespace {
enum Input { kVirtualForce, kYaw, kSampleTime, kQuadQuaternion, kQuadAngularVelocity };
constexpr int kPerQuad = 15;  // R_d (9), ω_d (3), ω̇_d (3)
}  // namespace

AttitudeTracker::AttitudeTracker(std::string name, plant::SlungLoadDescription model,
                                 AttitudeTrackerConfig config)
    : LeafSystem(std::move(name)),
      n_(model.num_quads()),
      model_(std::move(model)),
      config_(std::move(config)) {
  const int n = n_;
  auto positive = [](const char* field, double v) {
    if (!std::isfinite(v) || v <= 0.0) {
      throw std::invalid_argument(std::string("AttitudeTracker: ") + field + " = " +
                                  FormatNumber(v) + "; it must be finite and > 0");
    }
  };
  positive("b_r", config_.b_r);
  positive("b_omega", config_.b_omega);
  if (!(config_.max_tilt_rad > 0.0 && config_.max_tilt_rad < 0.5 * M_PI)) {
    throw std::invalid_argument("AttitudeTracker: max_tilt_rad = " +
                                FormatNumber(config_.max_tilt_rad) +
                                "; give a tilt limit in (0, pi/2)");
  }
  if (!(config_.max_thrust_N > 0.0)) {
    throw std::invalid_argument("AttitudeTracker: max_thrust_N = " +
                                FormatNumber(config_.max_thrust_N) +
                                "; give a limit > 0 or +inf for none");
  }
  if (!(config_.max_desired_rate_radps > 0.0)) {
    throw std::invalid_argument("AttitudeTracker: max_desired_rate_radps = " +
                                FormatNumber(config_.max_desired_rate_radps) +
                                "; give a limit > 0 or +inf for none");
  }
  if (!config_.initial_thrust_N.empty() && static_cast<int>(config_.initial_thrust_N.size()) != n) {
    throw std::invalid_argument("AttitudeTracker: initial_thrust_N has " +
                                std::to_string(config_.initial_thrust_N.size()) +
                                " entries for " + std::to_string(n) +
                                " quadrotors; give one per quadrotor or none");
  }

  const std::string fI = plant::signals::kInertialFrame;
  DeclareInputPort("virtual_force", SignalInfo{{n, 3}, "N", fI, "virtual control force f_v,j"});
  DeclareInputPort("quad_yaw_command", SignalInfo{{n}, "rad", "", "yaw command psi_j"});
  DeclareInputPort("reference_sample_time",
                   SignalInfo{{1}, "s", "", "time of the outer-loop update behind f_v (-1: none)"});
  DeclareInputPort("quad_quaternion", plant::signals::QuadQuaternion(n));
  DeclareInputPort("quad_angular_velocity", plant::signals::QuadAngularVelocity(n));

  int offset = 0;
  auto out = [&](const std::string& name, SignalInfo info) {
    const int at = offset, size = info.size();
    DeclareOutputPort(
        name, std::move(info),
        [at, size](const Context& c, Eigen::VectorXd* y) {
          *y = c.get_discrete_state(kOutputGroup).segment(at, size);
        },
        Feedthrough::kStateOnly);
    offset += size;
    return at;
  };
  thrust_ = out("thrust", plant::signals::Thrust(n));
  torque_ = out("torque", plant::signals::Torque(n));
  error_ = out("attitude_error",
               SignalInfo{{n, 3}, "1", plant::signals::kQuadFrame, "attitude error e_r,j = vee(R~ - R~^T)"});
  rate_ = out("desired_angular_velocity",
              SignalInfo{{n, 3}, "rad/s", "F_j,d", "numerically differentiated omega_d,j"});
  attitude_ = out("desired_attitude",
                  SignalInfo{{n, 3, 3}, "1", "F_j,d -> F_I", "desired attitude R_Ij,d, row-major"});
  tilt_sat_ = out("tilt_saturated", SignalInfo{{n}, "1", "", "1 when the tilt limit was active"});
  thrust_sat_ =
      out("thrust_saturated", SignalInfo{{n}, "1", "", "1 when the thrust limit was active"});

  Eigen::VectorXd reference = Eigen::VectorXd::Zero(kPerQuad * n + 2);
  for (int j = 0; j < n; ++j) MatrixToRowMajor(Eigen::Matrix3d::Identity(), &reference, kPerQuad * j);
  reference(kPerQuad * n) = -1.0;
  DeclareDiscreteState(reference);
  Eigen::VectorXd outputs = Eigen::VectorXd::Zero(offset);
  for (int j = 0; j < n; ++j) {
    outputs(thrust_ + j) = config_.initial_thrust_N.empty()
                               ? (model_.quads[j].mass_kg + model_.payload_mass_kg / n) *
                                     model_.gravity_mps2
                               : config_.initial_thrust_N[j];
    MatrixToRowMajor(Eigen::Matrix3d::Identity(), &outputs, attitude_ + 9 * j);
  }
  DeclareDiscreteState(outputs);

  DeclarePeriodicDiscreteUpdate(
      config_.period_s, config_.offset_s,
      [this](const Context& c, DiscreteValues* next) { Update(c, next); },
      "attitude reference (Eq. 19) and tracker (Eq. 20)");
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
  const int n = n_;
  const Eigen::VectorXd& f_v = EvalInput(context, kVirtualForce);
  const Eigen::VectorXd& yaw = EvalInput(context, kYaw);
  const double sample_time = EvalInput(context, kSampleTime)(0);
  const Eigen::VectorXd& q = EvalInput(context, kQuadQuaternion);
  const Eigen::VectorXd& w = EvalInput(context, kQuadAngularVelocity);

  Eigen::VectorXd& ref = (*next)[kReferenceGroup];
  const double last_time = ref(kPerQuad * n);
  const double count = ref(kPerQuad * n + 1);
  const bool no_sample_yet = sample_time < 0.0;
  const bool new_sample = !no_sample_yet && (count == 0.0 || sample_time != last_time);
  const double dt = sample_time - last_time;

  Eigen::VectorXd& y = (*next)[kOutputGroup];
  for (int j = 0; j < n; ++j) {
    const AttitudeReference a =
        CalcAttitudeReference(f_v.segment<3>(3 * j), yaw(j), config_.max_tilt_rad);
    const int at = kPerQuad * j;
    if (no_sample_yet) {
      MatrixToRowMajor(a.R_Ij_d, &ref, at);
      ref.segment<6>(at + 9).setZero();
    } else if (new_sample) {
      if (count == 0.0) {
        ref.segment<6>(at + 9).setZero();
      } else {
        const Eigen::Matrix3d R_prev = MatrixFromRowMajor(ref, at);
        const Eigen::Vector3d w_prev = ref.segment<3>(at + 9);
        Eigen::Vector3d w_new = LogSO3(R_prev.transpose() * a.R_Ij_d) / dt;
        if (w_new.norm() > config_.max_desired_rate_radps) {
          w_new *= config_.max_desired_rate_radps / w_new.norm();
        }
        ref.segment<3>(at + 9) = w_new;
        ref.segment<3>(at + 12) = (w_new - w_prev) / dt;
      }
      MatrixToRowMajor(a.R_Ij_d, &ref, at);
    }
    const Eigen::Matrix3d R_d = MatrixFromRowMajor(ref, at);
    const Eigen::Vector3d w_d = ref.segment<3>(at + 9);
    const Eigen::Vector3d w_d_dot = ref.segment<3>(at + 12);
    Eigen::Vector3d e_r;
    const Eigen::Vector3d tau =
        CalcTorque(model_.quads[j].inertia_B_kgm2, config_.b_r, config_.b_omega,
                   RotationFromWxyz(q, 4 * j), w.segment<3>(3 * j), R_d, w_d, w_d_dot, &e_r);
    const bool thrust_limited = a.thrust_N > config_.max_thrust_N;
    y(thrust_ + j) = thrust_limited ? config_.max_thrust_N : a.thrust_N;
    y.segment<3>(torque_ + 3 * j) = tau;
    y.segment<3>(error_ + 3 * j) = e_r;
    y.segment<3>(rate_ + 3 * j) = w_d;
    MatrixToRowMajor(R_d, &y, attitude_ + 9 * j);
    y(tilt_sat_ + j) = a.tilt_saturated ? 1.0 : 0.0;
    y(thrust_sat_ + j) = thrust_limited ? 1.0 : 0.0;
  }
  if (new_sample) {
    ref(kPerQuad * n) = sample_time;
    ref(kPerQuad * n + 1) = count + 1.0;
  }
}

}  // namespace slung::control

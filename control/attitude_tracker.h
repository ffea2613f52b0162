#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "attitude_loop_inputs.h"
#include "attitude_reference.h"
#include "leaf_system.h"
#include "name_value.h"
#include "slung_load_description.h"

namespace slung::control {

/// Options of the inner loop.
struct AttitudeTrackerConfig {
  double period_s = 0.002;  ///< inner-loop period.
  double offset_s = 0.0;
  double b_r = 0.5;         ///< attitude gain b_r, N·m (Table 2).
  double b_omega = 2.0;     ///< rate gain b_ω, N·m·s/rad (Table 2).
  double max_tilt_rad = kDefaultMaxTiltDeg * M_PI / 180.0;  ///< tilt limit of Eq. (19).
  /// Thrust limit f_max (N); +inf means no limit.
  double max_thrust_N = std::numeric_limits<double>::infinity();
  /// Thrust output before the first update (N per quad); empty means the
  /// hover share (m_j + m_p/N) g. It is what a system sampling `thrust` at t = 0
  /// (e.g. UdeEstimator) sees.
  std::vector<double> initial_thrust_N;
  /// Limit on ‖ω_d,j‖ (rad/s) applied to each raw backward difference before
  /// ω̇_d,j is differenced from the limited values; +inf (default) keeps the
  /// paper's raw differences. A step in R_d (e.g. the 90° yaw step at P3)
  /// otherwise gives ω_d = angle/T_s for one outer period (157 rad/s at 100 Hz).
  double max_desired_rate_radps = std::numeric_limits<double>::infinity();

  /// The keys of `[attitude]` that are fields here (the tilt limit is given
  /// there in degrees); the trackers' constructors run these checks too.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Field("period_s", &period_s, "s", schema::Period()));
    a->Visit(schema::Field("b_r", &b_r, "N*m", schema::Positive()));
    a->Visit(schema::Field("b_omega", &b_omega, "N*m*s/rad", schema::Positive()));
  }
};

/// What the two AGAS trackers, AttitudeTracker and ContinuousAttitudeTracker,
/// share: the controller's model (J_j, masses), the validated
/// AttitudeTrackerConfig and the inner-loop inputs (AttitudeLoopInputs, the
/// first ports declared).
class AttitudeTrackerBase : public LeafSystem {
 public:
  const AttitudeTrackerConfig& config() const { return config_; }
  int num_quads() const { return n_; }

  /// What a tracker remembers of the last outer-loop sample (abstract state):
  /// the desired attitude and its differenced rates per quadrotor, and the
  /// sample's time (none before the first sample).
  struct Reference {
    struct Quad {
      Eigen::Matrix3d R_Ij_d = Eigen::Matrix3d::Identity();  ///< desired attitude, F_j,d -> F_I
      Eigen::Vector3d w_d_radps = Eigen::Vector3d::Zero();        ///< ω_d, desired frame
      Eigen::Vector3d w_d_dot_radps2 = Eigen::Vector3d::Zero();   ///< ω̇_d, desired frame
    };
    std::vector<Quad> quads;
    std::optional<double> last_sample_time_s;
  };

 protected:
  /// `model` supplies J_j (and the masses for the default initial thrust).
  /// Throws std::invalid_argument for nonpositive gains, tilt limit outside
  /// (0, 90°), f_max ≤ 0 or a wrong-size initial_thrust_N.
  AttitudeTrackerBase(std::string name, plant::SlungLoadDescription model,
                      AttitudeTrackerConfig config);

  const plant::SlungLoadDescription& model() const { return model_; }
  const AttitudeLoopInputs& inputs() const { return in_; }

 private:
  int n_;
  plant::SlungLoadDescription model_;
  AttitudeTrackerConfig config_;
  AttitudeLoopInputs in_;
};

/// Inner loop: attitude reference Eq. (19) and the AGAS attitude tracker
/// Eq. (20) with erratum 10 (docs/equations.md §9), for each quadrotor j:
///   R̃_j = R_Ij,dᵀ R_Ij, e_r,j = vee(R̃_j − R̃_jᵀ), ω̃_j = ω_j − R̃_jᵀ ω_d,j,
///   τ_j = −b_ω ω̃_j − b_r e_r,j − ω̃_j^× J ω̃_j + ω_j^× J ω_j
///         − J(ω̃_j^× R̃_jᵀ ω_d,j − R̃_jᵀ ω̇_d,j),
/// which gives J ω̃̇ = −b_ω ω̃ − b_r e_r − ω̃^× J ω̃; thrust f_j = min(‖f_v,j‖, f_max).
///
/// Numerical derivatives (paper Sec. V): R_Ij,d changes only when the outer
/// loop publishes a new f_v,j, so the tracker differences at the outer-loop
/// rate and holds in between. A new outer sample is recognised by a change of
/// the `reference_sample_time` input (PathFollowingController's `sample_time`);
/// with Δt the difference of successive sample times,
///   ω_d[k] = vee(log(R_d[k−1]ᵀ R_d[k]))/Δt, ω̇_d[k] = (ω_d[k] − ω_d[k−1])/Δt,
/// both 0 at the first sample; optionally ω_d[k] is scaled down to
/// ‖ω_d‖ ≤ max_desired_rate_radps (interpretation, off by default). While the sample time is negative (the outer
/// loop has not updated yet) the tracker follows R_d of the `virtual_force`
/// input with ω_d = ω̇_d = 0 and does not count it as a sample.
///
/// Discrete-time system, period `period_s`; at each update it samples its
/// inputs, computes thrust and torque and stores them: all outputs are
/// state-only (no direct feedthrough), held until the next update.
///
/// Input ports:
/// - `virtual_force` (N×3, N, F_I) f_v,j; `quad_yaw_command` (N, rad) ψ_j;
///   `reference_sample_time` (1, s) — all from PathFollowingController;
/// - `quad_quaternion` (N×4, w x y z of R_Ij), `quad_angular_velocity` (N×3, rad/s, F_j)
///   from the plant.
/// Output ports (state-only):
/// - `thrust` (N, N) f_j and `torque` (N×3, N·m, F_j) τ_j, to the plant;
/// - logging: `attitude_error` e_r,j (N×3, 1, F_j), `desired_angular_velocity`
///   ω_d,j (N×3, rad/s, desired frame), `desired_attitude` R_Ij,d (N×9, row-major),
///   `tilt_saturated` (N, 0/1), `thrust_saturated` (N, 0/1).
class AttitudeTracker : public AttitudeTrackerBase {
 public:
  /// See AttitudeTrackerBase for `model` and the validation.
  AttitudeTracker(std::string name, plant::SlungLoadDescription model,
                  AttitudeTrackerConfig config = {});

  /// Eq. (20) for one quadrotor; `e_r` (optional) receives vee(R̃ − R̃ᵀ).
  static Eigen::Vector3d CalcTorque(const Eigen::Matrix3d& J, double b_r, double b_omega,
                                    const Eigen::Matrix3d& R, const Eigen::Vector3d& w,
                                    const Eigen::Matrix3d& R_d, const Eigen::Vector3d& w_d,
                                    const Eigen::Vector3d& w_d_dot, Eigen::Vector3d* e_r = nullptr);

  /// The reference stored by the last update.
  const Reference& reference(const Context& context) const { return context.get_abstract_state(reference_); }

 private:
  // The discrete state group behind each output port.
  struct Outputs {
    DiscreteStateIndex thrust, torque, attitude_error, desired_angular_velocity,
        desired_attitude, tilt_saturated, thrust_saturated;
  };

  void DeclareOutputs();
  void Update(const Context& context, DiscreteValues* next) const;

  Outputs out_;
  AbstractStateIndex<Reference> reference_;
};

}  // namespace slung::control

#pragma once

#include <Eigen/Core>

#include "path_segment.h"

namespace slung::control {

/// Remedies for the transient at a path-segment switch (docs/switch-robustness.md).
/// At Sec. V's P3 switch the reference velocity v_d turns by 101.5° in one
/// sample (a 4.6 m/s step) and ψ_d steps by 90°; the paper's controller takes
/// the step whole (kNone).
struct SwitchGuardConfig {
  enum class Kind {
    kNone,   ///< the paper's controller: the new segment's reference at once.
    kBlend,  ///< the step of the reference at a switch (in e_p, v_d and ψ_d)
             ///< removed and then restored over blend_time_s (RemoveJump).
  };
  Kind kind = Kind::kNone;
  /// T_b of kBlend, s (> 0). 1.5 s: at 0.5 s the six-quad fleet of
  /// docs/switch-robustness.md still slackens a cable; longer blends raise the
  /// peak error after the switch (1.9 m at 1 s, 2.3 m at 1.5 s, 5.1 m at 6 s).
  double blend_time_s = 1.5;
};

/// The step of the reference at a switch: new minus old, at the switch sample.
struct ReferenceJump {
  Eigen::Vector3d e_p_m = Eigen::Vector3d::Zero();    ///< F_I.
  Eigen::Vector3d v_d_mps = Eigen::Vector3d::Zero();  ///< F_I.
  double psi_d_rad = 0.0;                             ///< the shorter way round.
};

/// The blend weight s(τ) = 3τ² − 2τ³ of τ = elapsed/T_b clamped to [0, 1]
/// (s = 1 when elapsed ≥ T_b), and its rate ṡ (1/s) in `rate_per_s`. s and ṡ
/// are continuous, so the guarded v_d has no step; its largest extra v̇_d is
/// 1.5 ‖Δv_d‖/T_b.
double BlendWeight(double elapsed_s, double blend_time_s, double* rate_per_s);

/// The new segment's reference `to` with the fraction (1 − s) of the step Δ
/// at the switch taken back, for payload velocity v_p (F_I, m/s):
///   e_p = e_p,to − (1 − s) Δe_p,  ė_p = ė_p,to + ṡ Δe_p,
///   v_d = v_d,to − (1 − s) Δv_d,  v̇_d = v̇_d,to + ṡ Δv_d,  e_v = v_p − v_d.
/// At s = 0 it is the old reference at the switch; ė_p and v̇_d are the exact
/// time derivatives of the returned e_p and v_d. Where the path is smooth
/// (Sec. V's arc tangencies) Δ ≈ 0 and the reference is nearly unchanged.
PathReference RemoveJump(const PathReference& to, const ReferenceJump& jump, double s,
                         double s_rate_per_s, const Eigen::Vector3d& v_p_I_mps);

/// ψ_d,to − (1 − s) Δψ_d, rad.
double RemoveYawJump(double to_rad, const ReferenceJump& jump, double s);

/// The step from (old e_p, v_d, ψ_d) to (new ...), ψ the shorter way round.
ReferenceJump JumpBetween(const PathReference& from, double from_psi_rad, const PathReference& to,
                          double to_psi_rad);

}  // namespace slung::control

#pragma once

#include <vector>

#include <Eigen/Core>

#include "name_value.h"
#include "slung_load_description.h"
#include "slung_load_measurement.h"

namespace slung::estimation {

/// Rates of the UDE estimators (Table 2 defaults).
struct UdeGains {
  double lambda_T_per_s = 0.1;  ///< λ_T.
  double lambda_R_per_s = 0.2;  ///< λ_R.
  double kappa_per_s = 1.0;     ///< κ_j (same for every quad).

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Field("lambda_T_per_s", &lambda_T_per_s, "1/s", schema::Positive()));
    a->Visit(schema::Field("lambda_R_per_s", &lambda_R_per_s, "1/s", schema::Positive()));
    a->Visit(schema::Field("kappa_per_s", &kappa_per_s, "1/s", schema::Positive()));
  }
};

/// The estimates at one sample.
struct UdeEstimates {
  Eigen::Vector3d delta_T_I_N = Eigen::Vector3d::Zero();   ///< Δ̂_T, F_I.
  Eigen::Vector3d delta_R_P_Nm = Eigen::Vector3d::Zero();  ///< Δ̂_R, F_P.
  std::vector<Eigen::Vector3d> delta_perp_I_N;             ///< Δ̂_⊥j = P⊥j Δ̂_j, F_I.
};

/// The UDE disturbance estimators, Eq. (16)–(17), in the acceleration-free
/// z-forms of docs/equations.md §6 (errata 5–8), discretized by forward Euler with step
/// T_s. With p = m_p v_p + Σ m_j v_qj (linear momentum), h = J_p ω_p + Σ m_j
/// t_j^× R_PI v_qj (angular momentum about the payload CM, F_P), k(x) =
/// ω_p×J_pω_p + Σ m_j t_j^×(ω_p^× R_PI v_qj), v_qj = v_p + R_IP(ω_p×t_j) + B_j v_j
/// and P⊥j = 1 − L_jL_jᵀ/l_j²:
///   Δ̂_j = z_j + κ P⊥j m_j v_qj,  Δ̂_⊥j = P⊥j Δ̂_j,
///   Δ̂_T = z_T + λ_T p,  Δ̂_R = z_R + λ_R h,
///   z_j += T_s(−κ)[P⊥j(f_L,j + m_j g_I + Δ̂_j) + Ṗ⊥j m_j v_qj],
///   z_T += T_s(−λ_T)[Δ̂_T + (m_p + M_q) g_I + Σ(f_L,j + Δ̂_⊥j)],
///   z_R += T_s λ_R[k(x) − Δ̂_R − Σ t_j^× R_PI(m_j g_I + f_L,j + Δ̂_⊥j)].
/// These are exactly Δ̂̇_T = −λ_T(Δ̃_T + ΣΔ̃_⊥j), Δ̂̇_R = −λ_R(Δ̃_R + Σt_j^×R_PIΔ̃_⊥j),
/// Δ̂̇_j = −κ P⊥j Δ̃_j in continuous time. Initialize() sets z so that all
/// estimates are 0 at the initial state (erratum 7). The per-cable estimator is
/// Eq. (35)–(36) with B_j read as P⊥j and the weight's sign of (16) (errata 5–6); the
/// z_R form integrates the R_PI B_j v_j term of Eq. (48) by parts (erratum 8).
/// IMU alternative (docs/equations.md §6): z_j holds Δ̂_j itself (initially 0) and
///   Δ̂_j += T_s κ P⊥j(m_j R_Ij a_s,j − f_L,j − Δ̂_j), a_s,j the specific force in F_j.
/// The masses, inertia, anchors, cable lengths and g are those of `model`.
class UdeEstimatorLaw {
 public:
  /// Throws std::invalid_argument for nonpositive or non-finite rates or period.
  UdeEstimatorLaw(plant::SlungLoadDescription model, UdeGains gains, double period_s,
                  bool use_imu);

  int num_quads() const { return model_.num_quads(); }
  /// Size of z: [z_T (3), z_R (3), z_1 … z_N (3 each)].
  int state_size() const { return 6 + 3 * num_quads(); }

  /// z giving zero estimates at `measurement`.
  Eigen::VectorXd Initialize(const math::SlungLoadMeasurement& measurement) const;
  /// Estimates from z and the measured state (steps 1–3).
  UdeEstimates Estimate(const Eigen::VectorXd& z,
                        const math::SlungLoadMeasurement& measurement) const;
  /// z after one step (step 4), given the lift f_L,j (F_I) applied over the
  /// step and, for the IMU form, each quad's attitude R_Ij and specific force
  /// a_s,j (F_j, m/s²); both may be empty otherwise.
  Eigen::VectorXd Step(const Eigen::VectorXd& z, const math::SlungLoadMeasurement& measurement,
                       const std::vector<Eigen::Vector3d>& lift_I_N,
                       const std::vector<Eigen::Matrix3d>& R_Ij,
                       const std::vector<Eigen::Vector3d>& specific_force_B_mps2) const;

  /// Linear momentum p (F_I) and angular momentum h (F_P) of a state.
  Eigen::Vector3d LinearMomentum(const math::SlungLoadMeasurement& measurement) const;
  Eigen::Vector3d AngularMomentum(const math::SlungLoadMeasurement& measurement) const;

 private:
  std::vector<Eigen::Vector3d> QuadVelocities(const math::SlungLoadMeasurement& m) const;

  plant::SlungLoadDescription model_;
  UdeGains gains_;
  double period_s_;
  bool use_imu_;
};

}  // namespace slung::estimation

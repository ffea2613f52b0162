#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "name_value.h"

namespace slung::control {

/// Gains of the virtual control force, Eq. (14)–(15). Defaults: Table 2.
/// K_0, k_v and k_r are per-axis (diagonal) gains, docs/equations.md §12: K_0 and k_v act
/// on F_I axes, k_r on F_P axes of e_r. The paper's scalar gains are the
/// uniform case.
struct PathFollowingGains {
  Eigen::Vector3d K0_Nspm = Eigen::Vector3d::Constant(6.0);    ///< K_0, N·s/m, F_I.
  double k_L_per_s = 0.15;                                      ///< k_L, 1/s.
  Eigen::Vector3d k_v_per_s = Eigen::Vector3d::Constant(0.24);  ///< k_v, 1/s, F_I.
  double k_p_per_s = 0.10;                                      ///< k_p, 1/s.
  double k_r1 = 0.2;                                            ///< k_r1, 1/s.
  double k_Omega = 0.10;                                        ///< k_Ω, N·m·s/rad.
  Eigen::Vector3d k_r_per_s = Eigen::Vector3d::Constant(0.055); ///< k_r, 1/s, F_P.
  double k_r2 = 0.2;                                            ///< k_r2, 1/(m·s).
  double lambda_1_per_s = 0.4;                                  ///< λ_1, 1/s.
  double lambda_2_per_s = 0.4;                                  ///< λ_2, 1/s.

  /// Table 2 (simulation).
  static PathFollowingGains Table2() { return PathFollowingGains{}; }
  /// Table 2 with the flight-test overrides of Sec. VI (docs/equations.md §12, erratum 21):
  /// k_v = diag(0.24, 0.24, 0.7), K_0 = diag(6, 6, 9), k_r = diag(0.055, 0.055, 0.15).
  static PathFollowingGains FlightTest();

  /// Every problem (empty when valid): each gain (each per-axis entry,
  /// counted from 1) must be finite and > 0, e.g. "K0_Nspm[1] = -1 N*s/m; ...".
  std::vector<std::string> Validate() const { return schema::CheckFields(*this); }

  /// The gains' keys in `[controller]`, with the checks Validate runs.
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    const schema::Check positive = schema::Positive().InValidate();
    a->Visit(Field("K0_Nspm", &K0_Nspm, "N*s/m", positive));
    a->Visit(Field("k_L_per_s", &k_L_per_s, "1/s", positive));
    a->Visit(Field("k_v_per_s", &k_v_per_s, "1/s", positive));
    a->Visit(Field("k_p_per_s", &k_p_per_s, "1/s", positive));
    a->Visit(Field("k_r1", &k_r1, "1/s", positive));
    a->Visit(Field("k_Omega", &k_Omega, "N*m*s/rad", positive));
    a->Visit(Field("k_r_per_s", &k_r_per_s, "1/s", positive));
    a->Visit(Field("k_r2", &k_r2, "1/(m*s)", positive));
    a->Visit(Field("lambda_1_per_s", &lambda_1_per_s, "1/s", positive));
    a->Visit(Field("lambda_2_per_s", &lambda_2_per_s, "1/s", positive));
  }
};

}  // namespace slung::control

#include "switch_guard.h"

#include <algorithm>
#include <cmath>

namespace slung::control {

double BlendWeight(double elapsed_s, double blend_time_s, double* rate_per_s) {
  const double tau = std::clamp(elapsed_s / blend_time_s, 0.0, 1.0);
  if (rate_per_s) *rate_per_s = (tau > 0.0 && tau < 1.0) ? 6.0 * tau * (1.0 - tau) / blend_time_s : 0.0;
  return tau * tau * (3.0 - 2.0 * tau);
}

PathReference RemoveJump(const PathReference& to, const ReferenceJump& jump, double s,
                         double s_rate, const Eigen::Vector3d& v_p) {
  PathReference r = to;
  const double c = 1.0 - s;
  r.e_p -= c * jump.e_p_m;
  r.e_p_dot += s_rate * jump.e_p_m;
  r.v_d -= c * jump.v_d_mps;
  r.v_d_dot += s_rate * jump.v_d_mps;
  r.e_v = v_p - r.v_d;
  return r;
}

double RemoveYawJump(double to_rad, const ReferenceJump& jump, double s) {
  return to_rad - (1.0 - s) * jump.psi_d_rad;
}

ReferenceJump JumpBetween(const PathReference& from, double from_psi, const PathReference& to,
                          double to_psi) {
  ReferenceJump j;
  j.e_p_m = to.e_p - from.e_p;
  j.v_d_mps = to.v_d - from.v_d;
  j.psi_d_rad = std::remainder(to_psi - from_psi, 2.0 * M_PI);
  return j;
}

}  // namespace slung::control

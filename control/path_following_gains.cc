#include "path_following_gains.h"

namespace slung::control {

PathFollowingGains PathFollowingGains::FlightTest() {
  PathFollowingGains g;
  g.k_v_per_s = Eigen::Vector3d(0.24, 0.24, 0.7);
  g.K0_Nspm = Eigen::Vector3d(6.0, 6.0, 9.0);
  g.k_r_per_s = Eigen::Vector3d(0.055, 0.055, 0.15);
  return g;
}

}  // namespace slung::control

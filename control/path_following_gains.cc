#include "path_following_gains.h"

#include <cmath>
#include <sstream>

namespace slung::control {

PathFollowingGains PathFollowingGains::FlightTest() {
  PathFollowingGains g;
  g.k_v_per_s = Eigen::Vector3d(0.24, 0.24, 0.7);
  g.K0_Nspm = Eigen::Vector3d(6.0, 6.0, 9.0);
  g.k_r_per_s = Eigen::Vector3d(0.055, 0.055, 0.15);
  return g;
}

std::vector<std::string> PathFollowingGains::Validate() const {
  std::vector<std::string> problems;
  auto scalar = [&](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0.0) {
      std::ostringstream os;
      os << "gains." << name << " = " << v << "; it must be finite and > 0";
      problems.push_back(os.str());
    }
  };
  auto axes = [&](const char* name, const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(v(i)) || v(i) <= 0.0) {
        std::ostringstream os;
        os << "gains." << name << "[" << i << "] = " << v(i)
           << "; every per-axis entry must be finite and > 0";
        problems.push_back(os.str());
      }
    }
  };
  axes("K0", K0_Nspm);
  scalar("k_L", k_L_per_s);
  axes("k_v", k_v_per_s);
  scalar("k_p", k_p_per_s);
  scalar("k_r1", k_r1);
  scalar("k_Omega", k_Omega);
  axes("k_r", k_r_per_s);
  scalar("k_r2", k_r2);
  scalar("lambda_1", lambda_1_per_s);
  scalar("lambda_2", lambda_2_per_s);
  return problems;
}

}  // namespace slung::control

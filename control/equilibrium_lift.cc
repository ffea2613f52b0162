#include "equilibrium_lift.h"

namespace slung::control {

EquilibriumLift CalcEquilibriumLift(const ControlConfiguration& configuration,
                                    const plant::SlungLoadDescription& model,
                                    const Eigen::Matrix3d& R_IP, const Eigen::Vector3d& delta_T,
                                    const Eigen::Vector3d& delta_R,
                                    const std::vector<Eigen::Vector3d>& delta_perp) {
  const int n = configuration.num_quads();
  const Eigen::Vector3d g_I(0.0, 0.0, model.gravity_mps2);
  EquilibriumLift out;
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d f_d =
        -configuration.a(j) *
        (model.payload_mass_kg * g_I + delta_T + R_IP * configuration.E(j) * delta_R);
    const double norm = f_d.norm();
    out.f_d_I_N.push_back(f_d);
    out.f_t_I_N.push_back(-model.quads[j].mass_kg * g_I + f_d - delta_perp[j]);
    out.r_d_I_m.push_back(norm > 0.0 ? Eigen::Vector2d(model.quads[j].cable_length_m *
                                                       f_d.head<2>() / norm)
                                     : Eigen::Vector2d::Zero());
  }
  return out;
}

Eigen::VectorXd HoverVirtualForce(const ControlConfiguration& configuration,
                                  const plant::SlungLoadDescription& model) {
  const int n = configuration.num_quads();
  Eigen::VectorXd f_v(3 * n);
  for (int j = 0; j < n; ++j) {
    f_v.segment<3>(3 * j) = -model.HoverThrust(j, configuration.a(j)) * Eigen::Vector3d::UnitZ();
  }
  return f_v;
}

}  // namespace slung::control

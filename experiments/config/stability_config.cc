#include "stability_config.h"

#include "config_reader.h"
#include "scenario_config.h"

namespace slung::experiments {

toml::table DefaultStabilityTable() {
  const StabilityConfig s;
  return toml::table{{"k_F1", s.k_F1},
                     {"k_F2", s.k_F2},
                     {"c_T", s.c_T},
                     {"c_R", s.c_R},
                     {"c_j", s.c_j},
                     {"delta_r", s.delta_r},
                     {"delta_v_per_s", s.delta_v_per_s},
                     {"delta_omega_radps", s.delta_omega_radps},
                     {"theta_d_deg", s.theta_d_deg},
                     {"epsilon", s.epsilon},
                     {"epsilon_phi", s.epsilon_phi},
                     {"disturbance", "scenario"},
                     {"delta_T_N", TomlArray(s.delta_T_N)},
                     {"delta_R_Nm", TomlArray(s.delta_R_Nm)},
                     {"delta_T_bound_N", s.delta_T_bound_N},
                     {"delta_R_bound_Nm", s.delta_R_bound_Nm}};
}

StabilityConfig ParseStability(const toml::table& table, std::vector<std::string>* problems) {
  StabilityConfig s;
  const ConfigReader r = ConfigReader(table, "", problems).Table("stability");
  s.k_F1 = r.Positive("k_F1", s.k_F1, "(dimensionless)");
  s.k_F2 = r.Positive("k_F2", s.k_F2, "(dimensionless)");
  s.c_T = r.Positive("c_T", s.c_T, "(dimensionless)");
  s.c_R = r.Positive("c_R", s.c_R, "(dimensionless)");
  s.c_j = r.Positive("c_j", s.c_j, "(dimensionless)");
  s.delta_r = r.Number("delta_r", s.delta_r);
  if (!(s.delta_r > 1.0)) {
    r.Problem("delta_r", "= " + FormatNumber(s.delta_r) +
                             "; it must be > 1 (Remark 1: theta_max = arccos(1/delta_r)); e.g. 1.2");
    s.delta_r = StabilityConfig{}.delta_r;
  }
  s.delta_v_per_s = r.Positive("delta_v_per_s", s.delta_v_per_s, "1/s");
  s.delta_omega_radps = r.Positive("delta_omega_radps", s.delta_omega_radps, "rad/s");
  s.theta_d_deg = r.Number("theta_d_deg", s.theta_d_deg);
  if (!(s.theta_d_deg > 0.0 && s.theta_d_deg < 90.0)) {
    r.Problem("theta_d_deg", "= " + FormatNumber(s.theta_d_deg) +
                                 " deg; the equilibrium cable angle bound must be in (0, 90) deg");
    s.theta_d_deg = StabilityConfig{}.theta_d_deg;
  }
  s.epsilon = r.Number("epsilon", s.epsilon);
  if (!(s.epsilon > 0.0 && s.epsilon < 1.0)) {
    r.Problem("epsilon", "= " + FormatNumber(s.epsilon) +
                             "; it must be in (0, 1) (Eq. 58: |b_hat_j| <= epsilon m_p g, below the payload weight)");
    s.epsilon = StabilityConfig{}.epsilon;
  }
  s.epsilon_phi = r.Positive("epsilon_phi", s.epsilon_phi, "(dimensionless)");
  s.disturbance_from_scenario = r.String("disturbance", "scenario", {"scenario", "given"}) == "scenario";
  s.delta_T_N = r.Vector3("delta_T_N", s.delta_T_N);
  s.delta_R_Nm = r.Vector3("delta_R_Nm", s.delta_R_Nm);
  s.delta_T_bound_N = r.NonNegative("delta_T_bound_N", s.delta_T_bound_N, "N");
  s.delta_R_bound_Nm = r.NonNegative("delta_R_bound_Nm", s.delta_R_bound_Nm, "N*m");
  return s;
}

}  // namespace slung::experiments

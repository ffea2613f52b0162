#include "lab_config.h"

#include <cmath>

#include "config_builder.h"
#include "config_reader.h"
#include "plant_registry.h"
#include "text_format.h"

namespace slung::experiments {

namespace {

// The rules between lab fields, and between the lab and the plant or the
// controller's rate.
void CheckLab(const ConfigReader& root, const LabConfig& lab, const ScenarioConfig& scenario,
              double controller_period_s) {
  if (!(lab.mocap_config.dropout_probability < 1.0)) {
    root.Table("mocap").Problem("dropout_probability", "= " + FormatNumber(lab.mocap_config.dropout_probability) +
                                                           " must be < 1 (a probability per sample)");
  }
  const auto& a = lab.actuators_config;
  const auto& d = scenario.description;
  for (int j = 0; j < d.num_quads() && lab.actuators; ++j) {
    const double hover_N = d.HoverThrust(j);
    if (a.max_thrust_N < hover_N || a.min_thrust_N > hover_N) {
      root.Table("actuators").Problem(
          "max_thrust_N", "= " + FormatNumber(a.max_thrust_N) + " N with min_thrust_N = " +
                              FormatNumber(a.min_thrust_N) + " N excludes quadrotor " + std::to_string(j + 1) +
                              "'s hover share " + FormatNumber(hover_N) +
                              " N; give min_thrust_N < hover share < max_thrust_N");
      break;
    }
  }
  const double T = lab.px4_config.period_s, k = std::round(controller_period_s / T);
  if (lab.px4 && !(k >= 1.0 && std::abs(controller_period_s - k * T) <= 1e-9 * controller_period_s)) {
    root.Table("px4").Problem("period_s", "= " + FormatNumber(T) + " s must divide controller.period_s = " +
                                              FormatNumber(controller_period_s) + " s (e.g. 0.004 for 0.02)");
  }
  const std::optional<double>& below_m = lab.attachment_below_cm_m;
  const plant::PlantKind* kind = plant::FindPlantKind(scenario.plant);
  if (below_m && *below_m != 0.0 && kind != nullptr && kind->cable_at_quad_cm) {
    root.Table("attachment").Problem(
        "below_cm_m", "= " + FormatNumber(*below_m) + " m needs plant = \"simbody\": the " + kind->model +
                          " ties each cable to the quad CM and cannot represent d_j != 0; remove the key "
                          "or set it to 0");
  }
}

}  // namespace

LabConfig ParseLab(const toml::table& table, const ScenarioConfig& scenario,
                   double controller_period_s, std::vector<std::string>* problems) {
  const ConfigReader root(table, "", problems);
  LabConfig lab = schema::ReadConfig<LabConfig>(root);
  CheckLab(root, lab, scenario, controller_period_s);
  lab.mocap_config.seed = scenario.seed;
  lab.imu_config.seed = scenario.seed;
  return lab;
}

ScenarioConfig WithLabAttachment(const ScenarioConfig& scenario, const LabConfig& lab) {
  ScenarioConfig s = scenario;
  if (const auto& below_m = lab.attachment_below_cm_m) {
    for (auto& q : s.description.quads) q.attachment_B_m = Eigen::Vector3d(0.0, 0.0, *below_m);
  }
  return s;
}

}  // namespace slung::experiments

#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "name_value.h"

namespace slung::plant {

/// Cable model of the full (Simbody) plant.
enum class CableModel {
  kInextensible,  ///< Rigid rod while taut (distance constraint), free while slack.
  kElastic,       ///< Tension-only spring-damper: T = max(0, k (d − l) + c ḋ) when d > l.
};

/// One quadrotor and the cable that ties it to the payload.
struct QuadrotorDescription {
  double mass_kg = 1.63;
  /// Inertia about the quadrotor CM in its body frame F_j (FRD), kg·m².
  Eigen::Matrix3d inertia_B_kgm2 = Eigen::Vector3d(0.1, 0.1, 0.2).asDiagonal();
  /// Cable anchor t_j on the payload, in F_P, m.
  Eigen::Vector3d anchor_P_m = Eigen::Vector3d::Zero();
  /// Cable length l_j, m.
  double cable_length_m = 0.98;
  /// Cable attachment point d_j on the quadrotor, in F_j, m (0 = CM, as the reduced model assumes).
  Eigen::Vector3d attachment_B_m = Eigen::Vector3d::Zero();

  /// A `[[quadrotor]]`'s description keys. The checks marked InValidate are
  /// SlungLoadDescription::Validate's, with its messages.
  template <typename Archive>
  void Serialize(Archive* a) {
    using schema::Field;
    a->Visit(Field("mass_kg", &mass_kg, "kg", schema::Positive().InValidate()));
    a->Visit(Field("inertia_kgm2", &inertia_B_kgm2, "kg*m^2"));
    a->Visit(Field("anchor_m", &anchor_P_m, "m"));
    a->Visit(Field("attachment_m", &attachment_B_m, "m"));
    a->Visit(Field("cable_length_m", &cable_length_m, "m", schema::Positive().InValidate()));
  }
};

/// The physical system: a rigid payload, N quadrotors, N cables. NED inertial
/// frame F_I (z down, gravity g_I = [0, 0, +g]).
struct SlungLoadDescription {
  double payload_mass_kg = 1.30;
  /// Payload inertia about its CM in F_P, kg·m².
  Eigen::Matrix3d payload_inertia_P_kgm2 = Eigen::Matrix3d::Identity() * 0.5;
  std::vector<QuadrotorDescription> quads;
  double gravity_mps2 = 9.81;
  CableModel cable_model = CableModel::kInextensible;
  double cable_stiffness_N_per_m = 5000.0;   ///< kElastic only.
  double cable_damping_Ns_per_m = 20.0;      ///< kElastic only.

  int num_quads() const { return static_cast<int>(quads.size()); }
  /// Quadrotor j's hover thrust (N) with an even share of the payload:
  /// (m_j + m_p/N)·g, what every hover trim and initial thrust uses.
  double HoverThrust(int j) const { return HoverThrustCarrying(j, payload_mass_kg / num_quads()); }
  /// The same for a share a_j of the payload's weight: (m_j + a_j·m_p)·g
  /// (the controller's weights, which an uneven fleet needs).
  double HoverThrust(int j, double payload_share) const {
    return HoverThrustCarrying(j, payload_share * payload_mass_kg);
  }
  /// (m_j + m)·g: quadrotor j carrying `payload_part_kg` of the payload.
  double HoverThrustCarrying(int j, double payload_part_kg) const {
    return (quads[static_cast<size_t>(j)].mass_kg + payload_part_kg) * gravity_mps2;
  }
  /// The cable anchors t_j on the payload (m, F_P), in quadrotor order.
  std::vector<Eigen::Vector3d> Anchors() const {
    std::vector<Eigen::Vector3d> anchors;
    for (const QuadrotorDescription& q : quads) anchors.push_back(q.anchor_P_m);
    return anchors;
  }
  /// Every problem found (empty when valid), each naming the field, the value
  /// and the fix: the field checks of Serialize, then the rules between fields.
  std::vector<std::string> Validate() const;

  /// `gravity_mps2`, `[payload]` (mass, inertia) and `[cable]`: every key
  /// but `[[quadrotor]]` (a scenario adds the initial state to both tables).
  template <typename Archive>
  void SerializePayloadAndCable(Archive* a) {
    using schema::Field;
    a->Visit(Field("gravity_mps2", &gravity_mps2, "m/s^2", schema::Positive()));
    auto payload = schema::Group([this](auto* t) {
      t->Visit(Field("mass_kg", &payload_mass_kg, "kg", schema::Positive().InValidate()));
      t->Visit(Field("inertia_kgm2", &payload_inertia_P_kgm2, "kg*m^2"));
    });
    a->Visit(schema::Table("payload", &payload));
    // The cable's stiffness and damping are checked by Validate for kElastic only.
    auto cable = schema::Group([this](auto* t) {
      t->Visit(schema::Choice("model", &cable_model,
                              {{"inextensible", CableModel::kInextensible}, {"elastic", CableModel::kElastic}}));
      t->Visit(Field("stiffness_N_per_m", &cable_stiffness_N_per_m, "N/m"));
      t->Visit(Field("damping_Ns_per_m", &cable_damping_Ns_per_m, "N*s/m"));
    });
    a->Visit(schema::Table("cable", &cable));
  }
  template <typename Archive>
  void Serialize(Archive* a) {
    SerializePayloadAndCable(a);
    a->Visit(schema::ArrayOfTables("quadrotor", &quads));
  }
};

/// Table 1 of the paper with J_j = diag(0.1, 0.1, 0.2).
SlungLoadDescription Table1Description();

/// A state both plants can be put in: payload pose and twist, cable tip
/// coordinates (r_j, v_j: x,y of L_j and of its rate, F_I axes; the z
/// component follows from ‖L_j‖ = l_j with the cable pointing up), and each
/// quadrotor's attitude and body rate.
struct SlungLoadState {
  Eigen::Vector3d p_IP_I_m = Eigen::Vector3d::Zero();            ///< x_p, payload CM in F_I.
  Eigen::Quaterniond q_IP = Eigen::Quaterniond::Identity();      ///< R_IP (F_P → F_I).
  Eigen::Vector3d v_IP_I_mps = Eigen::Vector3d::Zero();          ///< v_p in F_I.
  Eigen::Vector3d w_IP_P_radps = Eigen::Vector3d::Zero();        ///< ω_p in F_P.
  std::vector<Eigen::Vector2d> cable_tip_I_m;                    ///< r_j, m, F_I x,y.
  std::vector<Eigen::Vector2d> cable_tip_velocity_I_mps;         ///< v_j = ṙ_j, m/s, F_I x,y.
  std::vector<Eigen::Quaterniond> q_Ij;                          ///< R_Ij (F_j → F_I).
  std::vector<Eigen::Vector3d> w_Ij_B_radps;                     ///< ω_j in F_j.

  /// Hover-like default for `n` quadrotors: cables vertical, everything at rest.
  static SlungLoadState AtRest(int n);
};

/// Accelerations of a SlungLoadState under given inputs (what two plants are
/// compared on).
struct SlungLoadAcceleration {
  Eigen::Vector3d a_IP_I_mps2 = Eigen::Vector3d::Zero();       ///< v̇_p, F_I.
  Eigen::Vector3d alpha_IP_P_radps2 = Eigen::Vector3d::Zero(); ///< ω̇_p, F_P.
  std::vector<Eigen::Vector2d> rddot_I_mps2;                   ///< v̇_j.
  std::vector<Eigen::Vector3d> a_Ij_I_mps2;                    ///< v̇_qj, quad CM acceleration, F_I.
  std::vector<Eigen::Vector3d> alpha_Ij_B_radps2;              ///< ω̇_j, F_j.
  std::vector<double> tension_N;                               ///< λ_j l_j ≥ 0 (cable force magnitude).
};

/// Inputs of either plant.
struct SlungLoadInput {
  std::vector<double> thrust_N;                 ///< f_j ≥ 0, along body −z.
  std::vector<Eigen::Vector3d> torque_B_Nm;     ///< τ_j in F_j.
  Eigen::Vector3d disturbance_force_I_N = Eigen::Vector3d::Zero();   ///< Δ_t on payload CM, F_I.
  Eigen::Vector3d disturbance_torque_P_Nm = Eigen::Vector3d::Zero(); ///< Δ_r on payload, F_P.
  std::vector<Eigen::Vector3d> quad_disturbance_force_I_N;          ///< Δ_j on quad CM, F_I.

  static SlungLoadInput Zero(int n);
};

}  // namespace slung::plant

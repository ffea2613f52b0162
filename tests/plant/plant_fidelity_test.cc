// Fidelity of the paper's reduced (Kane) model against the full Simbody plant.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kane_slung_load_model.h"
#include "simbody_slung_load_plant.h"

namespace slung::plant {
namespace {

// Table 1 with n quads whose anchors are random points of the payload (|t| ≤ 1 m).
SlungLoadDescription RandomAnchorDescription(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SlungLoadDescription d = Table1Description();
  d.quads.assign(n, QuadrotorDescription{});
  for (auto& q : d.quads) q.anchor_P_m = Eigen::Vector3d(u(*rng), u(*rng), 0.3 * u(*rng));
  return d;
}

Eigen::Quaterniond RandomQuaternion(std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(*rng), n(*rng), n(*rng), n(*rng)).normalized();
}

// Random yaw, tilt up to 0.5 rad about a random horizontal axis (flight-like quad attitude).
Eigen::Quaterniond RandomFlightAttitude(std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double pi = std::acos(-1.0);
  const double yaw = pi * u(*rng), axis = pi * u(*rng), tilt = 0.5 * std::abs(u(*rng));
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) *
         Eigen::Quaterniond(
             Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(axis), std::sin(axis), 0.0)));
}

// A random state: any payload attitude, flight-like quad attitudes, cables up to 0.6 l
// from the vertical, speeds up to ~1 (m/s, rad/s).
SlungLoadState RandomState(const SlungLoadDescription& d, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = d.num_quads();
  SlungLoadState s = SlungLoadState::AtRest(n);
  s.p_IP_I_m = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * 5.0;
  s.q_IP = RandomQuaternion(rng);
  s.v_IP_I_mps = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  s.w_IP_P_radps = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  for (int j = 0; j < n; ++j) {
    s.cable_tip_I_m[j] = Eigen::Vector2d(u(*rng), u(*rng)) * 0.42 * d.quads[j].cable_length_m;
    s.cable_tip_velocity_I_mps[j] = Eigen::Vector2d(u(*rng), u(*rng));
    s.q_Ij[j] = RandomFlightAttitude(rng);
    s.w_Ij_B_radps[j] = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  }
  return s;
}

// Hover thrust ±30 %, torques up to 0.5 N·m, disturbances up to 1 N (N·m).
SlungLoadInput RandomInput(const SlungLoadDescription& d, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = d.num_quads();
  SlungLoadInput in = SlungLoadInput::Zero(n);
  for (int j = 0; j < n; ++j) {
    in.thrust_N[j] = d.HoverThrust(j) *
                     (1.0 + 0.3 * u(*rng));
    in.torque_B_Nm[j] = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * 0.5;
    in.quad_disturbance_force_I_N[j] = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  }
  in.disturbance_force_I_N = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  in.disturbance_torque_P_Nm = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  return in;
}

// Largest absolute difference over every acceleration field and the tensions.
double MaxDifference(const SlungLoadAcceleration& a, const SlungLoadAcceleration& b) {
  double e = std::max((a.a_IP_I_mps2 - b.a_IP_I_mps2).cwiseAbs().maxCoeff(),
                      (a.alpha_IP_P_radps2 - b.alpha_IP_P_radps2).cwiseAbs().maxCoeff());
  for (std::size_t j = 0; j < a.tension_N.size(); ++j) {
    e = std::max(e, (a.rddot_I_mps2[j] - b.rddot_I_mps2[j]).cwiseAbs().maxCoeff());
    e = std::max(e, (a.a_Ij_I_mps2[j] - b.a_Ij_I_mps2[j]).cwiseAbs().maxCoeff());
    e = std::max(e, (a.alpha_Ij_B_radps2[j] - b.alpha_Ij_B_radps2[j]).cwiseAbs().maxCoeff());
    e = std::max(e, std::abs(a.tension_N[j] - b.tension_N[j]));
  }
  return e;
}

// Same state and inputs, cables at the quad CM: Kane and Simbody accelerations and tensions
// (signed and clamped) agree to 1e-9 on 200 random states each for N = 3 (Table 1) and N = 4, 6 (random anchors).
TEST(PlantFidelity, AccelerationsAgreeOnRandomStates) {
  std::mt19937 rng(20261213);
  std::vector<SlungLoadDescription> descriptions = {Table1Description()};
  descriptions.push_back(RandomAnchorDescription(4, &rng));
  descriptions.push_back(RandomAnchorDescription(6, &rng));
  for (const SlungLoadDescription& d : descriptions) {
    KaneSlungLoadModel kane("kane", d);
    SimbodySlungLoadPlant simbody("simbody", d);
    auto kane_context = kane.CreateDefaultContext();
    auto simbody_context = simbody.CreateDefaultContext();
    double worst = 0.0;
    int positive_tensions = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const SlungLoadState s = RandomState(d, &rng);
      const SlungLoadInput in = RandomInput(d, &rng);
      kane.SetState(kane_context.get(), s);
      simbody.SetState(simbody_context.get(), s);
      const SlungLoadAcceleration a_kane = kane.CalcAcceleration(*kane_context, in);
      const SlungLoadAcceleration a_simbody = simbody.CalcAcceleration(*simbody_context, in);
      double diff = MaxDifference(a_kane, a_simbody);
      const std::vector<double> t_kane = kane.CalcSignedTension(*kane_context, in);
      const std::vector<double> t_simbody = simbody.CalcSignedTension(*simbody_context, in);
      for (int j = 0; j < d.num_quads(); ++j) {
        diff = std::max(diff, std::abs(t_kane[j] - t_simbody[j]));
        positive_tensions += t_simbody[j] > 0.0 ? 1 : 0;
      }
      worst = std::max(worst, diff);
      ASSERT_LT(diff, 1e-9) << "N = " << d.num_quads() << ", trial " << trial;
    }
    RecordProperty("max_difference_N" + std::to_string(d.num_quads()), std::to_string(worst));
    std::cout << "N = " << d.num_quads() << ": max |Kane - Simbody| = " << worst
              << " (m/s^2, rad/s^2, N); positive tensions " << positive_tensions << " of "
              << 200 * d.num_quads() << "\n";
    // Most cables must be in tension, so the clamped outputs are exercised too.
    EXPECT_GT(positive_tensions, 100 * d.num_quads());
  }
}

// Cables attached off the quad CM (d_j ≠ 0, as on a real airframe) make the reduced model,
// which assumes d_j = 0, differ from the full plant; the size of the gap is recorded.
TEST(PlantFidelity, AttachmentOffsetChangesAccelerations) {
  SlungLoadDescription d = Table1Description();
  d.quads[0].attachment_B_m = Eigen::Vector3d(0.0, 0.0, 0.05);
  d.quads[1].attachment_B_m = Eigen::Vector3d(0.02, 0.0, 0.05);
  d.quads[2].attachment_B_m = Eigen::Vector3d(0.0, -0.02, 0.05);
  KaneSlungLoadModel kane("kane", d, /*ignore_attachment_offsets=*/true);
  SimbodySlungLoadPlant simbody("simbody", d);
  auto kane_context = kane.CreateDefaultContext();
  auto simbody_context = simbody.CreateDefaultContext();
  std::mt19937 rng(5);
  double worst = 0.0, worst_quad_angular = 0.0, worst_payload = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const SlungLoadState s = RandomState(d, &rng);
    const SlungLoadInput in = RandomInput(d, &rng);
    kane.SetState(kane_context.get(), s);
    simbody.SetState(simbody_context.get(), s);
    const SlungLoadAcceleration a_kane = kane.CalcAcceleration(*kane_context, in);
    const SlungLoadAcceleration a_simbody = simbody.CalcAcceleration(*simbody_context, in);
    worst = std::max(worst, MaxDifference(a_kane, a_simbody));
    worst_payload = std::max(worst_payload, (a_kane.a_IP_I_mps2 - a_simbody.a_IP_I_mps2).norm());
    for (int j = 0; j < 3; ++j) {
      worst_quad_angular =
          std::max(worst_quad_angular,
                   (a_kane.alpha_Ij_B_radps2[j] - a_simbody.alpha_Ij_B_radps2[j]).norm());
    }
  }
  RecordProperty("max_difference_with_offsets", std::to_string(worst));
  std::cout << "attachment offsets |d_j| <= 5.4 cm: max |Kane - Simbody| = " << worst
            << "; payload acceleration gap " << worst_payload
            << " m/s^2; quad angular-acceleration gap " << worst_quad_angular << " rad/s^2\n";
  RecordProperty("max_payload_acceleration_gap_mps2", std::to_string(worst_payload));
  EXPECT_TRUE(std::isfinite(worst));
  EXPECT_GT(worst, 0.0);
}

}  // namespace
}  // namespace slung::plant

#include "kane_slung_load_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "simulator.h"

namespace slung::plant {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

Matrix3d Hat(const Vector3d& w) {
  Matrix3d S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vector3d Normal3(std::mt19937& rng, double sigma) {
  std::normal_distribution<double> n(0.0, sigma);
  return Vector3d(n(rng), n(rng), n(rng));
}

Eigen::Quaterniond RandomRotation(std::mt19937& rng, double sigma_rad) {
  const Vector3d w = Normal3(rng, sigma_rad);
  if (w.norm() == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()));
}

// N quadrotors with random (seeded) anchors off the CM plane, masses,
// inertias and cable lengths; the payload inertia is a random rotation of a
// random diagonal.
SlungLoadDescription RandomDescription(int n, std::mt19937& rng) {
  SlungLoadDescription d;
  d.payload_mass_kg = Uniform(rng, 0.8, 2.0);
  const Matrix3d R = RandomRotation(rng, 2.0).toRotationMatrix();
  const Vector3d moments(Uniform(rng, 0.3, 0.6), Uniform(rng, 0.3, 0.6), Uniform(rng, 0.4, 0.8));
  d.payload_inertia_P_kgm2 = R * moments.asDiagonal() * R.transpose();
  for (int j = 0; j < n; ++j) {
    QuadrotorDescription q;
    q.mass_kg = Uniform(rng, 1.0, 2.0);
    // Izz <= Ixx + Iyy (rigid-body triangle inequality).
    const double ixx = Uniform(rng, 0.08, 0.12), iyy = Uniform(rng, 0.08, 0.12);
    q.inertia_B_kgm2 = Vector3d(ixx, iyy, Uniform(rng, 0.7, 1.0) * (ixx + iyy)).asDiagonal();
    q.anchor_P_m = Vector3d(Uniform(rng, -1.2, 1.2), Uniform(rng, -1.2, 1.2), Uniform(rng, -0.2, 0.2));
    q.cable_length_m = Uniform(rng, 0.7, 1.3);
    d.quads.push_back(q);
  }
  return d;
}

// Random state with |r_j| <= r_fraction l_j.
SlungLoadState RandomState(const SlungLoadDescription& d, std::mt19937& rng, double r_fraction,
                           double speed_scale) {
  const int n = d.num_quads();
  SlungLoadState s = SlungLoadState::AtRest(n);
  s.p_IP_I_m = Normal3(rng, 3.0);
  s.q_IP = RandomRotation(rng, 1.0);
  s.v_IP_I_mps = Normal3(rng, 2.0 * speed_scale);
  s.w_IP_P_radps = Normal3(rng, 1.5 * speed_scale);
  for (int j = 0; j < n; ++j) {
    const double angle = Uniform(rng, 0.0, 2.0 * M_PI);
    const double radius = r_fraction * d.quads[j].cable_length_m * Uniform(rng, 0.0, 1.0);
    s.cable_tip_I_m[j] = radius * Vector2d(std::cos(angle), std::sin(angle));
    s.cable_tip_velocity_I_mps[j] = Normal3(rng, speed_scale).head<2>();
    s.q_Ij[j] = RandomRotation(rng, 0.5);
    s.w_Ij_B_radps[j] = Normal3(rng, speed_scale);
  }
  return s;
}

SlungLoadInput RandomInput(int n, std::mt19937& rng) {
  SlungLoadInput in = SlungLoadInput::Zero(n);
  for (int j = 0; j < n; ++j) {
    in.thrust_N[j] = Uniform(rng, 5.0, 30.0);
    in.torque_B_Nm[j] = Normal3(rng, 0.5);
    in.quad_disturbance_force_I_N[j] = Normal3(rng, 1.0);
  }
  in.disturbance_force_I_N = Normal3(rng, 1.0);
  in.disturbance_torque_P_Nm = Normal3(rng, 1.0);
  return in;
}

void FixInputs(const KaneSlungLoadModel& plant, Context* context, const SlungLoadInput& in) {
  const int n = plant.num_quads();
  VectorXd f(n), tau(3 * n), dq(3 * n);
  for (int j = 0; j < n; ++j) {
    f(j) = in.thrust_N[j];
    tau.segment<3>(3 * j) = in.torque_B_Nm[j];
    dq.segment<3>(3 * j) = in.quad_disturbance_force_I_N[j];
  }
  plant.GetInputPort("thrust").FixValue(context, f);
  plant.GetInputPort("torque").FixValue(context, tau);
  plant.GetInputPort("disturbance_payload_force").FixValue(context, in.disturbance_force_I_N);
  plant.GetInputPort("disturbance_payload_torque").FixValue(context, in.disturbance_torque_P_Nm);
  plant.GetInputPort("disturbance_quad_force").FixValue(context, dq);
}

// Positions and velocities of a state in full coordinates, computed here
// independently of the plant: L_j = [r_j; −sqrt(l² − |r_j|²)], L̇_j,z = r_jᵀv_j/s_j.
struct FullKinematics {
  Matrix3d R_IP;
  std::vector<Vector3d> L_I, Ldot_I, p_q_I, v_q_I;
};

FullKinematics ToFullCoordinates(const SlungLoadDescription& d, const SlungLoadState& s) {
  FullKinematics k;
  k.R_IP = s.q_IP.normalized().toRotationMatrix();
  for (int j = 0; j < d.num_quads(); ++j) {
    const double l = d.quads[j].cable_length_m;
    const Vector2d& r = s.cable_tip_I_m[j];
    const Vector2d& v = s.cable_tip_velocity_I_mps[j];
    const double sj = std::sqrt(l * l - r.squaredNorm());
    const Vector3d L(r.x(), r.y(), -sj);
    const Vector3d Ldot(v.x(), v.y(), r.dot(v) / sj);
    const Vector3d t_I = k.R_IP * d.quads[j].anchor_P_m;
    k.L_I.push_back(L);
    k.Ldot_I.push_back(Ldot);
    k.p_q_I.push_back(s.p_IP_I_m + t_I + L);
    k.v_q_I.push_back(s.v_IP_I_mps + (k.R_IP * s.w_IP_P_radps).cross(t_I) + Ldot);
  }
  return k;
}

Vector3d LiftForce(const SlungLoadState& s, const SlungLoadInput& in, int j) {
  return -in.thrust_N[j] * (s.q_Ij[j].normalized().toRotationMatrix() * Vector3d::UnitZ());
}

// Reference: full-coordinate Newton–Euler with rigid massless rods and
// Lagrange multipliers (rod force −λ_j L_j on quad j, +λ_j L_j on the payload
// at the anchor), constraint |x_qj − x_p − R_IP t_j|² = l_j² at acceleration level.
// Unknowns: a_p (F_I), α_p (F_P), a_qj (F_I), λ_j.
struct FullAcceleration {
  Vector3d a_p, alpha_p;
  std::vector<Vector3d> a_q, alpha_q;
  std::vector<Vector2d> rddot;
  std::vector<double> tension_N;
};

FullAcceleration SolveFullModel(const SlungLoadDescription& d, const SlungLoadState& s,
                                const SlungLoadInput& in) {
  const int n = d.num_quads();
  const FullKinematics k = ToFullCoordinates(d, s);
  const Matrix3d& R = k.R_IP;
  const Vector3d& w = s.w_IP_P_radps;
  const Vector3d g_I(0.0, 0.0, d.gravity_mps2);
  const Matrix3d& J_p = d.payload_inertia_P_kgm2;
  const int size = 6 + 4 * n;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(size, size);
  VectorXd b = VectorXd::Zero(size);
  K.block<3, 3>(0, 0) = d.payload_mass_kg * Matrix3d::Identity();
  b.head<3>() = d.payload_mass_kg * g_I + in.disturbance_force_I_N;
  K.block<3, 3>(3, 3) = J_p;
  b.segment<3>(3) = in.disturbance_torque_P_Nm - w.cross(J_p * w);
  for (int j = 0; j < n; ++j) {
    const auto& q = d.quads[j];
    const Vector3d& L = k.L_I[j];
    const Vector3d& t = q.anchor_P_m;
    const int iq = 6 + 3 * j;
    const int il = 6 + 3 * n + j;
    K.block<3, 1>(0, il) = -L;
    K.block<3, 1>(3, il) = -Hat(t) * R.transpose() * L;
    K.block<3, 3>(iq, iq) = q.mass_kg * Matrix3d::Identity();
    K.block<3, 1>(iq, il) = L;
    b.segment<3>(iq) = q.mass_kg * g_I + LiftForce(s, in, j) + in.quad_disturbance_force_I_N[j];
    // Lᵀ(a_q − a_p − R(α×t) − R(ω×(ω×t))) + L̇ᵀL̇ = 0.
    K.block<1, 3>(il, iq) = L.transpose();
    K.block<1, 3>(il, 0) = -L.transpose();
    K.block<1, 3>(il, 3) = L.transpose() * R * Hat(t);
    b(il) = -k.Ldot_I[j].squaredNorm() + L.dot(R * w.cross(w.cross(t)));
  }
  const VectorXd X = K.fullPivLu().solve(b);
  FullAcceleration a;
  a.a_p = X.head<3>();
  a.alpha_p = X.segment<3>(3);
  for (int j = 0; j < n; ++j) {
    const auto& q = d.quads[j];
    const Vector3d a_q = X.segment<3>(6 + 3 * j);
    const Vector3d Lddot =
        a_q - a.a_p - R * a.alpha_p.cross(q.anchor_P_m) - R * w.cross(w.cross(q.anchor_P_m));
    a.a_q.push_back(a_q);
    a.rddot.push_back(Lddot.head<2>());
    a.tension_N.push_back(X(6 + 3 * n + j) * q.cable_length_m);
    const Vector3d wj = s.w_Ij_B_radps[j];
    a.alpha_q.push_back(q.inertia_B_kgm2.inverse() *
                        (in.torque_B_Nm[j] - wj.cross(q.inertia_B_kgm2 * wj)));
  }
  return a;
}

// All accelerations stacked [a_p, α_p, r̈_j, a_qj, ω̇_j].
VectorXd Stack(const Vector3d& a_p, const Vector3d& alpha_p, const std::vector<Vector2d>& rddot,
               const std::vector<Vector3d>& a_q, const std::vector<Vector3d>& alpha_q) {
  const int n = static_cast<int>(rddot.size());
  VectorXd v(6 + 8 * n);
  v << a_p, alpha_p, VectorXd::Zero(8 * n);
  for (int j = 0; j < n; ++j) {
    v.segment<2>(6 + 2 * j) = rddot[j];
    v.segment<3>(6 + 2 * n + 3 * j) = a_q[j];
    v.segment<3>(6 + 5 * n + 3 * j) = alpha_q[j];
  }
  return v;
}

struct Agreement {
  double acceleration = 0.0;  // max over states of ‖Δa‖∞ / ‖a_full‖∞
  double tension = 0.0;       // max over states of max_j |ΔT_j| / max_j |T_full,j|
};

Agreement CompareWithFullModel(const SlungLoadDescription& d, int num_states, unsigned seed) {
  std::mt19937 rng(seed);
  KaneSlungLoadModel plant("kane", d);
  auto context = plant.CreateDefaultContext();
  Agreement worst;
  for (int i = 0; i < num_states; ++i) {
    const SlungLoadState s = RandomState(d, rng, 0.75, 1.0);
    const SlungLoadInput in = RandomInput(d.num_quads(), rng);
    plant.SetState(context.get(), s);
    const SlungLoadAcceleration red = plant.CalcAcceleration(*context, in);
    const std::vector<double> signed_tension = plant.CalcSignedTension(*context, in);
    const FullAcceleration full = SolveFullModel(d, s, in);
    const VectorXd a_red =
        Stack(red.a_IP_I_mps2, red.alpha_IP_P_radps2, red.rddot_I_mps2, red.a_Ij_I_mps2,
              red.alpha_Ij_B_radps2);
    const VectorXd a_full = Stack(full.a_p, full.alpha_p, full.rddot, full.a_q, full.alpha_q);
    worst.acceleration = std::max(worst.acceleration, (a_red - a_full).lpNorm<Eigen::Infinity>() /
                                                          a_full.lpNorm<Eigen::Infinity>());
    double t_scale = 0.0, t_err = 0.0;
    for (int j = 0; j < d.num_quads(); ++j) {
      t_scale = std::max(t_scale, std::abs(full.tension_N[j]));
      t_err = std::max(t_err, std::abs(signed_tension[j] - full.tension_N[j]));
      // The reported tension is the signed one clamped at 0.
      EXPECT_EQ(red.tension_N[j], std::max(0.0, signed_tension[j]));
    }
    worst.tension = std::max(worst.tension, t_err / t_scale);
  }
  return worst;
}

// Accelerations and tensions of the Kane model match the full constrained Newton–Euler model (Table 1, N = 3).
TEST(KaneSlungLoadModelTest, MatchesFullModelTable1) {
  const Agreement a = CompareWithFullModel(Table1Description(), 500, 101);
  std::printf("N=3 Table 1: max relative acceleration error %.3e, tension error %.3e\n",
              a.acceleration, a.tension);
  EXPECT_LT(a.acceleration, 1e-10);
  EXPECT_LT(a.tension, 1e-10);
}

// Same agreement for N = 4 and N = 6 with random anchors, masses, inertias and cable lengths.
TEST(KaneSlungLoadModelTest, MatchesFullModelRandomGeometries) {
  for (int n : {4, 6}) {
    std::mt19937 rng(200 + n);
    const SlungLoadDescription d = RandomDescription(n, rng);
    const Agreement a = CompareWithFullModel(d, 500, 300 + n);
    std::printf("N=%d random: max relative acceleration error %.3e, tension error %.3e\n", n,
                a.acceleration, a.tension);
    EXPECT_LT(a.acceleration, 1e-10) << "N = " << n;
    EXPECT_LT(a.tension, 1e-10) << "N = " << n;
  }
}

// M is symmetric positive definite and ½uᵀMu is the kinetic energy of translation and payload rotation.
TEST(KaneSlungLoadModelTest, MassMatrixSymmetricPositiveDefiniteAndKinetic) {
  for (int n : {3, 4, 6}) {
    std::mt19937 rng(400 + n);
    const SlungLoadDescription d = n == 3 ? Table1Description() : RandomDescription(n, rng);
    KaneSlungLoadModel plant("kane", d);
    double min_eig = 1e300;
    for (int i = 0; i < 200; ++i) {
      const SlungLoadState s = RandomState(d, rng, 0.95, 1.0);
      const Eigen::MatrixXd M = plant.CalcMassMatrix(s);
      ASSERT_EQ(M.rows(), plant.num_generalized_speeds());
      EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15 * M.cwiseAbs().maxCoeff());
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
      min_eig = std::min(min_eig, eig.eigenvalues().minCoeff());
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
      const VectorXd u = plant.CalcGeneralizedSpeeds(s);
      const FullKinematics k = ToFullCoordinates(d, s);
      double ke = 0.5 * d.payload_mass_kg * s.v_IP_I_mps.squaredNorm() +
                  0.5 * s.w_IP_P_radps.dot(d.payload_inertia_P_kgm2 * s.w_IP_P_radps);
      for (int j = 0; j < n; ++j) ke += 0.5 * d.quads[j].mass_kg * k.v_q_I[j].squaredNorm();
      EXPECT_NEAR(0.5 * u.dot(M * u), ke, 1e-12 * ke);
    }
    std::printf("N=%d: min eigenvalue of M over 200 states %.4f\n", n, min_eig);
  }
}

// Fixed-step RK4 on the plant's CalcTimeDerivatives.
void StepRk4(const KaneSlungLoadModel& plant, Context* context, double h) {
  const VectorXd x0 = context->get_continuous_state();
  const double t0 = context->get_time();
  VectorXd k1, k2, k3, k4;
  plant.CalcTimeDerivatives(*context, &k1);
  context->get_mutable_continuous_state() = x0 + 0.5 * h * k1;
  context->SetTime(t0 + 0.5 * h);
  plant.CalcTimeDerivatives(*context, &k2);
  context->get_mutable_continuous_state() = x0 + 0.5 * h * k2;
  plant.CalcTimeDerivatives(*context, &k3);
  context->get_mutable_continuous_state() = x0 + h * k3;
  context->SetTime(t0 + h);
  plant.CalcTimeDerivatives(*context, &k4);
  context->get_mutable_continuous_state() = x0 + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Relative energy drift over 2 s of free fall (no thrust, torque or disturbance), per unit of initial kinetic energy.
double EnergyDrift(const SlungLoadDescription& d, unsigned seed, double h) {
  std::mt19937 rng(seed);
  KaneSlungLoadModel plant("kane", d);
  auto context = plant.CreateDefaultContext();
  const SlungLoadState s0 = RandomState(d, rng, 0.4, 0.15);
  plant.SetState(context.get(), s0);
  FixInputs(plant, context.get(), SlungLoadInput::Zero(d.num_quads()));
  const double ke0 = plant.CalcMechanicalEnergy(s0) -
                     plant.CalcMechanicalEnergy([&] {
                       SlungLoadState rest = s0;
                       rest.v_IP_I_mps.setZero();
                       rest.w_IP_P_radps.setZero();
                       for (auto& v : rest.cable_tip_velocity_I_mps) v.setZero();
                       for (auto& w : rest.w_Ij_B_radps) w.setZero();
                       return rest;
                     }());
  const auto& energy = plant.GetOutputPort("energy");
  const double e0 = energy.Eval(*context)(0);
  double drift = 0.0;
  const int steps = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i < steps; ++i) {
    StepRk4(plant, context.get(), h);
    drift = std::max(drift, std::abs(energy.Eval(*context)(0) - e0));
  }
  return drift / ke0;
}

// Mechanical energy is conserved without thrust, torques and disturbances (RK4, 2 s); at large steps the drift converges at 4th order.
TEST(KaneSlungLoadModelTest, EnergyConservedInFreeFall) {
  std::mt19937 rng(500);
  const SlungLoadDescription d4 = RandomDescription(4, rng);
  for (const SlungLoadDescription& d : {Table1Description(), d4}) {
    const double drift_fine = EnergyDrift(d, 501, 1e-3);
    const double drift_20ms = EnergyDrift(d, 501, 20e-3);
    const double drift_40ms = EnergyDrift(d, 501, 40e-3);
    std::printf("N=%d energy drift / KE0: %.3e (h = 1 ms), %.3e (20 ms), %.3e (40 ms)\n",
                d.num_quads(), drift_fine, drift_20ms, drift_40ms);
    EXPECT_LT(drift_fine, 1e-9);
    // RK4 truncation error: doubling the step multiplies it by about 2^4 = 16.
    EXPECT_GT(drift_40ms / drift_20ms, 10.0);
    EXPECT_LT(drift_40ms / drift_20ms, 40.0);
  }
}

// Linear and angular momentum balance: d/dt p = Σ external forces, d/dt H_O = Σ external moments about O.
TEST(KaneSlungLoadModelTest, MomentumBalance) {
  for (int n : {3, 4, 6}) {
    std::mt19937 rng(600 + n);
    const SlungLoadDescription d = n == 3 ? Table1Description() : RandomDescription(n, rng);
    KaneSlungLoadModel plant("kane", d);
    auto context = plant.CreateDefaultContext();
    const Vector3d g_I(0.0, 0.0, d.gravity_mps2);
    double worst_p = 0.0, worst_h = 0.0;
    for (int i = 0; i < 200; ++i) {
      const SlungLoadState s = RandomState(d, rng, 0.75, 1.0);
      const SlungLoadInput in = RandomInput(n, rng);
      plant.SetState(context.get(), s);
      const SlungLoadAcceleration a = plant.CalcAcceleration(*context, in);
      const FullKinematics k = ToFullCoordinates(d, s);
      const Matrix3d& R = k.R_IP;
      const Matrix3d& J_p = d.payload_inertia_P_kgm2;
      const Vector3d& w = s.w_IP_P_radps;
      Vector3d pdot = d.payload_mass_kg * a.a_IP_I_mps2;
      Vector3d force = d.payload_mass_kg * g_I + in.disturbance_force_I_N;
      Vector3d hdot = d.payload_mass_kg * s.p_IP_I_m.cross(a.a_IP_I_mps2) +
                      R * (J_p * a.alpha_IP_P_radps2 + w.cross(J_p * w));
      Vector3d moment = s.p_IP_I_m.cross(force) + R * in.disturbance_torque_P_Nm;
      for (int j = 0; j < n; ++j) {
        const auto& q = d.quads[j];
        const Matrix3d R_j = s.q_Ij[j].normalized().toRotationMatrix();
        const Vector3d& wj = s.w_Ij_B_radps[j];
        const Vector3d f_j = q.mass_kg * g_I + LiftForce(s, in, j) + in.quad_disturbance_force_I_N[j];
        pdot += q.mass_kg * a.a_Ij_I_mps2[j];
        force += f_j;
        hdot += q.mass_kg * k.p_q_I[j].cross(a.a_Ij_I_mps2[j]) +
                R_j * (q.inertia_B_kgm2 * a.alpha_Ij_B_radps2[j] + wj.cross(q.inertia_B_kgm2 * wj));
        moment += k.p_q_I[j].cross(f_j) + R_j * in.torque_B_Nm[j];
      }
      worst_p = std::max(worst_p, (pdot - force).norm() / force.norm());
      worst_h = std::max(worst_h, (hdot - moment).norm() / moment.norm());
    }
    std::printf("N=%d: max relative linear momentum residual %.3e, angular %.3e\n", n, worst_p,
                worst_h);
    EXPECT_LT(worst_p, 1e-9);
    EXPECT_LT(worst_h, 1e-9);
  }
}

// SetState refuses a cable at or below the horizontal and names the cable and the values.
TEST(KaneSlungLoadModelTest, SetStateRefusesHorizontalCable) {
  KaneSlungLoadModel plant("kane", Table1Description());
  auto context = plant.CreateDefaultContext();
  SlungLoadState s = SlungLoadState::AtRest(3);
  s.cable_tip_I_m[1] = Vector2d(0.6, 0.8);  // |r_2| = 1.0 m > l = 0.98 m
  try {
    plant.SetState(context.get(), s);
    FAIL() << "SetState accepted |r_2| = 1 m";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cable 2: |r_j| = 1 m >= l_j = 0.98 m"), std::string::npos) << msg;
  }
  s.cable_tip_I_m[1] = Vector2d(0.98, 0.0);  // exactly horizontal
  EXPECT_THROW(plant.SetState(context.get(), s), std::invalid_argument);
}

// CalcTimeDerivatives refuses (std::domain_error) a state vector with |r_j| >= l_j.
TEST(KaneSlungLoadModelTest, DerivativesRefuseHorizontalCable) {
  KaneSlungLoadModel plant("kane", Table1Description());
  auto context = plant.CreateDefaultContext();
  FixInputs(plant, context.get(), SlungLoadInput::Zero(3));
  VectorXd xdot;
  EXPECT_NO_THROW(plant.CalcTimeDerivatives(*context, &xdot));
  context->get_mutable_continuous_state().segment<2>(plant.cable_tip_index(2)) << 0.0, 0.99;
  try {
    plant.CalcTimeDerivatives(*context, &xdot);
    FAIL() << "CalcTimeDerivatives accepted |r_3| = 0.99 m";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("cable 3"), std::string::npos) << e.what();
  }
}

// GetState(SetState(s)) returns s.
TEST(KaneSlungLoadModelTest, StateRoundTrip) {
  std::mt19937 rng(700);
  const SlungLoadDescription d = RandomDescription(4, rng);
  KaneSlungLoadModel plant("kane", d);
  auto context = plant.CreateDefaultContext();
  for (int i = 0; i < 50; ++i) {
    const SlungLoadState s = RandomState(d, rng, 0.99, 1.0);
    plant.SetState(context.get(), s);
    const SlungLoadState g = plant.GetState(*context);
    double err = (g.p_IP_I_m - s.p_IP_I_m).cwiseAbs().maxCoeff();
    err = std::max(err, (g.q_IP.coeffs() - s.q_IP.coeffs()).cwiseAbs().maxCoeff());
    err = std::max(err, (g.v_IP_I_mps - s.v_IP_I_mps).cwiseAbs().maxCoeff());
    err = std::max(err, (g.w_IP_P_radps - s.w_IP_P_radps).cwiseAbs().maxCoeff());
    for (int j = 0; j < 4; ++j) {
      err = std::max(err, (g.cable_tip_I_m[j] - s.cable_tip_I_m[j]).cwiseAbs().maxCoeff());
      err = std::max(err, (g.cable_tip_velocity_I_mps[j] - s.cable_tip_velocity_I_mps[j]).cwiseAbs().maxCoeff());
      err = std::max(err, (g.q_Ij[j].coeffs() - s.q_Ij[j].coeffs()).cwiseAbs().maxCoeff());
      err = std::max(err, (g.w_Ij_B_radps[j] - s.w_Ij_B_radps[j]).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(err, 1e-14);
  }
}

// Table 1 hover: vertical cables, level quads, thrust m_j g + m_p g/3 give zero acceleration and tension m_p g/3.
TEST(KaneSlungLoadModelTest, HoverEquilibrium) {
  const SlungLoadDescription d = Table1Description();
  KaneSlungLoadModel plant("kane", d);
  auto context = plant.CreateDefaultContext();
  const double g = d.gravity_mps2;
  SlungLoadInput in = SlungLoadInput::Zero(3);
  for (int j = 0; j < 3; ++j) in.thrust_N[j] = d.quads[j].mass_kg * g + d.payload_mass_kg * g / 3.0;
  FixInputs(plant, context.get(), in);
  VectorXd xdot;
  plant.CalcTimeDerivatives(*context, &xdot);
  EXPECT_LT(xdot.cwiseAbs().maxCoeff(), 1e-12);
  const VectorXd& tension = plant.GetOutputPort("cable_tension").Eval(*context);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(tension(j), d.payload_mass_kg * g / 3.0, 1e-12);
  EXPECT_LT(plant.GetOutputPort("quad_acceleration").Eval(*context).cwiseAbs().maxCoeff(), 1e-12);
}

// A quad pushed down faster than the payload falls compresses its rod: signed tension < 0, reported tension 0.
TEST(KaneSlungLoadModelTest, CompressedCableReportedAsZeroTension) {
  KaneSlungLoadModel plant("kane", Table1Description());
  auto context = plant.CreateDefaultContext();
  SlungLoadInput in = SlungLoadInput::Zero(3);
  in.quad_disturbance_force_I_N[0] = Vector3d(0.0, 0.0, 50.0);
  FixInputs(plant, context.get(), in);
  const VectorXd& signed_tension = plant.GetOutputPort("cable_tension_signed").Eval(*context);
  const VectorXd& tension = plant.GetOutputPort("cable_tension").Eval(*context);
  EXPECT_LT(signed_tension(0), -1.0);
  EXPECT_EQ(tension(0), 0.0);
  const VectorXd& taut = plant.GetOutputPort("cable_taut").Eval(*context);
  EXPECT_EQ(taut, VectorXd::Ones(3));
}

// Attachment offsets d_j ≠ 0 are refused unless ignored, and then modelled as 0.
TEST(KaneSlungLoadModelTest, AttachmentOffsets) {
  SlungLoadDescription d = Table1Description();
  d.quads[1].attachment_B_m = Vector3d(0.0, 0.0, -0.05);
  try {
    KaneSlungLoadModel plant("kane", d);
    FAIL() << "accepted a nonzero attachment offset";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("quadrotor[2].attachment_m = [0, 0, -0.05]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ignore_attachment_offsets"), std::string::npos) << msg;
  }
  const KaneSlungLoadModel plant("kane", d, /*ignore_attachment_offsets=*/true);
  EXPECT_TRUE(plant.description().quads[1].attachment_B_m.isZero(0.0));
  // Its accelerations are those of the zero-offset model.
  const KaneSlungLoadModel reference("kane", Table1Description());
  std::mt19937 rng(800);
  const SlungLoadState s = RandomState(d, rng, 0.5, 1.0);
  const SlungLoadInput in = RandomInput(3, rng);
  auto c1 = plant.CreateDefaultContext();
  auto c2 = reference.CreateDefaultContext();
  plant.SetState(c1.get(), s);
  reference.SetState(c2.get(), s);
  EXPECT_EQ(plant.CalcAcceleration(*c1, in).a_IP_I_mps2,
            reference.CalcAcceleration(*c2, in).a_IP_I_mps2);
}

// ProjectState normalizes the quaternions and removes the error estimate's radial component.
TEST(KaneSlungLoadModelTest, ProjectStateNormalizesQuaternions) {
  KaneSlungLoadModel plant("kane", Table1Description());
  auto context = plant.CreateDefaultContext();
  ASSERT_TRUE(plant.has_state_projection());
  VectorXd& x = context->get_mutable_continuous_state();
  const Eigen::Vector4d q_raw(0.9, 0.3, -0.2, 0.1);
  x.segment<4>(plant.payload_quaternion_index()) = 1.01 * q_raw;
  x.segment<4>(plant.quad_quaternion_index(2)) = 0.97 * q_raw;
  VectorXd err = VectorXd::Zero(x.size());
  err.segment<4>(plant.payload_quaternion_index()) = Eigen::Vector4d(1e-6, 2e-6, -1e-6, 3e-6);
  ASSERT_TRUE(plant.ProjectState(context.get(), 1e-10, &err));
  const VectorXd& xp = context->get_continuous_state();
  const Eigen::Vector4d q = q_raw.normalized();
  EXPECT_LT((xp.segment<4>(plant.payload_quaternion_index()) - q).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((xp.segment<4>(plant.quad_quaternion_index(2)) - q).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(q.dot(err.segment<4>(plant.payload_quaternion_index())), 0.0, 1e-21);
  EXPECT_GT(err.segment<4>(plant.payload_quaternion_index()).norm(), 1e-6);
  context->get_mutable_continuous_state().segment<4>(plant.quad_quaternion_index(0)).setZero();
  EXPECT_FALSE(plant.ProjectState(context.get(), 1e-10, nullptr));
}

// In the Simulator (CVODE BDF with projection), free fall conserves energy and the quaternions stay unit.
TEST(KaneSlungLoadModelTest, SimulatorConservesEnergyWithProjection) {
  const SlungLoadDescription d = Table1Description();
  KaneSlungLoadModel plant("kane", d);
  auto context = plant.CreateDefaultContext();
  std::mt19937 rng(900);
  const SlungLoadState s0 = RandomState(d, rng, 0.4, 0.15);
  plant.SetState(context.get(), s0);
  FixInputs(plant, context.get(), SlungLoadInput::Zero(3));
  const double e0 = plant.GetOutputPort("energy").Eval(*context)(0);
  double ke0 = 0.5 * d.payload_mass_kg * s0.v_IP_I_mps.squaredNorm();
  const FullKinematics k0 = ToFullCoordinates(d, s0);
  for (int j = 0; j < 3; ++j) ke0 += 0.5 * d.quads[j].mass_kg * k0.v_q_I[j].squaredNorm();
  SimulatorConfig config;
  config.accuracy = 1e-10;
  Simulator simulator(plant, std::move(context), config);
  const SimulatorStatus status = simulator.AdvanceTo(2.0);
  ASSERT_TRUE(status.succeeded()) << status.ToString();
  const Context& c = simulator.get_context();
  const double drift = std::abs(plant.GetOutputPort("energy").Eval(c)(0) - e0) / ke0;
  std::printf("Simulator (cvode_bdf, accuracy 1e-10): energy drift / KE0 = %.3e, %ld projections\n",
              drift, simulator.statistics().projections);
  EXPECT_LT(drift, 1e-6);
  EXPECT_GT(simulator.statistics().projections, 0);
  const VectorXd& x = c.get_continuous_state();
  EXPECT_NEAR(x.segment<4>(plant.payload_quaternion_index()).norm(), 1.0, 1e-12);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(x.segment<4>(plant.quad_quaternion_index(j)).norm(), 1.0, 1e-12);
  }
}

// A cable swung past the horizontal makes the Simulator fail (not continue) at the validity limit.
TEST(KaneSlungLoadModelTest, SimulatorFailsWhenCableReachesHorizontal) {
  KaneSlungLoadModel plant("kane", Table1Description());
  auto context = plant.CreateDefaultContext();
  SlungLoadState s = SlungLoadState::AtRest(3);
  s.cable_tip_I_m[0] = Vector2d(0.8, 0.0);
  s.cable_tip_velocity_I_mps[0] = Vector2d(5.0, 0.0);  // outward: reaches |r_1| = l within ~0.05 s
  plant.SetState(context.get(), s);
  FixInputs(plant, context.get(), SlungLoadInput::Zero(3));
  Simulator simulator(plant, std::move(context));
  const SimulatorStatus status = simulator.AdvanceTo(1.0);
  std::printf("horizontal cable: %s\n", status.ToString().c_str());
  EXPECT_EQ(status.outcome, SimulatorStatus::Outcome::kFailed);
  EXPECT_LT(status.time_s, 0.2);
  EXPECT_NE(status.ToString().find("cable 1"), std::string::npos) << status.ToString();
  const SlungLoadState last = plant.GetState(simulator.get_context());
  EXPECT_LT(last.cable_tip_I_m[0].norm(), 0.98);
}

}  // namespace
}  // namespace slung::plant

#include "ude_estimator.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "attitude_reference.h"
#include "control_configuration.h"
#include "disturbance_truth.h"
#include "kane_slung_load_model.h"
#include "slung_load_description.h"
#include "so3.h"

namespace slung::estimation {
namespace {

using math::SlungLoadMeasurement;

// A rigid translation with constant acceleration a, consistent with the dynamics
// under constant disturbances: cable forces on the payload u_j = a_j U + a_j R_IP E_j M
// (U = m_p(a − g) − Δ_t, M = −Δ_r, Eq. 12–13), cables along u_j, and lifts
// f_L,j = m_j(a − g) − Δ_j + u_j realized by thrust and attitude (Eq. 19).
struct RigidTranslation {
  plant::SlungLoadDescription d = plant::Table1Description();
  Eigen::Vector3d x0{5, 5, -3}, v0, a;
  Eigen::Matrix3d R_IP;
  Eigen::Vector3d delta_t{0.2, -0.1, 0.3}, delta_r{-0.3, 0.25, 0.2};
  std::vector<Eigen::Vector3d> delta_j = {{0.1, 0.2, 0.3}, {-0.1, -0.1, 0.25}, {-0.3, 0.3, -0.15}};
  std::vector<Eigen::Vector2d> r;
  std::vector<Eigen::Matrix3d> R_Ij;
  std::vector<double> thrust;

  RigidTranslation(const Eigen::Vector3d& v0_in, const Eigen::Vector3d& a_in,
                   const Eigen::Matrix3d& R_in, bool quad_disturbances = true)
      : v0(v0_in), a(a_in), R_IP(R_in) {
    if (!quad_disturbances) delta_j.assign(3, Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> t;
    for (const auto& q : d.quads) t.push_back(q.anchor_P_m);
    const control::ControlConfiguration c(t);
    const Eigen::Vector3d g(0, 0, d.gravity_mps2);
    const Eigen::Vector3d U = d.payload_mass_kg * (a - g) - delta_t;
    const Eigen::Vector3d M = -delta_r;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d u = c.a(j) * U + c.a(j) * R_IP * c.E(j) * M;
      r.push_back(d.quads[j].cable_length_m * u.head<2>() / u.norm());
      const Eigen::Vector3d f_L = d.quads[j].mass_kg * (a - g) - delta_j[j] + u;
      const control::AttitudeReference att = control::CalcAttitudeReference(f_L, 0.3 * j, 1.4);
      R_Ij.push_back(att.R_Ij_d);
      thrust.push_back(att.thrust_N);
    }
  }
  Eigen::Vector3d v(double time) const { return v0 + a * time; }
  EffectiveDisturbances Truth() const {
    return DisturbanceTruth::Calc(d, R_IP, r, delta_t, delta_r, delta_j);
  }
  plant::SlungLoadState State(double time) const {
    plant::SlungLoadState s = plant::SlungLoadState::AtRest(3);
    s.p_IP_I_m = x0 + v0 * time + 0.5 * a * time * time;
    s.q_IP = Eigen::Quaterniond(R_IP);
    s.v_IP_I_mps = v(time);
    s.cable_tip_I_m = r;
    for (int j = 0; j < 3; ++j) s.q_Ij[j] = Eigen::Quaterniond(R_Ij[j]);
    return s;
  }
};

// Fixes every estimator input from a plant state, the thrusts and the specific forces.
void FixInputs(const UdeEstimator& e, Context* context, const plant::SlungLoadState& s,
               const std::vector<double>& thrust, const Eigen::VectorXd& specific_force) {
  const int n = e.num_quads();
  Eigen::VectorXd R(9), r(2 * n), v(2 * n), q(4 * n), f(n);
  math::MatrixToRowMajor(s.q_IP.normalized().toRotationMatrix(), &R, 0);
  for (int j = 0; j < n; ++j) {
    r.segment<2>(2 * j) = s.cable_tip_I_m[j];
    v.segment<2>(2 * j) = s.cable_tip_velocity_I_mps[j];
    const Eigen::Quaterniond qj = s.q_Ij[j].normalized();
    q.segment<4>(4 * j) << qj.w(), qj.x(), qj.y(), qj.z();
    f(j) = thrust[j];
  }
  e.GetInputPort("payload_velocity").FixValue(context, s.v_IP_I_mps);
  e.GetInputPort("payload_rotation").FixValue(context, R);
  e.GetInputPort("payload_angular_velocity").FixValue(context, s.w_IP_P_radps);
  e.GetInputPort("cable_tip").FixValue(context, r);
  e.GetInputPort("cable_tip_velocity").FixValue(context, v);
  e.GetInputPort("quad_quaternion").FixValue(context, q);
  e.GetInputPort("thrust").FixValue(context, f);
  if (e.config().use_imu) e.GetInputPort("quad_specific_force").FixValue(context, specific_force);
}

void RunUpdate(const UdeEstimator& e, Context* context) {
  DiscreteValues next = context->CopyDiscreteValues();
  e.periodic_events().at(0).update(*context, &next);
  context->SetDiscreteValues(std::move(next));
}

// Errors ‖Δ̂ − Δ‖ of the current outputs: [T, R, max over j of ⊥j].
Eigen::Vector3d Errors(const UdeEstimator& e, const Context& context, const EffectiveDisturbances& truth) {
  const Eigen::VectorXd dT = e.GetOutputPort("delta_T_hat").Eval(context);
  const Eigen::VectorXd dR = e.GetOutputPort("delta_R_hat").Eval(context);
  const Eigen::VectorXd dp = e.GetOutputPort("delta_perp_hat").Eval(context);
  double perp = 0.0;
  for (int j = 0; j < e.num_quads(); ++j) {
    perp = std::max(perp, (dp.segment<3>(3 * j) - truth.delta_perp_I_N[j]).norm());
  }
  return Eigen::Vector3d((dT - truth.delta_T_I_N).norm(), (dR - truth.delta_R_P_Nm).norm(), perp);
}

double MaxPerpNorm(const EffectiveDisturbances& truth) {
  double m = 0.0;
  for (const auto& p : truth.delta_perp_I_N) m = std::max(m, p.norm());
  return m;
}

// Drives the estimator along a rigid translation; checks zero initial estimates, each estimate
// within 1% of the truth after 5 of its time constants, and exact convergence after 300 s.
void CheckConvergence(const RigidTranslation& traj, bool use_imu) {
  UdeEstimatorConfig config;
  config.use_imu = use_imu;
  const UdeEstimator e("ude", traj.d, config);
  auto context = e.CreateDefaultContext();
  const EffectiveDisturbances truth = traj.Truth();
  const Eigen::Vector3d g(0, 0, traj.d.gravity_mps2);
  Eigen::VectorXd a_s(9);
  for (int j = 0; j < 3; ++j) a_s.segment<3>(3 * j) = traj.R_Ij[j].transpose() * (traj.a - g);
  const double Ts = config.period_s;
  const Eigen::Vector3d norms(truth.delta_T_I_N.norm(), truth.delta_R_P_Nm.norm(), MaxPerpNorm(truth));
  const Eigen::Vector3d check_time(5.0 / config.gains.lambda_T_per_s,
                                   5.0 / config.gains.lambda_R_per_s,
                                   5.0 / config.gains.kappa_per_s);
  for (int k = 0; k <= 30000; ++k) {
    const double t = k * Ts;
    context->SetTime(t);
    FixInputs(e, context.get(), traj.State(t), traj.thrust, a_s);
    RunUpdate(e, context.get());
    const Eigen::Vector3d err = Errors(e, *context, truth);
    if (k == 0) {
      EXPECT_LT(e.GetOutputPort("delta_T_hat").Eval(*context).norm(), 1e-12);
      EXPECT_LT(e.GetOutputPort("delta_R_hat").Eval(*context).norm(), 1e-12);
      EXPECT_LT(e.GetOutputPort("delta_perp_hat").Eval(*context).norm(), 1e-12);
    }
    for (int i = 0; i < 3; ++i) {
      if (std::abs(t - check_time(i)) < 0.5 * Ts) {
        EXPECT_LT(err(i), 0.01 * norms(i)) << "estimate " << i << " at t = " << t << " s";
        std::printf("estimate %d at t = %.1f s: |error| = %.3e, |truth| = %.3e (%.2f%%)\n", i, t,
                    err(i), norms(i), 100 * err(i) / norms(i));
      }
    }
    if (k == 30000) {
      EXPECT_LT(err.maxCoeff(), 1e-9 * norms.maxCoeff());
    }
  }
}

// Hover at rest with Table 4's constant disturbances: every estimate converges to the truth.
TEST(UdeEstimator, ConvergesAtRest) {
  CheckConvergence(RigidTranslation(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                    Eigen::Matrix3d::Identity()),
                   false);
}

// Accelerating rigid translation (momentum varies) with a tilted payload: converges to the truth.
TEST(UdeEstimator, ConvergesWhileAccelerating) {
  CheckConvergence(RigidTranslation(Eigen::Vector3d(3, -1, 0.5), Eigen::Vector3d(0.3, -0.2, 0.1),
                                    math::RotationZYX(0.4, 0.05, 10.0 * M_PI / 180)),
                   false);
}

// The accelerometer form of Eq. (16) converges as well.
TEST(UdeEstimator, ImuFormConverges) {
  CheckConvergence(RigidTranslation(Eigen::Vector3d(3, -1, 0.5), Eigen::Vector3d(0.3, -0.2, 0.1),
                                    math::RotationZYX(0.4, 0.05, 10.0 * M_PI / 180)),
                   true);
}

// The synthetic rigid translation is a solution of the Kane reduced model (so the tests above
// drive the estimator with a physically consistent trajectory).
TEST(UdeEstimator, SyntheticTrajectoryIsKaneConsistent) {
  const RigidTranslation traj(Eigen::Vector3d(3, -1, 0.5), Eigen::Vector3d(0.3, -0.2, 0.1),
                              math::RotationZYX(0.4, 0.05, 10.0 * M_PI / 180));
  const plant::KaneSlungLoadModel kane("kane", traj.d);
  auto context = kane.CreateDefaultContext();
  kane.SetState(context.get(), traj.State(1.0));
  plant::SlungLoadInput in = plant::SlungLoadInput::Zero(3);
  in.thrust_N = traj.thrust;
  in.disturbance_force_I_N = traj.delta_t;
  in.disturbance_torque_P_Nm = traj.delta_r;
  in.quad_disturbance_force_I_N = traj.delta_j;
  const plant::SlungLoadAcceleration acc = kane.CalcAcceleration(*context, in);
  EXPECT_LT((acc.a_IP_I_mps2 - traj.a).norm(), 1e-12);
  EXPECT_LT(acc.alpha_IP_P_radps2.norm(), 1e-12);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(acc.rddot_I_mps2[j].norm(), 1e-12);
    EXPECT_LT((acc.a_Ij_I_mps2[j] - traj.a).norm(), 1e-12);
  }
}

// RK4 step of the Kane model's continuous state with inputs fixed in the context.
void Rk4(const plant::KaneSlungLoadModel& kane, Context* context, double h) {
  const Eigen::VectorXd x0 = context->get_continuous_state();
  const double t0 = context->get_time();
  Eigen::VectorXd k[4];
  const double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int i = 0; i < 4; ++i) {
    context->SetTime(t0 + c[i] * h);
    context->get_mutable_continuous_state() = i == 0 ? x0 : Eigen::VectorXd(x0 + c[i] * h * k[i - 1]);
    kane.CalcTimeDerivatives(*context, &k[i]);
  }
  context->SetTime(t0 + h);
  context->get_mutable_continuous_state() = x0 + h / 6 * (k[0] + 2 * k[1] + 2 * k[2] + k[3]);
  kane.ProjectState(context, 1e-12, nullptr);
}

// On a swinging, rotating Kane trajectory with payload disturbances only (Δ_T = Δ_t, Δ_R = Δ_r
// constant), the estimates reach 1% of the truth after 5 time constants.
TEST(UdeEstimator, ConvergesOnSwingingKaneTrajectory) {
  // Static equilibrium without quad disturbances, then perturbed: constant thrusts and attitudes.
  const RigidTranslation traj(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                              Eigen::Matrix3d::Identity(), false);
  const plant::KaneSlungLoadModel kane("kane", traj.d);
  auto plant_context = kane.CreateDefaultContext();
  plant::SlungLoadState s = traj.State(0.0);
  s.w_IP_P_radps = Eigen::Vector3d(0.05, -0.08, 0.1);
  s.cable_tip_velocity_I_mps = {{0.1, 0.0}, {0.0, -0.1}, {0.05, 0.05}};
  kane.SetState(plant_context.get(), s);
  Eigen::VectorXd f(3), dq = Eigen::VectorXd::Zero(9);
  for (int j = 0; j < 3; ++j) f(j) = traj.thrust[j];
  kane.GetInputPort("thrust").FixValue(plant_context.get(), f);
  kane.GetInputPort("torque").FixValue(plant_context.get(), Eigen::VectorXd::Zero(9));
  kane.GetInputPort("disturbance_payload_force").FixValue(plant_context.get(), traj.delta_t);
  kane.GetInputPort("disturbance_payload_torque").FixValue(plant_context.get(), traj.delta_r);
  kane.GetInputPort("disturbance_quad_force").FixValue(plant_context.get(), dq);

  // The open-loop equilibrium is unstable (constant lift directions), so the run is kept to 5 s
  // with faster rates: λ_T = λ_R = 1/s, κ = 2/s (T_s·rate ≤ 0.02).
  UdeEstimatorConfig config;
  config.gains.lambda_T_per_s = 1.0;
  config.gains.lambda_R_per_s = 1.0;
  config.gains.kappa_per_s = 2.0;
  const UdeEstimator e("ude", traj.d, config);
  auto context = e.CreateDefaultContext();
  const double Ts = e.config().period_s;
  const int substeps = 10;
  double max_swing = 0.0;
  for (int k = 0; k <= 500; ++k) {
    const double t = k * Ts;
    const plant::SlungLoadState now = kane.GetState(*plant_context);
    for (const auto& v : now.cable_tip_velocity_I_mps) max_swing = std::max(max_swing, v.norm());
    context->SetTime(t);
    FixInputs(e, context.get(), now, traj.thrust, Eigen::VectorXd());
    RunUpdate(e, context.get());
    const EffectiveDisturbances truth = DisturbanceTruth::Calc(
        traj.d, now.q_IP.normalized().toRotationMatrix(), now.cable_tip_I_m, traj.delta_t, traj.delta_r,
        std::vector<Eigen::Vector3d>(3, Eigen::Vector3d::Zero()));
    const Eigen::Vector3d err = Errors(e, *context, truth);
    if (k == 250) {
      EXPECT_LT(err(2), 0.01 * traj.delta_t.norm()) << "Delta_perp at 2.5 s (truth 0)";
      std::printf("swinging: |Delta_perp hat| at 2.5 s = %.3e N\n", err(2));
    }
    if (k == 500) {
      EXPECT_LT(err(0), 0.01 * traj.delta_t.norm()) << "Delta_T at 5 s";
      EXPECT_LT(err(1), 0.01 * traj.delta_r.norm()) << "Delta_R at 5 s";
      std::printf("swinging at 5 s: |error Delta_T| = %.3e N (|truth| %.3f), |error Delta_R| = "
                  "%.3e N*m (|truth| %.3f)\n",
                  err(0), traj.delta_t.norm(), err(1), traj.delta_r.norm());
    }
    for (int i = 0; i < substeps; ++i) Rk4(kane, plant_context.get(), Ts / substeps);
  }
  EXPECT_GT(max_swing, 0.05);  // the cables really swing
}

// The law checks its gains through UdeGains' field list (key, value, units, fix).
TEST(UdeEstimator, RefusesAGainThatFailsItsFieldCheck) {
  UdeGains gains;
  gains.lambda_R_per_s = 0.0;
  try {
    UdeEstimatorLaw law(plant::Table1Description(), gains, 0.01, false);
    FAIL() << "a zero lambda_R was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "UdeEstimator: lambda_R_per_s = 0 1/s; it must be finite and > 0");
  }
}

}  // namespace
}  // namespace slung::estimation

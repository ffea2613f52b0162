#include "simbody_slung_load_plant.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "simulator.h"

namespace slung::plant {
namespace {

constexpr double kG = 9.81;

// Fixes every input port of the plant context to `in`.
void FixInputs(const SlungLoadPlantBase& plant, Context* context, const SlungLoadInput& in) {
  const int n = plant.num_quads();
  Eigen::VectorXd f(n), tau(3 * n), dq(3 * n);
  for (int j = 0; j < n; ++j) {
    f(j) = in.thrust_N[j];
    tau.segment<3>(3 * j) = in.torque_B_Nm[j];
    dq.segment<3>(3 * j) = in.quad_disturbance_force_I_N[j];
  }
  context->SetFixedInput(0, f);
  context->SetFixedInput(1, tau);
  context->SetFixedInput(2, in.disturbance_force_I_N);
  context->SetFixedInput(3, in.disturbance_torque_P_Nm);
  context->SetFixedInput(4, dq);
}

SlungLoadInput HoverInput(const SlungLoadDescription& d) {
  SlungLoadInput in = SlungLoadInput::Zero(d.num_quads());
  for (int j = 0; j < d.num_quads(); ++j) {
    in.thrust_N[j] = d.HoverThrust(j);
  }
  return in;
}

Eigen::Quaterniond RandomQuaternion(std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(*rng), n(*rng), n(*rng), n(*rng)).normalized();
}

// A random state with cables at most 0.7 l from the vertical.
SlungLoadState RandomState(const SlungLoadDescription& d, std::mt19937* rng, double speed) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = d.num_quads();
  SlungLoadState s = SlungLoadState::AtRest(n);
  s.p_IP_I_m = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * 3.0;
  s.q_IP = RandomQuaternion(rng);
  s.v_IP_I_mps = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * speed;
  s.w_IP_P_radps = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * speed;
  for (int j = 0; j < n; ++j) {
    const double l = d.quads[j].cable_length_m;
    s.cable_tip_I_m[j] = Eigen::Vector2d(u(*rng), u(*rng)) * 0.5 * l;
    s.cable_tip_velocity_I_mps[j] = Eigen::Vector2d(u(*rng), u(*rng)) * speed;
    s.q_Ij[j] = RandomQuaternion(rng);
    s.w_Ij_B_radps[j] = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * speed;
  }
  return s;
}

SlungLoadDescription OffsetDescription() {
  SlungLoadDescription d = Table1Description();
  d.quads[0].attachment_B_m = Eigen::Vector3d(0.05, -0.02, 0.08);
  d.quads[1].attachment_B_m = Eigen::Vector3d(-0.03, 0.04, 0.06);
  d.quads[2].attachment_B_m = Eigen::Vector3d(0.0, 0.0, 0.1);
  return d;
}

// Classic RK4 on the plant's continuous state, with ProjectState after each step.
void Rk4Step(const SimbodySlungLoadPlant& plant, Context* context, double h) {
  const Eigen::VectorXd x0 = context->get_continuous_state();
  Eigen::VectorXd k1, k2, k3, k4;
  plant.CalcTimeDerivatives(*context, &k1);
  context->get_mutable_continuous_state() = x0 + 0.5 * h * k1;
  plant.CalcTimeDerivatives(*context, &k2);
  context->get_mutable_continuous_state() = x0 + 0.5 * h * k2;
  plant.CalcTimeDerivatives(*context, &k3);
  context->get_mutable_continuous_state() = x0 + h * k3;
  plant.CalcTimeDerivatives(*context, &k4);
  context->get_mutable_continuous_state() = x0 + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  context->SetTime(context->get_time() + h);
  ASSERT_TRUE(plant.ProjectState(context, 1e-12, nullptr));
}

// Hover (Table 1, vertical cables, f_j = (m_j + m_p/3) g): nothing accelerates and each cable carries m_p g/3.
TEST(SimbodySlungLoadPlant, HoverIsAnEquilibrium) {
  const SlungLoadDescription d = Table1Description();
  SimbodySlungLoadPlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  const SlungLoadAcceleration a = plant.CalcAcceleration(*context, HoverInput(d));
  EXPECT_LT(a.a_IP_I_mps2.norm(), 1e-9);
  EXPECT_LT(a.alpha_IP_P_radps2.norm(), 1e-9);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(a.rddot_I_mps2[j].norm(), 1e-9) << "cable " << j + 1;
    EXPECT_LT(a.a_Ij_I_mps2[j].norm(), 1e-9) << "quad " << j + 1;
    EXPECT_LT(a.alpha_Ij_B_radps2[j].norm(), 1e-9) << "quad " << j + 1;
    EXPECT_NEAR(a.tension_N[j], d.payload_mass_kg * kG / 3.0, 1e-9) << "cable " << j + 1;
  }
  FixInputs(plant, context.get(), HoverInput(d));
  Eigen::VectorXd xdot;
  plant.CalcTimeDerivatives(*context, &xdot);
  EXPECT_LT(xdot.cwiseAbs().maxCoeff(), 1e-9);
}

// With no thrust and the cables taut, every body falls at g and the cables carry nothing.
TEST(SimbodySlungLoadPlant, ZeroThrustFreeFall) {
  const SlungLoadDescription d = OffsetDescription();
  SimbodySlungLoadPlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  const SlungLoadAcceleration a = plant.CalcAcceleration(*context, SlungLoadInput::Zero(3));
  const Eigen::Vector3d g_I(0, 0, kG);
  EXPECT_LT((a.a_IP_I_mps2 - g_I).norm(), 1e-9);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT((a.a_Ij_I_mps2[j] - g_I).norm(), 1e-9);
    EXPECT_LT(std::abs(a.tension_N[j]), 1e-9);
  }
}

// GetState(SetState(s)) = s for random states, with and without attachment offsets d_j.
TEST(SimbodySlungLoadPlant, SetGetStateRoundTrip) {
  std::mt19937 rng(12345);
  for (const SlungLoadDescription& d : {Table1Description(), OffsetDescription()}) {
    SimbodySlungLoadPlant plant("plant", d);
    auto context = plant.CreateDefaultContext();
    for (int trial = 0; trial < 50; ++trial) {
      const SlungLoadState s = RandomState(d, &rng, 2.0);
      plant.SetState(context.get(), s);
      const SlungLoadState g = plant.GetState(*context);
      EXPECT_LT((g.p_IP_I_m - s.p_IP_I_m).norm(), 1e-12);
      EXPECT_LT((g.q_IP.coeffs() - s.q_IP.coeffs()).norm(), 1e-12);
      EXPECT_LT((g.v_IP_I_mps - s.v_IP_I_mps).norm(), 1e-12);
      EXPECT_LT((g.w_IP_P_radps - s.w_IP_P_radps).norm(), 1e-12);
      for (int j = 0; j < 3; ++j) {
        EXPECT_LT((g.cable_tip_I_m[j] - s.cable_tip_I_m[j]).norm(), 1e-12);
        EXPECT_LT((g.cable_tip_velocity_I_mps[j] - s.cable_tip_velocity_I_mps[j]).norm(), 1e-12);
        EXPECT_LT((g.q_Ij[j].coeffs() - s.q_Ij[j].coeffs()).norm(), 1e-12);
        EXPECT_LT((g.w_Ij_B_radps[j] - s.w_Ij_B_radps[j]).norm(), 1e-12);
        // The state is on the constraint manifold: ‖L_j‖ = l_j and d‖L_j‖/dt = 0.
        EXPECT_NEAR(plant.CableDistance(*context, j), d.quads[j].cable_length_m, 1e-12);
        EXPECT_NEAR(plant.CableDistanceRate(*context, j), 0.0, 1e-12);
        EXPECT_TRUE(plant.CableTaut(*context)[j]);
      }
      // Simbody's own energy matches the base class formula on the manifold.
      EXPECT_NEAR(plant.CalcEnergy(*context), plant.CalcMechanicalEnergy(s), 1e-9);
    }
  }
}

// SetState refuses a cable at or below the horizontal and names it.
TEST(SimbodySlungLoadPlant, SetStateRejectsHorizontalCable) {
  SimbodySlungLoadPlant plant("plant", Table1Description());
  auto context = plant.CreateDefaultContext();
  SlungLoadState s = SlungLoadState::AtRest(3);
  s.cable_tip_I_m[1] = Eigen::Vector2d(0.98, 0.0);
  try {
    plant.SetState(context.get(), s);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cable 2"), std::string::npos) << e.what();
  }
}

// Zero thrust, swinging start: RK4 (h = 1 ms) + projection keeps the energy within 1e-7 J over 2 s, tension ≥ 0.
TEST(SimbodySlungLoadPlant, EnergyConservedWithZeroThrust) {
  const SlungLoadDescription d = OffsetDescription();
  SimbodySlungLoadPlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  FixInputs(plant, context.get(), SlungLoadInput::Zero(3));
  std::mt19937 rng(7);
  plant.SetState(context.get(), RandomState(d, &rng, 1.0));
  const double e0 = plant.CalcEnergy(*context);
  double max_drift = 0.0;
  double max_constraint_error = 0.0;
  for (int k = 0; k < 2000; ++k) {
    Rk4Step(plant, context.get(), 1e-3);
    max_drift = std::max(max_drift, std::abs(plant.CalcEnergy(*context) - e0));
    for (int j = 0; j < 3; ++j) {
      max_constraint_error = std::max(
          max_constraint_error,
          std::abs(plant.CableDistance(*context, j) - d.quads[j].cable_length_m));
      EXPECT_GE(plant.EvalAcceleration(*context).tension_N[j], 0.0);
    }
  }
  RecordProperty("max_energy_drift_J", std::to_string(max_drift));
  std::cout << "energy drift over 2 s: " << max_drift << " J (E0 = " << e0
            << " J); max |d - l| = " << max_constraint_error << " m\n";
  EXPECT_LT(max_drift, 1e-7);
  EXPECT_LT(max_constraint_error, 1e-11);
}

// ProjectState returns a perturbed state to the manifold (unit quaternions, ‖L_j‖ = l_j,
// d‖L_j‖/dt = 0) and strips the constraint-normal part from an error estimate.
TEST(SimbodySlungLoadPlant, ProjectStateRestoresManifoldAndProjectsError) {
  const SlungLoadDescription d = OffsetDescription();
  SimbodySlungLoadPlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  std::mt19937 rng(31);
  plant.SetState(context.get(), RandomState(d, &rng, 1.0));
  const int nx = plant.num_continuous_states();
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd noise(nx), err(nx);
  for (int i = 0; i < nx; ++i) noise(i) = 1e-6 * n(rng);
  for (int i = 0; i < nx; ++i) err(i) = 1e-6 * n(rng);
  context->get_mutable_continuous_state() += noise;
  // Rate of change of the cable lengths when the state moves along `dx`.
  auto length_rate = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& dx) {
    const double h = 1e-3 / dx.norm();
    double worst = 0.0;
    context->get_mutable_continuous_state() = x + h * dx;
    for (int j = 0; j < 3; ++j) {
      worst = std::max(worst, std::abs(plant.CableDistance(*context, j) -
                                       d.quads[j].cable_length_m) / (h * dx.norm()));
    }
    context->get_mutable_continuous_state() = x;
    return worst;
  };
  EXPECT_GT(std::abs(plant.CableDistance(*context, 0) - d.quads[0].cable_length_m), 1e-9);
  ASSERT_TRUE(plant.ProjectState(context.get(), 1e-12, &err));
  const Eigen::VectorXd x = context->get_continuous_state();
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(plant.CableDistance(*context, j), d.quads[j].cable_length_m, 1e-12);
    EXPECT_NEAR(plant.CableDistanceRate(*context, j), 0.0, 1e-12);
  }
  for (int b = 0; b < 4; ++b) EXPECT_NEAR(x.segment<4>(7 * b).norm(), 1.0, 1e-12);
  // Along the projected error estimate the lengths change only to second order
  // (ratio ~ step 1e-3), along a random direction to first order (ratio ~ 0.1-1).
  Eigen::VectorXd q_only = Eigen::VectorXd::Zero(nx);
  q_only.head(28) = err.head(28);
  Eigen::VectorXd random_q = Eigen::VectorXd::Zero(nx);
  for (int i = 0; i < 28; ++i) random_q(i) = n(rng);
  const double along_err = length_rate(x, q_only);
  const double along_random = length_rate(x, random_q);
  std::cout << "cable length rate along projected error " << along_err << ", along random "
            << along_random << "\n";
  EXPECT_LT(along_err, 1e-2);
  EXPECT_GT(along_random, 1e-1);
}

// The Simulator (CVODE BDF with projection) and a fine RK4 agree on a swinging hover
// trajectory with every cable taut, and the state stays on the manifold.
TEST(SimbodySlungLoadPlant, SimulatorMatchesRk4) {
  const SlungLoadDescription d = OffsetDescription();
  SimbodySlungLoadPlant plant("plant", d);
  std::mt19937 rng(4);
  SlungLoadState s0 = RandomState(d, &rng, 0.3);
  for (int j = 0; j < 3; ++j) {  // level quads keep the thrust up and the cables taut
    s0.q_Ij[j] = Eigen::Quaterniond::Identity();
    s0.cable_tip_I_m[j] *= 0.3;
  }
  auto rk4_context = plant.CreateDefaultContext();
  FixInputs(plant, rk4_context.get(), HoverInput(d));
  plant.SetState(rk4_context.get(), s0);
  for (int k = 0; k < 1000; ++k) Rk4Step(plant, rk4_context.get(), 1e-3);

  auto context = plant.CreateDefaultContext();
  FixInputs(plant, context.get(), HoverInput(d));
  plant.SetState(context.get(), s0);
  SimulatorConfig config{"cvode_bdf"};
  config.accuracy = 1e-10;
  Simulator sim(plant, std::move(context), config);
  double max_constraint_error = 0.0;
  sim.set_monitor([&](const Context& c, std::string*) {
    for (int j = 0; j < 3; ++j) {
      max_constraint_error = std::max(
          max_constraint_error, std::abs(plant.CableDistance(c, j) - d.quads[j].cable_length_m));
    }
    return true;
  });
  const SimulatorStatus status = sim.AdvanceTo(1.0);
  ASSERT_TRUE(status.succeeded()) << status.ToString();
  EXPECT_EQ(sim.statistics().witness_triggers, 0);
  EXPECT_GT(sim.statistics().projections, 0);
  const double diff =
      (sim.get_context().get_continuous_state() - rk4_context->get_continuous_state())
          .cwiseAbs()
          .maxCoeff();
  std::cout << "max |x_cvode - x_rk4| after 1 s: " << diff << "; max |d - l| " << max_constraint_error
            << " m; steps " << sim.statistics().steps << "\n";
  EXPECT_LT(diff, 1e-6);
  EXPECT_LT(max_constraint_error, 1e-9);
}

// A slack cable exerts nothing: the quad moves under thrust, gravity and disturbance alone.
TEST(SimbodySlungLoadPlant, SlackCableCarriesNoForce) {
  const SlungLoadDescription d = Table1Description();
  SimbodySlungLoadPlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  plant.PlaceQuadrotorWithSlackCable(context.get(), 0, Eigen::Vector3d(1.085, 0.0, -0.7),
                                     Eigen::Vector3d(0.1, 0.0, -0.3));
  EXPECT_FALSE(plant.CableTaut(*context)[0]);
  EXPECT_TRUE(plant.CableTaut(*context)[1]);
  SlungLoadInput in = HoverInput(d);
  in.quad_disturbance_force_I_N[0] = Eigen::Vector3d(0.3, -0.2, 0.1);
  const SlungLoadAcceleration a = plant.CalcAcceleration(*context, in);
  EXPECT_EQ(a.tension_N[0], 0.0);
  const Eigen::Vector3d expected =
      Eigen::Vector3d(0, 0, kG) +
      (Eigen::Vector3d(0, 0, -in.thrust_N[0]) + in.quad_disturbance_force_I_N[0]) /
          d.quads[0].mass_kg;
  EXPECT_LT((a.a_Ij_I_mps2[0] - expected).norm(), 1e-12);
  EXPECT_THROW(plant.PlaceQuadrotorWithSlackCable(context.get(), 1,
                                                  Eigen::Vector3d(-0.5425, -0.9396, -1.2),
                                                  Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

// One quad, anchor at the payload CM: the plastic re-tension impulse gives both bodies the
// common velocity m_q w/(m_q + m_p) and dissipates ½ μ w² (μ the reduced mass).
TEST(SimbodySlungLoadPlant, RetensionImpulseIsPerfectlyInelastic) {
  SlungLoadDescription d;
  d.quads.resize(1);
  SimbodySlungLoadPlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  const double mq = d.quads[0].mass_kg, mp = d.payload_mass_kg, l = d.quads[0].cable_length_m;
  SlungLoadInput in = SlungLoadInput::Zero(1);
  in.thrust_N[0] = (mq + mp) * kG;
  FixInputs(plant, context.get(), in);
  const double w = 1.5;  // quad climbing (−z), cable exactly at length
  plant.PlaceQuadrotorWithSlackCable(context.get(), 0, Eigen::Vector3d(0, 0, -l + 1e-13),
                                     Eigen::Vector3d(0, 0, -w));
  const double ke0 = plant.CalcEnergy(*context);
  const Eigen::Vector3d p0 = plant.CalcLinearMomentum(*context);
  // Witness 1 is cable 1's slack → taut witness; run its handler directly.
  plant.witness_functions().at(1).handler(context.get());
  EXPECT_TRUE(plant.CableTaut(*context)[0]);
  std::vector<Eigen::Vector3d> p_q, v_q;
  plant.CalcQuadKinematics(*context, &p_q, &v_q);
  const Eigen::Vector3d pq = p_q[0], vq = v_q[0];
  const SlungLoadState s = plant.GetState(*context);
  const Eigen::Vector3d v_common(0, 0, -mq * w / (mq + mp));
  EXPECT_LT((vq - v_common).norm(), 1e-12);
  EXPECT_LT((s.v_IP_I_mps - v_common).norm(), 1e-12);
  EXPECT_LT((plant.CalcLinearMomentum(*context) - p0).norm(), 1e-12);
  const double mu = mq * mp / (mq + mp);
  EXPECT_NEAR(ke0 - plant.CalcEnergy(*context), 0.5 * mu * w * w, 1e-9);
  // Afterwards the thrust holds both: tension m_p g, no acceleration.
  const SlungLoadAcceleration a = plant.CalcAcceleration(*context, in);
  EXPECT_NEAR(a.tension_N[0], mp * kG, 1e-9);
  EXPECT_LT(a.a_IP_I_mps2.norm(), 1e-9);
}

// Simulator: a slack cable catches when ‖L‖ reaches l at the analytic time; momentum is
// conserved (no net external force) and the bodies then move together.
TEST(SimbodySlungLoadPlant, SimulatorLocatesCableCatch) {
  SlungLoadDescription d;
  d.quads.resize(1);
  SimbodySlungLoadPlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  const double mq = d.quads[0].mass_kg, mp = d.payload_mass_kg, l = d.quads[0].cable_length_m;
  SlungLoadInput in = SlungLoadInput::Zero(1);
  in.thrust_N[0] = (mq + mp) * kG;
  FixInputs(plant, context.get(), in);
  const double gap = 0.1, w = 0.5;
  plant.PlaceQuadrotorWithSlackCable(context.get(), 0, Eigen::Vector3d(0, 0, -(l - gap)),
                                     Eigen::Vector3d(0, 0, -w));
  const Eigen::Vector3d p0 = plant.CalcLinearMomentum(*context);
  // While slack: quad climbs at m_p g/m_q, payload falls at g, so d̈ = g (m_p + m_q)/m_q.
  const double dd = kG * (mp + mq) / mq;
  const double t_catch = (-w + std::sqrt(w * w + 2.0 * dd * gap)) / dd;
  Simulator sim(plant, std::move(context), SimulatorConfig{"cvode_bdf"});
  double t_first_taut = -1.0;
  double max_momentum_error = 0.0;
  sim.set_monitor([&](const Context& c, std::string*) {
    if (t_first_taut < 0.0 && plant.CableTaut(c)[0]) t_first_taut = c.get_time();
    max_momentum_error = std::max(max_momentum_error, (plant.CalcLinearMomentum(c) - p0).norm());
    return true;
  });
  const SimulatorStatus status = sim.AdvanceTo(0.5);
  ASSERT_TRUE(status.succeeded()) << status.ToString();
  std::cout << "catch at " << t_first_taut << " s (analytic " << t_catch
            << " s); momentum error " << max_momentum_error << " N*s\n";
  EXPECT_EQ(sim.statistics().witness_triggers, 1);
  EXPECT_NEAR(t_first_taut, t_catch, 1e-6);
  EXPECT_LT(max_momentum_error, 1e-7);
  const Context& c = sim.get_context();
  EXPECT_TRUE(plant.CableTaut(c)[0]);
  std::vector<Eigen::Vector3d> p_q, v_q;
  plant.CalcQuadKinematics(c, &p_q, &v_q);
  const Eigen::Vector3d pq = p_q[0], vq = v_q[0];
  const Eigen::Vector3d v_common = p0 / (mq + mp);
  EXPECT_LT((vq - v_common).norm(), 1e-6);
  EXPECT_LT((plant.GetState(c).v_IP_I_mps - v_common).norm(), 1e-6);
  EXPECT_NEAR(plant.CableDistance(c, 0), l, 1e-9);
}

// Simulator: a quad rolling under a constant torque pushes its cable slack; the switch
// happens where the analytic rod tension μ(ρ̂·f_L/m_q + |ρ̇|²/l) reaches 0, and the tension
// output agrees with that formula while taut and is never negative.
TEST(SimbodySlungLoadPlant, SimulatorLocatesCableSlack) {
  SlungLoadDescription d;
  d.quads.resize(1);
  SimbodySlungLoadPlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  const double mq = d.quads[0].mass_kg, mp = d.payload_mass_kg, l = d.quads[0].cable_length_m;
  const double mu = mq * mp / (mq + mp);
  SlungLoadInput in = SlungLoadInput::Zero(1);
  in.thrust_N[0] = (mq + mp) * kG;
  in.torque_B_Nm[0] = Eigen::Vector3d(20.0, 0.0, 0.0);
  FixInputs(plant, context.get(), in);
  auto analytic_tension = [&](const Context& c) {
    const SlungLoadState s = plant.GetState(c);
    std::vector<Eigen::Vector3d> p_q, v_q;
    plant.CalcQuadKinematics(c, &p_q, &v_q);
    const Eigen::Vector3d pq = p_q[0], vq = v_q[0];
    const Eigen::Vector3d rho = pq - s.p_IP_I_m, rho_dot = vq - s.v_IP_I_mps;
    const Eigen::Vector3d f_L =
        -in.thrust_N[0] * (s.q_Ij[0].toRotationMatrix() * Eigen::Vector3d::UnitZ());
    return mu * (rho.dot(f_L) / (mq * rho.norm()) + rho_dot.squaredNorm() / rho.norm());
  };
  Simulator sim(plant, std::move(context), SimulatorConfig{"cvode_bdf"});
  double t_slack = -1.0, tension_at_slack = 0.0, max_tension_error = 0.0, min_tension = 1e9;
  sim.set_monitor([&](const Context& c, std::string*) {
    const double T = plant.EvalAcceleration(c).tension_N[0];
    min_tension = std::min(min_tension, T);
    if (plant.CableTaut(c)[0]) {
      max_tension_error = std::max(max_tension_error, std::abs(T - analytic_tension(c)));
    } else if (t_slack < 0.0) {
      t_slack = c.get_time();
      tension_at_slack = analytic_tension(c);
    }
    return true;
  });
  const SimulatorStatus status = sim.AdvanceTo(1.0);
  ASSERT_TRUE(status.succeeded()) << status.ToString();
  std::cout << "slack at " << t_slack << " s; analytic tension there " << tension_at_slack
            << " N; max |T_simbody - T_analytic| while taut " << max_tension_error << " N\n";
  ASSERT_GT(t_slack, 0.0);
  EXPECT_LT(std::abs(tension_at_slack), 1e-6);
  EXPECT_LT(max_tension_error, 1e-8);
  EXPECT_GE(min_tension, 0.0);
}

// Elastic cables, zero thrust, swinging start: without damping kinetic + gravitational +
// elastic energy is conserved (RK4, h = 0.1 ms, 0.5 s); with damping it never increases.
TEST(SimbodySlungLoadPlant, ElasticCableEnergy) {
  for (const double damping : {0.0, 20.0}) {
    SlungLoadDescription d = OffsetDescription();
    d.cable_model = CableModel::kElastic;
    d.cable_stiffness_N_per_m = 2000.0;
    d.cable_damping_Ns_per_m = damping;
    SimbodySlungLoadPlant plant("plant", d);
    auto context = plant.CreateDefaultContext();
    FixInputs(plant, context.get(), SlungLoadInput::Zero(3));
    std::mt19937 rng(99);
    plant.SetState(context.get(), RandomState(d, &rng, 1.0));
    const double e0 = plant.CalcEnergy(*context);
    double e_prev = e0, max_drift = 0.0, max_increase = 0.0, max_elastic = 0.0;
    int taut_samples = 0;
    for (int k = 0; k < 5000; ++k) {
      Rk4Step(plant, context.get(), 1e-4);
      const double e = plant.CalcEnergy(*context);
      max_drift = std::max(max_drift, std::abs(e - e0));
      max_increase = std::max(max_increase, e - e_prev);
      e_prev = e;
      max_elastic = std::max(max_elastic, plant.CalcElasticEnergy(*context));
      const SlungLoadAcceleration& a = plant.EvalAcceleration(*context);
      for (int j = 0; j < 3; ++j) {
        EXPECT_GE(a.tension_N[j], 0.0);
        if (plant.CableTaut(*context)[j]) {
          ++taut_samples;
        } else {
          EXPECT_EQ(a.tension_N[j], 0.0);
        }
      }
    }
    std::cout << "elastic, c = " << damping << ": max elastic energy " << max_elastic
              << " J, energy drift " << max_drift << " J, max step increase " << max_increase
              << " J, taut samples " << taut_samples << "\n";
    EXPECT_GT(max_elastic, 1e-5);
    EXPECT_GT(taut_samples, 0);
    if (damping == 0.0) {
      EXPECT_LT(max_drift, 1e-6);
    } else {
      EXPECT_LT(max_increase, 1e-9);
      EXPECT_LT(e_prev, e0);
    }
  }
}

}  // namespace
}  // namespace slung::plant

// The tree formulation of the Simbody plant checked against the constraint
// formulation (and the Kane model): two algorithms for the same physics.

#include "simbody_tree_plant.h"

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "kane_slung_load_model.h"
#include "simbody_slung_load_plant.h"
#include "simulator.h"

namespace slung::plant {
namespace {

constexpr double kG = 9.81;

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

// N quads on a ring of radius 1.085 m (Table 1 masses), as the scaling studies use.
SlungLoadDescription Ring(int n) {
  SlungLoadDescription d = Table1Description();
  const QuadrotorDescription q0 = d.quads.front();
  d.quads.assign(n, q0);
  for (int j = 0; j < n; ++j) {
    const double a = 2.0 * M_PI * j / n;
    d.quads[j].anchor_P_m = 1.085 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  }
  return d;
}

// A rotation by at most `max_angle` about a random axis.
Eigen::Quaterniond RandomTilt(std::mt19937* rng, double max_angle) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(*rng), n(*rng), n(*rng)).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(max_angle * u(*rng), axis));
}

// A random state with cables at most 0.5 l from the vertical, payload tilted < 60°.
SlungLoadState RandomState(const SlungLoadDescription& d, std::mt19937* rng, double speed) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = d.num_quads();
  SlungLoadState s = SlungLoadState::AtRest(n);
  s.p_IP_I_m = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * 3.0;
  s.q_IP = RandomTilt(rng, M_PI / 3);
  s.v_IP_I_mps = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * speed;
  s.w_IP_P_radps = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * speed;
  for (int j = 0; j < n; ++j) {
    const double l = d.quads[j].cable_length_m;
    s.cable_tip_I_m[j] = Eigen::Vector2d(u(*rng), u(*rng)) * 0.35 * l;
    s.cable_tip_velocity_I_mps[j] = Eigen::Vector2d(u(*rng), u(*rng)) * speed;
    s.q_Ij[j] = RandomTilt(rng, M_PI);
    s.w_Ij_B_radps[j] = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * speed;
  }
  return s;
}

SlungLoadInput RandomInput(const SlungLoadDescription& d, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SlungLoadInput in = HoverInput(d);
  for (int j = 0; j < d.num_quads(); ++j) {
    in.thrust_N[j] *= 1.0 + 0.3 * u(*rng);
    in.torque_B_Nm[j] = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
    in.quad_disturbance_force_I_N[j] = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  }
  in.disturbance_force_I_N = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  in.disturbance_torque_P_Nm = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  return in;
}

// Every acceleration and the tensions, stacked (SI units).
Eigen::VectorXd Stack(const SlungLoadAcceleration& a, const std::vector<double>& tension) {
  const int n = static_cast<int>(a.a_Ij_I_mps2.size());
  Eigen::VectorXd v(6 + 10 * n);
  v << a.a_IP_I_mps2, a.alpha_IP_P_radps2, Eigen::VectorXd::Zero(10 * n);
  for (int j = 0; j < n; ++j) {
    v.segment<2>(6 + 10 * j) = a.rddot_I_mps2[j];
    v.segment<3>(8 + 10 * j) = a.a_Ij_I_mps2[j];
    v.segment<3>(11 + 10 * j) = a.alpha_Ij_B_radps2[j];
    v(14 + 10 * j) = tension[j];
    v(15 + 10 * j) = a.tension_N[j];
  }
  return v;
}

double MaxRotationDifference(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return (a.toRotationMatrix() - b.toRotationMatrix()).cwiseAbs().maxCoeff();
}

// At random taut states and inputs the tree, the constraint plant and the Kane
// model give the same accelerations and signed tensions to 1e-12 relative.
TEST(SimbodyTreePlant, AccelerationsMatchConstraintPlantAndKane) {
  std::mt19937 rng(2024);
  for (const int n : {3, 12}) {
    const SlungLoadDescription d = Ring(n);
    SimbodyTreePlant tree("tree", d);
    SimbodySlungLoadPlant constraint("constraint", d);
    KaneSlungLoadModel kane("kane", d);
    auto ct = tree.CreateDefaultContext();
    auto cc = constraint.CreateDefaultContext();
    auto ck = kane.CreateDefaultContext();
    double worst_constraint = 0.0, worst_kane = 0.0;
    for (int trial = 0; trial < 25; ++trial) {
      const SlungLoadState s = RandomState(d, &rng, 2.0);
      const SlungLoadInput in = RandomInput(d, &rng);
      tree.SetState(ct.get(), s);
      constraint.SetState(cc.get(), s);
      kane.SetState(ck.get(), s);
      const Eigen::VectorXd at = Stack(tree.CalcAcceleration(*ct, in), tree.CalcSignedTension(*ct, in));
      const Eigen::VectorXd ac = Stack(constraint.CalcAcceleration(*cc, in),
                                       constraint.CalcSignedTension(*cc, in));
      const Eigen::VectorXd ak = Stack(kane.CalcAcceleration(*ck, in), kane.CalcSignedTension(*ck, in));
      const double scale = ac.cwiseAbs().maxCoeff();
      worst_constraint = std::max(worst_constraint, (at - ac).cwiseAbs().maxCoeff() / scale);
      worst_kane = std::max(worst_kane, (at - ak).cwiseAbs().maxCoeff() / scale);
    }
    std::cout << "N = " << n << ": max relative difference tree-constraint " << worst_constraint
              << ", tree-Kane " << worst_kane << "\n";
    EXPECT_LT(worst_constraint, 1e-12) << "N = " << n;
    EXPECT_LT(worst_kane, 1e-12) << "N = " << n;
  }
}

// Hover: nothing accelerates and each cable carries +m_p g/3 (tension positive in traction).
TEST(SimbodyTreePlant, HoverIsAnEquilibriumWithPositiveTension) {
  const SlungLoadDescription d = Table1Description();
  SimbodyTreePlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  const SlungLoadAcceleration a = plant.CalcAcceleration(*context, HoverInput(d));
  EXPECT_LT(a.a_IP_I_mps2.norm(), 1e-12);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(a.a_Ij_I_mps2[j].norm(), 1e-12);
    EXPECT_NEAR(a.tension_N[j], d.payload_mass_kg * kG / 3.0, 1e-12) << "cable " << j + 1;
  }
  FixInputs(plant, context.get(), HoverInput(d));
  Eigen::VectorXd xdot;
  plant.CalcTimeDerivatives(*context, &xdot);
  EXPECT_LT(xdot.cwiseAbs().maxCoeff(), 1e-12);
}

// GetState(SetState(s)) = s; the quad sits exactly l_j from its anchor.
TEST(SimbodyTreePlant, SetGetStateRoundTrip) {
  std::mt19937 rng(5);
  const SlungLoadDescription d = Table1Description();
  SimbodyTreePlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  for (int trial = 0; trial < 50; ++trial) {
    const SlungLoadState s = RandomState(d, &rng, 2.0);
    plant.SetState(context.get(), s);
    const SlungLoadState g = plant.GetState(*context);
    EXPECT_LT((g.p_IP_I_m - s.p_IP_I_m).norm(), 1e-12);
    EXPECT_LT(MaxRotationDifference(g.q_IP, s.q_IP), 1e-12);
    EXPECT_LT((g.v_IP_I_mps - s.v_IP_I_mps).norm(), 1e-12);
    EXPECT_LT((g.w_IP_P_radps - s.w_IP_P_radps).norm(), 1e-12);
    std::vector<Eigen::Vector3d> p, v;
    plant.CalcQuadKinematics(*context, &p, &v);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LT((g.cable_tip_I_m[j] - s.cable_tip_I_m[j]).norm(), 1e-12);
      EXPECT_LT((g.cable_tip_velocity_I_mps[j] - s.cable_tip_velocity_I_mps[j]).norm(), 1e-12);
      EXPECT_LT(MaxRotationDifference(g.q_Ij[j], s.q_Ij[j]), 1e-12);
      EXPECT_GE(g.q_Ij[j].w(), 0.0);
      EXPECT_LT((g.w_Ij_B_radps[j] - s.w_Ij_B_radps[j]).norm(), 1e-12);
      EXPECT_EQ(plant.CableDistance(*context, j), d.quads[j].cable_length_m);
      EXPECT_EQ(plant.CableDistanceRate(*context, j), 0.0);
      const Eigen::Vector3d anchor =
          s.p_IP_I_m + s.q_IP.normalized().toRotationMatrix() * d.quads[j].anchor_P_m;
      EXPECT_NEAR((p[j] - anchor).norm(), d.quads[j].cable_length_m, 1e-14);
    }
    EXPECT_NEAR(plant.CalcEnergy(*context), plant.CalcMechanicalEnergy(s), 1e-9);
  }
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

// Configurations the tree does not model are refused, naming key, value and fix.
TEST(SimbodyTreePlant, RefusesWhatTheTreeDoesNotModel) {
  SlungLoadDescription offset = Table1Description();
  offset.quads[1].attachment_B_m = Eigen::Vector3d(0.0, 0.0, 0.05);
  EXPECT_EQ(ErrorOf([&] { SimbodyTreePlant("p", offset); }),
            "quadrotor[2].attachment_m = [0, 0, 0.05] is not modelled by plant = \"simbody-tree\" "
            "(the cable ends at the quad CM); set it to [0, 0, 0] (and attachment.below_cm_m = 0) "
            "or use plant = \"simbody\"");
  SlungLoadDescription elastic = Table1Description();
  elastic.cable_model = CableModel::kElastic;
  EXPECT_EQ(ErrorOf([&] { SimbodyTreePlant("p", elastic); }),
            "cable.model = \"elastic\" is not modelled by plant = \"simbody-tree\" (rigid cables "
            "only); use plant = \"simbody\" for elastic cables");

  SimbodyTreePlant plant("p", Table1Description());
  auto context = plant.CreateDefaultContext();
  SlungLoadState s = SlungLoadState::AtRest(3);
  s.cable_tip_I_m[2] = Eigen::Vector2d(0.98, 0.0);
  EXPECT_NE(ErrorOf([&] { plant.SetState(context.get(), s); })
                .find("SlungLoadState.cable_tip_I_m for cable 3: |r_j| = 0.98 m >= cable length"),
            std::string::npos);
  // Cable along the payload x axis: the Universal joint's singularity.
  s.cable_tip_I_m[2] = Eigen::Vector2d(0.0, 0.0);
  s.q_IP = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  EXPECT_EQ(ErrorOf([&] { plant.SetState(context.get(), s); })
                .rfind("cable 1 is within 1 deg of the payload x axis", 0),
            0u);
  EXPECT_NE(ErrorOf([&] {
              plant.PlaceQuadrotorWithSlackCable(context.get(), 0, Eigen::Vector3d(0, 0, -5),
                                                 Eigen::Vector3d::Zero());
            }).find("cable 1 would span"),
            std::string::npos);
}

// Zero thrust, swinging start, RK4 (h = 1 ms, no projection) for 2 s: energy is
// conserved and every cable stays exactly at length (zero by construction).
TEST(SimbodyTreePlant, EnergyConservedAndRopesExactWithoutProjection) {
  const SlungLoadDescription d = Table1Description();
  SimbodyTreePlant plant("plant", d);
  auto context = plant.CreateDefaultContext();
  FixInputs(plant, context.get(), SlungLoadInput::Zero(3));
  std::mt19937 rng(7);
  plant.SetState(context.get(), RandomState(d, &rng, 1.0));
  const double e0 = plant.CalcEnergy(*context);
  double max_drift = 0.0, max_rope_error = 0.0;
  const double h = 1e-3;
  for (int k = 0; k < 2000; ++k) {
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
    max_drift = std::max(max_drift, std::abs(plant.CalcEnergy(*context) - e0));
    for (int j = 0; j < 3; ++j) {
      max_rope_error = std::max(max_rope_error,
                                std::abs(plant.CableDistance(*context, j) - d.quads[j].cable_length_m));
    }
  }
  std::cout << "energy drift over 2 s: " << max_drift << " J; max |rho - l| " << max_rope_error << " m\n";
  EXPECT_LT(max_drift, 1e-7);
  EXPECT_EQ(max_rope_error, 0.0);
}


// Quad 1 of Table 1, slack 1e-12 m short of its cable, separating from the anchor;
// the others taut. Returns the context after cable 1's re-tension handler ran.
template <typename Plant>
std::unique_ptr<Context> RetensionedContext(const Plant& plant, Eigen::Vector3d* momentum_before,
                                            Eigen::Vector3d* momentum_after, double* energy_loss) {
  const SlungLoadDescription& d = plant.description();
  auto context = plant.CreateDefaultContext();
  FixInputs(plant, context.get(), HoverInput(d));
  std::mt19937 rng(11);
  plant.SetState(context.get(), RandomState(d, &rng, 0.3));
  const SlungLoadState s = plant.GetState(*context);
  const Eigen::Vector3d anchor = s.p_IP_I_m + s.q_IP.toRotationMatrix() * d.quads[0].anchor_P_m;
  const Eigen::Vector3d c = Eigen::Vector3d(0.2, -0.1, -1.0).normalized();
  const double l = d.quads[0].cable_length_m;
  plant.PlaceQuadrotorWithSlackCable(context.get(), 0, anchor + (l - 1e-12) * c,
                                     s.v_IP_I_mps + Eigen::Vector3d(0.4, 0.3, -0.8));
  *momentum_before = plant.CalcLinearMomentum(*context);
  const double e0 = plant.CalcEnergy(*context);
  plant.witness_functions().at(1).handler(context.get());  // cable 1 becomes taut
  *momentum_after = plant.CalcLinearMomentum(*context);
  *energy_loss = e0 - plant.CalcEnergy(*context);
  return context;
}

// The joint-space re-tension impulse is the constraint plant's: same post-impulse
// velocities, linear momentum conserved to 1e-9, the same kinetic energy lost.
TEST(SimbodyTreePlant, RetensionImpulseMatchesConstraintPlant) {
  const SlungLoadDescription d = Table1Description();
  SimbodyTreePlant tree("tree", d);
  SimbodySlungLoadPlant constraint("constraint", d);
  Eigen::Vector3d pt0, pt1, pc0, pc1;
  double loss_tree = 0.0, loss_constraint = 0.0;
  const auto ct = RetensionedContext(tree, &pt0, &pt1, &loss_tree);
  const auto cc = RetensionedContext(constraint, &pc0, &pc1, &loss_constraint);
  EXPECT_LT((pt1 - pt0).norm(), 1e-9 * pt0.norm());
  EXPECT_LT((pc1 - pc0).norm(), 1e-9 * pc0.norm());
  EXPECT_GT(loss_tree, 0.01);
  EXPECT_NEAR(loss_tree, loss_constraint, 1e-9);
  EXPECT_TRUE(tree.CableTaut(*ct)[0]);
  EXPECT_TRUE(constraint.CableTaut(*cc)[0]);
  EXPECT_EQ(tree.CableDistanceRate(*ct, 0), 0.0);
  const SlungLoadState a = tree.GetState(*ct), b = constraint.GetState(*cc);
  EXPECT_LT((a.v_IP_I_mps - b.v_IP_I_mps).norm(), 1e-9);
  EXPECT_LT((a.w_IP_P_radps - b.w_IP_P_radps).norm(), 1e-9);
  std::vector<Eigen::Vector3d> pa, va, pb, vb;
  tree.CalcQuadKinematics(*ct, &pa, &va);
  constraint.CalcQuadKinematics(*cc, &pb, &vb);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT((pa[j] - pb[j]).norm(), 1e-9) << "quad " << j + 1;
    EXPECT_LT((va[j] - vb[j]).norm(), 1e-9) << "quad " << j + 1;
    EXPECT_LT((a.w_Ij_B_radps[j] - b.w_Ij_B_radps[j]).norm(), 1e-9) << "quad " << j + 1;
  }
  std::cout << "momentum change tree " << (pt1 - pt0).norm() << " N*s, energy lost tree "
            << loss_tree << " J, constraint " << loss_constraint << " J\n";
}

struct Switch {
  double t_s;
  std::vector<bool> taut;
  Eigen::Vector3d v_payload_I_mps;
  std::vector<Eigen::Vector3d> v_quad_I_mps;
};

// Quad 1 starts 5 cm slack, climbing; hover thrust; 1.5 s of CVODE BDF at accuracy 1e-10.
template <typename Plant>
std::vector<Switch> SlackEpisode(const Plant& plant, double* max_rope_error_m,
                                 double* max_overstretch_m) {
  const SlungLoadDescription& d = plant.description();
  auto context = plant.CreateDefaultContext();
  SlungLoadInput in = HoverInput(d);
  in.torque_B_Nm[1] = Eigen::Vector3d(0.0, 0.4, 0.0);
  FixInputs(plant, context.get(), in);
  const Eigen::Vector3d anchor = d.quads[0].anchor_P_m;
  plant.PlaceQuadrotorWithSlackCable(context.get(), 0, anchor + Eigen::Vector3d(0.1, 0, -0.92),
                                     Eigen::Vector3d(0.2, 0.1, -0.6));
  SimulatorConfig config{"cvode_bdf"};
  config.accuracy = 1e-10;
  Simulator sim(plant, std::move(context), config);
  std::vector<Switch> switches;
  std::vector<bool> last = plant.CableTaut(sim.get_context());
  *max_rope_error_m = 0.0;
  *max_overstretch_m = -1.0;
  sim.set_monitor([&](const Context& c, std::string*) {
    const std::vector<bool> taut = plant.CableTaut(c);
    std::vector<Eigen::Vector3d> p, v;
    plant.CalcQuadKinematics(c, &p, &v);
    const SlungLoadState s = plant.GetState(c);
    for (int j = 0; j < d.num_quads(); ++j) {
      const Eigen::Vector3d L = p[j] - s.p_IP_I_m - s.q_IP.toRotationMatrix() * d.quads[j].anchor_P_m;
      if (taut[j]) {
        *max_rope_error_m = std::max(*max_rope_error_m, std::abs(L.norm() - d.quads[j].cable_length_m));
      } else {
        *max_overstretch_m = std::max(*max_overstretch_m, L.norm() - d.quads[j].cable_length_m);
      }
    }
    if (taut != last) switches.push_back({c.get_time(), taut, s.v_IP_I_mps, v});
    last = taut;
    return true;
  });
  const SimulatorStatus status = sim.AdvanceTo(1.5);
  EXPECT_TRUE(status.succeeded()) << status.ToString();
  return switches;
}

// A slack and re-tension episode: the same switches at the same times with the same
// post-switch velocities as the constraint plant.
TEST(SimbodyTreePlant, SlackEpisodeMatchesConstraintPlant) {
  const SlungLoadDescription d = Table1Description();
  double rope_tree = 0.0, rope_constraint = 0.0, over_tree = 0.0, over_constraint = 0.0;
  const std::vector<Switch> a = SlackEpisode(SimbodyTreePlant("tree", d), &rope_tree, &over_tree);
  const std::vector<Switch> b =
      SlackEpisode(SimbodySlungLoadPlant("constraint", d), &rope_constraint, &over_constraint);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 2u);
  double dt = 0.0, dv = 0.0;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].taut, b[k].taut) << "switch " << k;
    dt = std::max(dt, std::abs(a[k].t_s - b[k].t_s));
    dv = std::max(dv, (a[k].v_payload_I_mps - b[k].v_payload_I_mps).norm());
    for (int j = 0; j < 3; ++j) dv = std::max(dv, (a[k].v_quad_I_mps[j] - b[k].v_quad_I_mps[j]).norm());
    std::cout << "switch " << k << " at " << a[k].t_s << " s:";
    for (int j = 0; j < 3; ++j) std::cout << " " << a[k].taut[j];
    std::cout << "\n";
  }
  std::cout << a.size() << " switches; max |dt| " << dt << " s, max |dv| " << dv
            << " m/s; rope error while taut: tree " << rope_tree << " m, constraint "
            << rope_constraint << " m; max ||L|| - l while slack: tree " << over_tree
            << " m, constraint " << over_constraint << " m\n";
  EXPECT_LT(dt, 1e-6);
  EXPECT_LT(dv, 1e-6);
  EXPECT_LT(rope_tree, 1e-12);
  EXPECT_LT(over_tree, 1e-9);  // the slack -> taut guard fires at l (1 + 1e-9)
}

}  // namespace
}  // namespace slung::plant

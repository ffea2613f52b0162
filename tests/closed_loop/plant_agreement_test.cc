// Whole-trajectory checks of the two plants: the Simbody
// plant and the Kane reduced model agree on `hover-perturbed`; the change in
// mechanical energy equals the work of thrust, torque and disturbances; a
// cable that goes slack and re-tensions conserves linear momentum and loses
// energy, and the rope constraint holds afterwards.

#include <cmath>

#include <gtest/gtest.h>

#include "adder.h"
#include "constant_vector_source.h"
#include "diagram_builder.h"
#include "plant_factory.h"
#include "pulse.h"
#include "scenario_runner.h"
#include "simbody_slung_load_plant.h"
#include "slung_load_diagram.h"

namespace slung::experiments::testing {
namespace {

using plant::SlungLoadPlantBase;

struct Trajectory {
  std::vector<Eigen::Vector3d> p_m;
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::VectorXd> r_m;
  std::vector<Eigen::VectorXd> quad_q;  // quad_quaternion output, (w, x, y, z) per quad
};

Trajectory RunHoverPerturbed(const std::string& plant_kind, double t_final_s) {
  const toml::table config =
      Config("hover-perturbed", {"plant=" + plant_kind, "simulator.accuracy=1e-11",
                                 "simulator.integration_scheme=\"cvode_bdf\""});
  std::vector<std::string> problems;
  const ScenarioConfig scenario = ParseScenario(config, &problems);
  DiagramBuilder builder;
  const SlungLoadParts parts = AddSlungLoadParts(scenario, &builder, nullptr);
  const auto& d = scenario.description;
  const int n = d.num_quads();
  Eigen::VectorXd thrust(n);
  for (int j = 0; j < n; ++j) thrust(j) = d.HoverThrust(j) * 1.001;
  auto& f = builder.AddSystem<ConstantVectorSource>("thrust", thrust);
  auto& tau = builder.AddSystem<ConstantVectorSource>("torque", Eigen::VectorXd::Zero(3 * n));
  builder.Connect(f.get_output_port(0), parts.plant->GetInputPort("thrust"));
  builder.Connect(tau.get_output_port(0), parts.plant->GetInputPort("torque"));
  auto diagram = builder.Build();
  Simulator simulator(*diagram, scenario.simulator);
  SetInitialState(scenario, *diagram, *parts.plant, &simulator.get_mutable_context());
  Trajectory out;
  for (int k = 1; k <= static_cast<int>(std::lround(t_final_s / 0.1)); ++k) {
    const SimulatorStatus status = simulator.AdvanceTo(0.1 * k);
    EXPECT_TRUE(status.succeeded()) << status.ToString();
    const Context& pc = diagram->GetSubsystemContext(*parts.plant, simulator.get_context());
    const plant::SlungLoadState s = parts.plant->GetState(pc);
    out.p_m.push_back(s.p_IP_I_m);
    out.q.push_back(s.q_IP.normalized());
    out.r_m.push_back(parts.plant->GetOutputPort("cable_tip").Eval(pc));
    out.quad_q.push_back(parts.plant->GetOutputPort("quad_quaternion").Eval(pc));
  }
  return out;
}

// The Simbody plant (the default, "simbody": the tree formulation here) and the
// Kane model agree on the first 20 s of hover-perturbed.
TEST(PlantAgreementTest, HoverPerturbedFirst20Seconds) {
  const Trajectory a = RunHoverPerturbed("simbody", 20.0);
  const Trajectory b = RunHoverPerturbed("kane", 20.0);
  ASSERT_EQ(a.p_m.size(), b.p_m.size());
  double dp = 0, dq = 0, dr = 0;
  for (size_t k = 0; k < a.p_m.size(); ++k) {
    dp = std::max(dp, (a.p_m[k] - b.p_m[k]).norm());
    dq = std::max(dq, a.q[k].angularDistance(b.q[k]));
    dr = std::max(dr, (a.r_m[k] - b.r_m[k]).cwiseAbs().maxCoeff());
  }
  ::testing::Test::RecordProperty("max_position_deviation_m", std::to_string(dp));
  ::testing::Test::RecordProperty("max_attitude_deviation_rad", std::to_string(dq));
  ::testing::Test::RecordProperty("max_cable_tip_deviation_m", std::to_string(dr));
  EXPECT_LT(dp, 1e-6);
  EXPECT_LT(dq, 1e-6);
  EXPECT_LT(dr, 1e-6);
}

/// Integrates the power of every external load and their resultant force:
///   Ẇ = Σ_j (f_L,j·v_qj + τ_j·ω_j + Δ_j·v_qj) + Δ_t·v_p + Δ_r·ω_p,
///   İ = Σ_j (f_L,j + Δ_j) + Δ_t   (gravity is left out: it is in the energy).
/// State [W (J); I (3, N·s, F_I)].
class ExternalWork final : public LeafSystem {
 public:
  explicit ExternalWork(int n) : LeafSystem("work"), n_(n) {
    for (const char* name : {"thrust", "torque", "quad_velocity", "quad_quaternion",
                             "quad_angular_velocity", "payload_velocity", "payload_angular_velocity",
                             "payload_force", "payload_torque", "quad_force"}) {
      const std::string s(name);
      const int size = s == "thrust" ? n : s == "quad_quaternion" ? 4 * n
                       : (s.rfind("payload", 0) == 0) ? 3 : 3 * n;
      DeclareInputPort(s, VectorSignal(size));
    }
    DeclareContinuousState(Eigen::VectorXd::Zero(4));
  }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::VectorXd* xdot) const override {
    const auto& f = EvalInput(c, 0);
    const auto& tau = EvalInput(c, 1);
    const auto& vq = EvalInput(c, 2);
    const auto& qq = EvalInput(c, 3);
    const auto& wq = EvalInput(c, 4);
    const Eigen::Vector3d vp = EvalInput(c, 5), wp = EvalInput(c, 6);
    const Eigen::Vector3d dt = EvalInput(c, 7), dr = EvalInput(c, 8);
    const auto& dq = EvalInput(c, 9);
    double power = dt.dot(vp) + dr.dot(wp);
    Eigen::Vector3d force = dt;
    for (int j = 0; j < n_; ++j) {
      const Eigen::Quaterniond q(qq(4 * j), qq(4 * j + 1), qq(4 * j + 2), qq(4 * j + 3));
      const Eigen::Vector3d lift = -f(j) * (q.normalized() * Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d load = lift + dq.segment<3>(3 * j);
      power += load.dot(vq.segment<3>(3 * j)) + tau.segment<3>(3 * j).dot(wq.segment<3>(3 * j));
      force += load;
    }
    (*xdot)(0) = power;
    xdot->tail<3>() = force;
  }
  int n_;
};

struct WorkRig {
  std::unique_ptr<Diagram> diagram;
  SlungLoadPlantBase* plant = nullptr;
  ExternalWork* work = nullptr;
  std::unique_ptr<Simulator> simulator;
};

// A plant under thrust (quad 1's cut for 0.3 s, with an upward push on the
// payload, when `cut_thrust`), torques and
// Table 4 constant disturbances, with the external-work integrator.
WorkRig MakeWorkRig(const std::string& plant_kind, bool cut_thrust) {
  const toml::table config = Config("hover-perturbed", {"plant=" + plant_kind, "simulator.accuracy=1e-11",
                                                        "simulator.integration_scheme=\"cvode_bdf\"",
                                                        "simulator.max_step_size=0.002"});
  std::vector<std::string> problems;
  ScenarioConfig scenario = ParseScenario(config, &problems);
  // Table 4's constant parts; the sinusoid and gust windows stay closed.
  const DisturbanceProfile table4 = DisturbanceProfile::Table4(3);
  scenario.disturbances = DisturbanceProfile::None(3);
  scenario.disturbances.payload_force_I_N = table4.payload_force_I_N;
  scenario.disturbances.payload_torque_P_Nm = table4.payload_torque_P_Nm;
  scenario.disturbances.quad_force_I_N = table4.quad_force_I_N;
  if (cut_thrust) {
    // Cutting quad 1's thrust alone keeps its cable taut: the payload (J_p =
    // 0.5 kg m²) pitches so fast (≈ 16 rad/s²) that anchor 1 drops faster than
    // a free-falling quad. An upward push on the payload during the cut
    // (NED: −z) makes the payload overtake the quads, and the cables go slack.
    scenario.disturbances.gust_force_I_N = {0.0, 0.0, -40.0};
    scenario.disturbances.gust_on_s = 0.2;
    scenario.disturbances.gust_off_s = 0.5;
  }
  DiagramBuilder builder;
  const SlungLoadParts parts = AddSlungLoadParts(scenario, &builder, nullptr);
  const auto& d = scenario.description;
  const int n = d.num_quads();
  Eigen::VectorXd thrust(n);
  for (int j = 0; j < n; ++j) thrust(j) = d.HoverThrust(j);
  auto& f = builder.AddSystem<ConstantVectorSource>("thrust", thrust);
  Eigen::VectorXd cut = Eigen::VectorXd::Zero(n);
  cut(0) = cut_thrust ? -thrust(0) : 0.0;
  auto& pulse = builder.AddSystem<Pulse>("cut", cut, 0.2, 0.5);
  auto& sum = builder.AddSystem<Adder>("thrust_sum", 2, n);
  builder.Connect(f.get_output_port(0), sum.get_input_port(0));
  builder.Connect(pulse.get_output_port(0), sum.get_input_port(1));
  Eigen::VectorXd torque(3 * n);
  for (int i = 0; i < 3 * n; ++i) torque(i) = 0.01 * std::sin(1.0 + i);
  auto& tau = builder.AddSystem<ConstantVectorSource>("torque", torque);
  builder.Connect(sum.get_output_port(0), parts.plant->GetInputPort("thrust"));
  builder.Connect(tau.get_output_port(0), parts.plant->GetInputPort("torque"));
  auto& work = builder.AddSystem<ExternalWork>(n);
  builder.Connect(sum.get_output_port(0), work.GetInputPort("thrust"));
  builder.Connect(tau.get_output_port(0), work.GetInputPort("torque"));
  for (const char* port : {"quad_velocity", "quad_quaternion", "quad_angular_velocity",
                           "payload_velocity", "payload_angular_velocity"}) {
    builder.Connect(parts.plant->GetOutputPort(port), work.GetInputPort(port));
  }
  for (const char* port : {"payload_force", "payload_torque", "quad_force"}) {
    builder.Connect(parts.disturbance->GetOutputPort(port), work.GetInputPort(port));
  }
  WorkRig rig;
  rig.diagram = builder.Build();
  rig.plant = parts.plant;
  rig.work = &work;
  rig.simulator = std::make_unique<Simulator>(*rig.diagram, scenario.simulator);
  SetInitialState(scenario, *rig.diagram, *rig.plant, &rig.simulator->get_mutable_context());
  return rig;
}

double Energy(const WorkRig& rig) {
  const Context& pc = rig.diagram->GetSubsystemContext(*rig.plant, rig.simulator->get_context());
  return rig.plant->GetOutputPort("energy").Eval(pc)(0);
}

Eigen::VectorXd WorkState(const WorkRig& rig) {
  return rig.diagram->GetSubsystemContext(*rig.work, rig.simulator->get_context()).get_continuous_state();
}

void CheckEnergyBalance(const std::string& plant_kind) {
  WorkRig rig = MakeWorkRig(plant_kind, false);
  const double e0 = Energy(rig);
  double max_error = 0.0, max_work = 0.0;
  for (int k = 1; k <= 40; ++k) {
    ASSERT_TRUE(rig.simulator->AdvanceTo(0.05 * k).succeeded());
    const double w = WorkState(rig)(0);
    max_error = std::max(max_error, std::abs(Energy(rig) - e0 - w));
    max_work = std::max(max_work, std::abs(w));
  }
  ::testing::Test::RecordProperty("max_energy_balance_error_J", std::to_string(max_error));
  ::testing::Test::RecordProperty("max_work_J", std::to_string(max_work));
  ASSERT_GT(max_work, 1.0);  // the check is not vacuous
  EXPECT_LT(max_error, 1e-6 * max_work);
}

// The tree formulation of the Simbody plant follows the constraint formulation on
// the first 20 s of hover-perturbed, as `slung compare` measures it.
TEST(PlantAgreementTest, SimbodyTreeFollowsSimbodyOnHoverPerturbed) {
  const Trajectory a = RunHoverPerturbed("simbody-constraint", 20.0);
  const Trajectory b = RunHoverPerturbed("simbody-tree", 20.0);
  ASSERT_EQ(a.p_m.size(), b.p_m.size());
  double dp = 0, dq = 0, dr = 0;
  for (size_t k = 0; k < a.p_m.size(); ++k) {
    dp = std::max(dp, (a.p_m[k] - b.p_m[k]).norm());
    dq = std::max(dq, a.q[k].angularDistance(b.q[k]));
    dr = std::max(dr, (a.r_m[k] - b.r_m[k]).cwiseAbs().maxCoeff());
  }
  ::testing::Test::RecordProperty("max_position_deviation_m", std::to_string(dp));
  std::cout << "tree vs constraint, hover-perturbed 20 s: max |dp| " << dp << " m, max angle " << dq
            << " rad, max |dr| " << dr << " m\n";
  EXPECT_LT(dp, 1e-6);
  EXPECT_LT(dq, 1e-6);
  EXPECT_LT(dr, 1e-6);
  // Torque-free quads at ω_j = 0 keep their attitude in both: the tree's
  // rotors are ground-relative, so no integration error of the cable angles
  // tilts the thrust (docs/plants.md, tree formulation: with the attitude
  // relative to the cable tip, the deviation here is 5.4e-10).
  double dquad = 0;
  for (size_t k = 0; k < a.quad_q.size(); ++k) {
    dquad = std::max(dquad, (a.quad_q[k] - b.quad_q[k]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(dquad, 1e-15);
}

// ΔE = work of thrust, torques and disturbances, Simbody tree formulation (2 s).
TEST(PlantAgreementTest, SimbodyTreeEnergyBalance) { CheckEnergyBalance("simbody-tree"); }

// ΔE = work of thrust, torques and disturbances, Kane model (2 s).
TEST(PlantAgreementTest, KaneEnergyBalance) { CheckEnergyBalance("kane"); }

// ΔE = work of thrust, torques and disturbances, Simbody constraint formulation (2 s).
TEST(PlantAgreementTest, SimbodyEnergyBalance) { CheckEnergyBalance("simbody-constraint"); }

// Quad 1's thrust is cut for 0.3 s while the payload is pushed up: the cables
// go slack and re-tension with inelastic impulses.
TEST(PlantAgreementTest, SlackCableRetensionsInelastically) {
  WorkRig rig = MakeWorkRig("simbody-constraint", true);
  const auto& plant = dynamic_cast<const plant::SimbodySlungLoadPlant&>(*rig.plant);
  const double e0 = Energy(rig);
  auto momentum = [&] {
    return plant.CalcLinearMomentum(rig.diagram->GetSubsystemContext(plant, rig.simulator->get_context()));
  };
  const Eigen::Vector3d p0 = momentum();
  double mass = plant.description().payload_mass_kg;
  for (const auto& q : plant.description().quads) mass += q.mass_kg;
  const Eigen::Vector3d weight(0, 0, mass * plant.description().gravity_mps2);
  bool went_slack = false, retensioned = false;
  double previous_dissipation = 0.0, max_momentum_error = 0.0, max_after = 0.0;
  for (int k = 1; k <= 1500; ++k) {
    const double t = 0.001 * k;
    ASSERT_TRUE(rig.simulator->AdvanceTo(t).succeeded());
    const Context& pc = rig.diagram->GetSubsystemContext(plant, rig.simulator->get_context());
    const Eigen::VectorXd tension = plant.GetOutputPort("cable_tension").Eval(pc);
    const bool taut = plant.GetOutputPort("cable_taut").Eval(pc)(0) > 0.5;
    EXPECT_GE(tension.minCoeff(), 0.0) << "t = " << t;


    went_slack = went_slack || !taut;
    if (went_slack && taut) retensioned = true;
    const Eigen::VectorXd w = WorkState(rig);
    // p(t) − p(0) = ∫ (external forces + weight) dt: the impulse is internal.
    // Relative to the momentum scale |p0| + |mg| t.
    max_momentum_error = std::max(max_momentum_error, (momentum() - p0 - w.tail<3>() - weight * t).norm() /
                                                          (p0.norm() + weight.norm() * t));
    // E0 + W − E is the energy dissipated: never negative, never decreasing.
    const double dissipation = e0 + w(0) - Energy(rig);
    EXPECT_GE(dissipation, previous_dissipation - 1e-7) << "t = " << t;
    previous_dissipation = std::max(previous_dissipation, dissipation);
    // While taut (after a re-tension too) the rope constraint holds.
    if (taut) max_after = std::max(max_after, std::abs(plant.CableDistance(pc, 0) - 0.98));
  }
  EXPECT_TRUE(went_slack);
  EXPECT_TRUE(retensioned);
  ::testing::Test::RecordProperty("energy_dissipated_J", std::to_string(previous_dissipation));
  ::testing::Test::RecordProperty("max_relative_momentum_error", std::to_string(max_momentum_error));
  EXPECT_GT(previous_dissipation, 1e-6);  // the re-tension impulse is inelastic
  EXPECT_LT(max_momentum_error, 1e-9);
  EXPECT_LT(max_after, 1e-9);
}

}  // namespace
}  // namespace slung::experiments::testing

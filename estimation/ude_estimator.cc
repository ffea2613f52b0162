#include "ude_estimator.h"

#include "slung_load_signals.h"
#include "so3.h"

namespace slung::estimation {

UdeEstimator::UdeEstimator(std::string name, plant::SlungLoadDescription model,
                           UdeEstimatorConfig config)
    : LeafSystem(std::move(name)),
      n_(model.num_quads()),
      config_(config),
      law_(std::move(model), config.gains, config.period_s, config.use_imu) {
  const int n = n_;
  namespace sig = plant::signals;
  in_.measurement = plant::SlungLoadMeasurementInputs(
      n, plant::SlungLoadMeasurementInputs::Position::kOmit, input_port_declarer());
  in_.quad_quaternion = &DeclareInputPort("quad_quaternion", sig::QuadQuaternion(n));
  in_.thrust = &DeclareInputPort("thrust", sig::Thrust(n));
  if (config_.use_imu) {
    in_.quad_specific_force = &DeclareInputPort("quad_specific_force", sig::QuadSpecificForce(n));
  }

  z_ = DeclareAbstractState(State{});
  out_.delta_T_hat = DeclareStateOutputPort("delta_T_hat", sig::EffectiveForceDisturbance(),
                                            Eigen::VectorXd::Zero(3));
  out_.delta_R_hat = DeclareStateOutputPort("delta_R_hat", sig::EffectiveTorqueDisturbance(),
                                            Eigen::VectorXd::Zero(3));
  out_.delta_perp_hat = DeclareStateOutputPort(
      "delta_perp_hat", sig::PerpendicularQuadDisturbance(n), Eigen::VectorXd::Zero(3 * n));
  DeclarePeriodicDiscreteUpdate(config_.period_s, config_.offset_s, &UdeEstimator::Update,
                                "UDE disturbance estimation (Eq. 16-17)");
}

void UdeEstimator::Update(const Context& context, DiscreteValues* next) const {
  const int n = n_;
  const math::SlungLoadMeasurement m = in_.measurement.Eval(context);
  const Eigen::VectorXd& q = in_.quad_quaternion->Eval(context);
  const Eigen::VectorXd& thrust = in_.thrust->Eval(context);
  std::vector<Eigen::Matrix3d> R_Ij;
  std::vector<Eigen::Vector3d> lift, a_s;
  for (int j = 0; j < n; ++j) {
    R_Ij.push_back(math::RotationFromWxyz(q, 4 * j));
    lift.push_back(-thrust(j) * R_Ij.back().col(2));
  }
  if (config_.use_imu) {
    const Eigen::VectorXd& a = in_.quad_specific_force->Eval(context);
    for (int j = 0; j < n; ++j) a_s.push_back(a.segment<3>(3 * j));
  }

  State& state = next->get_mutable(z_);
  const Eigen::VectorXd z = state ? *state : law_.Initialize(m);
  const UdeEstimates e = law_.Estimate(z, m);
  (*next)[out_.delta_T_hat] = e.delta_T_I_N;
  (*next)[out_.delta_R_hat] = e.delta_R_P_Nm;
  for (int j = 0; j < n; ++j) (*next)[out_.delta_perp_hat].segment<3>(3 * j) = e.delta_perp_I_N[j];
  state = law_.Step(z, m, lift, R_Ij, a_s);
}

}  // namespace slung::estimation

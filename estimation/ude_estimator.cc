#include "ude_estimator.h"

#include "slung_load_signals.h"
#include "so3.h"

namespace slung::estimation {

namespace {
enum Input {
  kPayloadVelocity,
  kPayloadRotation,
  kPayloadAngularVelocity,
  kCableTip,
  kCableTipVelocity,
  kQuadQuaternion,
  kThrust,
  kSpecificForce
};
}  // namespace

UdeEstimator::UdeEstimator(std::string name, plant::SlungLoadDescription model,
                           UdeEstimatorConfig config)
    : LeafSystem(std::move(name)),
      n_(model.num_quads()),
      config_(config),
      law_(std::move(model), config.gains, config.period_s, config.use_imu) {
  const int n = n_;
  namespace sig = plant::signals;
  DeclareInputPort("payload_velocity", sig::PayloadVelocity());
  DeclareInputPort("payload_rotation", sig::PayloadRotation());
  DeclareInputPort("payload_angular_velocity", sig::PayloadAngularVelocity());
  DeclareInputPort("cable_tip", sig::CableTip(n));
  DeclareInputPort("cable_tip_velocity", sig::CableTipVelocity(n));
  DeclareInputPort("quad_quaternion", sig::QuadQuaternion(n));
  DeclareInputPort("thrust", sig::Thrust(n));
  if (config_.use_imu) DeclareInputPort("quad_specific_force", sig::QuadSpecificForce(n));

  DeclareOutputPort(
      "delta_T_hat", sig::EffectiveForceDisturbance(),
      [](const Context& c, Eigen::VectorXd* y) { *y = c.get_discrete_state(kOutputGroup).head<3>(); },
      Feedthrough::kStateOnly);
  DeclareOutputPort(
      "delta_R_hat", sig::EffectiveTorqueDisturbance(),
      [](const Context& c, Eigen::VectorXd* y) {
        *y = c.get_discrete_state(kOutputGroup).segment<3>(3);
      },
      Feedthrough::kStateOnly);
  DeclareOutputPort(
      "delta_perp_hat",
      sig::PerpendicularQuadDisturbance(n),
      [n](const Context& c, Eigen::VectorXd* y) {
        *y = c.get_discrete_state(kOutputGroup).segment(6, 3 * n);
      },
      Feedthrough::kStateOnly);

  DeclareDiscreteState(Eigen::VectorXd::Zero(law_.state_size()));
  DeclareDiscreteState(Eigen::VectorXd::Zero(1));
  DeclareDiscreteState(Eigen::VectorXd::Zero(6 + 3 * n));
  DeclarePeriodicDiscreteUpdate(
      config_.period_s, config_.offset_s,
      [this](const Context& c, DiscreteValues* next) { Update(c, next); },
      "UDE disturbance estimation (Eq. 16-17)");
}

void UdeEstimator::Update(const Context& context, DiscreteValues* next) const {
  const int n = n_;
  const math::SlungLoadMeasurement m = math::SlungLoadMeasurement::FromPortValues(
      Eigen::VectorXd::Zero(3), EvalInput(context, kPayloadVelocity),
      EvalInput(context, kPayloadRotation), EvalInput(context, kPayloadAngularVelocity),
      EvalInput(context, kCableTip), EvalInput(context, kCableTipVelocity));
  const Eigen::VectorXd& q = EvalInput(context, kQuadQuaternion);
  const Eigen::VectorXd& thrust = EvalInput(context, kThrust);
  std::vector<Eigen::Matrix3d> R_Ij;
  std::vector<Eigen::Vector3d> lift, a_s;
  for (int j = 0; j < n; ++j) {
    R_Ij.push_back(math::RotationFromWxyz(q, 4 * j));
    lift.push_back(-thrust(j) * R_Ij.back().col(2));
  }
  if (config_.use_imu) {
    const Eigen::VectorXd& a = EvalInput(context, kSpecificForce);
    for (int j = 0; j < n; ++j) a_s.push_back(a.segment<3>(3 * j));
  }

  const bool initialized = context.get_discrete_state(kInitializedGroup)(0) != 0.0;
  const Eigen::VectorXd z =
      initialized ? Eigen::VectorXd(context.get_discrete_state(kZGroup)) : law_.Initialize(m);
  const UdeEstimates e = law_.Estimate(z, m);
  Eigen::VectorXd& y = (*next)[kOutputGroup];
  y.head<3>() = e.delta_T_I_N;
  y.segment<3>(3) = e.delta_R_P_Nm;
  for (int j = 0; j < n; ++j) y.segment<3>(6 + 3 * j) = e.delta_perp_I_N[j];
  (*next)[kZGroup] = law_.Step(z, m, lift, R_Ij, a_s);
  (*next)[kInitializedGroup](0) = 1.0;
}

}  // namespace slung::estimation

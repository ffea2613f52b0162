#include "imu.h"

#include <cmath>
#include <stdexcept>

#include "sensor_noise.h"
#include "slung_load_signals.h"
#include "text_format.h"

namespace slung::plant::sensors {

namespace {
void Check(const char* field, double value, bool strictly_positive) {
  if (!std::isfinite(value) || value < 0.0 || (strictly_positive && value == 0.0)) {
    throw std::invalid_argument(std::string("Imu: ") + field + " = " + FormatNumber(value) +
                                "; it must be finite and " + (strictly_positive ? "> 0" : ">= 0"));
  }
}
}  // namespace

ImuLaw::ImuLaw(int num_quads, ImuConfig config) : n_(num_quads), config_(config) {
  Check("period_s", config_.period_s, true);
  Check("gyro_std_radps", config_.gyro_std_radps, false);
  Check("gyro_bias_walk_radps_per_sqrt_s", config_.gyro_bias_walk_radps_per_sqrt_s, false);
  Check("accel_std_mps2", config_.accel_std_mps2, false);
  Check("accel_bias_walk_mps2_per_sqrt_s", config_.accel_bias_walk_mps2_per_sqrt_s, false);
}

Eigen::VectorXd ImuLaw::Measure(const Eigen::VectorXd& truth, const Eigen::VectorXd& bias,
                                std::uint64_t k) const {
  const int m = 6 * n_;
  Eigen::VectorXd y = truth + bias;
  for (int c = 0; c < m; ++c) {
    const double sigma = c < 3 * n_ ? config_.gyro_std_radps : config_.accel_std_mps2;
    if (sigma > 0.0) y(c) += sigma * CounterNormal(config_.seed, kImuStreams + c, k);
  }
  return y;
}

Eigen::VectorXd ImuLaw::StepBias(const Eigen::VectorXd& bias, std::uint64_t k) const {
  const int m = 6 * n_;
  const double root_T = std::sqrt(config_.period_s);
  Eigen::VectorXd b = bias;
  for (int c = 0; c < m; ++c) {
    const double sigma = c < 3 * n_ ? config_.gyro_bias_walk_radps_per_sqrt_s
                                    : config_.accel_bias_walk_mps2_per_sqrt_s;
    if (sigma > 0.0) b(c) += sigma * root_T * CounterNormal(config_.seed, kImuStreams + m + c, k);
  }
  return b;
}

Imu::Imu(std::string name, int num_quads, ImuConfig config)
    : LeafSystem(std::move(name)), n_(num_quads), law_(num_quads, config) {
  namespace s = plant::signals;
  const int n = n_;
  auto measured = [this](const char* port, const SignalInfo& info) {
    const Channel channel{&DeclareInputPort(port, info),
                          DeclareDiscreteState(Eigen::VectorXd::Zero(info.size()))};
    DeclareOutputPort(port, info, [this, channel](const Context& c, Eigen::VectorXd* y) {
      *y = c.get_abstract_state(state_).sampled ? c.get_discrete_state(channel.measured) : channel.truth->Eval(c);
    });
    return channel;
  };
  gyro_ = measured("quad_angular_velocity", s::QuadAngularVelocity(n));
  accel_ = measured("quad_specific_force", s::QuadSpecificForce(n));
  gyro_.bias = DeclareStateOutputPort(
      "gyro_bias", SignalInfo{{n, 3}, "rad/s", s::kQuadFrame, "gyro bias b_g,j"});
  accel_.bias = DeclareStateOutputPort(
      "accel_bias", SignalInfo{{n, 3}, "m/s^2", s::kQuadFrame, "accelerometer bias b_a,j"});
  state_ = DeclareAbstractState(State{Eigen::VectorXd::Zero(6 * n), false});
  DeclarePeriodicDiscreteUpdate(config.period_s, 0.0, &Imu::Update, "IMU sample: noise and bias random walk");
}

void Imu::Update(const Context& context, DiscreteValues* next) const {
  const int h = 3 * n_;
  const auto k = static_cast<std::uint64_t>(std::llround(context.get_time() / law_.config().period_s));
  Eigen::VectorXd truth(2 * h);
  truth << gyro_.truth->Eval(context), accel_.truth->Eval(context);
  State& state = next->get_mutable(state_);
  const Eigen::VectorXd b = state.bias;
  const Eigen::VectorXd y = law_.Measure(truth, b, k);
  (*next)[gyro_.measured] = y.head(h);
  (*next)[accel_.measured] = y.tail(h);
  (*next)[gyro_.bias] = b.head(h);
  (*next)[accel_.bias] = b.tail(h);
  state.sampled = true;
  state.bias = law_.StepBias(b, k);
}

}  // namespace slung::plant::sensors

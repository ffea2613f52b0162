#include "motion_capture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

#include "sensor_noise.h"
#include "slung_load_signals.h"
#include "text_format.h"

namespace slung::plant::sensors {

namespace {
Eigen::Matrix3d RotationNoise(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
}

void CheckNonNegative(const char* field, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("MotionCapture: ") + field + " = " +
                                FormatNumber(value) + "; it must be finite and >= 0");
  }
}
}  // namespace

MotionCaptureLaw::MotionCaptureLaw(int num_quads, MotionCaptureConfig config)
    : n_(num_quads), config_(config) {
  if (!(config_.period_s > 0.0) || !std::isfinite(config_.period_s)) {
    throw std::invalid_argument("MotionCapture: period_s = " + FormatNumber(config_.period_s) +
                                "; it must be finite and > 0");
  }
  if (config_.latency_samples < 0) {
    throw std::invalid_argument("MotionCapture: latency_samples = " +
                                std::to_string(config_.latency_samples) + "; it must be >= 0");
  }
  CheckNonNegative("position_std_m", config_.position_std_m);
  CheckNonNegative("attitude_std_rad", config_.attitude_std_rad);
  CheckNonNegative("velocity_std_mps", config_.velocity_std_mps);
  CheckNonNegative("rate_std_radps", config_.rate_std_radps);
  if (!(config_.dropout_probability >= 0.0 && config_.dropout_probability < 1.0)) {
    throw std::invalid_argument("MotionCapture: dropout_probability = " +
                                FormatNumber(config_.dropout_probability) +
                                "; it must be in [0, 1)");
  }
}

double MotionCaptureLaw::Noise(int channel, std::uint64_t k) const {
  return CounterNormal(config_.seed, kMotionCaptureStreams + static_cast<std::uint64_t>(channel), k);
}

bool MotionCaptureLaw::Dropped(std::uint64_t k) const {
  return config_.dropout_probability > 0.0 &&
         CounterUniform(config_.seed, kMotionCaptureStreams + kDropoutChannel, k) <
             config_.dropout_probability;
}

Eigen::VectorXd MotionCaptureLaw::Measure(const Eigen::VectorXd& truth, std::uint64_t k) const {
  const auto& c = config_;
  Eigen::VectorXd m = truth;
  auto noise3 = [&](int channel) {
    return Eigen::Vector3d(Noise(channel, k), Noise(channel + 1, k), Noise(channel + 2, k));
  };
  m.segment<3>(0) += c.position_std_m * noise3(0);
  m.segment<3>(3) += c.velocity_std_mps * noise3(3);
  using RowMajor = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const Eigen::Matrix3d R = Eigen::Map<const RowMajor>(truth.data() + 6);
  Eigen::Map<RowMajor>(m.data() + 6) = R * RotationNoise(c.attitude_std_rad * noise3(6));
  m.segment<3>(15) += c.rate_std_radps * noise3(9);
  const int tips = 18, tip_rates = 18 + 2 * n_, quats = 18 + 4 * n_;
  for (int i = 0; i < 2 * n_; ++i) {
    m(tips + i) += c.position_std_m * Noise(12 + i, k);
    m(tip_rates + i) += c.velocity_std_mps * Noise(12 + 2 * n_ + i, k);
  }
  for (int j = 0; j < n_; ++j) {
    const int at = quats + 4 * j;
    const Eigen::Quaterniond q(truth(at), truth(at + 1), truth(at + 2), truth(at + 3));
    Eigen::Quaterniond noisy(q.toRotationMatrix() *
                             RotationNoise(c.attitude_std_rad * noise3(12 + 4 * n_ + 3 * j)));
    if (noisy.dot(q) < 0.0) noisy.coeffs() = -noisy.coeffs();  // keep the truth's hemisphere
    m.segment<4>(at) << noisy.w(), noisy.x(), noisy.y(), noisy.z();
  }
  return m;
}

MotionCapture::MotionCapture(std::string name, int num_quads, MotionCaptureConfig config)
    : LeafSystem(std::move(name)), law_(num_quads, config) {
  namespace s = plant::signals;
  const int n = num_quads;
  const std::pair<const char*, SignalInfo> ports[] = {
      {"payload_position", s::PayloadPosition()},
      {"payload_velocity", s::PayloadVelocity()},
      {"payload_rotation", s::PayloadRotation()},
      {"payload_angular_velocity", s::PayloadAngularVelocity()},
      {"cable_tip", s::CableTip(n)},
      {"cable_tip_velocity", s::CableTipVelocity(n)},
      {"quad_quaternion", s::QuadQuaternion(n)}};
  for (const auto& [port, info] : ports) {
    const Channel channel{&DeclareInputPort(port, info),
                          DeclareDiscreteState(Eigen::VectorXd::Zero(info.size()))};
    DeclareOutputPort(port, info, [this, channel](const Context& c, Eigen::VectorXd* y) {
      *y = c.get_abstract_state(line_).sampled ? c.get_discrete_state(channel.measured) : channel.truth->Eval(c);
    });
    channels_.push_back(channel);
  }
  dropped_ = DeclareStateOutputPort(
      "dropped", SignalInfo{{1}, "1", "", "1 while the output holds an earlier sample (dropout)"});
  line_ = DeclareAbstractState(DelayLine{
      std::vector<Eigen::VectorXd>(static_cast<size_t>(config.latency_samples) + 1, Eigen::VectorXd::Zero(law_.size())),
      false});
  DeclarePeriodicDiscreteUpdate(config.period_s, 0.0, &MotionCapture::Update,
                                "motion-capture sample: noise, delay line, dropout");
}

Eigen::VectorXd MotionCapture::Truth(const Context& context) const {
  Eigen::VectorXd truth(law_.size());
  int offset = 0;
  for (const Channel& channel : channels_) {
    const Eigen::VectorXd& u = channel.truth->Eval(context);
    truth.segment(offset, u.size()) = u;
    offset += static_cast<int>(u.size());
  }
  return truth;
}

void MotionCapture::Update(const Context& context, DiscreteValues* next) const {
  const auto k = static_cast<std::uint64_t>(std::llround(context.get_time() / law_.config().period_s));
  const Eigen::VectorXd sample = law_.Measure(Truth(context), k);
  DelayLine& line = next->get_mutable(line_);
  const bool first = !line.sampled;
  if (first) {
    for (Eigen::VectorXd& slot : line.samples) slot = sample;
  } else {
    std::rotate(line.samples.begin(), line.samples.begin() + 1, line.samples.end());
    line.samples.back() = sample;
  }
  const bool dropped = !first && law_.Dropped(k);
  if (!dropped) {
    int offset = 0;
    for (const Channel& channel : channels_) {
      Eigen::VectorXd& y = (*next)[channel.measured];
      y = line.samples.front().segment(offset, y.size());
      offset += static_cast<int>(y.size());
    }
  }
  (*next)[dropped_](0) = dropped ? 1.0 : 0.0;
  line.sampled = true;
}

}  // namespace slung::plant::sensors

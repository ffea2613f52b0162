// Motion capture and IMU models alone: noise statistics over 1e5 seeded
// samples, latency in whole samples, dropouts holding the last sample, and
// the bias random walk's linear variance growth.

#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "imu.h"
#include "motion_capture.h"

namespace slung::plant::sensors {
namespace {

constexpr int kSamples = 100000;
constexpr int kQuads = 3;

struct Stats {
  double mean = 0.0, std = 0.0;
};

Stats Measure(const std::function<double(std::uint64_t)>& draw) {
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double x = draw(static_cast<std::uint64_t>(k));
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / kSamples;
  return {mean, std::sqrt(sum2 / kSamples - mean * mean)};
}

// |mean| within 5% of sigma and std within 5% of sigma.
void ExpectGaussian(const Stats& s, double sigma, const std::string& what) {
  EXPECT_LT(std::abs(s.mean), 0.05 * sigma) << what;
  EXPECT_NEAR(s.std, sigma, 0.05 * sigma) << what;
}

// Truth with identity rotations: [x_p, v_p, R_IP, w_p, r, v_r, q].
Eigen::VectorXd MocapTruth(const MotionCaptureLaw& law, double x) {
  Eigen::VectorXd t = Eigen::VectorXd::Zero(law.size());
  t(0) = x;
  t(6) = t(10) = t(14) = 1.0;
  for (int j = 0; j < kQuads; ++j) t(18 + 4 * kQuads + 4 * j) = 1.0;
  return t;
}

MotionCaptureConfig NoisyMocap() {
  MotionCaptureConfig c;
  c.position_std_m = 0.002;
  c.attitude_std_rad = 0.01;
  c.velocity_std_mps = 0.03;
  c.rate_std_radps = 0.05;
  c.dropout_probability = 0.1;
  c.seed = 7;
  return c;
}

// One pass over the samples: each measurement is drawn once and feeds every
// quantity's statistics.
TEST(MotionCaptureTest, NoiseMeanAndStdOnEveryQuantity) {
  const MotionCaptureLaw law(kQuads, NoisyMocap());
  const Eigen::VectorXd truth = MocapTruth(law, 0.0);
  const auto c = law.config();
  using RowMajor = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const int quad3 = 18 + 4 * kQuads + 4 * 2;
  struct Quantity {
    const char* what;
    double sigma;
    std::function<double(const Eigen::VectorXd&)> error;
    double sum = 0.0, sum2 = 0.0;
  };
  std::vector<Quantity> quantities = {
      {"payload y", c.position_std_m, [](const Eigen::VectorXd& m) { return m(1); }},
      {"payload v_z", c.velocity_std_mps, [](const Eigen::VectorXd& m) { return m(5); }},
      {"payload w_y", c.rate_std_radps, [](const Eigen::VectorXd& m) { return m(16); }},
      {"cable tip r_2,y", c.position_std_m, [](const Eigen::VectorXd& m) { return m(18 + 3); }},
      {"cable tip velocity v_1,x", c.velocity_std_mps,
       [](const Eigen::VectorXd& m) { return m(18 + 2 * kQuads); }},
      // Attitude: the rotation vector of R_true^T R_measured (R_true = I), per axis.
      {"payload attitude z", c.attitude_std_rad,
       [](const Eigen::VectorXd& m) {
         const Eigen::AngleAxisd aa(Eigen::Matrix3d(Eigen::Map<const RowMajor>(m.data() + 6)));
         return (aa.angle() * aa.axis()).z();
       }},
      {"quad 3 attitude x", c.attitude_std_rad, [quad3](const Eigen::VectorXd& m) {
         const Eigen::AngleAxisd aa(Eigen::Quaterniond(m(quad3), m(quad3 + 1), m(quad3 + 2), m(quad3 + 3)));
         return (aa.angle() * aa.axis()).x();
       }}};
  int drops = 0;
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::VectorXd m = law.Measure(truth, k);
    for (auto& q : quantities) {
      const double e = q.error(m);
      q.sum += e;
      q.sum2 += e * e;
    }
    drops += law.Dropped(k) ? 1 : 0;
  }
  for (const auto& q : quantities) {
    const double mean = q.sum / kSamples;
    ExpectGaussian({mean, std::sqrt(q.sum2 / kSamples - mean * mean)}, q.sigma, q.what);
  }
  EXPECT_NEAR(static_cast<double>(drops) / kSamples, c.dropout_probability, 0.05 * c.dropout_probability);
}

// Runs the block's periodic update at t_k = kT with payload x = k, the way the
// Simulator does, and returns the delivered payload x and dropped flag.
struct MocapRig {
  explicit MocapRig(MotionCaptureConfig config)
      : block("mocap", kQuads, config), context(block.CreateDefaultContext()) {}
  void Sample(int k) {
    context->SetTime(k * block.law().config().period_s);
    const Eigen::VectorXd truth = MocapTruth(block.law(), k);
    int offset = 0;
    for (int i = 0; i < block.num_input_ports(); ++i) {
      const int size = block.get_input_port(i).info().size();
      block.get_input_port(i).FixValue(context.get(), truth.segment(offset, size));
      offset += size;
    }
    DiscreteValues next = context->CopyDiscreteValues();
    for (const auto& e : block.periodic_events()) e.update(*context, &next);
    context->SetDiscreteValues(std::move(next));
  }
  double x() const { return block.GetOutputPort("payload_position").Eval(*context)(0); }
  bool dropped() const { return block.GetOutputPort("dropped").Eval(*context)(0) > 0.5; }
  MotionCapture block;
  std::unique_ptr<Context> context;
};

MotionCaptureConfig Exact(int latency) {
  MotionCaptureConfig c;
  c.latency_samples = latency;
  c.position_std_m = c.attitude_std_rad = c.velocity_std_mps = c.rate_std_radps = 0.0;
  c.dropout_probability = 0.0;
  return c;
}

TEST(MotionCaptureTest, LatencyIsExactInSamples) {
  for (int latency : {0, 1, 3}) {
    MocapRig rig(Exact(latency));
    for (int k = 0; k < 20; ++k) {
      rig.Sample(k);
      EXPECT_EQ(rig.x(), std::max(0, k - latency)) << "latency " << latency << ", k = " << k;
    }
  }
}

TEST(MotionCaptureTest, PassesTruthThroughBeforeTheFirstSample) {
  MocapRig rig(Exact(2));
  const Eigen::VectorXd truth = MocapTruth(rig.block.law(), 0.25);
  rig.block.GetInputPort("payload_position").FixValue(rig.context.get(), truth.head<3>());
  EXPECT_EQ(rig.x(), 0.25);
}

TEST(MotionCaptureTest, DropoutHoldsTheLastDeliveredSample) {
  MotionCaptureConfig c = Exact(1);
  c.dropout_probability = 0.3;
  c.seed = 3;
  MocapRig rig(c);
  int drops = 0;
  double previous = 0.0;
  for (int k = 0; k < 200; ++k) {
    rig.Sample(k);
    if (rig.dropped()) {
      ++drops;
      EXPECT_EQ(rig.x(), previous) << "k = " << k;
    } else {
      EXPECT_EQ(rig.x(), std::max(0, k - 1)) << "k = " << k;
    }
    previous = rig.x();
  }
  EXPECT_GT(drops, 40);
  EXPECT_LT(drops, 80);
}

// Every output port is its slice of the law's measurement, bit for bit: sample
// k delivers m_max(0, k-L) = Measure(truth_max(0, k-L), ·) unless it is dropped,
// and then the port holds what it delivered before.
TEST(MotionCaptureTest, EveryPortIsItsSliceOfTheDeliveredMeasurement) {
  MotionCaptureConfig c = NoisyMocap();
  c.latency_samples = 2;
  c.dropout_probability = 0.3;
  MotionCapture block("mocap", kQuads, c);
  const MotionCaptureLaw& law = block.law();
  auto context = block.CreateDefaultContext();
  // A truth that changes every sample in every entry but the rotations.
  auto truth = [&](int k) {
    Eigen::VectorXd t = MocapTruth(law, 0.0);
    for (int i = 0; i < law.size(); ++i) {
      const bool rotation = (i >= 6 && i < 15) || i >= 18 + 4 * kQuads;
      if (!rotation) t(i) = 0.01 * i + k;
    }
    return t;
  };
  std::vector<Eigen::VectorXd> samples;
  Eigen::VectorXd delivered;
  int drops = 0;
  for (int k = 0; k < 30; ++k) {
    context->SetTime(k * c.period_s);
    const Eigen::VectorXd t = truth(k);
    for (int i = 0, at = 0; i < block.num_input_ports(); ++i) {
      const int size = block.get_input_port(i).size();
      block.get_input_port(i).FixValue(context.get(), t.segment(at, size));
      at += size;
    }
    DiscreteValues next = context->CopyDiscreteValues();
    for (const auto& e : block.periodic_events()) e.update(*context, &next);
    context->SetDiscreteValues(std::move(next));
    samples.push_back(law.Measure(t, k));
    const bool dropped = k > 0 && law.Dropped(k);
    if (!dropped) delivered = samples[std::max(0, k - c.latency_samples)];
    drops += dropped ? 1 : 0;
    EXPECT_EQ(block.GetOutputPort("dropped").Eval(*context)(0), dropped ? 1.0 : 0.0) << k;
    for (int i = 0, at = 0; i < block.num_input_ports(); ++i) {
      const InputPort& input = block.get_input_port(i);
      EXPECT_EQ(block.GetOutputPort(input.name()).Eval(*context), delivered.segment(at, input.size()))
          << input.name() << ", k = " << k;
      at += input.size();
    }
  }
  EXPECT_GT(drops, 3);
}

TEST(MotionCaptureTest, RefusesBadParametersNamingTheField) {
  MotionCaptureConfig c;
  c.latency_samples = -1;
  EXPECT_THROW(
      {
        try {
          MotionCapture("m", 3, c);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "MotionCapture: latency_samples = -1; it must be >= 0");
          throw;
        }
      },
      std::invalid_argument);
  c = MotionCaptureConfig{};
  c.dropout_probability = 1.0;
  EXPECT_THROW(MotionCapture("m", 3, c), std::invalid_argument);
}

ImuConfig NoisyImu() {
  ImuConfig c;
  c.gyro_std_radps = 0.02;
  c.accel_std_mps2 = 0.1;
  c.gyro_bias_walk_radps_per_sqrt_s = 0.001;
  c.accel_bias_walk_mps2_per_sqrt_s = 0.01;
  c.seed = 11;
  return c;
}

TEST(ImuTest, WhiteNoiseMeanAndStd) {
  const ImuLaw law(kQuads, NoisyImu());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6 * kQuads);
  auto channel = [&](int c) { return [&, c](std::uint64_t k) { return law.Measure(zero, zero, k)(c); }; };
  ExpectGaussian(Measure(channel(4)), law.config().gyro_std_radps, "gyro quad 2 y");
  ExpectGaussian(Measure(channel(3 * kQuads + 8)), law.config().accel_std_mps2, "accel quad 3 z");
}

// Var b[k] = k T sigma_b^2: the bias walk's spread grows as sqrt(t).
TEST(ImuTest, BiasRandomWalkVarianceGrowsLinearly) {
  constexpr int kManyQuads = 2000;  // 6000 gyro and 6000 accelerometer channels.
  const ImuLaw law(kManyQuads, NoisyImu());
  const double T = law.config().period_s;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(6 * kManyQuads);
  for (int k = 0; k < 400; ++k) {
    b = law.StepBias(b, k);
    if (k + 1 == 100 || k + 1 == 400) {
      const int steps = k + 1;
      const Eigen::VectorXd gyro = b.head(3 * kManyQuads), accel = b.tail(3 * kManyQuads);
      const double var_g = gyro.squaredNorm() / gyro.size();
      const double var_a = accel.squaredNorm() / accel.size();
      const double sg = law.config().gyro_bias_walk_radps_per_sqrt_s;
      const double sa = law.config().accel_bias_walk_mps2_per_sqrt_s;
      EXPECT_NEAR(var_g, steps * T * sg * sg, 0.05 * steps * T * sg * sg) << steps;
      EXPECT_NEAR(var_a, steps * T * sa * sa, 0.05 * steps * T * sa * sa) << steps;
      EXPECT_LT(std::abs(gyro.mean()), 0.05 * std::sqrt(steps * T) * sg) << steps;
    }
  }
}

TEST(ImuTest, BlockAddsTheBiasItReportsAndStepsIt) {
  ImuConfig c = NoisyImu();
  c.gyro_std_radps = c.accel_std_mps2 = 0.0;
  Imu imu("imu", kQuads, c);
  auto context = imu.CreateDefaultContext();
  const Eigen::VectorXd w = Eigen::VectorXd::Constant(3 * kQuads, 0.5);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(3 * kQuads, -9.81);
  imu.GetInputPort("quad_angular_velocity").FixValue(context.get(), w);
  imu.GetInputPort("quad_specific_force").FixValue(context.get(), a);
  EXPECT_EQ(imu.GetOutputPort("quad_angular_velocity").Eval(*context), w);  // before the first sample
  for (int k = 0; k < 5; ++k) {
    context->SetTime(k * c.period_s);
    DiscreteValues next = context->CopyDiscreteValues();
    for (const auto& e : imu.periodic_events()) e.update(*context, &next);
    context->SetDiscreteValues(std::move(next));
    const Eigen::VectorXd bias_g = imu.GetOutputPort("gyro_bias").Eval(*context);
    EXPECT_TRUE(imu.GetOutputPort("quad_angular_velocity").Eval(*context).isApprox(w + bias_g, 1e-14));
    EXPECT_TRUE(imu.GetOutputPort("quad_specific_force").Eval(*context).isApprox(
        a + imu.GetOutputPort("accel_bias").Eval(*context), 1e-14));
    if (k == 0) EXPECT_EQ(bias_g.norm(), 0.0);  // b[0] = 0
    if (k > 0) EXPECT_GT(bias_g.norm(), 0.0);
  }
}

// The measured ports are Measure(truth, b[k], k) split into gyro and
// accelerometer, and the bias ports b[k], bit for bit, with b[k+1] = StepBias(b[k], k).
TEST(ImuTest, PortsAreTheLawsReadingAndBias) {
  const ImuConfig c = NoisyImu();
  Imu imu("imu", kQuads, c);
  auto context = imu.CreateDefaultContext();
  const int h = 3 * kQuads;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * h);
  for (int k = 0; k < 6; ++k) {
    context->SetTime(k * c.period_s);
    Eigen::VectorXd truth(2 * h);
    for (int i = 0; i < 2 * h; ++i) truth(i) = 0.1 * i - k;
    imu.GetInputPort("quad_angular_velocity").FixValue(context.get(), truth.head(h));
    imu.GetInputPort("quad_specific_force").FixValue(context.get(), truth.tail(h));
    DiscreteValues next = context->CopyDiscreteValues();
    for (const auto& e : imu.periodic_events()) e.update(*context, &next);
    context->SetDiscreteValues(std::move(next));
    const Eigen::VectorXd y = imu.law().Measure(truth, b, k);
    EXPECT_EQ(imu.GetOutputPort("quad_angular_velocity").Eval(*context), y.head(h)) << k;
    EXPECT_EQ(imu.GetOutputPort("quad_specific_force").Eval(*context), y.tail(h)) << k;
    EXPECT_EQ(imu.GetOutputPort("gyro_bias").Eval(*context), b.head(h)) << k;
    EXPECT_EQ(imu.GetOutputPort("accel_bias").Eval(*context), b.tail(h)) << k;
    b = imu.law().StepBias(b, k);
  }
}

}  // namespace
}  // namespace slung::plant::sensors

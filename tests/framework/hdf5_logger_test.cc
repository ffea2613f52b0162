#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "constant_vector_source.h"
#include "diagram_builder.h"
#include "hdf5_file.h"
#include "hdf5_logger.h"
#include "hdf5_logger_builder.h"
#include "hdf5_reader.h"
#include "hdf5_test_util.h"
#include "simulator.h"
#include "sine.h"

namespace slung {
namespace {

using testing::TempDir;

// A sine logged at 100 Hz for 1 s gives 101 rows at t_k = k·0.01 with y = sin(ω t_k).
TEST(Hdf5LoggerTest, LogsSampledSineAtExactTimes) {
  TempDir dir("logger_sine");
  const std::string path = dir.File("run.h5");
  const double omega = 3.0;
  {
    auto file = std::make_shared<Hdf5File>(path);
    DiagramBuilder builder;
    auto& sine = builder.AddSystem<Sine>("source", 2.0, omega, 0.0, 1);
    Hdf5LoggerBuilder logs(file);
    logs.Log(sine.GetOutputPort("y"), 0.01);
    logs.AddTo(&builder);
    auto diagram = builder.Build();
    Simulator simulator(*diagram);
    ASSERT_TRUE(simulator.AdvanceTo(1.0).succeeded());
    file->Close("ok");
  }
  Hdf5Reader reader(path);
  const std::vector<double> t = reader.ReadDoubles("/source/t");
  const std::vector<double> y = reader.ReadDoubles("/source/y");
  ASSERT_EQ(t.size(), 101u);
  ASSERT_EQ(reader.Shape("/source/y"), (std::vector<std::uint64_t>{101, 1}));
  for (int k = 0; k <= 100; ++k) {
    EXPECT_NEAR(t[k], 0.01 * k, 1e-15);
    EXPECT_NEAR(y[k], 2.0 * std::sin(omega * t[k]), 1e-12);
  }
}

// A selection keeps only the listed groups and signals, and decimates each kept
// group to a multiple of its own period.
TEST(Hdf5LoggerTest, SelectionKeepsListedSignalsAndDecimates) {
  TempDir dir("logger_selection");
  const std::string path = dir.File("run.h5");
  {
    auto file = std::make_shared<Hdf5File>(path);
    DiagramBuilder builder;
    auto& a = builder.AddSystem<Sine>("a", 1.0, 1.0, 0.0, 1);
    auto& b = builder.AddSystem<Sine>("b", 1.0, 2.0, 0.0, 1);
    Hdf5LoggerBuilder logs(file);
    logs.set_selection(Hdf5LoggerBuilder::Selection{{"a/y", "c"}, 0.1});
    logs.Log(a.GetOutputPort("y"), 0.01);
    logs.Log(a.GetOutputPort("y"), 0.01, "a", "y_again");
    logs.Log(b.GetOutputPort("y"), 0.01);
    logs.AddTo(&builder);
    auto diagram = builder.Build();
    Simulator simulator(*diagram);
    ASSERT_TRUE(simulator.AdvanceTo(1.0).succeeded());
    file->Close("ok");
  }
  Hdf5Reader reader(path);
  EXPECT_TRUE(reader.Exists("/a/y"));
  EXPECT_FALSE(reader.Exists("/a/y_again"));
  EXPECT_FALSE(reader.Exists("/b"));
  const std::vector<double> t = reader.ReadDoubles("/a/t");
  ASSERT_EQ(t.size(), 11u);
  EXPECT_NEAR(t[3], 0.3, 1e-15);
  // k·own with k >= 1 the smallest integer such that k·own >= period_s: any
  // period_s up to the own period, 0 included, gives the own period exactly.
  const Hdf5LoggerBuilder::Selection own{{"*"}, 0.0}, below{{"*"}, 0.0011}, equal{{"*"}, 0.002},
      coarse{{"*"}, 0.005}, tenfold{{"*"}, 0.1};
  EXPECT_EQ(own.Period(0.002), 0.002);
  EXPECT_EQ(below.Period(0.002), 0.002);
  EXPECT_EQ(equal.Period(0.002), 0.002);
  EXPECT_DOUBLE_EQ(coarse.Period(0.002), 0.006);
  EXPECT_DOUBLE_EQ(tenfold.Period(0.01), 0.1);  // 10, not 11
}

// Two groups with their own periods get their own time datasets and row counts.
TEST(Hdf5LoggerTest, GroupsHaveIndependentPeriods) {
  TempDir dir("logger_groups");
  const std::string path = dir.File("run.h5");
  const Eigen::Vector3d value(1.0, -2.0, 3.5);
  {
    auto file = std::make_shared<Hdf5File>(path);
    DiagramBuilder builder;
    auto& constant = builder.AddSystem<ConstantVectorSource>(
        "constant", value, SignalInfo{{3}, "N", "F_I (NED)", "force"});
    auto& sine = builder.AddSystem<Sine>("sine", 1.0, 1.0, 0.5, 1);
    Hdf5LoggerBuilder logs(file);
    logs.Log(constant.GetOutputPort("y"), 0.25, "slow", "force_N");
    logs.Log(sine.GetOutputPort("y"), 0.001, "fast", "y");
    logs.AddTo(&builder);
    auto diagram = builder.Build();
    Simulator simulator(*diagram);
    ASSERT_TRUE(simulator.AdvanceTo(2.0).succeeded());
    file->Close("ok");
  }
  Hdf5Reader reader(path);
  EXPECT_EQ(reader.Shape("/slow/force_N"), (std::vector<std::uint64_t>{9, 3}));
  EXPECT_EQ(reader.Shape("/fast/y"), (std::vector<std::uint64_t>{2001, 1}));
  EXPECT_EQ(reader.Shape("/fast/t"), (std::vector<std::uint64_t>{2001}));
  EXPECT_EQ(reader.Attribute("/slow/force_N", "units").value(), "N");
  EXPECT_EQ(reader.Attribute("/slow/force_N", "frame").value(), "F_I (NED)");
  EXPECT_EQ(reader.Attribute("/slow/force_N", "time").value(), "/slow/t");
  const std::vector<double> force = reader.ReadDoubles("/slow/force_N");
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(force[3 * k + 0], 1.0);
    EXPECT_EQ(force[3 * k + 1], -2.0);
    EXPECT_EQ(force[3 * k + 2], 3.5);
  }
  EXPECT_NEAR(reader.ReadDoubles("/slow/t").back(), 2.0, 1e-15);
}

// A multi-dimensional SignalInfo shape becomes the trailing dataset dimensions.
TEST(Hdf5LoggerTest, MatrixShapedSignalKeepsItsShape) {
  TempDir dir("logger_shape");
  const std::string path = dir.File("run.h5");
  Eigen::VectorXd value(6);
  value << 1, 2, 3, 4, 5, 6;
  {
    auto file = std::make_shared<Hdf5File>(path);
    DiagramBuilder builder;
    auto& constant = builder.AddSystem<ConstantVectorSource>(
        "quads", value, SignalInfo{{2, 3}, "m", "F_I (NED)", "one position per quadrotor"});
    Hdf5LoggerBuilder logs(file);
    logs.Log(constant.GetOutputPort("y"), 0.5);
    logs.AddTo(&builder);
    auto diagram = builder.Build();
    Simulator simulator(*diagram);
    ASSERT_TRUE(simulator.AdvanceTo(1.0).succeeded());
    file->Close("ok");
  }
  Hdf5Reader reader(path);
  EXPECT_EQ(reader.Shape("/quads/y"), (std::vector<std::uint64_t>{3, 2, 3}));
  const std::vector<double> rows = reader.ReadDoubles("/quads/y");
  EXPECT_EQ(rows[6 + 4], 5.0);  // row 1, quad 1, component y.
}

// Conflicting periods in one group and the reserved name "t" are rejected.
TEST(Hdf5LoggerTest, RejectsInconsistentGroups) {
  TempDir dir("logger_reject");
  auto file = std::make_shared<Hdf5File>(dir.File("run.h5"));
  DiagramBuilder builder;
  auto& sine = builder.AddSystem<Sine>("sine", 1.0, 1.0, 0.0, 1);
  Hdf5LoggerBuilder logs(file);
  logs.Log(sine.GetOutputPort("y"), 0.1);
  EXPECT_THAT([&] { logs.Log(sine.GetOutputPort("y"), 0.2, "sine", "y2"); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("group 'sine' is logged every 0.1 s; cannot also log 'y2' every 0.2 s")));
  EXPECT_THAT([&] { logs.Log(sine.GetOutputPort("y"), 0.1); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("is logged twice; pass a distinct signal name")));
  EXPECT_THAT([&] { Hdf5Logger(file, {Hdf5LogGroup{"g", 0.1, {{"t", VectorSignal(1)}}}}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("group 'g' has a signal named 't', which is reserved for time")));
  EXPECT_THAT([&] { Hdf5Logger(file, {Hdf5LogGroup{"h", std::nan(""), {{"x", VectorSignal(1)}}}}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("group 'h' period_s = nan is invalid; use a finite period > 0")));
  file->Close("ok");
}

}  // namespace
}  // namespace slung

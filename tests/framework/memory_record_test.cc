#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagram_builder.h"
#include "hdf5_logger_builder.h"
#include "memory_record.h"
#include "simulator.h"
#include "sine.h"

namespace slung {
namespace {

// The logger records into memory what it writes into a file: a sine at
// 100 Hz for 1 s gives 101 rows at t_k = k·0.01 with y = 2 sin(3 t_k).
TEST(MemoryRecordTest, LoggerRecordsSampledSineInMemory) {
  auto record = std::make_shared<MemoryRecord>();
  DiagramBuilder builder;
  auto& sine = builder.AddSystem<Sine>("source", 2.0, 3.0, 0.0, 1);
  Hdf5LoggerBuilder logs(record);
  logs.Log(sine.GetOutputPort("y"), 0.01);
  logs.AddTo(&builder);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  ASSERT_TRUE(simulator.AdvanceTo(1.0).succeeded());
  const MemoryRecord::Dataset* t = record->Find("/source/t");
  const MemoryRecord::Dataset* y = record->Find("/source/y");
  ASSERT_NE(t, nullptr);
  ASSERT_NE(y, nullptr);
  ASSERT_EQ(t->rows(), 101);
  ASSERT_EQ(y->rows(), 101);
  EXPECT_TRUE(y->series);
  EXPECT_EQ(y->time_path, "/source/t");
  EXPECT_EQ(t->info.units, "s");
  for (int k = 0; k <= 100; ++k) {
    EXPECT_NEAR(t->values[k], 0.01 * k, 1e-15);
    EXPECT_NEAR(y->values[k], 2.0 * std::sin(3.0 * t->values[k]), 1e-12);
  }
}

TEST(MemoryRecordTest, KeepsAttributesScalarsVectorsAndText) {
  MemoryRecord record;
  record.SetAttribute("experiment", "sec5");
  record.SetAttribute("seed", std::int64_t{7});
  record.SetAttribute("ratio", 0.5);
  record.WriteText("/config", "plant = \"kane\"\n");
  record.WriteScalar("/summary/max_tension_N", 12.5, "N", "largest tension");
  record.WriteVector("/summary/v", {1.0, 2.0}, "m", "two");
  EXPECT_EQ(std::get<std::string>(record.attributes().at("experiment")), "sec5");
  EXPECT_EQ(std::get<std::int64_t>(record.attributes().at("seed")), 7);
  EXPECT_EQ(std::get<double>(record.attributes().at("ratio")), 0.5);
  EXPECT_TRUE(record.Find("/config")->is_text);
  EXPECT_EQ(record.Find("/config")->text, "plant = \"kane\"\n");
  const MemoryRecord::Dataset* s = record.Find("/summary/max_tension_N");
  EXPECT_TRUE(s->info.shape.empty());
  EXPECT_EQ(s->values, std::vector<double>{12.5});
  EXPECT_EQ(s->info.units, "N");
  EXPECT_EQ(record.Find("/summary/v")->info.shape, std::vector<int>{2});
  EXPECT_EQ(record.Find("/nothing"), nullptr);
  EXPECT_TRUE(record.write_error().empty());
}

TEST(MemoryRecordTest, RefusesADatasetWrittenTwiceAndBadShapes) {
  MemoryRecord record;
  record.WriteScalar("/a", 1.0, "1", "");
  try {
    record.WriteScalar("/a", 2.0, "1", "");
    FAIL() << "a second write of /a was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'/a' is written twice"), std::string::npos) << e.what();
  }
  EXPECT_THROW(record.CreateTimeSeries("/b", SignalInfo{{0}, "m", "", ""}, "/t"), std::invalid_argument);
  TimeSeriesSink& c = record.CreateTimeSeries("/g/c", SignalInfo{{2, 3}, "m", "F_I", ""}, "/g/t");
  const double row[6] = {1, 2, 3, 4, 5, 6};
  c.Append(row);
  c.Append(row);
  EXPECT_EQ(c.rows(), 2);
  EXPECT_EQ(record.Find("/g/c")->values.size(), 12u);
}

}  // namespace
}  // namespace slung

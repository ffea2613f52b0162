#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hdf5_file.h"
#include "hdf5_inspector.h"
#include "hdf5_reader.h"
#include "hdf5_test_util.h"

namespace slung {
namespace {

namespace fs = std::filesystem;
using testing::RunCommand;
using testing::TempDir;

// Fills `rows` rows of a (2, 3) signal with seeded random values.
std::vector<double> RandomRows(int rows, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  std::vector<double> v(static_cast<size_t>(rows) * 6);
  for (double& x : v) x = u(rng);
  return v;
}

// The file exists only as .partial while open, and only under the final name after Close.
TEST(Hdf5FileTest, PartialUntilCloseThenRenamed) {
  TempDir dir("hdf5_rename");
  const std::string path = dir.File("run.h5");
  Hdf5File file(path);
  EXPECT_TRUE(fs::exists(path + ".partial"));
  EXPECT_FALSE(fs::exists(path));
  file.Close("ok");
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_TRUE(fs::exists(path));
  EXPECT_EQ(Hdf5Reader(path).Attribute("/", "status").value(), "ok");
}

// Values, shapes and attributes written across several chunks read back exactly.
TEST(Hdf5FileTest, RoundTripValuesShapesAttributes) {
  TempDir dir("hdf5_roundtrip");
  const std::string path = dir.File("run.h5");
  const int rows = 2500;  // > 3 chunks of 682 rows for a 6-value row.
  const std::vector<double> values = RandomRows(rows, 7);
  {
    Hdf5File file(path);
    file.SetAttribute("experiment", "unit");
    file.SetAttribute("seed", std::int64_t{42});
    file.WriteText("/config", "a = 1.5\n[b]\nc = 'x'\n");
    auto& t = file.CreateTimeSeries("/g/t", SignalInfo{{}, "s", "", "time"}, "/g/t");
    auto& x = file.CreateTimeSeries("/g/x", SignalInfo{{2, 3}, "m", "F_I (NED)", "positions"},
                                    "/g/t");
    EXPECT_EQ(x.chunk_rows(), 4096 / 6);
    for (int k = 0; k < rows; ++k) {
      t.Append(0.01 * k);
      x.Append(values.data() + 6 * k);
    }
    EXPECT_EQ(x.rows(), rows);
    file.Close("failed: test");
  }
  Hdf5Reader reader(path);
  EXPECT_EQ(reader.Shape("/g/x"), (std::vector<std::uint64_t>{rows, 2, 3}));
  EXPECT_EQ(reader.Shape("/g/t"), (std::vector<std::uint64_t>{rows}));
  EXPECT_EQ(reader.ReadDoubles("/g/x"), values);
  const std::vector<double> t = reader.ReadDoubles("/g/t");
  EXPECT_EQ(t[1234], 0.01 * 1234);
  EXPECT_EQ(reader.Attribute("/g/x", "units").value(), "m");
  EXPECT_EQ(reader.Attribute("/g/x", "frame").value(), "F_I (NED)");
  EXPECT_EQ(reader.Attribute("/g/x", "description").value(), "positions");
  EXPECT_EQ(reader.Attribute("/g/x", "time").value(), "/g/t");
  EXPECT_EQ(reader.Attribute("/", "status").value(), "failed: test");
  EXPECT_EQ(reader.Attribute("/", "experiment").value(), "unit");
  EXPECT_EQ(reader.Attribute("/", "seed").value(), "42");
  EXPECT_EQ(reader.Attribute("/", "slung_version").value(), SLUNG_TEST_PROJECT_VERSION);
  EXPECT_EQ(reader.Attribute("/", "git_sha").value(), SLUNG_TEST_GIT_SHA);
  EXPECT_EQ(reader.ReadText("/config"), "a = 1.5\n[b]\nc = 'x'\n");
}

// Without overwrite, an existing output or .partial is refused and left untouched.
TEST(Hdf5FileTest, RefusesExistingOutputUnlessOverwrite) {
  TempDir dir("hdf5_refuse");
  const std::string path = dir.File("run.h5");
  for (const std::string& existing : {path, path + ".partial"}) {
    { std::ofstream(existing) << "precious"; }
    EXPECT_THAT([&] { Hdf5File file(path); },
                ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("' already exists; choose another name or allow overwriting")));
    std::ifstream in(existing);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "precious");
    fs::remove(existing);
  }
  { std::ofstream(path) << "precious"; }
  Hdf5File file(path, /*overwrite=*/true);
  file.Close("ok");
  EXPECT_EQ(Hdf5Reader(path).Attribute("/", "status").value(), "ok");
}

// A missing directory makes creation fail with Hdf5Error.
TEST(Hdf5FileTest, UnwritableLocationThrowsHdf5Error) {
  TempDir dir("hdf5_nodir");
  EXPECT_THAT([&] { Hdf5File file(dir.File("missing/run.h5")); },
              ::testing::ThrowsMessage<Hdf5Error>(::testing::HasSubstr("cannot create HDF5 file '")));
}

// A file never closed stays .partial and holds the flushed rows; the inspector says so.
TEST(Hdf5FileTest, UnclosedFileStaysPartialAndRecoverable) {
  TempDir dir("hdf5_unclosed");
  const std::string path = dir.File("run.h5");
  {
    Hdf5File file(path);
    auto& t = file.CreateTimeSeries("/g/t", SignalInfo{{}, "s", "", "time"}, "/g/t");
    auto& y = file.CreateTimeSeries("/g/y", SignalInfo{{1}, "1", "", "y"}, "/g/t");
    for (int k = 0; k < 300; ++k) {
      t.Append(0.5 * k);
      y.Append(static_cast<double>(k * k));
    }
    file.Flush();
  }
  EXPECT_FALSE(fs::exists(path));
  Hdf5Reader reader(path + ".partial");
  EXPECT_EQ(reader.Shape("/g/y"), (std::vector<std::uint64_t>{300, 1}));
  EXPECT_FALSE(reader.Attribute("/", "status").has_value());
  Hdf5Inspector inspector(path + ".partial");
  EXPECT_FALSE(inspector.is_complete());
  std::ostringstream out;
  inspector.Print(out);
  EXPECT_NE(out.str().find("INCOMPLETE RUN"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("/g: 300 complete rows, t = 0 .. 149.5 s"), std::string::npos)
      << out.str();
}

// Flush() puts rows on disk while the writer is still open (read by another process).
TEST(Hdf5FileTest, FlushedRowsVisibleToAnotherProcess) {
  TempDir dir("hdf5_flush");
  const std::string path = dir.File("run.h5");
  Hdf5File file(path);
  auto& t = file.CreateTimeSeries("/g/t", SignalInfo{{}, "s", "", "time"}, "/g/t");
  for (int k = 0; k < 50; ++k) t.Append(k);
  file.Flush();
  int status = 0;
  const std::string out = RunCommand(
      "HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 -c \"import h5py; "
      "f = h5py.File('" + path + ".partial', 'r'); print(f['g/t'].shape[0], f['g/t'][49])\"",
      &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out, "50 49.0\n");
  file.Close("ok");
}

// h5py reads the values, shapes and string attributes written by Hdf5File.
TEST(Hdf5FileTest, ReadableByH5py) {
  TempDir dir("hdf5_h5py");
  const std::string path = dir.File("run.h5");
  {
    Hdf5File file(path);
    file.SetAttribute("experiment", "unit");
    file.WriteText("/config", "t_final_s = 2.0\n");
    auto& t = file.CreateTimeSeries("/g/t", SignalInfo{{}, "s", "", "time"}, "/g/t");
    auto& x = file.CreateTimeSeries("/g/x", SignalInfo{{3}, "m/s", "F_P", "velocity"}, "/g/t");
    for (int k = 0; k < 1000; ++k) {
      t.Append(0.001 * k);
      const double row[3] = {std::sin(0.001 * k), 2.0 * k, -0.25};
      x.Append(row);
    }
    file.Close("ok");
  }
  int status = 0;
  const std::string out = RunCommand(
      "/usr/bin/python3 -c \"import h5py; f = h5py.File('" + path +
          "', 'r'); x = f['g/x']; "
          "print(x.shape, '%.17g' % x[700, 0], x[999, 1], x.attrs['units'], x.attrs['frame'], "
          "x.attrs['time'], f.attrs['status'], f.attrs['experiment'], "
          "f['config'][()].decode().strip(), x.compression, x.shuffle)\"",
      &status);
  EXPECT_EQ(status, 0) << out;
  char sin_text[32];
  std::snprintf(sin_text, sizeof(sin_text), "%.17g", std::sin(0.001 * 700));
  std::ostringstream expected;
  expected << "(1000, 3) " << sin_text << " 1998.0 m/s F_P /g/t ok unit t_final_s = 2.0 gzip True\n";
  EXPECT_EQ(out, expected.str());
}

}  // namespace
}  // namespace slung

#pragma once

// Helpers of the campaign tests: tiny specs, running `slung campaign`, and
// comparing run files.
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "child_test_util.h"
#include "hdf5_reader.h"
#include "hdf5_test_util.h"

namespace slung::experiments::campaign {

/// Root-level datasets that differ between two runs of the same config: the
/// measured wall time. Everything else must be bitwise equal.
inline bool IsNonReproducible(const std::string& dataset) { return dataset == "/summary/wall_time_s"; }

/// A sec5 campaign on the Kane plant: `runs` runs of `t_final_s`, varying the
/// payload mass and the gust's magnitude and horizontal direction.
inline std::string WriteSpec(const std::string& path, int runs, double t_final_s) {
  std::ofstream(path) << "experiment = \"sec5\"\nruns = " << runs << "\nseed = 11\n"
                      << "[base]\nplant = \"kane\"\nt_final_s = " << t_final_s << "\n"
                      << "[[vary]]\nkey = \"payload.mass_kg\"\nuniform = [1.1, 1.5]\n"
                      << "[[vary]]\nkey = \"disturbance.gust_force_N\"\n"
                      << "direction = { norm = [0, 10], horizontal = true }\n";
  return path;
}

inline std::string Quote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `slung campaign ARGS`; returns stdout+stderr.
inline std::string Campaign(const std::vector<std::string>& args, int* code) {
  std::string command = std::string(SLUNG_BINARY) + " campaign";
  for (const auto& a : args) command += " " + Quote(a);
  return slung::testing::RunCommand(command, code);
}

/// `slung campaign ARGS` as a child (output to `log`); with `hold` ("T:PATH")
/// one run at a time holds at simulated time T (experiments/runtime/test_hold.h).
inline pid_t SpawnCampaign(const std::vector<std::string>& args, const std::string& log,
                           const std::string& hold = "") {
  std::vector<std::string> all = {"campaign"};
  all.insert(all.end(), args.begin(), args.end());
  return slung::testing::SpawnChild(SLUNG_BINARY, all, log, hold);
}

inline std::string RunPath(const std::string& dir, int run, const std::string& ext) {
  char name[16];
  std::snprintf(name, sizeof(name), "%05d", run);
  return dir + "/runs/" + name + ext;
}

inline std::string RunStatusText(const std::string& dir, int run) {
  const std::string path = RunPath(dir, run, ".h5");
  if (!std::filesystem::exists(path)) return "missing";
  return Hdf5Reader(path).Attribute("/", "status").value_or("unclosed");
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> Lines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Inode and modification time: a rewritten file gets a new one.
struct Stamp {
  ino_t inode = 0;
  long long mtime_ns = 0;
  bool operator==(const Stamp& o) const { return inode == o.inode && mtime_ns == o.mtime_ns; }
};
inline Stamp StampOf(const std::string& path) {
  struct stat s {};
  ::stat(path.c_str(), &s);
  return Stamp{s.st_ino, static_cast<long long>(s.st_mtim.tv_sec) * 1000000000LL + s.st_mtim.tv_nsec};
}
inline std::vector<Stamp> Stamps(const std::string& dir, int runs) {
  std::vector<Stamp> out;
  for (int run = 0; run < runs; ++run) out.push_back(StampOf(RunPath(dir, run, ".h5")));
  return out;
}

inline bool WaitForFile(const std::string& path, int seconds = 60) {
  for (int i = 0; i < seconds * 100; ++i) {
    if (std::filesystem::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// Waits until no run of `dir` has a .partial (every child has closed its file).
inline bool WaitUntilNoPartial(const std::string& dir, int runs, int seconds = 30) {
  for (int i = 0; i < seconds * 10; ++i) {
    bool any = false;
    for (int run = 0; run < runs; ++run) any = any || std::filesystem::exists(RunPath(dir, run, ".h5.partial"));
    if (!any) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

/// The fields of one CSV line (double quotes as summary.csv writes them).
inline std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

/// DIR/summary.csv without its wall-time columns (the one measurement that
/// differs between two campaigns of one spec), one string a row.
inline std::vector<std::string> SummaryWithoutWallTime(const std::string& dir) {
  const std::vector<std::string> lines = Lines(dir + "/summary.csv");
  std::vector<std::string> rows;
  if (lines.empty()) return rows;
  const std::vector<std::string> header = CsvFields(lines[0]);
  for (const std::string& line : lines) {
    const std::vector<std::string> fields = CsvFields(line);
    std::string row;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i < header.size() && header[i].find("wall_time") != std::string::npos) continue;
      row += fields[i] + ",";
    }
    rows.push_back(row);
  }
  return rows;
}

/// Same datasets, bitwise, except IsNonReproducible ones; same status.
inline void ExpectSameDatasets(const std::string& a, const std::string& b) {
  const Hdf5Reader ra(a), rb(b);
  std::vector<std::string> da, db;
  for (const auto& o : ra.ListObjects()) if (o.is_dataset) da.push_back(o.path);
  for (const auto& o : rb.ListObjects()) if (o.is_dataset) db.push_back(o.path);
  ASSERT_EQ(da, db) << a << " vs " << b;
  ASSERT_GT(da.size(), 10u);
  EXPECT_EQ(ra.Attribute("/", "status"), rb.Attribute("/", "status"));
  for (const std::string& d : da) {
    if (IsNonReproducible(d)) continue;
    if (ra.TypeName(d) == "string") {
      EXPECT_EQ(ra.ReadText(d), rb.ReadText(d)) << d;
      continue;
    }
    const std::vector<double> va = ra.ReadDoubles(d), vb = rb.ReadDoubles(d);
    ASSERT_EQ(va.size(), vb.size()) << d;
    EXPECT_TRUE(va.empty() || std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0) << d;
  }
}

}  // namespace slung::experiments::campaign

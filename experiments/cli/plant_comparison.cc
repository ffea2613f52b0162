#include "plant_comparison.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "hdf5_reader.h"

namespace slung::experiments {

namespace {

struct Series {
  std::vector<std::uint64_t> shape;
  std::vector<double> data;
  std::size_t row_size() const {
    std::size_t n = 1;
    for (std::size_t i = 1; i < shape.size(); ++i) n *= shape[i];
    return n;
  }
  std::size_t rows() const { return shape.empty() ? 0 : shape[0]; }
};

Series Read(const Hdf5Reader& reader, const std::string& path) {
  if (!reader.IsDataset(path)) throw std::runtime_error("missing dataset " + path);
  return Series{reader.Shape(path), reader.ReadDoubles(path)};
}

SignalInfo InfoOf(const Hdf5Reader& reader, const std::string& path, const Series& s) {
  SignalInfo info;
  for (std::size_t i = 1; i < s.shape.size(); ++i) info.shape.push_back(static_cast<int>(s.shape[i]));
  info.units = reader.Attribute(path, "units").value_or("");
  info.frame = reader.Attribute(path, "frame").value_or("");
  info.description = reader.Attribute(path, "description").value_or("");
  return info;
}

void CopyRun(const Hdf5Reader& reader, const std::string& label, Hdf5File* out) {
  for (const auto& object : reader.ListObjects()) {
    if (!object.is_dataset || object.path == "/config") continue;
    if (reader.TypeName(object.path) == "string") continue;
    const Series s = Read(reader, object.path);
    const std::string time = reader.Attribute(object.path, "time").value_or("");
    const std::string dest = "/" + label + object.path;
    Hdf5TimeSeries& series = out->CreateTimeSeries(
        dest, InfoOf(reader, object.path, s), time.empty() ? dest : "/" + label + time);
    const std::size_t width = s.row_size();
    for (std::size_t r = 0; r < s.rows(); ++r) series.Append(&s.data[r * width]);
  }
  if (reader.Exists("/config")) out->WriteText("/" + label + "/config", reader.ReadText("/config"));
  if (const auto f = reader.Attribute("/", "plant_formulation")) out->SetAttribute(label + "_plant_formulation", *f);
}

}  // namespace

void PlantDeviation::Print(std::ostream& out) const {
  out << "samples: " << num_samples << "\n";
  out.precision(6);
  out << std::scientific;
  out << "max_position_deviation_m: " << max_position_deviation_m << "\n";
  out << "max_attitude_deviation_rad: " << max_attitude_deviation_rad << "\n";
  out << "max_cable_tip_deviation_m: " << max_cable_tip_deviation_m << "\n";
  out << "max_tension_deviation_N: " << max_tension_deviation_N << "\n";
  out << std::defaultfloat;
}

PlantDeviation WritePlantComparison(const std::string& path_a, const std::string& label_a,
                                    const std::string& path_b, const std::string& label_b,
                                    Hdf5File* out) {
  const Hdf5Reader a(path_a);
  const Hdf5Reader b(path_b);
  CopyRun(a, label_a, out);
  CopyRun(b, label_b, out);

  const Series ta = Read(a, "/plant/t"), tb = Read(b, "/plant/t");
  const std::size_t n = std::min(ta.rows(), tb.rows());
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(ta.data[k] - tb.data[k]) > 1e-9 * std::max(1.0, std::abs(ta.data[k]))) {
      throw std::runtime_error("the two runs log the plant at different times (sample " +
                               std::to_string(k) + ")");
    }
  }
  const Series pa = Read(a, "/plant/payload_position"), pb = Read(b, "/plant/payload_position");
  const Series qa = Read(a, "/plant/payload_quaternion"), qb = Read(b, "/plant/payload_quaternion");
  const Series ra = Read(a, "/plant/cable_tip"), rb = Read(b, "/plant/cable_tip");
  const Series fa = Read(a, "/plant/cable_tension"), fb = Read(b, "/plant/cable_tension");
  const int num_quads = static_cast<int>(fa.row_size());

  const std::string g = "/deviation";
  Hdf5TimeSeries& t = out->CreateTimeSeries(g + "/t", SignalInfo{{}, "s", "", "plant time"}, g + "/t");
  Hdf5TimeSeries& dp = out->CreateTimeSeries(
      g + "/payload_position",
      SignalInfo{{}, "m", "F_I (NED)", "|x_p,a - x_p,b| (" + label_a + " vs " + label_b + ")"}, g + "/t");
  Hdf5TimeSeries& dq = out->CreateTimeSeries(
      g + "/payload_attitude",
      SignalInfo{{}, "rad", "", "rotation angle of R_IP,a R_IP,b^T"}, g + "/t");
  Hdf5TimeSeries& dr = out->CreateTimeSeries(
      g + "/cable_tip", SignalInfo{{num_quads}, "m", "F_I (x, y)", "|r_j,a - r_j,b| per cable"}, g + "/t");
  Hdf5TimeSeries& df = out->CreateTimeSeries(
      g + "/cable_tension", SignalInfo{{num_quads}, "N", "", "|T_j,a - T_j,b| per cable"}, g + "/t");

  PlantDeviation dev;
  dev.num_samples = static_cast<int>(n);
  std::vector<double> row_r(num_quads), row_f(num_quads);
  for (std::size_t k = 0; k < n; ++k) {
    t.Append(ta.data[k]);
    const Eigen::Map<const Eigen::Vector3d> xa(&pa.data[3 * k]), xb(&pb.data[3 * k]);
    const double e_p = (xa - xb).norm();
    const Eigen::Quaterniond q1(qa.data[4 * k], qa.data[4 * k + 1], qa.data[4 * k + 2], qa.data[4 * k + 3]);
    const Eigen::Quaterniond q2(qb.data[4 * k], qb.data[4 * k + 1], qb.data[4 * k + 2], qb.data[4 * k + 3]);
    const double e_q = q1.normalized().angularDistance(q2.normalized());
    dp.Append(e_p);
    dq.Append(e_q);
    dev.max_position_deviation_m = std::max(dev.max_position_deviation_m, e_p);
    dev.max_attitude_deviation_rad = std::max(dev.max_attitude_deviation_rad, e_q);
    for (int j = 0; j < num_quads; ++j) {
      const std::size_t i = (k * num_quads + j) * 2;
      row_r[j] = std::hypot(ra.data[i] - rb.data[i], ra.data[i + 1] - rb.data[i + 1]);
      row_f[j] = std::abs(fa.data[k * num_quads + j] - fb.data[k * num_quads + j]);
      dev.max_cable_tip_deviation_m = std::max(dev.max_cable_tip_deviation_m, row_r[j]);
      dev.max_tension_deviation_N = std::max(dev.max_tension_deviation_N, row_f[j]);
    }
    dr.Append(row_r.data());
    df.Append(row_f.data());
  }
  return dev;
}

}  // namespace slung::experiments

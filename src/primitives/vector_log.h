#pragma once

#include <vector>

#include <Eigen/Core>

namespace slung {

/// A time series of fixed-size vector samples: times_s()[k] is the time of
/// data().col(k). Appending is amortized O(size).
class VectorLog {
 public:
  explicit VectorLog(int size = 0) : size_(size) {}

  /// Number of scalars per sample.
  int size() const { return size_; }
  int num_samples() const { return static_cast<int>(times_s_.size()); }
  const std::vector<double>& times_s() const { return times_s_; }
  /// size() × num_samples(); column k is the sample at times_s()[k].
  Eigen::Map<const Eigen::MatrixXd> data() const {
    return Eigen::Map<const Eigen::MatrixXd>(values_.data(), size_, num_samples());
  }

  /// Appends one sample; throws std::invalid_argument when value.size() != size().
  void Append(double time_s, const Eigen::VectorXd& value);
  void Clear();

 private:
  int size_;
  std::vector<double> times_s_;
  std::vector<double> values_;  // column-major, size_ per sample
};

}  // namespace slung

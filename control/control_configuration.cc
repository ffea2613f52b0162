#include "control_configuration.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/SVD>

#include "so3.h"
#include "text_format.h"

namespace slung::control {

using math::Skew;

namespace {

std::vector<double> WeightsOrDefault(const std::vector<Eigen::Vector3d>& anchors,
                                     const std::vector<double>& weights) {
  if (!weights.empty()) return weights;
  return std::vector<double>(anchors.size(), anchors.empty() ? 0.0 : 1.0 / anchors.size());
}

Eigen::Matrix3d CalcD(const std::vector<Eigen::Vector3d>& t, const std::vector<double>& a) {
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  for (size_t j = 0; j < t.size(); ++j) D += a[j] * Skew(t[j]) * Skew(t[j]);
  return D;
}

}  // namespace

std::vector<std::string> ControlConfiguration::Check(const std::vector<Eigen::Vector3d>& anchors,
                                                     const std::vector<double>& weights_in) {
  std::vector<std::string> problems;
  const int n = static_cast<int>(anchors.size());
  if (n < 3) {
    problems.push_back("configuration: N = " + std::to_string(n) +
                       " quadrotors; at least 3 are needed to control the payload attitude "
                       "(Eq. 11); add quadrotors");
  }
  if (!weights_in.empty() && weights_in.size() != anchors.size()) {
    problems.push_back("configuration: " + std::to_string(weights_in.size()) +
                       " weights a_j for " + std::to_string(n) +
                       " anchors; give one weight per quadrotor or none (a_j = 1/N)");
    return problems;
  }
  if (n == 0) return problems;
  const std::vector<double> a = WeightsOrDefault(anchors, weights_in);
  double sum_a = 0.0;
  double t_scale = 0.0;
  Eigen::Vector3d sum_at = Eigen::Vector3d::Zero();
  for (int j = 0; j < n; ++j) {
    if (!anchors[j].allFinite()) {
      problems.push_back("configuration: anchor t_" + std::to_string(j + 1) + " = " +
                         FormatVector(anchors[j]) + " m is not finite");
      return problems;
    }
    if (!std::isfinite(a[j]) || a[j] <= 0.0) {
      problems.push_back("configuration: a_" + std::to_string(j + 1) + " = " + FormatNumber(a[j]) +
                         "; every weight must be finite and > 0 (Eq. 11)");
    }
    sum_a += a[j];
    sum_at += a[j] * anchors[j];
    t_scale = std::max(t_scale, anchors[j].norm());
  }
  if (!(std::abs(sum_a - 1.0) <= kTolerance)) {
    problems.push_back("configuration: sum of a_j = " + FormatNumber(sum_a) +
                       "; it must be 1 (Eq. 11); normalize the weights");
  }
  if (!(sum_at.norm() <= kTolerance * std::max(t_scale, 1.0))) {
    problems.push_back("configuration: sum of a_j t_j = " + FormatVector(sum_at) +
                       " m; it must be 0 (Eq. 11): the weighted anchor centroid must be the "
                       "payload CM; change a_j or the anchors");
  }
  const Eigen::Matrix3d D = CalcD(anchors, a);
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(D).singularValues();
  if (!(sv(2) > kTolerance * sv(0))) {
    problems.push_back("configuration: D = sum a_j t_j^x t_j^x has singular values " + FormatVector(sv) +
                       " m^2, rank < 3 (Eq. 11): the anchors are collinear through the payload "
                       "CM (or all at it); spread the anchors");
  }
  return problems;
}

ControlConfiguration::ControlConfiguration(std::vector<Eigen::Vector3d> anchors_P_m)
    : ControlConfiguration(std::move(anchors_P_m), {}) {}

ControlConfiguration::ControlConfiguration(std::vector<Eigen::Vector3d> anchors_P_m,
                                           std::vector<double> weights)
    : t_(std::move(anchors_P_m)) {
  const std::vector<std::string> problems = Check(t_, weights);
  if (!problems.empty()) {
    std::string msg = "invalid control configuration:";
    for (const auto& p : problems) msg += "\n  - " + p;
    throw std::invalid_argument(msg);
  }
  a_ = WeightsOrDefault(t_, weights);
  D_ = CalcD(t_, a_);
  const Eigen::Matrix3d D_inv = D_.inverse();
  for (const auto& t : t_) E_.push_back(Skew(t) * D_inv);
}

}  // namespace slung::control

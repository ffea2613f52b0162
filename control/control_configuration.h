#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace slung::control {

/// The configuration requirement of the controller, Eq. (11)–(13) (docs/equations.md §5).
/// Given the cable anchors t_j (F_P, m) and weights a_j:
///   Σ a_j t_j = 0,  Σ a_j = 1,  a_j > 0,  D = Σ a_j t_j^× t_j^×,  rank D = 3,
///   E_j = t_j^× D⁻¹, so that Σ a_j E_j = 0 and Σ a_j t_j^× E_j = 1.
/// −D is the inertia tensor of point masses a_j at t_j: it is singular only
/// when all anchors lie on one line through the payload CM. N ≥ 3 is required
/// to control the payload attitude fully.
class ControlConfiguration {
 public:
  /// Relative tolerance of the equality checks (Σ a_j = 1, Σ a_j t_j = 0) and
  /// of the rank test (σ_min(D) > tolerance·σ_max(D)).
  static constexpr double kTolerance = 1e-9;

  /// Weights a_j = 1/N. Throws std::invalid_argument listing every violated condition.
  explicit ControlConfiguration(std::vector<Eigen::Vector3d> anchors_P_m);
  /// Explicit weights a_j (same size as the anchors).
  ControlConfiguration(std::vector<Eigen::Vector3d> anchors_P_m, std::vector<double> weights);

  /// Every violated condition (empty when valid), each naming the condition,
  /// the values and the fix. An empty `weights` means a_j = 1/N.
  static std::vector<std::string> Check(const std::vector<Eigen::Vector3d>& anchors_P_m,
                                        const std::vector<double>& weights);

  int num_quads() const { return static_cast<int>(t_.size()); }
  double a(int j) const { return a_.at(j); }
  const Eigen::Vector3d& t(int j) const { return t_.at(j); }
  /// D = Σ a_j t_j^× t_j^× (m², F_P), negative definite when valid.
  const Eigen::Matrix3d& D() const { return D_; }
  /// E_j = t_j^× D⁻¹ (1/m, F_P).
  const Eigen::Matrix3d& E(int j) const { return E_.at(j); }

 private:
  std::vector<Eigen::Vector3d> t_;
  std::vector<double> a_;
  Eigen::Matrix3d D_;
  std::vector<Eigen::Matrix3d> E_;
};

}  // namespace slung::control

#pragma once

#include <cstring>
#include <vector>

#include <Eigen/Core>

#include "context.h"

namespace slung::experiments {

/// A copy of a leaf context's time, continuous state, discrete state and
/// numeric parameters, to tell whether anything a state-only quantity depends
/// on changed since the last look. A Simulator calls its monitor after a step
/// and again after the discrete updates at the same instant; the second call
/// sees the same state (only inputs changed), so a monitor can keep its
/// state-only values from the first. Comparison is bitwise: equal bits give
/// bit-identical recomputations, so keeping them changes no result. A leaf
/// with abstract state is never taken as unchanged (its values are opaque).
class StateSnapshot {
 public:
  /// True when `context` holds the same values as at the last call; either
  /// way, remembers them for the next call.
  bool Unchanged(const Context& context) {
    bool same = valid_ && context.num_abstract_states() == 0 && SameBits(time_s_, context.get_time()) &&
                SameBits(x_, context.get_continuous_state()) &&
                SameBits(parameters_, context.get_numeric_parameters()) &&
                xd_.size() == context.get_discrete_state_groups().size();
    for (size_t g = 0; same && g < xd_.size(); ++g) {
      same = SameBits(xd_[g], context.get_discrete_state_groups()[g]);
    }
    if (same) return true;
    valid_ = true;
    time_s_ = context.get_time();
    x_ = context.get_continuous_state();
    xd_ = context.get_discrete_state_groups();
    parameters_ = context.get_numeric_parameters();
    return false;
  }

 private:
  static bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
  static bool SameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return a.size() == b.size() &&
           (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0);
  }

  bool valid_ = false;
  double time_s_ = 0.0;
  Eigen::VectorXd x_;
  std::vector<Eigen::VectorXd> xd_;
  Eigen::VectorXd parameters_;
};

}  // namespace slung::experiments

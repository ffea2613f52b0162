#pragma once

#include <optional>

#include <Eigen/Core>

#include "system.h"

namespace slung::control {

/// Fixes an inner loop's `reference_sample_time` and `reference_sampled`
/// inputs: the outer loop's sample at `sample_time_s`, or none yet.
inline void FixReferenceSample(const System& inner_loop, Context* context, std::optional<double> sample_time_s) {
  inner_loop.GetInputPort("reference_sample_time")
      .FixValue(context, Eigen::VectorXd::Constant(1, sample_time_s.value_or(0.0)));
  inner_loop.GetInputPort("reference_sampled")
      .FixValue(context, Eigen::VectorXd::Constant(1, sample_time_s ? 1.0 : 0.0));
}

}  // namespace slung::control

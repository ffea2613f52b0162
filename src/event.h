#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "discrete_values.h"

namespace slung {

class Context;

/// A periodic event of a leaf system, triggered at t = offset_s + k·period_s
/// (k = 0, 1, ...). A discrete update computes the next discrete state from the
/// context *before* any update at that instant (all systems updating at the
/// same time see the same pre-update values); `next` starts as a copy of the
/// current discrete state. A publish event only reads the context (logging);
/// it runs after all discrete updates at its instant, so it sees their result.
struct PeriodicEvent {
  enum class Kind { kDiscreteUpdate, kPublish };
  Kind kind = Kind::kDiscreteUpdate;
  double period_s = 0.0;
  double offset_s = 0.0;
  std::string description;
  std::function<void(const Context&, DiscreteValues* next)> update;
  std::function<void(const Context&)> publish;
};

/// Which zero crossings of a witness guard g(t) trigger its handler.
enum class WitnessDirection {
  kPositiveThenNonPositive,  ///< g goes from > 0 to <= 0.
  kNegativeThenNonNegative,  ///< g goes from < 0 to >= 0.
  kCrossesZero,              ///< either direction.
};

/// A scalar guard function of the context; when it crosses zero in the given
/// direction during continuous integration the Simulator localizes the
/// crossing time with the integrator's root finding, and runs the handler,
/// which may change continuous and discrete state (mode switch, impulse).
struct WitnessFunction {
  std::string description;
  WitnessDirection direction = WitnessDirection::kCrossesZero;
  std::function<double(const Context&)> guard;
  std::function<void(Context*)> handler;
};

}  // namespace slung
